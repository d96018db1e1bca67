// The reports of the cycle-level decoders (the HLS model's famc_hls_run, the RTL's famc_rtl_run): one
// report per stream, or one markdown row per stream of operation counts, cycles, busy counts and FIFO
// peaks (docs/hls_counts.md), printed the same way so that the two can be compared line by line.
#pragma once

#include <string>

#include "famc_hls_decoder.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

// vectors/<name>/stream.famc -> <name>; dir/<name>.famc -> <name>
std::string short_name(const std::string& path);
// Iterations that did work.
uint64_t busy(uint64_t steps, uint64_t stall_in, uint64_t stall_out);
// `what` names the decoder and its configuration ("types sc_dt, FIFO depths standard").
void print_report(const std::string& in, const DecodeReport& r, const std::string& what);
void print_table_header();
void print_table_row(const std::string& name, uint32_t V, uint32_t F, const DecodeReport& r);

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
