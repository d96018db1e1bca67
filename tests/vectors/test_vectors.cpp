// The conformance suite in vectors/ (docs/conformance.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <nlohmann/json.hpp>
#include <string>

#include "codec_util.h"
#include "dec/decoder.h"
#include "md5.h"
#include "vectors/content.h"
#include "vectors/dumps.h"
#include "vectors/suite.h"
#include "vectors/trace.h"
#include "vectors/verify.h"

namespace famc {
namespace {
namespace fs = std::filesystem;
using vectors::read_file_bytes;

const std::string kDir = FAMC_VECTORS_DIR;

fs::path temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("famc_test_vectors_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

nlohmann::json manifest() {
  const std::vector<uint8_t> m = read_file_bytes(kDir + "/manifest.json");
  return nlohmann::json::parse(m.begin(), m.end());
}

// Every file under `a` and `b`, relative paths, except the folder's README.md.
std::vector<std::string> listing(const fs::path& root) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) {
      const std::string rel = fs::relative(e.path(), root).string();
      if (rel != "README.md") out.push_back(rel);
    }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Vectors, RegeneratingTheSuiteIsByteIdentical) {
  const fs::path out = temp_dir("regen");
  vectors::SuiteOptions o;
  o.out_dir = out.string();
  o.sources_dir = kDir + "/sources";
  vectors::generate_suite(o);
  const std::vector<std::string> want = listing(kDir), got = listing(out);
  ASSERT_EQ(got, want) << "the regenerated suite has other files than vectors/";
  int differ = 0;
  for (const std::string& f : want)
    if (read_file_bytes(kDir + "/" + f) != read_file_bytes((out / f).string())) {
      ADD_FAILURE() << f << " differs when regenerated (famc vectors --out vectors is not deterministic, or the "
                    << "suite was not regenerated after a change)";
      if (++differ > 10) break;
    }
  fs::remove_all(out);
}

TEST(Vectors, CuttingTheSourcesAgainIsByteIdentical) {
  if (!FAMC_DATA_READY) GTEST_SKIP() << "the shared sequences (../shared/data) are absent";
  const fs::path out = temp_dir("cut");
  for (const vectors::SourceCut& cut : vectors::source_cuts()) {
    vectors::write_source(vectors::cut_source(FAMC_DATA_DIR, cut), out.string(), cut.name);
    for (const char* ext : {".obj", ".pc2"})
      EXPECT_EQ(read_file_bytes((out / (cut.name + ext)).string()), read_file_bytes(kDir + "/sources/" + cut.name + ext))
          << cut.name << ext;
  }
  fs::remove_all(out);
}

TEST(Vectors, TheGoldenDecoderDecodesEveryVectorToItsMd5) {
  const nlohmann::json m = manifest();
  ASSERT_GE(m.at("vectors").size(), 40u);
  for (const auto& v : m.at("vectors")) {
    const std::string name = v.at("name").get<std::string>();
    const std::vector<uint8_t> stream = read_file_bytes(kDir + "/" + name + "/stream.famc");
    test::GridCollector g;
    const Status st = test::decode_grid(stream, g);
    ASSERT_TRUE(st.ok()) << name << ": " << st.message;
    const std::string md5 = test::md5_hex(test::output_bytes(g.coded));
    EXPECT_EQ(md5, v.at("output_md5").get<std::string>()) << name;
    // output.md5 (md5sum format) and output.bin agree with the manifest
    const std::vector<uint8_t> line = read_file_bytes(kDir + "/" + name + "/output.md5");
    EXPECT_EQ(std::string(line.begin(), line.end()), md5 + "  output.bin\n") << name;
    EXPECT_EQ(test::md5_hex(read_file_bytes(kDir + "/" + name + "/output.bin")), md5) << name;
  }
}

TEST(Vectors, EveryStageDumpIsReproducedAndTheObserverChangesNothing) {
  const vectors::CheckResult r = vectors::check_suite(kDir, true);
  EXPECT_EQ(r.failures, 0u);
  for (const std::string& m : r.messages) ADD_FAILURE() << m;
  EXPECT_EQ(r.vectors, manifest().at("vectors").size() + manifest().at("error_vectors").size());
}

TEST(Vectors, EveryReachableContextIsCodedWithBothBinValues) {
  const vectors::CheckResult r = vectors::check_suite(kDir, true);
  const auto [both, reachable] = vectors::context_coverage_count(r.contexts);
  EXPECT_EQ(reachable, kNumGlobalContexts - 4);  // significant / last flags of k = 63, in two sets
  EXPECT_EQ(both, reachable) << vectors::context_coverage_report(r.contexts, true);
}

TEST(Vectors, EveryErrorVectorIsRejectedWithItsCode) {
  const nlohmann::json m = manifest();
  ASSERT_GE(m.at("error_vectors").size(), 30u);
  std::set<std::string> codes;
  for (const auto& v : m.at("error_vectors")) {
    const std::string name = v.at("name").get<std::string>();
    const std::vector<uint8_t> stream = read_file_bytes(kDir + "/" + v.at("folder").get<std::string>() + "/stream.famc");
    test::GridCollector g;
    const Status st = test::decode_grid(stream, g);
    EXPECT_EQ(status_code_name(st.code), v.at("expected_error").get<std::string>()) << name;
    EXPECT_EQ(st.message, v.at("check").get<std::string>()) << name;
    codes.insert(status_code_name(st.code));
  }
  EXPECT_EQ(codes, (std::set<std::string>{"truncated", "bad_magic", "unsupported_version", "profile_violation", "corrupt"}));
}

TEST(Vectors, TheObserverDoesNotChangeTheFrozenStreams) {
  for (const char* name : {"chicken9_q6_k4_seg4_g12", "chicken12_q10_k1_seg8_reorder", "chicken6_q16_k8_seg1"}) {
    const std::vector<uint8_t> stream = read_file_bytes(std::string(FAMC_FROZEN_DIR) + "/" + name + ".famc");
    std::vector<uint8_t> plain;
    ASSERT_TRUE(vectors::decode_output(stream, plain).ok()) << name;
    const vectors::DecodeDump d = vectors::decode_with_dumps(stream);
    ASSERT_TRUE(d.status.ok()) << name;
    EXPECT_EQ(d.output, plain) << name;
    EXPECT_GT(d.num_bins, 1000u) << name;
  }
}

TEST(Vectors, TheManifestDescribesEveryVector) {
  const nlohmann::json m = manifest();
  int stress = 0, encoder = 0;
  for (const auto& v : m.at("vectors")) {
    const std::string name = v.at("name").get<std::string>();
    (v.at("kind") == "stress" ? stress : encoder)++;
    if (v.at("kind") == "stress") {
      EXPECT_TRUE(v.contains("seed")) << name;
    }
    for (const auto& [file, info] : v.at("files").items()) {
      const std::vector<uint8_t> b = read_file_bytes(kDir + "/" + name + "/" + file);
      EXPECT_EQ(info.at("bytes").get<size_t>(), b.size()) << name << "/" << file;
      EXPECT_EQ(info.at("md5").get<std::string>(), test::md5_hex(b)) << name << "/" << file;
    }
  }
  EXPECT_GE(stress, 25);
  EXPECT_GE(encoder, 10);
}

// --- verify --------------------------------------------------------------------------------------

struct Injected {
  fs::path dir;
  std::string vector = "stress_random_b";
};

Injected copy_vector() {
  Injected c;
  c.dir = temp_dir("verify");
  for (const auto& e : fs::directory_iterator(kDir + "/" + c.vector)) fs::copy_file(e.path(), c.dir / e.path().filename());
  return c;
}

// Replaces record `index` (0-based, comments skipped) of a dump file with `value`.
void replace_record(const fs::path& file, size_t index, const std::string& value) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  std::string l;
  size_t rec = 0;
  while (std::getline(in, l)) {
    const bool comment = l.rfind("//", 0) == 0 || l.rfind("#", 0) == 0;
    if (!comment && rec++ == index) l = value;
    lines.push_back(l);
  }
  in.close();
  std::ofstream out(file, std::ios::trunc);
  for (const std::string& s : lines) out << s << "\n";
}

TEST(Verify, AnUnchangedCopyMatchesExactly) {
  const Injected c = copy_vector();
  const vectors::VerifyResult r = vectors::verify_vector(kDir + "/" + c.vector, c.dir.string());
  EXPECT_TRUE(r.match()) << vectors::format_verify_result(r);
  EXPECT_EQ(r.files.size(), 15u);  // 7 stages x (txt, hex) + output.bin
  fs::remove_all(c.dir);
}

TEST(Verify, NamesAnInjectedLevel) {
  const Injected c = copy_vector();
  // word 5 of levels.hex: the first row's coefficient k = 5 when N >= 8, else a later row
  replace_record(c.dir / "levels.hex", 5, "12345");
  const vectors::VerifyResult r = vectors::verify_vector(kDir + "/" + c.vector, (c.dir / "levels.hex").string());
  ASSERT_FALSE(r.match());
  const vectors::FileVerdict* d = r.first_divergence();
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->file, "levels.hex");
  EXPECT_NE(d->divergence.find("quantised level"), std::string::npos) << d->divergence;
  EXPECT_NE(d->divergence.find("segment 0, array M row"), std::string::npos) << d->divergence;
  EXPECT_NE(d->divergence.find("candidate 12345"), std::string::npos) << d->divergence;
  fs::remove_all(c.dir);
}

TEST(Verify, NamesAnInjectedOutputCoordinate) {
  const Injected c = copy_vector();
  std::vector<uint8_t> out = read_file_bytes((c.dir / "output.bin").string());
  const vectors::DecodeDump d = vectors::decode_with_dumps(read_file_bytes((c.dir / "stream.famc").string()), false);
  const uint32_t V = d.header.num_vertices;
  // frame 2, coded vertex 1, coordinate z
  const size_t at = ((size_t{2} * V + 1) * 3 + 2) * 2;
  out[at] ^= 1;
  vectors::write_file_bytes((c.dir / "output.bin").string(), out);
  const vectors::VerifyResult r = vectors::verify_vector(kDir + "/" + c.vector, c.dir.string());
  ASSERT_FALSE(r.match());
  const vectors::FileVerdict* f = r.first_divergence();
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->file, "output.bin");
  EXPECT_NE(f->divergence.find("frame 2, coded vertex 1, coordinate z"), std::string::npos) << f->divergence;
  fs::remove_all(c.dir);
}

TEST(Verify, NamesAnInjectedSyntaxElementAndBin) {
  const Injected c = copy_vector();
  // text record 20 of syntax.txt: change its value
  {
    std::ifstream in(c.dir / "syntax.txt");
    std::string l;
    std::vector<std::string> recs;
    while (std::getline(in, l))
      if (l[0] != '#') recs.push_back(l);
    const std::string r20 = recs[20];
    const std::string changed = r20.substr(0, r20.rfind(' ')) + " 999";
    in.close();
    replace_record(c.dir / "syntax.txt", 20, changed);
  }
  // bin 100 of bins.hex: flip the bin value (bit 22)
  {
    std::ifstream in(c.dir / "bins.hex");
    std::string l;
    std::vector<std::string> recs;
    while (std::getline(in, l))
      if (l.rfind("//", 0) != 0) recs.push_back(l);
    uint64_t w = std::stoull(recs[100], nullptr, 16) ^ (uint64_t{1} << 22);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%012llx", static_cast<unsigned long long>(w));
    in.close();
    replace_record(c.dir / "bins.hex", 100, buf);
  }
  const vectors::VerifyResult r = vectors::verify_vector(kDir + "/" + c.vector, c.dir.string());
  ASSERT_FALSE(r.match());
  const vectors::FileVerdict* f = r.first_divergence();
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->file, "syntax.txt");  // the most upstream stage
  EXPECT_NE(f->divergence.find("element #20"), std::string::npos) << f->divergence;
  EXPECT_NE(f->divergence.find("at bit"), std::string::npos) << f->divergence;
  bool bins_named = false;
  for (const auto& v : r.files)
    if (v.file == "bins.hex") {
      EXPECT_FALSE(v.match);
      EXPECT_NE(v.divergence.find("bin #100"), std::string::npos) << v.divergence;
      bins_named = true;
    }
  EXPECT_TRUE(bins_named);
  fs::remove_all(c.dir);
}

// --- the command-line tool -----------------------------------------------------------------------

int run(const std::string& args, std::string* output = nullptr) {
  const std::string out_file = (fs::temp_directory_path() / ("famc_test_vectors_cli_" + std::to_string(::getpid()))).string();
  const int rc = std::system((std::string(FAMC_CLI) + " " + args + " >" + out_file + " 2>&1").c_str());
  if (output) {
    const std::vector<uint8_t> b = read_file_bytes(out_file);
    output->assign(b.begin(), b.end());
  }
  fs::remove(out_file);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(Cli, VerifyExitsZeroOnlyOnAnExactMatch) {
  const Injected c = copy_vector();
  const std::string golden = kDir + "/" + c.vector;
  EXPECT_EQ(run("verify --golden " + golden + " --candidate " + c.dir.string()), 0);
  EXPECT_EQ(run("verify --golden " + golden + " --candidate " + (c.dir / "recon.txt").string()), 0);
  replace_record(c.dir / "recon.hex", 7, "ffff");
  std::string out;
  EXPECT_EQ(run("verify --golden " + golden + " --candidate " + c.dir.string(), &out), 1);
  EXPECT_NE(out.find("reconstructed position"), std::string::npos) << out;
  EXPECT_NE(out.find("first divergence"), std::string::npos) << out;
  fs::remove_all(c.dir);
}

TEST(Cli, TraceAndCheck) {
  std::string out;
  EXPECT_EQ(run("trace --bins " + kDir + "/stress_minimal/stream.famc", &out), 0);
  EXPECT_NE(out.find("vertex_order_present"), std::string::npos) << out;
  EXPECT_NE(out.find("end of stream"), std::string::npos) << out;
  EXPECT_EQ(run("vectors --check " + kDir + " --no-dumps", &out), 0) << out;
  EXPECT_NE(run("trace " + std::string(FAMC_FROZEN_DIR) + "/md5.txt", &out), 0);  // not a stream
}

}  // namespace
}  // namespace famc
