// The cycle-cost estimator of the famc hardware decoder (famc cycles; docs/cycles.md): the cycles the
// RTL decoder (rtl_sim/famc_dec_top) takes for a stream in a configuration (cycles/arch_config.h), with
// no input gaps and no output back-pressure, exactly.
//
// How: the golden decoder (dec/decoder.h) parses the stream and reports every bin and syntax element;
// from them the estimator derives the parser's steps (which bins share a cycle, the steps without a
// bin, the step at which each link word leaves the parser), then runs the four processes of the
// decoder as a max-plus system over their link words: a step of a process happens one cycle after
// its previous one, not before the word it reads was written (plus one cycle), and not while the word
// it produced waits for a slot of a full FIFO (a word j is written at max(its step, the cycle the
// consumer read word j - depth)). This is the RTL's timing rule by rule (docs/cycles.md, "The
// model"); tests/cycles checks the result against the RTL cycle for cycle.
//
// It works on any coder2 / coder3 stream, also beyond the hardware profile (no on-chip storage is
// modelled; Estimate::needs says what a decoder of the stream would have to hold). nary and coder1
// streams have no hardware decoder: status unsupported_coder.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/profile.h"
#include "common/status.h"
#include "cycles/arch_config.h"
#include "spec/famc_spec.h"

namespace famc::cycles {

enum class Process : uint8_t { parser = 0, delta = 1, dequant_idct = 2, recon = 3 };
constexpr int kProcesses = 4;
const char* process_name(Process p);

struct ProcessCycles {
  uint64_t steps = 0;  // cycles in which it did a step
  // cycles it did no step: waiting for a link word (input), or holding a word the next FIFO has no
  // slot for (output); busy = steps + cycles in which a held word was written (as the RTL counts it)
  uint64_t busy = 0, stall_in = 0, stall_out = 0;
};

struct FifoStats {
  int depth = 0;
  uint64_t words = 0;
  uint64_t peak = 0;  // the most words it held after a clock edge
};

// A phase of the stream: the header, the I mesh, the skinning section, each segment, the end.
struct Phase {
  std::string name;            // "header", "imesh", "skinning", "segment 3", "end"
  uint32_t segment = 0;        // segments: the index; its frames first_frame .. first_frame + frames - 1
  uint32_t first_frame = 0, frames = 0;
  uint64_t bins_regular = 0, bins_bypass = 0, bins_terminate = 0;
  uint64_t parser_steps = 0;
  uint64_t end = 0;            // the clock edge of the decoder's last step on the phase
  uint64_t cycles = 0;         // end - the previous phase's end
  uint64_t busy[kProcesses] = {0, 0, 0, 0};  // each process's busy cycles on the phase's words
  // each process's stalls (ProcessCycles) while the phase's word is the last it took (the parser: while
  // it parses the phase's section)
  uint64_t stall_in[kProcesses] = {0, 0, 0, 0}, stall_out[kProcesses] = {0, 0, 0, 0};
  Process bottleneck = Process::parser;       // the process with the most busy cycles in the phase
};

// What a decoder of the stream has to hold (the RTL's memories, sized for this stream).
struct Needs {
  uint32_t vertices = 0, triangles = 0, clusters = 0, max_neighbours = 0;
  uint64_t weights = 0;        // W: neighbour weights in the stream
  uint32_t max_dct_length = 0, max_segment_frames = 0;
  uint64_t memory_bits = 0;    // the sum of the memories below
  struct Memory {
    const char* name;
    uint64_t bits;
  };
  std::vector<Memory> memories;
  std::vector<std::string> above_profile;  // the limits of the estimate's hardware level it exceeds
  int level = 0;  // the lowest hardware level (spec/profile.def) whose limits the stream is within; 0: none
};

struct Estimate {
  Status status;               // ok, or why the stream cannot be estimated (it does not decode, nary):
                               // then the other fields but arch are empty
  ArchConfig arch;
  int level = 0;               // the hardware level of the decoder estimated (spec/profile.def)
  uint32_t vertices = 0, frames = 0, segments = 0;  // V, F (P frames), S
  uint64_t cycles = 0;         // the RTL's cycle count (famc_rtl_run): the edge the end word leaves at
  uint64_t bins_regular = 0, bins_bypass = 0, bins_terminate = 0;
  ProcessCycles process[kProcesses];
  // The parser's steps in each of its states (famc::ParserState, spec/parser_states.def): the RTL's
  // busy cycles by the state of the step (famc_pkg::parser_state_e); they sum to process[parser].steps.
  std::array<uint64_t, kNumParserStates> state_steps{};
  FifoStats parse, levels, samples, out;  // the links parser -> delta -> dequant_idct -> recon -> out
  std::vector<Phase> phases;
  Needs needs;
  // An upper bound of the cycles of a frame in this configuration for the hardware level's largest
  // stream (the level's most vertices, the v1 profile's most clusters each with the most
  // neighbours, the longest DCT, every level at the profile's largest codes; spec/profile.def): the
  // sum of the processes' worst-case busy cycles per frame (docs/cycles.md, "Worst case").
  uint64_t worst_case_frame_cycles = 0;
};

// Estimates the cycles of `data` in configuration `arch` (check(arch) must be empty) for a decoder of
// hardware level `level` (1 .. profile::kNumLevels; the limits it checks, the worst case; the cycles
// do not depend on it: every level's decoder has the same processes and memories' timing). threads 1: on
// the calling thread. Else (0: every core) the calling thread parses the I mesh and then runs the
// model on the words of the rest in stream order, while a decoder thread parses the skinning section
// and the segments (on `threads` - 1 workers; 1: on the decoder thread; codec/parallel_decode.h);
// the estimate is the same for any count.
Estimate estimate(const uint8_t* data, size_t size, const ArchConfig& arch, unsigned threads = 0,
                  int level = profile::decoder_level::rtl);

// The worst case per frame (Estimate::worst_case_frame_cycles) for a configuration and a hardware level.
uint64_t worst_case_frame_cycles(const ArchConfig& arch, int level = profile::decoder_level::rtl);

}  // namespace famc::cycles
