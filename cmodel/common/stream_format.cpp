#include "common/stream_format.h"

namespace famc {
namespace {

void init_all(ContextModel* ctx, size_t n) {
  for (size_t i = 0; i < n; ++i) ctx[i] = ContextModel::from_init(kEquiprobableInit);
}

void put_u16(uint16_t v, std::vector<uint8_t>& out) {
  out.push_back(static_cast<uint8_t>(v));
  out.push_back(static_cast<uint8_t>(v >> 8));
}

}  // namespace

void ImeshContexts::init() {
  init_all(&position_prefix[0][0], 6);
  init_all(&triangle_prefix[0][0], 6);
}

void SkinningContexts::init() {
  init_all(&partition_symbol, 1);
  init_all(&partition_run, 1);
  init_all(&neighbour_count, 1);
  init_all(&neighbour_index, 1);
  init_all(&eta, 1);
  init_all(&weight, 1);
}

void DctContexts::init() {
  init_all(&skip_flag, 1);
  init_all(p_prefix, 2);
  init_all(dimres_prefix, 2);
  init_all(&coded_block_flag, 1);
  init_all(significant_coeff_flag, profile::kMaxDctLength);
  init_all(last_significant_coeff_flag, profile::kMaxDctLength);
  init_all(abs_level_prefix, 2);
}

void Coder1Contexts::init() {
  init_all(&p_prefix, 1);
  init_all(&f_prefix, 1);
  init_all(&significant, 1);
  init_all(&magnitude, 1);
}

void write_u32le(uint32_t v, std::vector<uint8_t>& out) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

bool read_u32le(ByteSource& src, uint32_t& value) {
  value = 0;
  for (int i = 0; i < 4; ++i) {
    uint8_t b = 0;
    if (!src.next_byte(b)) return false;
    value |= uint32_t{b} << (8 * i);
  }
  return true;
}

void write_stream_header(const StreamHeader& h, std::vector<uint8_t>& out) {
  out.insert(out.end(), kMagic, kMagic + 4);
  out.push_back(h.version);
  out.push_back(static_cast<uint8_t>(h.entropy_coder));
  out.push_back(h.grid_bits);
  out.push_back(h.weight_bits);
  out.push_back(h.f_shift);
  out.push_back(h.segment_frames);
  put_u16(0, out);  // reserved_zero_16bits
  write_u32le(h.num_vertices, out);
  write_u32le(h.num_triangles, out);
  write_u32le(h.num_p_frames, out);
  for (uint32_t b : h.bbox_min_bits) write_u32le(b, out);
  write_u32le(h.grid_step_bits, out);
}

Status read_stream_header(ByteSource& src, StreamHeader& h) {
  uint8_t b[kStreamHeaderBytes];
  for (uint32_t i = 0; i < kStreamHeaderBytes; ++i) {
    if (!src.next_byte(b[i])) {
      if (i < 4) return Status::of(ErrorId::short_magic);
      return Status::of(ErrorId::header_truncated);
    }
    if (i < 4 && b[i] != kMagic[i]) return Status::of(ErrorId::bad_magic);
  }
  auto u32 = [&](int at) {
    return uint32_t{b[at]} | uint32_t{b[at + 1]} << 8 | uint32_t{b[at + 2]} << 16 | uint32_t{b[at + 3]} << 24;
  };
  h.version = b[4];
  if (h.version < kBitstreamVersion || h.version > kBitstreamVersionMax) return Status::of(ErrorId::version);
  if (b[5] > static_cast<uint8_t>(EntropyCoder::coder3))
    return Status::of(ErrorId::entropy_coder);
  h.entropy_coder = static_cast<EntropyCoder>(b[5]);
  h.grid_bits = b[6];
  h.weight_bits = b[7];
  h.f_shift = b[8];
  h.segment_frames = b[9];
  if (b[10] != 0 || b[11] != 0) return Status::of(ErrorId::reserved_bits);
  h.num_vertices = u32(12);
  h.num_triangles = u32(16);
  h.num_p_frames = u32(20);
  for (int a = 0; a < 3; ++a) h.bbox_min_bits[a] = u32(24 + 4 * a);
  h.grid_step_bits = u32(36);

  if (h.grid_bits < profile::kMinGridBits || h.grid_bits > profile::kMaxGridBits)
    return Status::of(ErrorId::grid_bits);
  if (h.weight_bits < profile::kMinWeightBits || h.weight_bits > profile::kMaxWeightBits)
    return Status::of(ErrorId::weight_bits);
  if (h.f_shift > profile::kMaxFShift) return Status::of(ErrorId::f_shift);
  if (h.segment_frames < 1 || h.segment_frames > profile::kMaxSegmentFrames)
    return Status::of(ErrorId::segment_frames);
  if (h.num_vertices < 1 || h.num_vertices > profile::kMaxVertices)
    return Status::of(ErrorId::num_vertices);
  if (h.num_triangles > profile::kMaxTriangles) return Status::of(ErrorId::num_triangles);
  if (h.num_p_frames > profile::kMaxFrames) return Status::of(ErrorId::num_p_frames);
  return Status::success();
}

}  // namespace famc
