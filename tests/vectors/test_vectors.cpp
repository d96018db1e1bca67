// The conformance suite in vectors/ (docs/conformance.md): regenerating it is byte-identical, the
// golden decoder reproduces every output and dump, every error vector is rejected with its code, the
// manifest describes every file. (verify and dump: test_verify.cpp.)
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
#include "vectors_test_util.h"

namespace famc {
namespace {
namespace fs = std::filesystem;
using test::read_file;

const std::string& kDir = test::kVectorsDir;
using test::run_famc;
using test::temp_dir;
nlohmann::json manifest() { return test::suite_manifest(); }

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
    if (read_file(kDir + "/" + f) != read_file((out / f).string())) {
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
      EXPECT_EQ(read_file((out / (cut.name + ext)).string()), read_file(kDir + "/sources/" + cut.name + ext))
          << cut.name << ext;
  }
  fs::remove_all(out);
}

TEST(Vectors, TheGoldenDecoderDecodesEveryVectorToItsMd5) {
  const nlohmann::json m = manifest();
  ASSERT_GE(m.at("vectors").size(), 40u);
  for (const auto& v : m.at("vectors")) {
    const std::string name = v.at("name").get<std::string>();
    const std::vector<uint8_t> stream = read_file(kDir + "/" + name + "/stream.famc");
    test::GridCollector g;
    const Status st = test::decode_grid(stream, g);
    ASSERT_TRUE(st.ok()) << name << ": " << st.message;
    const std::string md5 = test::md5_hex(test::output_bytes(g.coded));
    EXPECT_EQ(md5, v.at("output_md5").get<std::string>()) << name;
    // output.md5 (md5sum format) and output.bin agree with the manifest
    const std::vector<uint8_t> line = read_file(kDir + "/" + name + "/output.md5");
    EXPECT_EQ(std::string(line.begin(), line.end()), md5 + "  output.bin\n") << name;
    EXPECT_EQ(test::md5_hex(read_file(kDir + "/" + name + "/output.bin")), md5) << name;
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
    const std::vector<uint8_t> stream = read_file(kDir + "/" + v.at("folder").get<std::string>() + "/stream.famc");
    test::GridCollector g;
    const Status st = test::decode_grid(stream, g);
    EXPECT_EQ(status_code_name(st.code), v.at("expected_error").get<std::string>()) << name;
    EXPECT_EQ(st.message, v.at("check").get<std::string>()) << name;
    EXPECT_EQ(error_name(st.error), v.at("check_id").get<std::string>()) << name;
    codes.insert(status_code_name(st.code));
  }
  EXPECT_EQ(codes, (std::set<std::string>{"truncated", "bad_magic", "unsupported_version", "profile_violation", "corrupt"}));
}

TEST(Vectors, TheObserverDoesNotChangeTheFrozenStreams) {
  for (const char* name : {"chicken9_q6_k4_seg4_g12", "chicken12_q10_k1_seg8_reorder", "chicken6_q16_k8_seg1"}) {
    const std::vector<uint8_t> stream = read_file(std::string(FAMC_FROZEN_DIR) + "/" + name + ".famc");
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
  int stress = 0, encoder = 0, boundary = 0;
  for (const auto& v : m.at("vectors")) {
    const std::string name = v.at("name").get<std::string>();
    (v.at("kind") == "stress" ? stress : v.at("kind") == "boundary" ? boundary : encoder)++;
    if (v.at("kind") == "boundary") {
      EXPECT_FALSE(v.at("targets").empty()) << name;
    }
    if (v.at("kind") == "stress") {
      EXPECT_TRUE(v.contains("seed")) << name;
    }
    for (const auto& [file, info] : v.at("files").items()) {
      const std::vector<uint8_t> b = read_file(kDir + "/" + name + "/" + file);
      EXPECT_EQ(info.at("bytes").get<size_t>(), b.size()) << name << "/" << file;
      EXPECT_EQ(info.at("md5").get<std::string>(), test::md5_hex(b)) << name << "/" << file;
    }
  }
  EXPECT_GE(stress, 25);
  EXPECT_GE(encoder, 10);
  EXPECT_GE(boundary, 8);
}

// Every boundary, rounding and clip of spec/checks.def has a vector for each side its kind needs, and
// the coverage table of docs/conformance.md is the one the manifest gives.
TEST(Vectors, EveryBoundaryHasItsVectorsAndTheDocsListThem) {
  std::vector<std::string> missing;
  const std::string table = vectors::boundary_coverage_table(manifest(), &missing);
  EXPECT_TRUE(missing.empty()) << "targets without a vector: " << ::testing::PrintToString(missing);
  const std::vector<uint8_t> d = read_file(kDir + "/../docs/conformance.md");
  const std::string doc(d.begin(), d.end());
  const std::string begin = "<!-- coverage table: famc vectors --coverage-table vectors -->\n", end = "<!-- end of the coverage table -->";
  const size_t b = doc.find(begin), e = doc.find(end);
  ASSERT_TRUE(b != std::string::npos && e != std::string::npos) << "docs/conformance.md has no coverage table markers";
  EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), table)
      << "regenerate it: famc vectors --coverage-table vectors";
}

// --- the command-line tool ---------------------------------------------------------------------

TEST(Cli, TraceAndCheck) {
  std::string out;
  EXPECT_EQ(run_famc("trace --bins " + kDir + "/stress_minimal/stream.famc", &out), 0);
  EXPECT_NE(out.find("vertex_order_present"), std::string::npos) << out;
  EXPECT_NE(out.find("end of stream"), std::string::npos) << out;
  EXPECT_EQ(run_famc("vectors --check " + kDir + " --no-dumps", &out), 0) << out;
  EXPECT_NE(run_famc("trace " + std::string(FAMC_FROZEN_DIR) + "/md5.txt", &out), 0);  // not a stream
}

}  // namespace
}  // namespace famc
