// One decoding path (issue 11, docs/conformance.md "Tools"): the plain decode and the decode with an
// observer run the same functions, the same number of times, and give the same output, on every
// stream of the conformance suite (valid and error vectors) and every frozen stream.
//
// This program links the golden decoder built again with -finstrument-functions (famc_dec_probe,
// tests/dec/CMakeLists.txt): every function of it, inlined or not, calls __cyg_profile_func_enter,
// which counts calls per function address. The addresses are named from this executable's symbol
// table and the names normalised so that the two instantiations of each decoding template (NoTrace,
// Trace: dec/trace.h) compare equal. Left out: dec/trace.h itself (the hooks and the bin-reporting
// engine wrapper), and the engine's read-only accessors the hooks call to read the bit positions and
// registers they report (CabacDecoder::bit_position, ::state).
#include <cxxabi.h>
#include <elf.h>
#include <gtest/gtest.h>
#include <link.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "dec/decoder.h"
#include "test_corpus.h"

namespace {
std::unordered_map<void*, uint64_t>* g_counts = nullptr;  // calls per function, while a decode is counted
}

extern "C" {
__attribute__((no_instrument_function)) void __cyg_profile_func_enter(void* fn, void*) {
  if (g_counts) ++(*g_counts)[fn];
}
__attribute__((no_instrument_function)) void __cyg_profile_func_exit(void*, void*) {}
}

namespace famc {
namespace {
namespace fs = std::filesystem;

// Function names by run-time address, from the ELF symbol table of this executable.
class Symbols {
 public:
  Symbols() {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    const std::vector<char> elf{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (elf.size() < sizeof(Elf64_Ehdr)) return;
    Elf64_Ehdr eh;
    std::memcpy(&eh, elf.data(), sizeof eh);
    std::vector<Elf64_Shdr> sections(eh.e_shnum);
    for (size_t i = 0; i < sections.size(); ++i)
      std::memcpy(&sections[i], elf.data() + eh.e_shoff + i * sizeof(Elf64_Shdr), sizeof(Elf64_Shdr));
    const uintptr_t bias = load_bias();
    for (const Elf64_Shdr& s : sections) {
      if (s.sh_type != SHT_SYMTAB) continue;
      const char* strings = elf.data() + sections[s.sh_link].sh_offset;
      for (size_t off = 0; off + sizeof(Elf64_Sym) <= s.sh_size; off += sizeof(Elf64_Sym)) {
        Elf64_Sym sym;
        std::memcpy(&sym, elf.data() + s.sh_offset + off, sizeof sym);
        if (ELF64_ST_TYPE(sym.st_info) != STT_FUNC || sym.st_value == 0) continue;
        names_[reinterpret_cast<void*>(bias + sym.st_value)] = demangle(strings + sym.st_name);
      }
    }
  }
  const std::string* name(void* address) const {
    const auto it = names_.find(address);
    return it == names_.end() ? nullptr : &it->second;
  }

 private:
  static uintptr_t load_bias() {
    uintptr_t bias = 0;
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* out) {
          *static_cast<uintptr_t*>(out) = info->dlpi_addr;
          return 1;  // the first object is the executable
        },
        &bias);
    return bias;
  }
  static std::string demangle(const char* mangled) {
    int status = 0;
    char* d = abi::__cxa_demangle(mangled, nullptr, nullptr, &status);
    std::string s = status == 0 && d ? d : mangled;
    std::free(d);
    return s;
  }
  std::unordered_map<void*, std::string> names_;
};

const Symbols& symbols() {
  static const Symbols s;
  return s;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

// The two instantiations of a decoding template under one name: the traced one's policy and bin
// decoder named as the plain one's.
std::string normalised(std::string name) {
  replace_all(name, "famc::detail::Trace::TracedCabac", "famc::CabacDecoder");
  replace_all(name, "famc::detail::Trace::Section", "famc::detail::NoTrace::Section");
  replace_all(name, "famc::detail::Trace", "famc::detail::NoTrace");
  return name;
}

bool observation_accessor(const std::string& name) {
  return name.rfind("famc::CabacDecoder::bit_position", 0) == 0 || name.rfind("famc::CabacDecoder::state", 0) == 0;
}

// The output, as the sink sees it, and what the observer was told.
class Collector final : public DecoderSink, public DecoderObserver {
 public:
  void on_imesh(const ImeshOutput& im) override { add(im.positions.data(), im.positions.size() * 6); }
  void on_segment(const SegmentOutput& s) override { add(s.positions.data(), s.positions.size() * 6); }
  void on_bin(const BinEvent& b) override { regular_bins += b.kind == BinKind::regular; }
  void on_syntax(const SyntaxEvent&) override { ++elements; }
  void on_section(const SectionEvent&) override {}
  void on_row(const RowEvent&) override {}
  void on_vertex(const VertexEvent&) override {}
  std::vector<uint8_t> output;
  uint64_t regular_bins = 0, elements = 0;

 private:
  void add(const void* p, size_t n) {
    const uint8_t* b = static_cast<const uint8_t*>(p);
    output.insert(output.end(), b, b + n);
  }
};

struct Counted {
  Status status;
  std::vector<uint8_t> output;
  std::map<std::string, uint64_t> calls;  // normalised function name -> calls
  uint64_t regular_bins = 0, elements = 0;
  size_t unnamed = 0;                     // counted addresses without a symbol
};

Counted decode_counted(const std::vector<uint8_t>& stream, bool observed) {
  std::unordered_map<void*, uint64_t> counts;
  Collector c;
  MemoryByteSource src(stream.data(), stream.size());
  g_counts = &counts;
  const Status st = decode_stream(src, c, observed ? &c : nullptr);
  g_counts = nullptr;
  Counted r{st, std::move(c.output), {}, c.regular_bins, c.elements, 0};
  for (const auto& [address, n] : counts) {
    const std::string* name = symbols().name(address);
    if (!name) {
      ++r.unnamed;
      continue;
    }
    if (!observation_accessor(*name)) r.calls[normalised(*name)] += n;
  }
  return r;
}

// Empty when both decodes called the same functions as often, else the first difference.
std::string call_difference(const Counted& plain, const Counted& traced) {
  auto p = plain.calls.begin(), t = traced.calls.begin();
  while (p != plain.calls.end() || t != traced.calls.end()) {
    if (t == traced.calls.end() || (p != plain.calls.end() && p->first < t->first))
      return p->first + ": called " + std::to_string(p->second) + " times without the observer, never with it";
    if (p == plain.calls.end() || t->first < p->first)
      return t->first + ": called " + std::to_string(t->second) + " times with the observer, never without it";
    if (p->second != t->second)
      return p->first + ": " + std::to_string(p->second) + " calls without the observer, " + std::to_string(t->second) +
             " with it";
    ++p, ++t;
  }
  return "";
}

TEST(OneDecodingPath, ThePlainAndTheObservedDecodeCallTheSameFunctionsAndGiveTheSameOutput) {
  // The golden decoder's own path: the fast kernels of the plain decode (dec/recon_kernel.h) are checked
  // against it by test_recon_kernels.
  select_recon_kernels(ReconKernelChoice::c);
  const std::vector<fs::path> streams = test::suite_stream_paths();
  ASSERT_GT(streams.size(), 140u);
  decode_counted(test::read_file(streams.front()), false);  // builds the engine's tables, once per process
  size_t decoded = 0, regular_bins = 0;
  for (const fs::path& p : streams) {
    const std::vector<uint8_t> s = test::read_file(p);
    const Counted plain = decode_counted(s, false), traced = decode_counted(s, true);
    ASSERT_EQ(plain.unnamed + traced.unnamed, 0u) << p << ": functions without a symbol";
    // The probe counts what it should: every regular bin the observer saw is a decode_decision call.
    const auto decisions = plain.calls.find("famc::CabacDecoder::decode_decision(famc::ContextModel&)");
    EXPECT_EQ(decisions == plain.calls.end() ? 0 : decisions->second, traced.regular_bins) << p;
    const std::string d = call_difference(plain, traced);
    EXPECT_TRUE(d.empty()) << p << ": " << d;
    EXPECT_EQ(plain.status.code, traced.status.code) << p;
    EXPECT_EQ(plain.status.error, traced.status.error) << p;
    EXPECT_TRUE(plain.output == traced.output) << p << ": the output differs";
    decoded += plain.status.ok();
    regular_bins += traced.regular_bins;
  }
  EXPECT_GE(decoded, 46u) << "the suite's valid vectors and the frozen streams decode";
  EXPECT_GT(regular_bins, 100000u);
}

}  // namespace
}  // namespace famc
