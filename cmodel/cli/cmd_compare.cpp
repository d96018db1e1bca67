// `famc compare`: the distortion between two animations, each a mesh folder or file (optionally with a
// PC2 point cache) or a famc stream, which is decoded first. The first is the reference.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "errors.h"
#include "io/mesh_io.h"
#include "io/metrics.h"
#include "report.h"
#include "stream_file.h"

namespace famc::cli {
namespace {

struct CompareOptions {
  std::string a, b, pc2_a, pc2_b;
  double max_error = 0.0;
  const CLI::Option* max_error_given = nullptr;
};

AnimatedMesh load(const char* prefix, const std::string& path, const std::string& pc2) {
  const bool stream = pc2.empty() && is_stream_file(path);
  AnimatedMesh mesh = stream ? decode_stream_file(path).mesh : read_animation(path, pc2);
  std::printf("%s%s%s%s: %u vertices, %zu frames%s\n", prefix, path.c_str(), pc2.empty() ? "" : " + ", pc2.c_str(),
              mesh.num_vertices, mesh.frames.size(), stream ? " (famc stream, decoded)" : "");
  return mesh;
}

int run_compare(const CompareOptions& o) {
  const AnimatedMesh a = load("a         ", o.a, o.pc2_a);
  const AnimatedMesh b = load("b         ", o.b, o.pc2_b);
  if (a.num_vertices != b.num_vertices || a.frames.size() != b.frames.size()) {
    std::printf("shapes differ: %u vertices x %zu frames vs %u x %zu\n", a.num_vertices, a.frames.size(),
                b.num_vertices, b.frames.size());
    return kExitCheckFailed;
  }
  print_distortion("b vs a    ", a, b);
  if (o.max_error_given->count() == 0) return kExitOk;
  const double error = max_abs_error(a, b);
  const bool within = error <= o.max_error;
  std::printf("check     max abs error %.6g %s %.6g: %s\n", error, within ? "<=" : ">", o.max_error,
              within ? "ok" : "FAILED");
  return within ? kExitOk : kExitCheckFailed;
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand("compare", "Measure the distortion of animation b against animation a");
  cmd->add_option("a", o->a, "Reference: mesh folder, OBJ/OFF file or famc stream")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("b", o->b, "Compared: mesh folder, OBJ/OFF file or famc stream")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--pc2-a", o->pc2_a, "Read a as a base mesh with this PC2 point cache");
  cmd->add_option("--pc2-b", o->pc2_b, "Read b as a base mesh with this PC2 point cache");
  o->max_error_given = cmd->add_option("--max-error", o->max_error, "Exit 1 when the max abs error exceeds this")
                           ->check(CLI::NonNegativeNumber);
  cmd->callback([o, &exit_code] { exit_code = run_command([&] { return run_compare(*o); }); });
}

}  // namespace famc::cli
