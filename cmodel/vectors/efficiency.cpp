#include "vectors/efficiency.h"

#include <cinttypes>
#include <cmath>
#include <cstdio>

#include "common/byte_source.h"
#include "common/stream_format.h"
#include "dec/decoder.h"
#include "vectors/dumps.h"

namespace famc::vectors {
namespace {

constexpr int kNoPart = -1;

// The part of an element; DCT row elements go to the motion or the residual parts by their array.
int part_of(const SyntaxEvent& e) {
  const int rows = e.idx[0] == kArrayMotion ? kPartMotionSide : kPartResidualSide;
  switch (e.id) {
    case SyntaxId::vertex_order_present:
    case SyntaxId::coded_to_original:
    case SyntaxId::order_delta: return kPartImeshOrder;
    case SyntaxId::position_delta:
    case SyntaxId::position_residual: return kPartImeshPositions;
    case SyntaxId::corner0_delta:
    case SyntaxId::corner1_delta:
    case SyntaxId::corner2_delta:
    case SyntaxId::gate_symbol:
    case SyntaxId::triangle_flipped:
    case SyntaxId::start_vertex_new:
    case SyntaxId::vertex_index: return kPartImeshConnectivity;
    case SyntaxId::num_clusters_minus1:
    case SyntaxId::partition_symbol:
    case SyntaxId::partition_run_minus1: return kPartSkinPartition;
    case SyntaxId::cluster_centre: return kPartSkinCentres;
    case SyntaxId::num_neighbours:
    case SyntaxId::neighbour: return kPartSkinNeighbours;
    case SyntaxId::eta:
    case SyntaxId::neighbour_weight: return kPartSkinWeights;
    case SyntaxId::n_frames_minus1:
    case SyntaxId::log2_dct_length:
    case SyntaxId::step_d:
    case SyntaxId::step_b:
    case SyntaxId::step_residual:
    case SyntaxId::level_k_minus1:
    case SyntaxId::level_two_prefix_ctx:
    case SyntaxId::magnitude_planes: return kPartSegmentHeader;
    case SyntaxId::skip_flag:
    case SyntaxId::p:
    case SyntaxId::abs_dim_res:
    case SyntaxId::dim_res_sign:
    case SyntaxId::f_minus1: return rows;
    case SyntaxId::coded_block_flag: return rows + (kPartMotionCbf - kPartMotionSide);
    case SyntaxId::significant_coeff_flag:
    case SyntaxId::last_significant_coeff_flag: return rows + (kPartMotionSigMap - kPartMotionSide);
    case SyntaxId::abs_level_minus1: return rows + (kPartMotionLevels - kPartMotionSide);
    case SyntaxId::coeff_sign_flag: return rows + (kPartMotionSigns - kPartMotionSide);
    default: return kNoPart;  // raw header fields, end_of_section (framing)
  }
}

// p_LPS of state s under the model of the H.264 state machine (Marpe et al. 2003, sec. III.C).
double model_lps_probability(int state) {
  static const double alpha = std::pow(0.01875 / 0.5, 1.0 / 63.0);
  return 0.5 * std::pow(alpha, state);
}

class EfficiencyObserver final : public DecoderObserver {
 public:
  explicit EfficiencyObserver(EfficiencyReport& r) : r_(r) {}

  void on_section(const SectionEvent& s) override {
    if (s.section == SectionKind::header) return;
    ++r_.cabac_sections;
    r_.section_bits += uint64_t{s.bytes} * 8;
    // The engine starts with codIRange = 510 after reading 9 bits (H.264 clause 9.3.1.2).
    prev_bits_ = s.byte_offset * 8 + 9;
    prev_range_ = 510;
  }

  void on_bin(const BinEvent& b) override {
    const double coded = static_cast<double>(b.bit_position - prev_bits_) + std::log2(prev_range_) -
                         std::log2(static_cast<double>(b.range));
    prev_bits_ = b.bit_position;
    prev_range_ = b.range;
    if (b.kind == BinKind::terminate) return;  // framing: counted as the section's remainder
    coded_bins_ += coded;
    if (b.kind == BinKind::bypass) {
      ++pending_.bypass_bins;
      pending_.ideal_bits += 1;
    } else {
      ++pending_.regular_bins;
      const double lps = model_lps_probability(b.state_before);
      pending_.ideal_bits -= std::log2(b.bin == b.mps_before ? 1 - lps : lps);
    }
    pending_.coded_bits += coded;
  }

  void on_syntax(const SyntaxEvent& e) override {
    const int part = part_of(e);
    if (part == kNoPart) {
      unattributed_ += pending_.regular_bins + pending_.bypass_bins;
    } else {
      r_.parts[part] += pending_;
    }
    pending_ = {};
  }

  // Bins not followed by an element of a part (none in a valid stream: the decoder reports every
  // element after its bins).
  uint64_t unattributed() const { return unattributed_ + pending_.regular_bins + pending_.bypass_bins; }
  double coded_bins() const { return coded_bins_; }

 private:
  EfficiencyReport& r_;
  PartTally pending_;
  uint64_t prev_bits_ = 0;
  double prev_range_ = 510;
  double coded_bins_ = 0;
  uint64_t unattributed_ = 0;
};

double ratio(double a, double b) { return b > 0 ? a / b : 0; }

}  // namespace

const char* efficiency_part_name(int part) {
  static const char* const names[kNumEfficiencyParts] = {
      "I mesh: vertex order",       "I mesh: positions",          "I mesh: connectivity",
      "skinning: partition",        "skinning: centres",          "skinning: neighbours",
      "skinning: eta and weights",  "segment header",             "motion: side info (skip, p, f-1)",
      "motion: coded_block_flag",   "motion: significance map",   "motion: levels",
      "motion: signs",              "residual: side info (skip, p, f-1)", "residual: coded_block_flag",
      "residual: significance map", "residual: levels",           "residual: signs"};
  return part >= 0 && part < kNumEfficiencyParts ? names[part] : "?";
}

PartTally& PartTally::operator+=(const PartTally& o) {
  regular_bins += o.regular_bins, bypass_bins += o.bypass_bins;
  ideal_bits += o.ideal_bits, coded_bits += o.coded_bits;
  return *this;
}

PartTally EfficiencyReport::total() const {
  PartTally t;
  for (const PartTally& p : parts) t += p;
  return t;
}

EfficiencyReport& EfficiencyReport::operator+=(const EfficiencyReport& o) {
  for (int p = 0; p < kNumEfficiencyParts; ++p) parts[p] += o.parts[p];
  streams += o.streams, stream_bits += o.stream_bits, raw_bits += o.raw_bits;
  cabac_sections += o.cabac_sections, section_bits += o.section_bits;
  framing_bits += o.framing_bits;
  return *this;
}

Status measure_coder_efficiency(const std::vector<uint8_t>& stream, EfficiencyReport& report) {
  {
    MemoryByteSource src(stream.data(), stream.size());
    StreamHeader h;
    const Status st = read_stream_header(src, h);
    if (!st.ok()) return st;
    if (h.entropy_coder == EntropyCoder::nary)
      return Status::of(ErrorId::efficiency_nary);
  }
  EfficiencyReport r;
  EfficiencyObserver obs(r);
  DecoderSink sink;
  MemoryByteSource src(stream.data(), stream.size());
  const Status st = decode_stream(src, sink, &obs);
  if (!st.ok()) return st;
  if (obs.unattributed() != 0)  // would mean the decoder's observer hooks broke their contract
    return Status::of(ErrorId::efficiency_orphan_bins);
  r.streams = 1;
  r.stream_bits = uint64_t{stream.size()} * 8;
  r.raw_bits = r.stream_bits - r.section_bits;
  r.framing_bits = static_cast<double>(r.section_bits) - obs.coded_bins();
  report += r;
  return st;
}

std::string format_efficiency(const EfficiencyReport& r) {
  std::string s;
  appendf(s, "| part | regular bins | bypass bins | ideal bits | coded bits | coded / ideal | share of stream |\n");
  appendf(s, "|---|---:|---:|---:|---:|---:|---:|\n");
  const double stream_bits = static_cast<double>(r.stream_bits);
  for (int p = 0; p < kNumEfficiencyParts; ++p) {
    const PartTally& t = r.parts[p];
    if (t.regular_bins + t.bypass_bins == 0) continue;
    appendf(s, "| %s | %" PRIu64 " | %" PRIu64 " | %.0f | %.0f | %.4f | %.2f %% |\n", efficiency_part_name(p),
            t.regular_bins, t.bypass_bins, t.ideal_bits, t.coded_bits, ratio(t.coded_bits, t.ideal_bits),
            100 * ratio(t.coded_bits, stream_bits));
  }
  const PartTally t = r.total();
  appendf(s, "| **all bins** | %" PRIu64 " | %" PRIu64 " | %.0f | %.0f | %.4f | %.2f %% |\n", t.regular_bins,
          t.bypass_bins, t.ideal_bits, t.coded_bits, ratio(t.coded_bits, t.ideal_bits),
          100 * ratio(t.coded_bits, stream_bits));
  appendf(s, "| CABAC framing (init, terminate, flush, alignment; %" PRIu64 " sections) | | | | %.0f | | %.2f %% |\n",
          r.cabac_sections, r.framing_bits, 100 * ratio(r.framing_bits, stream_bits));
  appendf(s, "| raw (stream header, byte counts) | | | | %" PRIu64 " | | %.2f %% |\n", r.raw_bits,
          100 * ratio(static_cast<double>(r.raw_bits), stream_bits));
  appendf(s, "| **stream** (%" PRIu64 " bytes) | | | %.0f | %" PRIu64 " | %.4f | 100 %% |\n", r.stream_bits / 8,
          t.ideal_bits, r.stream_bits, ratio(stream_bits, t.ideal_bits));
  return s;
}

}  // namespace famc::vectors
