// The golden decoder's memory under a cap. Each stream is decoded in a child process (this program run
// again with --capped-decode) whose address space is limited (RLIMIT_AS) to what it holds before
// decoding plus a budget taken from
// docs/bitstream.md, "Decoder memory", for the stream's header; an allocation beyond the budget fails
// (std::bad_alloc, the child exits with kOutOfMemory) and so does the test. The peak resident size of
// every decode is printed.
//
//  - streams at the profile limits that end early (a header declaring 2^20 vertices, 2^21 triangles,
//    2^20 frames; a 41-byte stream declaring 2^18 frames) cost what they hold, a few MiB;
//  - a valid stream of 2^17 vertices stays within the bound including one segment's output;
//  - a valid stream of 2^16 P frames needs no more than one of 64: nothing grows with F;
//  - the segment-parallel decode (codec/parallel_decode.h) holds at most one segment per thread: its
//    peak grows by about one segment per thread, and not with the number of segments.
//
// Not under AddressSanitizer (its shadow memory is reserved address space).
#include <gtest/gtest.h>
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <cstring>
#include <fstream>
#include <new>
#include <string>
#include <system_error>
#include <vector>

#include "codec/parallel_decode.h"
#include "common/byte_source.h"
#include "common/stream_format.h"
#include "dec/decoder.h"
#include "vectors/stress.h"
#include "test_corpus.h"

#if defined(__SANITIZE_ADDRESS__)
#define FAMC_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FAMC_ASAN 1
#endif
#endif

namespace famc {
namespace {

constexpr int kOutOfMemory = 99;
constexpr uint64_t kMiB = uint64_t{1} << 20;

// docs/bitstream.md "Decoder memory", the C model column, in bytes: the stream-wide state (I mesh
// positions 6 V, permutation and its map 5 V, cluster and its copy 5 V, eta V, neighbour weights up to
// 8 per vertex as per-vertex lists, 16 V plus a 48-byte list header, and their flat copy 32 V;
// triangles 12 T) ...
uint64_t stream_wide_bound(const StreamHeader& h) {
  return uint64_t{h.num_vertices} * (6 + 5 + 5 + 1 + 16 + 48 + 32) + uint64_t{h.num_triangles} * 12;
}
// ... and a segment: its output 6 n V, the motion 8 x 12 K n (K <= 64), the history and residual
// buffers (under 1 MiB).
uint64_t segment_bound(const StreamHeader& h) {
  const uint64_t n = h.num_p_frames < h.segment_frames ? h.num_p_frames : h.segment_frames;
  return 6 * n * h.num_vertices + 8 * 12 * 64 * n + kMiB;
}
// What the allocator and the code around the decoder add on top: fixed.
constexpr uint64_t kSlack = 16 * kMiB;

// A field of /proc/self/status, in bytes.
uint64_t proc_status_bytes(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const size_t n = std::strlen(field);
  while (std::getline(in, line))
    if (line.compare(0, n, field) == 0 && line.size() > n && line[n] == ':') return std::stoull(line.substr(n + 1)) * 1024;
  return 0;
}

// The child: a fresh process image (so that no freed heap of the test is reused), which reads the
// stream, caps its address space at its current size plus `budget`, decodes (with decode_stream, or
// with decode_stream_parallel on `threads` threads), prints the growth of its peak resident size and
// exits with the status code (or kOutOfMemory). One malloc arena for every thread: glibc would reserve
// 64 MiB of address space for each thread's own.
int capped_decode_main(const char* path, uint64_t budget, unsigned threads) {
  const std::vector<uint8_t> stream = test::read_file(path);
  mallopt(M_ARENA_MAX, 1);
  const uint64_t rss_before = proc_status_bytes("VmRSS");
  const uint64_t cap = proc_status_bytes("VmSize") + budget;
  const rlimit lim{cap, cap};
  if (setrlimit(RLIMIT_AS, &lim) != 0) return 98;
  int code;
  try {
    MemoryByteSource src(stream.data(), stream.size());
    DecoderSink sink;
    code = static_cast<int>((threads ? decode_stream_parallel(src, sink, threads) : decode_stream(src, sink)).code);
  } catch (const std::bad_alloc&) {
    code = kOutOfMemory;
  } catch (const std::system_error&) {  // a thread could not be created within the cap
    code = kOutOfMemory;
  }
  std::printf("%llu\n", static_cast<unsigned long long>((proc_status_bytes("VmHWM") - rss_before) / 1024));
  return code;
}

struct CappedRun {
  bool exited = false;
  int exit_code = -1;       // the StatusCode, or kOutOfMemory
  uint64_t peak_kib = 0;    // growth of the peak resident size during the decode
};

CappedRun decode_capped(const std::vector<uint8_t>& stream, uint64_t budget, unsigned threads = 0) {
  CappedRun r;
  const std::string path = testing::TempDir() + "famc_memory_cap_" + std::to_string(getpid()) + ".famc";
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(stream.data()), static_cast<std::streamsize>(stream.size()));
  }
  const std::string cmd = "/proc/" + std::to_string(getpid()) + "/exe --capped-decode " + path + " " +
                          std::to_string(budget) + " " + std::to_string(threads);
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  unsigned long long kib = 0;
  if (std::fscanf(p, "%llu", &kib) == 1) r.peak_kib = kib;
  const int status = pclose(p);
  std::remove(path.c_str());
  r.exited = WIFEXITED(status);
  r.exit_code = r.exited ? WEXITSTATUS(status) : -1;
  return r;
}

std::vector<uint8_t> header_only(uint32_t V, uint32_t T, uint32_t F) {
  StreamHeader h;
  h.num_vertices = V, h.num_triangles = T, h.num_p_frames = F;
  std::vector<uint8_t> s;
  write_stream_header(h, s);
  return s;
}

StreamHeader parse(const std::vector<uint8_t>& s) {
  MemoryByteSource src(s.data(), s.size());
  StreamHeader h;
  EXPECT_TRUE(read_stream_header(src, h).ok());
  return h;
}

// Decodes under the cap; `want` ok: must decode, else must fail with some error (not out of memory).
CappedRun expect_within(const char* what, const std::vector<uint8_t>& s, uint64_t budget, bool want_ok,
                        unsigned threads = 0) {
  const CappedRun r = decode_capped(s, budget, threads);
  EXPECT_TRUE(r.exited) << what << ": the decoder crashed";
  EXPECT_NE(r.exit_code, kOutOfMemory) << what << ": an allocation beyond " << budget / kMiB << " MiB";
  if (want_ok) {
    EXPECT_EQ(r.exit_code, 0) << what;
  } else {
    EXPECT_NE(r.exit_code, 0) << what;
  }
  std::printf("[ result   ] %-52s %-10s peak RSS +%6.1f MiB, cap +%llu MiB\n", what,
              r.exit_code == kOutOfMemory ? "OOM" : status_code_name(static_cast<StatusCode>(r.exit_code)),
              static_cast<double>(r.peak_kib) / 1024.0, static_cast<unsigned long long>(budget / kMiB));
  return r;
}

class DecoderMemory : public testing::Test {
 protected:
  void SetUp() override {
#ifdef FAMC_ASAN
    GTEST_SKIP() << "address-space caps do not apply under AddressSanitizer";
#endif
  }
};

TEST_F(DecoderMemory, TheCapIsEnforced) {
  // The harness itself: a budget far below what a valid stream of 2^17 vertices needs fails.
  vectors::StressSpec spec;
  spec.vertices = 1u << 17, spec.triangles = 0, spec.p_frames = 8, spec.segment_frames = 8, spec.clusters = 1;
  spec.rows = vectors::StressSpec::Rows::empty, spec.motion_rows = vectors::StressSpec::Rows::empty;
  const std::vector<uint8_t> s = vectors::generate_stress_vector(spec).stream;
  const CappedRun r = decode_capped(s, 2 * kMiB);
  ASSERT_TRUE(r.exited);
  EXPECT_EQ(r.exit_code, kOutOfMemory);
  EXPECT_EQ(decode_capped(s, 64 * kMiB).exit_code, 0) << "within a sufficient budget it decodes";
}

TEST_F(DecoderMemory, StreamsAtTheProfileLimitsThatEndEarlyCostWhatTheyHold) {
  // The I mesh arrays grow with the elements decoded: a stream that declares the profile's maxima
  // (a stream-wide state of ~150 MiB) but ends within its first KiB stays within a few MiB.
  const uint32_t V = profile::kMaxVertices, T = profile::kMaxTriangles, F = profile::kMaxFrames;
  std::vector<uint8_t> s = header_only(V, T, F);
  const uint64_t budget = 8 * kMiB;
  expect_within("header at the limits, nothing after it", s, budget, false);
  std::vector<uint8_t> lying = s;
  for (uint8_t b : {uint8_t{0xf0}, uint8_t{0xff}, uint8_t{0xff}, uint8_t{0xff}}) lying.push_back(b);  // I mesh of 4 GiB, 1 KiB present
  for (int i = 0; i < 1024; ++i) lying.push_back(static_cast<uint8_t>(i * 37));
  expect_within("I mesh byte count far past the end of the data", lying, budget, false);
  std::vector<uint8_t> zeros = s;
  for (uint8_t b : {uint8_t{0x00}, uint8_t{0x01}, uint8_t{0x00}, uint8_t{0x00}}) zeros.push_back(b);  // 256 zero bytes of I mesh
  zeros.resize(zeros.size() + 256, 0);
  expect_within("256 zero bytes for 2^20 vertices", zeros, budget, false);
  // fuzz_hls_differential's 41-byte stream: V = 2815, T = 11, 262656 P frames, cut in the I mesh.
  const std::vector<uint8_t> h7 = {0x46, 0x41, 0x4d, 0x43, 0x01, 0x03, 0x04, 0x03, 0x02, 0x04, 0x00, 0x00, 0xff, 0x0a,
                                   0x00, 0x00, 0x00, 0x0b, 0x00, 0x00, 0x00, 0x02, 0x04, 0x00, 0x00, 0x0a, 0x00, 0x00,
                                   0x00, 0x0b, 0x00, 0x00, 0x00, 0xfb, 0x3d, 0x0c, 0x41, 0x67, 0x56, 0x7d, 0x09};
  expect_within("41 bytes declaring 262656 frames", h7, budget, false);
}

TEST_F(DecoderMemory, AValidStreamOfTwoToTheSeventeenVerticesStaysWithinTheBound) {
  vectors::StressSpec spec;
  spec.vertices = 1u << 17, spec.triangles = 1u << 17, spec.p_frames = 64, spec.segment_frames = 64, spec.clusters = 4;
  spec.rows = vectors::StressSpec::Rows::small, spec.motion_rows = vectors::StressSpec::Rows::small;
  const std::vector<uint8_t> s = vectors::generate_stress_vector(spec).stream;
  const StreamHeader h = parse(s);
  expect_within("V = 2^17, T = 2^17, one segment of 64 frames", s, stream_wide_bound(h) + segment_bound(h) + kSlack,
                true);
}

TEST_F(DecoderMemory, NothingGrowsWithTheNumberOfFrames) {
  vectors::StressSpec spec;
  spec.vertices = 64, spec.triangles = 64, spec.segment_frames = 64, spec.clusters = 2;
  spec.rows = vectors::StressSpec::Rows::small, spec.motion_rows = vectors::StressSpec::Rows::small;
  spec.p_frames = 64;
  const std::vector<uint8_t> one = vectors::generate_stress_vector(spec).stream;
  spec.p_frames = 1u << 16;
  const std::vector<uint8_t> many = vectors::generate_stress_vector(spec).stream;
  const StreamHeader h = parse(many);
  const uint64_t budget = stream_wide_bound(h) + segment_bound(h) + kSlack;
  const CappedRun a = expect_within("V = 64, 64 P frames", one, budget, true);
  const CappedRun b = expect_within("V = 64, 65536 P frames (1024 segments)", many, budget, true);
  // The stream itself is read into memory by the child before the cap (7 MB here): not counted.
  EXPECT_LE(b.peak_kib, a.peak_kib + 1024) << "peak RSS grows with F";
}

// Each worker thread reserves a stack (8 MiB of address space, a few pages resident) besides its segment.
constexpr uint64_t kThreadStack = 8 * kMiB;

TEST_F(DecoderMemory, TheSegmentParallelDecodeHoldsOneSegmentPerThread) {
  vectors::StressSpec spec;
  spec.vertices = 1u << 14, spec.triangles = 0, spec.segment_frames = 16, spec.clusters = 4;
  spec.rows = vectors::StressSpec::Rows::small, spec.motion_rows = vectors::StressSpec::Rows::small;
  spec.p_frames = 16 * 8;  // 8 segments
  const std::vector<uint8_t> s = vectors::generate_stress_vector(spec).stream;
  const StreamHeader h = parse(s);
  // A segment in flight: its output and state (segment_bound) and its bytes (at most the stream).
  const uint64_t per_segment = segment_bound(h) + s.size();
  std::vector<CappedRun> runs;
  for (unsigned threads : {0u, 1u, 2u, 4u}) {
    const unsigned held = threads ? threads : 1;
    const std::string what = "V = 2^14, 8 segments of 16 frames, " +
                             (threads ? std::to_string(threads) + " thread(s)" : std::string("decode_stream"));
    runs.push_back(expect_within(what.c_str(), s, stream_wide_bound(h) + held * (per_segment + kThreadStack) + kSlack,
                                 true, threads));
  }
  // The peak grows by at most one segment per further thread (decode_stream is the baseline).
  for (size_t i = 1; i < runs.size(); ++i) {
    const unsigned threads = i == 1 ? 1 : i == 2 ? 2 : 4;
    EXPECT_LE(runs[i].peak_kib * 1024, runs[0].peak_kib * 1024 + threads * per_segment + kMiB) << threads << " threads";
  }
  // ... and not with the number of segments.
  spec.p_frames = 16 * 32;
  const std::vector<uint8_t> longer = vectors::generate_stress_vector(spec).stream;
  const CappedRun many = expect_within("V = 2^14, 32 segments of 16 frames, 2 threads", longer,
                                       stream_wide_bound(h) + 2 * (per_segment + kThreadStack) + kSlack, true, 2);
  // The same bound holds (which segments are in flight together varies with the scheduling, so the
  // two peaks are not compared with each other).
  EXPECT_LE(many.peak_kib * 1024, runs[0].peak_kib * 1024 + 2 * per_segment + kMiB) << "4x the segments, 2 threads";
}

}  // namespace
}  // namespace famc

int main(int argc, char** argv) {
  if (argc == 5 && std::strcmp(argv[1], "--capped-decode") == 0)
    return famc::capped_decode_main(argv[2], std::strtoull(argv[3], nullptr, 10),
                                    static_cast<unsigned>(std::strtoul(argv[4], nullptr, 10)));
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
