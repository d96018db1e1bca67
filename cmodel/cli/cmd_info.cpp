// `famc info`: a stream's header fields and the bytes of each of its parts, from the section byte
// counts alone (nothing is entropy decoded, so it is fast on any stream and says nothing about
// whether the sections decode: `famc decode` does). A damaged stream gets its header and the
// sections before the damage, then where the byte counts stop adding up (exit 3).
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "commands.h"
#include "console.h"
#include "errors.h"
#include "json_report.h"
#include "mpeg_ref.h"
#include "report.h"
#include "stream_file.h"

namespace famc::cli {
namespace {

struct InfoOptions {
  std::string stream, key_frame;
  bool json = false;
};

float float_from_bits(uint32_t bits) {
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

std::string hex32(uint32_t bits) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", bits);
  return buf;
}

uint32_t last_frame(const StreamHeader& h, uint32_t segment) {
  return std::min((segment + 1) * uint32_t{h.segment_frames}, h.num_p_frames);
}

void print_header(const StreamHeader& h) {
  report("version   %u, entropy coder %u\n", unsigned{h.version}, static_cast<unsigned>(h.entropy_coder));
  report("vertices  %u, triangles %u\n", h.num_vertices, h.num_triangles);
  report("frames    %llu: I mesh + %u P frames\n", static_cast<unsigned long long>(h.num_p_frames) + 1, h.num_p_frames);
  report("segments  %u, of up to %u P frames each\n", h.num_segments(), unsigned{h.segment_frames});
  report("grid      %u bits, step %.9g, bbox min (%.9g, %.9g, %.9g)\n", unsigned{h.grid_bits},
         double{float_from_bits(h.grid_step_bits)}, double{float_from_bits(h.bbox_min_bits[0])},
         double{float_from_bits(h.bbox_min_bits[1])}, double{float_from_bits(h.bbox_min_bits[2])});
  report("skinning  weight bits %u, f shift %u\n", unsigned{h.weight_bits}, unsigned{h.f_shift});
}

Json header_json(const StreamHeader& h) {
  Json bbox = Json::array(), bbox_bits = Json::array();
  for (uint32_t bits : h.bbox_min_bits) bbox.push_back(float_from_bits(bits)), bbox_bits.push_back(hex32(bits));
  return {{"version", h.version},
          {"entropy_coder", static_cast<int>(h.entropy_coder)},
          {"num_vertices", h.num_vertices},
          {"num_triangles", h.num_triangles},
          {"num_p_frames", h.num_p_frames},
          {"frames", uint64_t{h.num_p_frames} + 1},
          {"segment_frames", h.segment_frames},
          {"num_segments", h.num_segments()},
          {"grid_bits", h.grid_bits},
          {"grid_step", float_from_bits(h.grid_step_bits)},
          {"grid_step_bits", hex32(h.grid_step_bits)},
          {"bbox_min", bbox},
          {"bbox_min_bits", bbox_bits},
          {"weight_bits", h.weight_bits},
          {"f_shift", h.f_shift}};
}

void print_segments(const StreamInfo& info) {
  const StreamHeader& h = info.header;
  report("segment   P frames          bytes (payload)      at byte\n");
  for (uint32_t s = 0; s < info.segment_bytes.size(); ++s)
    report("%7u   %7u..%-7u %12u %12llu\n", s, 1 + s * h.segment_frames, last_frame(h, s), info.segment_bytes[s],
           static_cast<unsigned long long>(info.segment_offsets[s]));
}

Json segments_json(const StreamInfo& info) {
  Json list = Json::array();
  for (uint32_t s = 0; s < info.segment_bytes.size(); ++s)
    list.push_back({{"index", s},
                    {"first_frame", 1 + s * info.header.segment_frames},
                    {"last_frame", last_frame(info.header, s)},
                    {"offset", info.segment_offsets[s]},
                    {"payload_bytes", info.segment_bytes[s]}});
  return list;
}

int run_info(const InfoOptions& o, JsonReport& json) {
  check_input(o.stream);
  if (is_mpeg_ref_file(o.stream)) return run_mpeg_info(o.stream, o.key_frame, json);
  StreamInfo info;
  const Status st = read_stream_file_info(o.stream, info);
  const bool header_valid = st.ok() || info.damage.part != StreamPart::header;
  report("stream    %s: %llu bytes\n", o.stream.c_str(), static_cast<unsigned long long>(info.total_bytes));
  json.body()["stream"] = {{"path", o.stream}, {"bytes", info.total_bytes}};
  json.body()["header"] = header_valid ? header_json(info.header) : Json(nullptr);
  if (header_valid) {
    print_header(info.header);
    print_stream_parts(info);
    print_segments(info);
    json.body()["parts"] = stream_parts_json(info);
    json.body()["segments"] = segments_json(info);
  }
  json.body()["damage"] = damage_json(info.damage, info.header);
  if (!st.ok()) {
    report("damaged   %s: %s: %s\n", describe_damage(info.damage, info.header).c_str(), status_code_name(st.code),
           st.message);
    throw_stream_error(info.damage, info.header);
  }
  return kExitOk;
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand("info", "Show a famc stream's header, the size of each part and where it is damaged");
  cmd->add_option("STREAM", o->stream, "famc stream")->required();
  cmd->add_option("--key-frame", o->key_frame,
                  "A reference (MPEG-4 AFX) stream's key frame, VRML: also decode its CABAC sections (docs/mpeg_reference.md)");
  add_json_flag(cmd, o->json);
  cmd->callback([o, &exit_code] {
    JsonReport json("info", o->json);
    exit_code = run_command([&] { return run_info(*o, json); }, &json);
  });
}

}  // namespace famc::cli
