#include "famc_hls_decoder.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

const char* depths_name(Depths d) {
  switch (d) {
    case Depths::standard: return "standard";
    case Depths::minimal: return "minimal";
    case Depths::deep: return "deep";
  }
  return "?";
}

namespace {
StatusOut testbench_status(famc::ErrorId e) {  // the testbench's own verdicts: deadlock, cycle budget
  StatusOut s;
  s.code = to_word(famc::error_status(e));
  s.error = to_word(e);
  s.process = to_word(famc::ProcessId::testbench);
  return s;
}

template <class S>
FifoReport report(const S& s) {
  FifoReport r;
  r.depth = S::depth;
  r.peak = s.peak();
  r.words = s.writes();
  return r;
}
}  // namespace

template <class F>
DecodeReport Decoder::run(F& f, const uint8_t* data, size_t size, OutputSink& sink, uint64_t max_cycles) {
  f.reset();
  parser_.reset();
  delta_.reset();
  dequant_idct_.reset();
  recon_.reset();
  parser_.stats = {};
  delta_.stats = {};
  dequant_idct_.stats = {};
  recon_.stats = {};
  DecodeReport rep;
  size_t src = 0;
  bool eos_sent = false;
  bool done = false;
  uint64_t cycle = 0;
  while (!done) {
    if (max_cycles != 0 && cycle >= max_cycles) {
      rep.watchdog = true;
      rep.status = testbench_status(famc::ErrorId::tb_watchdog);
      break;
    }
    ++cycle;
    bool progress = false;
    // sink (the consumer of the output stream)
    if (!f.out.empty()) {
      const OutToken t = f.out.read();
      sink.on_token(t);
      progress = true;
      if (kind_of(t) == famc::OutKind::end) {
        rep.status.code = get(t, out::end::status);
        rep.status.error = get(t, out::end::error);
        rep.status.process = get(t, out::end::process);
        done = true;
      }
    }
    // the processes, consumers first: a word written in a cycle is read in the next one
    progress |= recon_.step(f.samples, f.out);
    progress |= dequant_idct_.step(f.levels, f.samples);
    progress |= delta_.step(f.parse, f.levels);
    progress |= parser_.step(f.in, f.parse);
    // source (the producer of the byte stream)
    if (!eos_sent && !f.in.full()) {
      InByte b;
      if (src < size) {
        b.data = data[src++];
        b.eos = false;
      } else {
        b.data = 0;
        b.eos = true;
        eos_sent = true;
      }
      f.in.write(b);
      progress = true;
    }
    if (!progress && !done) {
      rep.deadlock = true;
      rep.status = testbench_status(famc::ErrorId::tb_deadlock);
      break;
    }
  }
  rep.cycles = cycle;
  rep.fifo_in = report(f.in);
  rep.fifo_parse = report(f.parse);
  rep.fifo_levels = report(f.levels);
  rep.fifo_samples = report(f.samples);
  rep.fifo_out = report(f.out);
  rep.parser = parser_.stats;
  rep.delta = delta_.stats;
  rep.dequant_idct = dequant_idct_.stats;
  rep.recon = recon_.stats;
  return rep;
}

DecodeReport Decoder::decode(const uint8_t* data, size_t size, OutputSink& sink, Depths depths,
                             uint64_t max_cycles) {
  switch (depths) {
    case Depths::minimal: return run(minimal_, data, size, sink, max_cycles);
    case Depths::deep: return run(deep_, data, size, sink, max_cycles);
    default: return run(standard_, data, size, sink, max_cycles);
  }
}

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
