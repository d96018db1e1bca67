// Test helpers for the famc HLS model: decode a stream with the golden C model (famc::decode_stream,
// with its DecoderObserver for the stage events) and with the HLS model (plain C++ build, with its
// Probe), and report the first divergence field by field and stage by stage.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdlib>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "synthetic.h"
#include "test_corpus.h"
#include "common/stream_format.h"
#include "dec/decoder.h"
#include "enc/encoder.h"
#include "famc_hls_output.h"

namespace famc_hls_test {

using famc_hls::Decoded;

// ---- the golden decoder ---------------------------------------------------------------------------

struct RowRecord {
  uint32_t segment, array, row, p, f, N, n;
  std::vector<int64_t> levels, coeffs, samples;  // coeffs/samples empty when dequantisation failed
};

struct StageLog {
  std::vector<famc::BinEvent> bins;
  std::vector<RowRecord> rows;
  std::vector<famc::VertexEvent> vertices;
};

struct Reference {
  famc::Status status;
  Decoded out;  // the C model's output in the HLS dump layout (code, V, T, F, G, perm, tri, pos)
  StageLog stages;
};

class ReferenceSink final : public famc::DecoderSink, public famc::DecoderObserver {
 public:
  ReferenceSink(Reference& r, bool stages) : r_(r), stages_(stages) {}
  void on_header(const famc::StreamHeader& h) override {
    Decoded& d = r_.out;
    d.have_header = true;
    d.V = h.num_vertices, d.T = h.num_triangles, d.F = h.num_p_frames, d.G = h.grid_bits;
    d.perm.assign(d.V, 0);
    d.tri.assign(d.T, {0, 0, 0});
    d.pos.assign(size_t{d.V} * 3, 0);  // frame 0; segments append theirs (the header may declare 2^20 frames)
  }
  void on_imesh(const famc::ImeshOutput& im) override {
    Decoded& d = r_.out;
    for (size_t c = 0; c < im.coded_to_original.size(); ++c) d.perm[c] = im.coded_to_original[c];
    for (size_t t = 0; t < im.triangles.size(); ++t) d.tri[t] = im.triangles[t];
    for (size_t c = 0; c < im.positions.size(); ++c)
      for (int a = 0; a < 3; ++a) d.pos[c * 3 + a] = im.positions[c][a];
  }
  void on_segment(const famc::SegmentOutput& s) override {
    Decoded& d = r_.out;
    d.pos.resize(size_t{s.first_frame + s.num_frames} * d.V * 3);
    for (uint32_t t = 0; t < s.num_frames; ++t)
      for (uint32_t v = 0; v < d.V; ++v)
        for (int a = 0; a < 3; ++a)
          d.pos[(size_t{s.first_frame + t} * d.V + v) * 3 + a] = s.positions[size_t{t} * d.V + v][a];
  }
  void on_bin(const famc::BinEvent& e) override {
    if (stages_) r_.stages.bins.push_back(e);
  }
  void on_row(const famc::RowEvent& e) override {
    if (!stages_) return;
    RowRecord r{e.segment, static_cast<uint32_t>(e.array), e.row, e.p, e.f, e.length, e.outputs, {}, {}, {}};
    r.levels.assign(e.levels, e.levels + e.length);
    if (e.coeffs) r.coeffs.assign(e.coeffs, e.coeffs + e.length);
    if (e.samples) r.samples.assign(e.samples, e.samples + e.outputs);
    r_.stages.rows.push_back(std::move(r));
  }
  void on_vertex(const famc::VertexEvent& e) override {
    if (stages_) r_.stages.vertices.push_back(e);
  }

 private:
  Reference& r_;
  bool stages_;
};

inline Reference decode_reference(const std::vector<uint8_t>& stream, bool stages) {
  Reference r;
  ReferenceSink sink(r, stages);
  famc::MemoryByteSource src(stream.data(), stream.size());
  r.status = famc::decode_stream(src, sink, stages ? &sink : nullptr);
  r.out.code = static_cast<uint32_t>(r.status.code);
  return r;
}

// ---- the HLS model ----------------------------------------------------------------------------------

// Compares every stage event with the reference log as it happens; keeps the first divergence.
class StageChecker final : public famc_hls::Probe {
 public:
  explicit StageChecker(const StageLog& ref) : ref_(ref) {}
  void on_bin(const famc_hls::ProbeBin& b) override {
    if (!first_.empty()) return;
    if (bi_ >= ref_.bins.size()) return fail("bin", bi_, "the HLS model decodes more bins than the C model");
    const famc::BinEvent& e = ref_.bins[bi_];
    std::ostringstream o;
    if (static_cast<unsigned>(e.kind) != b.kind) o << "kind " << unsigned(b.kind) << " vs " << unsigned(e.kind);
    else if (e.ctx != b.ctx) o << "context " << b.ctx << " vs " << e.ctx;
    else if (e.bin != b.bin) o << "value " << unsigned(b.bin) << " vs " << unsigned(e.bin);
    else if (e.state_before != b.state_before || e.mps_before != b.mps_before || e.state_after != b.state_after ||
             e.mps_after != b.mps_after)
      o << "context state " << unsigned(b.state_before) << "/" << unsigned(b.mps_before) << "->"
        << unsigned(b.state_after) << "/" << unsigned(b.mps_after) << " vs " << unsigned(e.state_before) << "/"
        << unsigned(e.mps_before) << "->" << unsigned(e.state_after) << "/" << unsigned(e.mps_after);
    else if (e.range != b.range || e.offset != b.offset)
      o << "codIRange/codIOffset " << b.range << "/" << b.offset << " vs " << e.range << "/" << e.offset;
    else if (e.bit_position != b.bit_position)
      o << "bit position " << b.bit_position << " vs " << e.bit_position;
    if (!o.str().empty()) fail("bin", bi_, o.str());
    ++bi_;
  }
  void on_levels(unsigned segment, unsigned array, unsigned row, unsigned p, unsigned f, unsigned N, const int64_t* lv) override {
    if (!first_.empty()) return;
    if (li_ >= ref_.rows.size()) return fail("row levels", li_, "more rows than the C model");
    const RowRecord& r = ref_.rows[li_];
    std::ostringstream o;
    if (r.segment != segment || r.array != array || r.row != row)
      o << "segment/array/row " << segment << "/" << array << "/" << row << " vs " << r.segment << "/" << r.array << "/" << r.row;
    else if (r.p != p || (p > 0 && r.f != f)) o << "p, f " << p << ", " << f << " vs " << r.p << ", " << r.f;
    else if (r.N != N) o << "length " << N << " vs " << r.N;
    else
      for (unsigned k = 0; k < N; ++k)
        if (r.levels[k] != lv[k]) {
          o << "level[" << k << "] " << lv[k] << " vs " << r.levels[k];
          break;
        }
    if (!o.str().empty()) fail("row levels", li_, o.str() + where(r));
    ++li_;
  }
  void on_idct(unsigned segment, unsigned array, unsigned row, unsigned N, unsigned n, const int64_t* cf, const int64_t* sm) override {
    if (!first_.empty()) return;
    if (ci_ >= ref_.rows.size()) return fail("row idct", ci_, "more rows than the C model");
    const RowRecord& r = ref_.rows[ci_];
    std::ostringstream o;
    if (r.segment != segment || r.array != array || r.row != row)
      o << "segment/array/row " << segment << "/" << array << "/" << row << " vs " << r.segment << "/" << r.array << "/" << r.row;
    else if (r.coeffs.size() != N) o << "the C model rejected this row's coefficients";
    else if (r.n != n) o << "outputs " << n << " vs " << r.n;
    else {
      for (unsigned k = 0; k < N && o.str().empty(); ++k)
        if (r.coeffs[k] != cf[k]) o << "coefficient[" << k << "] " << cf[k] << " vs " << r.coeffs[k];
      for (unsigned t = 0; t < n && o.str().empty(); ++t)
        if (r.samples[t] != sm[t]) o << "inverse DCT output[" << t << "] " << sm[t] << " vs " << r.samples[t];
    }
    if (!o.str().empty()) fail("row idct", ci_, o.str() + where(r));
    ++ci_;
  }
  void on_vertex(unsigned segment, unsigned vertex, unsigned frame, const int64_t* pred, const int64_t* res, const uint16_t* pos) override {
    if (!first_.empty()) return;
    if (vi_ >= ref_.vertices.size()) return fail("vertex", vi_, "more vertex frames than the C model");
    const famc::VertexEvent& e = ref_.vertices[vi_];
    std::ostringstream o;
    if (e.segment != segment || e.vertex != vertex || e.frame != frame) o << "vertex/frame " << vertex << "/" << frame << " vs " << e.vertex << "/" << e.frame;
    for (int a = 0; a < 3 && o.str().empty(); ++a) {
      if (e.prediction[a] != pred[a]) o << "prediction[" << "xyz"[a] << "] " << pred[a] << " vs " << e.prediction[a];
      else if (e.residual[a] != res[a]) o << "residual[" << "xyz"[a] << "] " << res[a] << " vs " << e.residual[a];
      else if (e.position[a] != pos[a]) o << "position[" << "xyz"[a] << "] " << pos[a] << " vs " << e.position[a];
    }
    if (!o.str().empty()) {
      std::ostringstream w;
      w << " (vertex " << e.vertex << ", frame " << e.frame << ")";
      fail("vertex", vi_, o.str() + w.str());
    }
    ++vi_;
  }
  // Empty when every stage agreed and nothing is missing.
  std::string result() const {
    if (!first_.empty()) return first_;
    std::ostringstream o;
    if (bi_ != ref_.bins.size()) o << "bins: " << bi_ << " decoded, the C model decoded " << ref_.bins.size();
    else if (li_ != ref_.rows.size() || ci_ != ref_.rows.size())
      o << "rows: " << li_ << "/" << ci_ << " decoded, the C model decoded " << ref_.rows.size();
    else if (vi_ != ref_.vertices.size())
      o << "vertex frames: " << vi_ << " decoded, the C model decoded " << ref_.vertices.size();
    return o.str();
  }
  size_t bins() const { return bi_; }
  size_t rows() const { return li_; }
  size_t vertex_frames() const { return vi_; }

 private:
  static std::string where(const RowRecord& r) {
    std::ostringstream o;
    o << " (segment " << r.segment << ", array " << r.array << ", row " << r.row << ")";
    return o.str();
  }
  void fail(const char* stage, size_t i, const std::string& what) {
    std::ostringstream o;
    o << "first divergence at " << stage << " #" << i << ": " << what << " (HLS vs C model)";
    first_ = o.str();
  }
  const StageLog& ref_;
  size_t bi_ = 0, li_ = 0, ci_ = 0, vi_ = 0;
  std::string first_;
};

inline famc_hls::Decoder& shared_decoder() {
  static std::unique_ptr<famc_hls::Decoder> d = std::make_unique<famc_hls::Decoder>();
  return *d;
}

struct HlsRun {
  Decoded out;
  famc_hls::DecodeReport report;
  std::string stage_divergence;  // with a reference: empty when every stage agreed
};

inline HlsRun decode_hls(const std::vector<uint8_t>& stream, famc_hls::Depths depths = famc_hls::Depths::standard,
                         const StageLog* stages = nullptr, uint64_t max_cycles = 0) {
  HlsRun r;
  famc_hls::Collector sink(r.out);
  famc_hls::Decoder& dec = shared_decoder();
  std::unique_ptr<StageChecker> checker;
  if (stages) checker = std::make_unique<StageChecker>(*stages);
  dec.set_probe(checker.get());
  r.report = dec.decode(stream.data(), stream.size(), sink, depths, max_cycles);
  dec.set_probe(nullptr);
  r.out.code = static_cast<uint32_t>(r.report.status.code);
  r.out.cycles = r.report.cycles;
  if (checker) r.stage_divergence = checker->result();
  return r;
}

// The status the HLS model must give for a (possibly corrupted) stream: the C model's, except where
// this decoder's limits differ from the C model's (bitstream versions other than kBitstreamVersion,
// coders other than 2 and 3, the hardware profile). The header's fields are checked once all its bytes
// are there, the version first (hls/famc_hls_stream_header.h), so a header cut short is truncated
// whatever its version and entropy_coder say.
inline uint32_t expected_code(const std::vector<uint8_t>& s, const Reference& ref) {
  famc::MemoryByteSource src(s.data(), s.size());
  famc::StreamHeader h;
  if (s.size() >= famc::kStreamHeaderBytes && s[0] == 'F' && s[1] == 'A' && s[2] == 'M' && s[3] == 'C' &&
      (s[4] != famc::kBitstreamVersion || s[5] < 2))
    return famc_hls::to_word(famc::StatusCode::unsupported_version);  // version 2, nary and coder1: C model only
  if (famc::read_stream_header(src, h).ok() &&
      (h.num_vertices > famc_hls::kMaxVertices || h.num_triangles > famc_hls::kMaxTriangles))
    return famc_hls::to_word(famc::StatusCode::hw_limit);
  return static_cast<uint32_t>(ref.status.code);
}

// ---- comparison ------------------------------------------------------------------------------------

// Empty when the two outputs agree field by field (status code; on success header fields, vertex
// order, triangles and every position), else the first difference.
inline std::string first_divergence(const Decoded& cm, const Decoded& hls) {
  std::ostringstream o;
  if (cm.code != hls.code) {
    o << "status " << famc_hls::status_code_name(hls.code) << " (" << famc_hls::error_message(hls.error)
      << "), C model " << famc_hls::status_code_name(cm.code);
    return o.str();
  }
  if (cm.code != 0) return {};
  if (!hls.protocol_error.empty()) return "output protocol: " + hls.protocol_error;
  if (cm.V != hls.V || cm.T != hls.T || cm.F != hls.F || cm.G != hls.G) {
    o << "header V/T/F/G " << hls.V << "/" << hls.T << "/" << hls.F << "/" << hls.G << " vs " << cm.V << "/" << cm.T
      << "/" << cm.F << "/" << cm.G;
    return o.str();
  }
  for (uint32_t c = 0; c < cm.V; ++c)
    if (cm.perm[c] != hls.perm[c]) {
      o << "coded_to_original[" << c << "] " << hls.perm[c] << " vs " << cm.perm[c];
      return o.str();
    }
  for (uint32_t t = 0; t < cm.T; ++t)
    for (int j = 0; j < 3; ++j)
      if (cm.tri[t][j] != hls.tri[t][j]) {
        o << "triangle " << t << " corner " << j << ": " << hls.tri[t][j] << " vs " << cm.tri[t][j];
        return o.str();
      }
  const uint64_t expected_words = uint64_t{cm.F + 1} * cm.V;
  if (hls.pos_words != expected_words) {
    o << hls.pos_words << " position words, expected " << expected_words;
    return o.str();
  }
  for (uint32_t f = 0; f <= cm.F; ++f)
    for (uint32_t v = 0; v < cm.V; ++v)
      for (int a = 0; a < 3; ++a) {
        const size_t i = (size_t{f} * cm.V + v) * 3 + a;
        if (cm.pos[i] != hls.pos[i]) {
          o << "frame " << f << ", vertex " << v << ", axis " << "xyz"[a] << ": " << hls.pos[i] << " vs " << cm.pos[i];
          return o.str();
        }
      }
  return {};
}

// ---- streams -----------------------------------------------------------------------------------------

using famc::test::frozen_streams;
using famc::test::read_file;
using FrozenStream = famc::test::NamedStream;

struct SyntheticCase {
  const char* name;
  uint32_t nx, ny, frames;
  famc::EncoderConfig cfg;
};

// Small animations encoded on the fly, chosen to reach the corners of the syntax: one and many
// clusters, DCT lengths 1 .. 64, short last segments, f_shift 0 .. 5, weight bits 1 .. 12, grid bits
// 4 .. 16, vertex permutation, no P frame at all, coder2 and coder3.
inline std::vector<SyntheticCase> synthetic_cases() {
  std::vector<SyntheticCase> v;
  famc::EncoderConfig a;
  a.clusters = 3, a.segment_frames = 4, a.quant_bits = 8, a.reorder_vertices = true, a.coder = famc::EntropyCoder::coder2;
  v.push_back({"k3_seg4_reorder_coder2", 7, 5, 14, a});
  famc::EncoderConfig b;
  b.clusters = 1, b.segment_frames = 64, b.quant_bits = 10, b.coder = famc::EntropyCoder::coder3;
  v.push_back({"k1_dct64_short_last_coder3", 6, 4, 70, b});
  famc::EncoderConfig c;
  c.clusters = 8, c.segment_frames = 1, c.quant_bits = 16, c.affine_bits = 16, c.f_shift = 0, c.max_p = 32,
  c.weight_bits = 12, c.coder = famc::EntropyCoder::coder2;
  v.push_back({"k8_dct1_q16_w12", 8, 6, 5, c});
  famc::EncoderConfig d;
  d.clusters = 4, d.segment_frames = 16, d.quant_bits = 4, d.affine_bits = 4, d.grid_bits = 4, d.weight_bits = 1,
  d.f_shift = 5, d.coder = famc::EntropyCoder::coder3;
  v.push_back({"k4_g4_w1_b5_q4", 6, 6, 18, d});
  famc::EncoderConfig e;
  e.clusters = 12, e.segment_frames = 8, e.quant_bits = 12, e.reorder_vertices = true, e.f_shift = 1,
  e.coder = famc::EntropyCoder::coder3;
  v.push_back({"k12_seg8_reorder", 10, 8, 20, e});
  famc::EncoderConfig f;
  f.clusters = 2, f.segment_frames = 32, f.coder = famc::EntropyCoder::coder2;
  v.push_back({"tiny_2x2_one_p_frame", 2, 2, 2, f});
  famc::EncoderConfig g;
  g.clusters = 1, g.coder = famc::EntropyCoder::coder2;
  v.push_back({"imesh_only", 4, 3, 1, g});
  return v;
}

inline std::vector<uint8_t> encode(const SyntheticCase& c) {
  return famc::encode_animation(famc::test::synthetic_animation(c.nx, c.ny, c.frames), c.cfg).stream;
}

// The small stream of the robustness tests (tests/dec/test_stream_robustness.cpp uses the same one).
inline std::vector<uint8_t> robustness_stream() {
  famc::EncoderConfig cfg;
  cfg.clusters = 3;
  cfg.segment_frames = 4;
  cfg.quant_bits = 8;
  cfg.reorder_vertices = true;
  cfg.coder = famc::EntropyCoder::coder2;
  return famc::encode_animation(famc::test::synthetic_animation(7, 5, 14), cfg).stream;
}

// ---- the testbench tools ---------------------------------------------------------------------------

// One run of a testbench tool (famc_hls_run, famc_hls_sc, famc_rtl_run, famc_rtl_fuzz): `command` is
// run by the shell with stdout and stderr kept apart in files beside `log` (a path prefix).
struct ToolRun {
  int code = -1;  // the exit code, -1 when killed by a signal
  std::string out, err;
};

// The tool tests' inputs in the fresh folder `dir`: good.famc (robustness_stream()), cut.famc (its
// first half, which does not decode) and the log prefix for run_tool.
struct ToolInputs {
  std::vector<uint8_t> whole;
  std::string good, cut, log;
};

inline ToolInputs tool_inputs(const std::filesystem::path& dir) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ToolInputs t{robustness_stream(), (dir / "good.famc").string(), (dir / "cut.famc").string(), (dir / "log").string()};
  const auto* bytes = reinterpret_cast<const char*>(t.whole.data());
  std::ofstream(t.good, std::ios::binary).write(bytes, static_cast<std::streamsize>(t.whole.size()));
  std::ofstream(t.cut, std::ios::binary).write(bytes, static_cast<std::streamsize>(t.whole.size() / 2));
  return t;
}

inline ToolRun run_tool(const std::string& command, const std::string& log) {
  const int status = std::system((command + " >" + log + ".out 2>" + log + ".err").c_str());
  ToolRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const std::vector<uint8_t> out = read_file(log + ".out"), err = read_file(log + ".err");
  r.out.assign(out.begin(), out.end());
  r.err.assign(err.begin(), err.end());
  return r;
}

}  // namespace famc_hls_test
