// Reference reconstruction (float, as the reference decoder computes) and its fixed-point counterpart.
// This file is compiled with -ffp-contract=off: a fused multiply-add would change the float results.
#include "mpeg/ref_reconstruct.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace famc::mpeg {
namespace {

constexpr double kRefPi = 3.141592653589;  // DCTEncoder.cpp's PI, truncated as it is written there
constexpr double kRefTol = 0.00001;        // FAMCDecoder.cpp's TOL: the least control-point offset

// --- reference (float) -------------------------------------------------------------------------------

// DCTEncoder's basis: base[n][k] = (float)(sqrt(c_n / L) cos(PI (2k + 1) n / (2L))).
std::vector<float> dct_basis(uint32_t L) {
  std::vector<float> base(size_t{L} * L);
  for (uint32_t n = 0; n < L; ++n)
    for (uint32_t k = 0; k < L; ++k)
      base[size_t{n} * L + k] = static_cast<float>((n == 0 ? std::sqrt(1.0 / L) : std::sqrt(2.0 / L)) *
                                                   std::cos(kRefPi * (2 * k + 1.0) * n / (2.0 * L)));
  return base;
}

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
  const std::vector<float> base = dct_basis(F);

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
  const std::vector<float> res = inverse_dct(au.coords, base);  // row pos = traversal position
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
        const float coord = res[(size_t{row} * 3 + c) * F + f - 1] + pred[c];
        out[c] = coord + gm[static_cast<size_t>(c) * F + f - 1];
      }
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
  for (const AccessUnit& au : stream.aus) {
    (void)mode;
    reconstruct_au_reference(au, key, xyz);
  }
}

}  // namespace famc::mpeg
