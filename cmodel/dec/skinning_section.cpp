#include "dec/skinning_section.h"

#include "common/binarization.h"
#include "dec/section_framer.h"
#include "dec/trace.h"

namespace famc::detail {

// The tracer numbers contexts by their place in the struct (dec/trace.h): a plain array of
// ContextModels in the order of docs/bitstream.md's index column.
static_assert(sizeof(SkinningContexts) == 6 * sizeof(ContextModel), "SkinningContexts: 6 contexts");

template <class T>
Status decode_skinning(const SectionBytes& b, const StreamHeader& h, SkinningOutput& out, T& trace) {
  OpenSection<T> section(b, trace, SectionKind::skinning, 0, ErrorId::skinning_truncated);
  if (!section.started()) return section.status();
  typename T::Section::Bins& dec = section.bins();
  SkinningContexts ctx;
  ctx.init();
  section.hooks().add_context_set(&ctx, 6, kSkinningCtxBase);
  const uint32_t V = h.num_vertices;

  const uint32_t K =
      section.element(SyntaxId::num_clusters_minus1, -1, -1, [&] { return decode_fl(dec, BinContexts::bypass(), 6); }) + 1;
  out.num_clusters = K;
  const unsigned kbits = index_bits(K);
  std::vector<uint32_t> part(V, 0);
  if (K > 1)  // the partition: (symbol, run) pairs, each pair's elements reported
    decode_symbol_runs(dec, BinContexts::one(ctx.partition_symbol), BinContexts::one(ctx.partition_run), part.data(),
                       V, kbits, K - 1, section.hooks());
  out.cluster_of_vertex.assign(part.begin(), part.end());

  out.centres.assign(K, {0, 0, 0});
  for (uint32_t k = 0; k < K && dec.ok(); ++k)
    for (int a = 0; a < 3; ++a)
      out.centres[k][a] = static_cast<int32_t>(section.element(SyntaxId::cluster_centre, static_cast<int32_t>(k), a,
                                                       [&] { return decode_fl(dec, BinContexts::bypass(), h.grid_bits); }));

  out.neighbours.assign(K, {});
  if (K > 1) {
    for (uint32_t k = 0; k < K && dec.ok(); ++k) {
      const int64_t n = section.element(SyntaxId::num_neighbours, static_cast<int32_t>(k), -1, [&] {
        return decode_uegk(dec, BinContexts::one(ctx.neighbour_count), kNeighbourCountParams);
      });
      if (n > static_cast<int64_t>(profile::kMaxClusterNeighbours) || n >= static_cast<int64_t>(K)) {
        dec.fail(ErrorId::num_neighbours);
        break;
      }
      int64_t last = -1;
      for (int64_t i = 0; i < n; ++i) {
        const uint32_t j = section.element(SyntaxId::neighbour, static_cast<int32_t>(k), static_cast<int32_t>(i),
                                   [&] { return decode_fl(dec, BinContexts::one(ctx.neighbour_index), kbits); });
        if (j >= K || j == k || static_cast<int64_t>(j) <= last) {
          dec.fail(ErrorId::neighbour_index);
          break;
        }
        out.neighbours[k].push_back(static_cast<uint8_t>(j));
        last = j;
      }
    }
  }

  out.eta.assign(V, 0);
  out.neighbour_weights.assign(V, {});
  uint64_t num_weights = 0;
  for (uint32_t v = 0; v < V && dec.ok(); ++v) {
    if (out.neighbours[part[v]].empty()) continue;
    out.eta[v] = static_cast<uint8_t>(
        section.element(SyntaxId::eta, static_cast<int32_t>(v), -1, [&] { return dec.decode_decision(ctx.eta); }));
    if (out.eta[v]) num_weights += out.neighbours[part[v]].size();
  }
  std::vector<uint32_t> weights(num_weights, 0);
  const uint64_t mark = section.hooks().mark();  // the weights are one bit-plane coded list: every one is reported at its start
  if (dec.ok() && num_weights > 0)
    decode_bitplanes(dec, BinContexts::one(ctx.weight), weights.data(), weights.size(),
                     static_cast<unsigned>(h.weight_bits) + 1);
  const uint32_t total = 1u << h.weight_bits;
  size_t w = 0;
  for (uint32_t v = 0; v < V && dec.ok(); ++v) {
    if (!out.eta[v]) continue;
    uint32_t sum = 0;
    for (size_t i = 0; i < out.neighbours[part[v]].size(); ++i, ++w) {
      out.neighbour_weights[v].push_back(static_cast<uint16_t>(weights[w]));
      section.hooks().element(SyntaxId::neighbour_weight, static_cast<int32_t>(v), static_cast<int32_t>(i), -1, weights[w], mark);
      sum += weights[w];
    }
    if (sum > total) dec.fail(ErrorId::weight_sum);
  }
  return section.close();
}

template Status decode_skinning(const SectionBytes&, const StreamHeader&, SkinningOutput&, NoTrace&);
template Status decode_skinning(const SectionBytes&, const StreamHeader&, SkinningOutput&, Trace&);
template Status decode_skinning(const SectionBytes&, const StreamHeader&, SkinningOutput&, ParseTrace&);

}  // namespace famc::detail
