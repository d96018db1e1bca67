// The reference stream reader against the reference decoder's own output (docs/mpeg_reference.md, "The
// reference corpus").
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "mpeg/ref_reconstruct.h"
#include "mpeg/ref_stream.h"
#include "mpeg/ref_writer.h"
#include "mpeg/vrml_key_frame.h"
#include "test_seed.h"

namespace famc::mpeg {
namespace {

namespace fs = std::filesystem;
const std::string kDir = FAMC_MPEG_REF_DIR;

std::vector<uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("famc_test_mpeg_" + std::to_string(::getpid()) + "_" + name)).string();
}

int run(const std::string& command, std::string* out = nullptr) {
  const std::string file = temp_path("out.txt");
  const int rc = std::system((command + " >" + file + " 2>&1").c_str());
  if (out) {
    const std::vector<uint8_t> b = read_file(file);
    out->assign(b.begin(), b.end());
  }
  fs::remove(file);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::vector<float> floats(const std::vector<uint8_t>& bytes) {
  std::vector<float> f(bytes.size() / sizeof(float));
  std::memcpy(f.data(), bytes.data(), f.size() * sizeof(float));
  return f;
}

struct Vector {
  std::string name;
  std::vector<uint8_t> stream;
  std::string key_file;  // the key frame's VRML file (a whole mesh's: unpacked into the temp folder)
  KeyFrame key;
  std::vector<float> ref;  // the reference decoder's output
};

// The unpacked key frames, removed when the program ends.
struct TempFiles {
  std::vector<std::string> paths;
  ~TempFiles() {
    for (const std::string& p : paths) fs::remove(p);
  }
};

// Every stream of ref_streams/, with its key frame (NAME_key.wrl, or NAME_key.wrl.xz for a whole
// mesh) and the reference decoder's output (xz).
const std::vector<Vector>& vectors() {
  static TempFiles unpacked;
  static const std::vector<Vector> all = [] {
    std::vector<Vector> v;
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(kDir))
      if (e.path().extension() == ".mp4") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    for (const std::string& n : names) {
      Vector x;
      x.name = n;
      x.stream = read_file(kDir + "/" + n + ".mp4");
      x.key_file = kDir + "/" + n + "_key.wrl";
      if (!fs::exists(x.key_file)) {
        x.key_file = temp_path(n + "_key.wrl");
        unpacked.paths.push_back(x.key_file);
        EXPECT_EQ(std::system(("xz -dc '" + kDir + "/" + n + "_key.wrl.xz' > '" + x.key_file + "'").c_str()), 0);
      }
      std::string error;
      EXPECT_TRUE(read_vrml_key_frame(x.key_file, x.key, error)) << error;
      const std::string raw = temp_path(n + ".f32");
      EXPECT_EQ(std::system(("xz -dc '" + kDir + "/" + n + "_ref.f32.xz' > '" + raw + "'").c_str()), 0);
      x.ref = floats(read_file(raw));
      fs::remove(raw);
      v.push_back(std::move(x));
    }
    return v;
  }();
  return all;
}

struct Diff {
  double max_abs = 0;
  size_t at = 0, differing = 0;
};
Diff compare(const std::vector<float>& got, const std::vector<float>& want) {
  Diff d;
  for (size_t i = 0; i < std::min(got.size(), want.size()); ++i) {
    const double e = std::fabs(double{got[i]} - double{want[i]});
    if (got[i] != want[i]) ++d.differing;
    if (e > d.max_abs || std::isnan(e)) d.max_abs = std::isnan(e) ? INFINITY : e, d.at = i;
  }
  return d;
}

std::string where(const Vector& v, size_t i) {
  const size_t V = v.key.num_vertices();
  return "frame " + std::to_string(i / (3 * V)) + " vertex " + std::to_string(i / 3 % V) + " axis " +
         std::to_string(i % 3);
}

TEST(MpegRef, TheCorpusIsThere) {
  ASSERT_GE(vectors().size(), 4u) << "ref_streams/ holds the reference streams";
  size_t aus = 0, clustered = 0, lifting = 0, vertices = 0;
  for (const Vector& v : vectors()) {
    RefStream s;
    ASSERT_TRUE(decode_ref_stream(v.stream.data(), v.stream.size(), v.key.num_vertices(), s).ok()) << v.name;
    aus = std::max(aus, s.aus.size());
    vertices = std::max(vertices, size_t{v.key.num_vertices()});
    clustered += s.aus[0].clusters > 1;
    lifting += s.aus[0].transform() == static_cast<uint8_t>(RefTransform::lifting);
  }
  EXPECT_GE(aus, 2u) << "no stream of several AUs";
  EXPECT_GE(clustered, 1u) << "no stream with a partition";
  EXPECT_GE(lifting, 1u) << "no stream of the lifting mode";
  EXPECT_GE(vertices, 2000u) << "no stream of a whole mesh of the shared sequences";
}

// --reconstruction reference: within 1e-5 of the key frame's bounding-box diagonal on every frame,
// vertex and axis (on g++/x86-64 every float is equal; the count of differing floats is reported).
TEST(MpegRef, ReferenceReconstructionIsTheReferenceDecodersOutput) {
  for (const Vector& v : vectors()) {
    RefStream s;
    const RefStatus st = decode_ref_stream(v.stream.data(), v.stream.size(), v.key.num_vertices(), s);
    ASSERT_TRUE(st.ok()) << v.name << ": " << st.message << " at byte " << st.offset;
    std::vector<float> xyz;
    reconstruct_ref_stream(s, v.key, RefReconstruction::reference, xyz);
    ASSERT_EQ(xyz.size(), v.ref.size()) << v.name << ": frames or vertices differ from the reference decoder's";
    const Diff d = compare(xyz, v.ref);
    EXPECT_LE(d.max_abs, 1e-5 * v.key.bbox_diagonal())
        << v.name << ": " << where(v, d.at) << ": famc " << xyz[d.at] << ", reference " << v.ref[d.at];
    std::printf("%-16s reference mode: max |diff| %.3g, %zu of %zu floats differ\n", v.name.c_str(), d.max_abs,
                d.differing, xyz.size());
  }
}

// The fixed-point mode's bound (docs/mpeg_reference.md): 16 ulps of float at the largest coordinate
// magnitude of the output (the reference's own float rounding is what separates the two).
TEST(MpegRef, FixedReconstructionIsWithinItsBound) {
  for (const Vector& v : vectors()) {
    RefStream s;
    ASSERT_TRUE(decode_ref_stream(v.stream.data(), v.stream.size(), v.key.num_vertices(), s).ok()) << v.name;
    std::vector<float> xyz;
    reconstruct_ref_stream(s, v.key, RefReconstruction::fixed, xyz);
    ASSERT_EQ(xyz.size(), v.ref.size()) << v.name;
    float mag = 0;
    for (float f : v.ref) mag = std::max(mag, std::fabs(f));
    const double ulp = std::ldexp(1.0, std::ilogb(mag) - 23);
    const Diff d = compare(xyz, v.ref);
    EXPECT_LE(d.max_abs, 16 * ulp) << v.name << ": " << where(v, d.at) << ": famc " << xyz[d.at] << ", reference "
                                   << v.ref[d.at];
    std::printf("%-16s fixed mode: max |diff| %.3g = %.2f ulp(%g)\n", v.name.c_str(), d.max_abs, d.max_abs / ulp,
                double{mag});
  }
}

// The syntax seen by a sink: every section ends with its terminating bin, and the elements agree
// with the decoded structure.
class CountingSink : public RefSyntaxSink {
 public:
  void element(uint64_t bit, const std::string& name, int64_t value) override {
    EXPECT_GE(bit, last_bit) << name;  // bit positions never go back
    last_bit = bit;
    if (name.size() > 15 && name.compare(name.size() - 15, 15, ".end_of_section") == 0) {
      ++sections;
      EXPECT_EQ(value, 1) << name;
    }
    if (name == "partition.K") ks.push_back(value);
    if (name.rfind("coords", 0) == 0 && name.find("sign[") != std::string::npos)
      ++coord_signs;
  }
  bool wants_bins() const override { return true; }
  void bin(uint64_t, const ContextModel*, int, uint16_t range, uint16_t offset) override {
    ++bins;
    EXPECT_TRUE(range >= 256 && range <= 510 && offset < range);
  }
  uint64_t last_bit = 0, sections = 0, coord_signs = 0, bins = 0;
  std::vector<int64_t> ks;
};

TEST(MpegRef, SyntaxTrace) {
  for (const Vector& v : vectors()) {
    CountingSink sink;
    RefStream s;
    ASSERT_TRUE(decode_ref_stream(v.stream.data(), v.stream.size(), v.key.num_vertices(), s, &sink).ok()) << v.name;
    uint64_t sections = 0;
    for (const AccessUnit& au : s.aus) {
      sections += 2 + au.global_motion.band.size() + au.affine.band.size() + au.coords.band.size();
      EXPECT_EQ(au.partition.size(), v.key.num_vertices());
    }
    EXPECT_EQ(sink.sections, sections) << v.name;
    ASSERT_EQ(sink.ks.size(), s.aus.size()) << v.name;
    for (size_t i = 0; i < s.aus.size(); ++i) EXPECT_EQ(sink.ks[i], s.aus[i].clusters) << v.name;
    EXPECT_GT(sink.bins, 8 * v.stream.size() / 2) << v.name;
    EXPECT_GT(sink.coord_signs, 0u) << v.name;
  }
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  size_t at = 0;
  for (size_t nl; (nl = text.find('\n', at)) != std::string::npos; at = nl + 1) out.push_back(text.substr(at, nl - at));
  return out;
}

// famc trace against the instrumented reference decoder's trace (NAME_ref_trace.txt.xz): the same
// elements, values and bit positions, line by line.
TEST(MpegRef, TraceIsTheReferenceDecodersTrace) {
  for (const Vector& v : vectors()) {
    const std::string want_file = temp_path(v.name + "_ref_trace.txt"), got_file = temp_path(v.name + "_trace.txt");
    ASSERT_EQ(std::system(("xz -dc '" + kDir + "/" + v.name + "_ref_trace.txt.xz' > '" + want_file + "'").c_str()), 0);
    std::string out;
    ASSERT_EQ(run(std::string(FAMC_CLI) + " trace " + kDir + "/" + v.name + ".mp4 --key-frame " + v.key_file + " -o " +
                      got_file, &out),
              0)
        << out;
    const std::vector<uint8_t> w = read_file(want_file), g = read_file(got_file);
    std::vector<std::string> want = lines(std::string(w.begin(), w.end())), got = lines(std::string(g.begin(), g.end()));
    fs::remove(want_file);
    fs::remove(got_file);
    ASSERT_FALSE(got.empty());
    got.erase(got.begin());  // famc's header line
    ASSERT_GT(want.size(), 1000u) << v.name;
    for (size_t i = 0; i < std::min(want.size(), got.size()); ++i)
      ASSERT_EQ(got[i], want[i]) << v.name << ": element " << i << " differs (famc, then the reference)";
    EXPECT_EQ(got.size(), want.size()) << v.name;
  }
}

// Cuts of every stream (the first 128 bytes one by one, then every 41st) and random bit flips: a
// clean status or a clean error, never a crash (the test runs under ASan in CI).
TEST(MpegRef, TruncatedStreamsFailCleanly) {
  for (const Vector& v : vectors())
    for (size_t n = 0; n < v.stream.size(); n += n < 128 ? 1 : 41) {
      RefStream s;
      const RefStatus st = decode_ref_stream(v.stream.data(), n, v.key.num_vertices(), s);
      ASSERT_FALSE(st.ok()) << v.name << " cut at " << n << " bytes decoded";
      EXPECT_TRUE(st.code == StatusCode::truncated || st.code == StatusCode::corrupt)
          << v.name << " cut at " << n << ": " << st.message;
      EXPECT_LE(st.offset, n) << v.name << " cut at " << n;
    }
}

TEST(MpegRef, BitFlippedStreamsFailCleanly) {
  std::mt19937 rng(static_cast<uint32_t>(test::test_seed()));
  int decoded = 0, failed = 0;
  for (const Vector& v : vectors())
    for (int trial = 0; trial < 100; ++trial) {
      std::vector<uint8_t> bad = v.stream;
      const int flips = 1 + static_cast<int>(rng() % 3);
      for (int i = 0; i < flips; ++i) bad[rng() % bad.size()] ^= static_cast<uint8_t>(1u << (rng() % 8));
      RefStream s;
      const RefStatus st = decode_ref_stream(bad.data(), bad.size(), v.key.num_vertices(), s);
      if (!st.ok()) {
        ++failed;
        EXPECT_NE(std::string(st.message), "ok");
        continue;
      }
      ++decoded;  // a flip the syntax cannot see (a level, a float): the reconstructions must still run
      std::vector<float> xyz;
      reconstruct_ref_stream(s, v.key, RefReconstruction::reference, xyz);
      reconstruct_ref_stream(s, v.key, RefReconstruction::fixed, xyz);
      EXPECT_EQ(xyz.size(), v.ref.size());
    }
  std::printf("bit flips: %d decoded, %d refused\n", decoded, failed);
  EXPECT_GT(failed, 0);
}

// The quantisation error bound of a written AU: a coefficient is off by at most half a step
// (fMax / (2^nbits - 1)), an inverse DCT sample by sqrt(2F)/2 steps (every |basis| <= sqrt(2/F)); the
// control points' error moves a point of the cluster's box by at most 7 of theirs (P0, and P1..P3 - P0
// scaled by |p - o| / d <= 1); plus float rounding at the coordinates' magnitude.
double written_error_bound(const AccessUnit& au, float magnitude) {
  auto step = [](const ResidualBlock& b) {
    float m = 0;
    for (float f : b.fmax) m = std::max(m, f);
    return b.nbits ? double{m} / ((1 << b.nbits) - 1) : 0.0;
  };
  return std::sqrt(2.0 * au.frames()) / 2 * (step(au.global_motion) + step(au.coords) + 7 * step(au.affine)) +
         8 * std::ldexp(1.0, std::ilogb(magnitude) - 23);
}

// famc's writer of reference streams (the reference decoder reads them too: docs/mpeg_reference.md):
// the reference decoder's output of each corpus stream, written again (qCoord 12, AUs of 8 frames),
// decodes to it within the quantisation bound, and its trace covers every AU.
TEST(MpegRef, WrittenStreamsDecodeToTheirSource) {
  for (const Vector& v : vectors()) {
    const size_t V = v.key.num_vertices(), n = v.ref.size() / (3 * V);
    std::vector<std::vector<float>> frames(n);
    for (size_t f = 0; f < n; ++f) frames[f].assign(v.ref.begin() + f * 3 * V, v.ref.begin() + (f + 1) * 3 * V);
    RefWriterOptions o;
    o.frames_per_au = 8;
    o.coord_bits = 12;
    const std::vector<uint8_t> stream = write_ref_stream(v.key, frames, o);
    KeyFrame key;
    std::string error;
    ASSERT_TRUE(parse_vrml_key_frame(vrml_key_frame_text(v.key), "written", key, error)) << error;
    EXPECT_EQ(key.xyz, v.key.xyz) << "the written key frame does not read back as the same floats";
    RefStream s;
    CountingSink sink;
    const RefStatus st = decode_ref_stream(stream.data(), stream.size(), key.num_vertices(), s, &sink);
    ASSERT_TRUE(st.ok()) << v.name << ": " << st.message << " at byte " << st.offset;
    EXPECT_EQ(s.aus.size(), (n + 7) / 8) << v.name;
    EXPECT_EQ(sink.sections, 5 * s.aus.size()) << v.name;
    std::vector<float> xyz;
    reconstruct_ref_stream(s, key, RefReconstruction::reference, xyz);
    ASSERT_EQ(xyz.size(), v.ref.size()) << v.name;
    float magnitude = 0;
    for (float f : v.ref) magnitude = std::max(magnitude, std::fabs(f));
    double bound = 0;
    for (const AccessUnit& au : s.aus) bound = std::max(bound, written_error_bound(au, magnitude));
    const Diff d = compare(xyz, v.ref);
    EXPECT_LE(d.max_abs, bound) << v.name << ": " << where(v, d.at);
    std::printf("%-16s written: %zu bytes, max |diff| %.3g, bound %.3g\n", v.name.c_str(), stream.size(), d.max_abs,
                bound);
  }
}

TEST(MpegRef, KeyFrameReader) {
  KeyFrame k;
  std::string e;
  EXPECT_TRUE(parse_vrml_key_frame("#VRML V2.0 utf8\nCoordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] }\ncoordIndex [ 0, 1, 2, -1 ]",
                                   "t", k, e)) << e;
  EXPECT_EQ(k.num_vertices(), 3u);
  ASSERT_EQ(k.triangles.size(), 1u);
  EXPECT_FALSE(parse_vrml_key_frame("#VRML V2.0 utf8\nCoordinate { point [ 0 0 0, 1 0 0, 0 1 0, 1 1 0 ] }\n"
                                    "coordIndex [ 0, 1, 2, 3, -1 ]", "t", k, e));
  EXPECT_NE(e.find("a face of 4 vertices"), std::string::npos) << e;
  EXPECT_FALSE(parse_vrml_key_frame("#VRML V2.0 utf8\nCoordinate { point [ 0 0 0 ] }\ncoordIndex [ 0, 1, 2, -1 ]", "t", k, e));
  EXPECT_FALSE(parse_vrml_key_frame("solid x", "t", k, e));
  EXPECT_FALSE(parse_vrml_key_frame("#VRML V2.0 utf8\nCoordinate { point [ 0 0 nan ] }", "t", k, e));
}

// The command line: info, trace, decode in both modes, and the refusals.
TEST(MpegRef, CommandLine) {
  const Vector& v = vectors().back();
  const std::string famc = FAMC_CLI, stream = kDir + "/" + v.name + ".mp4", key = v.key_file;
  std::string out;
  EXPECT_EQ(run(famc + " info " + stream, &out), 0) << out;
  EXPECT_NE(out.find("transform DCT"), std::string::npos) << out;
  EXPECT_EQ(run(famc + " info --json " + stream + " --key-frame " + key, &out), 0) << out;
  EXPECT_NE(out.find("\"access_units\""), std::string::npos) << out;
  EXPECT_EQ(run(famc + " trace " + stream + " --key-frame " + key + " --bins", &out), 0);
  EXPECT_NE(out.find("partition.K"), std::string::npos);
  EXPECT_NE(out.find("bypass"), std::string::npos);
  EXPECT_EQ(run(famc + " trace " + stream, &out), 2) << "trace without a key frame";
  EXPECT_NE(out.find("--key-frame"), std::string::npos) << out;

  const std::string f32 = temp_path("out.f32");
  EXPECT_EQ(run(famc + " decode " + stream + " --key-frame " + key + " --reconstruction reference -o " + f32, &out), 0) << out;
  EXPECT_EQ(compare(floats(read_file(f32)), v.ref).max_abs, 0.0);
  EXPECT_EQ(floats(read_file(f32)).size(), v.ref.size());
  fs::remove(f32);
  const std::string objs = temp_path("objs");
  EXPECT_EQ(run(famc + " decode " + stream + " --key-frame " + key + " -o " + objs, &out), 0) << out;
  EXPECT_TRUE(fs::exists(objs + "/1.obj"));
  fs::remove_all(objs);

  // An unsupported feature in the mask byte (byte 9): exit 2, naming it.
  for (const auto& [mask, feature] : std::vector<std::pair<uint8_t, std::string>>{
           {0x13, "normals"}, {0x15, "colours"}, {0x09, "other attributes"}, {0x21, "layered decomposition"},
           {0x41, "DCT + layered decomposition"}}) {
    std::vector<uint8_t> bad = v.stream;
    bad[9] = mask;
    const std::string path = temp_path("bad.mp4");
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bad.data()), static_cast<std::streamsize>(bad.size()));
    EXPECT_EQ(run(famc + " decode " + path + " --key-frame " + key + " -o " + f32, &out), 2) << out;
    EXPECT_NE(out.find(feature), std::string::npos) << out;
    fs::remove(path);
  }
  // A truncated stream: exit 3, at a byte offset; nothing written.
  const std::string cut = temp_path("cut.mp4");
  std::ofstream(cut, std::ios::binary).write(reinterpret_cast<const char*>(v.stream.data()), 1000);
  EXPECT_EQ(run(famc + " decode " + cut + " --key-frame " + key + " -o " + f32, &out), 3) << out;
  EXPECT_NE(out.find("byte"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(f32));
  fs::remove(cut);

  // famc encode --format mpeg-ref: OBJ frames (the key frame, then the reference output) to a stream
  // and its key frame, decoded back within 10^-3 of the diagonal (this stream's coordinates are near
  // the origin, where the quantisation bound above is below it).
  const std::string frames = temp_path("frames"), mp4 = temp_path("enc.mp4"), wrl = temp_path("encFF.wrl");
  fs::create_directories(frames);
  const size_t V = v.key.num_vertices(), n = std::min<size_t>(9, v.ref.size() / (3 * V));
  for (size_t f = 0; f <= n; ++f) {
    std::ofstream obj(frames + "/" + std::to_string(f + 1) + ".obj");
    obj.precision(9);
    for (size_t i = 0; i < V; ++i)
      for (int c = 0; c < 3; ++c)
        obj << (c == 0 ? "v " : " ") << (f == 0 ? v.key.xyz[3 * i + c] : v.ref[((f - 1) * V + i) * 3 + c]) << (c == 2 ? "\n" : "");
    for (const auto& t : v.key.triangles) obj << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  EXPECT_EQ(run(famc + " encode " + frames + " -o " + mp4 + " --format mpeg-ref --bits 12 --segment 4", &out), 0) << out;
  EXPECT_NE(out.find("3 AUs"), std::string::npos) << out;
  EXPECT_EQ(run(famc + " decode " + mp4 + " --key-frame " + wrl + " --reconstruction reference -o " + f32, &out), 0) << out;
  const std::vector<float> back = floats(read_file(f32));
  ASSERT_EQ(back.size(), n * V * 3);
  EXPECT_LE(compare(back, std::vector<float>(v.ref.begin(), v.ref.begin() + static_cast<std::ptrdiff_t>(n * V * 3))).max_abs,
            1e-3 * v.key.bbox_diagonal());
  fs::remove_all(frames);
  fs::remove(mp4);
  fs::remove(wrl);
  fs::remove(f32);
}

}  // namespace
}  // namespace famc::mpeg
