// The fast reconstruction kernels (dec/recon_kernel.h): the reference kernels' integers, in loops the
// compiler vectorises, compiled once per instruction set (x86-64: baseline SSE2, AVX2, AVX-512) from
// one body and chosen by what the CPU reports. Integer arithmetic only, as the golden decoder; this
// file is outside famc_dec's -mgeneral-regs-only so that it may use the vector registers.
//
// Why the results are the reference's, bit for bit:
//   - inverse DCT: the sums acc[n] = sum_k X[k] T(k, n) are exact in 64 bits (|acc| < 2^51), so any
//     order of the products gives the same integers; here every non-zero coefficient adds its N/2
//     products to the even or the odd half (T(k, N-1-n) = (-1)^k T(k, n), common/idct.h), then
//     acc[n] = even + odd and acc[N-1-n] = even - odd, rounded and clipped as idct_outputs does.
//   - prediction: sum_j w_j (A_j x0 + t_j) = sum_j (A_j (w_j x0) + w_j t_j) exactly (|w_j x0| < 2^28,
//     every partial sum stays within the reference's bound |acc| < 2^56.1); one cluster (eta = 0) is
//     A x0 + t itself, as in skinned_predict_q24.
//   - shifts: x >> s of a signed x, |x| < 2^62, is ((x + 2^62) >>> s) - 2^(62-s) (a logical shift,
//     which every vector unit has); the final clip to [0, 2^G - 1] is made before the shift by 24, on
//     [0, 2^(G+24) - 1], which gives the same value.
#include <cstring>

#include "dec/recon_kernel.h"

namespace famc {
namespace {

#define FAMC_INLINE inline __attribute__((always_inline))

constexpr uint32_t kF = ClusterTracks::kFrames;
constexpr int kBiasBits = 62;

FAMC_INLINE int64_t shift_right(int64_t x, int s) {
  const uint64_t bias = uint64_t{1} << kBiasBits;
  return static_cast<int64_t>((static_cast<uint64_t>(x) + bias) >> s) - static_cast<int64_t>(bias >> s);
}

FAMC_INLINE int64_t clip(int64_t x, int64_t lo, int64_t hi) { return x < lo ? lo : x > hi ? hi : x; }

FAMC_INLINE void inverse_dct_body(const IdctBasis& b, const int32_t* x, uint32_t num_outputs, int64_t limit,
                                  int64_t* out) {
  const uint32_t len = 1u << b.log2n;
  if (len == 1) {
    out[0] = clip(shift_right(int64_t{x[0]} * b.t[0][0] + (int64_t{1} << 13), 14), -limit, limit);
    return;
  }
  const uint32_t half = len / 2;
  alignas(64) int64_t sums[2][kF / 2] = {};
  for (uint32_t k = 0; k < len; ++k) {
    if (x[k] == 0) continue;
    const int32_t c = x[k];
    const int32_t* t = b.t[k];
    int64_t* acc = sums[k & 1];
    for (uint32_t n = 0; n < half; ++n) acc[n] += int64_t{c} * t[n];
  }
  alignas(64) int64_t lo[kF / 2], hi[kF / 2];  // y[n] and y[N-1-n], n < N/2
  for (uint32_t n = 0; n < half; ++n) {
    lo[n] = clip(shift_right(sums[0][n] + sums[1][n] + (int64_t{1} << 13), 14), -limit, limit);
    hi[n] = clip(shift_right(sums[0][n] - sums[1][n] + (int64_t{1} << 13), 14), -limit, limit);
  }
  const uint32_t first = num_outputs < half ? num_outputs : half;
  std::memcpy(out, lo, first * sizeof lo[0]);
  for (uint32_t n = half; n < num_outputs; ++n) out[n] = hi[len - 1 - n];
}

FAMC_INLINE void prepare_body(const ClusterAffine* affine, uint32_t K, uint32_t n, ClusterTracks& tracks) {
  tracks.a.resize(size_t{K} * 9 * kF);
  tracks.t.resize(size_t{K} * 3 * kF);
  for (uint32_t t = 0; t < n; ++t)
    for (uint32_t k = 0; k < K; ++k) {
      const ClusterAffine& m = affine[size_t{t} * K + k];
      for (int i = 0; i < 9; ++i) tracks.a[(size_t{k} * 9 + i) * kF + t] = static_cast<int32_t>(m.a[i]);
      for (int i = 0; i < 3; ++i) tracks.t[(size_t{k} * 3 + i) * kF + t] = m.t[i];
    }
}

FAMC_INLINE void reconstruct_vertex_body(const VertexRecon& r) {
  const uint32_t n = r.num_frames;
  const VertexSkin& s = *r.skin;
  alignas(64) int64_t p[3][kF];
  if (s.count == 1) {
    const int32_t* a = &r.tracks->a[size_t{s.cluster[0]} * 9 * kF];
    const int64_t* tr = &r.tracks->t[size_t{s.cluster[0]} * 3 * kF];
    const int32_t x = r.x0[0], y = r.x0[1], z = r.x0[2];
    for (int i = 0; i < 3; ++i) {
      const int32_t* ax = a + (3 * i) * kF;
      const int32_t* ay = ax + kF;
      const int32_t* az = ay + kF;
      const int64_t* ti = tr + i * kF;
      for (uint32_t t = 0; t < n; ++t)
        p[i][t] = int64_t{ax[t]} * x + int64_t{ay[t]} * y + int64_t{az[t]} * z + ti[t];
    }
  } else {
    std::memset(p, 0, sizeof p);
    for (uint32_t j = 0; j < s.count; ++j) {
      const int32_t w = static_cast<int32_t>(s.weight[j]);
      if (w == 0) continue;
      const int32_t* a = &r.tracks->a[size_t{s.cluster[j]} * 9 * kF];
      const int64_t* tr = &r.tracks->t[size_t{s.cluster[j]} * 3 * kF];
      const int32_t x = w * r.x0[0], y = w * r.x0[1], z = w * r.x0[2];  // < 2^28
      for (int i = 0; i < 3; ++i) {
        const int32_t* ax = a + (3 * i) * kF;
        const int32_t* ay = ax + kF;
        const int32_t* az = ay + kF;
        const int64_t* ti = tr + i * kF;
        int64_t* pi = p[i];
        for (uint32_t t = 0; t < n; ++t)
          pi[t] += int64_t{ax[t]} * x + int64_t{ay[t]} * y + int64_t{az[t]} * z + int64_t{w} * ti[t];
      }
    }
    const int64_t round = int64_t{1} << (r.weight_bits - 1);
    for (int i = 0; i < 3; ++i)
      for (uint32_t t = 0; t < n; ++t) p[i][t] = shift_right(p[i][t] + round, r.weight_bits);
  }
  // clip((p + r 2^16 + 2^23) >> 24, 0, 2^G - 1), the clip made before the shift.
  const int64_t top = (int64_t{1} << (r.grid_bits + 24)) - 1;
  alignas(64) uint16_t q[3][kF];
  for (int i = 0; i < 3; ++i)
    for (uint32_t t = 0; t < n; ++t) {
      const int64_t v = clip(p[i][t] + r.residual[i][t] * (kOneQ24 / kOneQ8) + kOneQ24 / 2, 0, top);
      q[i][t] = static_cast<uint16_t>(static_cast<uint64_t>(v) >> 24);
    }
  for (uint32_t t = 0; t < n; ++t) r.out[size_t{t} * r.stride] = {q[0][t], q[1][t], q[2][t]};
}

// One set of kernels per instruction set: the bodies inlined into functions compiled for it.
#define FAMC_RECON_KERNELS(suffix, attr)                                                                    \
  attr void inverse_dct_##suffix(const IdctBasis& b, const int32_t* x, uint32_t num_outputs, int64_t limit, \
                                 int64_t* out) {                                                            \
    inverse_dct_body(b, x, num_outputs, limit, out);                                                       \
  }                                                                                                        \
  attr void prepare_##suffix(const ClusterAffine* affine, uint32_t K, uint32_t n, ClusterTracks& tracks) { \
    prepare_body(affine, K, n, tracks);                                                                    \
  }                                                                                                        \
  attr void reconstruct_vertex_##suffix(const VertexRecon& r) { reconstruct_vertex_body(r); }              \
  constexpr ReconKernels kReconKernels_##suffix = {"fast_" #suffix, inverse_dct_##suffix, prepare_##suffix, \
                                                   reconstruct_vertex_##suffix};

FAMC_RECON_KERNELS(base, )
#if defined(__x86_64__) && defined(__GNUC__)
#define FAMC_RECON_X86 1
FAMC_RECON_KERNELS(avx2, __attribute__((target("avx2"))))
FAMC_RECON_KERNELS(avx512, __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw"))))
#endif

}  // namespace

std::vector<const ReconKernels*> recon_kernels_fast_variants() {
  std::vector<const ReconKernels*> v = {&kReconKernels_base};
#ifdef FAMC_RECON_X86
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2")) v.push_back(&kReconKernels_avx2);
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") &&
      __builtin_cpu_supports("avx512bw"))
    v.push_back(&kReconKernels_avx512);
#endif
  return v;
}

}  // namespace famc
