// Tables of the H.264/AVC binary arithmetic coder (the "M coder") used by every famc tier.
// Source: ITU-T Rec. H.264 (and ISO/IEC 14496-10), clause 9.3.3.2.1.1, Table 9-44 (rangeTabLPS) and
// Table 9-45 (transIdxLPS, transIdxMPS). Every entry was checked against the standard's tables
// (cross-checked with an independent public transcription; tests/common/test_tables.cpp re-derives the
// properties the standard's design implies).
#pragma once

#include <cstdint>

namespace famc {

constexpr int kNumCabacStates = 64;  // pStateIdx 0..63; 63 is reserved for the terminate bin

// rangeTabLPS[pStateIdx][qCodIRangeIdx]: 8-bit LPS sub-range for each state and quarter of the 9-bit range.
extern const uint8_t kRangeTabLps[kNumCabacStates][4];
// State transition after an LPS / an MPS.
extern const uint8_t kTransIdxLps[kNumCabacStates];
extern const uint8_t kTransIdxMps[kNumCabacStates];

// Cost in bits of coding an LPS / an MPS in state pStateIdx, in units of 2^-15 bit (Q15), rounded to
// nearest: round(-log2(p) * 32768) with p_LPS(s) = 0.5 * alpha^s, alpha = (0.01875 / 0.5)^(1/63), the
// probability model the H.264 state machine approximates (Marpe et al. 2003, sec. III.C). State 63 is
// never used by a regular context; it takes the value of state 62. Not part of the bitstream: only the
// encoder's rate estimator uses it.
constexpr int kCostFracBits = 15;
extern const uint32_t kCostLps[kNumCabacStates];
extern const uint32_t kCostMps[kNumCabacStates];

}  // namespace famc
