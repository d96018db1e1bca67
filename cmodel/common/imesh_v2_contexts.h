// The context set of the version 2 I mesh section (docs/bitstream.md, "Version 2: I mesh section"),
// in the order of spec/contexts.def (layout imesh_v2). Every context starts from kEquiprobableInit.
#pragma once

#include "common/context_model.h"

namespace famc {

// Classes of the adaptive-class binarization AC: 0 .. kImeshV2MaxClass (a magnitude below 2^20).
constexpr unsigned kImeshV2MaxClass = 20;
constexpr unsigned kImeshV2Classes = kImeshV2MaxClass + 1;
// gate_symbol values, in the order of its truncated-unary bins.
enum class GateSymbol : uint8_t { c = 0, r = 1, l = 2, x = 3, b = 4 };
constexpr unsigned kGateSymbols = 5;

struct ImeshV2Contexts {
  ContextModel gate_symbol[kGateSymbols][kGateSymbols - 1];  // [previous symbol][bin]
  ContextModel triangle_flipped;
  ContextModel start_vertex_new;
  ContextModel position_class_eq[kImeshV2Classes];  // [k]
  ContextModel position_class_up[kImeshV2Classes];  // [k]
  ContextModel position_class_more_up[kImeshV2Classes][2];
  ContextModel position_class_more_down[kImeshV2Classes][2];
  ContextModel position_mantissa[kImeshV2Classes];  // [c]
  ContextModel order_class_eq[kImeshV2Classes];
  ContextModel order_class_up[kImeshV2Classes];
  ContextModel order_class_more_up[kImeshV2Classes][2];
  ContextModel order_class_more_down[kImeshV2Classes][2];
  ContextModel order_mantissa[kImeshV2Classes];
  void init() {
    ContextModel* c = &gate_symbol[0][0];
    for (size_t i = 0; i < sizeof(*this) / sizeof(ContextModel); ++i) c[i] = ContextModel::from_init(kEquiprobableInit);
  }
};

}  // namespace famc
