#include "dec/imesh_section.h"

#include "common/binarization.h"
#include "dec/section_framer.h"
#include "dec/trace.h"

namespace famc::detail {

// The tracer numbers contexts by their place in the struct (dec/trace.h): a plain array of
// ContextModels in the order of docs/bitstream.md's index column.
static_assert(sizeof(ImeshContexts) == 12 * sizeof(ContextModel), "ImeshContexts: 12 contexts");

namespace {

template <class Bins>
int64_t decode_signed_uegk(Bins& dec, ContextModel* prefix, unsigned k) {
  return decode_uegk(dec, {prefix, 2}, {k, 16, true});
}

}  // namespace

template <class T>
Status decode_imesh(const SectionBytes& b, const StreamHeader& h, ImeshOutput& out, T& trace) {
  OpenSection<T> section(b, trace, SectionKind::imesh, 0, ErrorId::imesh_truncated);
  if (!section.started()) return section.status();
  typename T::Section::Bins& dec = section.bins();
  ImeshContexts ctx;
  ctx.init();
  section.hooks().add_context_set(&ctx, 12, kImeshCtxBase);
  const uint32_t V = h.num_vertices;
  // The arrays grow with the elements decoded (push_back), not from V and T: a short stream that
  // declares 2^20 vertices and 2^21 triangles costs what it holds, not 34 MiB before its data ends.
  out.coded_to_original.clear();
  out.positions.clear();
  out.triangles.clear();

  const int order_present = section.element(SyntaxId::vertex_order_present, -1, -1, [&] { return dec.decode_bypass(); });
  if (order_present) {
    std::vector<uint8_t> seen(V, 0);
    const unsigned bits = index_bits(V);
    for (uint32_t c = 0; c < V && dec.ok(); ++c) {
      const uint32_t o = section.element(SyntaxId::coded_to_original, static_cast<int32_t>(c), -1,
                                 [&] { return decode_fl(dec, BinContexts::bypass(), bits); });
      if (o >= V || seen[o]) {
        dec.fail(ErrorId::vertex_order);
        break;
      }
      seen[o] = 1;
      out.coded_to_original.push_back(o);
    }
  }

  const int64_t grid_max = (int64_t{1} << h.grid_bits) - 1;
  int64_t prev[3] = {0, 0, 0};
  for (uint32_t c = 0; c < V && dec.ok(); ++c) {
    std::array<uint16_t, 3> position = {0, 0, 0};
    for (int a = 0; a < 3; ++a) {
      const int64_t delta = section.element(SyntaxId::position_delta, static_cast<int32_t>(c), a,
                                    [&] { return decode_signed_uegk(dec, ctx.position_prefix[a], kPositionK); });
      const int64_t v = prev[a] + delta;
      if (v < 0 || v > grid_max) {
        dec.fail(ErrorId::position_range);
        break;
      }
      position[a] = static_cast<uint16_t>(v);
      prev[a] = v;
    }
    out.positions.push_back(position);
  }

  static constexpr SyntaxId kCornerIds[3] = {SyntaxId::corner0_delta, SyntaxId::corner1_delta, SyntaxId::corner2_delta};
  int64_t prev_first = 0;
  for (uint32_t t = 0; t < h.num_triangles && dec.ok(); ++t) {
    int64_t delta[3];
    for (int j = 0; j < 3; ++j)
      delta[j] = section.element(kCornerIds[j], static_cast<int32_t>(t), -1,
                         [&] { return decode_signed_uegk(dec, ctx.triangle_prefix[j], kTriangleK); });
    int64_t idx[3];
    idx[0] = prev_first + delta[0];
    idx[1] = idx[0] + delta[1];
    idx[2] = idx[0] + delta[2];
    std::array<uint32_t, 3> triangle = {0, 0, 0};
    for (int j = 0; j < 3; ++j) {
      if (idx[j] < 0 || idx[j] >= V) {
        dec.fail(ErrorId::triangle_index);
        break;
      }
      triangle[j] = static_cast<uint32_t>(idx[j]);
    }
    out.triangles.push_back(triangle);
    prev_first = idx[0];
  }
  const Status st = section.close();
  if (st.ok() && !order_present)
    for (uint32_t c = 0; c < V; ++c) out.coded_to_original.push_back(c);
  return st;
}

template Status decode_imesh(const SectionBytes&, const StreamHeader&, ImeshOutput&, NoTrace&);
template Status decode_imesh(const SectionBytes&, const StreamHeader&, ImeshOutput&, Trace&);
template Status decode_imesh(const SectionBytes&, const StreamHeader&, ImeshOutput&, ParseTrace&);

}  // namespace famc::detail
