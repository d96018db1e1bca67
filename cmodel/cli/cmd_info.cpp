// `famc info`: a stream's header fields and the bytes of each of its parts, from the section byte
// counts and each segment header's first bins (the quantisation steps) alone (nothing else is entropy
// decoded, so it is fast on any stream and says nothing about whether the sections decode: `famc
// decode` does). A damaged stream gets its header and the
// sections before the damage, then where the byte counts stop adding up (exit 3).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "common/binarization.h"
#include "common/cabac_decoder.h"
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

// A coder2/coder3 segment's quantisation: the three steps of its header (docs/bitstream.md,
// "Segment": n_frames_minus1 FL(6), log2_dct_length FL(3), then step_d, step_b, step_residual FL(24),
// all bypass bins, the section's first), and the quality q they stand for: the rate-distortion
// encoder's residual step is nearbyint(2^(G + 3 - q) * sqrt(2 / n)) for a segment of n frames
// (enc/rate_distortion.h), so q = G + 3 - log2(step_residual * sqrt(n / 2)), the q `famc encode`
// reports (its "quality", whether Q gave it or a --kg / --rmse / --max-error search chose it), within
// the step's rounding: about 0.72 / step_residual. Read from the section's first bytes only.
struct SegmentQuant {
  bool read = false;  // the header's bins decoded
  uint32_t frames = 0, step[3] = {0, 0, 0};
  double quality = 0;
};

SegmentQuant segment_quant(const std::string& path, const StreamInfo& info, uint32_t s) {
  SegmentQuant q;
  const EntropyCoder coder = info.header.entropy_coder;
  if (coder != EntropyCoder::coder2 && coder != EntropyCoder::coder3) return q;  // their own segment syntax
  uint8_t bytes[32] = {};  // 81 bins and the engine's start: at most 12 bytes
  const size_t n = std::min<size_t>(sizeof bytes, info.segment_bytes[s]);
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw IoError("cannot open " + path);
  const bool got = std::fseek(f, static_cast<long>(info.segment_offsets[s] + 4), SEEK_SET) == 0 &&
                   std::fread(bytes, 1, n, f) == n;
  std::fclose(f);
  if (!got) throw IoError("cannot read " + path);
  CabacDecoder dec(bytes, n);
  q.frames = decode_fl(dec, BinContexts::bypass(), 6) + 1;
  decode_fl(dec, BinContexts::bypass(), 3);  // log2_dct_length
  for (uint32_t& step : q.step) step = decode_fl(dec, BinContexts::bypass(), 24);
  q.read = dec.ok() && q.step[2] > 0;
  if (q.read) q.quality = info.header.grid_bits + 3 - std::log2(q.step[2] * std::sqrt(q.frames / 2.0));
  return q;
}

void print_segments(const StreamInfo& info, const std::vector<SegmentQuant>& quant) {
  const StreamHeader& h = info.header;
  report("segment   P frames          bytes (payload)      at byte     step_d     step_b  step_res        q\n");
  for (uint32_t s = 0; s < info.segment_bytes.size(); ++s) {
    report("%7u   %7u..%-7u %12u %12llu", s, 1 + s * h.segment_frames, last_frame(h, s), info.segment_bytes[s],
           static_cast<unsigned long long>(info.segment_offsets[s]));
    const SegmentQuant& q = quant[s];
    if (q.read) report(" %10u %10u %9u %8.3f\n", q.step[0], q.step[1], q.step[2], q.quality);
    else report(" %10s %10s %9s %8s\n", "-", "-", "-", "-");
  }
  // The stream's quality: the first segment's (every segment of the rate-distortion encoder has the same q).
  if (!quant.empty() && quant[0].read)
    report("quality   q %.3f (from segment 0's residual step; famc encode's \"quality\", Q + offset)\n",
           quant[0].quality);
}

Json segments_json(const StreamInfo& info, const std::vector<SegmentQuant>& quant) {
  Json list = Json::array();
  for (uint32_t s = 0; s < info.segment_bytes.size(); ++s) {
    const SegmentQuant& q = quant[s];
    list.push_back({{"index", s},
                    {"first_frame", 1 + s * info.header.segment_frames},
                    {"last_frame", last_frame(info.header, s)},
                    {"offset", info.segment_offsets[s]},
                    {"payload_bytes", info.segment_bytes[s]},
                    {"steps", q.read ? Json({{"d", q.step[0]}, {"b", q.step[1]}, {"residual", q.step[2]}}) : Json(nullptr)},
                    {"quality", q.read ? Json(q.quality) : Json(nullptr)}});
  }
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
    std::vector<SegmentQuant> quant;
    for (uint32_t s = 0; s < info.segment_bytes.size(); ++s) quant.push_back(segment_quant(o.stream, info, s));
    print_header(info.header);
    print_stream_parts(info);
    print_segments(info, quant);
    json.body()["parts"] = stream_parts_json(info);
    json.body()["segments"] = segments_json(info, quant);
    json.body()["quality"] = !quant.empty() && quant[0].read ? Json(quant[0].quality) : Json(nullptr);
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
