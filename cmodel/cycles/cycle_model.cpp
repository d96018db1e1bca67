// The estimator's entry point (cycles/cycle_model.h). Its parts, one job each (docs/cycles.md, "The
// model"): the links, FIFOs and step counters (link.h); the processes after the parser
// (processes.h) and the pipeline that runs them over the link words (pipeline.h); the parser's steps
// from the golden decoder's parse (parser_steps.h) by the RTL parser's rules (parser_rules.h); the
// estimate on several threads (parallel_estimate.h, word_queue.h); what a decoder of the stream needs
// and the worst case per frame (needs.h).
#include "cycles/cycle_model.h"

#include "common/byte_source.h"
#include "common/stream_format.h"
#include "cycles/needs.h"
#include "cycles/parallel_estimate.h"
#include "cycles/parser_steps.h"
#include "dec/decoder.h"

namespace famc::cycles {

const char* process_name(Process p) {
  switch (p) {
    case Process::parser: return "parser";
    case Process::delta: return "delta";
    case Process::dequant_idct: return "dequant_idct";
    case Process::recon: return "recon";
  }
  return "?";
}

Estimate estimate(const uint8_t* data, size_t size, const ArchConfig& arch, unsigned threads, int level) {
  Estimate e;
  e.arch = arch;
  e.level = level;
  StreamHeader h;
  {
    MemoryByteSource peek(data, size);
    const Status st = read_stream_header(peek, h);
    if (!st.ok()) {
      e.status = st;
      return e;
    }
  }
  if (h.entropy_coder != EntropyCoder::coder2 && h.entropy_coder != EntropyCoder::coder3) {
    e.status = Status::of(ErrorId::hw_entropy_coder);
    return e;
  }
  e.vertices = h.num_vertices;
  e.frames = h.num_p_frames;
  e.segments = h.num_segments();
  detail::Scheduler scheduler(arch, e);
  MemoryByteSource src(data, size);
  if (threads == 1) {
    e.status = decode_stream(src, scheduler, &scheduler);
  } else {
    e.status = detail::decode_in_parallel(src, arch, scheduler, threads);
  }
  if (!e.status.ok()) {  // no estimate: nothing of what the decode reached before it stopped
    Estimate failed;
    failed.status = e.status;
    failed.arch = arch;
    failed.level = level;
    return failed;
  }
  scheduler.finish();
  detail::fill_needs(e, h.num_triangles, scheduler.max_frames(), scheduler.max_log2_length(), e.needs);
  e.worst_case_frame_cycles = worst_case_frame_cycles(arch, level);
  return e;
}

}  // namespace famc::cycles
