// The reference stream reader: byte layer and entropy layer (ref_stream.h, docs/mpeg_reference.md).
#include "mpeg/ref_stream.h"

#include <algorithm>
#include <cstring>

#include "common/binarization.h"
#include "common/cabac_decoder.h"

namespace famc::mpeg {
namespace {

// The reference's ResidualCoder (Commun/ContextModels.h): 64 cells of significance and last contexts,
// a TU(16) level prefix on up to 2 contexts, PRED_QUANT_BITS 2 for the delta prediction length.
constexpr uint32_t kSigCells = 64;
constexpr uint32_t kLevelPrefix = 16;
constexpr int kPredQuantBits = 2;
// Context initialisations (the reference's biari_init_context argument, H.264 preCtxState).
constexpr uint8_t kResidualInit = 64;
constexpr uint8_t kPartitionInit = 61;
constexpr uint8_t kWeightPlaneInit = 2;
// A decoded level beyond this is taken as corruption (the reference's int would overflow).
constexpr int64_t kMaxLevel = int64_t{1} << 30;

// The number of bits of m (MathTools::nBinaryBits).
unsigned binary_bits(uint32_t m) {
  unsigned n = 0;
  for (; m != 0; m >>= 1) ++n;
  return n;
}

std::string idx(const char* name, std::initializer_list<int64_t> indices) {
  std::string s = name;
  for (int64_t i : indices) s += "[" + std::to_string(i) + "]";
  return s;
}

// famc's engine, reporting every bin to the sink (a bin decoder for common/binarization.h).
class TracedBins {
 public:
  TracedBins(const uint8_t* data, size_t size, uint64_t bit_base, RefSyntaxSink* sink)
      : engine_(data, size), bit_base_(bit_base), sink_(sink && sink->wants_bins() ? sink : nullptr) {}
  int decode_decision(ContextModel& ctx) {
    const ContextModel before = ctx;
    const uint64_t bit = bit_position();
    const int b = engine_.decode_decision(ctx);
    report(bit, &before, b);
    return b;
  }
  int decode_bypass() {
    const uint64_t bit = bit_position();
    const int b = engine_.decode_bypass();
    report(bit, nullptr, b);
    return b;
  }
  int decode_terminate() { return engine_.decode_terminate(); }
  bool ok() const { return engine_.ok(); }
  Status status() const { return engine_.status(); }
  void fail(ErrorId e) { engine_.fail(e); }
  uint64_t bit_position() const { return bit_base_ + engine_.bit_position(); }
  uint64_t consumed_bytes() const { return engine_.consumed_bytes(); }

 private:
  void report(uint64_t bit, const ContextModel* ctx, int b) {
    if (!sink_) return;
    const CabacDecoderState s = engine_.state();
    sink_->bin(bit, ctx, b, s.codIRange, s.codIOffset);
  }
  CabacDecoder engine_;
  uint64_t bit_base_;
  RefSyntaxSink* sink_;
};

class Reader {
 public:
  Reader(const uint8_t* data, size_t size, RefSyntaxSink* sink) : data_(data), size_(size), sink_(sink) {}

  bool ok() const { return status_.ok(); }
  const RefStatus& status() const { return status_; }
  uint64_t pos() const { return pos_; }
  size_t size() const { return size_; }
  const uint8_t* at(uint64_t offset) const { return data_ + offset; }
  RefSyntaxSink* sink() const { return sink_; }
  void set_where(std::string w) { where_ = std::move(w); }

  void fail(StatusCode code, const char* message, uint64_t offset) {
    if (!ok()) return;
    status_.code = code, status_.message = message, status_.offset = offset, status_.where = where_;
  }
  void emit(uint64_t bit, const std::string& name, int64_t value) const {
    if (sink_) sink_->element(bit, name, value);
  }

  // Fixed-size little-endian fields; a field past the end fails (truncated) and reads as 0.
  uint32_t u(unsigned bytes, const char* name) {
    if (!ok()) return 0;
    if (size_ - pos_ < bytes) {
      fail(StatusCode::truncated, "reference stream: data ended inside a field", pos_);
      return 0;
    }
    uint32_t v = 0;
    for (unsigned i = 0; i < bytes; ++i) v |= uint32_t{data_[pos_ + i]} << (8 * i);
    emit(8 * pos_, name, v);
    pos_ += bytes;
    return v;
  }
  int32_t i32(const char* name) { return static_cast<int32_t>(u(4, name)); }
  float f32(const char* name) {
    const uint32_t bits = u(4, name);
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
  }
  // An i32 byte count and the section's bytes.
  RefSection section(const char* name) {
    RefSection s;
    s.size_offset = pos_;
    const int32_t bytes = i32(name);
    if (!ok()) return s;
    if (bytes < 0 || static_cast<uint64_t>(bytes) > size_ - pos_) {
      fail(bytes < 0 ? StatusCode::corrupt : StatusCode::truncated,
           bytes < 0 ? "reference stream: negative section byte count" : "reference stream: section passes the end of the data",
           s.size_offset);
      return s;
    }
    s.data_offset = pos_;
    s.bytes = static_cast<uint32_t>(bytes);
    pos_ += s.bytes;
    return s;
  }

  // The end of a CABAC section: the terminating bin (biari_decode_final) must be 1, and the engine
  // must have used exactly the section's bytes.
  void finish(TracedBins& bins, const RefSection& s, const char* name) {
    if (!ok()) return;
    const uint64_t bit = bins.bit_position();
    if (!bins.ok()) {
      fail(bins.status().code == StatusCode::truncated ? StatusCode::truncated : StatusCode::corrupt,
           bins.status().code == StatusCode::truncated ? "reference stream: CABAC data ended inside a section"
                                                        : bins.status().message,
           s.data_offset + std::min<uint64_t>(bins.consumed_bytes(), s.bytes));
      return;
    }
    const int end = bins.decode_terminate();
    emit(bit, std::string(name) + ".end_of_section", end);
    if (!bins.ok()) {
      fail(StatusCode::truncated, "reference stream: CABAC data ended inside a section", s.data_offset + s.bytes);
    } else if (end != 1) {
      fail(StatusCode::corrupt, "reference stream: section does not end with its terminating bin", s.data_offset);
    } else if (bins.consumed_bytes() != s.bytes) {
      fail(StatusCode::corrupt, "reference stream: section byte count does not match its coded data", s.size_offset);
    }
  }

 private:
  const uint8_t* data_;
  size_t size_;
  uint64_t pos_ = 0;
  RefSyntaxSink* sink_;
  RefStatus status_;
  std::string where_;
};

// --- residual blocks ---------------------------------------------------------------------------------

// ScalableResidualsDecoder::GenerateLayers: the block header and the band layout.
void read_block_header(Reader& r, ResidualBlock& b, uint32_t len, uint32_t rows, const char* name) {
  const std::string n = name;
  b.offset = r.pos();
  b.len = len, b.rows = rows;
  b.nbits = static_cast<uint8_t>(r.u(1, (n + ".nbits").c_str()));
  if (b.nbits == 0) return;
  const char* axes[3] = {"x", "y", "z"};
  for (int c = 0; c < 3; ++c) b.fmax[c] = r.f32((n + ".fmax." + axes[c]).c_str());
  for (int c = 0; c < 3; ++c) b.fmin[c] = r.f32((n + ".fmin." + axes[c]).c_str());
  const uint64_t at = r.pos();
  b.max_layers = static_cast<uint8_t>(r.u(1, (n + ".max_layers").c_str()));
  b.layers = static_cast<uint8_t>(r.u(1, (n + ".layers").c_str()));
  if (!r.ok()) return;
  if (b.nbits > 30) r.fail(StatusCode::corrupt, "reference stream: residual nbits above 30", b.offset);
  if (b.max_layers == 0) r.fail(StatusCode::corrupt, "reference stream: zero SNR bands", at);
  if (b.layers > b.max_layers) r.fail(StatusCode::corrupt, "reference stream: more coded SNR bands than bands", at + 1);
}


// ResidualDecoder::decode on one band: planar significance map, level parameters, levels, signs,
// then the delta prediction of every row from a row above.
void decode_band(Reader& r, ResidualBlock& b, ResidualLayer& layer, unsigned band_index, const char* name) {
  const RefSection& s = layer.section;
  TracedBins bins(r.at(s.data_offset), s.bytes, 8 * s.data_offset, r.sink());
  const uint32_t L = layer.len, N = b.rows;
  const std::string pre = std::string(name) + (b.max_layers > 1 ? "[band " + std::to_string(band_index) + "]." : ".");
  std::vector<int64_t> res(size_t{L} * N * 3, 0);  // [(v * L + k) * 3 + c]
  auto at = [&](uint32_t v, uint32_t k, int c) -> int64_t& { return res[(size_t{v} * L + k) * 3 + c]; };

  if (L > 0) {
    const uint32_t cell = L / kSigCells + (L % kSigCells ? 1 : 0);
    ContextModel sig[kSigCells], last[kSigCells], cbf;
    for (uint32_t i = 0; i < kSigCells; ++i) sig[i] = last[i] = ContextModel::from_init(kResidualInit);
    cbf = ContextModel::from_init(kResidualInit);
    for (uint32_t v = 0; v < N && bins.ok(); ++v)
      for (int c = 0; c < 3; ++c) {
        uint64_t bit = bins.bit_position();
        const int coded = bins.decode_decision(cbf);
        r.emit(bit, idx((pre + "cbf").c_str(), {v, c}), coded);
        if (!coded) continue;
        for (uint32_t k = 0; k < L; ++k) {
          bit = bins.bit_position();
          const int sg = bins.decode_decision(sig[k / cell]);
          r.emit(bit, idx((pre + "sig").c_str(), {v, c, k}), sg);
          at(v, k, c) = sg;
          if (!sg || k + 1 >= L) continue;
          bit = bins.bit_position();
          const int ls = bins.decode_decision(last[k / cell]);
          r.emit(bit, idx((pre + "last").c_str(), {v, c, k}), ls);
          if (ls) break;
          if (k + 2 == L) {  // the last frequency is significant without a bin
            at(v, k + 1, c) = 1;
            break;
          }
        }
      }
  }

  // xReadPar: Golomb parameter (3 bypass bins, LSB first) + 1, prefix contexts (1 bypass bin) + 1.
  uint64_t bit = bins.bit_position();
  layer.golomb_k = decode_fl(bins, BinContexts::bypass(), 3) + 1;
  r.emit(bit, pre + "golomb_k", layer.golomb_k);
  bit = bins.bit_position();
  layer.cutoff = decode_fl(bins, BinContexts::bypass(), 1) + 1;
  r.emit(bit, pre + "prefix_contexts", layer.cutoff);

  ContextModel prefix[2] = {ContextModel::from_init(kResidualInit), ContextModel::from_init(kResidualInit)};
  for (uint32_t v = 0; v < N && bins.ok(); ++v)
    for (int c = 0; c < 3; ++c)
      for (uint32_t k = 0; k < L; ++k) {
        if (!at(v, k, c)) continue;
        bit = bins.bit_position();
        int64_t level = 1 + decode_tu(bins, BinContexts{prefix, layer.cutoff}, kLevelPrefix);
        if (level == 1 + kLevelPrefix) level += decode_egk(bins, layer.golomb_k);
        if (level > kMaxLevel) bins.fail(ErrorId::ueg_magnitude);
        at(v, k, c) = level;
        r.emit(bit, idx((pre + "abs_level").c_str(), {v, c, k}), level);
      }
  for (uint32_t v = 0; v < N && bins.ok(); ++v)
    for (int c = 0; c < 3; ++c)
      for (uint32_t k = 0; k < L; ++k) {
        if (!at(v, k, c)) continue;
        bit = bins.bit_position();
        const int negative = bins.decode_bypass();
        r.emit(bit, idx((pre + "sign").c_str(), {v, c, k}), negative);
        if (negative) at(v, k, c) = -at(v, k, c);
      }

  // PredDecoder: per row >= 1 and axis, a skip flag (repeat the row above's p and length), else p
  // (UEG0, cut-off 2) and for p > 0 the change of the prediction length in units of 4 with its sign
  // (no sign bin where only one sign keeps the length in range).
  ContextModel skip = ContextModel::from_init(kResidualInit), pctx = skip, dctx = skip;
  const UegkParams ueg0{0, 2, false};
  std::vector<int32_t> pred(size_t{N} * 3, 0), dim(size_t{N} * 3, 0);
  int32_t prev_dim[3] = {1, 1, 1};
  for (uint32_t v = 1; v < N && bins.ok(); ++v)
    for (int c = 0; c < 3; ++c) {
      const size_t i = size_t{v} * 3 + c, above = i - 3;
      bit = bins.bit_position();
      const int sk = bins.decode_decision(skip);
      r.emit(bit, idx((pre + "pred_skip").c_str(), {v, c}), sk);
      if (sk) {
        pred[i] = pred[above];
        dim[i] = pred[i] ? dim[above] : 0;
        continue;
      }
      bit = bins.bit_position();
      pred[i] = static_cast<int32_t>(decode_uegk(bins, BinContexts::one(pctx), ueg0));
      r.emit(bit, idx((pre + "pred_p").c_str(), {v, c}), pred[i]);
      if (!pred[i]) continue;
      bit = bins.bit_position();
      int64_t dim_res = decode_uegk(bins, BinContexts::one(dctx), ueg0);
      if (dim_res > (int64_t{1} << 24)) bins.fail(ErrorId::dimres_range);
      dim_res <<= kPredQuantBits;
      if (dim_res != 0) {
        if (prev_dim[c] + dim_res >= int64_t{L} + (1 << kPredQuantBits)) {
          dim_res = -dim_res;
        } else if (prev_dim[c] - dim_res >= 0) {
          if (bins.decode_bypass()) dim_res = -dim_res;
        }
      }
      dim[i] = static_cast<int32_t>(dim_res + prev_dim[c]);
      prev_dim[c] = dim[i];
      r.emit(bit, idx((pre + "pred_length").c_str(), {v, c}), dim[i]);
    }
  r.finish(bins, s, (pre + "section").c_str());
  if (!r.ok()) return;

  for (uint32_t v = 0; v < N; ++v)
    for (int c = 0; c < 3; ++c) {
      const int32_t p = pred[size_t{v} * 3 + c];
      if (!p) continue;
      if (static_cast<uint32_t>(p) > v) {
        r.fail(StatusCode::corrupt, "reference stream: delta prediction from a row above the first", s.data_offset);
        return;
      }
      const int32_t d = std::min<int32_t>(static_cast<int32_t>(L), dim[size_t{v} * 3 + c]);
      for (int32_t k = 0; k < d; ++k) {
        at(v, static_cast<uint32_t>(k), c) += at(v - static_cast<uint32_t>(p), static_cast<uint32_t>(k), c);
        if (at(v, static_cast<uint32_t>(k), c) > kMaxLevel || at(v, static_cast<uint32_t>(k), c) < -kMaxLevel) {
          r.fail(StatusCode::corrupt, "reference stream: level out of range after delta prediction", s.data_offset);
          return;
        }
      }
    }
  for (uint32_t v = 0; v < N; ++v)
    for (uint32_t k = 0; k < L; ++k)
      for (int c = 0; c < 3; ++c)
        b.level[(size_t{v} * b.len + layer.first + k) * 3 + c] = static_cast<int32_t>(at(v, k, c));
}

// The bands' sections, each decoded (with `entropy`) before the next is read, as the reference's
// DecodeLayer does: `coded` of them (the motion blocks decode band 0 only, as the reference does).
void read_block_sections(Reader& r, ResidualBlock& b, unsigned coded, const char* name, bool entropy) {
  if (entropy) b.level.assign(size_t{b.len} * b.rows * 3, 0);
  if (!r.ok() || b.nbits == 0) return;
  const uint32_t band = b.len / b.max_layers;
  for (unsigned l = 0; l < std::min<unsigned>(coded, b.layers) && r.ok(); ++l) {
    ResidualLayer layer;
    layer.first = band * l;
    layer.len = l + 1 == b.max_layers ? b.len - layer.first : band;
    layer.section = r.section(idx((std::string(name) + ".band_bytes").c_str(), {l}).c_str());
    b.band.push_back(layer);
    if (entropy && r.ok()) decode_band(r, b, b.band.back(), l, name);
  }
}

// --- motion ---------------------------------------------------------------------------------------

void decode_partition(Reader& r, AccessUnit& au, uint32_t V) {
  const RefSection& s = au.partition_section;
  TracedBins bins(r.at(s.data_offset), s.bytes, 8 * s.data_offset, r.sink());
  const uint32_t K = static_cast<uint32_t>(au.clusters);
  const unsigned nbits = K > 1 ? binary_bits(K - 1) : 1;
  ContextModel run = ContextModel::from_init(kPartitionInit);
  au.partition.clear();
  for (uint32_t pair = 0; au.partition.size() < V && bins.ok(); ++pair) {
    uint64_t bit = bins.bit_position();
    uint32_t symbol = 0;
    for (unsigned b = nbits; b-- > 0;) symbol |= static_cast<uint32_t>(bins.decode_bypass()) << b;
    r.emit(bit, idx("partition.cluster", {pair}), symbol);
    bit = bins.bit_position();
    const int64_t run_minus1 = decode_uegk(bins, BinContexts::one(run), UegkParams{0, 2, false});
    r.emit(bit, idx("partition.run_minus1", {pair}), run_minus1);
    if (!bins.ok()) break;
    if (symbol >= K) {
      r.fail(StatusCode::corrupt, "reference stream: partition cluster index not below K", s.data_offset);
      return;
    }
    if (static_cast<uint64_t>(run_minus1) >= V - au.partition.size()) {
      r.fail(StatusCode::corrupt, "reference stream: partition run passes the last vertex", s.data_offset);
      return;
    }
    au.partition.insert(au.partition.end(), static_cast<size_t>(run_minus1) + 1, symbol);
  }
  r.finish(bins, s, "partition.section");
}

void decode_weights(Reader& r, AccessUnit& au, uint32_t V) {
  const RefSection& s = au.weight_section;
  TracedBins bins(r.at(s.data_offset), s.bytes, 8 * s.data_offset, r.sink());
  const uint32_t K = static_cast<uint32_t>(au.clusters);
  ContextModel ctx = ContextModel::from_init(kPartitionInit);
  au.weighted.assign(V, 0);
  for (uint32_t v = 0; v < V && bins.ok(); ++v) {
    const uint64_t bit = bins.bit_position();
    au.weighted[v] = static_cast<uint8_t>(bins.decode_decision(ctx));
    r.emit(bit, idx("weights.weighted", {v}), au.weighted[v]);
  }
  ctx = ContextModel::from_init(kPartitionInit);
  const unsigned nbits_cluster = binary_bits(K - 1);
  au.adjacent.assign(K, {});
  for (uint32_t k = 0; k < K && bins.ok(); ++k) {
    uint64_t bit = bins.bit_position();
    const int64_t n = decode_uegk(bins, BinContexts::one(ctx), UegkParams{0, 2, false});
    r.emit(bit, idx("weights.num_neighbours", {k}), n);
    if (!bins.ok()) break;
    if (n >= K) {
      r.fail(StatusCode::corrupt, "reference stream: a cluster with K or more neighbours", s.data_offset);
      return;
    }
    au.adjacent[k].push_back(k);
    for (int64_t i = 0; i < n; ++i) {
      bit = bins.bit_position();
      uint32_t name = 0;
      for (unsigned b = nbits_cluster; b-- > 0;) name |= static_cast<uint32_t>(bins.decode_bypass()) << b;
      r.emit(bit, idx("weights.neighbour", {k, i}), name);
      if (name >= K) {
        r.fail(StatusCode::corrupt, "reference stream: neighbour cluster index not below K", s.data_offset);
        return;
      }
      au.adjacent[k].push_back(name);
    }
  }
  size_t count = 0;
  for (uint32_t v = 0; v < V && bins.ok(); ++v)
    if (au.weighted[v]) count += au.adjacent[au.partition[v]].size();
  au.weight_levels.assign(count, 0);
  ctx = ContextModel::from_init(kWeightPlaneInit);
  for (unsigned plane = au.weight_bits; plane-- > 0 && bins.ok();) {
    size_t pos = 0;
    for (uint32_t v = 0; v < V; ++v) {
      if (!au.weighted[v]) continue;
      for (size_t j = 0; j < au.adjacent[au.partition[v]].size(); ++j, ++pos) {
        const uint64_t bit = bins.bit_position();
        const int b = bins.decode_decision(ctx);
        if (r.sink()) r.emit(bit, idx("weights.plane_bit", {static_cast<int64_t>(plane), static_cast<int64_t>(pos)}), b);
        au.weight_levels[pos] |= static_cast<uint32_t>(b) << plane;
      }
    }
  }
  r.finish(bins, s, "weights.section");
}

// --- access units ---------------------------------------------------------------------------------

void read_au(Reader& r, AccessUnit& au, uint32_t V, bool entropy) {
  au.offset = r.pos();
  const uint64_t start_at = r.pos();
  const uint32_t start = r.u(4, "au.start_code");
  if (r.ok() && start != kStartCode) {
    r.fail(StatusCode::bad_magic, "reference stream: access unit does not start with 0x000001F0", start_at);
    return;
  }
  const uint64_t size_at = r.pos();
  au.au_size = r.u(4, "au.au_size");
  au.static_mesh_type = static_cast<uint8_t>(r.u(1, "au.static_mesh_type"));
  const uint64_t mask_at = r.pos();
  au.mask = static_cast<uint8_t>(r.u(1, "au.mask"));
  au.normal_pred = static_cast<uint8_t>(r.u(1, "au.normal_prediction"));
  const uint64_t frames_at = r.pos();
  au.n_frames = r.u(4, "au.n_frames");
  if (!r.ok()) return;
  if (au.au_size > r.size() - au.offset)
    return r.fail(StatusCode::truncated, "reference stream: access unit passes the end of the data", size_at);
  if (au.static_mesh_type != 0)
    return r.fail(StatusCode::unsupported_version, "unsupported feature: a key frame coded in the stream (static_mesh_type != 0)", mask_at - 1);
  if (au.mask & kMaskNormal) return r.fail(StatusCode::unsupported_version, "unsupported feature: normals", mask_at);
  if (au.mask & kMaskColor) return r.fail(StatusCode::unsupported_version, "unsupported feature: colours", mask_at);
  if (au.mask & kMaskOther) return r.fail(StatusCode::unsupported_version, "unsupported feature: other attributes", mask_at);
  if (!(au.mask & kMaskCoord)) return r.fail(StatusCode::unsupported_version, "unsupported feature: an AU without coordinates", mask_at);
  if (au.transform() > static_cast<uint8_t>(RefTransform::dct)) {
    static const char* const names[8] = {nullptr, nullptr,
                                         "unsupported feature: layered decomposition (LD)",
                                         "unsupported feature: lifting + layered decomposition (LD)",
                                         "unsupported feature: DCT + layered decomposition (LD)",
                                         "unsupported feature: transform 5", "unsupported feature: transform 6",
                                         "unsupported feature: transform 7"};
    return r.fail(StatusCode::unsupported_version, names[au.transform()], mask_at);
  }
  if (au.n_frames < 2) return r.fail(StatusCode::corrupt, "reference stream: an AU of fewer than 2 frames", frames_at);
  if (au.n_frames - 1 > kMaxFramesPerAu)
    return r.fail(StatusCode::profile_violation, "reference stream: more than 1024 frames in an AU", frames_at);
  for (uint32_t f = 0; f + 1 < au.n_frames && r.ok(); ++f)
    au.time_stamps.push_back(r.u(4, idx("au.time_stamp", {f}).c_str()));
  const uint32_t F = au.frames();

  // global motion: a 1-row residual block of F frequencies
  r.set_where("AU at byte " + std::to_string(au.offset) + ", global motion");
  read_block_header(r, au.global_motion, F, 1, "global_motion");
  read_block_sections(r, au.global_motion, 1, "global_motion", entropy);

  r.set_where("AU at byte " + std::to_string(au.offset) + ", partition");
  const uint64_t k_at = r.pos();
  au.clusters = r.i32("partition.K");
  au.partition_section = r.section("partition.bytes");
  if (!r.ok()) return;
  if (au.clusters < 1 || (V && static_cast<uint32_t>(au.clusters) > V) || au.clusters > (1 << 20))
    return r.fail(StatusCode::corrupt, "reference stream: cluster count K below 1 or above the vertex count", k_at);
  if (entropy) decode_partition(r, au, V);

  r.set_where("AU at byte " + std::to_string(au.offset) + ", affine motion");
  const uint32_t K = static_cast<uint32_t>(au.clusters);
  read_block_header(r, au.affine, F, 4 * K, "affine");
  read_block_sections(r, au.affine, 1, "affine", entropy);

  r.set_where("AU at byte " + std::to_string(au.offset) + ", weights");
  const uint64_t wb_at = r.pos();
  au.weight_bits = static_cast<uint8_t>(r.u(1, "weights.nbits"));
  au.weight_min = r.f32("weights.min");
  au.weight_max = r.f32("weights.max");
  au.weight_section = r.section("weights.bytes");
  if (!r.ok()) return;
  if (au.weight_bits < 1 || au.weight_bits > 31)
    return r.fail(StatusCode::corrupt, "reference stream: weight nbits outside 1..31", wb_at);
  if (entropy) decode_weights(r, au, V);

  r.set_where("AU at byte " + std::to_string(au.offset) + ", coordinate residuals");
  read_block_header(r, au.coords, F, V, "coords");
  read_block_sections(r, au.coords, au.coords.layers, "coords", entropy);
  if (r.ok() && r.pos() - au.offset != au.au_size)
    r.fail(StatusCode::corrupt, "reference stream: au_size does not match the access unit's data", size_at);
}

RefStatus read(const uint8_t* data, size_t size, uint32_t V, bool entropy, RefStream& out, RefSyntaxSink* sink) {
  Reader r(data, size, sink);
  out = RefStream{};
  out.total_bytes = size;
  if (size == 0) r.fail(StatusCode::truncated, "reference stream: empty", 0);
  while (r.ok() && r.pos() < size) {
    r.set_where("AU " + std::to_string(out.aus.size()) + " at byte " + std::to_string(r.pos()));
    AccessUnit au;
    read_au(r, au, V, entropy);
    if (r.ok()) out.aus.push_back(std::move(au));
  }
  return r.status();
}

}  // namespace

bool is_ref_stream(const uint8_t* data, size_t size) {
  return size >= 4 && data[0] == 0xF0 && data[1] == 0x01 && data[2] == 0 && data[3] == 0;
}

const char* transform_name(uint8_t transform) {
  static const char* const names[8] = {"lifting", "DCT", "LD", "lifting+LD", "DCT+LD", "5", "6", "7"};
  return names[transform & 7];
}

RefStatus read_ref_structure(const uint8_t* data, size_t size, RefStream& out) {
  return read(data, size, 0, false, out, nullptr);
}

RefStatus decode_ref_stream(const uint8_t* data, size_t size, uint32_t num_vertices, RefStream& out,
                            RefSyntaxSink* sink) {
  if (num_vertices == 0) {
    RefStatus st;
    st.code = StatusCode::corrupt;
    st.message = "reference stream: a key frame without vertices";
    return st;
  }
  return read(data, size, num_vertices, true, out, sink);
}

}  // namespace famc::mpeg
