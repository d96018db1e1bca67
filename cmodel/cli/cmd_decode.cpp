// `famc decode`: decodes a stream with the golden decoder and writes the animation as a folder of OBJ
// or OFF frames or as a PC2 point cache. The whole stream is decoded before anything is written, so a
// stream that does not decode leaves no output behind. --md5 prints the fingerprint of the decoded
// positions in the conformance suite's layout, to compare with another decoder's (famc_hls_run, an RTL
// testbench).
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "errors.h"
#include "io/mesh_io.h"
#include "stream_file.h"
#include "vectors/dumps.h"
#include "vectors/md5.h"
#include "vectors/suite.h"

namespace famc::cli {
namespace {

struct DecodeOptions {
  std::string input, output, format;
  bool md5 = false;
  unsigned threads = 0;  // 0: every core
};

bool ends_with_pc2(std::string path) {
  std::transform(path.begin(), path.end(), path.begin(), [](unsigned char c) { return std::tolower(c); });
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".pc2") == 0;
}

int run_decode(const DecodeOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const DecodedAnimation decoded = decode_stream_file(o.input, o.threads);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::printf("decoded   %s: %u vertices, %zu triangles, %zu frames in %.2f s\n", o.input.c_str(),
              decoded.mesh.num_vertices, decoded.mesh.triangles.size(), decoded.mesh.frames.size(), seconds);
  if (o.md5) {
    // The layout of vectors/*/output.bin (coded vertex order): decoded again, from memory.
    std::vector<uint8_t> stream, output;
    try {
      stream = vectors::read_file_bytes(o.input);
    } catch (const std::runtime_error& e) {
      throw IoError(e.what());
    }
    const Status st = vectors::decode_output(stream, output);
    if (!st.ok()) throw StreamError(st);
    std::printf("md5       %s (positions, frame-major, coded vertex order, u16 little-endian)\n",
                vectors::md5_hex(output.data(), output.size()).c_str());
  }

  const std::string format = !o.format.empty() ? o.format : ends_with_pc2(o.output) ? "pc2" : "obj";
  if (format == "pc2") {
    write_pc2(decoded.mesh, o.output);
    std::printf("wrote     %s: %zu PC2 samples (positions only: PC2 holds no triangles)\n", o.output.c_str(),
                decoded.mesh.frames.size());
  } else {
    (format == "off" ? write_off_folder : write_obj_folder)(decoded.mesh, o.output);
    std::printf("wrote     %s: 1.%s .. %zu.%s\n", o.output.c_str(), format.c_str(), decoded.mesh.frames.size(),
                format.c_str());
  }
  return kExitOk;
}

}  // namespace

void add_decode_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<DecodeOptions>();
  CLI::App* cmd = app.add_subcommand("decode", "Decode a famc stream with the C model (golden) decoder");
  cmd->add_option("input", o->input, "famc stream")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "Output folder (obj, off: 1.obj .. N.obj) or .pc2 file")->required();
  cmd->add_option("--format", o->format, "obj, off or pc2; default: pc2 when the output ends in .pc2, else obj")
      ->check(CLI::IsMember({"obj", "off", "pc2"}));
  cmd->add_option("--threads", o->threads, "Decode the segments on N threads (default: 0, every core)");
  cmd->add_flag("--md5", o->md5,
                "Also print the md5 of the decoded positions as the conformance suite's output.md5 takes it "
                "(frame-major, coded vertex order, u16 little-endian)");
  cmd->callback([o, &exit_code] { exit_code = run_command([&] { return run_decode(*o); }); });
}

}  // namespace famc::cli
