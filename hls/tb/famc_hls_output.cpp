#include "famc_hls_output.h"

#include <cstdio>
#include <sstream>

#include "spec/famc_spec_text.h"
#include "vectors/md5.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

std::vector<uint8_t> Decoded::position_bytes() const {
  std::vector<uint8_t> out;
  out.reserve(pos.size() * 2);
  for (uint16_t x : pos) {
    out.push_back(static_cast<uint8_t>(x));
    out.push_back(static_cast<uint8_t>(x >> 8));
  }
  return out;
}

std::string Decoded::position_md5() const {
  const std::vector<uint8_t> b = position_bytes();
  return famc::vectors::md5_hex(b.data(), b.size());
}

const char* status_code_name(uint64_t code) {
  return code < famc::kNumStatusCodes ? famc::status_code_name(static_cast<famc::StatusCode>(code)) : "unknown";
}
const char* error_message(uint64_t error) {
  return error < famc::kNumErrorIds ? famc::error_message(static_cast<famc::ErrorId>(error)) : "unknown";
}
const char* process_name(uint64_t process) {
  return process <= to_word(famc::ProcessId::testbench) ? famc::process_name(static_cast<famc::ProcessId>(process))
                                                        : "unknown";
}

std::string error_txt(const Decoded& d) {
  const std::string id = d.error < famc::kNumErrorIds ? famc::error_name(static_cast<famc::ErrorId>(d.error)) : "unknown";
  return std::string(status_code_name(d.code)) + "\n" + error_message(d.error) + "\ncheck " + id + " position unknown\n";
}

void peek_header(const uint8_t* data, size_t size, uint32_t& V, uint32_t& T, uint32_t& F) {
  auto u32 = [&](size_t at) {
    return size < at + 4 ? 0u
                         : uint32_t{data[at]} | uint32_t{data[at + 1]} << 8 | uint32_t{data[at + 2]} << 16 |
                               uint32_t{data[at + 3]} << 24;
  };
  V = u32(12);
  T = u32(16);
  F = u32(20);
}

void Collector::size_for(uint32_t V, uint32_t T, uint32_t F) {
  d_.perm.resize(V);
  d_.tri.resize(T);
  d_.pos.resize(size_t{F + 1} * V * 3);
}

void Collector::preallocate(uint32_t V, uint32_t T, uint32_t F) {
  if (V > kMaxVertices || T > kMaxTriangles || F > v1::kMaxFrames) return;  // rejected by the decoder anyway
  if (uint64_t{F + 1} * V * 3 > (uint64_t{1} << 28)) return;
  size_for(V, T, F);
}

void Collector::on_token(const OutToken& t) {
  auto protocol = [&](const char* what) {
    if (!d_.protocol_error.empty()) return;
    std::ostringstream o;
    o << what << " (word " << t << ")";
    d_.protocol_error = o.str();
  };
  auto field = [&](OutField f) { return static_cast<uint32_t>(get(t, f)); };
  switch (kind_of(t)) {
    case famc::OutKind::hdr:
      d_.have_header = true;
      d_.V = field(out::hdr::num_vertices);
      d_.F = field(out::hdr::num_p_frames);
      d_.T = field(out::hdr::num_triangles);
      d_.G = field(out::hdr::grid_bits);
      // Unless preallocate() sized them, the buffers grow with the words that arrive: a 41-byte stream
      // may declare 2^20 frames, and sizing the positions from the header would take gigabytes for a
      // stream that ends in the I mesh.
      if (d_.perm.size() != d_.V) d_.perm.assign(d_.V, 0);
      break;
    case famc::OutKind::order:
      d_.vertex_order_present = field(out::order::vertex_order_present);
      if (!d_.vertex_order_present)
        for (uint32_t c = 0; c < d_.V; ++c) d_.perm[c] = c;
      break;
    case famc::OutKind::perm: {
      const uint32_t c = field(out::perm::coded_index);
      if (c >= d_.V) return protocol("vertex order index out of range");
      d_.perm[c] = field(out::perm::coded_to_original);
      ++d_.perm_words;
      break;
    }
    case famc::OutKind::tri: {
      const uint32_t i = field(out::tri::triangle);
      if (i >= d_.T) return protocol("triangle index out of range");
      if (i >= d_.tri.size()) d_.tri.resize(i + 1);
      d_.tri[i] = {field(out::tri::corner0), field(out::tri::corner1), field(out::tri::corner2)};
      ++d_.tri_words;
      break;
    }
    case famc::OutKind::pos: {
      const uint64_t frame = field(out::pos::frame), c = field(out::pos::coded_index);
      if (c >= d_.V || frame > d_.F) return protocol("position out of range");
      if ((frame + 1) * d_.V * 3 > d_.pos.size()) d_.pos.resize((frame + 1) * d_.V * 3);  // frame by frame
      uint16_t* p = &d_.pos[(frame * d_.V + c) * 3];
      p[0] = static_cast<uint16_t>(field(out::pos::x));
      p[1] = static_cast<uint16_t>(field(out::pos::y));
      p[2] = static_cast<uint16_t>(field(out::pos::z));
      ++d_.pos_words;
      break;
    }
    case famc::OutKind::end:
      d_.code = field(out::end::status);
      d_.error = field(out::end::error);
      d_.process = field(out::end::process);
      break;
    default:
      protocol("unknown output word");
      break;
  }
}

namespace {
void put32(std::FILE* f, uint32_t v) {
  uint8_t b[4] = {static_cast<uint8_t>(v), static_cast<uint8_t>(v >> 8), static_cast<uint8_t>(v >> 16),
                  static_cast<uint8_t>(v >> 24)};
  std::fwrite(b, 1, 4, f);
}
bool get32(std::FILE* f, uint32_t& v) {
  uint8_t b[4];
  if (std::fread(b, 1, 4, f) != 4) return false;
  v = uint32_t{b[0]} | uint32_t{b[1]} << 8 | uint32_t{b[2]} << 16 | uint32_t{b[3]} << 24;
  return true;
}
}  // namespace

bool write_dump(const std::string& path, const Decoded& d) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  std::fwrite("FHLS", 1, 4, f);
  for (uint32_t v : {d.code, d.error, d.process, d.V, d.T, d.F, d.G, d.vertex_order_present}) put32(f, v);
  put32(f, static_cast<uint32_t>(d.cycles));
  put32(f, static_cast<uint32_t>(d.cycles >> 32));
  put32(f, static_cast<uint32_t>(d.pos_words));
  const bool sized = d.perm.size() == d.V && d.tri.size() == d.T && d.pos.size() == size_t{d.F + 1} * d.V * 3;
  if (sized) {
    for (uint32_t v : d.perm) put32(f, v);
    for (const auto& t : d.tri)
      for (uint32_t v : t) put32(f, v);
    const std::vector<uint8_t> b = d.position_bytes();
    std::fwrite(b.data(), 1, b.size(), f);
  }
  return std::fclose(f) == 0;
}

bool read_dump(const std::string& path, Decoded& d) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  char magic[4];
  bool ok = std::fread(magic, 1, 4, f) == 4 && std::string(magic, 4) == "FHLS";
  uint32_t lo = 0, hi = 0;
  ok = ok && get32(f, d.code) && get32(f, d.error) && get32(f, d.process) && get32(f, d.V) && get32(f, d.T) &&
       get32(f, d.F) && get32(f, d.G) && get32(f, d.vertex_order_present) && get32(f, lo) && get32(f, hi);
  uint32_t words = 0;
  ok = ok && get32(f, words);
  d.pos_words = words;
  d.cycles = uint64_t{hi} << 32 | lo;
  if (ok && d.V > 0 && d.V <= kMaxVertices && d.T <= kMaxTriangles && d.F <= v1::kMaxFrames) {
    std::vector<uint32_t> perm(d.V);
    std::vector<std::array<uint32_t, 3>> tri(d.T);
    std::vector<uint8_t> pos(size_t{d.F + 1} * d.V * 6);
    bool body = true;
    for (uint32_t& v : perm) body = body && get32(f, v);
    for (auto& t : tri)
      for (uint32_t& v : t) body = body && get32(f, v);
    body = body && std::fread(pos.data(), 1, pos.size(), f) == pos.size();
    if (body) {
      d.have_header = true;
      d.perm = std::move(perm);
      d.tri = std::move(tri);
      d.pos.resize(pos.size() / 2);
      for (size_t i = 0; i < d.pos.size(); ++i) d.pos[i] = static_cast<uint16_t>(pos[2 * i] | pos[2 * i + 1] << 8);
    }
  }
  std::fclose(f);
  return ok;
}

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
