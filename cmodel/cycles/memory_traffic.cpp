#include "cycles/memory_traffic.h"

#include "common/byte_source.h"
#include "common/stream_format.h"
#include "cycles/cycle_model.h"

namespace famc::cycles {

MemoryStream memory_stream(const uint8_t* stream, size_t size, const Estimate& e) {
  StreamHeader h;
  MemoryByteSource src(stream, size);
  read_stream_header(src, h);  // the estimate decoded the stream, so its header is valid
  MemoryStream m;
  m.vertices = h.num_vertices;
  m.clusters = e.needs.clusters;
  m.weights = e.needs.weights;
  m.weight_bits = h.weight_bits;
  for (uint32_t s = 0; s < h.num_segments(); ++s) m.segment_frames.push_back(h.segment_num_frames(s));
  return m;
}

BusTraffic& BusTraffic::operator+=(const BusTraffic& o) {
  words += o.words;
  beats += o.beats;
  bursts += o.bursts;
  bus_bytes += o.bus_bytes;
  bytes += o.bytes;
  return *this;
}

BusTraffic memory_run(uint64_t first_word, uint64_t words, int data_width) {
  BusTraffic t;
  if (words == 0) return t;
  const uint64_t words_per_beat = static_cast<uint64_t>(data_width) / 64;
  const uint64_t first_beat = first_word / words_per_beat, last_beat = (first_word + words - 1) / words_per_beat;
  t.words = words;
  t.beats = last_beat - first_beat + 1;
  // A burst never crosses a 16-beat-aligned address and is at most 16 beats long, so a run has one
  // burst per 16-beat block it touches.
  t.bursts = last_beat / 16 - first_beat / 16 + 1;
  t.bus_bytes = t.beats * static_cast<uint64_t>(data_width) / 8;
  t.bytes = 8 * words;
  return t;
}

namespace {

// n runs of the same shape (the reconstruction's one-vertex bursts).
BusTraffic times(BusTraffic t, uint64_t n) {
  t.words *= n;
  t.beats *= n;
  t.bursts *= n;
  t.bus_bytes *= n;
  t.bytes *= n;
  return t;
}

}  // namespace

MemoryTraffic memory_traffic(const MemoryStream& s, int data_width) {
  MemoryTraffic m;
  if (data_width != 64 && data_width != 128) {
    m.data_width = 0;
    return m;
  }
  m.data_width = data_width;
  const uint64_t V = s.vertices, W = s.weights;
  const uint64_t cluster_words = (V + 7) / 8, weight_words = (W + 3) / 4;  // PCLUSTER, PWEIGHT
  const BusTraffic none, clusters = memory_run(0, cluster_words, data_width),
                         weights = memory_run(0, weight_words, data_width);
  auto pass = [&](std::string name, MemorySection section, uint32_t segment, BusTraffic read, BusTraffic write) {
    m.passes.push_back({std::move(name), section, segment, read, write});
  };

  // 5. frame 0: SLOT word 4v of every vertex, a burst each. Every vertex's 4 slot words lie in one
  // beat-aligned group inside one 16-beat block, so each vertex's bursts have vertex 0's shape.
  pass("frame 0 slots", MemorySection::imesh, 0, none, times(memory_run(0, 1, data_width), V));
  // 1 .. 4: the parser's passes (none at K = 1: no cluster, eta or weight is coded)
  if (s.clusters > 1) {
    pass("partition", MemorySection::skinning, 0, none, clusters);
    pass("eta", MemorySection::skinning, 0, clusters, clusters);
    if (W > 0)
      for (int p = s.weight_bits; p >= 0; --p)  // the first plane, Qw, has nothing to read back
        pass("bit plane " + std::to_string(p), MemorySection::skinning, 0, p == s.weight_bits ? none : weights,
             weights);
    BusTraffic check = clusters;
    if (W > 0) check += weights;  // two runs, each from its region's aligned start
    pass("weight check", MemorySection::skinning, 0, check, none);
  }
  // 6. skinning: SLOT words 4v + 1 .. 4v + 3 of every vertex, a burst each
  pass("skinning slots", MemorySection::skinning, 0, none, times(memory_run(1, 3, data_width), V));
  // 7. every segment reads every slot
  const BusTraffic slots = memory_run(0, 4 * V, data_width);
  for (uint32_t i = 0; i < s.segment_frames.size(); ++i)
    pass("segment " + std::to_string(i) + " slots", MemorySection::segment, i, slots, none);

  // the sums per section, per frame and in all
  m.sections.push_back({"imesh", MemorySection::imesh, 0, 0, 0, {}, {}});
  m.sections.push_back({"skinning", MemorySection::skinning, 0, 0, 0, {}, {}});
  uint32_t first_frame = 1;
  for (uint32_t i = 0; i < s.segment_frames.size(); ++i) {
    m.sections.push_back({"segment " + std::to_string(i), MemorySection::segment, i, first_frame,
                          s.segment_frames[i], {}, {}});
    first_frame += s.segment_frames[i];
  }
  for (const MemoryPass& p : m.passes) {
    SectionTraffic& sec = m.sections[p.section == MemorySection::segment ? 2 + p.segment
                                                                          : static_cast<size_t>(p.section)];
    sec.read += p.read;
    sec.write += p.write;
    m.read += p.read;
    m.write += p.write;
  }
  m.frame0_bus_bytes = m.sections[0].bus_bytes() + m.sections[1].bus_bytes();
  m.peak_frame_bus_bytes = static_cast<double>(m.frame0_bus_bytes);
  m.peak_frame = 0;
  for (size_t i = 2; i < m.sections.size(); ++i) {
    const SectionTraffic& sec = m.sections[i];
    if (sec.frames == 0) continue;
    const double per_frame = static_cast<double>(sec.bus_bytes()) / sec.frames;
    if (per_frame > m.peak_frame_bus_bytes) {
      m.peak_frame_bus_bytes = per_frame;
      m.peak_frame = sec.first_frame;
    }
  }
  m.mean_frame_bus_bytes = static_cast<double>(m.read.bus_bytes + m.write.bus_bytes) / first_frame;
  return m;
}

}  // namespace famc::cycles
