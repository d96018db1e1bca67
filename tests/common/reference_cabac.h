// Test-only reference: a literal, slow transcription of the flowcharts of ITU-T H.264 clause 9.3
// (Figures 9-2 to 9-5 for decoding, 9-7 to 9-12 for encoding), one bit at a time, with the standard's
// variable names. The production engines in cmodel/common are checked against it bin by bin.
#pragma once

#include <cstdint>
#include <vector>

#include "common/cabac_tables.h"

namespace famc::reference {

struct RefContext {
  int pStateIdx = 0;
  int valMPS = 0;
};

class RefDecoder {
 public:
  explicit RefDecoder(const std::vector<uint8_t>& data) : data_(data) {
    codIRange = 510;             // 9.3.1.2
    codIOffset = read_bits(9);
  }

  int DecodeDecision(RefContext& c) {  // Figure 9-2
    int qCodIRangeIdx = (codIRange >> 6) & 3;
    int codIRangeLPS = kRangeTabLps[c.pStateIdx][qCodIRangeIdx];
    codIRange = codIRange - codIRangeLPS;
    int binVal;
    if (codIOffset >= codIRange) {
      binVal = !c.valMPS;
      codIOffset = codIOffset - codIRange;
      codIRange = codIRangeLPS;
      if (c.pStateIdx == 0) c.valMPS = 1 - c.valMPS;
      c.pStateIdx = kTransIdxLps[c.pStateIdx];
    } else {
      binVal = c.valMPS;
      c.pStateIdx = kTransIdxMps[c.pStateIdx];
    }
    RenormD();
    return binVal;
  }
  void RenormD() {  // Figure 9-3
    while (codIRange < 256) {
      codIRange = codIRange << 1;
      codIOffset = (codIOffset << 1) | read_bits(1);
    }
  }
  int DecodeBypass() {  // Figure 9-4
    codIOffset = (codIOffset << 1) | read_bits(1);
    if (codIOffset >= codIRange) {
      codIOffset = codIOffset - codIRange;
      return 1;
    }
    return 0;
  }
  int DecodeTerminate() {  // Figure 9-5
    codIRange = codIRange - 2;
    if (codIOffset >= codIRange) return 1;
    RenormD();
    return 0;
  }

  int codIRange = 0;
  int codIOffset = 0;
  uint64_t bit_pos = 0;
  bool past_end = false;

 private:
  int read_bits(int n) {
    int v = 0;
    for (int i = 0; i < n; ++i) {
      int bit = 0;
      if (bit_pos / 8 < data_.size())
        bit = (data_[bit_pos / 8] >> (7 - bit_pos % 8)) & 1;
      else
        past_end = true;
      ++bit_pos;
      v = (v << 1) | bit;
    }
    return v;
  }
  const std::vector<uint8_t>& data_;
};

class RefEncoder {
 public:
  int codILow = 0, codIRange = 510, firstBitFlag = 1, bitsOutstanding = 0;  // 9.3.4.1
  std::vector<int> bits;

  void EncodeDecision(RefContext& c, int binVal) {  // Figure 9-7
    int qCodIRangeIdx = (codIRange >> 6) & 3;
    int codIRangeLPS = kRangeTabLps[c.pStateIdx][qCodIRangeIdx];
    codIRange = codIRange - codIRangeLPS;
    if (binVal != c.valMPS) {
      codILow = codILow + codIRange;
      codIRange = codIRangeLPS;
      if (c.pStateIdx == 0) c.valMPS = 1 - c.valMPS;
      c.pStateIdx = kTransIdxLps[c.pStateIdx];
    } else {
      c.pStateIdx = kTransIdxMps[c.pStateIdx];
    }
    RenormE();
  }
  void RenormE() {  // Figure 9-8
    while (codIRange < 256) {
      if (codILow < 256) {
        PutBit(0);
      } else if (codILow >= 512) {
        codILow = codILow - 512;
        PutBit(1);
      } else {
        codILow = codILow - 256;
        bitsOutstanding++;
      }
      codIRange = codIRange << 1;
      codILow = codILow << 1;
    }
  }
  void PutBit(int b) {  // Figure 9-9
    if (firstBitFlag)
      firstBitFlag = 0;
    else
      bits.push_back(b);
    while (bitsOutstanding > 0) {
      bits.push_back(1 - b);
      bitsOutstanding--;
    }
  }
  void EncodeBypass(int binVal) {  // Figure 9-10
    codILow = codILow << 1;
    if (binVal) codILow = codILow + codIRange;
    if (codILow >= 1024) {
      PutBit(1);
      codILow = codILow - 1024;
    } else if (codILow < 512) {
      PutBit(0);
    } else {
      codILow = codILow - 512;
      bitsOutstanding++;
    }
  }
  void EncodeTerminate(int binVal) {  // Figure 9-11
    codIRange = codIRange - 2;
    if (binVal) {
      codILow = codILow + codIRange;
      EncodeFlush();
    } else {
      RenormE();
    }
  }
  void EncodeFlush() {  // Figure 9-12
    codIRange = 2;
    RenormE();
    PutBit((codILow >> 9) & 1);
    bits.push_back((codILow >> 8) & 1);  // WriteBits(((codILow >> 7) & 3) | 1, 2)
    bits.push_back(1);
  }
  // The famc segment format: the flushed bits, zero-padded to a byte boundary.
  std::vector<uint8_t> bytes() const {
    std::vector<uint8_t> out((bits.size() + 7) / 8, 0);
    for (size_t i = 0; i < bits.size(); ++i)
      if (bits[i]) out[i / 8] |= static_cast<uint8_t>(0x80 >> (i % 8));
    return out;
  }
};

}  // namespace famc::reference
