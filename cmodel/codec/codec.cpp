#include "codec/codec.h"

#include <algorithm>
#include <cstring>
#include <utility>

#include "codec/huge_pages.h"
#include "codec/parallel_decode.h"
#include "dec/decoder.h"

namespace famc {
namespace {

double float_from_bits(uint32_t bits) {
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

// Collects the decoder's output in one buffer in coded vertex order, and follows which section comes
// next and where it starts, so that an error can be placed. `position` is where decode_stream stands
// in the stream at each call (decode_stream_parallel keeps it so: its reading runs ahead of the calls).
class FramesSink final : public DecoderSink {
 public:
  FramesSink(DecodedFrames& out, const uint64_t& position) : out_(out), position_(position) {}

  void on_header(const StreamHeader& h) override {
    out_.header = h;
    next(StreamPart::imesh);
  }

  void on_imesh(const ImeshOutput& im) override {
    out_.coded_to_original = im.coded_to_original;
    const std::vector<uint32_t>& order = out_.coded_to_original;
    // Address space for the frames the header declares, up to 2^25 positions (192 MiB): pages are
    // touched only as frames arrive, and the buffer is not copied as it fills.
    out_.coded.reserve(std::min(declared_positions(), size_t{1} << 25));
    advise_huge_pages(out_.coded.data(), out_.coded.capacity() * sizeof out_.coded[0]);
    out_.coded.assign(im.positions.begin(), im.positions.end());
    out_.frames = 1;
    out_.triangles.resize(im.triangles.size());
    for (size_t t = 0; t < im.triangles.size(); ++t)
      for (int j = 0; j < 3; ++j) out_.triangles[t][j] = order[im.triangles[t][j]];
    next(StreamPart::skinning);
  }

  void on_skinning(const SkinningOutput&) override { next(out_.header.num_segments() ? StreamPart::segment : StreamPart::trailer); }

  // Segments arrive in order (frames 1, 1 + segment_frames, ...), so appending keeps frame f at f. Past
  // the reservation made with the I mesh, the buffer at most doubles at a time up to the frames the
  // header declares, so that the memory used grows with the frames decoded.
  void on_segment(const SegmentOutput& seg) override {
    const size_t needed = out_.coded.size() + seg.positions.size();
    if (needed > out_.coded.capacity()) {
      out_.coded.reserve(std::max(needed, std::min(declared_positions(), 2 * out_.coded.capacity())));
      advise_huge_pages(out_.coded.data(), out_.coded.capacity() * sizeof out_.coded[0]);
    }
    out_.coded.insert(out_.coded.end(), seg.positions.begin(), seg.positions.end());
    out_.frames += seg.num_frames;
    ++out_.segments;
    next(out_.segments < out_.header.num_segments() ? StreamPart::segment : StreamPart::trailer);
    out_.damage.segment = out_.segments;
  }

 private:
  size_t declared_positions() const { return size_t{out_.header.num_p_frames + 1} * out_.num_vertices(); }

  // The section that follows starts where the decode stands now.
  void next(StreamPart part) {
    out_.damage.part = part;
    out_.damage.part_offset = position_;
  }

  DecodedFrames& out_;
  const uint64_t& position_;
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
  StreamDamage& d = info.damage;
  d.part = StreamPart::header;
  d.part_offset = src.position();
  Status st = read_stream_header(src, info.header);
  if (!st.ok()) return st;
  d.part = StreamPart::imesh;
  d.part_offset = src.position();
  st = skip_section(src, info.imesh_bytes, ErrorId::imesh_truncated);
  if (!st.ok()) return st;
  d.part = StreamPart::skinning;
  d.part_offset = info.skinning_offset = src.position();
  st = skip_section(src, info.skinning_bytes, ErrorId::skinning_truncated);
  if (!st.ok()) return st;
  // Grows with the segments present, not with the count the header declares.
  for (uint32_t s = 0; s < info.header.num_segments(); ++s) {
    d.part = StreamPart::segment;
    d.segment = s;
    d.part_offset = src.position();
    uint32_t bytes = 0;
    st = skip_section(src, bytes, ErrorId::segment_truncated);
    if (!st.ok()) return st;
    info.segment_offsets.push_back(d.part_offset);
    info.segment_bytes.push_back(bytes);
  }
  d.part = StreamPart::trailer;
  d.part_offset = src.position();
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

Status decode_frames(ByteSource& src, DecodedFrames& out, unsigned threads) {
  out = DecodedFrames{};
  uint64_t position = src.position();
  out.damage.part_offset = position;
  FramesSink sink(out, position);
  const Status st = decode_stream_parallel(src, sink, threads, &position);
  out.damage.status = st;
  out.damage.stop_offset = position;
  return st;
}

GridFrames user_order_frames(const DecodedFrames& d) {
  const std::vector<uint32_t>& order = d.coded_to_original;
  GridFrames grid(d.frames);
  for (uint32_t f = 0; f < d.frames; ++f) {
    const std::array<uint16_t, 3>* coded = d.frame(f);
    grid[f].resize(order.size());
    for (size_t c = 0; c < order.size(); ++c) grid[f][order[c]] = coded[c];
  }
  return grid;
}

Status decode_animation(ByteSource& src, DecodedAnimation& out, unsigned threads) {
  DecodedFrames frames;
  const Status st = decode_frames(src, frames, threads);
  out = DecodedAnimation{};
  out.header = frames.header;
  out.grid = user_order_frames(frames);
  out.mesh = grid_frames_to_mesh(out.header, out.grid, std::move(frames.triangles));
  out.coded_to_original = std::move(frames.coded_to_original);
  out.segments = frames.segments;
  out.damage = frames.damage;
  return st;
}

std::vector<uint8_t> output_bytes(const DecodedAnimation& d) {
  std::vector<uint8_t> out;
  out.reserve(d.grid.size() * d.coded_to_original.size() * 6);
  for (const auto& frame : d.grid)
    for (uint32_t original : d.coded_to_original)
      for (uint16_t x : frame[original]) out.push_back(static_cast<uint8_t>(x)), out.push_back(static_cast<uint8_t>(x >> 8));
  return out;
}

std::string describe_damage(const StreamDamage& d, const StreamHeader& h) {
  std::string where;
  switch (d.part) {
    case StreamPart::header: where = "the stream header"; break;
    case StreamPart::imesh: where = "the I mesh section"; break;
    case StreamPart::skinning: where = "the skinning section"; break;
    case StreamPart::segment: {
      const uint64_t first = 1 + uint64_t{d.segment} * h.segment_frames;
      const uint64_t last = std::min<uint64_t>(first + h.segment_frames - 1, h.num_p_frames);
      where = "segment " + std::to_string(d.segment) + " of " + std::to_string(h.num_segments()) + " (P frames " +
              std::to_string(first) + ".." + std::to_string(last) + ")";
      break;
    }
    case StreamPart::trailer: where = "after the last segment"; break;
  }
  return where + " at byte " + std::to_string(d.part_offset) + ", stopped at byte " + std::to_string(d.stop_offset);
}

Status read_stream_info(ByteSource& src, StreamInfo& info) {
  info = StreamInfo{};
  const uint64_t start = src.position();
  const Status st = walk_sections(src, info);
  info.total_bytes = src.position() - start;
  info.damage.status = st;
  info.damage.stop_offset = src.position();
  return st;
}

}  // namespace famc
