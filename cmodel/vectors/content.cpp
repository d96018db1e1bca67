#include "vectors/content.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <queue>
#include <stdexcept>

#include "enc/segmentation.h"
#include "io/mesh_io.h"

namespace famc::vectors {

std::vector<SourceCut> source_cuts() {
  return {
      {"chicken-excerpt-10v", "data/chicken-excerpt (chicken crossing, frames 1..17)", "chicken-excerpt/chicken/%u.obj",
       1, 17, 1500, 10},
      {"chicken-71f-4v", "chicken crossing (../shared/data/chicken), frames 200..270", "chicken/chickenCrossing/%u.obj",
       200, 71, 2400, 4},
      {"cow-8v", "cow (../shared/data/cow), frames 1..17", "cow/pcow/%u.obj", 1, 17, 1000, 8},
      {"dance-8v", "dance (../shared/data/dance), frames 60..69", "dance/pdance/%u.obj", 60, 10, 3000, 8},
      {"horse-gallop-8v", "horse gallop (../shared/data/horse-gallop), frames 1..9", "horse-gallop/horse-gallop/%04u.obj",
       1, 9, 4000, 8},
      {"horse-collapse-8v", "horse collapse (../shared/data/horse-collapse), frames 20..32",
       "horse-collapse/horse-collapse/%u.obj", 20, 13, 6000, 8},
  };
}

AnimatedMesh cut_source(const std::string& data_dir, const SourceCut& cut) {
  auto frame_path = [&](uint32_t i) {
    char buf[256];
    std::snprintf(buf, sizeof buf, cut.frame_pattern.c_str(), cut.first_frame + i);
    return data_dir + "/" + buf;
  };
  const AnimatedMesh first = read_animation(frame_path(0));
  const uint32_t V = first.num_vertices;
  if (cut.seed_vertex >= V || cut.num_vertices > V) throw std::runtime_error(cut.name + ": cut outside the mesh");
  // Breadth-first from the seed vertex (neighbours in increasing order): a connected sub-mesh.
  VertexAdjacency adj(V, first.triangles);
  std::vector<uint8_t> seen(V, 0);
  std::vector<uint32_t> kept;
  std::queue<uint32_t> q;
  q.push(cut.seed_vertex);
  seen[cut.seed_vertex] = 1;
  while (!q.empty() && kept.size() < cut.num_vertices) {
    const uint32_t v = q.front();
    q.pop();
    kept.push_back(v);
    for (uint32_t w : adj.neighbours(v))
      if (!seen[w]) seen[w] = 1, q.push(w);
  }
  if (kept.size() < cut.num_vertices) throw std::runtime_error(cut.name + ": the seed's component is too small");
  std::sort(kept.begin(), kept.end());
  std::vector<int64_t> index(V, -1);
  for (uint32_t i = 0; i < kept.size(); ++i) index[kept[i]] = i;
  AnimatedMesh m;
  m.num_vertices = static_cast<uint32_t>(kept.size());
  for (const Triangle& t : first.triangles)
    if (index[t[0]] >= 0 && index[t[1]] >= 0 && index[t[2]] >= 0)
      m.triangles.push_back({static_cast<uint32_t>(index[t[0]]), static_cast<uint32_t>(index[t[1]]),
                             static_cast<uint32_t>(index[t[2]])});
  for (uint32_t f = 0; f < cut.num_frames; ++f) {
    const AnimatedMesh frame = f == 0 ? first : read_animation(frame_path(f));
    if (frame.num_vertices != V) throw std::runtime_error(cut.name + ": vertex count changes");
    std::vector<Position>& out = m.frames.emplace_back();
    for (uint32_t v : kept) out.push_back(frame.frames[0][v]);
  }
  return m;
}

void write_source(const AnimatedMesh& mesh, const std::string& dir, const std::string& name) {
  const std::string obj = dir + "/" + name + ".obj";
  std::ofstream o(obj, std::ios::binary);
  if (!o) throw std::runtime_error("cannot create " + obj);
  o << "# famc conformance source " << name << ": connectivity (and frame 0); every frame is in " << name
    << ".pc2\n";
  char buf[128];
  for (const Position& p : mesh.frames[0]) {
    // the float32 values the PC2 holds, printed exactly
    std::snprintf(buf, sizeof buf, "v %.9g %.9g %.9g\n", double{static_cast<float>(p[0])},
                  double{static_cast<float>(p[1])}, double{static_cast<float>(p[2])});
    o << buf;
  }
  for (const Triangle& t : mesh.triangles) o << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  if (!o) throw std::runtime_error("cannot write " + obj);
  o.close();
  write_pc2(mesh, dir + "/" + name + ".pc2");
}

AnimatedMesh read_source(const std::string& dir, const std::string& name) {
  return read_animation(dir + "/" + name + ".obj", dir + "/" + name + ".pc2");
}

std::vector<EncoderSpec> encoder_suite() {
  std::vector<EncoderSpec> v;
  // The suite's streams are those of the encoder's fixed rules (steps from the largest coefficient,
  // rounding, K by prediction error), which produced them; the rate-distortion decisions are off.
  auto add = [&](const char* name, const char* source, uint32_t frames, const char* what) -> EncoderConfig& {
    EncoderConfig fixed_rules;
    fixed_rules.rate_distortion = false;
    v.push_back({name, source, frames, fixed_rules, what});
    return v.back().config;
  };
  add("enc_chick_default", "chicken-excerpt-10v", 5, "default settings: Q 8, affine 12, K chosen, one segment of 4");
  {
    auto& c = add("enc_chick_q4_k1_seg1", "chicken-excerpt-10v", 7, "coarsest quantisation, one cluster, one frame per segment");
    c.quant_bits = 4, c.affine_bits = 4, c.clusters = 1, c.segment_frames = 1;
  }
  {
    auto& c = add("enc_chick_q16_k8_b0_p32", "chicken-excerpt-10v", 5, "finest quantisation, K = 8, b = 0, max_p 32");
    c.quant_bits = 16, c.affine_bits = 16, c.clusters = 8, c.segment_frames = 4, c.f_shift = 0, c.max_p = 32;
  }
  {
    auto& c = add("enc_chick_g4_qw1", "chicken-excerpt-10v", 5, "4-bit grid, 1 weight bit, K = 4");
    c.grid_bits = 4, c.weight_bits = 1, c.clusters = 4, c.segment_frames = 4;
  }
  {
    auto& c = add("enc_chick_reorder_short", "chicken-excerpt-10v", 6, "breadth-first vertex order, segments 2, 2, 1");
    c.reorder_vertices = true, c.segment_frames = 2, c.clusters = 3;
  }
  {
    auto& c = add("enc_chicken_seg64", "chicken-71f-4v", 65, "one segment of 64 frames, Q 6, affine 8");
    c.segment_frames = 64, c.clusters = 1, c.quant_bits = 6, c.affine_bits = 8;
  }
  {
    auto& c = add("enc_chicken_seg64_short", "chicken-71f-4v", 71, "64 frames then a short last segment of 6, b = 5");
    c.segment_frames = 64, c.f_shift = 5, c.clusters = 1, c.quant_bits = 5, c.affine_bits = 6;
  }
  {
    auto& c = add("enc_cow_k8_qw12", "cow-8v", 5, "K = 8 (= V), 12 weight bits");
    c.clusters = 8, c.weight_bits = 12, c.segment_frames = 4;
  }
  {
    auto& c = add("enc_cow_g12_q6_p0", "cow-8v", 9, "12-bit grid, Q 6, no delta prediction (max_p 0), two segments of 4");
    c.grid_bits = 12, c.quant_bits = 6, c.clusters = 2, c.segment_frames = 4, c.max_p = 0;
  }
  {
    auto& c = add("enc_dance_auto_reorder", "dance-8v", 5, "K chosen by the encoder, breadth-first order");
    c.reorder_vertices = true;
  }
  {
    auto& c = add("enc_dance_q12_seg2", "dance-8v", 6, "Q 12, segments of 2 and a short last one");
    c.quant_bits = 12, c.segment_frames = 2, c.clusters = 2;
  }
  {
    auto& c = add("enc_gallop_k4_b1", "horse-gallop-8v", 9, "K = 4, b = 1, affine 8");
    c.clusters = 4, c.f_shift = 1, c.affine_bits = 8, c.segment_frames = 8;
  }
  {
    auto& c = add("enc_collapse_k3_b3", "horse-collapse-8v", 13, "K = 3, b = 3, affine 6, Q 6, segments 8 and 4");
    c.clusters = 3, c.f_shift = 3, c.affine_bits = 6, c.quant_bits = 6, c.segment_frames = 8;
  }
  {
    auto& c = add("enc_collapse_k6_seg4", "horse-collapse-8v", 5, "K = 6, segments of 4, Q 10");
    c.clusters = 6, c.segment_frames = 4, c.quant_bits = 10;
  }
  return v;
}

std::string describe_config(const EncoderConfig& c) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "quant_bits=%d affine_bits=%d clusters=%u segment_frames=%u grid_bits=%d weight_bits=%d f_shift=%d "
                "max_p=%u reorder_vertices=%d",
                c.quant_bits, c.affine_bits, c.clusters, c.segment_frames, c.grid_bits, c.weight_bits, c.f_shift,
                c.max_p, c.reorder_vertices ? 1 : 0);
  return buf;
}

}  // namespace famc::vectors
