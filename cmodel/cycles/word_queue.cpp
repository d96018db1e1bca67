#include "cycles/word_queue.h"

#include <utility>

namespace famc::cycles::detail {

BlockPool& BlockPool::instance() {
  static BlockPool pool;
  return pool;
}

std::vector<RecordedWord> BlockPool::get() {
  std::vector<RecordedWord> block;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!free_.empty()) {
      block = std::move(free_.back());
      free_.pop_back();
    }
  }
  block.reserve(kBlock);
  return block;
}

void BlockPool::put(std::vector<RecordedWord>&& block) {
  block.clear();
  std::lock_guard<std::mutex> lock(mutex_);
  if (block.capacity() > 0 && free_.size() < kKept) free_.push_back(std::move(block));
}

WordQueue::WordQueue() : filling_(BlockPool::instance().get()) {}

WordQueue::~WordQueue() {
  BlockPool::instance().put(std::move(filling_));
  for (std::vector<RecordedWord>& block : blocks_) BlockPool::instance().put(std::move(block));
}

void WordQueue::abandon() {
  std::lock_guard<std::mutex> lock(mutex_);
  abandoned_ = true;
  ready_.notify_all();
}

bool WordQueue::take(std::vector<RecordedWord>& block, bool& last) {
  BlockPool::instance().put(std::move(block));
  std::unique_lock<std::mutex> lock(mutex_);
  ready_.wait(lock, [&] { return !blocks_.empty() || abandoned_; });
  if (blocks_.empty()) return false;
  block = std::move(blocks_.front());
  blocks_.pop_front();
  last = complete_ && blocks_.empty();
  return true;
}

void WordQueue::publish(bool complete) {
  std::vector<RecordedWord> next;  // none after the last block
  if (!complete) next = BlockPool::instance().get();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    blocks_.push_back(std::move(filling_));
    complete_ = complete;
    ready_.notify_all();
  }
  filling_ = std::move(next);
}

}  // namespace famc::cycles::detail
