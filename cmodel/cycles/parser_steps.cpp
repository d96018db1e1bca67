#include "cycles/parser_steps.h"

#include <algorithm>

#include "cycles/parser_rules.h"

namespace famc::cycles::detail {

void Scheduler::start_recording(const StreamHeader& header, uint32_t num_clusters, WordQueue& out) {
  header_ = header;
  num_clusters_ = num_clusters;
  queue_ = &out;
}

void Scheduler::begin_part(SectionKind section, uint32_t segment) {
  section_phase(section, segment);
  part_base_ = steps_;
}

void Scheduler::part_words(std::vector<RecordedWord>& words) {
  pipeline_->run_block(words, part_base_, static_cast<uint16_t>(est_.phases.size() - 1));
  unrun_ = 0;
}

void Scheduler::end_part(const Scheduler& recorder, const Estimate& recorded) {
  const Phase& part = recorded.phases.back();
  Phase& ph = est_.phases.back();
  ph.bins_regular = part.bins_regular;
  ph.bins_bypass = part.bins_bypass;
  ph.bins_terminate = part.bins_terminate;
  steps_ = part_base_ + recorder.steps_;
  for (size_t i = 0; i < est_.state_steps.size(); ++i) est_.state_steps[i] += recorded.state_steps[i];
  max_log2_length_ = std::max(max_log2_length_, recorder.max_log2_length_);
  if (recorder.section_ == SectionKind::skinning) est_.needs.weights = recorded.needs.weights;
  flush_words();
}

void Scheduler::on_header(const StreamHeader& h) {
  header_ = h;
  new_phase("header", 0, 0, 0);
  pipeline_ = std::make_unique<Pipeline>(arch_, pairs_, phase_busy_, phase_end_, phase_stall_in_, phase_stall_out_);
  take(ParserState::HDR_BYTE, kHdrByteSteps);
  emit(kStreamHdr);
}

void Scheduler::on_skinning(const SkinningOutput& s) {
  // the cluster pairs of each vertex's prediction: its own cluster, and its neighbours' when eta
  pairs_.assign(header_.num_vertices, 1);
  for (uint32_t v = 0; v < header_.num_vertices; ++v)
    if (s.num_clusters > 1 && s.eta[v]) pairs_[v] = static_cast<uint8_t>(1 + s.neighbours[s.cluster_of_vertex[v]].size());
  clusters_ = s.num_clusters;
  for (const auto& n : s.neighbours)
    max_neighbours_ = std::max<uint32_t>(max_neighbours_, static_cast<uint32_t>(n.size()));
}

void Scheduler::on_section(const SectionEvent& e) {
  if (e.section == SectionKind::header) return;  // its bytes: on_header
  section_ = e.section;
  section_phase(e.section, e.segment);
  rows_ = 0;
  level_codings_ = 0;
  take(ParserState::SEC_BYTE_COUNT, kSecByteCountSteps);
  take(ParserState::SEC_ENGINE_INIT, kSecEngineInitSteps);
  take(ParserState::SEC_CTX_INIT, sec_ctx_init_steps(e.section));
  eta_bins_ = 0;
  weights_ = 0;
}

void Scheduler::on_syntax(const SyntaxEvent& e) {
  if (e.section == SectionKind::header) return;
  const SyntaxId id = e.id;
  if (id == SyntaxId::end_of_section && section_ == SectionKind::skinning) {
    // before the terminating bin: the rest of SK_ETA, then SK_WEIGHT_CHECK's words
    const uint32_t V = header_.num_vertices;
    take(ParserState::SK_ETA, sk_eta_steps_without_bin(V, num_clusters_, eta_bins_));
    for (uint64_t i = 0; i < weights_ + V; ++i) {
      take(ParserState::SK_WEIGHT_CHECK, kSkWeightCheckStepsPerWord);
      emit(i < weights_ ? kWeight : kVtxSkin);
    }
    est_.needs.weights = weights_;
  }
  const bool level_with_sign = level_with_sign_element(arch_.bypass_per_cycle);
  if (id == SyntaxId::abs_level_minus1 && level_with_sign) return;  // its bins: with its sign's
  section_bins_ += log_.bins.size();
  if (id == SyntaxId::coeff_sign_flag && level_with_sign)
    element_steps(ParserState::ROW_ABS_LEVEL_MINUS1);  // the level's element, its sign the last bin
  else if (kBinarizer.element[static_cast<int>(id)])
    element_steps(parser_state_of(id));
  else
    take(parser_state_of(id), log_.bins.size());  // a single-bin state: one bin per step
  log_.bins.clear();
  bypass_taken_ = log_.bypass;
  switch (id) {
    case SyntaxId::vertex_order_present:  // IM_VERTEX_ORDER_PRESENT
      emit(kOrder);
      if (e.value) take(ParserState::IM_SEEN_CLEAR, im_seen_clear_steps(header_.num_vertices));
      break;
    case SyntaxId::coded_to_original: emit(kPerm); break;
    case SyntaxId::position_delta:
      if (e.idx[1] == 2) emit(kX0);
      break;
    case SyntaxId::corner2_delta: emit(kTri); break;
    case SyntaxId::num_clusters_minus1: {
      Word w;
      w.value = static_cast<uint32_t>(e.value + 1);
      emit(kSkinK, w);
      num_clusters_ = static_cast<uint32_t>(e.value + 1);
      break;
    }
    case SyntaxId::partition_run_minus1:
      take(ParserState::SK_PARTITION_FILL, sk_partition_fill_steps(static_cast<uint64_t>(e.value)));
      break;
    case SyntaxId::cluster_centre:  // SK_CLUSTER_CENTRE: the centre word with its z
      if (e.idx[1] == 2) {
        emit(kCentre);
        if (num_clusters_ == 1) {
          take(ParserState::SK_SINGLE_CLUSTER, kSkSingleClusterSteps);
          emit(kNbCount);
        }
      }
      break;
    case SyntaxId::num_neighbours: emit(kNbCount); break;
    case SyntaxId::neighbour: emit(kNb); break;
    case SyntaxId::eta: ++eta_bins_; break;
    case SyntaxId::neighbour_weight: ++weights_; break;
    case SyntaxId::level_two_prefix_ctx:  // SEG_LEVEL_TWO_PREFIX_CTX
      if (++level_codings_ == kSegLevelCodings) {
        take(ParserState::SEG_HEADER_OUT, kSegHeaderOutSteps);
        Word w;
        w.flag = static_cast<uint8_t>(log2_length_);
        w.value = frames_;
        emit(kSegHdr, w);
      }
      break;
    case SyntaxId::n_frames_minus1: frames_ = static_cast<uint32_t>(e.value + 1); break;
    case SyntaxId::log2_dct_length: log2_length_ = static_cast<uint32_t>(e.value); break;
    // The row word leaves with the row's side information complete (famc_dct_row: ROW_CODED_BLOCK_FLAG
    // for an empty row or N = 1, else begin_levels after the significance map).
    case SyntaxId::coded_block_flag:  // ROW_CODED_BLOCK_FLAG
      sig_ones_ = 0;
      if (e.value == 0) row_word(0);
      else if (log2_length_ == 0) row_word(1);  // N = 1: coefficient 0, no map
      break;
    case SyntaxId::significant_coeff_flag:  // ROW_SIGNIFICANT_COEFF_FLAG
      if (e.value) ++sig_ones_;
      else if (e.idx[2] + 2 == (1 << log2_length_)) row_word(sig_ones_ + 1);  // sig_advance: N - 1 inferred
      break;
    case SyntaxId::last_significant_coeff_flag:  // ROW_LAST_SIGNIFICANT_COEFF_FLAG
      if (e.value) row_word(sig_ones_);
      else if (e.idx[2] + 2 == (1 << log2_length_)) row_word(sig_ones_ + 1);
      break;
    case SyntaxId::coeff_sign_flag: emit(kCoef, row_); break;  // emit_level
    case SyntaxId::end_of_section:  // SEC_END_OF_SECTION, then the section's end
      take(ParserState::SEC_ALIGNMENT_ZERO_BITS, kSecAlignmentZeroBitsSteps);
      take(ParserState::SEC_BYTE_COUNT_CHECK, kSecByteCountCheckSteps);
      count_bins();
      flush_words();
      break;
    default: break;
  }
}

void Scheduler::finish() {
  new_phase("end", 0, 0, 0);
  take(ParserState::STREAM_TRAILING_BYTES, kStreamTrailingBytesSteps);
  take(ParserState::STREAM_END, kStreamEndSteps);
  emit(kEnd);
  take(ParserState::STREAM_DRAIN, kStreamDrainSteps);
  est_.phases.back().parser_steps = steps_ - phase_first_step_;
  pipeline_->set_parser_steps(steps_);
  flush_words();
  pipeline_->finish(est_, static_cast<uint16_t>(est_.phases.size() - 1));
  est_.cycles = pipeline_->cycles();
  for (size_t i = 0; i < est_.phases.size(); ++i) {
    Phase& ph = est_.phases[i];
    for (int p = 0; p < kProcesses; ++p) {
      ph.busy[p] = phase_busy_[p][i];
      ph.stall_in[p] = phase_stall_in_[p][i];
      ph.stall_out[p] = phase_stall_out_[p][i];
    }
    ph.busy[0] = ph.parser_steps;  // the parser's steps by the section they parse
    ph.end = phase_end_[kProcesses - 1][i];
    ph.cycles = ph.end - (i == 0 ? 0 : est_.phases[i - 1].end);
    int best = 0;
    for (int p = 1; p < kProcesses; ++p)
      if (ph.busy[p] > ph.busy[best]) best = p;
    ph.bottleneck = static_cast<Process>(best);
    est_.bins_regular += ph.bins_regular;
    est_.bins_bypass += ph.bins_bypass;
    est_.bins_terminate += ph.bins_terminate;
  }
  est_.needs.clusters = clusters_;
  est_.needs.max_neighbours = max_neighbours_;
}

// The section's bins by kind, into its phase (at its end).
inline void Scheduler::count_bins() {
  Phase& ph = est_.phases.back();
  ph.bins_regular += section_bins_ - log_.bypass - log_.terminate;
  ph.bins_bypass += log_.bypass;
  ph.bins_terminate += log_.terminate;
  section_bins_ = log_.bypass = log_.terminate = bypass_taken_ = 0;
}

// The steps of the logged element's bins (the log counts the bypass bins of every element so far).
inline void Scheduler::element_steps(ParserState state) {
  take(state, binarizer_element_steps(log_.bins.data(), log_.bins.size(), log_.bypass - bypass_taken_,
                                      arch_.bypass_per_cycle));
}

void Scheduler::section_phase(SectionKind section, uint32_t segment) {
  if (section == SectionKind::imesh) new_phase("imesh", 0, 0, 0);
  if (section == SectionKind::skinning) new_phase("skinning", 0, 0, 0);
  if (section == SectionKind::segment) segment_phase(segment);
}

// Segment s's phase: its frames from the stream header.
void Scheduler::segment_phase(uint32_t s) {
  const uint32_t first = 1 + s * header_.segment_frames;
  new_phase("segment " + std::to_string(s), s, first,
            std::min<uint32_t>(header_.segment_frames, header_.num_p_frames - first + 1));
}

void Scheduler::new_phase(const std::string& name, uint32_t segment, uint32_t first_frame, uint32_t frames) {
  if (!est_.phases.empty()) est_.phases.back().parser_steps = steps_ - phase_first_step_;
  Phase ph;
  ph.name = name;
  ph.segment = segment;
  ph.first_frame = first_frame;
  ph.frames = frames;
  est_.phases.push_back(ph);
  phase_first_step_ = steps_;
  for (auto& b : phase_busy_) b.push_back(0);
  for (auto& e : phase_end_) e.push_back(0);
  for (auto& s : phase_stall_in_) s.push_back(0);
  for (auto& s : phase_stall_out_) s.push_back(0);
  if (frames > max_frames_) max_frames_ = frames;
}

// A DCT row's side information is complete: its row word, with the number of its coefficients.
inline void Scheduler::row_word(uint32_t coefficients) {
  const uint32_t motion_rows = kMotionRowsPerCluster * num_clusters_;
  row_ = Word{};
  row_.value = coefficients;
  if (rows_ < motion_rows) {
    row_.flag = 0;
  } else {
    row_.flag = static_cast<uint8_t>(1 + (rows_ - motion_rows) % kResidualArrays);
    row_.vertex = (rows_ - motion_rows) / kResidualArrays;
  }
  ++rows_;
  if (log2_length_ > max_log2_length_) max_log2_length_ = log2_length_;
  emit(kRow, row_);
}

// The word leaves the parser at its current step (the last one counted). The pipeline runs every
// few thousand words, so that the words in flight stay few. A recorder (no pipeline) keeps the word
// instead.
inline void Scheduler::emit(uint8_t kind, Word w) {
  w.kind = kind;
  w.phase = static_cast<uint16_t>(est_.phases.size() - 1);
  if (!pipeline_) {
    queue_->add({w, steps_ - 1});
    return;
  }
  pipeline_->emit(w, steps_ - 1);
  if (++unrun_ == 4096) flush_words();
}

inline void Scheduler::flush_words() {
  unrun_ = 0;
  if (pipeline_) pipeline_->run();
}

}  // namespace famc::cycles::detail
