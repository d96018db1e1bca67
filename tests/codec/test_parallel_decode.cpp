// The segment-parallel decode (codec/parallel_decode.h) against decode_stream: the same sink calls in
// the same order with the same data, and the same status (code and check), for every stream of the
// conformance suite (valid and error vectors), every frozen stream, and seeded damage to multi-segment
// streams (truncations, flipped bytes, changed byte counts), with 2, 3 and 8 threads; and
// decode_animation on damaged streams: the same frames and the same damage (section and offsets) on
// several threads as on one.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "codec/codec.h"
#include "codec/parallel_decode.h"
#include "dec/decoder.h"
#include "test_corpus.h"
#include "md5.h"
#include "test_seed.h"
#include "vectors/stress.h"
#include "vectors/suite.h"

namespace famc {
namespace {
namespace fs = std::filesystem;

// Every sink call, as a line: what it was and an md5 of what it carried.
class CallLog final : public DecoderSink {
 public:
  void on_header(const StreamHeader& h) override {
    std::ostringstream o;
    o << "header V=" << h.num_vertices << " T=" << h.num_triangles << " F=" << h.num_p_frames;
    calls.push_back(o.str());
  }
  void on_imesh(const ImeshOutput& im) override {
    calls.push_back("imesh " + digest(im.positions) + " " + digest(im.triangles) + " " + digest(im.coded_to_original));
  }
  void on_skinning(const SkinningOutput& sk) override {
    calls.push_back("skinning K=" + std::to_string(sk.num_clusters) + " " + digest(sk.cluster_of_vertex) + " " +
                    digest(sk.eta));
  }
  void on_segment(const SegmentOutput& s) override {
    std::ostringstream o;
    o << "segment " << s.index << " first=" << s.first_frame << " n=" << s.num_frames << " log2N=" << s.log2_dct_length
      << " " << digest(s.positions);
    calls.push_back(o.str());
  }
  std::vector<std::string> calls;

 private:
  template <class T>
  static std::string digest(const std::vector<T>& v) {
    return test::md5_hex(reinterpret_cast<const uint8_t*>(v.data()), v.size() * sizeof(T));
  }
};

struct Decoded {
  Status status;
  std::vector<std::string> calls;
};

Decoded run(const std::vector<uint8_t>& stream, unsigned threads) {
  MemoryByteSource src(stream.data(), stream.size());
  CallLog log;
  Decoded r;
  r.status = threads == 0 ? decode_stream(src, log) : decode_stream_parallel(src, log, threads);
  r.calls = std::move(log.calls);
  return r;
}

// Empty when the parallel decode on `threads` threads did what decode_stream does, else the first
// difference.
std::string compare(const std::vector<uint8_t>& stream, unsigned threads) {
  const Decoded want = run(stream, 0), got = run(stream, threads);
  std::ostringstream o;
  if (got.status.code != want.status.code || got.status.error != want.status.error)
    o << "status " << status_code_name(got.status.code) << " (" << got.status.message << ") vs "
      << status_code_name(want.status.code) << " (" << want.status.message << "); ";
  for (size_t i = 0; i < want.calls.size() || i < got.calls.size(); ++i) {
    const std::string w = i < want.calls.size() ? want.calls[i] : "(none)";
    const std::string g = i < got.calls.size() ? got.calls[i] : "(none)";
    if (w != g) {
      o << "sink call " << i << ": '" << g << "' vs '" << w << "'";
      break;
    }
  }
  return o.str();
}

TEST(ParallelDecode, EveryVectorAndFrozenStreamDecodesAsWithDecodeStream) {
  const std::vector<fs::path> streams = test::suite_stream_paths();
  ASSERT_GT(streams.size(), 220u) << "the suite's 56 valid and 172 error vectors and the frozen streams";
  size_t multi_segment = 0, failing = 0;
  for (const fs::path& p : streams) {
    const std::vector<uint8_t> s = test::read_file(p);
    const Decoded plain = run(s, 0);
    multi_segment += std::count_if(plain.calls.begin(), plain.calls.end(),
                                   [](const std::string& c) { return c.compare(0, 7, "segment") == 0; }) > 1;
    failing += !plain.status.ok();
    for (unsigned threads : {2u, 3u, 8u}) {
      const std::string d = compare(s, threads);
      EXPECT_TRUE(d.empty()) << p << ", " << threads << " threads: " << d;
    }
  }
  EXPECT_GT(multi_segment, 20u);
  EXPECT_GE(failing, 105u);
}

// A stream of `segments` segments of 4 frames (the stress generator, seeded).
std::vector<uint8_t> multi_segment_stream(uint32_t segments, uint64_t seed) {
  vectors::StressSpec spec;
  spec.seed = seed;
  spec.vertices = 12, spec.triangles = 10, spec.clusters = 3, spec.segment_frames = 4;
  spec.dct_length = vectors::StressSpec::DctLength::random;
  spec.p_frames = 4 * segments - 1;  // a short last segment
  return vectors::generate_stress_vector(spec).stream;
}

TEST(ParallelDecode, DamagedStreamsFailAtTheSamePlaceWithTheSameError) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  const std::vector<uint8_t> clean = multi_segment_stream(9, seed);
  ASSERT_TRUE(run(clean, 0).status.ok());
  size_t failed = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<uint8_t> s = clean;
    switch (trial % 4) {
      case 0: s.resize(rng() % s.size()); break;                                       // cut anywhere
      case 1: s[rng() % s.size()] ^= static_cast<uint8_t>(1 + rng() % 255); break;     // one byte changed
      case 2:
        for (int i = 0; i < 4; ++i) s[rng() % s.size()] = static_cast<uint8_t>(rng());  // several
        break;
      case 3: s.push_back(static_cast<uint8_t>(rng())); break;                         // a trailing byte
    }
    failed += !run(s, 0).status.ok();
    for (unsigned threads : {2u, 3u, 8u}) {
      const std::string d = compare(s, threads);
      ASSERT_TRUE(d.empty()) << "trial " << trial << ", " << threads << " threads: " << d << " " << test::seed_note(seed);
    }
  }
  EXPECT_GT(failed, 200u);
}

// decode_animation places the damage where a decode on one thread stops, although the workers' sections
// are read ahead of the frames they hand over: the same status, frames, segment count, section and
// offsets on 2, 3 and 8 threads as on one.
TEST(ParallelDecode, DecodeAnimationPlacesTheDamageAsOnOneThread) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed + 1);
  const std::vector<uint8_t> clean = multi_segment_stream(9, seed);
  const auto decode = [](const std::vector<uint8_t>& s, unsigned threads, DecodedAnimation& out) {
    MemoryByteSource src(s.data(), s.size());
    return decode_animation(src, out, threads);
  };
  size_t failed = 0, in_segments = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint8_t> s = clean;
    switch (trial % 3) {
      case 0: s.resize(rng() % s.size()); break;                                    // cut anywhere
      case 1: s[rng() % s.size()] ^= static_cast<uint8_t>(1 + rng() % 255); break;  // one byte changed
      case 2: s.push_back(static_cast<uint8_t>(rng())); break;                      // a trailing byte
    }
    DecodedAnimation want;
    const Status st = decode(s, 1, want);
    failed += !st.ok();
    in_segments += !st.ok() && want.damage.part == StreamPart::segment;
    for (unsigned threads : {2u, 3u, 8u}) {
      DecodedAnimation got;
      const Status gst = decode(s, threads, got);
      const std::string where = "trial " + std::to_string(trial) + ", " + std::to_string(threads) + " threads " +
                                test::seed_note(seed);
      ASSERT_EQ(gst.code, st.code) << where;
      ASSERT_EQ(gst.error, st.error) << where;
      EXPECT_EQ(got.damage.status.code, want.damage.status.code) << where;
      EXPECT_EQ(got.damage.part, want.damage.part) << where;
      EXPECT_EQ(got.damage.segment, want.damage.segment) << where;
      EXPECT_EQ(got.damage.part_offset, want.damage.part_offset) << where;
      EXPECT_EQ(got.damage.stop_offset, want.damage.stop_offset) << where;
      EXPECT_EQ(got.segments, want.segments) << where;
      EXPECT_EQ(got.grid, want.grid) << where;
    }
  }
  EXPECT_GT(failed, 150u);
  EXPECT_GT(in_segments, 50u);
}

TEST(ParallelDecode, ZeroThreadsIsEveryCore) {
  EXPECT_GE(default_decode_threads(), 1u);
  const std::vector<uint8_t> s = multi_segment_stream(5, 1);
  MemoryByteSource src(s.data(), s.size());
  CallLog log;
  EXPECT_TRUE(decode_stream_parallel(src, log, 0).ok());
  EXPECT_EQ(log.calls, run(s, 0).calls);
}

}  // namespace
}  // namespace famc
