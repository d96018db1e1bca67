// Coding tools of the version 2 I mesh section (docs/bitstream.md, "Version 2: I mesh section"),
// shared by the encoder (enc/imesh_writer_v2) and the golden decoder (dec/imesh_section_v2):
//
//   AC          the adaptive-class binarization of a signed value: its class (bit length of the
//               magnitude) coded relative to a running class estimate k on contexts indexed by k,
//               then the mantissa (first bin on a context of the class, the others bypass) and a
//               bypass sign;
//   Boundary    the traversal state: the boundary of the triangles decoded so far as circular lists
//               of directed edges, and the stack of gates. Encoder and decoder run the same updates,
//               so the coded gate symbols only say where the next triangle's third vertex is;
//   Unseen      the original indices not yet taken by the vertex order, by rank (order_delta).
//
// All are plain integer code; the decoders are templates on the bin decoder (common/binarization.h).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "common/binarization.h"
#include "common/imesh_v2_contexts.h"

namespace famc {

// The contexts of one AC element (position_residual or order_delta).
struct AcContexts {
  ContextModel* eq;                   // [k]
  ContextModel* up;                   // [k]
  ContextModel (*more_up)[2];         // [k][min(i, 1)]
  ContextModel (*more_down)[2];       // [k][min(i, 1)]
  ContextModel* mantissa;             // [c]

  static AcContexts position(ImeshV2Contexts& c) {
    return {c.position_class_eq, c.position_class_up, c.position_class_more_up, c.position_class_more_down,
            c.position_mantissa};
  }
  static AcContexts order(ImeshV2Contexts& c) {
    return {c.order_class_eq, c.order_class_up, c.order_class_more_up, c.order_class_more_down, c.order_mantissa};
  }
};

// The running class estimate of one AC value stream: acc is 4 x an exponentially weighted mean of the
// classes coded (weight 1/4 for the newest); k = min((acc + 2) >> 2, cmax). acc <= 4 * 20 + 3.
struct AcState {
  uint8_t acc = 0;
  unsigned k(unsigned cmax) const {
    const unsigned e = (acc + 2u) >> 2;
    return e < cmax ? e : cmax;
  }
  void update(unsigned c) { acc = static_cast<uint8_t>(acc - (acc >> 2) + c); }
};

// AC on a running class estimate (updated with the class coded).
template <class Bins>
int32_t decode_ac(Bins& dec, AcContexts ctx, AcState& s, unsigned cmax);
inline void encode_ac(BinEncoder& enc, AcContexts ctx, AcState& s, int32_t v, unsigned cmax);

// Bit length of m: 0 for 0, else floor(log2 m) + 1.
constexpr unsigned ac_class(uint32_t m) {
  unsigned c = 0;
  while (c < 32 && (m >> c) != 0) ++c;
  return c;
}

// The class estimate of a new vertex's residual on one axis from the triangle across its gate
// (a, b and the opposite vertex o) and the axis' running estimate s: the mean, rounded up, of s.k(cmax)
// and the class of half the triangle's extent on that axis (at most cmax).
unsigned triangle_k(const std::array<uint16_t, 3>& a, const std::array<uint16_t, 3>& b,
                    const std::array<uint16_t, 3>& o, int axis, const AcState& s, unsigned cmax);

// AC with class estimate k. Preconditions: 1 <= cmax <= kImeshV2MaxClass, k <= cmax, |v| < 2^cmax.
// Returns the class coded.
unsigned encode_ac(BinEncoder& enc, AcContexts ctx, unsigned k, int32_t v, unsigned cmax);

// Decodes one AC value, |v| < 2^cmax (every bin string decodes to a value in range: the class
// is bounded by cmax by its truncated-unary bins); `c` is set to its class.
template <class Bins>
int32_t decode_ac(Bins& dec, AcContexts ctx, unsigned k, unsigned cmax, unsigned& c_out) {
  unsigned c = k;
  if (!dec.decode_decision(ctx.eq[k])) {
    const bool up = k == 0 ? true : k == cmax ? false : dec.decode_decision(ctx.up[k]) != 0;
    if (up) {
      const unsigned d = decode_tu(dec, BinContexts{ctx.more_up[k], 2}, cmax - k - 1);
      c = k + 1 + d;
    } else {
      const unsigned d = decode_tu(dec, BinContexts{ctx.more_down[k], 2}, k - 1);
      c = k - 1 - d;
    }
  }
  c_out = c;
  if (c == 0) return 0;
  uint32_t m = 1;
  if (c >= 2) {
    m = (m << 1) | static_cast<uint32_t>(dec.decode_decision(ctx.mantissa[c]));
    for (unsigned i = 2; i < c; ++i) m = (m << 1) | static_cast<uint32_t>(dec.decode_bypass());
  }
  return dec.decode_bypass() ? -static_cast<int32_t>(m) : static_cast<int32_t>(m);
}

template <class Bins>
int32_t decode_ac(Bins& dec, AcContexts ctx, AcState& s, unsigned cmax) {
  unsigned c = 0;
  const int32_t v = decode_ac(dec, ctx, s.k(cmax), cmax, c);
  s.update(c);
  return v;
}
inline void encode_ac(BinEncoder& enc, AcContexts ctx, AcState& s, int32_t v, unsigned cmax) {
  s.update(encode_ac(enc, ctx, s.k(cmax), v, cmax));
}

// gate_symbol: TU(4) on gate_symbol[previous][bin].
void encode_gate_symbol(BinEncoder& enc, ImeshV2Contexts& ctx, GateSymbol previous, GateSymbol s);
template <class Bins>
GateSymbol decode_gate_symbol(Bins& dec, ImeshV2Contexts& ctx, GateSymbol previous) {
  return static_cast<GateSymbol>(
      decode_tu(dec, BinContexts{ctx.gate_symbol[static_cast<unsigned>(previous)], kGateSymbols - 1}, kGateSymbols - 1));
}

// The traversal state. Edge e runs from `from` to `to` (coded vertex indices) with the triangle that
// made it on its left; `opp` is that triangle's third vertex (the parallelogram prediction's
// opposite vertex). Live edges form circular doubly linked lists, one per boundary loop.
// Memory: 2 edges per triangle plus 3 per start triangle (the decoder appends them as it decodes),
// and the gate stack (at most one entry per edge).
class ImeshV2Boundary {
 public:
  struct Edge {
    uint32_t from, to, opp;
    uint32_t prev, next;
    uint32_t prev_into;  // the edge made before this one that also ends at `to` (kNone: none)
    bool alive;
    bool border;  // coded as gate_symbol B: no triangle is attached to it
  };
  static constexpr uint32_t kNone = UINT32_MAX;

  // The current gate: the top of the stack after dropping dead and border edges; kNone when empty.
  uint32_t gate();
  const Edge& edge(uint32_t e) const { return edges_[e]; }
  // L: the vertex before the gate on its loop; R: the vertex after it.
  uint32_t left_vertex(uint32_t g) const { return edges_[edges_[g].prev].from; }
  uint32_t right_vertex(uint32_t g) const { return edges_[edges_[g].next].to; }

  // A start triangle (x, y, z): a new loop x->y->z->x; its first edge becomes the gate.
  void start(uint32_t x, uint32_t y, uint32_t z);
  // gate_symbol B at gate g: g becomes a border edge; the gate moves to the next edge of its loop
  // when that edge is live and no border, else the stack is popped.
  void border(uint32_t g);
  // The triangle (b, a, v) across gate g = a->b: g is replaced by a->v and v->b. When v is not new and
  // is neither the vertex before a nor the one after b on the loop, the loops are spliced at v (the
  // successors of a->v and of the newest other live edge into v swapped, if there is one). Then each
  // of the two new edges is cancelled with a neighbour on its loop that is its reverse (the edge is
  // interior from then on). The next gate: v->b with a->v beneath it when both remain; the one that
  // remains; else the stack is popped.
  void attach(uint32_t g, uint32_t v, bool v_is_new);  // v_is_new: v is on no boundary
  size_t edges_created() const { return edges_.size(); }

 private:
  uint32_t add_edge(uint32_t from, uint32_t to, uint32_t opp);
  void unlink(uint32_t e);
  // Unlinks e and its successor when that is e reversed (live e only).
  void cancel_with_next(uint32_t e);
  std::vector<Edge> edges_;
  std::vector<uint32_t> last_into_;  // per vertex: the newest edge ending at it (kNone: none)
  std::vector<uint32_t> stack_;
};

// The original indices 0 .. n-1 not taken yet, by rank: order_delta codes a vertex's original index as
// a distance in this list, so the indices already taken cost nothing. A Fenwick tree of counts:
// n counters of at most bit length of n bits, 2 x bit length of n accesses per rank or lookup.
class ImeshV2Unseen {
 public:
  explicit ImeshV2Unseen(uint32_t n);
  uint32_t size() const { return left_; }
  // The number of indices not taken below i (i <= n).
  uint32_t rank(uint32_t i) const;
  // The index of rank r. Precondition: r < size().
  uint32_t at(uint32_t r) const;
  // Precondition: i < n, not taken.
  void take(uint32_t i);

 private:
  std::vector<uint32_t> tree_;  // tree_[j] (1-based): the untaken indices in (j - lowbit(j), j]
  uint32_t n_, left_, top_;     // top_: the largest power of two <= n (0 for n = 0)
};

// order_delta of original index o after prev (-1 before the first): the distance, in the list of the
// untaken indices taken as a cycle, from the first untaken index above prev, symmetrised to
// -(n >> 1) .. (n - 1) >> 1 with n = unseen.size(). Precondition: o untaken.
int32_t order_delta(const ImeshV2Unseen& unseen, int64_t prev, uint32_t o);
// Its inverse: the original index, or UINT32_MAX when d is outside the symmetrised range.
// Precondition: unseen.size() > 0.
uint32_t order_index(const ImeshV2Unseen& unseen, int64_t prev, int32_t d);

// The prediction of a new vertex's position: the parallelogram a + b - o clipped to the grid
// (a new vertex at a gate), or the position `p` itself (a start triangle's or an isolated vertex:
// the previous corner of its start triangle, else the last coded vertex, else the origin).
std::array<int32_t, 3> parallelogram_prediction(const std::array<uint16_t, 3>& a, const std::array<uint16_t, 3>& b,
                                                const std::array<uint16_t, 3>& o, unsigned grid_bits);

}  // namespace famc
