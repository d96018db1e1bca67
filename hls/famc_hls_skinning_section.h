// The parser's skinning section (docs/bitstream.md, "Skinning section"): the number of clusters K; the
// vertex partition as (partition_symbol, partition_run_minus1) pairs, expanded into the cluster of every
// vertex; the cluster centres; each cluster's list of adjacent clusters; eta per vertex whose cluster
// has neighbours; the neighbour weights as bit planes, MSB plane first, all W weights of a plane before
// the next; then per vertex its weights, their sum check and its own weight. Produces the skin_k,
// centre, nb_count, nb, weight and vtx_skin tokens.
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

// Its states: parser_states::skinning_section (spec/parser_states.def).
class SkinningSection : parser_states::skinning_section {
 public:
  void begin(ParserDatapath& dp) {
    dp.element.start_fl<famc::SyntaxId::num_clusters_minus1>();
    state = SK_NUM_CLUSTERS_MINUS1;
  }
  // The states that decode a multi-bin element: the parser runs its bins, then step() consumes its value.
  bool decodes_element() const { return multi_bin(static_cast<unsigned>(state)); }
  uint64_t clusters() const { return to_u64(num_clusters); }  // K, once the section is done

  // done: the section's syntax is complete.
  template <class In>
  Step step(In& in, ParserDatapath& dp, const StreamParams& stream) {
    const int64_t value = dp.element.value();
    const uint64_t K = to_u64(num_clusters);
    switch (static_cast<unsigned>(state)) {
      case SK_NUM_CLUSTERS_MINUS1: {
        num_clusters = static_cast<uint64_t>(value) + 1;
        cluster_index_bits = index_bits(to_u64(num_clusters));
        dp.emit(skin_k_token(to_u64(num_clusters)));
        if (num_clusters > 1) {
          vertex = 0;
          start_partition_symbol(dp);
        } else {
          begin_centres(dp, stream);
        }
        return Step::busy;
      }
      case SK_PARTITION_SYMBOL: {
        partition_symbol = static_cast<uint64_t>(value);
        dp.element.start_uegk<famc::SyntaxId::partition_run_minus1>(famc::ctx::skinning_partition_run.index,
                                                                    famc::ctx::skinning_partition_run.index);
        state = SK_PARTITION_RUN_MINUS1;
        return Step::busy;
      }
      case SK_PARTITION_RUN_MINUS1: {
        if (to_u64(partition_symbol) > K - 1) {
          dp.fail(famc::ErrorId::partition_symbol);
          return Step::busy;
        }
        if (static_cast<uint64_t>(value) >= to_u64(stream.num_vertices) - to_u64(vertex)) {
          dp.fail(famc::ErrorId::partition_run);
          return Step::busy;
        }
        run_left = static_cast<uint64_t>(value) + 1;
        state = SK_PARTITION_FILL;
        return Step::busy;
      }
      case SK_PARTITION_FILL: {
        vertex_cluster[to_u64(vertex)] = partition_symbol;
        vertex = vertex + 1;
        run_left = run_left - 1;
        if (run_left == 0) {
          if (vertex == stream.num_vertices)
            begin_centres(dp, stream);
          else
            start_partition_symbol(dp);
        }
        return Step::busy;
      }
      case SK_CLUSTER_CENTRE: {
        const unsigned a = static_cast<unsigned>(axis);
        centre[a] = static_cast<uint64_t>(value);
        if (a < 2) {
          axis = a + 1;
          dp.element.start_fl<famc::SyntaxId::cluster_centre>(static_cast<unsigned>(stream.grid_bits));
          return Step::busy;
        }
        dp.emit(centre_token(to_u64(cluster), to_u64(centre[0]), to_u64(centre[1]), to_u64(centre[2])));
        axis = 0;
        cluster = cluster + 1;
        if (cluster != num_clusters) {
          dp.element.start_fl<famc::SyntaxId::cluster_centre>(static_cast<unsigned>(stream.grid_bits));
        } else {
          cluster = 0;
          if (num_clusters > 1)
            start_num_neighbours(dp);
          else
            state = SK_SINGLE_CLUSTER;
        }
        return Step::busy;
      }
      case SK_NUM_NEIGHBOURS: {
        const uint64_t count = static_cast<uint64_t>(value);
        if (count > kMaxNeighbours || count >= K) {
          dp.fail(famc::ErrorId::num_neighbours);
          return Step::busy;
        }
        num_neighbours = count;
        neighbour_count[to_u64(cluster)] = count;
        dp.emit(nb_count_token(to_u64(cluster), count));
        neighbour_slot = 0;
        prev_neighbour = -1;
        if (count > 0)
          start_neighbour(dp);
        else
          next_cluster_list(dp);
        return Step::busy;
      }
      case SK_NEIGHBOUR: {
        if (value >= static_cast<int64_t>(K) || value == static_cast<int64_t>(to_u64(cluster)) ||
            value <= static_cast<int64_t>(prev_neighbour)) {
          dp.fail(famc::ErrorId::neighbour_index);
          return Step::busy;
        }
        dp.emit(nb_token(to_u64(neighbour_slot), to_u64(cluster), value));
        prev_neighbour = value;
        neighbour_slot = neighbour_slot + 1;
        if (neighbour_slot == num_neighbours)
          next_cluster_list(dp);
        else
          start_neighbour(dp);
        return Step::busy;
      }
      case SK_SINGLE_CLUSTER: {
        neighbour_count[0] = 0;
        dp.emit(nb_count_token(0, 0));
        begin_eta();
        return Step::busy;
      }
      case SK_ETA: {
        if (num_clusters == 1) {  // no cluster has neighbours: no eta is coded
          begin_weights(stream);
          return Step::busy;
        }
        const uint64_t v = to_u64(vertex);
        const unsigned neighbours = static_cast<unsigned>(neighbour_count[to_u64(vertex_cluster[v])]);
        if (neighbours > 0) {
          unsigned b = 0;
          if (!dp.decision(in, famc::ctx::skinning_eta.index, b)) return Step::stall;
          vertex_eta[v] = b;
          if (b) num_weights = to_u64(num_weights) + neighbours;
        } else {
          vertex_eta[v] = false;
        }
        vertex = vertex + 1;
        if (vertex == stream.num_vertices) begin_weights(stream);
        return Step::busy;
      }
      case SK_NEIGHBOUR_WEIGHT: {
        unsigned b = 0;
        if (!dp.decision(in, famc::ctx::skinning_weight.index, b)) return Step::stall;
        const uint64_t i = to_u64(weight_index);
        const unsigned plane = static_cast<unsigned>(bit_plane);
        const uint64_t above = plane == static_cast<unsigned>(stream.weight_bits) ? 0 : to_u64(neighbour_weight[i]);
        neighbour_weight[i] = above | (uint64_t{b} << plane);
        weight_index = weight_index + 1;
        if (weight_index == num_weights) {
          weight_index = 0;
          if (plane == 0)
            begin_weight_check();
          else
            bit_plane = plane - 1;
        }
        return Step::busy;
      }
      default: {  // SK_WEIGHT_CHECK
        const uint64_t v = to_u64(vertex);
        const uint64_t own_cluster = K > 1 ? to_u64(vertex_cluster[v]) : 0;
        const bool eta = K > 1 && vertex_eta[v];
        const unsigned neighbours = eta ? static_cast<unsigned>(neighbour_count[own_cluster]) : 0;
        const uint64_t total = uint64_t{1} << static_cast<unsigned>(stream.weight_bits);
        if (to_u64(vertex_weights_sent) < neighbours) {
          const uint64_t w = to_u64(neighbour_weight[to_u64(weight_index)]);
          weight_sum = to_u64(weight_sum) + w;
          dp.emit(weight_token(w));
          vertex_weights_sent = vertex_weights_sent + 1;
          weight_index = weight_index + 1;
          return Step::busy;
        }
        if (eta && to_u64(weight_sum) > total) {
          dp.fail(famc::ErrorId::weight_sum);
          return Step::busy;
        }
        dp.emit(vtx_skin_token(own_cluster, v, eta ? 1 : 0, total - to_u64(weight_sum)));
        vertex_weights_sent = 0;
        weight_sum = 0;
        vertex = vertex + 1;
        return vertex == stream.num_vertices ? Step::done : Step::busy;
      }
    }
  }

 private:
  void start_partition_symbol(ParserDatapath& dp) {
    dp.element.start_fl<famc::SyntaxId::partition_symbol>(static_cast<unsigned>(cluster_index_bits),
                                                          famc::ctx::skinning_partition_symbol.index);
    state = SK_PARTITION_SYMBOL;
  }
  void begin_centres(ParserDatapath& dp, const StreamParams& stream) {
    cluster = 0;
    axis = 0;
    dp.element.start_fl<famc::SyntaxId::cluster_centre>(static_cast<unsigned>(stream.grid_bits));
    state = SK_CLUSTER_CENTRE;
  }
  void start_num_neighbours(ParserDatapath& dp) {
    dp.element.start_uegk<famc::SyntaxId::num_neighbours>(famc::ctx::skinning_neighbour_count.index,
                                                          famc::ctx::skinning_neighbour_count.index);
    state = SK_NUM_NEIGHBOURS;
  }
  void start_neighbour(ParserDatapath& dp) {
    dp.element.start_fl<famc::SyntaxId::neighbour>(static_cast<unsigned>(cluster_index_bits),
                                                   famc::ctx::skinning_neighbour_index.index);
    state = SK_NEIGHBOUR;
  }
  void next_cluster_list(ParserDatapath& dp) {
    cluster = cluster + 1;
    if (cluster == num_clusters)
      begin_eta();
    else
      start_num_neighbours(dp);
  }
  void begin_eta() {
    vertex = 0;
    num_weights = 0;
    state = SK_ETA;
  }
  void begin_weights(const StreamParams& stream) {
    weight_index = 0;
    bit_plane = stream.weight_bits;  // Qw + 1 planes: Qw .. 0
    if (num_weights > 0)
      state = SK_NEIGHBOUR_WEIGHT;
    else
      begin_weight_check();
  }
  void begin_weight_check() {
    vertex = 0;
    vertex_weights_sent = 0;
    weight_index = 0;
    weight_sum = 0;
    state = SK_WEIGHT_CHECK;
  }

  uint_t<4> state;
  uint_t<kClusterCountBits> num_clusters;           // K
  uint_t<3> cluster_index_bits;                     // index_bits(K)
  uint_t<kClusterBits> partition_symbol;            // of the current (symbol, run) pair
  uint_t<kVertexCountBits> vertex;                  // the vertex being partitioned, given eta, or checked
  uint_t<kVertexCountBits> run_left;                // vertices of the run still to fill
  uint_t<kClusterCountBits> cluster;                // whose centre or neighbour list is decoded
  uint_t<2> axis;                                   // of the next centre coordinate
  uint_t<16> centre[3];
  uint_t<4> num_neighbours, neighbour_slot;         // of the current cluster's list
  int_t<8> prev_neighbour;                          // the list's previous entry (-1 before the first)
  uint_t<kWeightCountBits> num_weights, weight_index;  // W; the weight being decoded or handed over
  uint_t<4> bit_plane;                              // of the weights, Qw .. 0
  uint_t<4> vertex_weights_sent;                    // of the vertex being checked
  uint_t<16> weight_sum;                            // of the vertex being checked
  uint_t<kClusterBits> vertex_cluster[kMaxVertices];
  bool vertex_eta[kMaxVertices];
  uint_t<4> neighbour_count[kMaxClusters];
  uint_t<13> neighbour_weight[kMaxWeights];         // vertex order, neighbour order
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
