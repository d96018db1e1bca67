// The RTL parser's step rules (rtl_sim/famc_parser.sv and its section modules; docs/cycles.md, "The
// model"), by the parser state (famc_pkg::parser_state_e) that takes the steps: what the estimator's
// parser half (cycles/parser_steps.cpp) adds for each state besides the bins it decodes. Grep a
// state's name to find the RTL code a rule mirrors. Header only: the rules sit in the estimator's
// per-element path.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "common/profile.h"
#include "common/stream_format.h"
#include "dec/decoder_observer.h"
#include "spec/famc_spec.h"

namespace famc::cycles::detail {

// ---- steps without a bin ----

// HDR_BYTE (famc_stream_header): one byte of the stream header per step; the header word leaves in
// the last one.
constexpr uint64_t kHdrByteSteps = kStreamHeaderBytes;

// The framing before each section's first element (famc_section_framer): SEC_BYTE_COUNT takes the
// section's byte count (spec/syntax.def: a raw field, the same for every section) one raw byte per
// step, SEC_ENGINE_INIT the engine start (ENGINE_START: the 9 bits of codIOffset, one byte per step),
// SEC_CTX_INIT initialises the section's contexts one per step (a segment: MotionCtx, then
// ResidualCtx).
constexpr uint64_t kSecByteCountSteps = syntax_spec(SyntaxId::segment_bytes).bits / 8;
static_assert(syntax_spec(SyntaxId::imesh_section_bytes).bits == syntax_spec(SyntaxId::segment_bytes).bits &&
                  syntax_spec(SyntaxId::skinning_section_bytes).bits == syntax_spec(SyntaxId::segment_bytes).bits,
              "famc_section_framer reads every section's byte count alike");
constexpr uint64_t kSecEngineInitSteps = 2;
constexpr uint64_t sec_ctx_init_steps(SectionKind section) {
  return static_cast<uint64_t>(section == SectionKind::imesh      ? context_count(ContextSetId::imesh)
                               : section == SectionKind::skinning ? context_count(ContextSetId::skinning)
                                                                  : context_count(ContextSetId::motion) +
                                                                        context_count(ContextSetId::residual));
}

// After SEC_END_OF_SECTION's terminating bin: SEC_ALIGNMENT_ZERO_BITS (the rest of the byte, no byte
// read) and SEC_BYTE_COUNT_CHECK, a step each.
constexpr uint64_t kSecAlignmentZeroBitsSteps = 1;
constexpr uint64_t kSecByteCountCheckSteps = 1;

// After the last section (famc_section_framer): STREAM_TRAILING_BYTES (it reads the end marker),
// STREAM_END (the end word leaves in it), then STREAM_DRAIN, one step: the marker was read already.
constexpr uint64_t kStreamTrailingBytesSteps = 1;
constexpr uint64_t kStreamEndSteps = 1;
constexpr uint64_t kStreamDrainSteps = 1;

// IM_SEEN_CLEAR (famc_imesh_section): when vertex_order_present is 1, the map of the permutation's
// values seen is cleared one entry per step before coded_to_original.
constexpr uint64_t im_seen_clear_steps(uint32_t num_vertices) { return num_vertices; }

// SK_PARTITION_FILL (famc_skinning_section): after a (symbol, run) pair, the run's vertices get
// their cluster one per step.
constexpr uint64_t sk_partition_fill_steps(uint64_t partition_run_minus1) { return partition_run_minus1 + 1; }

// SK_SINGLE_CLUSTER: K = 1, after the centre: the one cluster's empty neighbour list, its nb_count
// word in a step of its own.
constexpr uint64_t kSkSingleClusterSteps = 1;

// SK_ETA's steps without a bin: K > 1, one step per vertex, its eta bin's (a single-bin state) or,
// when its cluster has no neighbours and no eta is coded, one without a bin; K = 1, one step (no eta
// is coded).
constexpr uint64_t sk_eta_steps_without_bin(uint32_t num_vertices, uint32_t num_clusters, uint64_t eta_bins) {
  return num_clusters > 1 ? num_vertices - eta_bins : 1;
}
// SK_NEIGHBOUR_WEIGHT takes one bin per step (single-bin); SK_WEIGHT_CHECK then takes one step per
// word it writes: per vertex its neighbour weights (weight words) and its skin word (with the sum
// check).
constexpr uint64_t kSkWeightCheckStepsPerWord = 1;

// SEG_HEADER_OUT (famc_segment_header): after the last of the segment's level codings
// (SEG_LEVEL_TWO_PREFIX_CTX of coding 3), the segment header word in a step of its own.
constexpr uint32_t kSegLevelCodings = 4;
constexpr uint64_t kSegHeaderOutSteps = 1;

// famc_dct_row's rows in stream order: the 12 K motion rows (per cluster its affine parameters, 9 of
// D and 3 of b), then x, y, z of every coded vertex (their word's array flag 1 .. 3).
constexpr uint32_t kMotionRowsPerCluster = profile::kAffineParams;
constexpr uint32_t kResidualArrays = 3;

// ---- steps of the bins ----

// The syntax elements the RTL decodes in a multi-bin state (spec/parser_states.def: famc_binarizer
// runs the element's bins in consecutive steps, the bypass bins among them can share a step:
// binarizer_element_steps). Every other element is decoded in a single-bin state, one step per bin.
// With bypass bins per step (B > 0), ROW_ABS_LEVEL_MINUS1 decodes abs_level_minus1 and its
// coeff_sign_flag as one element (famc_pkg::elem_level): level_with_sign_element.
constexpr bool binarizer_element(SyntaxId id) {
  return has_parser_state(id) && parser_state_spec(parser_state_of(id)).multi_bin;
}
// The same as a table (a load where the switch would be an indirect jump per element).
struct BinarizerTable {
  bool element[kNumSyntaxIds];
  constexpr BinarizerTable() : element() {
    for (int i = 0; i < kNumSyntaxIds; ++i) element[i] = binarizer_element(static_cast<SyntaxId>(i));
  }
};
inline constexpr BinarizerTable kBinarizer;

// ROW_ABS_LEVEL_MINUS1 with B > 0 bypass bins per step: the level's sign is a bin of its element.
constexpr bool level_with_sign_element(int bypass_per_cycle) { return bypass_per_cycle > 0; }

// The index of the lowest set bit of x != 0.
inline int lowest_set_bit(uint64_t x) {
#if defined(__GNUC__)
  return __builtin_ctzll(x);
#else
  int i = 0;
  while (!(x & 1)) x >>= 1, ++i;
  return i;
#endif
}

inline BinKind bin_kind(uint8_t logged) { return static_cast<BinKind>(logged & BinLog::kKindMask); }

// The steps of one multi-bin element's `size` bins (a parse log's, BinLog) of which `bypass_bins`
// are bypass bins, as famc_binarizer's slices group them: a bin, then (B = bypass_per_cycle > 0) the
// bypass bins after it, up to B bypass bins in the step, while at most one byte is read in the step.
// An element takes a step even without a bin (FL(0)).
inline uint64_t binarizer_element_steps(const uint8_t* bins, size_t size, uint64_t bypass_bins, int B) {
  uint64_t n = size;
  if (B > 0 && bypass_bins == 1 && size >= 2 && bin_kind(bins[size - 1]) == BinKind::bypass) {
    // the common case (a sign after regular bins): the sign joins the last regular bin's step
    // unless both read a byte
    const uint8_t both = bins[size - 2] & bins[size - 1] & BinLog::kReadsByte;
    n = size - (both ? 0 : 1);
  } else if (B > 0 && bypass_bins > 0) {  // a step per bin that does not join the step before
    n = 0;
    bool read = false;
    int bypass = B;  // no step open
    const uint8_t* p = bins;
    const uint8_t* const end = p + size;
    while (p != end) {
      if (end - p >= 8) {
        // A regular or terminating bin opens a step of its own: the bins before the next bypass bin
        // (among the next eight, tested at once: the I mesh's prefixes are long runs of them) are
        // a step each, and the last one's byte read is the open step's.
        uint64_t x = 0;  // bin i in byte i (one load on a little-endian machine)
        for (int i = 0; i < 8; ++i) x |= uint64_t{p[i]} << (8 * i);
        const uint64_t kind = x & 0x0303030303030303u;
        const uint64_t is_bypass = kind & ~(kind >> 1) & 0x0101010101010101u;  // kind 1
        const int before = is_bypass == 0 ? 8 : lowest_set_bit(is_bypass) / 8;
        if (before > 0) {
          n += static_cast<uint64_t>(before);
          read = p[before - 1] & BinLog::kReadsByte;
          bypass = 0;
          p += before;
          continue;
        }
      }
      const uint8_t b = *p++;
      const bool reads = b & BinLog::kReadsByte;
      const bool is_bypass = (b & BinLog::kKindMask) == static_cast<uint8_t>(BinKind::bypass);
      const bool join = is_bypass & (bypass < B) & !(read & reads);
      n += !join;
      read = (join & read) | reads;
      bypass = join ? bypass + 1 : is_bypass;
    }
  }
  return std::max<uint64_t>(n, 1);
}

}  // namespace famc::cycles::detail
