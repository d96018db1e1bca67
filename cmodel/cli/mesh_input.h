// Reading the animation a command works on (encode, compare): the options of the mesh readers, with
// one wording, and what the readers drop or do told to the user (console.h).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "io/mesh_io.h"

namespace famc::cli {

// --fps (glTF sampling) and --objects-as-frames (an OBJ file of several objects), into `options`.
void add_mesh_input_options(CLI::App* cmd, ReadOptions& options);

// read_animation with `options`, each thing dropped or changed printed as a warning (warn) and what
// was done on request as a report line.
AnimatedMesh read_input(const std::string& path, const std::string& pc2, ReadOptions options);

}  // namespace famc::cli
