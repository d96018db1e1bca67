// The version 2 I mesh (docs/bitstream.md, "Version 2: I mesh section") on arbitrary bytes, two ways
// chosen by the first byte's low bit:
//   parse   bytes 1..6 give V (1 .. 2^12), T (0 .. 2^13) and G; the rest is the section, decoded
//           plainly and with an observer (which must change nothing). A decode that succeeds holds V
//           positions on the grid, T triangles of existing vertices and a permutation.
//   write   the bytes are a triangle soup (V, then corner indices): the writer must accept any soup in
//           its traversal order and the decoder must return it (positions, triangles with windings).
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "dec/decoder.h"
#include "dec/decoder_observer.h"
#include "enc/encoder.h"
#include "enc/imesh_writer_v2.h"

namespace {

class CountingObserver final : public famc::DecoderObserver {
 public:
  void on_bin(const famc::BinEvent& b) override {
    if (b.kind == famc::BinKind::regular && (b.ctx < famc::context_base(famc::ContextSetId::imesh_v2) ||
                                             b.ctx >= famc::kNumTracedContexts))
      __builtin_trap();  // a v2 I mesh bin on a context outside its set
  }
  void on_syntax(const famc::SyntaxEvent& e) override {
    if (famc::syntax_name(e.id) == nullptr) __builtin_trap();
  }
};

void check_output(const famc::StreamHeader& h, const famc::ImeshOutput& out) {
  if (out.positions.size() != h.num_vertices || out.triangles.size() != h.num_triangles ||
      out.coded_to_original.size() != h.num_vertices)
    __builtin_trap();
  std::vector<uint8_t> seen(h.num_vertices, 0);
  for (uint32_t o : out.coded_to_original) {
    if (o >= h.num_vertices || seen[o]) __builtin_trap();
    seen[o] = 1;
  }
  for (const auto& t : out.triangles)
    for (uint32_t v : t)
      if (v >= h.num_vertices) __builtin_trap();
  for (const auto& p : out.positions)
    for (uint16_t x : p)
      if (x >> h.grid_bits) __builtin_trap();
}

void parse(const uint8_t* data, size_t size) {
  if (size < 7) return;
  famc::StreamHeader h;
  h.version = 2;
  h.num_vertices = 1 + ((uint32_t{data[1]} | uint32_t{data[2]} << 8) & 0xfff);
  h.num_triangles = (uint32_t{data[3]} | uint32_t{data[4]} << 8) & 0x1fff;
  h.grid_bits = static_cast<uint8_t>(4 + data[5] % 13);
  famc::SectionBytes b;
  b.declared = static_cast<uint32_t>(size - 6);
  b.data.assign(data + 6, data + size);
  famc::ImeshOutput plain, observed;
  const famc::Status st = famc::decode_imesh_section(b, h, plain);
  CountingObserver obs;
  const famc::Status st2 = famc::decode_imesh_section(b, h, observed, &obs);
  if (st.code != st2.code || st.error != st2.error) __builtin_trap();
  if (!st.ok()) return;
  if (plain.positions != observed.positions || plain.triangles != observed.triangles ||
      plain.coded_to_original != observed.coded_to_original)
    __builtin_trap();
  check_output(h, plain);
}

void write_and_read(const uint8_t* data, size_t size) {
  if (size < 2) return;
  const uint32_t V = 1 + data[1] % 64;
  std::vector<famc::Triangle> original;
  for (size_t i = 2; i + 3 <= size && original.size() < 200; i += 3)
    original.push_back({data[i] % V, data[i + 1] % V, data[i + 2] % V});
  famc::StreamHeader h;
  h.version = 2;
  h.num_vertices = V;
  h.num_triangles = static_cast<uint32_t>(original.size());
  famc::ImeshSyntax s;
  s.vertex_order_present = true;
  s.coded_to_original = famc::imesh_v2_vertex_order(V, original);
  std::vector<uint32_t> coded_of(V);
  for (uint32_t c = 0; c < V; ++c) coded_of[s.coded_to_original[c]] = c;
  for (uint32_t c = 0; c < V; ++c) {
    const uint32_t u = s.coded_to_original[c];
    s.positions.push_back({static_cast<uint16_t>(u * 977 & 0xffff), static_cast<uint16_t>(u * 131 & 0xffff),
                           static_cast<uint16_t>(65535 - u)});
  }
  for (const auto& t : original) s.triangles.push_back({coded_of[t[0]], coded_of[t[1]], coded_of[t[2]]});
  famc::SectionBits bits;
  famc::SectionBytes b;
  b.data = famc::write_imesh_section_v2(h, s, bits);
  b.declared = static_cast<uint32_t>(b.data.size());
  famc::ImeshOutput out;
  if (!famc::decode_imesh_section(b, h, out).ok()) __builtin_trap();
  check_output(h, out);
  if (out.positions != s.positions || out.coded_to_original != s.coded_to_original) __builtin_trap();
  std::vector<famc::Triangle> decoded;
  for (const auto& t : out.triangles) decoded.push_back({t[0], t[1], t[2]});
  if (famc::canonical_triangles(decoded) != famc::canonical_triangles(s.triangles)) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  if (data[0] & 1)
    write_and_read(data, size);
  else
    parse(data, size);
  return 0;
}
