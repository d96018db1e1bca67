#include "dec/imesh_section_v2.h"

#include "common/imesh_v2_coding.h"
#include "dec/section_framer.h"
#include "dec/trace.h"

namespace famc::detail {

static_assert(sizeof(ImeshV2Contexts) == ctx::imesh_v2_count * sizeof(ContextModel), "ImeshV2Contexts: contexts.def");

template <class T>
Status decode_imesh_v2(const SectionBytes& b, const StreamHeader& h, ImeshOutput& out, T& trace) {
  OpenSection<T> section(b, trace, SectionKind::imesh, 0, ErrorId::imesh_truncated);
  if (!section.started()) return section.status();
  typename T::Section::Bins& dec = section.bins();
  ImeshV2Contexts ctx;
  ctx.init();
  section.hooks().add_context_set(&ctx, ctx::imesh_v2_count, context_base(ContextSetId::imesh_v2));
  const uint32_t V = h.num_vertices, T_count = h.num_triangles;
  const unsigned G = h.grid_bits;
  const int32_t grid_max = (int32_t{1} << G) - 1;
  // Everything grows with the elements decoded (push_back), never from V and T up front.
  out.coded_to_original.clear();
  out.positions.clear();
  out.triangles.clear();
  AcState position_state[3];
  // A new vertex: its residual on each axis, added to the prediction, checked against the grid.
  // gate: the gate edge of a vertex new at a gate (its class estimates also from the triangle across
  // it), else null (the running estimates alone).
  auto new_vertex = [&](const std::array<int32_t, 3>& pred, const ImeshV2Boundary::Edge* gate) {
    const int32_t c = static_cast<int32_t>(out.positions.size());
    std::array<uint16_t, 3> p = {0, 0, 0};
    for (int a = 0; a < 3 && dec.ok(); ++a) {
      const int32_t r = section.element(SyntaxId::position_residual, c, a, [&] {
        const unsigned k = gate ? triangle_k(out.positions[gate->from], out.positions[gate->to], out.positions[gate->opp],
                                             a, position_state[a], G)
                                : position_state[a].k(G);
        unsigned cls = 0;
        const int32_t v = decode_ac(dec, AcContexts::position(ctx), k, G, cls);
        position_state[a].update(cls);
        return v;
      });
      const int32_t q = pred[a] + r;
      if (q < 0 || q > grid_max) {
        dec.fail(ErrorId::position_range);
        break;
      }
      p[a] = static_cast<uint16_t>(q);
    }
    out.positions.push_back(p);
  };
  auto last_position = [&]() -> std::array<int32_t, 3> {
    if (out.positions.empty()) return {0, 0, 0};
    const auto& q = out.positions.back();
    return {q[0], q[1], q[2]};
  };

  ImeshV2Boundary boundary;
  GateSymbol previous = GateSymbol::c;
  for (uint32_t t = 0; t < T_count && dec.ok();) {
    const uint32_t g = boundary.gate();
    if (g == ImeshV2Boundary::kNone) {
      // A start triangle: each corner a new vertex (predicted from the corner before it) or an index.
      uint32_t idx[3] = {0, 0, 0};
      for (int j = 0; j < 3 && dec.ok(); ++j) {
        const int is_new = section.element(SyntaxId::start_vertex_new, static_cast<int32_t>(t), j,
                                           [&] { return dec.decode_decision(ctx.start_vertex_new); });
        const uint32_t N = static_cast<uint32_t>(out.positions.size());
        if (is_new) {
          if (N >= V) {
            dec.fail(ErrorId::triangle_index);
            break;
          }
          std::array<int32_t, 3> pred = last_position();
          if (j > 0) pred = {out.positions[idx[j - 1]][0], out.positions[idx[j - 1]][1], out.positions[idx[j - 1]][2]};
          new_vertex(pred, nullptr);
          idx[j] = N;
        } else {
          idx[j] = section.element(SyntaxId::vertex_index, static_cast<int32_t>(t), j,
                                   [&] { return decode_fl(dec, BinContexts::bypass(), index_bits(N)); });
          if (idx[j] >= N) {
            dec.fail(ErrorId::triangle_index);
            break;
          }
        }
      }
      if (!dec.ok()) break;
      boundary.start(idx[0], idx[1], idx[2]);
      out.triangles.push_back({idx[0], idx[1], idx[2]});
      ++t;
      continue;
    }
    const GateSymbol s = static_cast<GateSymbol>(section.element(SyntaxId::gate_symbol, static_cast<int32_t>(t), -1, [&] {
      return static_cast<int64_t>(decode_gate_symbol(dec, ctx, previous));
    }));
    previous = s;
    if (s == GateSymbol::b) {
      boundary.border(g);
      continue;
    }
    const int flipped = section.element(SyntaxId::triangle_flipped, static_cast<int32_t>(t), -1,
                                        [&] { return dec.decode_decision(ctx.triangle_flipped); });
    const ImeshV2Boundary::Edge e = boundary.edge(g);
    const uint32_t N = static_cast<uint32_t>(out.positions.size());
    uint32_t v = 0;
    switch (s) {
      case GateSymbol::c: {
        if (N >= V) {
          dec.fail(ErrorId::triangle_index);
          break;
        }
        new_vertex(parallelogram_prediction(out.positions[e.from], out.positions[e.to], out.positions[e.opp], G), &e);
        v = N;
        break;
      }
      case GateSymbol::r: v = boundary.right_vertex(g); break;
      case GateSymbol::l: v = boundary.left_vertex(g); break;
      default:
        v = section.element(SyntaxId::vertex_index, static_cast<int32_t>(t), -1,
                            [&] { return decode_fl(dec, BinContexts::bypass(), index_bits(N)); });
        if (v >= N) dec.fail(ErrorId::triangle_index);
        break;
    }
    if (!dec.ok()) break;
    boundary.attach(g, v, s == GateSymbol::c);
    out.triangles.push_back(flipped ? std::array<uint32_t, 3>{e.from, e.to, v} : std::array<uint32_t, 3>{e.to, e.from, v});
    ++t;
  }
  // The isolated vertices, each predicted from the one before it.
  while (dec.ok() && out.positions.size() < V) new_vertex(last_position(), nullptr);

  const int order_present = dec.ok() ? section.element(SyntaxId::vertex_order_present, -1, -1, [&] { return dec.decode_bypass(); }) : 0;
  if (order_present) {
    ImeshV2Unseen unseen(V);
    const unsigned cmax = V >> 1 ? ac_class(V >> 1) : 1;
    AcState order_state;
    int64_t prev = -1;
    for (uint32_t c = 0; c < V && dec.ok(); ++c) {
      const int32_t d = section.element(SyntaxId::order_delta, static_cast<int32_t>(c), -1, [&] {
        return decode_ac(dec, AcContexts::order(ctx), order_state, cmax);
      });
      const uint32_t o = order_index(unseen, prev, d);
      if (o == UINT32_MAX) {
        dec.fail(ErrorId::vertex_order);
        break;
      }
      unseen.take(o);
      out.coded_to_original.push_back(o);
      prev = o;
    }
  }
  const Status st = section.close();
  if (st.ok() && !order_present)
    for (uint32_t c = 0; c < V; ++c) out.coded_to_original.push_back(c);
  return st;
}

template Status decode_imesh_v2(const SectionBytes&, const StreamHeader&, ImeshOutput&, NoTrace&);
template Status decode_imesh_v2(const SectionBytes&, const StreamHeader&, ImeshOutput&, Trace&);
template Status decode_imesh_v2(const SectionBytes&, const StreamHeader&, ImeshOutput&, ParseTrace&);

}  // namespace famc::detail
