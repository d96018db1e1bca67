// Reference reconstruction (float, as the reference decoder computes) and its fixed-point counterpart.
// This file is compiled with -ffp-contract=off: a fused multiply-add would change the float results.
#include "mpeg/ref_reconstruct.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace famc::mpeg {
namespace {

constexpr double kRefPi = 3.141592653589;  // DCTEncoder.cpp's PI, truncated as it is written there
constexpr double kRefTol = 0.00001;        // FAMCDecoder.cpp's TOL: the least control-point offset

// --- reference (float) -------------------------------------------------------------------------------

}  // namespace

std::vector<float> ref_dct_basis(uint32_t L) {
  std::vector<float> base(size_t{L} * L);
  for (uint32_t n = 0; n < L; ++n)
    for (uint32_t k = 0; k < L; ++k)
      base[size_t{n} * L + k] = static_cast<float>((n == 0 ? std::sqrt(1.0 / L) : std::sqrt(2.0 / L)) *
                                                   std::cos(kRefPi * (2 * k + 1.0) * n / (2.0 * L)));
  return base;
}

namespace {

// SetData + IDCT: the block's rows as functions of time, [(row * 3 + axis) * L + k].
std::vector<float> inverse_dct(const ResidualBlock& b, const std::vector<float>& base) {
  const uint32_t L = b.len;
  std::vector<float> out(size_t{b.rows} * 3 * L, 0.0f);
  std::vector<float> spectrum(L);
  for (int c = 0; c < 3; ++c) {
    double delta = 1.0;
    if (b.fmax[c] != 0.0f) delta = static_cast<double>((1 << b.nbits) - 1) / b.fmax[c];
    for (uint32_t v = 0; v < b.rows; ++v) {
      for (uint32_t k = 0; k < L; ++k)
        spectrum[k] = b.nbits > 0 ? static_cast<float>(static_cast<double>(b.level[(size_t{v} * L + k) * 3 + c]) / delta)
                                  : 0.0f;
      float* f = &out[(size_t{v} * 3 + c) * L];
      for (uint32_t k = 0; k < L; ++k) {
        float acc = 0.0f;
        for (uint32_t n = 0; n < L; ++n) acc += spectrum[n] * base[size_t{n} * L + k];
        f[k] = acc;
      }
    }
  }
  return out;
}

// LiftScheme::LiftLS(false), the inverse integer lifting of the lifting mode: on integer values its
// double arithmetic is exact (dyadic weights), so it is done here in int64. Round() of the reference:
// halves away from zero.
int64_t round_over(int64_t n, int64_t d) { return n >= 0 ? (n + d / 2) / d : -((-n + d / 2) / d); }

void inverse_lift(int64_t* x, uint32_t dim, std::vector<int64_t>& tmp) {
  std::vector<uint32_t> sizes;
  for (uint32_t n = dim; n >= 7; n = (n + 1) / 2) sizes.push_back(n);
  for (size_t i = sizes.size(); i-- > 0;) {
    const uint32_t n = sizes[i], posd = (n + 1) / 2;
    for (uint32_t k = 1; k + 1 < posd; ++k) x[k] -= round_over(x[posd + k - 1] + x[posd + k], 4);  // Update2LS
    for (uint32_t k = 0; k < n / 2; ++k) {                                                          // Predict4LS
      int64_t pv16;  // 16 times the prediction
      if (k == posd - 2)
        pv16 = x[posd - 4] - 5 * x[posd - 3] + 15 * x[posd - 2] + 5 * x[posd - 1];
      else if (k == posd - 1)
        pv16 = -5 * x[posd - 4] + 21 * x[posd - 3] - 35 * x[posd - 2] + 35 * x[posd - 1];
      else if (k == 0)
        pv16 = 5 * x[0] + 15 * x[1] - 5 * x[2] + x[3];
      else
        pv16 = -x[k - 1] + 9 * x[k] + 9 * x[k + 1] - x[k + 2];
      x[posd + k] += round_over(pv16, 16);
    }
    tmp.assign(x, x + n);  // Merge: the low band to the even positions, the high band to the odd ones
    for (uint32_t k = 0; k < n; ++k) x[k] = k % 2 == 0 ? tmp[k / 2] : tmp[posd + k / 2];
  }
}

// The lifting mode's rows: the decoded integers through the inverse lifting, [(row * 3 + axis) * L + k].
std::vector<int64_t> inverse_lifting(const ResidualBlock& b) {
  const uint32_t L = b.len;
  std::vector<int64_t> out(size_t{b.rows} * 3 * L, 0), tmp;
  for (uint32_t v = 0; v < b.rows; ++v)
    for (int c = 0; c < 3; ++c) {
      int64_t* x = &out[(size_t{v} * 3 + c) * L];
      for (uint32_t k = 0; k < L; ++k) x[k] = b.level[(size_t{v} * L + k) * 3 + c];
      inverse_lift(x, L, tmp);
    }
  return out;
}

bool is_lifting(const AccessUnit& au) { return au.transform() == static_cast<uint8_t>(RefTransform::lifting); }

struct Affine {
  float a = 1, b = 0, c = 0, tx = 0, d = 0, e = 1, f = 0, ty = 0, g = 0, h = 0, i = 1, tz = 0;
  void apply(const float* p, float* q) const {
    q[0] = a * p[0] + b * p[1] + c * p[2] + tx;
    q[1] = d * p[0] + e * p[1] + f * p[2] + ty;
    q[2] = g * p[0] + h * p[1] + i * p[2] + tz;
  }
};

void reconstruct_au_reference(const AccessUnit& au, const KeyFrame& key, std::vector<float>& xyz) {
  const uint32_t V = key.num_vertices(), F = au.frames(), K = static_cast<uint32_t>(au.clusters);
  const std::vector<float> base = ref_dct_basis(F);

  // DecodeGolobalMotion: the barycentre of the key frame, accumulated in float in vertex order, and
  // the key frame centred on it.
  std::vector<float> frame0(key.xyz);
  float g0[3] = {0, 0, 0};
  for (uint32_t v = 0; v < V; ++v)
    for (int c = 0; c < 3; ++c) g0[c] += frame0[size_t{v} * 3 + c];
  for (int c = 0; c < 3; ++c) g0[c] /= static_cast<float>(V);
  const std::vector<float> gm = inverse_dct(au.global_motion, base);  // [axis * F + f - 1]
  for (uint32_t v = 0; v < V; ++v)
    for (int c = 0; c < 3; ++c) frame0[size_t{v} * 3 + c] -= g0[c];

  // DecompressTransformsPoints: per cluster, the barycentre and the three control points offset by the
  // largest extent along each axis; the transforms from the decoded control-point trajectories.
  const std::vector<float> cp = inverse_dct(au.affine, base);  // [((k * 4 + p) * 3 + axis) * F + f]
  std::vector<std::vector<uint32_t>> members(K);
  for (uint32_t v = 0; v < V; ++v) members[au.partition[v]].push_back(v);
  std::vector<Affine> at(size_t{F} * K);  // frame f (1..F) at [(f - 1) * K + k]
  for (uint32_t k = 0; k < K; ++k) {
    float o[3] = {0, 0, 0};
    for (uint32_t v : members[k])
      for (int c = 0; c < 3; ++c) o[c] += frame0[size_t{v} * 3 + c];
    for (int c = 0; c < 3; ++c) o[c] /= static_cast<float>(members[k].size());
    float ext[3] = {0, 0, 0};
    for (uint32_t v : members[k])
      for (int c = 0; c < 3; ++c) ext[c] = std::max(ext[c], std::fabs(o[c] - frame0[size_t{v} * 3 + c]));
    float pts[4][3];
    for (auto& p : pts)
      for (int c = 0; c < 3; ++c) p[c] = o[c];
    for (int c = 0; c < 3; ++c) pts[c + 1][c] += static_cast<float>(std::max<double>(ext[c], kRefTol));
    const float dx = pts[1][0] - pts[0][0], dy = pts[2][1] - pts[0][1], dz = pts[3][2] - pts[0][2];
    auto p = [&](uint32_t point, int c, uint32_t f) { return cp[((size_t{k} * 4 + point) * 3 + c) * F + f]; };
    for (uint32_t f = 0; f < F; ++f) {
      Affine& t = at[size_t{f} * K + k];
      const float px0 = p(0, 0, f), px1 = p(1, 0, f), px2 = p(2, 0, f), px3 = p(3, 0, f);
      const float py0 = p(0, 1, f), py1 = p(1, 1, f), py2 = p(2, 1, f), py3 = p(3, 1, f);
      const float pz0 = p(0, 2, f), pz1 = p(1, 2, f), pz2 = p(2, 2, f), pz3 = p(3, 2, f);
      t.a = (px1 - px0) / dx, t.b = (px2 - px0) / dy, t.c = (px3 - px0) / dz;
      t.tx = px0 - t.a * pts[0][0] - t.b * pts[0][1] - t.c * pts[0][2];
      t.d = (py1 - py0) / dx, t.e = (py2 - py0) / dy, t.f = (py3 - py0) / dz;
      t.ty = py0 - t.d * pts[0][0] - t.e * pts[0][1] - t.f * pts[0][2];
      t.g = (pz1 - pz0) / dx, t.h = (pz2 - pz0) / dy, t.i = (pz3 - pz0) / dz;
      t.tz = pz0 - t.g * pts[0][0] - t.h * pts[0][1] - t.i * pts[0][2];
    }
  }

  // SetWeightFromPartiton, then DecompressWeights: q / delta + min for the coded vertices.
  std::vector<float> w(size_t{V} * K, 0.0f);
  for (uint32_t v = 0; v < V; ++v) w[size_t{v} * K + au.partition[v]] = 1.0f;
  float delta = 1.0f;
  if (au.weight_max - au.weight_min != 0.0f)
    delta = static_cast<float>(1u << (au.weight_bits - 1)) / (au.weight_max - au.weight_min);
  size_t pos = 0;
  for (uint32_t v = 0; v < V; ++v) {
    if (!au.weighted[v]) continue;
    for (uint32_t cluster : au.adjacent[au.partition[v]])
      w[size_t{v} * K + cluster] = static_cast<float>(au.weight_levels[pos++]) / delta + au.weight_min;
  }

  // SetCoordResidualErrorsDCT: skinned prediction of the centred key frame plus the residual, then
  // the global motion.
  // SetCoordResidualErrorsDCT (a float residual) or SetCoordResidualErrorsLift (LiftCodec::Unquantize:
  // value / delta + fMin in double, delta = (2^nbits - 1) / (fMax - fMin) with the difference in float).
  const bool lifting = is_lifting(au);
  const std::vector<float> res = lifting ? std::vector<float>() : inverse_dct(au.coords, base);
  const std::vector<int64_t> lifted = lifting ? inverse_lifting(au.coords) : std::vector<int64_t>();
  double lift_delta[3] = {1, 1, 1};
  for (int c = 0; c < 3; ++c)
    if (au.coords.fmax[c] - au.coords.fmin[c] != 0.0f)
      lift_delta[c] = static_cast<double>((1 << au.coords.nbits) - 1) / (au.coords.fmax[c] - au.coords.fmin[c]);
  const std::vector<uint32_t> order = vertex_traversal(key, au.partition);
  const size_t out0 = xyz.size();
  xyz.resize(out0 + size_t{F} * V * 3);
  for (uint32_t row = 0; row < V; ++row) {
    const uint32_t v = order[row];
    for (uint32_t f = 1; f <= F; ++f) {
      float pred[3] = {0, 0, 0}, tmp[3];
      for (uint32_t k = 0; k < K; ++k) {
        at[size_t{f - 1} * K + k].apply(&frame0[size_t{v} * 3], tmp);
        for (int c = 0; c < 3; ++c) pred[c] += tmp[c] * w[size_t{v} * K + k];
      }
      float* out = &xyz[out0 + (size_t{f - 1} * V + v) * 3];
      for (int c = 0; c < 3; ++c) {
        const size_t i = (size_t{row} * 3 + c) * F + f - 1;
        float coord;
        if (!lifting) {
          coord = res[i] + pred[c];
        } else {
          const double value =
              au.coords.nbits > 0 ? static_cast<double>(lifted[i]) / lift_delta[c] + au.coords.fmin[c] : 0.0;
          coord = static_cast<float>(value + pred[c]);
        }
        out[c] = coord + gm[static_cast<size_t>(c) * F + f - 1];
      }
    }
  }
}

// --- fixed point -------------------------------------------------------------------------------------
// Every quantity is an int64 in Q32 (2^-32 units); products go through __int128 and are rounded to
// nearest (ties away from zero). The stream's floats (fMax, the weight range) and the key frame are
// converted to Q32 once, from their bits; only the DCT basis is computed with the C library's cos,
// once per DCT length, and stored as Q30 constants (a hardware decoder holds it as a table).

constexpr int kFrac = 32;
constexpr int kBasisFrac = 30;
constexpr int64_t kOne = int64_t{1} << kFrac;

using Wide = __int128;

int64_t saturate(Wide v) {
  const Wide hi = INT64_MAX, lo = INT64_MIN;
  return static_cast<int64_t>(v > hi ? hi : v < lo ? lo : v);
}
// round(n / d) for d > 0, ties away from zero.
int64_t round_div(Wide n, Wide d) { return saturate(n >= 0 ? (n + d / 2) / d : -((-n + d / 2) / d)); }
int64_t round_shift(Wide n, int s) { return round_div(n, Wide{1} << s); }

// A float's value in Q32 from its bits (|f| < 2^31; larger values saturate, NaN reads as 0).
int64_t to_q(float f) {
  uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  const int exponent = static_cast<int>((bits >> 23) & 255);
  if (exponent == 255) return 0;
  const int64_t mantissa = exponent ? (bits & 0x7FFFFF) | 0x800000 : (bits & 0x7FFFFF);
  const int shift = (exponent ? exponent : 1) - 150 + kFrac;  // value = mantissa * 2^(shift - kFrac)
  int64_t q;
  if (shift >= 0)
    q = shift >= 62 - 24 ? INT64_MAX : mantissa << shift;
  else
    q = shift <= -63 ? 0 : round_shift(mantissa, -shift);
  return (bits >> 31) ? -q : q;
}
float from_q(int64_t q) { return std::ldexp(static_cast<float>(q), -kFrac); }

std::vector<int64_t> dct_basis_q(uint32_t L) {
  std::vector<int64_t> base(size_t{L} * L);
  for (uint32_t n = 0; n < L; ++n)
    for (uint32_t k = 0; k < L; ++k)
      base[size_t{n} * L + k] = std::llround(std::ldexp((n == 0 ? std::sqrt(1.0 / L) : std::sqrt(2.0 / L)) *
                                                            std::cos(kRefPi * (2 * k + 1.0) * n / (2.0 * L)),
                                                        kBasisFrac));
  return base;
}

// Dequantisation round(level * fMax / (2^nbits - 1)) and the inverse DCT, [(row * 3 + axis) * L + k].
std::vector<int64_t> inverse_dct_q(const ResidualBlock& b, const std::vector<int64_t>& base) {
  const uint32_t L = b.len;
  std::vector<int64_t> out(size_t{b.rows} * 3 * L, 0), coef(L);
  if (b.nbits == 0) return out;
  const Wide den = (Wide{1} << b.nbits) - 1;
  for (int c = 0; c < 3; ++c) {
    const int64_t fmax = to_q(b.fmax[c]);
    for (uint32_t v = 0; v < b.rows; ++v) {
      for (uint32_t k = 0; k < L; ++k)
        coef[k] = fmax == 0 ? kOne * b.level[(size_t{v} * L + k) * 3 + c]  // the reference's delta = 1
                            : round_div(Wide{b.level[(size_t{v} * L + k) * 3 + c]} * fmax, den);
      int64_t* f = &out[(size_t{v} * 3 + c) * L];
      for (uint32_t k = 0; k < L; ++k) {
        Wide acc = 0;
        for (uint32_t n = 0; n < L; ++n) acc += Wide{coef[n]} * base[size_t{n} * L + k];
        f[k] = round_shift(acc, kBasisFrac);
      }
    }
  }
  return out;
}

void reconstruct_au_fixed(const AccessUnit& au, const KeyFrame& key, std::vector<float>& xyz) {
  const uint32_t V = key.num_vertices(), F = au.frames(), K = static_cast<uint32_t>(au.clusters);
  const std::vector<int64_t> base = dct_basis_q(F);
  std::vector<int64_t> frame0(key.xyz.size());
  for (size_t i = 0; i < frame0.size(); ++i) frame0[i] = to_q(key.xyz[i]);
  int64_t g0[3];
  for (int c = 0; c < 3; ++c) {
    Wide sum = 0;
    for (uint32_t v = 0; v < V; ++v) sum += frame0[size_t{v} * 3 + c];
    g0[c] = round_div(sum, V);
  }
  for (uint32_t v = 0; v < V; ++v)
    for (int c = 0; c < 3; ++c) frame0[size_t{v} * 3 + c] -= g0[c];
  const std::vector<int64_t> gm = inverse_dct_q(au.global_motion, base);
  const std::vector<int64_t> cp = inverse_dct_q(au.affine, base);

  // Per cluster: barycentre o, extents d (at least the reference's TOL), transforms per frame as
  // [a b c tx; d e f ty; g h i tz] in Q32.
  const int64_t tol = to_q(static_cast<float>(kRefTol));
  std::vector<Wide> sum(size_t{K} * 3, 0);
  std::vector<uint32_t> count(K, 0);
  for (uint32_t v = 0; v < V; ++v) {
    ++count[au.partition[v]];
    for (int c = 0; c < 3; ++c) sum[size_t{au.partition[v]} * 3 + c] += frame0[size_t{v} * 3 + c];
  }
  std::vector<int64_t> o(size_t{K} * 3, 0), d(size_t{K} * 3, 0);
  for (uint32_t k = 0; k < K; ++k)
    for (int c = 0; c < 3; ++c) o[size_t{k} * 3 + c] = count[k] ? round_div(sum[size_t{k} * 3 + c], count[k]) : 0;
  for (uint32_t v = 0; v < V; ++v)
    for (int c = 0; c < 3; ++c) {
      const size_t i = size_t{au.partition[v]} * 3 + c;
      const int64_t e = frame0[size_t{v} * 3 + c] - o[i];
      d[i] = std::max(d[i], e < 0 ? -e : e);
    }
  for (int64_t& e : d) e = std::max(e, tol);
  std::vector<int64_t> at(size_t{F} * K * 12);  // [((f - 1) * K + k) * 12 + row * 4 + column]
  for (uint32_t k = 0; k < K; ++k)
    for (uint32_t f = 0; f < F; ++f) {
      int64_t* t = &at[(size_t{f} * K + k) * 12];
      for (int r = 0; r < 3; ++r) {
        auto p = [&](uint32_t point) { return cp[((size_t{k} * 4 + point) * 3 + r) * F + f]; };
        Wide offset = 0;
        for (int c = 0; c < 3; ++c) {
          t[r * 4 + c] = round_div(Wide{p(c + 1) - p(0)} * kOne, d[size_t{k} * 3 + c]);
          offset += Wide{t[r * 4 + c]} * o[size_t{k} * 3 + c];
        }
        t[r * 4 + 3] = p(0) - round_shift(offset, kFrac);
      }
    }

  std::vector<int64_t> w(size_t{V} * K, 0);
  for (uint32_t v = 0; v < V; ++v) w[size_t{v} * K + au.partition[v]] = kOne;
  const int64_t wmin = to_q(au.weight_min), wrange = to_q(au.weight_max) - wmin;
  size_t pos = 0;
  for (uint32_t v = 0; v < V; ++v) {
    if (!au.weighted[v]) continue;
    for (uint32_t cluster : au.adjacent[au.partition[v]]) {
      const Wide q = au.weight_levels[pos++];
      w[size_t{v} * K + cluster] =
          (wrange != 0 ? round_shift(q * wrange, au.weight_bits - 1) : saturate(q * kOne)) + wmin;
    }
  }

  std::vector<int64_t> res;
  if (!is_lifting(au)) {
    res = inverse_dct_q(au.coords, base);
  } else {  // value * (fMax - fMin) / (2^nbits - 1) + fMin
    res = inverse_lifting(au.coords);
    const Wide den = (Wide{1} << au.coords.nbits) - 1;
    for (uint32_t row = 0; row < V; ++row)
      for (int c = 0; c < 3; ++c) {
        const int64_t lo = to_q(au.coords.fmin[c]), range = to_q(au.coords.fmax[c]) - lo;
        int64_t* x = &res[(size_t{row} * 3 + c) * F];
        for (uint32_t k = 0; k < F; ++k)
          x[k] = au.coords.nbits == 0 ? 0 : (range != 0 ? round_div(Wide{x[k]} * range, den) : saturate(Wide{x[k]} * kOne)) + lo;
      }
  }
  const std::vector<uint32_t> order = vertex_traversal(key, au.partition);
  const size_t out0 = xyz.size();
  xyz.resize(out0 + size_t{F} * V * 3);
  for (uint32_t row = 0; row < V; ++row) {
    const uint32_t v = order[row];
    const int64_t* p = &frame0[size_t{v} * 3];
    for (uint32_t f = 1; f <= F; ++f) {
      Wide pred[3] = {0, 0, 0};
      for (uint32_t k = 0; k < K; ++k) {
        const int64_t wk = w[size_t{v} * K + k];
        if (wk == 0) continue;
        const int64_t* t = &at[(size_t{f - 1} * K + k) * 12];
        for (int r = 0; r < 3; ++r) {
          const int64_t moved =
              round_shift(Wide{t[r * 4]} * p[0] + Wide{t[r * 4 + 1]} * p[1] + Wide{t[r * 4 + 2]} * p[2], kFrac) +
              t[r * 4 + 3];
          pred[r] += round_shift(Wide{moved} * wk, kFrac);
        }
      }
      float* out = &xyz[out0 + (size_t{f - 1} * V + v) * 3];
      for (int c = 0; c < 3; ++c)
        out[c] = from_q(saturate(pred[c] + res[(size_t{row} * 3 + c) * F + f - 1] +
                                 gm[static_cast<size_t>(c) * F + f - 1]));
    }
  }
}

}  // namespace

std::vector<uint32_t> vertex_traversal(const KeyFrame& key, const std::vector<uint32_t>& partition) {
  const uint32_t V = key.num_vertices();
  std::vector<std::vector<uint32_t>> next(V);
  auto add = [&](uint32_t a, uint32_t b) {
    if (std::find(next[a].begin(), next[a].end(), b) == next[a].end()) next[a].push_back(b);
  };
  for (const auto& t : key.triangles) add(t[0], t[1]), add(t[1], t[2]), add(t[2], t[0]);
  std::vector<uint32_t> order;
  order.reserve(V);
  std::vector<bool> seen(V, false);
  for (uint32_t s = 0; s < V; ++s) {
    if (seen[s]) continue;
    seen[s] = true;
    size_t head = order.size();
    order.push_back(s);
    for (; head < order.size(); ++head)
      for (uint32_t n : next[order[head]])
        if (partition[n] == partition[s] && !seen[n]) seen[n] = true, order.push_back(n);
  }
  return order;
}

void reconstruct_ref_stream(const RefStream& stream, const KeyFrame& key, RefReconstruction mode,
                            std::vector<float>& xyz) {
  xyz.clear();
  for (const AccessUnit& au : stream.aus)
    (mode == RefReconstruction::reference ? reconstruct_au_reference : reconstruct_au_fixed)(au, key, xyz);
}

}  // namespace famc::mpeg
