// `famc compare`: the distortion between two animations, each a mesh folder or file (optionally with a
// PC2 point cache) or a famc stream, which is decoded first. The first is the reference.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "console.h"
#include "errors.h"
#include "io/gltf_reader.h"
#include "io/mesh_io.h"
#include "json_report.h"
#include "mesh_input.h"
#include "report.h"
#include "stream_file.h"

namespace famc::cli {
namespace {

struct CompareOptions {
  std::string a, b, pc2_a, pc2_b;
  double max_error = 0.0;
  const CLI::Option* max_error_given = nullptr;
  ReadOptions read;  // for a and b alike
  bool json = false;
};

bool ends_with_obj(const std::string& path) { return ends_with_ignoring_case(path, ".obj"); }

AnimatedMesh load(const char* name, const std::string& path, const std::string& pc2, const ReadOptions& read,
                  JsonReport& json) {
  const bool stream = pc2.empty() && is_stream_file(path);
  ReadOptions options = read;
  // A glTF sampling rate or objects as frames apply to the input they fit (the other may be a stream
  // or a folder of frames).
  if (!is_gltf_path(path)) options.fps = 0;
  if (!pc2.empty() || !ends_with_obj(path)) options.objects_as_frames = false;
  AnimatedMesh mesh = stream ? decode_whole_stream_file(path).mesh : read_input(path, pc2, options);
  report("%-10s%s%s%s: %u vertices, %zu frames%s\n", name, path.c_str(), pc2.empty() ? "" : " + ", pc2.c_str(),
         mesh.num_vertices, mesh.frames.size(), stream ? " (famc stream, decoded)" : "");
  json.body()[name] = {{"path", path},
                       {"pc2", pc2.empty() ? Json(nullptr) : Json(pc2)},
                       {"kind", stream ? "stream" : "mesh"},
                       {"vertices", mesh.num_vertices},
                       {"frames", mesh.frames.size()}};
  return mesh;
}

int run_compare(const CompareOptions& o, JsonReport& json) {
  for (const std::string* path : {&o.a, &o.b, &o.pc2_a, &o.pc2_b})
    if (!path->empty()) check_input(*path);
  if (o.read.fps != 0 && !is_gltf_path(o.a) && !is_gltf_path(o.b)) throw UsageError("--fps applies to glTF input only");
  if (o.read.objects_as_frames && !(o.pc2_a.empty() && ends_with_obj(o.a)) && !(o.pc2_b.empty() && ends_with_obj(o.b)))
    throw UsageError("--objects-as-frames applies to an OBJ file (without --pc2-a / --pc2-b) only");
  const AnimatedMesh a = load("a", o.a, o.pc2_a, o.read, json);
  const AnimatedMesh b = load("b", o.b, o.pc2_b, o.read, json);
  const bool same_shape = a.num_vertices == b.num_vertices && a.frames.size() == b.frames.size();
  json.body()["shapes_match"] = same_shape;
  if (!same_shape) {
    report("shapes differ: %u vertices x %zu frames vs %u x %zu\n", a.num_vertices, a.frames.size(), b.num_vertices,
           b.frames.size());
    return kExitCheckFailed;
  }
  const Distortion d = measure_distortion(a, b);
  print_distortion("b vs a    ", d);
  json.body()["distortion"] = distortion_json(d);
  if (o.max_error_given->count() == 0) return kExitOk;
  const bool within = d.max_abs_error <= o.max_error;
  report("check     max abs error %.6g %s %.6g: %s\n", d.max_abs_error, within ? "<=" : ">", o.max_error,
         within ? "ok" : "FAILED");
  json.body()["check"] = {{"max_error", o.max_error}, {"passed", within}};
  return within ? kExitOk : kExitCheckFailed;
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand("compare", "Measure the distortion of animation b against animation a");
  cmd->add_option("A", o->a, "Reference: mesh folder, OBJ/OFF/glTF file or famc stream")
      ->required();
  cmd->add_option("B", o->b, "Compared: mesh folder, OBJ/OFF/glTF file or famc stream")
      ->required();
  cmd->add_option("--pc2-a", o->pc2_a, "Read a as a base mesh with this PC2 point cache");
  cmd->add_option("--pc2-b", o->pc2_b, "Read b as a base mesh with this PC2 point cache");
  o->max_error_given = cmd->add_option("--max-error", o->max_error, "Exit 1 when the max abs error exceeds this")
                           ->check(CLI::NonNegativeNumber);
  add_mesh_input_options(cmd, o->read);
  add_json_flag(cmd, o->json);
  cmd->callback([o, &exit_code] {
    JsonReport json("compare", o->json);
    exit_code = run_command([&] { return run_compare(*o, json); }, &json);
  });
}

}  // namespace famc::cli
