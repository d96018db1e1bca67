#include "mesh_input.h"

#include "console.h"

namespace famc::cli {

void add_mesh_input_options(CLI::App* cmd, ReadOptions& options) {
  cmd->add_option("--fps", options.fps,
                  "glTF input: sample the animation (morph weights, skeleton) at this many frames per second, "
                  "interpolated as the file says; 0 takes one frame per keyframe")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--objects-as-frames", options.objects_as_frames,
                "An OBJ file holding several objects (o lines): read each object as one frame, instead of merging "
                "them into one mesh");
}

AnimatedMesh read_input(const std::string& path, const std::string& pc2, ReadOptions options) {
  options.warn = [](const std::string& s) { warn(s); };
  options.note = [](const std::string& s) { report("objects   %s\n", s.c_str()); };
  return read_animation(path, pc2, options);
}

}  // namespace famc::cli
