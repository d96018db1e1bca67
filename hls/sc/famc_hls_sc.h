// The SystemC model of the famc HLS decoder: the same four processes (the same step() code as the plain
// C++ model and the synthesis top) as SC_MODULEs with one SC_CTHREAD each on the rising clock edge,
// connected by sc_fifo channels of the depths in famc_hls_limits.h.
//
//   FamcHlsDecoder: sc_fifo_in<InByte> in -> [parser] -> [delta] -> [dequant_idct] -> [recon]
//                   -> sc_fifo_out<OutToken> out, plus status (code | error << 3 | process << 10) and
//                   status_valid (one cycle per stream).
//
// Each process reads a FIFO only when it is not empty and writes only when it is not full (the step()
// functions never block), so the clocked threads never wait on a FIFO event. After a stream's end word
// every process restarts for the next stream.
#pragma once

#include <systemc>
#include <vector>

#include "famc_hls_top.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

// FIFO views with the interface the step() functions use.
template <class T>
struct ScFifoIn {
  sc_core::sc_fifo_in<T>& port;
  bool empty() const { return port.num_available() == 0; }
  T read() { return port.read(); }
};
template <class T>
struct ScFifoOut {
  sc_core::sc_fifo_out<T>& port;
  bool full() const { return port.num_free() == 0; }
  void write(const T& v) { port.write(v); }
};

template <class Proc, class TIn, class TOut>
class ProcessModule : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk;
  sc_core::sc_fifo_in<TIn> in;
  sc_core::sc_fifo_out<TOut> out;

  SC_HAS_PROCESS(ProcessModule);
  explicit ProcessModule(sc_core::sc_module_name nm) : sc_core::sc_module(nm) { SC_CTHREAD(thread, clk.pos()); }

  Proc proc;
  uint64_t busy_cycles = 0, streams = 0;
  // Testbench hook: probe i is attached to the process while it decodes stream i (nullptr: none).
  std::vector<Probe*>* probes = nullptr;

 protected:
  virtual void stream_done() {}
  void attach_probe() { proc.probe = probes && streams < probes->size() ? (*probes)[streams] : nullptr; }
  void thread() {
    proc.reset();
    attach_probe();
    ScFifoIn<TIn> i{in};
    ScFifoOut<TOut> o{out};
    for (;;) {
      if (proc.step(i, o)) ++busy_cycles;
      if (proc.finished()) {
        stream_done();
        ++streams;
        proc.reset();
        attach_probe();
      }
      wait();
    }
  }
};

class ReconModule : public ProcessModule<Recon, Token, OutToken> {
 public:
  sc_core::sc_out<sc_dt::sc_uint<16>> status;
  sc_core::sc_out<bool> status_valid;
  explicit ReconModule(sc_core::sc_module_name nm) : ProcessModule(nm) { SC_THREAD(valid_pulse); }
  SC_HAS_PROCESS(ReconModule);

 private:
  void stream_done() override {
    status.write(static_cast<unsigned>(proc.status.code) | static_cast<unsigned>(proc.status.error) << kStatusCodeBits |
                 static_cast<unsigned>(proc.status.process) << (kStatusCodeBits + kErrorIdBits));
    pulse.notify(sc_core::SC_ZERO_TIME);
  }
  void valid_pulse() {
    status_valid.write(false);
    for (;;) {
      sc_core::wait(pulse);
      status_valid.write(true);
      sc_core::wait(clk.posedge_event());
      status_valid.write(false);
    }
  }
  sc_core::sc_event pulse;
};

class FamcHlsDecoder : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk;
  sc_core::sc_fifo_in<InByte> in;
  sc_core::sc_fifo_out<OutToken> out;
  sc_core::sc_out<sc_dt::sc_uint<16>> status;
  sc_core::sc_out<bool> status_valid;

  ProcessModule<Parser, InByte, Token> parser;
  ProcessModule<Delta, Token, Token> delta;
  ProcessModule<DequantIdct, Token, Token> dequant_idct;
  ReconModule recon;
  sc_core::sc_fifo<Token> parse_to_delta, delta_to_dequant_idct, dequant_idct_to_recon;

  // depth_scale = 0: every internal FIFO of depth 1; otherwise the depths of famc_hls_limits.h.
  FamcHlsDecoder(sc_core::sc_module_name nm, bool minimal_depths)
      : sc_core::sc_module(nm),
        parser("parser"),
        delta("delta"),
        dequant_idct("dequant_idct"),
        recon("recon"),
        parse_to_delta("parse_to_delta", minimal_depths ? 1 : kDepthParse),
        delta_to_dequant_idct("delta_to_dequant_idct", minimal_depths ? 1 : kDepthLevels),
        dequant_idct_to_recon("dequant_idct_to_recon", minimal_depths ? 1 : kDepthSamples) {
    parser.clk(clk);
    delta.clk(clk);
    dequant_idct.clk(clk);
    recon.clk(clk);
    parser.in(in);
    parser.out(parse_to_delta);
    delta.in(parse_to_delta);
    delta.out(delta_to_dequant_idct);
    dequant_idct.in(delta_to_dequant_idct);
    dequant_idct.out(dequant_idct_to_recon);
    recon.in(dequant_idct_to_recon);
    recon.out(out);
    recon.status(status);
    recon.status_valid(status_valid);
  }
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
