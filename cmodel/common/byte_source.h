// Byte-source interface through which every famc decoder reads its input: one byte at a time, only when
// it needs it, so that a stream never has to be held in memory as a whole (a hardware decoder sees the
// same thing: a byte FIFO).
#pragma once

#include <cstddef>
#include <cstdint>

namespace famc {

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  // Stores the next byte in `byte` and returns true, or returns false at the end of the data
  // (`byte` is then left unchanged). Once it has returned false it keeps returning false.
  virtual bool next_byte(uint8_t& byte) = 0;
  // Number of bytes handed out so far.
  virtual uint64_t position() const = 0;
};

// A ByteSource over a caller-owned buffer. Precondition: `data` stays valid while the source is used.
class MemoryByteSource final : public ByteSource {
 public:
  MemoryByteSource(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool next_byte(uint8_t& byte) override {
    if (pos_ >= size_) return false;
    byte = data_[pos_++];
    return true;
  }
  uint64_t position() const override { return pos_; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

}  // namespace famc
