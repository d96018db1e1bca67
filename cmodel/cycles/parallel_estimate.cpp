#include "cycles/parallel_estimate.h"

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "codec/parallel_decode.h"
#include "dec/decoder.h"

namespace famc::cycles::detail {
namespace {

// A section decoded into a recorder of its own: what it records into and where its words go.
struct PartRecorder {
  SectionKind section;
  uint32_t segment;
  Estimate recorded;  // its one phase: the section
  WordQueue words;
  Scheduler scheduler;
  const SkinningOutput* skinning = nullptr;  // the skinning section's output, once decoded
  bool complete = false;
  PartRecorder(SectionKind kind, uint32_t s, const ArchConfig& arch, const StreamHeader& h, uint32_t num_clusters)
      : section(kind), segment(s), scheduler(arch, recorded) {
    scheduler.start_recording(h, num_clusters, words);
  }
};

// The estimate on several threads (cycles/parallel_estimate.h).
class ParallelEstimate final : public DecoderSink {
 public:
  ParallelEstimate(const ArchConfig& arch, Scheduler& main) : arch_(arch), main_(main) {}

  Status run(ByteSource& src, unsigned threads) {
    StreamStart start;
    SectionBytes imesh_bytes, skinning_bytes;
    const Status header = decode_stream_header(src, start.header, &main_);
    if (!header.ok()) return header;
    main_.on_header(start.header);
    if (!read_section(src, imesh_bytes)) return Status::of(ErrorId::imesh_truncated);
    Status rest;  // the skinning section's and the segments' status
    std::thread decoder([&] {
      rest = decode_rest(src, start, skinning_bytes, threads);
      if (rest.ok()) {
        end_of_parts();
      } else {
        stop();
      }
    });
    ImeshOutput imesh_out;  // the segments' parse does not read it
    const Status imesh_status = decode_imesh_section(imesh_bytes, start.header, imesh_out, &main_);
    if (imesh_status.ok()) feed_pipeline();
    decoder.join();
    return imesh_status.ok() ? rest : imesh_status;
  }

  // Segments end in stream order: the oldest segment not yet complete is this one.
  void on_segment(const SegmentOutput&) override {
    PartRecorder* part;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      part = segments_[segments_done_++];
    }
    complete(*part);
  }

 private:
  // On the decoder thread: the skinning section and the segments, each into a recorder.
  Status decode_rest(ByteSource& src, StreamStart& start, SectionBytes& skinning_bytes, unsigned threads) {
    if (!read_section(src, skinning_bytes)) return Status::of(ErrorId::skinning_truncated);
    PartRecorder* skinning = add(SectionKind::skinning, 0, start.header, 1);
    const Status st = decode_skinning_section(skinning_bytes, start.header, start.skinning, &skinning->scheduler);
    if (!st.ok()) return st;
    skinning->skinning = &start.skinning;
    complete(*skinning);
    SegmentObservers observers;
    observers.segment = [&](uint32_t s) -> DecoderObserver* {
      PartRecorder* part = add(SectionKind::segment, s, start.header, start.skinning.num_clusters);
      std::lock_guard<std::mutex> lock(mutex_);
      segments_.push_back(part);
      return &part->scheduler;
    };
    return decode_segments_parallel(src, start, *this, threads - 1, &observers);
  }

  PartRecorder* add(SectionKind kind, uint32_t segment, const StreamHeader& h, uint32_t num_clusters) {
    std::lock_guard<std::mutex> lock(mutex_);
    parts_.push_back(std::make_unique<PartRecorder>(kind, segment, arch_, h, num_clusters));
    added_.notify_all();
    return parts_.back().get();
  }
  // Called after the part's last word, on the thread that decoded it or saw its decode end.
  void complete(PartRecorder& part) {
    std::lock_guard<std::mutex> lock(mutex_);  // the pipeline thread drops a part under this lock
    part.complete = true;
    part.words.complete();
  }
  // Every part is complete: the pipeline takes them all, then ends.
  void end_of_parts() {
    std::lock_guard<std::mutex> lock(mutex_);
    decoding_ = false;
    added_.notify_all();
  }
  // Abandons the parts not complete (the decode failed): the pipeline ends.
  void stop() {
    std::lock_guard<std::mutex> lock(mutex_);
    decoding_ = false;
    for (auto& part : parts_)
      if (!part->complete) part->words.abandon();
    added_.notify_all();
  }

  void feed_pipeline() {
    std::vector<RecordedWord> block;
    feed_parts(block);
    BlockPool::instance().put(std::move(block));
  }
  void feed_parts(std::vector<RecordedWord>& block) {
    for (;;) {
      PartRecorder* part;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        added_.wait(lock, [&] { return !parts_.empty() || !decoding_; });
        if (parts_.empty()) return;
        part = parts_.front().get();
      }
      main_.begin_part(part->section, part->segment);
      bool last = false;
      while (!last) {
        if (!part->words.take(block, last)) return;  // abandoned: the decode failed
        main_.part_words(block);
      }
      main_.end_part(part->scheduler, part->recorded);
      if (part->skinning) main_.on_skinning(*part->skinning);  // before the segments' words
      std::lock_guard<std::mutex> lock(mutex_);
      parts_.pop_front();
    }
  }

  const ArchConfig& arch_;
  Scheduler& main_;
  std::mutex mutex_;
  std::condition_variable added_;
  std::deque<std::unique_ptr<PartRecorder>> parts_;  // in stream order, until the pipeline took them
  std::vector<PartRecorder*> segments_;             // the segment parts, for on_segment
  size_t segments_done_ = 0;
  bool decoding_ = true;
};

}  // namespace

Status decode_in_parallel(ByteSource& src, const ArchConfig& arch, Scheduler& main, unsigned threads) {
  ParallelEstimate parallel(arch, main);
  return parallel.run(src, threads);
}

}  // namespace famc::cycles::detail
