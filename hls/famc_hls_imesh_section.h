// The parser's I mesh section (docs/bitstream.md, "I mesh section"): the vertex order (a flag, then
// when present coded_to_original[c] for every coded vertex, checked to be a permutation), the frame-0
// positions (position_delta per axis against the previous vertex, each inside the grid) and the
// triangles (corner<c>_delta, corner 0 against the previous triangle's corner 0, corners 1 and 2
// against corner 0; every index a vertex). Produces the order, perm, x0 and tri tokens.
#pragma once

#include "famc_hls_binarizer.h"
#include "famc_hls_limits.h"
#include "famc_hls_parser_states.h"
#include "famc_hls_stream_header.h"
#include "famc_hls_tokens.h"
#include "famc_hls_types.h"
#include "spec/famc_spec.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

// Its states: parser_states::imesh_section (spec/parser_states.def).
class ImeshSection : parser_states::imesh_section {
 public:
  void begin() { state = IM_VERTEX_ORDER_PRESENT; }
  // The states that decode a multi-bin element: the parser runs its bins, then step() consumes its value.
  bool decodes_element() const { return multi_bin(static_cast<unsigned>(state)); }

  // done: the section's syntax is complete.
  template <class In>
  Step step(In& in, ParserDatapath& dp, const StreamParams& stream) {
    const int64_t value = dp.element.value();
    switch (static_cast<unsigned>(state)) {
      case IM_VERTEX_ORDER_PRESENT: {
        unsigned b = 0;
        if (!dp.bypass(in, b)) return Step::stall;
        vertex_order_present = b;
        dp.emit(order_token(b));
        coded_index = 0;
        if (vertex_order_present)
          state = IM_SEEN_CLEAR;
        else
          begin_positions(dp);
        return Step::busy;
      }
      case IM_SEEN_CLEAR: {
        original_seen[to_u64(coded_index)] = false;
        coded_index = coded_index + 1;
        if (coded_index == stream.num_vertices) {
          coded_index = 0;
          dp.element.start_fl<famc::SyntaxId::coded_to_original>(static_cast<unsigned>(stream.vertex_index_bits));
          state = IM_CODED_TO_ORIGINAL;
        }
        return Step::busy;
      }
      case IM_CODED_TO_ORIGINAL: {
        const uint64_t original = static_cast<uint64_t>(value);
        if (original >= to_u64(stream.num_vertices) || original_seen[original]) {
          dp.fail(famc::ErrorId::vertex_order);
          return Step::busy;
        }
        original_seen[original] = true;
        dp.emit(perm_token(to_u64(coded_index), value));
        coded_index = coded_index + 1;
        if (coded_index == stream.num_vertices) {
          coded_index = 0;
          begin_positions(dp);
        } else {
          dp.element.start_fl<famc::SyntaxId::coded_to_original>(static_cast<unsigned>(stream.vertex_index_bits));
        }
        return Step::busy;
      }
      case IM_POSITION_DELTA: {
        const unsigned a = static_cast<unsigned>(axis);
        const int_t<34> sum = static_cast<int64_t>(to_u64(prev_position[a])) + value;  // 33-bit signed before the check
        const int64_t position = static_cast<int64_t>(sum);
        if (position < 0 || position > (int64_t{1} << static_cast<unsigned>(stream.grid_bits)) - 1) {
          dp.fail(famc::ErrorId::position_range);
          return Step::busy;
        }
        prev_position[a] = static_cast<uint64_t>(position);
        if (a < 2) {
          axis = a + 1;
          start_position_delta(dp, a + 1);
          return Step::busy;
        }
        dp.emit(x0_token(to_u64(coded_index), to_u64(prev_position[0]), to_u64(prev_position[1]),
                         to_u64(prev_position[2])));
        axis = 0;
        coded_index = coded_index + 1;
        if (coded_index != stream.num_vertices) {
          start_position_delta(dp, 0);
          return Step::busy;
        }
        triangle = 0;
        if (stream.num_triangles == 0) return Step::done;
        prev_corner0 = 0;
        corner = 0;
        start_corner_delta(dp, 0);
        state = IM_CORNER_DELTA;
        return Step::busy;
      }
      default: {  // IM_CORNER_DELTA
        const unsigned c = static_cast<unsigned>(corner);
        corner_delta[c] = value;
        if (c < 2) {
          corner = c + 1;
          start_corner_delta(dp, c + 1);
          return Step::busy;
        }
        // all three deltas decoded: form the indices, then check them in order
        const int_t<34> i0w = static_cast<int64_t>(to_u64(prev_corner0)) + static_cast<int64_t>(corner_delta[0]);
        const int_t<35> i1w = static_cast<int64_t>(i0w) + static_cast<int64_t>(corner_delta[1]);
        const int_t<35> i2w = static_cast<int64_t>(i0w) + static_cast<int64_t>(corner_delta[2]);
        const int64_t i0 = static_cast<int64_t>(i0w), i1 = static_cast<int64_t>(i1w), i2 = static_cast<int64_t>(i2w);
        const int64_t vmax = static_cast<int64_t>(to_u64(stream.num_vertices));
        if (i0 < 0 || i0 >= vmax || i1 < 0 || i1 >= vmax || i2 < 0 || i2 >= vmax) {
          dp.fail(famc::ErrorId::triangle_index);
          return Step::busy;
        }
        dp.emit(tri_token(to_u64(triangle), i0, i1, i2));
        prev_corner0 = static_cast<uint64_t>(i0);
        corner = 0;
        triangle = triangle + 1;
        if (triangle == stream.num_triangles) return Step::done;
        start_corner_delta(dp, 0);
        return Step::busy;
      }
    }
  }

 private:
  void begin_positions(ParserDatapath& dp) {
    axis = 0;
    prev_position[0] = prev_position[1] = prev_position[2] = 0;
    start_position_delta(dp, 0);
    state = IM_POSITION_DELTA;
  }
  static void start_position_delta(ParserDatapath& dp, unsigned a) {
    dp.element.start_uegk<famc::SyntaxId::position_delta>(famc::ctx::imesh_position_prefix.at(a, 0),
                                                          famc::ctx::imesh_position_prefix.at(a, 1));
  }
  static void start_corner_delta(ParserDatapath& dp, unsigned c) {
    const unsigned first = famc::ctx::imesh_triangle_prefix.at(c, 0), rest = famc::ctx::imesh_triangle_prefix.at(c, 1);
    if (c == 0)
      dp.element.start_uegk<famc::SyntaxId::corner0_delta>(first, rest);
    else if (c == 1)
      dp.element.start_uegk<famc::SyntaxId::corner1_delta>(first, rest);
    else
      dp.element.start_uegk<famc::SyntaxId::corner2_delta>(first, rest);
  }

  uint_t<3> state;
  bool vertex_order_present;
  uint_t<kVertexCountBits> coded_index;         // c, the vertex being decoded
  uint_t<2> axis;                               // of the next position_delta
  uint_t<16> prev_position[3];                  // the previous vertex's position (0 before vertex 0)
  uint_t<kTriangleCountBits> triangle;          // t, the triangle being decoded
  uint_t<2> corner;                             // of the next corner delta
  int_t<32> corner_delta[3];
  uint_t<kVertexBits> prev_corner0;             // corner 0 of the previous triangle (0 before triangle 0)
  bool original_seen[kMaxVertices];             // coded_to_original values so far (the permutation check)
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
