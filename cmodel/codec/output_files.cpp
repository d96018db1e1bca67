#include "codec/output_files.h"

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <thread>

#include "codec/huge_pages.h"
#include "codec/parallel_decode.h"
#include "io/file_output.h"
#include "io/mesh_io.h"

namespace famc {
namespace {

// What the io writers refuse (io/mesh_io.cpp: check_writable): a PC2 coordinate above FLT_MAX in
// magnitude, a text one above 1e308, or NaN.
constexpr double kMaxTextMagnitude = 1e308;

// The smallest and largest grid value of each axis over every decoded frame.
struct GridRange {
  uint16_t lo[3] = {UINT16_MAX, UINT16_MAX, UINT16_MAX};
  uint16_t hi[3] = {0, 0, 0};
  uint32_t size(int a) const { return uint32_t{hi[a]} - lo[a] + 1u; }
};

GridRange grid_range(const DecodedFrames& d) {
  GridRange r;
  for (const std::array<uint16_t, 3>& q : d.coded)
    for (int a = 0; a < 3; ++a) {
      r.lo[a] = std::min(r.lo[a], q[a]);
      r.hi[a] = std::max(r.hi[a], q[a]);
    }
  return r;
}

double coordinate(const StreamHeader& h, int axis, uint16_t q) {
  return grid_position_to_float(h, {q, q, q})[axis];
}

// True when every coordinate of `d` passes the io writers' checks: the mapping from a grid value to
// its coordinate is monotonic (one rounded addition of a float32 and a product), so each axis's
// extremes bound all of its coordinates.
bool writable(const DecodedFrames& d, const GridRange& r, double max_magnitude) {
  if (d.frames == 0 || d.num_vertices() == 0) return false;
  for (const Triangle& t : d.triangles)
    for (const uint32_t v : t)
      if (v >= d.num_vertices()) return false;
  for (int a = 0; a < 3; ++a)
    for (const uint16_t q : {r.lo[a], r.hi[a]})
      if (!(std::fabs(coordinate(d.header, a, q)) <= max_magnitude)) return false;
  return true;
}

// The float mesh the io writers take, for their own error on a coordinate they refuse.
AnimatedMesh float_mesh(const DecodedFrames& d) {
  return grid_frames_to_mesh(d.header, user_order_frames(d), d.triangles);
}

// original_to_coded[u]: the coded index of user vertex u.
std::vector<uint32_t> original_to_coded(const DecodedFrames& d) {
  std::vector<uint32_t> inverse(d.num_vertices());
  for (uint32_t c = 0; c < inverse.size(); ++c) inverse[d.coded_to_original[c]] = c;
  return inverse;
}

// Runs fn(begin, end) on `threads` contiguous runs of frames 0 .. frames - 1, one per thread (the
// calling thread takes the first); rethrows the exception of the lowest run that threw.
template <class Fn>
void split_frames(uint32_t frames, unsigned threads, Fn&& fn) {
  if (threads == 0) threads = default_decode_threads();
  threads = std::max(1u, std::min(threads, frames));
  auto run = [&](unsigned i, std::exception_ptr& error) {
    try {
      fn(static_cast<uint32_t>(uint64_t{frames} * i / threads), static_cast<uint32_t>(uint64_t{frames} * (i + 1) / threads));
    } catch (...) {
      error = std::current_exception();
    }
  };
  std::vector<std::exception_ptr> errors(threads);
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < threads; ++i) pool.emplace_back(run, i, std::ref(errors[i]));
  run(0, errors[0]);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

uint32_t float_bits(float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

void store_le32(char* out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<char>((v >> (8 * i)) & 0xff);
}

// --- Text frames

// The text of each grid value of one axis, "%.9g" of its coordinate as io/mesh_io.cpp prints it
// (to_chars, general format, precision 9), printed the first time its length is asked for. Each text
// sits in a slot of kSlot bytes, so that it can be copied as a fixed kCopy bytes.
class AxisNumbers {
 public:
  static constexpr size_t kSlot = 24, kCopy = 16;  // "-1.23456789e-308", the longest, has 16 characters
  AxisNumbers(const StreamHeader& h, int axis, uint16_t lo, uint32_t count)
      : h_(h), axis_(axis), lo_(lo), length_(count, 0), text_(new char[size_t{count} * kSlot]) {}
  size_t length(uint16_t q) {
    const uint32_t i = q - lo_;
    if (length_[i] == 0) {
      char* slot = text_.get() + size_t{i} * kSlot;
      const auto r = std::to_chars(slot, slot + kCopy, coordinate(h_, axis_, q), std::chars_format::general, 9);
      if (r.ec != std::errc()) throw std::logic_error("a coordinate longer than its slot");
      length_[i] = static_cast<uint8_t>(r.ptr - slot);
    }
    return length_[i];
  }
  // Precondition: length(q) was asked for.
  const char* text(uint16_t q) const { return text_.get() + static_cast<size_t>(q - lo_) * kSlot; }

 private:
  const StreamHeader& h_;
  int axis_;
  uint16_t lo_;
  std::vector<uint8_t> length_;
  std::unique_ptr<char[]> text_;
};

void append(std::string& out, uint64_t value) {
  char buffer[24];
  out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

// The lines after the positions, the same in every frame.
std::string triangle_lines(const DecodedFrames& d, TextFormat format) {
  const char* prefix = format == TextFormat::obj ? "f " : "3 ";
  const uint32_t first = format == TextFormat::obj ? 1 : 0;
  std::string text;
  text.reserve(d.triangles.size() * 24);
  for (const Triangle& t : d.triangles) {
    text += prefix;
    for (int j = 0; j < 3; ++j) {
      if (j > 0) text += ' ';
      append(text, uint64_t{t[j]} + first);
    }
    text += '\n';
  }
  return text;
}

// The lines before the positions.
std::string text_header(const DecodedFrames& d, TextFormat format) {
  if (format == TextFormat::obj) return {};
  std::string text = "OFF\n";
  append(text, d.num_vertices());
  text += ' ';
  append(text, d.triangles.size());
  text += " 0\n";
  return text;
}

// One thread's frames: each file is [header][position lines][triangle lines] in one buffer, the
// constant triangle lines copied in once and every frame's header and positions placed right before
// them.
void write_text_run(const DecodedFrames& d, TextFormat format, const std::string& dir, const GridRange& range,
                    const std::vector<uint32_t>& inverse, const std::string& header, const std::string& triangles,
                    uint32_t begin, uint32_t end) {
  const uint32_t V = d.num_vertices();
  const std::string_view prefix = format == TextFormat::obj ? "v " : "";
  AxisNumbers numbers[3] = {AxisNumbers(d.header, 0, range.lo[0], range.size(0)),
                            AxisNumbers(d.header, 1, range.lo[1], range.size(1)),
                            AxisNumbers(d.header, 2, range.lo[2], range.size(2))};
  const size_t max_line = prefix.size() + 3 * AxisNumbers::kSlot + 3;
  const size_t positions_at = header.size() + size_t{V} * max_line;  // where the triangle lines start
  std::unique_ptr<char[]> buffer(new char[positions_at + triangles.size()]);
  std::memcpy(buffer.get() + positions_at, triangles.data(), triangles.size());
  const char* extension = format == TextFormat::obj ? ".obj" : ".off";
  for (uint32_t f = begin; f < end; ++f) {
    const std::array<uint16_t, 3>* coded = d.frame(f);
    size_t bytes = 0;
    for (uint32_t u = 0; u < V; ++u) {
      const std::array<uint16_t, 3>& q = coded[inverse[u]];
      bytes += prefix.size() + numbers[0].length(q[0]) + numbers[1].length(q[1]) + numbers[2].length(q[2]) + 3;
    }
    char* const start = buffer.get() + positions_at - bytes - header.size();
    char* p = start;
    std::memcpy(p, header.data(), header.size());
    p += header.size();
    // A number is copied as kCopy bytes, the bytes past its end overwritten by what follows, unless
    // that would write past the positions (into the triangle lines).
    const char* const limit = buffer.get() + positions_at;
    for (uint32_t u = 0; u < V; ++u) {
      const std::array<uint16_t, 3>& q = coded[inverse[u]];
      std::memcpy(p, prefix.data(), prefix.size());
      p += prefix.size();
      for (int a = 0; a < 3; ++a) {
        const size_t n = numbers[a].length(q[a]);
        if (limit - p >= static_cast<ptrdiff_t>(AxisNumbers::kCopy)) std::memcpy(p, numbers[a].text(q[a]), AxisNumbers::kCopy);
        else std::memcpy(p, numbers[a].text(q[a]), n);
        p += n;
        *p++ = a < 2 ? ' ' : '\n';
      }
    }
    const std::string path = (std::filesystem::path(dir) / (std::to_string(f + 1) + extension)).string();
    write_file_atomically(path, std::string_view(start, buffer.get() + positions_at + triangles.size() - start));
  }
}

}  // namespace

OutputBytes pc2_file_bytes(const DecodedFrames& d, unsigned threads) {
  const GridRange range = grid_range(d);
  if (!writable(d, range, FLT_MAX)) {  // pc2_bytes throws its own error
    const std::string bytes = pc2_bytes(float_mesh(d));
    OutputBytes out{std::unique_ptr<char[]>(new char[bytes.size()]), bytes.size()};
    std::memcpy(out.data.get(), bytes.data(), bytes.size());
    return out;
  }
  const uint32_t V = d.num_vertices();
  // pc2_bytes's header: signature, version 1, vertices, start frame 0.0f, sample rate 1.0f, samples.
  constexpr size_t kHeader = 32;
  OutputBytes out;
  out.size = kHeader + size_t{d.frames} * V * 12;
  out.data.reset(new char[out.size]);
  advise_huge_pages(out.data.get(), out.size);
  std::memcpy(out.data.get(), "POINTCACHE2\0", 12);
  store_le32(out.data.get() + 12, 1);
  store_le32(out.data.get() + 16, V);
  store_le32(out.data.get() + 20, float_bits(0.0f));
  store_le32(out.data.get() + 24, float_bits(1.0f));
  store_le32(out.data.get() + 28, d.frames);
  // Each axis's float32 bits per grid value used.
  std::vector<uint32_t> bits[3];
  for (int a = 0; a < 3; ++a) {
    bits[a].resize(range.size(a));
    for (uint32_t i = 0; i < bits[a].size(); ++i)
      bits[a][i] = float_bits(static_cast<float>(coordinate(d.header, a, static_cast<uint16_t>(range.lo[a] + i))));
  }
  const std::vector<uint32_t> inverse = original_to_coded(d);
  split_frames(d.frames, threads, [&](uint32_t begin, uint32_t end) {
    for (uint32_t f = begin; f < end; ++f) {
      const std::array<uint16_t, 3>* coded = d.frame(f);
      char* p = out.data.get() + kHeader + size_t{f} * V * 12;
      for (uint32_t u = 0; u < V; ++u, p += 12) {
        const std::array<uint16_t, 3>& q = coded[inverse[u]];
        for (int a = 0; a < 3; ++a) store_le32(p + 4 * a, bits[a][q[a] - range.lo[a]]);
      }
    }
  });
  return out;
}

std::string_view raw_output_bytes(const DecodedFrames& d, std::vector<uint8_t>& scratch) {
  static_assert(sizeof(std::array<uint16_t, 3>) == 6, "positions are packed");
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  return {reinterpret_cast<const char*>(d.coded.data()), d.coded.size() * 6};
#endif
  scratch.clear();
  scratch.reserve(d.coded.size() * 6);
  for (const std::array<uint16_t, 3>& q : d.coded)
    for (const uint16_t x : q) scratch.push_back(static_cast<uint8_t>(x)), scratch.push_back(static_cast<uint8_t>(x >> 8));
  return {reinterpret_cast<const char*>(scratch.data()), scratch.size()};
}

void write_text_frames(const DecodedFrames& d, TextFormat format, const std::string& dir, unsigned threads) {
  const GridRange range = grid_range(d);
  if (!writable(d, range, kMaxTextMagnitude)) {  // the io writer throws its own error
    (format == TextFormat::obj ? write_obj_folder : write_off_folder)(float_mesh(d), dir);
    return;
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create folder: " + ec.message());
  const std::vector<uint32_t> inverse = original_to_coded(d);
  const std::string header = text_header(d, format), triangles = triangle_lines(d, format);
  split_frames(d.frames, threads, [&](uint32_t begin, uint32_t end) {
    write_text_run(d, format, dir, range, inverse, header, triangles, begin, end);
  });
}

}  // namespace famc
