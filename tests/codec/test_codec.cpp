// The codec library against the encoder: decode_animation returns the encoder's reconstruction in
// the user's vertex order (and output_bytes the golden decoder's coded-order output), read_stream_info's
// byte counts add up, every truncation and trailing byte is reported and placed, with the frames
// before it kept, and FileByteSource hands out a file's bytes exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "codec/codec.h"
#include "codec/file_byte_source.h"
#include "codec_util.h"
#include "enc/encoder.h"
#include "synthetic.h"
#include "test_seed.h"

namespace fs = std::filesystem;

namespace famc {
namespace {

EncodeResult encode_sheet(bool reorder) {
  EncoderConfig config;
  config.segment_frames = 4;
  config.clusters = 3;
  config.reorder_vertices = reorder;
  return encode_animation(test::synthetic_animation(10, 5, 9), config);
}

Status decode_bytes(const std::vector<uint8_t>& bytes, DecodedAnimation& out, unsigned threads = 1) {
  MemoryByteSource src(bytes.data(), bytes.size());
  return decode_animation(src, out, threads);
}

Status info_of(const std::vector<uint8_t>& bytes, StreamInfo& info) {
  MemoryByteSource src(bytes.data(), bytes.size());
  return read_stream_info(src, info);
}

TEST(DecodeAnimation, EqualsTheEncodersReconstructionInUserOrder) {
  const AnimatedMesh input = test::synthetic_animation(10, 5, 9);
  for (const bool reorder : {false, true}) {
    const EncodeResult r = encode_sheet(reorder);
    DecodedAnimation d;
    ASSERT_TRUE(decode_bytes(r.stream, d).ok()) << "reorder " << reorder;
    EXPECT_EQ(d.grid, r.reconstruction) << "reorder " << reorder;
    EXPECT_EQ(d.header.num_vertices, input.num_vertices);
    EXPECT_EQ(d.header.num_p_frames, input.frames.size() - 1);
    EXPECT_EQ(d.mesh.num_vertices, input.num_vertices);
    EXPECT_EQ(d.mesh.triangles, input.triangles) << "reorder " << reorder;
    ASSERT_EQ(d.mesh.frames.size(), d.grid.size());
    for (size_t f = 0; f < d.grid.size(); ++f)
      for (size_t v = 0; v < d.grid[f].size(); ++v) {
        EXPECT_EQ(d.mesh.frames[f][v], grid_position_to_float(d.header, d.grid[f][v]));
      }
  }
}

TEST(ReadStreamInfo, ByteCountsAddUpToTheStream) {
  const EncodeResult r = encode_sheet(false);
  StreamInfo info;
  ASSERT_TRUE(info_of(r.stream, info).ok());
  EXPECT_EQ(info.total_bytes, r.stream.size());
  ASSERT_EQ(info.segment_bytes.size(), 2u);  // 8 P frames, 4 per segment
  uint64_t sum = kStreamHeaderBytes + 4 * (2 + info.segment_bytes.size()) + info.imesh_bytes + info.skinning_bytes;
  for (uint32_t bytes : info.segment_bytes) sum += bytes;
  EXPECT_EQ(sum, r.stream.size());

  // The encoder's statistics count each section with its 4-byte byte count.
  EXPECT_EQ(r.stats.header_bytes, kStreamHeaderBytes);
  EXPECT_EQ(r.stats.imesh_bytes, 4 + uint64_t{info.imesh_bytes});
  EXPECT_EQ(r.stats.skinning_bytes, 4 + uint64_t{info.skinning_bytes});
  EXPECT_EQ(r.stats.segment_bytes, sum - r.stats.header_bytes - r.stats.imesh_bytes - r.stats.skinning_bytes);
}

// Every prefix of a stream fails, and keeps exactly the frames of the sections that are whole in it
// (the I mesh, then each segment), with the damage placed in the first section that is not: both
// derived here from the byte counts of the whole stream. The same with the segments decoded on 2 and
// 3 threads (which read sections ahead of the frames they hand over).
TEST(Truncation, EveryPrefixFailsAndKeepsTheWholeSectionsBeforeIt) {
  const EncodeResult r = encode_sheet(true);
  StreamInfo whole;
  ASSERT_TRUE(info_of(r.stream, whole).ok());
  // Section i: its start (the byte count) and its end.
  std::vector<uint64_t> starts = {0, kStreamHeaderBytes, whole.skinning_offset};
  starts.insert(starts.end(), whole.segment_offsets.begin(), whole.segment_offsets.end());
  std::vector<uint64_t> ends(starts.begin() + 1, starts.end());
  ends.push_back(r.stream.size());
  const uint32_t S = r.header.segment_frames;
  for (size_t size = 0; size < r.stream.size(); ++size) {
    const std::vector<uint8_t> prefix(r.stream.begin(), r.stream.begin() + static_cast<std::ptrdiff_t>(size));
    StreamInfo info;
    EXPECT_EQ(info_of(prefix, info).code, StatusCode::truncated) << size << " bytes";
    EXPECT_EQ(info.total_bytes, size);
    size_t damaged = 0;  // the first section not whole in the prefix
    while (ends[damaged] <= size) ++damaged;
    const size_t whole_segments = damaged > 3 ? damaged - 3 : 0;
    const size_t frames = damaged >= 2 ? 1 + std::min<size_t>(whole_segments * S, r.header.num_p_frames) : 0;
    for (unsigned threads : {1u, 2u, 3u}) {
      DecodedAnimation d;
      EXPECT_EQ(decode_bytes(prefix, d, threads).code, StatusCode::truncated) << size << " bytes, " << threads << " threads";
      ASSERT_EQ(d.grid.size(), frames) << size << " bytes, " << threads << " threads";
      EXPECT_EQ(d.mesh.frames.size(), frames) << size << " bytes, " << threads << " threads";
      EXPECT_EQ(d.segments, whole_segments) << size << " bytes, " << threads << " threads";
      for (size_t f = 0; f < frames; ++f)
        EXPECT_EQ(d.grid[f], r.reconstruction[f]) << size << " bytes, " << threads << " threads, frame " << f;
      for (const StreamDamage& damage : {d.damage, info.damage}) {
        EXPECT_EQ(static_cast<size_t>(damage.part), std::min<size_t>(damaged, 3)) << size << " bytes, " << threads << " threads";
        EXPECT_EQ(damage.part_offset, starts[damaged]) << size << " bytes, " << threads << " threads";
        if (damaged >= 3) {
          EXPECT_EQ(damage.segment, damaged - 3) << size << " bytes, " << threads << " threads";
        }
        EXPECT_EQ(damage.stop_offset, size) << size << " bytes, " << threads << " threads";
      }
    }
  }
}

TEST(Truncation, TrailingByteIsCorrupt) {
  std::vector<uint8_t> stream = encode_sheet(false).stream;
  stream.push_back(0);
  StreamInfo info;
  EXPECT_EQ(info_of(stream, info).code, StatusCode::corrupt);
  EXPECT_EQ(info.damage.part, StreamPart::trailer);
  EXPECT_EQ(info.damage.part_offset, stream.size() - 1);
  for (unsigned threads : {1u, 2u, 3u}) {
    DecodedAnimation d;
    EXPECT_EQ(decode_bytes(stream, d, threads).code, StatusCode::corrupt) << threads << " threads";
    EXPECT_EQ(d.damage.part, StreamPart::trailer) << threads << " threads";
    EXPECT_EQ(d.damage.part_offset, stream.size() - 1) << threads << " threads";
    EXPECT_EQ(d.damage.stop_offset, stream.size()) << threads << " threads";
    EXPECT_EQ(d.grid.size(), 9u) << threads << " threads";  // every frame decoded before the stray byte
  }
}

TEST(OutputBytes, IsTheConformanceLayoutInCodedOrder) {
  const EncodeResult r = encode_sheet(true);
  DecodedAnimation d;
  ASSERT_TRUE(decode_bytes(r.stream, d).ok());
  test::GridCollector g;  // the golden decoder's own coded-order output
  ASSERT_TRUE(test::decode_grid(r.stream, g).ok());
  EXPECT_EQ(output_bytes(d), test::output_bytes(g.coded));
  EXPECT_EQ(d.coded_to_original, g.order);
}

TEST(FileByteSource, HandsOutEveryByteAcrossBufferRefills) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  std::vector<uint8_t> bytes(200000);  // three 64 KiB refills and a partial one
  for (uint8_t& b : bytes) b = static_cast<uint8_t>(rng());
  const fs::path path = fs::temp_directory_path() / ("famc_test_codec_" + std::to_string(rng()));
  {
    std::FILE* file = std::fopen(path.string().c_str(), "wb");
    ASSERT_NE(file, nullptr);
    ASSERT_EQ(std::fwrite(bytes.data(), 1, bytes.size(), file), bytes.size());
    ASSERT_EQ(std::fclose(file), 0);
  }
  FileByteSource src(path.string());
  EXPECT_TRUE(src.error().empty()) << src.error();
  std::vector<uint8_t> read;
  uint8_t byte = 0;
  while (src.next_byte(byte)) read.push_back(byte);
  EXPECT_EQ(read, bytes) << test::seed_note(seed);
  EXPECT_EQ(src.position(), bytes.size());
  EXPECT_FALSE(src.next_byte(byte));  // stays at the end
  EXPECT_TRUE(src.error().empty()) << src.error();
  fs::remove(path);
}

TEST(FileByteSource, MissingFileIsAnErrorNotAnEmptyStream) {
  FileByteSource src((fs::temp_directory_path() / "famc_test_codec_no_such_file").string());
  uint8_t byte = 0;
  EXPECT_FALSE(src.next_byte(byte));
  EXPECT_NE(src.error().find("cannot open"), std::string::npos) << src.error();
}

}  // namespace
}  // namespace famc
