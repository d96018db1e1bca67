// rd_eval: rate-distortion of famc against what a user would otherwise do with an animated mesh
// (each frame compressed on its own with Draco, or with meshoptimizer's vertex codec plus zstd), on the
// shared sequences or any folder of frames, all measured in the same run on the same input, and
// compared with the MPEG-4 AFX FAMC reference anchors of ../shared/anchors/README.md. A plain program
// that prints Markdown tables; not part of the test suite. bench/plot_rd.sh turns its output into one
// PNG per sequence.
//
// What is measured (docs/results.md, "Rate-distortion against per-frame Draco and meshoptimizer"):
// * famc: encode_animation, one curve per --curves entry, each over its Q list:
//     default        the default EncoderConfig (rate-distortion decisions, K chosen by rate)
//     K<k>           the same with K fixed to k
//     K<k>-rounding  K fixed, RDOQ off (residual coefficients rounded): RDOQ's gain alone
//     fixed-K<k>     the fixed rules (rate_distortion = false: steps from the largest coefficient,
//                    rounding), the encoder of earlier results and of the conformance suite
//   and, with --targets, the target-quality mode (encode_to_target, KG targets) on the default
//   settings. Rate: the segments only (P frames, each segment with its 4-byte byte count) over V x P
//   frames, as the anchors count the reference; and the whole stream over V x all frames. Distortion:
//   KG error (io/metrics.h) of the reconstruction, mapped to floats with grid_frames_to_mesh, against
//   the input, over all frames. Every stream is also decoded with the golden decoder and checked bit
//   for bit.
// * Draco 1.5.5 (libdraco): every frame a draco::Mesh of its own (positions and the triangle list),
//   draco::Encoder with speed 0 (= draco_encoder -cl 10) and position quantization at b bits, in two
//   variants: the frame's own bounding box (what draco_encoder -qp b does) and the sequence's bounding
//   box (explicit quantization, the grid meshopt uses). Rate: all encoded bytes (connectivity in every
//   frame) over V x all frames. Every frame is decoded back; Edgebreaker reorders the vertices, so
//   each input vertex is matched to the nearest decoded point (the nearest grid point is its own
//   decoded position, so this measures the exact error, ties aside).
// * meshoptimizer 0.18 + zstd: positions quantised to the sequence's bounding box at b bits (cubic
//   grid, step = largest extent / (2^b - 1)), stored as uint16 x 3 + 2 bytes of padding (8-byte
//   vertices), meshopt_encodeVertexBuffer per frame, then ZSTD_compress level 19 per frame; the first
//   frame's index buffer is coded once with meshopt_encodeIndexBuffer and counted once. Every frame is
//   decompressed and decoded back and dequantised.
#include <meshoptimizer.h>
#include <zstd.h>

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "codec/codec.h"
#include "common/byte_source.h"
#include "enc/encoder.h"
#include "enc/target_quality.h"
#include "io/mesh_io.h"
#include "io/metrics.h"

#ifndef FAMC_RD_DATA_DIR
#define FAMC_RD_DATA_DIR ""
#endif

namespace famc {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// ---------------------------------------------------------------------------------------------
// Sequences and the MPEG reference anchors (../shared/anchors/README.md, transcribed verbatim)

struct Sequence {
  const char* name;
  const char* folder;  // inside <data>/<name>/
};
const Sequence kSequences[] = {
    {"chicken", "chickenCrossing"}, {"cow", "pcow"},           {"dance", "pdance"},
    {"horse-gallop", "horse-gallop"}, {"horse-collapse", "horse-collapse"},
};

struct AnchorPoint {
  int q;
  double bpvf, kg;
};
struct AnchorCurve {
  const char* sequence;
  const char* config;  // "K1" or "K16"
  std::vector<AnchorPoint> points;
};
const std::vector<AnchorCurve>& reference_anchors() {
  static const std::vector<AnchorCurve> kAnchors = {
      {"chicken", "K1", {{6, 0.96, 2.03}, {8, 2.24, 0.652}, {10, 4.65, 0.188}, {12, 8.35, 0.050}, {14, 13.1, 0.0128}}},
      {"chicken", "K16", {{4, 1.32, 1.39}, {6, 2.21, 0.490}, {8, 4.33, 0.161}, {10, 7.71, 0.044}, {12, 12.4, 0.011}}},
      {"dance", "K1", {{6, 1.38, 1.14}, {8, 3.14, 0.374}, {10, 6.21, 0.111}, {12, 10.5, 0.028}, {14, 15.6, 0.0071}}},
      {"dance", "K16", {{4, 1.27, 0.443}, {6, 2.50, 0.163}, {8, 5.04, 0.052}, {10, 9.02, 0.013}}},
      {"cow", "K1", {{6, 2.78, 1.26}, {8, 6.31, 0.374}, {10, 11.3, 0.096}, {12, 16.8, 0.024}}},
      {"cow", "K16", {{4, 2.53, 0.617}, {6, 5.63, 0.206}, {8, 10.3, 0.055}, {10, 16.0, 0.0137}}},
      {"horse-gallop", "K1", {{6, 1.58, 1.68}, {8, 3.59, 0.463}, {10, 6.74, 0.118}, {12, 10.8, 0.0295}}},
      {"horse-gallop", "K16", {{4, 1.12, 0.559}, {6, 2.35, 0.177}, {8, 4.56, 0.049}, {10, 7.64, 0.0124}}},
      {"horse-collapse", "K1", {{6, 0.99, 0.603}, {8, 2.31, 0.202}, {10, 4.83, 0.0634}, {12, 8.58, 0.0178}}},
      {"horse-collapse", "K16", {{4, 1.36, 0.640}, {6, 2.34, 0.228}, {8, 4.51, 0.0751}, {10, 7.92, 0.0217}}},
  };
  return kAnchors;
}

// The anchors of the 11-frame cuts (the first 11 frames; "Short animations" in the anchors README):
// the reference's K1 bytes at KG, as bpvf over V x 10 P frames.
const std::vector<AnchorCurve>& cut_anchors() {
  auto curve = [](const char* seq, double vertices, std::vector<std::array<double, 3>> q_bytes_kg) {
    AnchorCurve c{seq, "K1", {}};
    for (const auto& p : q_bytes_kg) c.points.push_back({int(p[0]), 8.0 * p[1] / (vertices * 10), p[2]});
    return c;
  };
  static const std::vector<AnchorCurve> kCuts = {
      curve("cow", 2904, {{4, 6401, 2.632}, {6, 15317, 0.8031}, {8, 31413, 0.2245}, {10, 53286, 0.05656},
                          {12, 78112, 0.01404}, {14, 102929, 0.003519}}),
      curve("horse-gallop", 8431, {{4, 17488, 3.638}, {6, 41492, 1.104}, {8, 80608, 0.2973}, {10, 137183, 0.07388},
                                   {12, 205558, 0.01851}, {14, 276340, 0.004607}}),
  };
  return kCuts;
}

// The reference curves of a run: the 11-frame cuts' with --frames=11, else the whole sequences'.
const std::vector<AnchorCurve>& anchors_for(uint32_t frames) { return frames == 11 ? cut_anchors() : reference_anchors(); }

// The anchors' per-frame figures (bpvf at KG 0.1 % and 0.03 %: Draco, meshopt+zstd), for comparison.
struct AnchorPerFrame {
  const char* sequence;
  double draco_01, meshopt_01, draco_003, meshopt_003;
};
const AnchorPerFrame kAnchorPerFrame[] = {
    {"chicken", 22.1, 26.8, 27.4, 32.0},      {"cow", 18.0, 23.9, 23.6, 29.2},
    {"dance", 10.8, 19.4, 15.6, 25.6},        {"horse-gallop", 13.0, 21.6, 17.6, 27.2},
    {"horse-collapse", 13.8, 20.8, 18.7, 26.4},
};

// ---------------------------------------------------------------------------------------------
// Curves in the log-log plane

struct RdPoint {
  double bpvf, kg;
};

// log(rate) as a piecewise-linear function of log(KG) through the points, sorted by KG.
class Curve {
 public:
  explicit Curve(std::vector<RdPoint> points) {
    for (const RdPoint& p : points)
      if (p.bpvf > 0 && p.kg > 0 && std::isfinite(p.bpvf) && std::isfinite(p.kg))
        pts_.push_back({std::log(p.kg), std::log(p.bpvf)});
    std::sort(pts_.begin(), pts_.end());
  }
  bool empty() const { return pts_.size() < 2; }
  double lo() const { return pts_.front().first; }
  double hi() const { return pts_.back().first; }
  // log rate at log KG x; nullopt outside the measured range (no extrapolation).
  std::optional<double> at(double x) const {
    if (empty() || x < lo() || x > hi()) return std::nullopt;
    for (std::size_t i = 1; i < pts_.size(); ++i) {
      if (x <= pts_[i].first) {
        const auto& a = pts_[i - 1];
        const auto& b = pts_[i];
        if (b.first == a.first) return std::min(a.second, b.second);
        return a.second + (x - a.first) / (b.first - a.first) * (b.second - a.second);
      }
    }
    return pts_.back().second;
  }

 private:
  std::vector<std::pair<double, double>> pts_;  // (log KG, log bpvf)
};

// The lower envelope of several curves: at each KG the lowest rate among the curves that reach it.
class Envelope {
 public:
  void add(Curve c) {
    if (!c.empty()) curves_.push_back(std::move(c));
  }
  bool empty() const { return curves_.empty(); }
  double lo() const {
    double v = std::numeric_limits<double>::infinity();
    for (const Curve& c : curves_) v = std::min(v, c.lo());
    return v;
  }
  double hi() const {
    double v = -std::numeric_limits<double>::infinity();
    for (const Curve& c : curves_) v = std::max(v, c.hi());
    return v;
  }
  std::optional<double> at(double x) const {
    std::optional<double> best;
    for (const Curve& c : curves_)
      if (const auto r = c.at(x)) best = best ? std::min(*best, *r) : *r;
    return best;
  }
  // bpvf at KG % (nullopt outside the measured range).
  std::optional<double> rate_at_kg(double kg) const {
    const auto r = at(std::log(kg));
    return r ? std::optional<double>(std::exp(*r)) : std::nullopt;
  }

 private:
  std::vector<Curve> curves_;
};

struct BdRate {
  double rate = 0;            // the mean rate ratio minus one (-0.3 = 30 % fewer bits)
  double kg_lo = 0, kg_hi = 0;  // the overlapping KG range, percent
};

// Bjontegaard-style rate difference of `test` against `ref`: the mean of log(rate_test / rate_ref)
// over the overlapping log-KG range, with piecewise-linear (not cubic) interpolation in the log-log
// plane, averaged on 2000 evenly spaced log-KG samples.
std::optional<BdRate> bd_rate(const Envelope& test, const Envelope& ref) {
  if (test.empty() || ref.empty()) return std::nullopt;
  const double lo = std::max(test.lo(), ref.lo()), hi = std::min(test.hi(), ref.hi());
  if (!(hi > lo)) return std::nullopt;
  constexpr int kSamples = 2000;
  double sum = 0;
  int n = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double x = lo + (hi - lo) * (i + 0.5) / kSamples;
    const auto a = test.at(x), b = ref.at(x);
    if (a && b) {
      sum += *a - *b;
      ++n;
    }
  }
  if (n < kSamples / 2) return std::nullopt;
  return BdRate{std::exp(sum / n) - 1.0, std::exp(lo), std::exp(hi)};
}

// ---------------------------------------------------------------------------------------------
// Measurements

struct Row {
  std::string codec, config, param;
  double bpvf = NAN;         // the rate the comparisons use (famc: segments over P frames)
  double stream_bpvf = NAN;  // everything, over all frames
  double kg = NAN, rmse = NAN;
  double encode_s = NAN, decode_s = NAN;
  std::string note;
  uint32_t clusters = 0;  // famc: the K coded
  double target = NAN;    // famc target mode: the KG target
};

std::string fmt(double v, const char* f = "%.4g") {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

struct Box {
  std::array<double, 3> min{}, max{};
  double extent() const { return std::max({max[0] - min[0], max[1] - min[1], max[2] - min[2]}); }
};

Box bounding_box(const std::vector<std::vector<Position>>& frames) {
  Box b;
  b.min.fill(std::numeric_limits<double>::infinity());
  b.max.fill(-std::numeric_limits<double>::infinity());
  for (const auto& frame : frames)
    for (const Position& p : frame)
      for (int a = 0; a < 3; ++a) {
        b.min[a] = std::min(b.min[a], p[a]);
        b.max[a] = std::max(b.max[a], p[a]);
      }
  return b;
}

// One famc curve: a name (Row::config) and its encoder settings.
struct FamcCurve {
  std::string name;
  EncoderConfig config;
  bool fixed_rules = false;
};

// "default", "K<k>", "K<k>-rounding", "fixed-K<k>" (see the file comment).
FamcCurve parse_curve(const std::string& spec, uint32_t threads) {
  FamcCurve c;
  c.name = spec;
  c.config.threads = threads;
  std::string rest = spec;
  if (rest == "default") return c;
  if (rest.rfind("fixed-", 0) == 0) {
    c.fixed_rules = true;
    c.config.rate_distortion = false;
    rest = rest.substr(6);
  }
  const std::string rounding = "-rounding";
  if (rest.size() > rounding.size() && rest.compare(rest.size() - rounding.size(), rounding.size(), rounding) == 0) {
    c.config.rdoq = false;
    rest.resize(rest.size() - rounding.size());
  }
  if (rest.size() < 2 || rest[0] != 'K' || rest.find_first_not_of("0123456789", 1) != std::string::npos)
    throw std::invalid_argument("--curves: '" + spec + "' is not default, K<k>, K<k>-rounding or fixed-K<k>");
  c.config.clusters = static_cast<uint32_t>(std::stoul(rest.substr(1)));
  return c;
}

// Rate, distortion and the golden decoder's check of one encoding.
Row measure_famc(const AnimatedMesh& mesh, const EncodeResult& r, const std::string& config, const std::string& param,
                 double encode_s) {
  Row row;
  row.codec = "famc";
  row.config = config;
  row.param = param;
  row.encode_s = encode_s;
  row.clusters = r.stats.clusters;
  StreamInfo info;
  MemoryByteSource info_src(r.stream.data(), r.stream.size());
  if (!read_stream_info(info_src, info).ok()) throw std::runtime_error("famc: read_stream_info failed");
  const uint32_t V = r.header.num_vertices, P = r.header.num_p_frames;
  uint64_t segment_bits = 0;
  for (uint32_t bytes : info.segment_bytes) segment_bits += 8 * (4 + uint64_t{bytes});
  row.bpvf = P > 0 ? bits_per_vertex_per_frame(segment_bits, V, P) : NAN;
  row.stream_bpvf = bits_per_vertex_per_frame(8 * uint64_t{r.stream.size()}, V, P + 1);

  const AnimatedMesh decoded = grid_frames_to_mesh(r.header, r.reconstruction, mesh.triangles);
  row.kg = kg_error_percent(mesh, decoded);
  row.rmse = rmse(mesh, decoded);

  // The golden decoder must reproduce the encoder's reconstruction.
  const Clock::time_point t1 = Clock::now();
  DecodedAnimation out;
  MemoryByteSource src(r.stream.data(), r.stream.size());
  const Status st = decode_animation(src, out);
  row.decode_s = seconds_since(t1);
  if (!st.ok()) {
    row.note = "DECODE FAILED ";
  } else if (out.grid != r.reconstruction) {
    row.note = "DECODE MISMATCH ";
  }
  row.note += "K" + std::to_string(r.stats.clusters) + " S" + std::to_string(r.stats.segment_frames) +
              (r.stats.reordered ? " bfs" : "") + " p" + std::to_string(r.stats.max_p);
  return row;
}

Row run_famc(const AnimatedMesh& mesh, const FamcCurve& curve, int q) {
  EncoderConfig config = curve.config;
  config.quant_bits = q;
  if (q < 4 && config.rate_distortion) config.quant_bits = 4, config.quant_offset = q - 4;  // coarser than Q 4
  const Clock::time_point t0 = Clock::now();
  const EncodeResult r = encode_animation(mesh, config);
  return measure_famc(mesh, r, curve.name, "Q" + std::to_string(q), seconds_since(t0));
}

// The target-quality mode at a KG target (default settings otherwise).
Row run_famc_target(const AnimatedMesh& mesh, double kg, uint32_t threads) {
  EncoderConfig config;
  config.threads = threads;
  QualityTarget target;
  target.value = kg;
  const Clock::time_point t0 = Clock::now();
  const TargetResult t = encode_to_target(mesh, config, target);
  char param[64];
  std::snprintf(param, sizeof param, "KG<=%g", kg);
  Row row = measure_famc(mesh, t.encoded, "target", param, seconds_since(t0));
  char note[96];
  std::snprintf(note, sizeof note, " q %.3f, %u encodes%s", t.quality, t.encodes, t.met ? "" : ", NOT MET");
  row.note += note;
  row.target = kg;
  return row;
}

// Matches every input vertex to the nearest decoded point, searching the 27 grid cells (of the
// quantization grid origin + q * step) around it; returns false if some vertex finds none.
bool match_decoded(const std::vector<Position>& input, const std::vector<std::array<float, 3>>& decoded,
                   const std::array<double, 3>& origin, double step, std::vector<Position>& out) {
  auto cell = [&](double x, int a) { return static_cast<int64_t>(std::llround((x - origin[a]) / step)); };
  auto key = [](int64_t x, int64_t y, int64_t z) {
    return (static_cast<uint64_t>(x + 4) << 42) ^ (static_cast<uint64_t>(y + 4) << 21) ^ static_cast<uint64_t>(z + 4);
  };
  std::unordered_map<uint64_t, std::vector<uint32_t>> cells;
  cells.reserve(decoded.size() * 2);
  for (std::size_t i = 0; i < decoded.size(); ++i)
    cells[key(cell(decoded[i][0], 0), cell(decoded[i][1], 1), cell(decoded[i][2], 2))].push_back(
        static_cast<uint32_t>(i));
  out.resize(input.size());
  for (std::size_t v = 0; v < input.size(); ++v) {
    const Position& x = input[v];
    const int64_t c[3] = {cell(x[0], 0), cell(x[1], 1), cell(x[2], 2)};
    double best = std::numeric_limits<double>::infinity();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find(key(c[0] + dx, c[1] + dy, c[2] + dz));
          if (it == cells.end()) continue;
          for (uint32_t i : it->second) {
            double d = 0;
            for (int a = 0; a < 3; ++a) d += (decoded[i][a] - x[a]) * (decoded[i][a] - x[a]);
            if (d < best) {
              best = d;
              out[v] = {decoded[i][0], decoded[i][1], decoded[i][2]};
            }
          }
        }
    if (!std::isfinite(best)) return false;
  }
  return true;
}

// Draco, every frame on its own. sequence_box: quantize to the sequence's bounding box (explicit
// quantization) instead of each frame's own.
Row run_draco(const AnimatedMesh& mesh, int bits, const Box* sequence_box) {
  Row row;
  row.codec = "draco";
  row.config = sequence_box ? "cl10 seq-box" : "cl10 frame-box";
  row.param = "b" + std::to_string(bits);
  const uint32_t V = mesh.num_vertices;
  const std::size_t F = mesh.frames.size();
  uint64_t bytes = 0;
  double enc_s = 0, dec_s = 0;
  std::size_t extra_points = 0, face_mismatch = 0;
  AnimatedMesh decoded;
  decoded.num_vertices = V;
  decoded.frames.resize(F);
  for (std::size_t f = 0; f < F; ++f) {
    draco::Mesh dm;
    dm.set_num_points(V);
    draco::GeometryAttribute ga;
    ga.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, sizeof(float) * 3, 0);
    const int att = dm.AddAttribute(ga, true, V);
    std::array<float, 3> fmin{}, fmax{};
    fmin.fill(std::numeric_limits<float>::infinity());
    fmax.fill(-std::numeric_limits<float>::infinity());
    for (uint32_t v = 0; v < V; ++v) {
      const std::array<float, 3> p = {static_cast<float>(mesh.frames[f][v][0]), static_cast<float>(mesh.frames[f][v][1]),
                                      static_cast<float>(mesh.frames[f][v][2])};
      for (int a = 0; a < 3; ++a) {
        fmin[a] = std::min(fmin[a], p[a]);
        fmax[a] = std::max(fmax[a], p[a]);
      }
      dm.attribute(att)->SetAttributeValue(draco::AttributeValueIndex(v), p.data());
    }
    for (const Triangle& t : mesh.triangles)
      dm.AddFace({draco::PointIndex(t[0]), draco::PointIndex(t[1]), draco::PointIndex(t[2])});

    draco::Encoder enc;
    enc.SetSpeedOptions(0, 0);  // draco_encoder -cl 10
    std::array<double, 3> origin;
    double range;
    if (sequence_box) {
      const float o[3] = {static_cast<float>(sequence_box->min[0]), static_cast<float>(sequence_box->min[1]),
                          static_cast<float>(sequence_box->min[2])};
      range = sequence_box->extent();
      enc.SetAttributeExplicitQuantization(draco::GeometryAttribute::POSITION, bits, 3, o,
                                           static_cast<float>(range));
      origin = {o[0], o[1], o[2]};
    } else {
      enc.SetAttributeQuantization(draco::GeometryAttribute::POSITION, bits);
      origin = {fmin[0], fmin[1], fmin[2]};
      range = std::max({fmax[0] - fmin[0], fmax[1] - fmin[1], fmax[2] - fmin[2]});
    }
    const Clock::time_point t0 = Clock::now();
    draco::EncoderBuffer buffer;
    const draco::Status est = enc.EncodeMeshToBuffer(dm, &buffer);
    enc_s += seconds_since(t0);
    if (!est.ok()) throw std::runtime_error(std::string("draco encode: ") + est.error_msg());
    bytes += buffer.size();

    const Clock::time_point t1 = Clock::now();
    draco::DecoderBuffer in;
    in.Init(buffer.data(), buffer.size());
    draco::Decoder dec;
    auto result = dec.DecodeMeshFromBuffer(&in);
    dec_s += seconds_since(t1);
    if (!result.ok()) throw std::runtime_error(std::string("draco decode: ") + result.status().error_msg());
    const std::unique_ptr<draco::Mesh> out = std::move(result).value();
    if (out->num_faces() != mesh.triangles.size()) ++face_mismatch;
    const draco::PointAttribute* pa = out->GetNamedAttribute(draco::GeometryAttribute::POSITION);
    std::vector<std::array<float, 3>> points(out->num_points());
    for (uint32_t i = 0; i < out->num_points(); ++i) pa->GetMappedValue(draco::PointIndex(i), points[i].data());
    if (points.size() > V) extra_points += points.size() - V;
    const double step = range / ((1 << bits) - 1);
    if (!match_decoded(mesh.frames[f], points, origin, step > 0 ? step : 1.0, decoded.frames[f]))
      throw std::runtime_error("draco: a decoded frame lacks an input vertex");
  }
  row.bpvf = row.stream_bpvf = bits_per_vertex_per_frame(8 * bytes, V, static_cast<uint32_t>(F));
  row.kg = kg_error_percent(mesh, decoded);
  row.rmse = rmse(mesh, decoded);
  row.encode_s = enc_s;
  row.decode_s = dec_s;
  if (extra_points) row.note += "+" + std::to_string(extra_points / F) + " points/frame (split) ";
  if (face_mismatch) row.note += std::to_string(face_mismatch) + " frames with another face count";
  return row;
}

// meshoptimizer's vertex codec on the positions quantised to the sequence's box, then zstd -19.
Row run_meshopt(const AnimatedMesh& mesh, int bits, const Box& box, uint64_t index_bytes) {
  Row row;
  row.codec = "meshopt+zstd";
  row.config = "zstd19 seq-box";
  row.param = "b" + std::to_string(bits);
  const uint32_t V = mesh.num_vertices;
  const std::size_t F = mesh.frames.size();
  const double maxq = (1 << bits) - 1;
  const double step = box.extent() > 0 ? box.extent() / maxq : 1.0;
  uint64_t bytes = index_bytes;
  double enc_s = 0, dec_s = 0;
  AnimatedMesh decoded;
  decoded.num_vertices = V;
  decoded.frames.resize(F);
  std::vector<uint16_t> q(4 * std::size_t{V}, 0), back(4 * std::size_t{V});
  std::vector<unsigned char> encoded(meshopt_encodeVertexBufferBound(V, 8));
  std::vector<unsigned char> packed(ZSTD_compressBound(encoded.size())), unpacked(encoded.size());
  for (std::size_t f = 0; f < F; ++f) {
    for (uint32_t v = 0; v < V; ++v)
      for (int a = 0; a < 3; ++a) {
        const double c = std::round((mesh.frames[f][v][a] - box.min[a]) / step);
        q[4 * v + a] = static_cast<uint16_t>(std::clamp(c, 0.0, maxq));
      }
    const Clock::time_point t0 = Clock::now();
    const std::size_t n = meshopt_encodeVertexBuffer(encoded.data(), encoded.size(), q.data(), V, 8);
    const std::size_t z = ZSTD_compress(packed.data(), packed.size(), encoded.data(), n, 19);
    enc_s += seconds_since(t0);
    if (n == 0 || ZSTD_isError(z)) throw std::runtime_error("meshopt/zstd encode failed");
    bytes += z;

    const Clock::time_point t1 = Clock::now();
    const std::size_t u = ZSTD_decompress(unpacked.data(), unpacked.size(), packed.data(), z);
    if (ZSTD_isError(u) || u != n) throw std::runtime_error("zstd decode failed");
    if (meshopt_decodeVertexBuffer(back.data(), V, 8, unpacked.data(), u) != 0)
      throw std::runtime_error("meshopt decode failed");
    dec_s += seconds_since(t1);
    decoded.frames[f].resize(V);
    for (uint32_t v = 0; v < V; ++v)
      for (int a = 0; a < 3; ++a) decoded.frames[f][v][a] = box.min[a] + back[4 * v + a] * step;
  }
  row.bpvf = row.stream_bpvf = bits_per_vertex_per_frame(8 * bytes, V, static_cast<uint32_t>(F));
  row.kg = kg_error_percent(mesh, decoded);
  row.rmse = rmse(mesh, decoded);
  row.encode_s = enc_s;
  row.decode_s = dec_s;
  return row;
}

uint64_t meshopt_index_bytes(const AnimatedMesh& mesh) {
  std::vector<unsigned int> indices;
  for (const Triangle& t : mesh.triangles) indices.insert(indices.end(), t.begin(), t.end());
  std::vector<unsigned char> buf(meshopt_encodeIndexBufferBound(indices.size(), mesh.num_vertices));
  const std::size_t n = meshopt_encodeIndexBuffer(buf.data(), buf.size(), indices.data(), indices.size());
  if (n == 0) throw std::runtime_error("meshopt_encodeIndexBuffer failed");
  // The codec keeps the triangle order and the winding but may rotate a triangle's corners.
  std::vector<unsigned int> back(indices.size());
  if (meshopt_decodeIndexBuffer(back.data(), back.size(), sizeof(unsigned int), buf.data(), n) != 0)
    throw std::runtime_error("meshopt_decodeIndexBuffer failed");
  for (std::size_t t = 0; t < indices.size(); t += 3) {
    bool same = false;
    for (std::size_t r = 0; r < 3 && !same; ++r)
      same = back[t] == indices[t + r] && back[t + 1] == indices[t + (r + 1) % 3] &&
             back[t + 2] == indices[t + (r + 2) % 3];
    if (!same) throw std::runtime_error("meshopt index buffer does not round-trip");
  }
  return n;
}

// ---------------------------------------------------------------------------------------------
// Report

std::vector<int> parse_list(const std::string& s) {
  std::vector<int> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto dash = item.find('-');
    if (dash != std::string::npos && dash > 0) {
      for (int v = std::stoi(item.substr(0, dash)); v <= std::stoi(item.substr(dash + 1)); ++v) out.push_back(v);
    } else if (!item.empty()) {
      out.push_back(std::stoi(item));
    }
  }
  return out;
}

Envelope envelope_of(const std::vector<Row>& rows, const std::string& codec, const std::string& config = "",
                     bool whole_stream = false) {
  std::map<std::string, std::vector<RdPoint>> by_config;
  for (const Row& r : rows)
    if (r.codec == codec && (config.empty() || r.config == config))
      by_config[r.config].push_back({whole_stream ? r.stream_bpvf : r.bpvf, r.kg});
  Envelope e;
  for (auto& [name, pts] : by_config) e.add(Curve(pts));
  return e;
}

Envelope anchor_envelope(const std::vector<AnchorCurve>& anchors, const std::string& sequence,
                         const std::string& config = "") {
  Envelope e;
  for (const AnchorCurve& c : anchors) {
    if (sequence != c.sequence || (!config.empty() && config != c.config)) continue;
    std::vector<RdPoint> pts;
    for (const AnchorPoint& p : c.points) pts.push_back({p.bpvf, p.kg});
    e.add(Curve(pts));
  }
  return e;
}

// The K curves a user would search by hand ("K16", "K32", ... without a suffix).
std::vector<std::string> hand_k_curves(const std::vector<FamcCurve>& curves) {
  std::vector<std::string> names;
  for (const FamcCurve& c : curves)
    if (!c.fixed_rules && c.config.clusters > 0 && c.config.rdoq) names.push_back(c.name);
  return names;
}

Envelope envelope_of_curves(const std::vector<Row>& rows, const std::vector<std::string>& names) {
  Envelope e;
  for (const std::string& n : names) {
    std::vector<RdPoint> pts;
    for (const Row& r : rows)
      if (r.codec == "famc" && r.config == n) pts.push_back({r.bpvf, r.kg});
    e.add(Curve(pts));
  }
  return e;
}

const double kTargets[2] = {0.1, 0.03};

std::string bd_text(const std::optional<BdRate>& bd) {
  if (!bd) return "n/a (no overlap)";
  char buf[128];
  std::snprintf(buf, sizeof buf, "%+.1f %% (KG %.3g..%.3g %%)", 100 * bd->rate, bd->kg_lo, bd->kg_hi);
  return buf;
}

double rate_or_nan(const Envelope& e, double kg) {
  const auto r = e.rate_at_kg(kg);
  return r ? *r : NAN;
}

struct Summary {
  std::string sequence;
  double famc[2], famc_stream[2], hand[2], draco[2], draco_seq[2], meshopt[2], ref[2];
  std::optional<BdRate> bd_default, bd_hand, bd_k16, bd_k1, bd_default_vs_hand, bd_rdoq, bd_default_vs_fixed;
  std::string rdoq_curves, fixed_curves, chosen_k;
  std::vector<Row> targets;  // the target-quality rows
};

Summary report_sequence(const std::string& name, const std::vector<Row>& rows, const std::vector<FamcCurve>& curves,
                        const std::vector<AnchorCurve>& anchors) {
  std::printf("\n### %s: RD points\n\n", name.c_str());
  std::printf("| sequence | codec | config | param | bpvf | stream bpvf | KG %% | RMSE | encode s | decode s | note |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows)
    std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", name.c_str(), r.codec.c_str(),
                r.config.c_str(), r.param.c_str(), fmt(r.bpvf).c_str(), fmt(r.stream_bpvf).c_str(),
                fmt(r.kg).c_str(), fmt(r.rmse).c_str(), fmt(r.encode_s, "%.2f").c_str(),
                fmt(r.decode_s, "%.3f").c_str(), r.note.c_str());
  for (const AnchorCurve& c : anchors) {
    if (name != c.sequence) continue;
    for (const AnchorPoint& p : c.points)
      std::printf("| %s | mpeg-ref | %s | q%d | %s | - | %s | - | - | - | anchors README |\n", name.c_str(), c.config,
                  p.q, fmt(p.bpvf).c_str(), fmt(p.kg).c_str());
  }

  Summary s;
  s.sequence = name;
  const std::vector<std::string> hand = hand_k_curves(curves);
  const Envelope famc_default = envelope_of(rows, "famc", "default");
  const Envelope famc_stream = envelope_of(rows, "famc", "default", true);
  const Envelope famc_hand = envelope_of_curves(rows, hand);
  const Envelope draco = envelope_of(rows, "draco", "cl10 frame-box");
  const Envelope draco_seq = envelope_of(rows, "draco", "cl10 seq-box");
  const Envelope meshopt = envelope_of(rows, "meshopt+zstd");
  const Envelope ref = anchor_envelope(anchors, name);
  for (int t = 0; t < 2; ++t) {
    s.famc[t] = rate_or_nan(famc_default, kTargets[t]);
    s.famc_stream[t] = rate_or_nan(famc_stream, kTargets[t]);
    s.hand[t] = rate_or_nan(famc_hand, kTargets[t]);
    s.draco[t] = rate_or_nan(draco, kTargets[t]);
    s.draco_seq[t] = rate_or_nan(draco_seq, kTargets[t]);
    s.meshopt[t] = rate_or_nan(meshopt, kTargets[t]);
    s.ref[t] = rate_or_nan(ref, kTargets[t]);
  }
  for (const Row& r : rows)
    if (r.codec == "famc" && r.config == "default") s.chosen_k += (s.chosen_k.empty() ? "" : " ") + r.param + ":K" + std::to_string(r.clusters);

  std::printf("\n### %s: bpvf at matched KG (log-log interpolation; '-' = outside the measured range)\n\n",
              name.c_str());
  std::printf("| codec | what is counted | bpvf @ KG 0.1 %% | bpvf @ KG 0.03 %% |\n|---|---|---|---|\n");
  for (const FamcCurve& c : curves) {
    const Envelope e = envelope_of(rows, "famc", c.name);
    std::printf("| famc %s | segments / P frames | %s | %s |\n", c.name.c_str(), fmt(rate_or_nan(e, 0.1), "%.2f").c_str(),
                fmt(rate_or_nan(e, 0.03), "%.2f").c_str());
  }
  std::printf("| famc best hand K | segments / P frames | %s | %s |\n", fmt(s.hand[0], "%.2f").c_str(),
              fmt(s.hand[1], "%.2f").c_str());
  std::printf("| famc default | whole stream / all frames | %s | %s |\n", fmt(s.famc_stream[0], "%.2f").c_str(),
              fmt(s.famc_stream[1], "%.2f").c_str());
  std::printf("| MPEG reference best of K1/K16 | P frames (anchors) | %s | %s |\n", fmt(s.ref[0], "%.2f").c_str(),
              fmt(s.ref[1], "%.2f").c_str());
  std::printf("| Draco per frame, frame box | all bytes / all frames | %s | %s |\n", fmt(s.draco[0], "%.2f").c_str(),
              fmt(s.draco[1], "%.2f").c_str());
  std::printf("| Draco per frame, sequence box | all bytes / all frames | %s | %s |\n",
              fmt(s.draco_seq[0], "%.2f").c_str(), fmt(s.draco_seq[1], "%.2f").c_str());
  std::printf("| meshopt+zstd per frame | all bytes / all frames | %s | %s |\n", fmt(s.meshopt[0], "%.2f").c_str(),
              fmt(s.meshopt[1], "%.2f").c_str());
  for (const AnchorPerFrame& a : kAnchorPerFrame)
    if (name == a.sequence)
      std::printf("| (anchors README: Draco / meshopt+zstd) | quoted | %.1f / %.1f | %.1f / %.1f |\n", a.draco_01,
                  a.meshopt_01, a.draco_003, a.meshopt_003);
  std::printf("| Draco (frame box) / famc default whole stream | ratio | %s | %s |\n",
              fmt(s.draco[0] / s.famc_stream[0], "%.1fx").c_str(), fmt(s.draco[1] / s.famc_stream[1], "%.1fx").c_str());
  std::printf("| meshopt+zstd / famc default whole stream | ratio | %s | %s |\n",
              fmt(s.meshopt[0] / s.famc_stream[0], "%.1fx").c_str(),
              fmt(s.meshopt[1] / s.famc_stream[1], "%.1fx").c_str());

  s.bd_default = bd_rate(famc_default, ref);
  s.bd_hand = bd_rate(famc_hand, ref);
  s.bd_k16 = bd_rate(envelope_of(rows, "famc", "K16"), anchor_envelope(anchors, name, "K16"));
  s.bd_k1 = bd_rate(envelope_of(rows, "famc", "K1"), anchor_envelope(anchors, name, "K1"));
  s.bd_default_vs_hand = bd_rate(famc_default, famc_hand);
  std::printf("\n### %s: BD-rates (segments / P frames on both sides)\n\n", name.c_str());
  std::printf("- famc default vs reference best of K1/K16: %s\n", bd_text(s.bd_default).c_str());
  std::printf("- famc best hand K (%zu curves) vs reference best: %s\n", hand.size(), bd_text(s.bd_hand).c_str());
  std::printf("- famc K16 vs reference K16: %s\n", bd_text(s.bd_k16).c_str());
  std::printf("- famc K1 vs reference K1: %s\n", bd_text(s.bd_k1).c_str());
  std::printf("- famc default vs famc best hand K: %s\n", bd_text(s.bd_default_vs_hand).c_str());
  for (const FamcCurve& c : curves) {
    const Envelope e = envelope_of(rows, "famc", c.name);
    std::printf("- famc %s vs reference best: %s\n", c.name.c_str(), bd_text(bd_rate(e, ref)).c_str());
    if (!c.config.rdoq && !c.fixed_rules) {  // RDOQ's gain: K<k> against K<k>-rounding
      const std::string with = c.name.substr(0, c.name.size() - std::string("-rounding").size());
      const auto bd = bd_rate(envelope_of(rows, "famc", with), e);
      std::printf("- RDOQ alone: famc %s vs %s: %s\n", with.c_str(), c.name.c_str(), bd_text(bd).c_str());
      if (!s.bd_rdoq) s.bd_rdoq = bd, s.rdoq_curves = with + " vs " + c.name;
    }
    if (c.fixed_rules) {
      const auto bd = bd_rate(famc_default, e);
      std::printf("- famc default vs %s: %s\n", c.name.c_str(), bd_text(bd).c_str());
      if (!s.bd_default_vs_fixed) s.bd_default_vs_fixed = bd, s.fixed_curves = c.name;
    }
  }
  std::printf("- K chosen by the default settings: %s\n", s.chosen_k.c_str());
  for (const Row& r : rows)
    if (r.codec == "famc" && std::isfinite(r.target)) s.targets.push_back(r);
  if (!s.targets.empty()) {
    std::printf("\n### %s: target quality (famc encode --kg)\n\n", name.c_str());
    std::printf("| KG target %% | KG reached %% | reached / target | bpvf | stream bpvf | encode s | note |\n|---|---|---|---|---|---|---|\n");
    for (const Row& r : s.targets)
      std::printf("| %g | %.5g | %.4f | %.3f | %.3f | %.1f | %s |\n", r.target, r.kg, r.kg / r.target, r.bpvf,
                  r.stream_bpvf, r.encode_s, r.note.c_str());
  }
  return s;
}

// The frames folder of sequence `name` under `data`: <data>/<name>/<folder> for the shared sequences,
// else <data>/<name>, or <data> itself when it is named `name`. Empty when none exists.
std::string frames_folder(const std::string& data, const std::string& name) {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  for (const Sequence& seq : kSequences)
    if (name == seq.name) candidates.push_back(fs::path(data) / seq.name / seq.folder);
  candidates.push_back(fs::path(data) / name);
  if (fs::path(data).filename() == name) candidates.push_back(fs::path(data));
  for (const fs::path& c : candidates)
    if (fs::is_directory(c)) return c.string();
  return {};
}

int run(int argc, char** argv) {
  CLI::App app{"famc rate-distortion evaluation against per-frame Draco and meshoptimizer+zstd"};
  std::string data = FAMC_RD_DATA_DIR, only, b_list = "7-16", curve_list = "default,K16,K32,K64,K32-rounding";
  std::string q_default = "4-12", q_curves = "4,6,8,10,12", target_list = "0.1,0.03";
  uint32_t frames = 0, threads = 0;
  bool skip_per_frame = false;
  app.add_option("--data", data, "Folder holding the sequences (NAME/FOLDER/ for the shared ones, NAME/ for others)")
      ->capture_default_str();
  app.add_option("--sequences", only,
                 "Comma-separated names: chicken,cow,dance,horse-gallop,horse-collapse, or any frames folder "
                 "<data>/NAME (default: the five shared ones present)");
  app.add_option("--curves", curve_list, "famc curves: default, K<k>, K<k>-rounding, fixed-K<k>")->capture_default_str();
  app.add_option("--q", q_default, "Q values of the default curve (a,b or a-b; below 4 through quant_offset)")
      ->capture_default_str();
  app.add_option("--q-curves", q_curves, "Q values of the other famc curves")->capture_default_str();
  app.add_option("--targets", target_list, "KG targets (percent) of the target-quality mode, or none")
      ->capture_default_str();
  app.add_option("--bits", b_list, "per-frame codecs' quantization bits")->capture_default_str();
  app.add_option("--frames", frames,
                 "Only the first N frames of each sequence (0: all); 11 compares with the anchors of the 11-frame cuts")
      ->capture_default_str();
  app.add_option("--threads", threads, "famc encoder threads (0: all)")->capture_default_str();
  app.add_flag("--skip-per-frame", skip_per_frame, "famc only, no Draco or meshoptimizer");
  CLI11_PARSE(app, argc, argv);
  const std::vector<int> qd = parse_list(q_default), qc = parse_list(q_curves), bs = parse_list(b_list);
  std::vector<FamcCurve> curves;
  {
    std::stringstream ss(curve_list);
    for (std::string item; std::getline(ss, item, ',');)
      if (!item.empty()) curves.push_back(parse_curve(item, threads));
  }
  std::vector<double> targets;
  {
    std::stringstream ss(target_list);
    for (std::string item; std::getline(ss, item, ',');)
      if (!item.empty() && item != "none") targets.push_back(std::stod(item));
  }
  for (int b : bs)
    if (b < 1 || b > 16) throw std::invalid_argument("--bits values must be 1..16");

  // The sequences: the shared ones present, or exactly the names asked for (each must be found).
  std::vector<std::pair<std::string, std::string>> sequences;  // (name, frames folder)
  if (only.empty()) {
    for (const Sequence& seq : kSequences) {
      const std::string dir = frames_folder(data, seq.name);
      if (dir.empty()) std::printf("\n## %s: skipped (absent under %s)\n", seq.name, data.c_str());
      else sequences.emplace_back(seq.name, dir);
    }
  } else {
    std::stringstream ss(only);
    for (std::string name; std::getline(ss, name, ',');) {
      if (name.empty()) continue;
      const std::string dir = frames_folder(data, name);
      if (dir.empty()) throw std::invalid_argument("sequence '" + name + "': no frames folder under '" + data + "'");
      sequences.emplace_back(name, dir);
    }
  }
  if (sequences.empty()) throw std::invalid_argument("no sequence to evaluate under '" + data + "'");

  const Clock::time_point start = Clock::now();
  std::printf("# famc rate-distortion evaluation (bench/rd_eval)\n\n");
  std::printf("famc curves {%s}: default at Q {%s}, the others at Q {%s}; KG targets {%s}; per-frame codecs at b in "
              "{%s} bits; data %s%s\n",
              curve_list.c_str(), q_default.c_str(), q_curves.c_str(), target_list.c_str(), b_list.c_str(),
              data.c_str(), frames ? (", first " + std::to_string(frames) + " frames").c_str() : "");
  std::printf("bpvf: famc = segments (with their byte counts) / (V x P frames), as the anchors count the "
              "reference; stream bpvf = whole stream / (V x all frames). Draco, meshopt: all bytes / (V x all "
              "frames). KG over all frames (I mesh included).\n");

  std::vector<Summary> summaries;
  for (const auto& [name, dir] : sequences) {
    const Clock::time_point t_read = Clock::now();
    AnimatedMesh mesh = read_animation(dir);
    if (frames > 0 && mesh.frames.size() > frames) mesh.frames.resize(frames);
    const Box box = bounding_box(mesh.frames);
    std::printf("\n## %s: %u vertices, %zu triangles, %zu frames (%s, read in %.1f s)\n", name.c_str(),
                mesh.num_vertices, mesh.triangles.size(), mesh.frames.size(), dir.c_str(), seconds_since(t_read));
    std::fflush(stdout);
    std::vector<Row> rows;
    for (const FamcCurve& c : curves)
      for (int q : c.name == "default" ? qd : qc) {
        rows.push_back(run_famc(mesh, c, q));
        std::fprintf(stderr, "%s famc %s Q%d: %.3f bpvf, KG %.4g %%, %s, %.1f s\n", name.c_str(), c.name.c_str(), q,
                     rows.back().bpvf, rows.back().kg, rows.back().note.c_str(), rows.back().encode_s);
      }
    for (double t : targets) {
      rows.push_back(run_famc_target(mesh, t, threads));
      std::fprintf(stderr, "%s famc target KG %g: KG %.4g %%, %.3f bpvf, %s, %.1f s\n", name.c_str(), t, rows.back().kg,
                   rows.back().bpvf, rows.back().note.c_str(), rows.back().encode_s);
    }
    if (!skip_per_frame) {
      for (int b : bs) {
        rows.push_back(run_draco(mesh, b, nullptr));
        rows.push_back(run_draco(mesh, b, &box));
      }
      const uint64_t index_bytes = meshopt_index_bytes(mesh);
      for (int b : bs) rows.push_back(run_meshopt(mesh, b, box, index_bytes));
    }
    std::fprintf(stderr, "%s done (%.0f s so far)\n", name.c_str(), seconds_since(start));
    summaries.push_back(report_sequence(name, rows, curves, anchors_for(frames)));
    std::fflush(stdout);
  }

  std::printf("\n## Summary: bpvf at matched KG\n\n");
  std::printf("famc = default settings, segments / P frames (whole stream / all frames in parentheses); hand K = the "
              "best of the fixed-K curves; Draco = per frame, frame box (sequence box in parentheses); ratio = Draco "
              "frame box / famc default whole stream.\n\n");
  std::printf("| sequence | KG %% | famc default | famc hand K | MPEG ref | Draco | meshopt+zstd | Draco / famc |\n"
              "|---|---|---|---|---|---|---|---|\n");
  for (const Summary& s : summaries)
    for (int t = 0; t < 2; ++t)
      std::printf("| %s | %.2g | %s (%s) | %s | %s | %s (%s) | %s | %s |\n", s.sequence.c_str(), kTargets[t],
                  fmt(s.famc[t], "%.2f").c_str(), fmt(s.famc_stream[t], "%.2f").c_str(), fmt(s.hand[t], "%.2f").c_str(),
                  fmt(s.ref[t], "%.2f").c_str(), fmt(s.draco[t], "%.2f").c_str(), fmt(s.draco_seq[t], "%.2f").c_str(),
                  fmt(s.meshopt[t], "%.2f").c_str(), fmt(s.draco[t] / s.famc_stream[t], "%.1fx").c_str());
  std::printf("\n| sequence | default vs reference best | hand K vs reference best | K16 vs reference K16 | K1 vs "
              "reference K1 | default vs hand K | RDOQ alone | default vs fixed rules | K chosen (default) |\n"
              "|---|---|---|---|---|---|---|---|---|\n");
  for (const Summary& s : summaries)
    std::printf("| %s | %s | %s | %s | %s | %s | %s%s | %s%s | %s |\n", s.sequence.c_str(), bd_text(s.bd_default).c_str(),
                bd_text(s.bd_hand).c_str(), bd_text(s.bd_k16).c_str(), bd_text(s.bd_k1).c_str(),
                bd_text(s.bd_default_vs_hand).c_str(),
                bd_text(s.bd_rdoq).c_str(), s.rdoq_curves.empty() ? "" : (" " + s.rdoq_curves).c_str(),
                bd_text(s.bd_default_vs_fixed).c_str(), s.fixed_curves.empty() ? "" : (" " + s.fixed_curves).c_str(),
                s.chosen_k.c_str());
  bool any_target = false;
  for (const Summary& s : summaries) any_target |= !s.targets.empty();
  if (any_target) {
    std::printf("\n| sequence | KG target %% | KG reached %% | reached / target | bpvf | encode s | note |\n|---|---|---|---|---|---|---|\n");
    for (const Summary& s : summaries)
      for (const Row& r : s.targets)
        std::printf("| %s | %g | %.5g | %.4f | %.3f | %.1f | %s |\n", s.sequence.c_str(), r.target, r.kg,
                    r.kg / r.target, r.bpvf, r.encode_s, r.note.c_str());
  }
  std::printf("\ntotal time %.0f s\n", seconds_since(start));
  return 0;
}

}  // namespace
}  // namespace famc

int main(int argc, char** argv) {
  try {
    return famc::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rd_eval: %s\n", e.what());
    return 1;
  }
}
