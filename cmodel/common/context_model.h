// Context models: the adaptive probability state (pStateIdx, valMPS) of one binary source.
//
// Initialisation rule (one rule for all of famc; docs/cabac.md): every context has a 7-bit init value
// preCtxState in 1..126, mapped as in ITU-T H.264 clause 9.3.1.1 (eq. 9-5 with m = 0, n = preCtxState):
//   preCtxState <= 63: pStateIdx = 63 - preCtxState, valMPS = 0
//   otherwise:         pStateIdx = preCtxState - 64, valMPS = 1
// famc has no slice QP, so H.264's QP-dependent slope m is dropped. kEquiprobableInit (64) gives
// pStateIdx 0, valMPS 1: p = 0.5.
#pragma once

#include <cstddef>
#include <cstdint>

#include "common/cabac_tables.h"

namespace famc {

constexpr uint8_t kEquiprobableInit = 64;

struct ContextModel {
  uint8_t pStateIdx = 0;  // 6 bits: 0..62 for regular contexts
  uint8_t valMPS = 0;     // 1 bit

  // Precondition: 1 <= preCtxState <= 126.
  static constexpr ContextModel from_init(uint8_t preCtxState) {
    return preCtxState <= 63 ? ContextModel{static_cast<uint8_t>(63 - preCtxState), 0}
                             : ContextModel{static_cast<uint8_t>(preCtxState - 64), 1};
  }
  friend constexpr bool operator==(ContextModel a, ContextModel b) {
    return a.pStateIdx == b.pStateIdx && a.valMPS == b.valMPS;
  }
  friend constexpr bool operator!=(ContextModel a, ContextModel b) { return !(a == b); }
};

// Probability-state update after coding `bin` (H.264 clause 9.3.3.2.1, the same in encoder and decoder).
inline void update_context(ContextModel& ctx, int bin) {
  if (bin != ctx.valMPS) {
    if (ctx.pStateIdx == 0) ctx.valMPS = static_cast<uint8_t>(1 - ctx.valMPS);
    ctx.pStateIdx = kTransIdxLps[ctx.pStateIdx];
  } else {
    ctx.pStateIdx = kTransIdxMps[ctx.pStateIdx];
  }
}

// A fixed-size set of contexts. A value type: copying it is the snapshot, assigning it back restores.
template <size_t N>
struct ContextSet {
  ContextModel ctx[N];

  static constexpr size_t size() { return N; }
  // Initialises context i from init[i]; precondition: every init[i] in 1..126.
  void init(const uint8_t (&init_values)[N]) {
    for (size_t i = 0; i < N; ++i) ctx[i] = ContextModel::from_init(init_values[i]);
  }
  void init_all(uint8_t preCtxState) {
    for (size_t i = 0; i < N; ++i) ctx[i] = ContextModel::from_init(preCtxState);
  }
  ContextModel& operator[](size_t i) { return ctx[i]; }
  const ContextModel& operator[](size_t i) const { return ctx[i]; }
};

}  // namespace famc
