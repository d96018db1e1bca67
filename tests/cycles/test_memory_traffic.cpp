// The external-memory traffic of famc cycles --level 2 (cycles/memory_traffic.h) against an independent
// enumeration of docs/memory.md: every access of its list walked word by word at its byte address in
// the memory map (from a random 4096-aligned base), the words grouped into beats of the bus width and
// the beats into bursts by the rule (at most 16 beats, never across a 16-beat-aligned address, a new
// burst for each of the reconstruction's one-vertex accesses); pass by pass, per section, per frame and
// in all, on seeded random streams (V, K, W, Qw, segments) at both widths (seed printed). And the CLI's
// JSON `memory` object on frozen streams: equal to the enumeration of the stream's figures (read from
// the stream by the golden decoder) and consistent (sections sum to the total, bytes per cycle and
// bandwidths from the same document's figures).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/byte_source.h"
#include "common/profile.h"
#include "cycles/memory_traffic.h"
#include "dec/decoder.h"
#include "test_seed.h"

namespace famc {
namespace {

using cycles::BusTraffic;
using cycles::MemorySection;

// One direction of the bus, word by word.
class BusWalk {
 public:
  explicit BusWalk(int width) : beat_bytes_(static_cast<uint64_t>(width) / 8) {}
  // The next word starts a burst of its own (a new access of the reconstruction).
  void new_access() { access_ = true; }
  void word(uint64_t byte_address) {
    const uint64_t beat = byte_address / beat_bytes_;
    ++t_.words;
    t_.bytes += 8;
    if (!access_ && have_beat_ && beat == beat_) return;  // the other half of a 128-bit beat
    const bool burst = access_ || !have_beat_ || beat != beat_ + 1 || beats_in_burst_ == 16 || beat % 16 == 0;
    if (burst) {
      ++t_.bursts;
      beats_in_burst_ = 0;
    }
    ++beats_in_burst_;
    ++t_.beats;
    t_.bus_bytes += beat_bytes_;
    beat_ = beat;
    have_beat_ = true;
    access_ = false;
  }
  BusTraffic take() {
    const BusTraffic t = t_;
    *this = BusWalk(static_cast<int>(beat_bytes_ * 8));
    return t;
  }

 private:
  uint64_t beat_bytes_;
  BusTraffic t_;
  uint64_t beat_ = 0, beats_in_burst_ = 0;
  bool have_beat_ = false, access_ = false;
};

struct Pass {
  std::string name;
  MemorySection section;
  BusTraffic read, write;
};

// docs/memory.md's map at level 2: SLOT at 0 (32 bytes a vertex), PCLUSTER at 32 Vmax, PWEIGHT at 33 Vmax.
struct Map {
  uint64_t base, slot, cluster, weight;
};

// docs/memory.md, "The accesses", steps 1 .. 7 in the decoder's order, walked word by word.
std::vector<Pass> enumerate(const cycles::MemoryStream& s, int width, const Map& map) {
  std::vector<Pass> passes;
  BusWalk rd(width), wr(width);
  auto end_pass = [&](const std::string& name, MemorySection section) {
    passes.push_back({name, section, rd.take(), wr.take()});
  };
  auto sweep = [](BusWalk& bus, uint64_t region, uint64_t words) {
    for (uint64_t w = 0; w < words; ++w) bus.word(region + 8 * w);
  };
  const uint64_t V = s.vertices, W = s.weights, cw = (V + 7) / 8, ww = (W + 3) / 4;
  for (uint64_t v = 0; v < V; ++v) {  // 5. frame 0: SLOT word 4v, one burst each
    wr.new_access();
    wr.word(map.base + map.slot + 8 * (4 * v));
  }
  end_pass("frame 0 slots", MemorySection::imesh);
  if (s.clusters > 1) {
    sweep(wr, map.base + map.cluster, cw);  // 1. partition
    end_pass("partition", MemorySection::skinning);
    sweep(rd, map.base + map.cluster, cw);  // 2. eta: read, write back
    sweep(wr, map.base + map.cluster, cw);
    end_pass("eta", MemorySection::skinning);
    if (W > 0)
      for (int p = s.weight_bits; p >= 0; --p) {  // 3. bit planes
        if (p != s.weight_bits) sweep(rd, map.base + map.weight, ww);
        sweep(wr, map.base + map.weight, ww);
        end_pass("bit plane " + std::to_string(p), MemorySection::skinning);
      }
    sweep(rd, map.base + map.cluster, cw);  // 4. the weight check
    sweep(rd, map.base + map.weight, ww);
    end_pass("weight check", MemorySection::skinning);
  }
  for (uint64_t v = 0; v < V; ++v) {  // 6. skinning: SLOT words 4v + 1 .. 4v + 3, one burst each
    wr.new_access();
    for (uint64_t w = 1; w <= 3; ++w) wr.word(map.base + map.slot + 8 * (4 * v + w));
  }
  end_pass("skinning slots", MemorySection::skinning);
  for (size_t i = 0; i < s.segment_frames.size(); ++i) {  // 7. every segment: SLOT words 0 .. 4V - 1
    sweep(rd, map.base + map.slot, 4 * V);
    end_pass("segment " + std::to_string(i) + " slots", MemorySection::segment);
  }
  return passes;
}

// Field by field; empty when equal.
std::string diff(const BusTraffic& want, const BusTraffic& got) {
  std::ostringstream d;
  auto field = [&](const char* name, uint64_t a, uint64_t b) {
    if (a != b) d << " " << name << " " << a << " (enumerated) != " << b << " (closed form);";
  };
  field("words", want.words, got.words);
  field("beats", want.beats, got.beats);
  field("bursts", want.bursts, got.bursts);
  field("bus_bytes", want.bus_bytes, got.bus_bytes);
  field("bytes", want.bytes, got.bytes);
  return d.str();
}

Map random_map(std::mt19937_64& rng) {
  const uint64_t vmax = profile::level(2).max_vertices, wmax = profile::level(2).max_weights;
  Map m{0, 0, 32 * vmax, 33 * vmax};
  const uint64_t window = 33 * vmax + 2 * wmax;
  EXPECT_EQ(m.cluster % 4096, 0u);
  EXPECT_EQ(m.weight % 4096, 0u);
  m.base = 4096 * (rng() % (((uint64_t{1} << 32) - window) / 4096 + 1));
  return m;
}

// The closed forms equal the enumeration: every pass, section, the totals and the per-frame figures.
void expect_equal(const cycles::MemoryStream& s, int width, const Map& map, const std::string& what) {
  const std::vector<Pass> want = enumerate(s, width, map);
  const cycles::MemoryTraffic got = cycles::memory_traffic(s, width);
  ASSERT_EQ(got.data_width, width) << what;
  ASSERT_EQ(got.passes.size(), want.size()) << what;
  BusTraffic read, write, section_read[2], section_write[2];
  std::vector<uint64_t> segment_bytes;
  for (size_t i = 0; i < want.size(); ++i) {
    const Pass& w = want[i];
    const cycles::MemoryPass& g = got.passes[i];
    EXPECT_EQ(g.name, w.name) << what;
    EXPECT_EQ(g.section, w.section) << what << " " << w.name;
    EXPECT_EQ(diff(w.read, g.read), "") << what << " " << w.name << " read";
    EXPECT_EQ(diff(w.write, g.write), "") << what << " " << w.name << " write";
    read += w.read;
    write += w.write;
    if (w.section == MemorySection::segment) {
      segment_bytes.push_back(w.read.bus_bytes + w.write.bus_bytes);
    } else {
      section_read[static_cast<int>(w.section)] += w.read;
      section_write[static_cast<int>(w.section)] += w.write;
    }
  }
  EXPECT_EQ(diff(read, got.read), "") << what << " total read";
  EXPECT_EQ(diff(write, got.write), "") << what << " total write";
  ASSERT_EQ(got.sections.size(), 2 + s.segment_frames.size()) << what;
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(diff(section_read[k], got.sections[k].read), "") << what << " " << got.sections[k].name;
    EXPECT_EQ(diff(section_write[k], got.sections[k].write), "") << what << " " << got.sections[k].name;
  }
  // per frame: frame 0 the I mesh and skinning sections, a P frame its segment's bytes over its frames
  const uint64_t frame0 = section_read[0].bus_bytes + section_write[0].bus_bytes + section_read[1].bus_bytes +
                          section_write[1].bus_bytes;
  EXPECT_EQ(got.frame0_bus_bytes, frame0) << what;
  double peak = static_cast<double>(frame0), sum = static_cast<double>(frame0);
  uint32_t peak_frame = 0, frame = 1;
  for (size_t i = 0; i < s.segment_frames.size(); ++i) {
    const cycles::SectionTraffic& sec = got.sections[2 + i];
    EXPECT_EQ(sec.name, "segment " + std::to_string(i)) << what;
    EXPECT_EQ(sec.first_frame, frame) << what;
    EXPECT_EQ(sec.frames, s.segment_frames[i]) << what;
    EXPECT_EQ(sec.bus_bytes(), segment_bytes[i]) << what << " segment " << i;
    for (uint32_t f = 0; f < s.segment_frames[i]; ++f, ++frame) {
      const double bytes = static_cast<double>(segment_bytes[i]) / s.segment_frames[i];
      sum += bytes;
      if (bytes > peak) {
        peak = bytes;
        peak_frame = frame;
      }
    }
  }
  EXPECT_DOUBLE_EQ(got.peak_frame_bus_bytes, peak) << what;
  EXPECT_EQ(got.peak_frame, peak_frame) << what;
  EXPECT_NEAR(got.mean_frame_bus_bytes, sum / frame, 1e-9 * (1 + sum / frame)) << what;
}

std::string describe(const cycles::MemoryStream& s, int width, const Map& m) {
  std::ostringstream d;
  d << width << "-bit, base 0x" << std::hex << m.base << std::dec << ", V " << s.vertices << ", K " << s.clusters
    << ", W " << s.weights << ", Qw " << s.weight_bits << ", segments";
  for (uint32_t f : s.segment_frames) d << " " << f;
  return d.str();
}

TEST(MemoryTraffic, ClosedFormsEqualTheEnumerationOfEveryAccess) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  auto pick = [&](uint64_t lo, uint64_t hi) { return lo + rng() % (hi - lo + 1); };
  std::vector<cycles::MemoryStream> streams;
  // the edges of the word and beat groupings (V mod 8 and W mod 4 around 0, runs around 16 beats)
  for (uint32_t v : {1u, 2u, 7u, 8u, 9u, 15u, 16u, 17u, 31u, 32u, 33u, 63u, 64u, 65u, 127u, 128u, 129u})
    for (uint64_t w : {uint64_t{0}, uint64_t{1}, uint64_t{3}, uint64_t{4}, uint64_t{5}, uint64_t{8} * v})
      if (w <= 8 * uint64_t{v}) streams.push_back({v, w == 0 ? 1u : 2u, w, 1 + static_cast<int>(v % 12), {1}});
  for (int i = 0; i < 200; ++i) {
    cycles::MemoryStream s;
    s.vertices = static_cast<uint32_t>(i % 4 == 0 ? pick(1, 64) : pick(1, 5000));
    s.clusters = static_cast<uint32_t>(i % 5 == 0 ? 1 : pick(2, 64));
    s.weights = s.clusters == 1 ? 0 : (i % 7 == 0 ? 0 : pick(0, 8 * uint64_t{s.vertices}));
    s.weight_bits = static_cast<int>(pick(1, 12));
    for (uint64_t n = pick(1, 5); n > 0; --n) s.segment_frames.push_back(static_cast<uint32_t>(pick(1, 64)));
    streams.push_back(s);
  }
  // the level's largest: V = 2^20 with every neighbour weight (W = 8 V)
  const uint32_t vmax = profile::level(2).max_vertices;
  streams.push_back({vmax, 64, uint64_t{8} * vmax, 2, {64, 3}});
  for (const cycles::MemoryStream& s : streams)
    for (int width : {64, 128}) {
      const Map map = random_map(rng);
      expect_equal(s, width, map, describe(s, width, map) + " " + test::seed_note(seed));
      if (HasFailure()) return;  // the first failing stream is enough to debug
    }
}

TEST(MemoryTraffic, OtherWidthsGiveNothing) {
  const cycles::MemoryTraffic m = cycles::memory_traffic({100, 4, 300, 8, {10}}, 96);
  EXPECT_EQ(m.data_width, 0);
  EXPECT_TRUE(m.passes.empty());
}

// --- the CLI

std::string run(const std::string& args, int& exit_code) {
  std::string out;
  FILE* p = popen(("'" FAMC_CLI "' " + args + " 2>/dev/null").c_str(), "r");
  if (p == nullptr) return out;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

nlohmann::json run_json(const std::string& args) {
  int code = -1;
  const std::string out = run(args + " --json", code);
  EXPECT_EQ(code, 0) << args;
  return nlohmann::json::parse(out, nullptr, false);
}

// The stream's figures read by the golden decoder (not by the estimator).
struct FactsSink : DecoderSink {
  cycles::MemoryStream s;
  void on_header(const StreamHeader& h) override {
    s.vertices = h.num_vertices;
    s.weight_bits = h.weight_bits;
    for (uint32_t i = 0; i < h.num_segments(); ++i) s.segment_frames.push_back(h.segment_num_frames(i));
  }
  void on_skinning(const SkinningOutput& k) override {
    s.clusters = k.num_clusters;
    for (const auto& w : k.neighbour_weights) s.weights += w.size();
  }
};

cycles::MemoryStream facts_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  MemoryByteSource src(bytes.data(), bytes.size());
  FactsSink sink;
  EXPECT_TRUE(decode_stream(src, sink).ok()) << path;
  return sink.s;
}

uint64_t u(const nlohmann::json& j) { return j.get<uint64_t>(); }

TEST(MemoryTraffic, CyclesJsonMemoryIsTheEnumerationAndAddsUp) {
  std::mt19937_64 rng(test::test_seed());
  for (const char* name : {"chicken6_q16_k8_seg1", "chicken9_q6_k4_seg4_g12"}) {
    const std::string path = std::string(FAMC_CORPUS_FROZEN_DIR) + "/" + name + ".famc";
    const cycles::MemoryStream s = facts_of(path);
    ASSERT_GT(s.clusters, 1u) << name;  // the parser's passes are part of the check
    for (int width : {64, 128}) {
      const std::string what = std::string(name) + " " + std::to_string(width) + "-bit";
      const nlohmann::json j = run_json("cycles " + path + " --level 2 --mem-width " + std::to_string(width) +
                                        " --clock 250MHz --fps 30 --per frame");
      ASSERT_TRUE(j.is_object()) << what;
      const nlohmann::json& m = j.at("memory");
      ASSERT_TRUE(m.is_object()) << what;
      EXPECT_EQ(m.at("data_width"), width) << what;

      // the figures are the enumeration's
      const std::vector<Pass> want = enumerate(s, width, random_map(rng));
      uint64_t want_read = 0, want_write = 0, want_strobed = 0;
      for (const Pass& p : want) {
        want_read += p.read.bus_bytes;
        want_write += p.write.bus_bytes;
        want_strobed += p.write.bytes;
      }
      EXPECT_EQ(u(m.at("read_bytes")), want_read) << what;
      EXPECT_EQ(u(m.at("write_bytes")), want_write) << what;
      EXPECT_EQ(u(m.at("write").at("bytes")), want_strobed) << what;
      ASSERT_EQ(m.at("passes").size(), want.size()) << what;
      for (size_t i = 0; i < want.size(); ++i) {
        EXPECT_EQ(m.at("passes")[i].at("name"), want[i].name) << what;
        EXPECT_EQ(u(m.at("passes")[i].at("read").at("bursts")), want[i].read.bursts) << what << " " << want[i].name;
        EXPECT_EQ(u(m.at("passes")[i].at("write").at("bursts")), want[i].write.bursts) << what << " " << want[i].name;
      }

      // the sections and segments sum to the total; each one's bytes per cycle is over its phase's cycles
      std::map<std::string, uint64_t> phase_cycles;
      for (const auto& ph : j.at("phases")) phase_cycles[ph.at("name")] = u(ph.at("cycles"));
      uint64_t read = 0, write = 0, frame0_bytes = 0;
      double peak_per_cycle = 0, peak_frame_bytes = 0;
      std::vector<nlohmann::json> parts(m.at("sections").begin(), m.at("sections").end());
      parts.insert(parts.end(), m.at("segments").begin(), m.at("segments").end());
      EXPECT_EQ(m.at("segments").size(), s.segment_frames.size()) << what;
      for (const auto& sec : parts) {
        const std::string sname = sec.at("name");
        const uint64_t bytes = u(sec.at("read_bytes")) + u(sec.at("write_bytes"));
        read += u(sec.at("read_bytes"));
        write += u(sec.at("write_bytes"));
        EXPECT_EQ(u(sec.at("cycles")), phase_cycles.at(sname)) << what << " " << sname;
        EXPECT_DOUBLE_EQ(sec.at("bytes_per_cycle").get<double>(),
                         static_cast<double>(bytes) / static_cast<double>(phase_cycles.at(sname)))
            << what << " " << sname;
        peak_per_cycle = std::max(peak_per_cycle, sec.at("bytes_per_cycle").get<double>());
        // a beat per cycle on R and on W at most
        EXPECT_EQ(sec.at("memory_bound").get<bool>(),
                  std::max(u(sec.at("read_bytes")), u(sec.at("write_bytes"))) > phase_cycles.at(sname) * width / 8)
            << what << " " << sname;
        if (sec.contains("frames"))  // a segment: its frames share its bytes
          peak_frame_bytes = std::max(peak_frame_bytes, static_cast<double>(bytes) / sec.at("frames").get<double>());
        else  // the I mesh and skinning sections: frame 0
          frame0_bytes += bytes;
      }
      EXPECT_EQ(read, u(m.at("read_bytes"))) << what;
      EXPECT_EQ(write, u(m.at("write_bytes"))) << what;
      const double total = static_cast<double>(read + write);
      EXPECT_DOUBLE_EQ(m.at("bytes_per_cycle").at("mean").get<double>(), total / j.at("cycles").get<double>()) << what;
      EXPECT_DOUBLE_EQ(m.at("bytes_per_cycle").at("peak").get<double>(), peak_per_cycle) << what;
      const double frames = 1 + j.at("stream").at("p_frames").get<double>();
      EXPECT_DOUBLE_EQ(m.at("per_frame").at("mean_bytes").get<double>(), total / frames) << what;
      EXPECT_EQ(u(m.at("per_frame").at("frame0_bytes")), frame0_bytes) << what;
      EXPECT_DOUBLE_EQ(m.at("per_frame").at("peak_bytes").get<double>(),
                       std::max(peak_frame_bytes, static_cast<double>(frame0_bytes)))
          << what;
      double frame_sum = 0, frame_peak = 0;  // the frames' shares add up to the stream's bytes
      for (const auto& f : j.at("frames")) {
        frame_sum += f.at("memory_bytes").get<double>();
        frame_peak = std::max(frame_peak, f.at("memory_bytes").get<double>());
      }
      EXPECT_NEAR(frame_sum, total, 1e-9 * total) << what;
      EXPECT_DOUBLE_EQ(frame_peak, m.at("per_frame").at("peak_bytes").get<double>()) << what;
      const nlohmann::json& bw = m.at("bandwidth");
      EXPECT_DOUBLE_EQ(bw.at("at_clock").at("peak_bytes_per_second").get<double>(), peak_per_cycle * 250e6) << what;
      EXPECT_DOUBLE_EQ(bw.at("at_fps").at("mean_bytes_per_second").get<double>(), total / frames * 30) << what;
      EXPECT_DOUBLE_EQ(bw.at("at_fps").at("peak_bytes_per_second").get<double>(),
                       m.at("per_frame").at("peak_bytes").get<double>() * 30)
          << what;
    }
  }
}

TEST(MemoryTraffic, CyclesSaysWhenThereIsNoExternalMemoryAndRefusesOtherWidths) {
  const std::string path = std::string(FAMC_CORPUS_FROZEN_DIR) + "/chicken6_q16_k8_seg1.famc";
  const nlohmann::json one = run_json("cycles " + path);
  ASSERT_TRUE(one.is_object());
  EXPECT_TRUE(one.at("memory").is_null());
  int code = -1;
  EXPECT_NE(run("cycles " + path, code).find("memory      none external"), std::string::npos);
  EXPECT_EQ(code, 0);
  // the cycles do not depend on the level or the width
  for (int width : {64, 128}) {
    const nlohmann::json two = run_json("cycles " + path + " --level 2 --mem-width " + std::to_string(width));
    ASSERT_TRUE(two.is_object());
    EXPECT_EQ(two.at("cycles"), one.at("cycles")) << width;
  }
  run("cycles " + path + " --level 2 --mem-width 96", code);
  EXPECT_EQ(code, 2);
  run("cycles " + path + " --fps 30", code);  // level 1: a frame rate needs a clock
  EXPECT_EQ(code, 2);
  const nlohmann::json fps = run_json("cycles " + path + " --level 2 --fps 30");  // level 2: the DRAM bandwidth
  ASSERT_TRUE(fps.is_object());
  EXPECT_TRUE(fps.at("clock").is_null());
  EXPECT_TRUE(fps.at("memory").at("bandwidth").at("at_clock").is_null());
  EXPECT_GT(fps.at("memory").at("bandwidth").at("at_fps").at("peak_bytes_per_second").get<double>(), 0);
}

}  // namespace
}  // namespace famc
