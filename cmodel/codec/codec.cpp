#include "codec/codec.h"

#include <cstring>
#include <utility>

#include "codec/parallel_decode.h"
#include "dec/decoder.h"

namespace famc {
namespace {

double float_from_bits(uint32_t bits) {
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

// Collects the decoder's output in the user's vertex order.
class AnimationSink final : public DecoderSink {
 public:
  explicit AnimationSink(DecodedAnimation& out) : out_(out) {}

  void on_header(const StreamHeader& h) override { out_.header = h; }

  void on_imesh(const ImeshOutput& im) override {
    coded_to_original_ = im.coded_to_original;
    out_.grid.assign(1, std::vector<std::array<uint16_t, 3>>(coded_to_original_.size()));
    for (size_t c = 0; c < im.positions.size(); ++c) out_.grid[0][coded_to_original_[c]] = im.positions[c];
    triangles_.resize(im.triangles.size());
    for (size_t t = 0; t < im.triangles.size(); ++t)
      for (int j = 0; j < 3; ++j) triangles_[t][j] = coded_to_original_[im.triangles[t][j]];
  }

  // Segments arrive in order (frames 1, 1 + segment_frames, ...), so appending keeps frames[f] at f.
  void on_segment(const SegmentOutput& seg) override {
    const size_t V = coded_to_original_.size();
    for (uint32_t t = 0; t < seg.num_frames; ++t) {
      std::vector<std::array<uint16_t, 3>>& frame = out_.grid.emplace_back(V);
      for (size_t c = 0; c < V; ++c) frame[coded_to_original_[c]] = seg.positions[t * V + c];
    }
  }

  std::vector<Triangle>& triangles() { return triangles_; }

 private:
  DecodedAnimation& out_;
  std::vector<uint32_t> coded_to_original_;
  std::vector<Triangle> triangles_;
};

// Reads a section's byte count and skips that many bytes.
Status skip_section(ByteSource& src, uint32_t& bytes, ErrorId truncated) {
  if (!read_u32le(src, bytes)) return Status::of(truncated);
  uint8_t byte;
  for (uint32_t i = 0; i < bytes; ++i)
    if (!src.next_byte(byte)) return Status::of(truncated);
  return Status::success();
}

Status walk_sections(ByteSource& src, StreamInfo& info) {
  Status st = read_stream_header(src, info.header);
  if (!st.ok()) return st;
  st = skip_section(src, info.imesh_bytes, ErrorId::imesh_truncated);
  if (!st.ok()) return st;
  st = skip_section(src, info.skinning_bytes, ErrorId::skinning_truncated);
  if (!st.ok()) return st;
  // Grows with the segments present, not with the count the header declares.
  for (uint32_t s = 0; s < info.header.num_segments(); ++s) {
    uint32_t bytes = 0;
    st = skip_section(src, bytes, ErrorId::segment_truncated);
    if (!st.ok()) return st;
    info.segment_bytes.push_back(bytes);
  }
  uint8_t extra;
  if (src.next_byte(extra)) return Status::of(ErrorId::trailing_bytes);
  return Status::success();
}

}  // namespace

std::array<double, 3> grid_position_to_float(const StreamHeader& h, const std::array<uint16_t, 3>& q) {
  const double step = float_from_bits(h.grid_step_bits);
  std::array<double, 3> p;
  for (int a = 0; a < 3; ++a) p[a] = float_from_bits(h.bbox_min_bits[a]) + q[a] * step;
  return p;
}

AnimatedMesh grid_frames_to_mesh(const StreamHeader& h, const GridFrames& grid, std::vector<Triangle> triangles) {
  AnimatedMesh mesh;
  mesh.num_vertices = grid.empty() ? 0 : static_cast<uint32_t>(grid[0].size());
  mesh.triangles = std::move(triangles);
  mesh.frames.resize(grid.size());
  for (size_t f = 0; f < grid.size(); ++f) {
    mesh.frames[f].resize(grid[f].size());
    for (size_t v = 0; v < grid[f].size(); ++v) mesh.frames[f][v] = grid_position_to_float(h, grid[f][v]);
  }
  return mesh;
}

Status decode_animation(ByteSource& src, DecodedAnimation& out, unsigned threads) {
  out = DecodedAnimation{};
  AnimationSink sink(out);
  const Status st = decode_stream_parallel(src, sink, threads);
  if (!st.ok()) {
    out = DecodedAnimation{};
    return st;
  }
  out.mesh = grid_frames_to_mesh(out.header, out.grid, std::move(sink.triangles()));
  return st;
}

Status read_stream_info(ByteSource& src, StreamInfo& info) {
  info = StreamInfo{};
  const uint64_t start = src.position();
  const Status st = walk_sections(src, info);
  info.total_bytes = src.position() - start;
  return st;
}

}  // namespace famc
