// famc info / trace / decode on reference streams (mpeg_ref.h).
#include "mpeg_ref.h"

#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

#include "errors.h"
#include "io/file_output.h"
#include "io/mesh_io.h"
#include "json_report.h"
#include "mpeg/ref_reconstruct.h"
#include "mpeg/ref_stream.h"
#include "mpeg/ref_writer.h"
#include "console.h"
#include "outputs.h"
#include "report.h"

namespace famc::cli {
namespace {

std::vector<uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open " + path);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IoError("cannot read " + path);
  return bytes;
}

mpeg::KeyFrame read_key(const std::string& path) {
  if (path.empty())
    throw UsageError("a reference stream's CABAC sections need its key frame: give --key-frame KEY.wrl (the "
                     "reference encoder's NAME FF.wrl)");
  check_input(path);
  mpeg::KeyFrame key;
  std::string error;
  if (!mpeg::read_vrml_key_frame(path, key, error)) throw UsageError(error);
  return key;
}

// A reference stream error: unsupported features are a usage matter (exit 2, naming the feature),
// the rest a decode error (exit 3) at its byte offset.
[[noreturn]] void throw_ref_error(const mpeg::RefStatus& st) {
  const std::string where = (st.where.empty() ? std::string() : st.where + ", ") + "byte " + std::to_string(st.offset);
  if (st.code == StatusCode::unsupported_version) throw UsageError(std::string(st.message) + " (" + where + ")");
  throw StreamError(Status{st.code, st.message, ErrorId::ok}, where);
}

Json block_json(const mpeg::ResidualBlock& b) {
  Json bands = Json::array();
  for (const auto& l : b.band)
    bands.push_back({{"first", l.first}, {"len", l.len}, {"bytes", l.section.bytes}, {"offset", l.section.data_offset},
                     {"golomb_k", l.golomb_k}, {"prefix_contexts", l.cutoff}});
  return {{"nbits", b.nbits}, {"fmax", {b.fmax[0], b.fmax[1], b.fmax[2]}}, {"max_layers", b.max_layers},
          {"layers", b.layers}, {"bands", bands}};
}

uint64_t block_bytes(const mpeg::ResidualBlock& b) {
  uint64_t n = b.nbits ? 27 : 1;
  for (const auto& l : b.band) n += 4 + l.section.bytes;
  return n;
}

void print_block(const char* name, const mpeg::ResidualBlock& b) {
  if (b.nbits == 0) {
    report("  %-15s nothing coded (nbits 0)\n", name);
    return;
  }
  report("  %-15s %8" PRIu64 " bytes, nbits %u, fmax (%.9g, %.9g, %.9g), bands %u of %u\n", name, block_bytes(b),
         unsigned{b.nbits}, double{b.fmax[0]}, double{b.fmax[1]}, double{b.fmax[2]}, unsigned{b.layers},
         unsigned{b.max_layers});
}

}  // namespace

bool is_mpeg_ref_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  uint8_t head[4] = {0, 0, 0, 0};
  if (!in.read(reinterpret_cast<char*>(head), 4)) return false;
  return mpeg::is_ref_stream(head, 4);
}

int run_mpeg_info(const std::string& stream, const std::string& key_frame, JsonReport& json) {
  check_input(stream);
  const std::vector<uint8_t> bytes = read_bytes(stream);
  mpeg::RefStream s;
  mpeg::RefStatus st;
  uint32_t vertices = 0;
  if (key_frame.empty()) {
    st = mpeg::read_ref_structure(bytes.data(), bytes.size(), s);
  } else {
    const mpeg::KeyFrame key = read_key(key_frame);
    vertices = key.num_vertices();
    st = mpeg::decode_ref_stream(bytes.data(), bytes.size(), vertices, s);
  }
  report("stream    %s: %zu bytes, MPEG-4 AFX reference FAMC stream (docs/mpeg_reference.md)\n", stream.c_str(),
         bytes.size());
  if (vertices) report("key frame %s: %u vertices\n", key_frame.c_str(), vertices);
  json.body()["stream"] = {{"path", stream}, {"bytes", bytes.size()}, {"format", "mpeg-ref"}};
  Json aus = Json::array();
  uint64_t frames = 0;
  for (size_t i = 0; i < s.aus.size(); ++i) {
    const mpeg::AccessUnit& au = s.aus[i];
    frames += au.frames();
    report("AU %zu     at byte %" PRIu64 ", %u bytes: %u frames (key frame + %u), transform %s, mask 0x%02x\n", i,
           au.offset, au.au_size, au.n_frames, au.frames(), mpeg::transform_name(au.transform()), unsigned{au.mask});
    print_block("global motion", au.global_motion);
    report("  %-15s %8u bytes, K %d\n", "partition", 8 + au.partition_section.bytes, au.clusters);
    print_block("affine motion", au.affine);
    uint64_t weighted = 0;
    for (uint8_t w : au.weighted) weighted += w;
    report("  %-15s %8u bytes, %u bit planes, range [%.9g, %.9g]%s\n", "weights", 13 + au.weight_section.bytes,
           unsigned{au.weight_bits}, double{au.weight_min}, double{au.weight_max},
           vertices ? (", " + std::to_string(weighted) + " weighted vertices").c_str() : "");
    print_block("coordinates", au.coords);
    aus.push_back({{"offset", au.offset},
                   {"au_size", au.au_size},
                   {"static_mesh_type", au.static_mesh_type},
                   {"mask", au.mask},
                   {"transform", mpeg::transform_name(au.transform())},
                   {"normal_prediction", au.normal_pred},
                   {"n_frames", au.n_frames},
                   {"global_motion", block_json(au.global_motion)},
                   {"clusters", au.clusters},
                   {"partition_bytes", au.partition_section.bytes},
                   {"affine", block_json(au.affine)},
                   {"weight_bits", au.weight_bits},
                   {"weight_bytes", au.weight_section.bytes},
                   {"coords", block_json(au.coords)}});
  }
  report("frames    %" PRIu64 " decoded frames in %zu AUs\n", frames, s.aus.size());
  json.body()["access_units"] = aus;
  json.body()["frames"] = frames;
  if (!st.ok()) {
    json.body()["damage"] = {{"offset", st.offset}, {"where", st.where}, {"message", st.message}};
    report("damaged   %s, byte %" PRIu64 ": %s\n", st.where.c_str(), st.offset, st.message);
    throw_ref_error(st);
  }
  json.body()["damage"] = nullptr;
  return kExitOk;
}

namespace {

class TextSink : public mpeg::RefSyntaxSink {
 public:
  explicit TextSink(bool bins) : bins_(bins) {}
  void element(uint64_t bit, const std::string& name, int64_t value) override {
    char line[64];
    std::snprintf(line, sizeof line, "%10" PRIu64 "  ", bit);
    text += line;
    text += name;
    std::snprintf(line, sizeof line, " = %" PRId64 "\n", value);
    text += line;
  }
  bool wants_bins() const override { return bins_; }
  void bin(uint64_t bit, const ContextModel* ctx, int b, uint16_t range, uint16_t offset) override {
    char line[128];
    if (ctx)
      std::snprintf(line, sizeof line, "%10" PRIu64 "    bin %d  ctx state %2u mps %u  range %3u offset %3u\n", bit, b,
                    unsigned{ctx->pStateIdx}, unsigned{ctx->valMPS}, unsigned{range}, unsigned{offset});
    else
      std::snprintf(line, sizeof line, "%10" PRIu64 "    bin %d  bypass              range %3u offset %3u\n", bit, b,
                    unsigned{range}, unsigned{offset});
    text += line;
  }
  std::string text;

 private:
  bool bins_;
};

}  // namespace

int run_mpeg_trace(const std::string& stream, const std::string& key_frame, const std::string& output, bool bins) {
  check_input(stream);
  refuse_output_over_input(output, {stream, key_frame});
  const mpeg::KeyFrame key = read_key(key_frame);
  const std::vector<uint8_t> bytes = read_bytes(stream);
  TextSink sink(bins);
  sink.text = "# famc trace of a reference FAMC stream: bit position, syntax element = value (docs/mpeg_reference.md)\n";
  mpeg::RefStream s;
  const mpeg::RefStatus st = mpeg::decode_ref_stream(bytes.data(), bytes.size(), key.num_vertices(), s, &sink);
  write_output_file(output, sink.text, false);
  if (!st.ok()) throw_ref_error(st);
  return kExitOk;
}

int run_mpeg_decode(const MpegDecodeOptions& o, JsonReport& json) {
  check_input(o.input);
  std::string format = o.format;
  if (format.empty())
    format = ends_with_ignoring_case(o.output, ".pc2") ? "pc2" : ends_with_ignoring_case(o.output, ".f32") ? "f32" : "obj";
  if (format == "raw") throw UsageError("--format raw is famc's grid output: a reference stream decodes to f32 (raw float32)");
  const bool folder = format == "obj" || format == "off";
  if (is_stdout(o.output) && folder) throw UsageError("-o - writes one file to standard output: give --format pc2 or f32");
  refuse_output_over_input(o.output, {o.input, o.key_frame});
  if (folder) check_folder_output(o.output, o.force);
  const mpeg::KeyFrame key = read_key(o.key_frame);
  const std::vector<uint8_t> bytes = read_bytes(o.input);
  mpeg::RefStream s;
  const mpeg::RefStatus st = mpeg::decode_ref_stream(bytes.data(), bytes.size(), key.num_vertices(), s);
  json.body()["stream"] = {{"path", o.input}, {"format", "mpeg-ref"}};
  if (!st.ok()) throw_ref_error(st);
  const auto mode = o.reconstruction == "reference" ? mpeg::RefReconstruction::reference : mpeg::RefReconstruction::fixed;
  std::vector<float> xyz;
  mpeg::reconstruct_ref_stream(s, key, mode, xyz);
  const uint32_t V = key.num_vertices();
  const size_t frames = xyz.size() / (size_t{V} * 3);
  report("decoded   %s: %u vertices, %zu triangles, %zu frames in %zu AUs (%s reconstruction)\n", o.input.c_str(), V,
         key.triangles.size(), frames, s.aus.size(), o.reconstruction.c_str());
  json.body()["decoded"] = {{"vertices", V}, {"triangles", key.triangles.size()}, {"frames", frames},
                            {"access_units", s.aus.size()}, {"reconstruction", o.reconstruction}};
  if (format == "f32") {
    write_output_file(o.output, std::string_view(reinterpret_cast<const char*>(xyz.data()), xyz.size() * sizeof(float)),
                      true);
    report("wrote     %s: %zu bytes, float32 x y z, frame-major, key frame vertex order\n", o.output.c_str(),
           xyz.size() * sizeof(float));
  } else {
    AnimatedMesh mesh;
    mesh.num_vertices = V;
    for (const auto& t : key.triangles) mesh.triangles.push_back({t[0], t[1], t[2]});
    mesh.frames.resize(frames, std::vector<Position>(V));
    for (size_t f = 0; f < frames; ++f)
      for (uint32_t v = 0; v < V; ++v)
        for (int c = 0; c < 3; ++c) mesh.frames[f][v][c] = xyz[(f * V + v) * 3 + c];
    if (format == "pc2") {
      write_output_file(o.output, pc2_bytes(mesh), true);
    } else {
      StagedFolder staged(o.output);
      (format == "off" ? write_off_folder : write_obj_folder)(mesh, staged.path());
      staged.commit();
    }
    report("wrote     %s (%s)\n", o.output.c_str(), format.c_str());
  }
  json.body()["output"] = {{"path", o.output}, {"format", format}, {"frames", frames}};
  return kExitOk;
}

int run_mpeg_encode(const AnimatedMesh& mesh, const std::string& output, const std::string& key_frame,
                    uint32_t frames_per_au, int coord_bits, JsonReport& json) {
  if (mesh.frames.size() < 2) throw UsageError("a reference stream needs a key frame and at least one more frame");
  if (coord_bits < 1 || coord_bits > 30) throw UsageError("--bits: a reference stream's qCoord is 1..30");
  if (is_stdout(output)) throw UsageError("--format mpeg-ref writes a stream and its key frame: give -o a file name");
  std::string key_path = key_frame;
  if (key_path.empty()) {
    const size_t dot = output.find_last_of('.'), slash = output.find_last_of('/');
    key_path = (dot != std::string::npos && (slash == std::string::npos || dot > slash) ? output.substr(0, dot) : output) +
               "FF.wrl";
  }
  mpeg::KeyFrame key;
  for (const Position& p : mesh.frames[0])
    for (double x : p) key.xyz.push_back(static_cast<float>(x));
  for (const Triangle& t : mesh.triangles) key.triangles.push_back({t[0], t[1], t[2]});
  std::vector<std::vector<float>> frames;
  for (size_t f = 1; f < mesh.frames.size(); ++f) {
    frames.emplace_back();
    for (const Position& p : mesh.frames[f])
      for (double x : p) frames.back().push_back(static_cast<float>(x));
  }
  mpeg::RefWriterOptions o;
  o.frames_per_au = frames_per_au;
  o.coord_bits = static_cast<uint8_t>(coord_bits);
  const std::vector<uint8_t> stream = mpeg::write_ref_stream(key, frames, o);
  write_output_file(key_path, mpeg::vrml_key_frame_text(key), false);
  write_output_file(output, std::string_view(reinterpret_cast<const char*>(stream.data()), stream.size()), true);
  const size_t aus = (frames.size() + frames_per_au - 1) / frames_per_au;
  report("wrote     %s: %zu bytes, a reference (MPEG-4 AFX) FAMC stream: %zu frames in %zu AUs, qCoord %d; key frame %s\n",
         output.c_str(), stream.size(), frames.size(), aus, coord_bits, key_path.c_str());
  json.body()["output"] = {{"path", output}, {"bytes", stream.size()}, {"format", "mpeg-ref"},
                           {"frames", frames.size()}, {"access_units", aus}, {"key_frame", key_path}};
  return kExitOk;
}

}  // namespace famc::cli
