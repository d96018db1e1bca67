#include "famc_hls_report.h"

#include <cstdio>

namespace famc_hls {
inline namespace FAMC_HLS_NS {

namespace {
using ull = unsigned long long;
}  // namespace

std::string short_name(const std::string& path) {
  // vectors/<name>/stream.famc -> <name>; dir/<name>.famc -> <name>
  std::string p = path;
  const std::string tail = "/stream.famc";
  if (p.size() > tail.size() && p.compare(p.size() - tail.size(), tail.size(), tail) == 0) p.resize(p.size() - tail.size());
  const size_t slash = p.find_last_of('/');
  if (slash != std::string::npos) p = p.substr(slash + 1);
  if (p.size() > 5 && p.compare(p.size() - 5, 5, ".famc") == 0) p.resize(p.size() - 5);
  return p;
}

uint64_t busy(uint64_t steps, uint64_t stall_in, uint64_t stall_out) { return steps - stall_in - stall_out; }

void print_report(const std::string& in, const DecodeReport& r, const std::string& what) {
  std::printf("%s: %s (%s, from %s), %llu cycles, %s\n", in.c_str(), status_name(static_cast<unsigned>(r.status.code)),
              message_text(static_cast<unsigned>(r.status.msg)), source_name(static_cast<unsigned>(r.status.source)),
              static_cast<ull>(r.cycles), what.c_str());
  std::printf("  parser: %llu regular + %llu bypass + %llu terminate bins, %llu bytes, %llu tokens, busy %llu\n",
              (ull)r.parser.bins_regular, (ull)r.parser.bins_bypass, (ull)r.parser.bins_terminate,
              (ull)r.parser.bytes, (ull)r.parser.tokens,
              (ull)busy(r.parser.steps, r.parser.stall_in, r.parser.stall_out));
  std::printf("  delta: %llu rows, %llu levels, %llu predicted adds, busy %llu\n", (ull)r.delta.rows,
              (ull)r.delta.levels, (ull)r.delta.adds, (ull)busy(r.delta.steps, r.delta.stall_in, r.delta.stall_out));
  std::printf("  idct: %llu rows, %llu dequant mults, %llu MACs (%llu non-zero), %llu samples, busy %llu\n",
              (ull)r.idct.rows, (ull)r.idct.dequant_mults, (ull)r.idct.idct_macs, (ull)r.idct.idct_macs_nonzero,
              (ull)r.idct.samples, (ull)busy(r.idct.steps, r.idct.stall_in, r.idct.stall_out));
  std::printf("  recon: %llu pair steps, %llu MACs, %llu positions, busy %llu\n", (ull)r.recon.pair_steps,
              (ull)r.recon.macs, (ull)r.recon.positions, (ull)busy(r.recon.steps, r.recon.stall_in, r.recon.stall_out));
  std::printf("  FIFO peaks: in %d/%d parse %d/%d levels %d/%d samples %d/%d out %d/%d\n", r.fifo_in.peak,
              r.fifo_in.depth, r.fifo_parse.peak, r.fifo_parse.depth, r.fifo_levels.peak, r.fifo_levels.depth,
              r.fifo_samples.peak, r.fifo_samples.depth, r.fifo_out.peak, r.fifo_out.depth);
}

void print_table_header() {
  std::printf("| stream | V | F | status | cycles | parser: bins (regular + bypass + term) | parser busy | "
              "delta: levels / adds | IDCT: dequant mults / MACs | recon: MACs | busy delta / IDCT / recon | "
              "FIFO peak parse / levels / samples / out |\n");
  std::printf("|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---|\n");
}

void print_table_row(const std::string& name, uint32_t V, uint32_t F, const DecodeReport& r) {
  const ParserStats& p = r.parser;
  std::printf("| %s | %u | %u | %s | %llu | %llu (%llu + %llu + %llu) | %llu | %llu / %llu | %llu / %llu | %llu | "
              "%llu / %llu / %llu | %d / %d / %d / %d |\n",
              name.c_str(), V, F, status_name(static_cast<unsigned>(r.status.code)), (ull)r.cycles,
              (ull)(p.bins_regular + p.bins_bypass + p.bins_terminate), (ull)p.bins_regular, (ull)p.bins_bypass,
              (ull)p.bins_terminate, (ull)busy(p.steps, p.stall_in, p.stall_out), (ull)r.delta.levels,
              (ull)r.delta.adds, (ull)r.idct.dequant_mults, (ull)r.idct.idct_macs, (ull)r.recon.macs,
              (ull)busy(r.delta.steps, r.delta.stall_in, r.delta.stall_out),
              (ull)busy(r.idct.steps, r.idct.stall_in, r.idct.stall_out),
              (ull)busy(r.recon.steps, r.recon.stall_in, r.recon.stall_out), r.fifo_parse.peak, r.fifo_levels.peak,
              r.fifo_samples.peak, r.fifo_out.peak);
}

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
