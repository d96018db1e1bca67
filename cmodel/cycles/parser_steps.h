// The estimator's parser half (docs/cycles.md, "The model"): a parse observer of the golden decoder
// (dec/decoder.h) that rebuilds the RTL parser's steps from the bins and syntax elements, rule by rule
// (cycles/parser_rules.h), emits each link word at the step that produces it into the pipeline
// (cycles/pipeline.h), and keeps the phases and what a decoder of the stream needs. A section decoded
// beside the pipeline is watched by a recorder of its own (cycles/parallel_estimate.h).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/stream_format.h"
#include "cycles/arch_config.h"
#include "cycles/cycle_model.h"
#include "cycles/link.h"
#include "cycles/pipeline.h"
#include "cycles/word_queue.h"
#include "dec/decoder.h"

namespace famc::cycles::detail {

class Scheduler final : public DecoderObserver, public DecoderSink {
 public:
  Scheduler(const ArchConfig& arch, Estimate& est) : arch_(arch), est_(est) {}

  // A section decoded beside the pipeline (the skinning section, a segment: see
  // cycles/parallel_estimate.h) is watched by a scheduler of its own, a recorder (no pipeline): it
  // counts the section's parser steps from 0 and hands the words it emits, in blocks, to `out`, from
  // which the pipeline thread feeds them to this scheduler's pipeline (begin_part, part_words,
  // end_part) while the section decodes on. What a section's steps depend on beyond the section
  // itself is the stream header and K (segments: the skinning section's).
  void start_recording(const StreamHeader& header, uint32_t num_clusters, WordQueue& out);
  // The section's phase (as on_section makes it) and the first of its parser steps.
  void begin_part(SectionKind section, uint32_t segment);
  // Words of the section, with their steps counted from its first (run; `words` comes back empty).
  void part_words(std::vector<RecordedWord>& words);
  // The section's recorder is done: its steps, bins, DCT lengths and weights.
  void end_part(const Scheduler& recorder, const Estimate& recorded);

  void on_header(const StreamHeader& h) override;
  void on_skinning(const SkinningOutput& s) override;
  void on_section(const SectionEvent& e) override;
  // The golden decoder's parse trace: the bins in a log, each element's emptied by on_syntax. The
  // engine reads a byte exactly when a bin needs a bit of a byte no bin before it used (BinLog).
  BinLog* bin_log() override { return &log_; }
  void on_syntax(const SyntaxEvent& e) override;

  // After the last section: the stream's end, then the pipeline's last words and every figure of the
  // estimate but its needs.
  void finish();

  uint32_t max_frames() const { return max_frames_; }
  uint32_t max_log2_length() const { return max_log2_length_; }

 private:
  // n steps of the parser in `state` (every step is counted here: steps_ and the state's count).
  void take(ParserState state, uint64_t n) {
    steps_ += n;
    est_.state_steps[static_cast<size_t>(state)] += n;
  }
  void count_bins();
  void element_steps(ParserState state);
  void section_phase(SectionKind section, uint32_t segment);
  void segment_phase(uint32_t s);
  void new_phase(const std::string& name, uint32_t segment, uint32_t first_frame, uint32_t frames);
  void row_word(uint32_t coefficients);
  void emit(uint8_t kind, Word w = {});
  void flush_words();

  const ArchConfig& arch_;
  Estimate& est_;
  StreamHeader header_;
  std::unique_ptr<Pipeline> pipeline_;  // none in a recorder
  WordQueue* queue_ = nullptr;           // a recorder's words go there
  uint64_t part_base_ = 0;               // the first parser step of the section being appended
  std::vector<uint8_t> pairs_;
  std::vector<uint64_t> phase_busy_[kProcesses], phase_end_[kProcesses], phase_stall_in_[kProcesses],
      phase_stall_out_[kProcesses];
  BinLog log_;
  uint32_t unrun_ = 0;
  SectionKind section_ = SectionKind::header;
  uint64_t steps_ = 0, phase_first_step_ = 0, eta_bins_ = 0, weights_ = 0;
  uint64_t section_bins_ = 0;  // the bins of the section so far (by kind: count_bins)
  uint64_t bypass_taken_ = 0;  // the log's bypass bins of the elements before
  uint32_t num_clusters_ = 1, clusters_ = 1, max_neighbours_ = 0, rows_ = 0, level_codings_ = 0;
  uint32_t frames_ = 0, log2_length_ = 0, sig_ones_ = 0, max_frames_ = 0, max_log2_length_ = 0;
  Word row_;
};

}  // namespace famc::cycles::detail
