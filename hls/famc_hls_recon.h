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
  enum State : uint8_t { R_IDLE, R_RECON };

  void reset() {
    st = R_IDLE;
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
#pragma HLS ARRAY_PARTITION variable = motD dim = 1 complete
#pragma HLS ARRAY_PARTITION variable = motB dim = 1 complete
#pragma HLS ARRAY_PARTITION variable = x0 dim = 2 complete
#pragma HLS ARRAY_PARTITION variable = centre dim = 2 complete
    if (st == R_IDLE) {
      if (in.empty()) return false;
      consume(in.read());
    } else {
      recon_pair();
    }
    return true;
  }

  StatusOut status;  // valid once finished
 private:
  void consume(const Token& tk) {
    switch (kind_of(tk)) {
      case famc::TokenKind::stream_hdr:
        G = get(tk, token::stream_hdr::grid_bits);
        Qw = get(tk, token::stream_hdr::weight_bits);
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
      case famc::TokenKind::skin_k: wcount = 0; break;
      case famc::TokenKind::centre: {
        const uint64_t k = get(tk, token::centre::cluster);
        centre[k][0] = get(tk, token::centre::x);
        centre[k][1] = get(tk, token::centre::y);
        centre[k][2] = get(tk, token::centre::z);
        break;
      }
      case famc::TokenKind::nb_count:
        nnb[get(tk, token::nb_count::cluster)] = get(tk, token::nb_count::num_neighbours);
        break;
      case famc::TokenKind::nb:
        nb[get(tk, token::nb::cluster)][get(tk, token::nb::neighbour_slot)] = get(tk, token::nb::neighbour);
        break;
      case famc::TokenKind::weight:
        wl[to_u64(wcount)] = get(tk, token::weight::neighbour_weight);
        wcount = wcount + 1;
        break;
      case famc::TokenKind::vtx_skin: {
        const uint64_t v = get(tk, token::vtx_skin::vertex);
        cl[v] = get(tk, token::vtx_skin::cluster);
        eta[v] = get(tk, token::vtx_skin::eta) != 0;
        ownw[v] = get(tk, token::vtx_skin::own_weight);
        break;
      }
      case famc::TokenKind::seg_hdr:
#ifndef __SYNTHESIS__
        ++probe_segments;
#endif
        first = get(tk, token::seg_hdr::first_frame);
        n = get(tk, token::seg_hdr::num_frames);
        woff = 0;
        break;
      case famc::TokenKind::msample: {
        const unsigned a = get(tk, token::msample::param);
        const uint64_t m = static_cast<uint64_t>(get(tk, token::msample::frame)) * kMaxClusters +
                           static_cast<uint64_t>(get(tk, token::msample::cluster));  // [t][k]
        if (a < 9)
          motD[a][m] = get(tk, token::msample::value);
        else
          motB[a - 9][m] = get(tk, token::msample::value);
        break;
      }
      case famc::TokenKind::rsample: {
        const unsigned a = get(tk, token::rsample::axis);
        const uint64_t tt = get(tk, token::rsample::frame);
        const uint64_t idx = get(tk, token::rsample::vertex);
        res[a][tt] = get(tk, token::rsample::value);
        if (a == 2 && tt + 1 == to_u64(n)) {  // the vertex's three rows are complete
          vtx = idx;
          t = 0;
          j = 0;
          const uint64_t own = to_u64(cl[idx]);
          npairs = 1 + (eta[idx] ? to_u64(nnb[own]) : 0);
        recon_acc_clear:
          for (unsigned i = 0; i < 3; ++i) {
#pragma HLS UNROLL
            acc[i] = 0;
          }
          st = R_RECON;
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
  void recon_pair() {
    const uint64_t v = to_u64(vtx);
    const uint64_t own = to_u64(cl[v]);
    const unsigned jj = static_cast<unsigned>(j);
    uint64_t cj, w;
    if (jj == 0) {
      cj = own;
      w = to_u64(ownw[v]);
    } else {
      cj = to_u64(nb[own][jj - 1]);
      w = to_u64(wl[to_u64(woff) + jj - 1]);
    }
    const uint64_t tt = to_u64(t);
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
        dd[i] = static_cast<int64_t>(to_u64(x0[v][i])) - static_cast<int64_t>(to_u64(centre[cj][i]));
      }
    recon_axes:
      for (unsigned i = 0; i < 3; ++i) {
#pragma HLS UNROLL
        const int_t<41> xq = static_cast<int64_t>(to_u64(x0[v][i])) * (int64_t{1} << 24);  // x0 * 2^24
        int_t<43> prod[3];                                                                  // D[i][a] * d[a]
      recon_products:
        for (unsigned a = 0; a < 3; ++a) {
#pragma HLS UNROLL
          prod[a] = static_cast<int64_t>(motD[3 * i + a][m]) * static_cast<int64_t>(dd[a]);
        }
        const int_t<45> dsum = static_cast<int64_t>(prod[0]) + static_cast<int64_t>(prod[1]) + static_cast<int64_t>(prod[2]);
        const int_t<44> bq = static_cast<int64_t>(motB[i][m]) * (int64_t{1} << 12);  // b * 2^12
        const int_t<46> q = static_cast<int64_t>(xq) + static_cast<int64_t>(dsum) + static_cast<int64_t>(bq);
        const int_t<58> wq = static_cast<int64_t>(w) * static_cast<int64_t>(q);
        acc[i] = static_cast<int64_t>(acc[i]) + static_cast<int64_t>(wq);
      }
#ifndef __SYNTHESIS__
      stats.macs += 12;
#endif
    }
    if (jj + 1 < static_cast<unsigned>(npairs)) {
      j = jj + 1;
      return;
    }
    // all pairs of frame t: skinned prediction and reconstruction
    const unsigned qw = static_cast<unsigned>(Qw);
    const int64_t gmax = (int64_t{1} << static_cast<unsigned>(G)) - 1;
    uint64_t out_pos[3];
#ifndef __SYNTHESIS__
    int64_t probe_pred[3], probe_res[3];
#endif
  recon_out:
    for (unsigned i = 0; i < 3; ++i) {
#pragma HLS UNROLL
      const int_t<46> pr = (static_cast<int64_t>(acc[i]) + (int64_t{1} << (qw - 1))) >> qw;  // skinned prediction
      const int_t<43> rq = static_cast<int64_t>(res[i][tt]) * (int64_t{1} << 16);            // r * 2^16
      const int_t<46> sum = static_cast<int64_t>(pr) + static_cast<int64_t>(rq) + (int64_t{1} << 23);
      const int_t<22> s = static_cast<int64_t>(sum) >> 24;
      const int64_t sv = static_cast<int64_t>(s);
      out_pos[i] = static_cast<uint64_t>(sv < 0 ? 0 : sv > gmax ? gmax : sv);
      acc[i] = 0;
#ifndef __SYNTHESIS__
      probe_pred[i] = static_cast<int64_t>(pr);
      probe_res[i] = static_cast<int64_t>(res[i][tt]);
#endif
    }
#ifndef __SYNTHESIS__
    if (probe) {
      const uint16_t pp[3] = {static_cast<uint16_t>(out_pos[0]), static_cast<uint16_t>(out_pos[1]),
                              static_cast<uint16_t>(out_pos[2])};
      probe->on_vertex(probe_segments - 1, static_cast<unsigned>(v), static_cast<unsigned>(to_u64(first) + tt), probe_pred, probe_res, pp);
    }
#endif
    emit(pos_word(to_u64(first) + tt, v, out_pos[0], out_pos[1], out_pos[2]));
#ifndef __SYNTHESIS__
    ++stats.positions;
#endif
    j = 0;
    t = t + 1;
    if (t == n) {
      woff = to_u64(woff) + to_u64(npairs) - 1;
      st = R_IDLE;
    }
  }

  uint_t<1> st;
  uint_t<5> G;
  uint_t<4> Qw;
  uint_t<kFrameBits> first;
  uint_t<7> n, t;
  uint_t<4> j, npairs;
  uint_t<kVertexBits> vtx;
  uint_t<kWeightCountBits> wcount, woff;
  int_t<58> acc[3];

  uint_t<16> x0[kMaxVertices][3];
  uint_t<kClusterBits> cl[kMaxVertices];
  bool eta[kMaxVertices];
  uint_t<13> ownw[kMaxVertices];
  uint_t<13> wl[kMaxWeights];
  uint_t<16> centre[kMaxClusters][3];
  uint_t<4> nnb[kMaxClusters];
  uint_t<kClusterBits> nb[kMaxClusters][kMaxNeighbours];
  int_t<28> motD[9][kMaxSegmentFrames * kMaxClusters];  // D_k(t), Q24, [param][t * 64 + k]
  int_t<32> motB[3][kMaxSegmentFrames * kMaxClusters];  // b_k(t), Q12
  int_t<27> res[3][kMaxSegmentFrames];                  // residual of the current vertex, Q8
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
