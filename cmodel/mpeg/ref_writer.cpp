// The reference stream writer (ref_writer.h): the syntax of ref_stream.cpp, encoded with famc's CABAC
// writer and binarizations.
#include "mpeg/ref_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "common/binarization.h"
#include "common/cabac_encoder.h"
#include "mpeg/ref_reconstruct.h"

namespace famc::mpeg {
namespace {

void put_u(std::vector<uint8_t>& out, uint32_t v, unsigned bytes) {
  for (unsigned i = 0; i < bytes; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void put_f(std::vector<uint8_t>& out, float f) {
  uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  put_u(out, bits, 4);
}
// An i32 byte count and the section.
void put_section(std::vector<uint8_t>& out, const std::vector<uint8_t>& section) {
  put_u(out, static_cast<uint32_t>(section.size()), 4);
  out.insert(out.end(), section.begin(), section.end());
}

int32_t round_half_away(double a) { return a >= 0 ? static_cast<int32_t>(a + 0.5) : -static_cast<int32_t>(-a + 0.5); }

// A residual block of `rows` rows of L values per axis ([(row * 3 + axis) * L + k], functions of time):
// forward DCT (DCTEncoder::DCT), quantisation (DCTEncoder::Quantize), then the block header and one
// ResidualCoder section.
void put_block(std::vector<uint8_t>& out, const std::vector<float>& signal, uint32_t rows, uint32_t L, uint8_t nbits) {
  const std::vector<float> base = ref_dct_basis(L);
  std::vector<float> coef(signal.size());
  float fmax[3] = {0, 0, 0};
  for (uint32_t v = 0; v < rows; ++v)
    for (int c = 0; c < 3; ++c)
      for (uint32_t n = 0; n < L; ++n) {
        float d = 0;
        for (uint32_t k = 0; k < L; ++k) d += base[size_t{n} * L + k] * signal[(size_t{v} * 3 + c) * L + k];
        coef[(size_t{v} * 3 + c) * L + n] = d;
        fmax[c] = std::max(fmax[c], std::fabs(d));
      }
  std::vector<int32_t> level(coef.size());  // [(row * 3 + axis) * L + k]
  for (int c = 0; c < 3; ++c) {
    const double delta = fmax[c] != 0.0f ? static_cast<double>((1 << nbits) - 1) / fmax[c] : 1.0;
    for (uint32_t v = 0; v < rows; ++v)
      for (uint32_t k = 0; k < L; ++k)
        level[(size_t{v} * 3 + c) * L + k] = round_half_away(delta * coef[(size_t{v} * 3 + c) * L + k]);
  }
  put_u(out, nbits, 1);
  for (float f : fmax) put_f(out, f);
  for (int c = 0; c < 3; ++c) put_f(out, 0.0f);
  put_u(out, 1, 1);  // one SNR band, coded
  put_u(out, 1, 1);

  std::vector<uint8_t> section;
  CabacWriter w(section);
  const uint32_t cell = L / 64 + (L % 64 ? 1 : 0);
  ContextModel sig[64], last[64], cbf = ContextModel::from_init(64);
  for (int i = 0; i < 64; ++i) sig[i] = last[i] = ContextModel::from_init(64);
  auto at = [&](uint32_t v, int c, uint32_t k) { return level[(size_t{v} * 3 + c) * L + k]; };
  for (uint32_t v = 0; v < rows; ++v)
    for (int c = 0; c < 3; ++c) {
      int64_t lastk = -1;
      for (uint32_t k = 0; k < L; ++k)
        if (at(v, c, k)) lastk = k;
      w.encode_decision(cbf, lastk >= 0);
      if (lastk < 0) continue;
      for (uint32_t k = 0; k < L; ++k) {
        const int s = at(v, c, k) != 0;
        w.encode_decision(sig[k / cell], s);
        if (!s || k + 1 >= L) continue;
        const int is_last = static_cast<int64_t>(k) == lastk;
        w.encode_decision(last[k / cell], is_last);
        if (is_last || k + 2 == L) break;  // k + 2 == L: the last value is significant without a bin
      }
    }
  const unsigned golomb_k = 1, prefix_contexts = 2;
  encode_fl(w, BinContexts::bypass(), golomb_k - 1, 3);
  encode_fl(w, BinContexts::bypass(), prefix_contexts - 1, 1);
  ContextModel prefix[2] = {ContextModel::from_init(64), ContextModel::from_init(64)};
  for (uint32_t v = 0; v < rows; ++v)
    for (int c = 0; c < 3; ++c)
      for (uint32_t k = 0; k < L; ++k)
        if (const int32_t x = at(v, c, k)) {
          const uint32_t m = static_cast<uint32_t>(std::abs(x)) - 1;
          encode_tu(w, BinContexts{prefix, prefix_contexts}, std::min<uint32_t>(m, 16), 16);
          if (m >= 16) encode_egk(w, m - 16, golomb_k);
        }
  for (uint32_t v = 0; v < rows; ++v)
    for (int c = 0; c < 3; ++c)
      for (uint32_t k = 0; k < L; ++k)
        if (const int32_t x = at(v, c, k)) w.encode_bypass(x < 0);
  ContextModel skip = ContextModel::from_init(64);
  for (uint32_t v = 1; v < rows; ++v)
    for (int c = 0; c < 3; ++c) w.encode_decision(skip, 1);  // no delta prediction
  w.encode_terminate(1);
  put_section(out, section);
}

}  // namespace

std::vector<uint8_t> write_ref_stream(const KeyFrame& key, const std::vector<std::vector<float>>& frames,
                                      const RefWriterOptions& o) {
  const uint32_t V = key.num_vertices();
  std::vector<uint8_t> out;
  // the centred key frame and its extents, as the decoder computes them (K = 1: one cluster)
  float g0[3] = {0, 0, 0};
  for (uint32_t v = 0; v < V; ++v)
    for (int c = 0; c < 3; ++c) g0[c] += key.xyz[size_t{v} * 3 + c];
  for (float& g : g0) g /= static_cast<float>(V);
  std::vector<float> p0(key.xyz);
  for (uint32_t v = 0; v < V; ++v)
    for (int c = 0; c < 3; ++c) p0[size_t{v} * 3 + c] -= g0[c];
  float o3[3] = {0, 0, 0}, ext[3] = {0, 0, 0};
  for (uint32_t v = 0; v < V; ++v)
    for (int c = 0; c < 3; ++c) o3[c] += p0[size_t{v} * 3 + c];
  for (float& x : o3) x /= static_cast<float>(V);
  for (uint32_t v = 0; v < V; ++v)
    for (int c = 0; c < 3; ++c) ext[c] = std::max(ext[c], std::fabs(o3[c] - p0[size_t{v} * 3 + c]));
  for (float& e : ext) e = static_cast<float>(std::max<double>(e, 0.00001));
  const std::vector<uint32_t> order = vertex_traversal(key, std::vector<uint32_t>(V, 0));

  for (size_t first = 0; first < frames.size(); first += o.frames_per_au) {
    const uint32_t F = static_cast<uint32_t>(std::min<size_t>(o.frames_per_au, frames.size() - first));
    std::vector<uint8_t> au;
    put_u(au, kStartCode, 4);
    put_u(au, 0, 4);  // au_size, set below
    put_u(au, 0, 1);  // the key frame from the scene
    put_u(au, kMaskCoord | (static_cast<uint32_t>(RefTransform::dct) << 4), 1);
    put_u(au, 1, 1);
    put_u(au, F + 1, 4);
    for (uint32_t f = 0; f < F; ++f) put_u(au, static_cast<uint32_t>((first + f) * 40), 4);  // 25 fps, in ms

    // global motion: each frame's barycentre
    std::vector<float> gm(3 * size_t{F});
    for (uint32_t f = 0; f < F; ++f)
      for (int c = 0; c < 3; ++c) {
        float s = 0;
        for (uint32_t v = 0; v < V; ++v) s += frames[first + f][size_t{v} * 3 + c];
        gm[static_cast<size_t>(c) * F + f] = s / static_cast<float>(V);
      }
    put_block(au, gm, 1, F, o.motion_bits);
    // partition: one cluster, one run of V vertices
    put_u(au, 1, 4);
    std::vector<uint8_t> section;
    {
      CabacWriter w(section);
      ContextModel run = ContextModel::from_init(61);
      w.encode_bypass(0);
      encode_uegk(w, BinContexts::one(run), UegkParams{0, 2, false}, V - 1);
      w.encode_terminate(1);
    }
    put_section(au, section);
    // affine motion: the control points stand still (the transform is the identity)
    std::vector<float> cp(4 * 3 * size_t{F});
    for (int point = 0; point < 4; ++point)
      for (int c = 0; c < 3; ++c)
        for (uint32_t f = 0; f < F; ++f)
          cp[(size_t(point) * 3 + c) * F + f] = o3[c] + (point == c + 1 ? ext[c] : 0.0f);
    put_block(au, cp, 4, F, o.motion_bits);
    // weights: none coded
    put_u(au, 16, 1);
    put_f(au, 0.0f);
    put_f(au, 0.0f);
    section.clear();
    {
      CabacWriter w(section);
      ContextModel ctx = ContextModel::from_init(61);
      for (uint32_t v = 0; v < V; ++v) w.encode_decision(ctx, 0);
      ctx = ContextModel::from_init(61);
      encode_uegk(w, BinContexts::one(ctx), UegkParams{0, 2, false}, 0);
      w.encode_terminate(1);
    }
    put_section(au, section);
    // coordinates: what the prediction (the centred key frame) and the global motion leave, rows in
    // the traversal order
    std::vector<float> res(size_t{V} * 3 * F);
    for (uint32_t row = 0; row < V; ++row)
      for (int c = 0; c < 3; ++c)
        for (uint32_t f = 0; f < F; ++f) {
          const uint32_t v = order[row];
          res[(size_t{row} * 3 + c) * F + f] =
              frames[first + f][size_t{v} * 3 + c] - gm[static_cast<size_t>(c) * F + f] - p0[size_t{v} * 3 + c];
        }
    put_block(au, res, V, F, o.coord_bits);
    const uint32_t size = static_cast<uint32_t>(au.size());
    for (int i = 0; i < 4; ++i) au[4 + i] = static_cast<uint8_t>(size >> (8 * i));
    out.insert(out.end(), au.begin(), au.end());
  }
  return out;
}

std::string vrml_key_frame_text(const KeyFrame& key) {
  std::string s = "#VRML V2.0 utf8\n\nGroup {\n children [\n  Shape {\n   geometry IndexedFaceSet {\n    coord DEF co Coordinate {\n     point [\n";
  char line[128];
  for (size_t v = 0; v < key.num_vertices(); ++v) {
    std::snprintf(line, sizeof line, "      %.9g %.9g %.9g,\n", double{key.xyz[3 * v]}, double{key.xyz[3 * v + 1]},
                  double{key.xyz[3 * v + 2]});
    s += line;
  }
  s += "     ]\n    }\n    coordIndex [\n";
  for (const auto& t : key.triangles) {
    std::snprintf(line, sizeof line, "      %u, %u, %u, -1,\n", t[0], t[1], t[2]);
    s += line;
  }
  s += "    ]\n   }\n  }\n ]\n}\n";
  return s;
}

}  // namespace famc::mpeg
