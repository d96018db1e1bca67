// famc_hls_run: decodes famc streams with the plain C++ model of the HLS decoder (cycle by cycle) and
// prints the status, the cycle count and the per-process counters; --dump writes the decoded output
// (one stream), --table prints one markdown row of operation counts per stream (docs/hls.md).
//
//   famc_hls_run [--depths standard|minimal|deep] [--dump OUT.hlsdump] STREAM.famc
//   famc_hls_run --table [--depths ...] STREAM.famc [STREAM.famc ...]
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "famc_hls_output.h"
#include "famc_hls_report.h"

using namespace famc_hls;


int main(int argc, char** argv) {
  std::vector<std::string> inputs;
  std::string dump;
  bool table = false;
  Depths depths = Depths::standard;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--dump" && i + 1 < argc) {
      dump = argv[++i];
    } else if (a == "--table") {
      table = true;
    } else if (a == "--depths" && i + 1 < argc) {
      const std::string d = argv[++i];
      depths = d == "minimal" ? Depths::minimal : d == "deep" ? Depths::deep : Depths::standard;
    } else if (a == "--help" || a == "-h") {
      std::printf("usage: famc_hls_run [--depths standard|minimal|deep] [--dump OUT] STREAM.famc\n"
                  "       famc_hls_run --table [--depths ...] STREAM.famc...\n");
      return 0;
    } else {
      inputs.push_back(a);
    }
  }
  if (inputs.empty() || (!dump.empty() && inputs.size() != 1)) {
    std::fprintf(stderr, "famc_hls_run: give one stream (or several with --table) (--help)\n");
    return 2;
  }
  auto dec = std::make_unique<Decoder>();
  if (table) print_table_header();
  bool all_ok = true;
  for (const std::string& in : inputs) {
    std::ifstream f(in, std::ios::binary);
    if (!f) {
      std::fprintf(stderr, "famc_hls_run: cannot read %s\n", in.c_str());
      return 2;
    }
    const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
    Decoded out;
    Collector sink(out);
    const DecodeReport r = dec->decode(bytes.data(), bytes.size(), sink, depths);
    out.cycles = r.cycles;
    all_ok = all_ok && r.ok();
    if (table) {
      print_table_row(short_name(in), out.V, out.F, r);
    } else {
      print_report(in, r, std::string("types ") + kTypeBuild + ", FIFO depths " + depths_name(depths));
      if (r.ok()) std::printf("  output md5 %s (positions, frame-major, coded vertex order, u16 little-endian)\n",
                              out.position_md5().c_str());
    }
    if (!dump.empty() && !write_dump(dump, out)) {
      std::fprintf(stderr, "famc_hls_run: cannot write %s\n", dump.c_str());
      return 2;
    }
  }
  return all_ok ? 0 : 1;
}
