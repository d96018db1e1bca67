// The external-memory traffic of a decoder whose per-vertex state lives outside it (a hardware level
// with vertex_memory external, spec/profile.def: level 2), for famc cycles --level 2 --mem-width B.
// docs/memory.md is the contract: the memory map and every access the decoder makes, in order; this
// file counts them in closed form (no loop over the vertices or the words), per pass, per section and
// per frame (docs/cycles.md, "Memory traffic").
//
// Counting rules (docs/memory.md, "The accesses" and "Traffic"): the decoder's view of memory is
// 64-bit words; a beat carries DATA_W / 64 words (64: one, 128: two, at word addresses 2j, 2j + 1);
// a sequential pass is cut into INCR bursts of at most 16 beats that never cross a 16-beat-aligned
// address; the reconstruction writes each vertex's slot words as bursts of their own. Every region
// starts at a multiple of 4096 bytes from a 4096-aligned base, so a pass starting at a region's word
// 0 starts at a 16-beat-aligned address at both widths.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace famc::cycles {

// The stream's figures the traffic depends on.
struct MemoryStream {
  uint32_t vertices = 0;                 // V
  uint32_t clusters = 1;                 // K (1: the parser keeps nothing in memory)
  uint64_t weights = 0;                  // W: neighbour weights in the skinning section
  int weight_bits = 8;                   // Qw: the bit planes Qw .. 0 of the weights
  std::vector<uint32_t> segment_frames;  // P frames of each segment, in stream order
};

struct Estimate;

// The figures of `stream` that its traffic depends on: V, Qw and the segments from its header, K and W
// from the estimate's parse. Precondition: `e` is the estimate of this stream and decoded it.
MemoryStream memory_stream(const uint8_t* stream, size_t size, const Estimate& e);

// One direction's traffic (reads: the AR / R channels; writes: AW / W).
struct BusTraffic {
  uint64_t words = 0;      // 64-bit words the decoder reads or writes
  uint64_t beats = 0;      // data beats on R or W
  uint64_t bursts = 0;     // AR or AW handshakes
  uint64_t bus_bytes = 0;  // beats x DATA_W / 8: what the bus carries
  uint64_t bytes = 0;      // 8 x words: the bytes the decoder uses (reads) or strobes (writes)
  BusTraffic& operator+=(const BusTraffic& o);
};

// The traffic of a run of `words` sequential words from word address `first_word` (relative to a
// 16-beat-aligned address) in bursts cut at 16 beats and at 16-beat-aligned addresses, on a bus of
// `data_width` bits (64 or 128). words 0: nothing.
BusTraffic memory_run(uint64_t first_word, uint64_t words, int data_width);

// Where a pass belongs: the I mesh section (frame 0's slot words), the skinning section (the
// parser's partition, eta, bit planes and weight check, then the skinning slot words) or a segment.
enum class MemorySection : uint8_t { imesh, skinning, segment };

// One pass of docs/memory.md's list ("The accesses", steps 1 .. 7).
struct MemoryPass {
  std::string name;  // "partition", "eta", "bit plane 7", "weight check", "frame 0 slots",
                     // "skinning slots", "segment 3 slots"
  MemorySection section = MemorySection::imesh;
  uint32_t segment = 0;  // the segment of a MemorySection::segment pass
  BusTraffic read, write;
};

// A section's sum: "imesh", "skinning" or "segment S" (the names of cycles::Phase).
struct SectionTraffic {
  std::string name;
  MemorySection section = MemorySection::imesh;
  uint32_t segment = 0, first_frame = 0, frames = 0;  // segments: P frames first_frame .. + frames - 1
  BusTraffic read, write;
  uint64_t bus_bytes() const { return read.bus_bytes + write.bus_bytes; }
};

struct MemoryTraffic {
  int data_width = 64;
  std::vector<MemoryPass> passes;        // in the decoder's order
  std::vector<SectionTraffic> sections;  // imesh, skinning, then every segment in stream order
  BusTraffic read, write;                // the whole stream
  // Per frame (bus bytes, read + written): frame 0 (the I mesh) takes the I mesh and skinning
  // sections; a segment's P frames share its traffic equally (its one slot read serves all of
  // them, as they share its cycles). The mean is over the 1 + F frames; the peak is the largest
  // frame's, `peak_frame` the first frame with it.
  uint64_t frame0_bus_bytes = 0;
  double mean_frame_bus_bytes = 0, peak_frame_bus_bytes = 0;
  uint32_t peak_frame = 0;
};

// The traffic of stream `s` on a bus of `data_width` bits (64 or 128; other widths: an empty result
// with data_width 0). Preconditions: s.weights <= 8 * s.vertices, 1 <= s.weight_bits <= 12 (what a
// decoded stream satisfies).
MemoryTraffic memory_traffic(const MemoryStream& s, int data_width);

}  // namespace famc::cycles
