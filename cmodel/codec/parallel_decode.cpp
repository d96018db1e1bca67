#include "codec/parallel_decode.h"

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "codec/huge_pages.h"

namespace famc {
namespace {

// One segment in flight: its section as read, then its output and status once decoded.
struct Job {
  uint32_t index = 0;
  bool read = false;  // false: the data ended inside the section's byte count
  SectionBytes bytes;
  SegmentOutput out;
  Status status;
  DecoderObserver* observer = nullptr;  // called by the worker alone while it decodes the segment
  bool done = false;
};

// Worker threads decoding submitted jobs, each with its own SegmentDecoder on the shared stream start;
// for 1 thread, the calling thread decodes each job as it is submitted (a worker would only take
// turns with it).
class SegmentPool {
 public:
  SegmentPool(const StreamStart& start, unsigned threads) {
    if (threads <= 1) {
      here_ = std::make_unique<SegmentDecoder>(start);
      return;
    }
    for (unsigned i = 0; i < threads; ++i) workers_.emplace_back([this, &start] { run(start); });
  }
  // Jobs not started are dropped (the decode has ended); jobs being decoded are finished first.
  ~SegmentPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
      queue_.clear();
    }
    work_.notify_all();
    for (std::thread& t : workers_) t.join();
  }
  void submit(Job& job) {
    if (here_) {
      decode(*here_, job);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back(&job);
    }
    work_.notify_one();
  }
  void wait(const Job& job) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return job.done; });
  }

 private:
  void run(const StreamStart& start) {
    SegmentDecoder decoder(start);
    for (;;) {
      Job* job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        work_.wait(lock, [&] { return stop_ || !queue_.empty(); });
        if (queue_.empty()) return;
        job = queue_.front();
        queue_.pop_front();
      }
      decode(decoder, *job);
    }
  }
  void decode(SegmentDecoder& decoder, Job& job) {
    job.status = decoder.decode(job.bytes, job.index, job.out, job.observer);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job.done = true;
    }
    done_.notify_all();
  }

  std::mutex mutex_;
  std::condition_variable work_, done_;
  std::deque<Job*> queue_;
  bool stop_ = false;
  std::vector<std::thread> workers_;
  std::unique_ptr<SegmentDecoder> here_;  // 1 thread: the calling thread's decoder
};

// The stream offset decode_stream reaches after reading `section`: its byte count and its bytes.
uint64_t section_end(const SectionBytes& section) { return section.count_offset + 4 + section.data.size(); }

// Forwards the sink calls, setting `position` first to where decode_stream stands at that call: the
// source's position for the calls made as the source is read (the stream start, or every call on one
// thread), the end of its section for a segment decoded on a worker.
class PositionSink final : public DecoderSink {
 public:
  PositionSink(DecoderSink& sink, const ByteSource& src, uint64_t& position)
      : sink_(sink), src_(src), position_(position) {}
  void on_header(const StreamHeader& h) override {
    position_ = src_.position();
    sink_.on_header(h);
  }
  void on_imesh(const ImeshOutput& im) override {
    position_ = src_.position();
    sink_.on_imesh(im);
  }
  void on_skinning(const SkinningOutput& sk) override {
    position_ = src_.position();
    sink_.on_skinning(sk);
  }
  void on_segment(const SegmentOutput& seg) override {
    position_ = src_.position();
    sink_.on_segment(seg);
  }
  void on_segment(const SegmentOutput& seg, const SectionBytes& section) {
    position_ = section_end(section);
    sink_.on_segment(seg);
  }

 private:
  DecoderSink& sink_;
  const ByteSource& src_;
  uint64_t& position_;
};

// The segments after the stream start, and the stream end.
Status decode_segments_after(ByteSource& src, const StreamStart& start, PositionSink& sink, unsigned threads,
                             uint64_t& position, const SegmentObservers* observers) {
  const uint32_t segments = start.header.num_segments();
  // Declared before the pool, so that a job outlives the worker decoding it.
  std::deque<Job> window;
  // The position buffers of delivered segments, handed to the next jobs: no segment after the first
  // `threads` allocates (and faults in) its output; those first ones ask for huge pages.
  std::vector<std::vector<std::array<uint16_t, 3>>> spare;
  SegmentPool pool(start, threads < segments ? threads : segments);
  uint32_t next = 0;
  bool readable = true;
  while (!window.empty() || (next < segments && readable)) {
    // Up to `threads` segments in flight: read the next sections while the workers decode.
    while (window.size() < threads && next < segments && readable) {
      Job& job = window.emplace_back();
      job.index = next++;
      if (!spare.empty()) {
        job.out.positions = std::move(spare.back());
        spare.pop_back();
      } else {
        std::vector<std::array<uint16_t, 3>>& p = job.out.positions;
        p.reserve(size_t{start.header.segment_frames} * start.header.num_vertices);
        advise_huge_pages(p.data(), p.capacity() * sizeof p[0]);
      }
      job.read = read_section(src, job.bytes);
      if (job.read) {
        if (observers && observers->segment) job.observer = observers->segment(job.index);
        pool.submit(job);
      }
      else
        readable = false;
    }
    Job& oldest = window.front();
    if (!oldest.read) {  // the data ended in its byte count: nothing was read after it
      position = src.position();
      return Status::of(ErrorId::segment_truncated);
    }
    pool.wait(oldest);
    if (!oldest.status.ok()) {
      position = section_end(oldest.bytes);
      return oldest.status;
    }
    sink.on_segment(oldest.out, oldest.bytes);
    spare.push_back(std::move(oldest.out.positions));
    window.pop_front();
  }
  const Status end = check_stream_end(src);
  position = src.position();
  return end;
}

Status decode_segments(ByteSource& src, PositionSink& sink, unsigned threads, uint64_t& position,
                       const SegmentObservers* observers) {
  if (threads == 1 && !observers) {
    const Status st = decode_stream(src, sink);
    position = src.position();
    return st;
  }
  StreamStart start;
  const Status st = decode_stream_start(src, sink, start, observers ? observers->start : nullptr);
  position = src.position();
  if (!st.ok()) return st;
  return decode_segments_after(src, start, sink, threads, position, observers);
}

}  // namespace

unsigned default_decode_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n > 0 ? n : 1;
}

Status decode_stream_parallel(ByteSource& src, DecoderSink& sink, unsigned threads, uint64_t* position,
                              const SegmentObservers* observers) {
  if (threads == 0) threads = default_decode_threads();
  uint64_t unused = 0;
  uint64_t& where = position ? *position : unused;
  PositionSink positioned(sink, src, where);
  return decode_segments(src, positioned, threads, where, observers);
}

Status decode_segments_parallel(ByteSource& src, const StreamStart& start, DecoderSink& sink, unsigned threads,
                                const SegmentObservers* observers) {
  if (threads == 0) threads = default_decode_threads();
  uint64_t where = 0;
  PositionSink positioned(sink, src, where);
  return decode_segments_after(src, start, positioned, threads, where, observers);
}

}  // namespace famc
