// A fixed-depth FIFO with the interface of Vitis' hls::stream (empty, full, read, write, read_nb,
// write_nb), for the plain C++ build: a ring buffer of Depth entries, no dynamic memory. In an HLS
// flow replace it by hls::stream<T> with `#pragma HLS STREAM variable=... depth=Depth`; in the
// SystemC model the same process code runs on sc_fifo (sc/famc_hls_sc.h).
//
// Reading an empty or writing a full FIFO is a caller error; the processes never do it (they test
// empty()/full() first and stall), and the FIFO leaves its contents unchanged if it happens.
#pragma once

#include <cstdint>

namespace famc_hls {

template <class T, int Depth>
class Stream {
  static_assert(Depth >= 1, "a FIFO holds at least one entry");

 public:
  static constexpr int depth = Depth;

  void reset() {
    rd_ = 0;
    wr_ = 0;
    count_ = 0;
#ifndef __SYNTHESIS__
    peak_ = 0;
    writes_ = 0;
#endif
  }
  bool empty() const { return count_ == 0; }
  bool full() const { return count_ == Depth; }
  int size() const { return count_; }

  T read() {
    T v = buf_[rd_];
    if (count_ == 0) return v;
    rd_ = rd_ + 1 == Depth ? 0 : rd_ + 1;
    --count_;
    return v;
  }
  void write(const T& v) {
    if (count_ == Depth) return;
    buf_[wr_] = v;
    wr_ = wr_ + 1 == Depth ? 0 : wr_ + 1;
    ++count_;
#ifndef __SYNTHESIS__
    ++writes_;
    if (count_ > peak_) peak_ = count_;
#endif
  }
  bool read_nb(T& v) {
    if (empty()) return false;
    v = read();
    return true;
  }
  bool write_nb(const T& v) {
    if (full()) return false;
    write(v);
    return true;
  }

#ifndef __SYNTHESIS__
  // Instrumentation (not part of the hardware): the largest occupancy seen, the tokens passed and the
  // next word.
  int peak() const { return peak_; }
  uint64_t writes() const { return writes_; }
  const T& front() const { return buf_[rd_]; }  // the word the next read returns (when not empty)
#endif

 private:
  T buf_[Depth];
  int rd_ = 0, wr_ = 0, count_ = 0;
#ifndef __SYNTHESIS__
  int peak_ = 0;
  uint64_t writes_ = 0;
#endif
};

}  // namespace famc_hls
