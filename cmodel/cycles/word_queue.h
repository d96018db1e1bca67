// The words a section's recorder hands to the pipeline thread in the parallel estimate
// (cycles/parallel_estimate.h): blocks of recorded parser words, from a process-wide pool.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <vector>

#include "cycles/link.h"

namespace famc::cycles::detail {

// The blocks the recorded words travel in, for every estimate of the process. A block the pipeline
// thread is done with is filled again, by any section of this or a later estimate: a section's words
// are recorded while the pipeline is still busy with the sections before it, so without the pool an
// estimate would take fresh memory for all of them, and fresh memory costs its page faults (on the
// workplace VM more than recording the words: 300 faults per estimate of chicken9 on 2 threads). At
// most kKept blocks (6 MiB) stay allocated between estimates.
class BlockPool {
 public:
  static constexpr size_t kBlock = 4096;  // words
  static BlockPool& instance();
  // An empty block with room for kBlock words.
  std::vector<RecordedWord> get();
  // Takes back a block whose words are done with.
  void put(std::vector<RecordedWord>&& block);

 private:
  static constexpr size_t kKept = 64;
  std::mutex mutex_;
  std::vector<std::vector<RecordedWord>> free_;
};

// The words of one section, from the thread decoding it to the pipeline thread, in blocks of the
// pool; complete() once the section is decoded (or abandon() when the decode stopped before it).
class WordQueue {
 public:
  WordQueue();
  ~WordQueue();
  // On the worker.
  void add(const RecordedWord& w) {
    filling_.push_back(w);
    if (filling_.size() == BlockPool::kBlock) publish(false);
  }
  // On the thread that saw the segment's decode end (after the worker's last add).
  void complete() { publish(true); }
  void abandon();
  // On the pipeline thread: the next block into `block` (whose words are done with: back to the
  // pool); false if abandoned.
  bool take(std::vector<RecordedWord>& block, bool& last);

 private:
  void publish(bool complete);
  std::vector<RecordedWord> filling_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::vector<RecordedWord>> blocks_;
  bool complete_ = false, abandoned_ = false;
};

}  // namespace famc::cycles::detail
