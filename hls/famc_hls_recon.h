// Process 4 of the famc HLS decoder: weighted affine (skinned) prediction and reconstruction
// (docs/fixed_point.md, "Prediction" and "Reconstruction"), and the output stream.
//
// Holds the stream-level data it needs in on-chip arrays (I-mesh positions x0, cluster, eta and own
// weight per vertex, the neighbour weights, centres and neighbour lists per cluster) and the current
// segment's motion D_k(t), b_k(t). For each coded vertex, once its three residual rows have arrived, it
// computes for t < n, one (frame, cluster pair) per iteration:
//   q_j  = x0 * 2^24 + D_j(t) (x0 - c_j) + b_j(t) * 2^12                       (Q24, 46-bit)
//   acc += w_j * q_j                                                          (58-bit)
// and after the vertex's last pair
//   p    = (acc + 2^(Qw-1)) >> Qw,   pos = clip((p + r(t) * 2^16 + 2^23) >> 24, 0, 2^G - 1)
// and writes a pos word (frame, vertex, x y z). Frame 0 (x0), the vertex order and the triangles are
// written as they arrive. The end token becomes the end word and the status output.
#pragma once

#include "famc_hls_limits.h"
#include "famc_hls_probe.h"
#include "famc_hls_process.h"
#include "famc_hls_tokens.h"
#include "famc_hls_types.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

#ifndef __SYNTHESIS__
struct ReconStats : ProcessStats {
  uint64_t pair_steps = 0, macs = 0, positions = 0;
};
#endif

class Recon : public Process<Recon, OutToken, ReconStats> {
 public:
  enum State : uint8_t { AWAIT_TOKEN, RECONSTRUCT };

  void reset() {
    state = AWAIT_TOKEN;
    reset_output();
    status.code = to_word(famc::StatusCode::ok);
    status.error = to_word(famc::ErrorId::ok);
    status.process = to_word(famc::ProcessId::parser);
  }

  // True once the stream's end word has been written.
  bool finished() const { return last_written(); }

  // The process's work in one iteration (Process::step): false = stalled on the input.
  template <class In>
  bool work(In& in) {
#pragma HLS ARRAY_PARTITION variable = motion_d dim = 1 complete
#pragma HLS ARRAY_PARTITION variable = motion_b dim = 1 complete
#pragma HLS ARRAY_PARTITION variable = x0 dim = 2 complete
#pragma HLS ARRAY_PARTITION variable = cluster_centre dim = 2 complete
    if (state == AWAIT_TOKEN) {
      if (in.empty()) return false;
      consume(in.read());
    } else {
      reconstruct_pair();
    }
    return true;
  }

  StatusOut status;  // valid once finished
 private:
  void consume(const Token& tk) {
    switch (kind_of(tk)) {
      case famc::TokenKind::stream_hdr:
        grid_bits = get(tk, token::stream_hdr::grid_bits);
        weight_bits = get(tk, token::stream_hdr::weight_bits);
        emit(hdr_word(get(tk, token::stream_hdr::num_p_frames), get(tk, token::stream_hdr::num_vertices),
                      get(tk, token::stream_hdr::num_triangles), get(tk, token::stream_hdr::grid_bits)));
        break;
      case famc::TokenKind::order: emit(order_word(get(tk, token::order::vertex_order_present))); break;
      case famc::TokenKind::perm:
        emit(perm_word(get(tk, token::perm::coded_index), get(tk, token::perm::coded_to_original)));
        break;
      case famc::TokenKind::tri:
        emit(tri_word(get(tk, token::tri::triangle), get(tk, token::tri::corner0), get(tk, token::tri::corner1),
                      get(tk, token::tri::corner2)));
        break;
      case famc::TokenKind::x0: {
        const uint64_t c = get(tk, token::x0::coded_index);
        x0[c][0] = get(tk, token::x0::x);
        x0[c][1] = get(tk, token::x0::y);
        x0[c][2] = get(tk, token::x0::z);
        emit(pos_word(0, c, get(tk, token::x0::x), get(tk, token::x0::y), get(tk, token::x0::z)));
        break;
      }
      case famc::TokenKind::skin_k: weights_received = 0; break;
      case famc::TokenKind::centre: {
        const uint64_t k = get(tk, token::centre::cluster);
        cluster_centre[k][0] = get(tk, token::centre::x);
        cluster_centre[k][1] = get(tk, token::centre::y);
        cluster_centre[k][2] = get(tk, token::centre::z);
        break;
      }
      case famc::TokenKind::nb_count:
        num_neighbours[get(tk, token::nb_count::cluster)] = get(tk, token::nb_count::num_neighbours);
        break;
      case famc::TokenKind::nb:
        neighbour[get(tk, token::nb::cluster)][get(tk, token::nb::neighbour_slot)] = get(tk, token::nb::neighbour);
        break;
      case famc::TokenKind::weight:
        neighbour_weight[to_u64(weights_received)] = get(tk, token::weight::neighbour_weight);
        weights_received = weights_received + 1;
        break;
      case famc::TokenKind::vtx_skin: {
        const uint64_t v = get(tk, token::vtx_skin::vertex);
        vertex_cluster[v] = get(tk, token::vtx_skin::cluster);
        vertex_eta[v] = get(tk, token::vtx_skin::eta) != 0;
        own_weight[v] = get(tk, token::vtx_skin::own_weight);
        break;
      }
      case famc::TokenKind::seg_hdr:
#ifndef __SYNTHESIS__
        ++probe_segments;
#endif
        first_frame = get(tk, token::seg_hdr::first_frame);
        num_frames = get(tk, token::seg_hdr::num_frames);
        weight_offset = 0;
        break;
      case famc::TokenKind::msample: {
        const unsigned a = get(tk, token::msample::param);
        const uint64_t m = static_cast<uint64_t>(get(tk, token::msample::frame)) * kMaxClusters +
                           static_cast<uint64_t>(get(tk, token::msample::cluster));  // [t][k]
        if (a < kDParams)
          motion_d[a][m] = get(tk, token::msample::value);
        else
          motion_b[a - kDParams][m] = get(tk, token::msample::value);
        break;
      }
      case famc::TokenKind::rsample: {
        const unsigned a = get(tk, token::rsample::axis);
        const uint64_t tt = get(tk, token::rsample::frame);
        const uint64_t idx = get(tk, token::rsample::vertex);
        residual[a][tt] = get(tk, token::rsample::value);
        if (a == 2 && tt + 1 == to_u64(num_frames)) {  // the vertex's three rows are complete
          vertex = idx;
          frame = 0;
          pair = 0;
          const uint64_t own = to_u64(vertex_cluster[idx]);
          num_pairs = 1 + (vertex_eta[idx] ? to_u64(num_neighbours[own]) : 0);
        recon_acc_clear:
          for (unsigned i = 0; i < 3; ++i) {
#pragma HLS UNROLL
            accumulator[i] = 0;
          }
          state = RECONSTRUCT;
        }
        break;
      }
      case famc::TokenKind::end:
        status.code = get(tk, token::end::status);
        status.error = get(tk, token::end::error);
        status.process = get(tk, token::end::process);
        emit(end_word(get(tk, token::end::status), get(tk, token::end::error), get(tk, token::end::process)), true);
        break;
      default:
        break;
    }
  }

  // One (frame t, cluster pair j) of the current vertex.
  void reconstruct_pair() {
    const uint64_t v = to_u64(vertex);
    const uint64_t own = to_u64(vertex_cluster[v]);
    const unsigned jj = static_cast<unsigned>(pair);
    uint64_t cj, w;
    if (jj == 0) {
      cj = own;
      w = to_u64(own_weight[v]);
    } else {
      cj = to_u64(neighbour[own][jj - 1]);
      w = to_u64(neighbour_weight[to_u64(weight_offset) + jj - 1]);
    }
    const uint64_t tt = to_u64(frame);
    const uint64_t m = tt * kMaxClusters + cj;
#ifndef __SYNTHESIS__
    ++stats.pair_steps;
#endif
    if (w != 0) {
      // Widths of docs/fixed_point.md ("Prediction"): every intermediate held in its exact width.
      int_t<17> dd[3];
    recon_offset:
      for (unsigned i = 0; i < 3; ++i) {
#pragma HLS UNROLL
        dd[i] = static_cast<int64_t>(to_u64(x0[v][i])) - static_cast<int64_t>(to_u64(cluster_centre[cj][i]));
      }
    recon_axes:
      for (unsigned i = 0; i < 3; ++i) {
#pragma HLS UNROLL
        const int_t<41> xq = static_cast<int64_t>(to_u64(x0[v][i])) * (int64_t{1} << 24);  // x0 * 2^24
        int_t<43> prod[3];                                                                  // D[i][a] * d[a]
      recon_products:
        for (unsigned a = 0; a < 3; ++a) {
#pragma HLS UNROLL
          prod[a] = static_cast<int64_t>(motion_d[3 * i + a][m]) * static_cast<int64_t>(dd[a]);
        }
        const int_t<45> dsum =
            static_cast<int64_t>(prod[0]) + static_cast<int64_t>(prod[1]) + static_cast<int64_t>(prod[2]);
        const int_t<44> bq = static_cast<int64_t>(motion_b[i][m]) * (int64_t{1} << 12);  // b * 2^12
        const int_t<46> q = static_cast<int64_t>(xq) + static_cast<int64_t>(dsum) + static_cast<int64_t>(bq);
        const int_t<58> wq = static_cast<int64_t>(w) * static_cast<int64_t>(q);
        accumulator[i] = static_cast<int64_t>(accumulator[i]) + static_cast<int64_t>(wq);
      }
#ifndef __SYNTHESIS__
      stats.macs += 12;
#endif
    }
    if (jj + 1 < static_cast<unsigned>(num_pairs)) {
      pair = jj + 1;
      return;
    }
    // all pairs of frame t: skinned prediction and reconstruction
    const unsigned qw = static_cast<unsigned>(weight_bits);
    const int64_t gmax = (int64_t{1} << static_cast<unsigned>(grid_bits)) - 1;
    uint64_t out_pos[3];
#ifndef __SYNTHESIS__
    int64_t probe_pred[3], probe_res[3];
#endif
  recon_out:
    for (unsigned i = 0; i < 3; ++i) {
#pragma HLS UNROLL
      const int_t<46> pr = (static_cast<int64_t>(accumulator[i]) + (int64_t{1} << (qw - 1))) >> qw;  // prediction
      const int_t<43> rq = static_cast<int64_t>(residual[i][tt]) * (int64_t{1} << 16);                // r * 2^16
      const int_t<46> sum = static_cast<int64_t>(pr) + static_cast<int64_t>(rq) + (int64_t{1} << 23);
      const int_t<22> s = static_cast<int64_t>(sum) >> 24;
      const int64_t sv = static_cast<int64_t>(s);
      out_pos[i] = static_cast<uint64_t>(sv < 0 ? 0 : sv > gmax ? gmax : sv);
      accumulator[i] = 0;
#ifndef __SYNTHESIS__
      probe_pred[i] = static_cast<int64_t>(pr);
      probe_res[i] = static_cast<int64_t>(residual[i][tt]);
#endif
    }
#ifndef __SYNTHESIS__
    if (probe) {
      const uint16_t pp[3] = {static_cast<uint16_t>(out_pos[0]), static_cast<uint16_t>(out_pos[1]),
                              static_cast<uint16_t>(out_pos[2])};
      probe->on_vertex(probe_segments - 1, static_cast<unsigned>(v), static_cast<unsigned>(to_u64(first_frame) + tt),
                       probe_pred, probe_res, pp);
    }
#endif
    emit(pos_word(to_u64(first_frame) + tt, v, out_pos[0], out_pos[1], out_pos[2]));
#ifndef __SYNTHESIS__
    ++stats.positions;
#endif
    pair = 0;
    frame = frame + 1;
    if (frame == num_frames) {
      weight_offset = to_u64(weight_offset) + to_u64(num_pairs) - 1;
      state = AWAIT_TOKEN;
    }
  }

  uint_t<1> state;
  uint_t<5> grid_bits;                                  // G
  uint_t<4> weight_bits;                                // Qw
  uint_t<kFrameBits> first_frame;                       // of the segment
  uint_t<7> num_frames, frame;                          // n of the segment; t of the current vertex
  uint_t<4> pair, num_pairs;                            // j; 1 + the neighbours the vertex is weighted with
  uint_t<kVertexBits> vertex;                           // the vertex being reconstructed
  uint_t<kWeightCountBits> weights_received, weight_offset;  // neighbour weights; the vertex's first
  int_t<58> accumulator[3];                             // sum_j w_j q_j per axis

  uint_t<16> x0[kMaxVertices][3];                       // I-mesh positions
  uint_t<kClusterBits> vertex_cluster[kMaxVertices];
  bool vertex_eta[kMaxVertices];
  uint_t<13> own_weight[kMaxVertices];
  uint_t<13> neighbour_weight[kMaxWeights];             // vertex order, neighbour order
  uint_t<16> cluster_centre[kMaxClusters][3];
  uint_t<4> num_neighbours[kMaxClusters];
  uint_t<kClusterBits> neighbour[kMaxClusters][kMaxNeighbours];
  int_t<28> motion_d[kDParams][kMaxSegmentFrames * kMaxClusters];                  // D_k(t), Q24, [param][t * 64 + k]
  int_t<32> motion_b[kAffineParams - kDParams][kMaxSegmentFrames * kMaxClusters];  // b_k(t), Q12
  int_t<27> residual[3][kMaxSegmentFrames];             // residual of the current vertex, Q8
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
