#include "enc/imesh_writer_v2.h"

#include <algorithm>
#include <stdexcept>

#include "common/imesh_v2_coding.h"

namespace famc {
namespace {

constexpr uint32_t kUnset = UINT32_MAX;

// The traversal of docs/bitstream.md ("Version 2: I mesh section", encoder side): at each gate a->b the
// first unvisited triangle (in list order) holding the edge b->a, else the first holding a->b (a
// flipped neighbour), else gate_symbol B; with the stack empty, the first unvisited triangle starts
// anew. Vertices are numbered as first met. The sink is told every coded decision in stream order:
//   start_corner(t, j, coded, is_new)    gate(t, symbol, flipped, coded_v, edge)    isolated(coded)
// Returns the vertices in the order met (coded_to_original).
template <class Sink>
std::vector<uint32_t> traverse(uint32_t V, const std::vector<Triangle>& tris, Sink& sink) {
  const uint32_t T = static_cast<uint32_t>(tris.size());
  // Undirected edge -> triangles, for the non-degenerate triangles (sorted: deterministic lookups).
  std::vector<std::pair<uint64_t, uint32_t>> edge_tris;
  edge_tris.reserve(3 * size_t{T});
  auto key = [](uint32_t a, uint32_t b) { return a < b ? (uint64_t{a} << 32 | b) : (uint64_t{b} << 32 | a); };
  for (uint32_t t = 0; t < T; ++t) {
    const Triangle& x = tris[t];
    if (x[0] == x[1] || x[1] == x[2] || x[0] == x[2]) continue;
    for (int j = 0; j < 3; ++j) edge_tris.push_back({key(x[j], x[(j + 1) % 3]), t});
  }
  std::sort(edge_tris.begin(), edge_tris.end());
  std::vector<uint8_t> visited(T, 0);
  std::vector<uint32_t> code_of(V, kUnset), orig_of;
  orig_of.reserve(V);
  auto label = [&](uint32_t u, bool& is_new) {
    is_new = code_of[u] == kUnset;
    if (is_new) code_of[u] = static_cast<uint32_t>(orig_of.size()), orig_of.push_back(u);
    return code_of[u];
  };
  ImeshV2Boundary boundary;
  uint32_t next_start = 0, coded = 0;
  while (coded < T) {
    const uint32_t g = boundary.gate();
    if (g == ImeshV2Boundary::kNone) {
      while (visited[next_start]) ++next_start;
      const uint32_t t = next_start;
      visited[t] = 1;
      uint32_t c[3];
      for (int j = 0; j < 3; ++j) {
        bool is_new = false;
        c[j] = label(tris[t][j], is_new);
        sink.start_corner(coded, j, c[j], is_new);
      }
      boundary.start(c[0], c[1], c[2]);
      ++coded;
      continue;
    }
    const ImeshV2Boundary::Edge e = boundary.edge(g);
    const uint32_t ua = orig_of[e.from], ub = orig_of[e.to];
    uint32_t found = kUnset;
    bool flipped = false;
    auto range = std::equal_range(edge_tris.begin(), edge_tris.end(), std::pair<uint64_t, uint32_t>{key(ua, ub), 0},
                                  [](const auto& x, const auto& y) { return x.first < y.first; });
    for (int pass = 0; pass < 2 && found == kUnset; ++pass)
      for (auto it = range.first; it != range.second && found == kUnset; ++it) {
        if (visited[it->second]) continue;
        const Triangle& x = tris[it->second];
        bool reverse = false;  // holds b->a: the winding of a consistently oriented neighbour
        for (int j = 0; j < 3; ++j) reverse = reverse || (x[j] == ub && x[(j + 1) % 3] == ua);
        if (reverse == (pass == 0)) found = it->second, flipped = !reverse;
      }
    if (found == kUnset) {
      sink.gate(coded, GateSymbol::b, false, 0, e);
      boundary.border(g);
      continue;
    }
    visited[found] = 1;
    const Triangle& x = tris[found];
    const uint32_t uv = x[0] != ua && x[0] != ub ? x[0] : x[1] != ua && x[1] != ub ? x[1] : x[2];
    bool is_new = false;
    const uint32_t v = label(uv, is_new);
    const GateSymbol s = is_new                            ? GateSymbol::c
                         : v == boundary.left_vertex(g)  ? GateSymbol::l
                         : v == boundary.right_vertex(g) ? GateSymbol::r
                                                         : GateSymbol::x;
    sink.gate(coded, s, flipped, v, e);
    boundary.attach(g, v, is_new);
    ++coded;
  }
  for (uint32_t u = 0; u < V; ++u) {
    bool is_new = false;
    const uint32_t c = label(u, is_new);
    if (is_new) sink.isolated(c);
  }
  return orig_of;
}

// Writes the decisions of the traversal, with the positions of s (coded order) and its checks.
class WriterSink {
 public:
  WriterSink(const StreamHeader& h, const ImeshSyntax& s, BinEncoder& w) : h_(h), s_(s), w_(w) { ctx_.init(); }

  void start_corner(uint32_t, int j, uint32_t c, bool is_new) {
    w_.encode_decision(ctx_.start_vertex_new, is_new);
    if (is_new) {
      std::array<int32_t, 3> pred = last();
      if (j > 0) pred = at(start_[j - 1]);
      position(c, pred);
    } else {
      encode_fl(w_, BinContexts::bypass(), c, index_bits(n_));
    }
    start_[j] = c;
  }
  void gate(uint32_t, GateSymbol sym, bool flipped, uint32_t v, const ImeshV2Boundary::Edge& e) {
    encode_gate_symbol(w_, ctx_, previous_, sym);
    previous_ = sym;
    if (sym == GateSymbol::b) return;
    w_.encode_decision(ctx_.triangle_flipped, flipped);
    if (sym == GateSymbol::c)
      position(v, parallelogram_prediction(s_.positions[e.from], s_.positions[e.to], s_.positions[e.opp], h_.grid_bits), &e);
    else if (sym == GateSymbol::x)
      encode_fl(w_, BinContexts::bypass(), v, index_bits(n_));
  }
  void isolated(uint32_t c) { position(c, last()); }

  void order() {
    const uint32_t V = h_.num_vertices;
    w_.encode_bypass(s_.vertex_order_present);
    if (!s_.vertex_order_present) return;
    const unsigned cmax = V >> 1 ? ac_class(V >> 1) : 1;
    AcState state;
    ImeshV2Unseen unseen(V);
    int64_t prev = -1;
    for (uint32_t o : s_.coded_to_original) {
      encode_ac(w_, AcContexts::order(ctx_), state, order_delta(unseen, prev, o), cmax);
      unseen.take(o);
      prev = o;
    }
  }

 private:
  std::array<int32_t, 3> at(uint32_t c) const {
    return {s_.positions[c][0], s_.positions[c][1], s_.positions[c][2]};
  }
  std::array<int32_t, 3> last() const { return n_ == 0 ? std::array<int32_t, 3>{0, 0, 0} : at(n_ - 1); }
  void position(uint32_t c, const std::array<int32_t, 3>& pred, const ImeshV2Boundary::Edge* gate = nullptr) {
    for (int a = 0; a < 3; ++a) {
      const int32_t r = s_.positions[c][a] - pred[a];
      const unsigned k =
          gate ? triangle_k(s_.positions[gate->from], s_.positions[gate->to], s_.positions[gate->opp], a, state_[a], h_.grid_bits)
               : state_[a].k(h_.grid_bits);
      state_[a].update(encode_ac(w_, AcContexts::position(ctx_), k, r, h_.grid_bits));
    }
    ++n_;
  }

  const StreamHeader& h_;
  const ImeshSyntax& s_;
  BinEncoder& w_;
  ImeshV2Contexts ctx_;
  AcState state_[3];
  GateSymbol previous_ = GateSymbol::c;
  uint32_t n_ = 0;  // vertices coded so far
  uint32_t start_[3] = {0, 0, 0};
};

}  // namespace

std::vector<uint32_t> imesh_v2_vertex_order(uint32_t V, const std::vector<Triangle>& triangles) {
  struct {
    void start_corner(uint32_t, int, uint32_t, bool) {}
    void gate(uint32_t, GateSymbol, bool, uint32_t, const ImeshV2Boundary::Edge&) {}
    void isolated(uint32_t) {}
  } nothing;
  return traverse(V, triangles, nothing);
}

std::vector<uint8_t> write_imesh_section_v2(const StreamHeader& h, const ImeshSyntax& s, SectionBits& bits) {
  const std::vector<uint32_t> order = imesh_v2_vertex_order(h.num_vertices, s.triangles);
  for (uint32_t c = 0; c < h.num_vertices; ++c)
    if (order[c] != c) throw std::invalid_argument("version 2 I mesh: the vertices are not in traversal order");
  std::vector<uint8_t> out;
  CabacWriter w(out);
  WriterSink sink(h, s, w);
  traverse(h.num_vertices, s.triangles, sink);
  sink.order();
  w.encode_terminate(1);
  bits.bins.regular += w.bin_counts().regular;
  bits.bins.bypass += w.bin_counts().bypass;
  bits.bins.terminate += w.bin_counts().terminate;
  return out;
}

}  // namespace famc
