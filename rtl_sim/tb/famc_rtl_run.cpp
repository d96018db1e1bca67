// famc_rtl_run: decodes famc streams with the RTL decoder (famc_dec_top, Verilated) and prints the
// status, the cycles and the per-process counters as famc_hls_run does; --table prints the same
// markdown rows (docs/hls_counts.md), --dump writes the output and the stage dumps in the vectors'
// formats, so that `famc verify` checks them.
//
//   famc_rtl_run [--config NAME] [--seed S] [--stall P] [--trace out.fst] [--dump DIR] STREAM.famc
//   famc_rtl_run --table [--config NAME] [--seed S] [--stall P] STREAM.famc [STREAM.famc ...]
//   famc_rtl_run --configs      the configurations of this build
//
// --stall P: in every cycle the input has a gap and the output is not ready, each with probability P
// (the output must not change; the cycles do).
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "famc_hls_report.h"
#include "famc_rtl_decoder.h"
#include "vectors/dumps.h"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: famc_rtl_run [--config NAME] [--seed S] [--stall P] [--trace OUT.fst] [--dump DIR] STREAM.famc\n"
               "       famc_rtl_run --table [--config NAME] [--seed S] [--stall P] STREAM.famc...\n"
               "       famc_rtl_run --configs\n");
  return 2;
}

bool write_file(const std::string& path, const std::string& data) {
  std::ofstream f(path, std::ios::binary);
  f.write(data.data(), static_cast<std::streamsize>(data.size()));
  return static_cast<bool>(f);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> inputs;
  std::string dump_dir, config = "standard";
  bool table = false;
  famc_rtl::RunOptions opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--table") {
      table = true;
    } else if (a == "--seed" && i + 1 < argc) {
      opt.seed = std::strtoull(argv[++i], nullptr, 0);
    } else if (a == "--stall" && i + 1 < argc) {
      opt.stall = std::strtod(argv[++i], nullptr);
    } else if (a == "--trace" && i + 1 < argc) {
      opt.trace_path = argv[++i];
    } else if (a == "--config" && i + 1 < argc) {
      config = argv[++i];
    } else if (a == "--configs") {
      for (const std::string& c : famc_rtl::configuration_names())
        std::printf("%s: %s\n", c.c_str(), famc_rtl::make_decoder(c)->description());
      return 0;
    } else if (a == "--dump" && i + 1 < argc) {
      dump_dir = argv[++i];
    } else if (a == "--help" || a == "-h") {
      usage();
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "famc_rtl_run: unknown option %s\n", a.c_str());
      return usage();
    } else {
      inputs.push_back(a);
    }
  }
  if (inputs.empty() || ((!dump_dir.empty() || !opt.trace_path.empty()) && inputs.size() != 1)) return usage();

  const std::unique_ptr<famc_rtl::Decoder> dec = famc_rtl::make_decoder(config);
  if (!dec) {
    std::fprintf(stderr, "famc_rtl_run: no configuration %s in this build (--configs)\n", config.c_str());
    return 2;
  }
  if (!opt.trace_path.empty() && !dec->can_trace()) {
    std::fprintf(stderr, "famc_rtl_run: configuration %s is built without waveform tracing\n", config.c_str());
    return 2;
  }
  if (table) famc_hls::print_table_header();
  bool all_ok = true;
  for (const std::string& in : inputs) {
    std::ifstream f(in, std::ios::binary);
    if (!f) {
      std::fprintf(stderr, "famc_rtl_run: cannot read %s\n", in.c_str());
      return 2;
    }
    const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
    famc_hls::Decoded out;
    famc_hls::Collector sink(out);
    famc::vectors::DecodeDump dumps;
    std::unique_ptr<famc::vectors::DumpWriter> writer;
    if (!dump_dir.empty()) {
      writer = std::make_unique<famc::vectors::DumpWriter>(dumps);
      opt.observer = &writer->observer();
    }
    const famc_rtl::Report r = dec->decode(bytes.data(), bytes.size(), sink, opt);
    all_ok = all_ok && r.ok() && out.protocol_error.empty();
    if (table) {
      famc_hls::print_table_row(famc_hls::short_name(in), out.V, out.F, r);
    } else {
      famc_hls::print_report(in, r, std::string("RTL ") + dec->name() + ": " + dec->description());
      if (!out.protocol_error.empty()) std::printf("  output protocol error: %s\n", out.protocol_error.c_str());
      if (r.assertion_failures) std::printf("  %d assertion failures\n", r.assertion_failures);
      if (r.ok()) std::printf("  output md5 %s (positions, frame-major, coded vertex order, u16 little-endian)\n",
                              out.position_md5().c_str());
    }
    if (writer) {
      writer->finish();
      const std::vector<uint8_t> pos = out.position_bytes();
      bool ok = write_file(dump_dir + "/output.bin", std::string(pos.begin(), pos.end()));
      for (const char* stage : {"bins", "levels", "coeffs", "idct", "pred", "recon"})
        for (const char* ext : {".txt", ".hex"}) {
          const std::string name = std::string(stage) + ext;
          ok = ok && write_file(dump_dir + "/" + name, dumps.files[name]);
        }
      if (!ok) {
        std::fprintf(stderr, "famc_rtl_run: cannot write the dumps into %s\n", dump_dir.c_str());
        return 2;
      }
    }
  }
  return all_ok ? 0 : 1;
}
