// `famc efficiency`: how close the M coder gets to its probability model, per syntax part of a CABAC
// stream (coder1, coder2, coder3; docs/results.md, "Entropy-coder efficiency").
//
// For every bin the golden decoder decodes (through its observer, dec/decoder_observer.h):
//  - ideal bits: the adaptive code length under the context model, -log2 p(bin) with p the model
//    probability of the context's state before the bin, p_LPS(s) = 0.5 * alpha^s,
//    alpha = (0.01875 / 0.5)^(1/63) (the model the H.264 state machine approximates); 1 bit per bypass bin.
//  - coded bits: what the engine spent on the bin, log2(codIRange before / sub-range chosen), i.e. the
//    renormalisation shifts plus the change of log2(codIRange). Unlike counting the shifts alone (which
//    pushes the fraction of a bit that cheap bins accumulate onto whichever bin renormalises next, often
//    of another syntax part), this telescopes exactly: the coded bits of a section's bins plus its
//    framing (the 9 initial bits, the terminating bin, the flush and the byte alignment) are the
//    section's payload bits.
// Bins are attributed to the syntax element they belong to (the observer reports an element after its
// bins) and the elements to the parts below.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/status.h"

namespace famc::vectors {

enum EfficiencyPart : int {
  kPartImeshOrder = 0,      // vertex_order_present, coded_to_original
  kPartImeshPositions,      // position_delta
  kPartImeshConnectivity,   // corner0..2_delta
  kPartSkinPartition,       // num_clusters_minus1, partition_symbol, partition_run_minus1
  kPartSkinCentres,         // cluster_centre
  kPartSkinNeighbours,      // num_neighbours, neighbour
  kPartSkinWeights,         // eta, neighbour_weight
  kPartSegmentHeader,       // n_frames_minus1 .. level_two_prefix_ctx; coder1: magnitude_planes
  // DCT rows of the motion array, then of the three residual arrays
  kPartMotionSide,          // skip_flag, p, abs_dim_res, dim_res_sign (coder1: p, f_minus1): the delta prediction
  kPartMotionCbf,           // coded_block_flag
  kPartMotionSigMap,        // significant_coeff_flag, last_significant_coeff_flag
  kPartMotionLevels,        // abs_level_minus1 (coder1: its bit planes)
  kPartMotionSigns,         // coeff_sign_flag
  kPartResidualSide,
  kPartResidualCbf,
  kPartResidualSigMap,
  kPartResidualLevels,
  kPartResidualSigns,
  kNumEfficiencyParts
};

// Name of a part for reports, e.g. "residual: significance map".
const char* efficiency_part_name(int part);

struct PartTally {
  uint64_t regular_bins = 0, bypass_bins = 0;
  double ideal_bits = 0;  // adaptive code length under the context model
  double coded_bits = 0;  // what the engine spent
  PartTally& operator+=(const PartTally& o);
};

struct EfficiencyReport {
  PartTally parts[kNumEfficiencyParts];
  uint64_t streams = 0, stream_bits = 0;
  uint64_t raw_bits = 0;        // stream header and section byte counts (no CABAC)
  uint64_t cabac_sections = 0;
  uint64_t section_bits = 0;    // CABAC section payloads
  double framing_bits = 0;      // section_bits minus the coded bits of all bins
  PartTally total() const;      // all parts
  EfficiencyReport& operator+=(const EfficiencyReport& o);
};

// Decodes `stream` with the golden decoder and adds its tallies to `report` (so that several streams
// can be summed). Precondition: a coder1, coder2 or coder3 stream; a nary stream (no CABAC) gives
// StatusCode::unsupported_version. On a decoding error the report is left unchanged and the
// decoder's status returned.
Status measure_coder_efficiency(const std::vector<uint8_t>& stream, EfficiencyReport& report);

// The report as a Markdown table: per part the bins, ideal and coded bits, coded / ideal, share of
// the stream; then the totals and the framing.
std::string format_efficiency(const EfficiencyReport& report);

}  // namespace famc::vectors
