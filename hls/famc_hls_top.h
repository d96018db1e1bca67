// The famc HLS decoder as an HLS tool takes it: four dataflow processes connected by bounded FIFO
// streams,
//
//   in (bytes) -> parser_process -> delta_process -> dequant_idct_process -> recon_process -> out (+ status)
//                 CABAC engine,     inverse delta    dequantisation          weighted affine
//                 syntax parser     prediction       + inverse DCT           prediction, reconstruction
//
// Each process is one pipelined loop (II = 1) around its step() (Parser, Delta, DequantIdct, Recon:
// famc_hls_parser.h, famc_hls_delta.h, famc_hls_dequant_idct.h, famc_hls_recon.h); its state is a
// static object (on-chip registers and memories). A stall is an iteration that does nothing. The chain
// has no reconvergent path, so it cannot deadlock for any FIFO depth >= 1.
//
// famc_hls_decode_top() decodes one stream (the processes return after the stream's end word) and is
// the synthesis top. In C simulation the DATAFLOW region runs its processes one after the other (as
// Vitis C simulation does), which needs FIFOs deep enough for a whole stream; the plain C++ model
// (famc_hls_decoder.h) and the SystemC model instead run the same step() functions concurrently,
// cycle by cycle, with the real depths.
#pragma once

#include "famc_hls_delta.h"
#include "famc_hls_dequant_idct.h"
#include "famc_hls_limits.h"
#include "famc_hls_parser.h"
#include "famc_hls_recon.h"
#include "famc_hls_stream.h"
#include "famc_hls_tokens.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

// Runs one process to the end of its stream. In C simulation (sequential order) a stalled iteration
// can never be resolved (the upstream process has already returned), so the loop stops there.
template <class Process, class In, class Out>
void run_process(Process& proc, In& in, Out& out) {
  proc.reset();
process_loop:
  while (!proc.finished()) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 100000000
    const bool progress = proc.step(in, out);
#ifndef __SYNTHESIS__
    if (!progress) break;
#else
    (void)progress;
#endif
  }
}

template <class In, class Out>
void parser_process(In& in, Out& out) {
  static Parser p;
  run_process(p, in, out);
}
template <class In, class Out>
void delta_process(In& in, Out& out) {
  static Delta d;
  run_process(d, in, out);
}
template <class In, class Out>
void dequant_idct_process(In& in, Out& out) {
  static DequantIdct q;
  run_process(q, in, out);
}
template <class In, class Out>
void recon_process(In& in, Out& out, StatusOut& status) {
  static Recon r;
  run_process(r, in, out);
  status = r.status;
}

// The synthesis top: one stream in, decoded words and the status out. For an HLS tool instantiate it
// once with the tool's stream type, e.g.
//   void famc_hls_top(hls::stream<InByte>& in, hls::stream<OutToken>& out, StatusOut& status) {
//     famc_hls_decode_top(in, out, status);
//   }
// (hls::stream has the empty / full / read / write interface the processes use).
template <int DepthParse = kDepthParse, int DepthLevels = kDepthLevels, int DepthSamples = kDepthSamples,
          class In, class Out>
void famc_hls_decode_top(In& in, Out& out, StatusOut& status) {
#pragma HLS INTERFACE axis port = in
#pragma HLS INTERFACE axis port = out
#pragma HLS DATAFLOW
  static Stream<Token, DepthParse> parse_to_delta;
  static Stream<Token, DepthLevels> delta_to_dequant_idct;
  static Stream<Token, DepthSamples> dequant_idct_to_recon;
#pragma HLS STREAM variable = parse_to_delta depth = DepthParse
#pragma HLS STREAM variable = delta_to_dequant_idct depth = DepthLevels
#pragma HLS STREAM variable = dequant_idct_to_recon depth = DepthSamples
  parser_process(in, parse_to_delta);
  delta_process(parse_to_delta, delta_to_dequant_idct);
  dequant_idct_process(delta_to_dequant_idct, dequant_idct_to_recon);
  recon_process(dequant_idct_to_recon, out, status);
}

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
