// `famc info`: a stream's header fields and the bytes of each of its parts, from the section byte
// counts alone (nothing is entropy decoded, so it is fast on any stream and says nothing about
// whether the sections decode: `famc decode` does).
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "commands.h"
#include "errors.h"
#include "report.h"
#include "stream_file.h"

namespace famc::cli {
namespace {

float float_from_bits(uint32_t bits) {
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

void print_header(const StreamHeader& h) {
  std::printf("version   %u, entropy coder %u\n", unsigned{h.version}, static_cast<unsigned>(h.entropy_coder));
  std::printf("vertices  %u, triangles %u\n", h.num_vertices, h.num_triangles);
  std::printf("frames    %llu: I mesh + %u P frames\n", static_cast<unsigned long long>(h.num_p_frames) + 1,
              h.num_p_frames);
  std::printf("segments  %u, of up to %u P frames each\n", h.num_segments(), unsigned{h.segment_frames});
  std::printf("grid      %u bits, step %.9g, bbox min (%.9g, %.9g, %.9g)\n", unsigned{h.grid_bits},
              double{float_from_bits(h.grid_step_bits)}, double{float_from_bits(h.bbox_min_bits[0])},
              double{float_from_bits(h.bbox_min_bits[1])}, double{float_from_bits(h.bbox_min_bits[2])});
  std::printf("skinning  weight bits %u, f shift %u\n", unsigned{h.weight_bits}, unsigned{h.f_shift});
}

void print_segments(const StreamInfo& info) {
  const StreamHeader& h = info.header;
  std::printf("segment   P frames          bytes (payload)\n");
  for (uint32_t s = 0; s < info.segment_bytes.size(); ++s) {
    const uint32_t first = 1 + s * h.segment_frames;
    const uint32_t last = std::min(first + h.segment_frames - 1, h.num_p_frames);
    std::printf("%7u   %7u..%-7u %12u\n", s, first, last, info.segment_bytes[s]);
  }
}

int run_info(const std::string& path) {
  StreamInfo info;
  const Status st = read_stream_file_info(path, info);
  if (!st.ok()) throw StreamError(st);
  std::printf("stream    %s: %llu bytes\n", path.c_str(), static_cast<unsigned long long>(info.total_bytes));
  print_header(info.header);
  print_stream_parts(info);
  print_segments(info);
  return kExitOk;
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("info", "Show a famc stream's header and the size of each part");
  cmd->add_option("stream", *path, "famc stream")->required()->check(CLI::ExistingFile);
  cmd->callback([path, &exit_code] { exit_code = run_command([&] { return run_info(*path); }); });
}

}  // namespace famc::cli
