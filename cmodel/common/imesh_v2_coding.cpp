#include "common/imesh_v2_coding.h"

#include <algorithm>

namespace famc {

unsigned triangle_k(const std::array<uint16_t, 3>& a, const std::array<uint16_t, 3>& b,
                    const std::array<uint16_t, 3>& o, int axis, const AcState& s, unsigned cmax) {
  const int32_t x = a[axis], y = b[axis], z = o[axis];
  const int32_t lo = std::min(x, std::min(y, z)), hi = std::max(x, std::max(y, z));
  const unsigned extent = ac_class(static_cast<uint32_t>(hi - lo) >> 1);
  return ((extent < cmax ? extent : cmax) + s.k(cmax) + 1) >> 1;
}

unsigned encode_ac(BinEncoder& enc, AcContexts ctx, unsigned k, int32_t v, unsigned cmax) {
  const uint32_t m = static_cast<uint32_t>(v < 0 ? -int64_t{v} : int64_t{v});
  const unsigned c = ac_class(m);
  enc.encode_decision(ctx.eq[k], c == k);
  if (c != k) {
    const bool up = c > k;
    if (k != 0 && k != cmax) enc.encode_decision(ctx.up[k], up);
    if (up)
      encode_tu(enc, BinContexts{ctx.more_up[k], 2}, c - k - 1, cmax - k - 1);
    else
      encode_tu(enc, BinContexts{ctx.more_down[k], 2}, k - 1 - c, k - 1);
  }
  if (c == 0) return c;
  if (c >= 2) {
    enc.encode_decision(ctx.mantissa[c], (m >> (c - 2)) & 1);
    for (unsigned i = 2; i < c; ++i) enc.encode_bypass((m >> (c - 1 - i)) & 1);
  }
  enc.encode_bypass(v < 0);
  return c;
}

void encode_gate_symbol(BinEncoder& enc, ImeshV2Contexts& ctx, GateSymbol previous, GateSymbol s) {
  encode_tu(enc, BinContexts{ctx.gate_symbol[static_cast<unsigned>(previous)], kGateSymbols - 1},
            static_cast<uint32_t>(s), kGateSymbols - 1);
}

uint32_t ImeshV2Boundary::add_edge(uint32_t from, uint32_t to, uint32_t opp) {
  const uint32_t e = static_cast<uint32_t>(edges_.size());
  if (to >= last_into_.size()) last_into_.resize(size_t{to} + 1, kNone);
  edges_.push_back({from, to, opp, e, e, last_into_[to], true, false});
  last_into_[to] = e;
  return e;
}

void ImeshV2Boundary::unlink(uint32_t e) {
  Edge& x = edges_[e];
  edges_[x.prev].next = x.next;
  edges_[x.next].prev = x.prev;
  x.prev = x.next = e;
  x.alive = false;
}

void ImeshV2Boundary::cancel_with_next(uint32_t e) {
  if (!edges_[e].alive) return;
  const uint32_t n = edges_[e].next;
  if (n != e && edges_[n].from == edges_[e].to && edges_[n].to == edges_[e].from) unlink(n), unlink(e);
}

uint32_t ImeshV2Boundary::gate() {
  while (!stack_.empty()) {
    const Edge& e = edges_[stack_.back()];
    if (e.alive && !e.border) return stack_.back();
    stack_.pop_back();
  }
  return kNone;
}

void ImeshV2Boundary::start(uint32_t x, uint32_t y, uint32_t z) {
  const uint32_t e0 = add_edge(x, y, z), e1 = add_edge(y, z, x), e2 = add_edge(z, x, y);
  edges_[e0].next = e1, edges_[e1].next = e2, edges_[e2].next = e0;
  edges_[e0].prev = e2, edges_[e1].prev = e0, edges_[e2].prev = e1;
  stack_.push_back(e0);
}

void ImeshV2Boundary::border(uint32_t g) {
  edges_[g].border = true;
  stack_.pop_back();
  const uint32_t n = edges_[g].next;
  if (edges_[n].alive && !edges_[n].border) stack_.push_back(n);
}

void ImeshV2Boundary::attach(uint32_t g, uint32_t v, bool v_is_new) {
  const uint32_t a = edges_[g].from, b = edges_[g].to;
  const uint32_t p = edges_[g].prev, n = edges_[g].next;
  const uint32_t e1 = add_edge(a, v, b), e2 = add_edge(v, b, a);
  // Replace g by e1 e2 on its loop (a loop of g alone becomes the loop e1 e2).
  edges_[g].alive = false;
  const uint32_t before = p == g ? e2 : p, after = n == g ? e1 : n;
  edges_[before].next = e1, edges_[e1].prev = before;
  edges_[e1].next = e2, edges_[e2].prev = e1;
  edges_[e2].next = after, edges_[after].prev = e2;
  edges_[g].prev = edges_[g].next = g;
  // A vertex already on a boundary (not next to the gate): splice the loops at it, i.e. swap the
  // successors of e1 and of the newest other live edge into v. On one loop this splits it in two,
  // on two loops it joins them.
  if (!v_is_new && p != g && v != edges_[p].from && v != edges_[n].to) {
    uint32_t in = last_into_[v];
    while (in != kNone && (!edges_[in].alive || in == e1)) in = edges_[in].prev_into;
    if (in != kNone) {
      const uint32_t out = edges_[in].next;
      edges_[e1].next = out, edges_[out].prev = e1;
      edges_[in].next = e2, edges_[e2].prev = in;
    }
  }
  // Cancel reversed neighbours: the shared edge is interior from now on.
  cancel_with_next(edges_[e1].prev);
  cancel_with_next(e1);
  cancel_with_next(edges_[e2].prev);
  cancel_with_next(e2);
  stack_.pop_back();
  const bool l = edges_[e1].alive, r = edges_[e2].alive;
  if (l && r) {
    stack_.push_back(e1);
    stack_.push_back(e2);
  } else if (r) {
    stack_.push_back(e2);
  } else if (l) {
    stack_.push_back(e1);
  }
}

ImeshV2Unseen::ImeshV2Unseen(uint32_t n) : tree_(size_t{n} + 1), n_(n), left_(n) {
  for (uint32_t j = 1; j <= n; ++j) tree_[j] = j & (0u - j);  // every index untaken: lowbit(j) of them
  for (top_ = n ? 1 : 0; top_ != 0 && top_ <= (n >> 1); top_ <<= 1) {
  }
}

uint32_t ImeshV2Unseen::rank(uint32_t i) const {
  uint32_t s = 0;
  for (uint32_t j = i; j > 0; j &= j - 1) s += tree_[j];
  return s;
}

uint32_t ImeshV2Unseen::at(uint32_t r) const {
  uint32_t pos = 0;
  for (uint32_t step = top_; step > 0; step >>= 1)
    if (pos + step <= n_ && tree_[pos + step] <= r) pos += step, r -= tree_[pos];
  return pos;
}

void ImeshV2Unseen::take(uint32_t i) {
  for (uint32_t j = i + 1; j <= n_; j += j & (0u - j)) --tree_[j];
  --left_;
}

namespace {
// The rank of the first untaken index above prev (size() when there is none: the cycle's start).
uint32_t order_origin(const ImeshV2Unseen& unseen, int64_t prev) {
  return unseen.rank(static_cast<uint32_t>(prev + 1));
}
}  // namespace

int32_t order_delta(const ImeshV2Unseen& unseen, int64_t prev, uint32_t o) {
  const int64_t n = unseen.size();
  int64_t u = (int64_t{unseen.rank(o)} - order_origin(unseen, prev)) % n;
  if (u < 0) u += n;
  return static_cast<int32_t>(u <= (n - 1) / 2 ? u : u - n);
}

uint32_t order_index(const ImeshV2Unseen& unseen, int64_t prev, int32_t d) {
  const int64_t n = unseen.size();
  if (d < -(n >> 1) || d > (n - 1) >> 1) return UINT32_MAX;
  int64_t t = (int64_t{order_origin(unseen, prev)} + d) % n;
  if (t < 0) t += n;
  return unseen.at(static_cast<uint32_t>(t));
}

std::array<int32_t, 3> parallelogram_prediction(const std::array<uint16_t, 3>& a, const std::array<uint16_t, 3>& b,
                                                const std::array<uint16_t, 3>& o, unsigned grid_bits) {
  const int32_t hi = (int32_t{1} << grid_bits) - 1;
  std::array<int32_t, 3> p{};
  for (int i = 0; i < 3; ++i) {
    const int32_t q = int32_t{a[i]} + int32_t{b[i]} - int32_t{o[i]};
    p[i] = q < 0 ? 0 : q > hi ? hi : q;
  }
  return p;
}

}  // namespace famc
