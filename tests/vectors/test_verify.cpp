// famc verify and famc dump (cmodel/vectors/verify.h, cmd_dump.cpp; docs/conformance.md): the first
// divergence named for injected differences in every kind of file, goldens given as a stream or a
// folder holding only a stream, error vectors checked by the candidate's error.txt, the suite mode
// reporting only what the candidate supplied, $writememh files, the differing fields of a hex word,
// usage errors; and famc dump reproducing the suite's vectors file for file.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "codec_util.h"
#include "vectors/dumps.h"
#include "vectors/error_site.h"
#include "vectors/suite.h"
#include "vectors/verify.h"
#include "vectors_test_util.h"

namespace famc {
namespace {
namespace fs = std::filesystem;
using test::run_famc;
using test::temp_dir;
using test::read_file;

const std::string& kDir = test::kVectorsDir;

std::string read_text(const fs::path& p) {
  const std::vector<uint8_t> b = read_file(p.string());
  return {b.begin(), b.end()};
}

void write_text(const fs::path& p, const std::string& text) { vectors::write_file_bytes(p.string(), text); }

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

// The data lines of a dump (its lines after the one comment line).
std::vector<std::string> data_lines(const fs::path& p) {
  std::istringstream in(read_text(p));
  std::vector<std::string> out;
  std::string l;
  std::getline(in, l);
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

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
  EXPECT_EQ(r.files.size(), 19u);  // 9 stages x (txt, hex) + output.bin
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
  std::vector<uint8_t> out = read_file((c.dir / "output.bin").string());
  const vectors::DecodeDump d = vectors::decode_with_dumps(read_file((c.dir / "stream.famc").string()), false);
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


// --- goldens that are not suite folders ----------------------------------------------------------

TEST(Verify, AStreamIsAGoldenVector) {
  const Injected c = copy_vector();
  const vectors::VerifyResult r = vectors::verify_vector(kDir + "/" + c.vector + "/stream.famc", c.dir.string());
  EXPECT_TRUE(r.match()) << vectors::format_verify_result(r);
  EXPECT_EQ(r.files.size(), 19u);
  replace_record(c.dir / "coeffs.hex", 3, "7");
  const vectors::VerifyResult bad = vectors::verify_vector(kDir + "/" + c.vector + "/stream.famc", c.dir.string());
  ASSERT_NE(bad.first_divergence(), nullptr);
  EXPECT_EQ(bad.first_divergence()->file, "coeffs.hex");
  EXPECT_TRUE(contains(bad.first_divergence()->divergence, "dequantised coefficient")) << bad.first_divergence()->divergence;
  fs::remove_all(c.dir);
}

// A folder holding nothing but a stream (the user's own stream) is dumped on the fly: verify failed
// with "cannot read .../levels.hex".
TEST(Verify, AFolderHoldingOnlyAStreamIsDumpedOnTheFly) {
  const Injected c = copy_vector();
  const fs::path golden = temp_dir("stream_only");
  fs::copy_file(c.dir / "stream.famc", golden / "stream.famc");
  vectors::VerifyResult r = vectors::verify_vector(golden.string(), c.dir.string());
  EXPECT_TRUE(r.match()) << vectors::format_verify_result(r);
  replace_record(c.dir / "levels.txt", 2, "s0 M 2 p=0 f=0 : 99");
  r = vectors::verify_vector(golden.string(), (c.dir / "levels.txt").string());
  ASSERT_FALSE(r.match());
  EXPECT_TRUE(contains(r.files[0].divergence, "record 2 (line 4 of the golden file, line 4 of the candidate)"))
      << r.files[0].divergence;
  fs::remove_all(golden);
  fs::remove_all(c.dir);
}

// --- hex files as testbenches write them ---------------------------------------------------------

// The field values of a bins.hex word, extracted here from the layout of docs/conformance.md.
unsigned bin_field(uint64_t word, int msb, int lsb) { return static_cast<unsigned>(word >> lsb & ((1u << (msb - lsb + 1)) - 1)); }

TEST(Verify, NamesTheDifferingFieldsOfABinWord) {
  const Injected c = copy_vector();
  const std::vector<std::string> words = data_lines(c.dir / "bins.hex");
  const uint64_t golden = std::stoull(words[100], nullptr, 16);
  const uint64_t changed = golden ^ (uint64_t{1} << 22) ^ (uint64_t{3} << 13);  // bin and codIRange
  char buf[32];
  std::snprintf(buf, sizeof buf, "%012llx", static_cast<unsigned long long>(changed));
  replace_record(c.dir / "bins.hex", 100, buf);
  const vectors::VerifyResult r = vectors::verify_vector(kDir + "/" + c.vector, (c.dir / "bins.hex").string());
  ASSERT_FALSE(r.match());
  const std::string& d = r.files[0].divergence;
  EXPECT_TRUE(contains(d, "bin #100")) << d;
  EXPECT_TRUE(contains(d, "word 100 (line 102 of the golden file, line 102 of the candidate)")) << d;
  EXPECT_TRUE(contains(d, "fields differ: codIRange[21:13] golden " + std::to_string(bin_field(golden, 21, 13)) +
                              ", candidate " + std::to_string(bin_field(changed, 21, 13)) + "; bin[22:22]") ||
              contains(d, "fields differ: bin[22:22] golden " + std::to_string(bin_field(golden, 22, 22)) +
                              ", candidate " + std::to_string(bin_field(changed, 22, 22)) + "; codIRange[21:13] golden " +
                              std::to_string(bin_field(golden, 21, 13)) + ", candidate " +
                              std::to_string(bin_field(changed, 21, 13))))
      << d;
  EXPECT_FALSE(contains(d, "codIOffset")) << d;
  fs::remove_all(c.dir);
}

// $writememh writes '//' comment lines and "@address" lines; $readmemh allows several words per
// line and '_' in numbers. Such a file of the right words matches; a changed word is named with its
// line in each file; a word an address skips is missing.
TEST(Verify, ReadsWritememhFilesAndReportsTheirLines) {
  const Injected c = copy_vector();
  const std::vector<std::string> words = data_lines(c.dir / "levels.hex");
  ASSERT_GE(words.size(), 12u);
  auto writememh = [&](const std::vector<std::string>& w, bool gap) {
    std::string t = "// memory data file (do not edit the following line - required for mem load use)\n"
                    "// instance=/tb/dut/levels\n// format=h addressing=0:" + std::to_string(w.size() - 1) + "\n@0\n";
    for (size_t i = 0; i < w.size(); ++i) {
      if (gap && i == 4) {
        t += "@5\n";
        continue;
      }
      t += (i == 1 ? w[i].substr(0, 2) + "_" + w[i].substr(2) : w[i]) + (i == 2 ? " " : "\n");  // words 2, 3 on one line
    }
    return t;
  };
  write_text(c.dir / "dut_levels.hex", writememh(words, false));
  vectors::VerifyResult r = vectors::verify_vector(kDir + "/" + c.vector, (c.dir / "dut_levels.hex").string());
  EXPECT_TRUE(r.match()) << vectors::format_verify_result(r);

  std::vector<std::string> changed = words;
  changed[9] = "00007";
  write_text(c.dir / "dut_levels.hex", writememh(changed, false));
  r = vectors::verify_vector(kDir + "/" + c.vector, (c.dir / "dut_levels.hex").string());
  ASSERT_FALSE(r.match());
  // Word 9: line 11 of the golden file (one comment line); in the candidate 4 header lines, words 2
  // and 3 on one line: line 4 + 9 = 13.
  EXPECT_TRUE(contains(r.files[0].divergence, "word 9 (line 11 of the golden file, line 13 of the candidate)"))
      << r.files[0].divergence;
  EXPECT_TRUE(contains(r.files[0].divergence, "candidate 00007")) << r.files[0].divergence;

  write_text(c.dir / "dut_levels.hex", writememh(words, true));
  r = vectors::verify_vector(kDir + "/" + c.vector, (c.dir / "dut_levels.hex").string());
  ASSERT_FALSE(r.match());
  EXPECT_TRUE(contains(r.files[0].divergence, "word 4 (")) << r.files[0].divergence;
  EXPECT_TRUE(contains(r.files[0].divergence, "skipped by an @address")) << r.files[0].divergence;
  fs::remove_all(c.dir);
}

// A candidate folder's files are recognised by the end of their names, whatever the case.
TEST(Verify, CandidateFilesAreRecognisedByTheEndOfTheirNames) {
  const Injected c = copy_vector();
  const fs::path cand = temp_dir("named");
  fs::copy_file(c.dir / "levels.hex", cand / "dut_levels.hex");
  fs::copy_file(c.dir / "recon.txt", cand / "DUT_RECON.TXT");
  fs::copy_file(c.dir / "stream.famc", cand / "stream.famc");  // not a dump: ignored
  vectors::VerifyResult r = vectors::verify_vector(kDir + "/" + c.vector, cand.string());
  EXPECT_TRUE(r.match()) << vectors::format_verify_result(r);
  ASSERT_EQ(r.files.size(), 2u);
  EXPECT_EQ(r.files[0].file, "levels.hex");
  EXPECT_EQ(r.files[1].file, "recon.txt");
  fs::copy_file(c.dir / "levels.hex", cand / "other_levels.hex");
  EXPECT_THROW(vectors::verify_vector(kDir + "/" + c.vector, cand.string()), vectors::VerifyUsageError);
  fs::remove_all(cand);
  fs::remove_all(c.dir);
}

TEST(Verify, UsageErrors) {
  const Injected c = copy_vector();
  const std::string golden = kDir + "/" + c.vector;
  const fs::path empty = temp_dir("empty");
  write_text(c.dir / "mystery.dat", "1\n");
  EXPECT_THROW(vectors::verify_vector(golden, (c.dir / "no_such_file").string()), vectors::VerifyUsageError);
  EXPECT_THROW(vectors::verify_vector(golden, (c.dir / "mystery.dat").string()), vectors::VerifyUsageError);
  EXPECT_THROW(vectors::verify_vector(golden, empty.string()), vectors::VerifyUsageError);
  EXPECT_THROW(vectors::verify_vector(kDir + "/no_such_vector", c.dir.string()), vectors::VerifyUsageError);
  EXPECT_THROW(vectors::verify_vector(empty.string(), c.dir.string()), vectors::VerifyUsageError);  // no stream
  // --stage names the file.
  EXPECT_TRUE(vectors::verify_vector(golden, (c.dir / "mystery.dat").string(), "levels.hex").files.size() == 1);
  fs::remove_all(empty);
  fs::remove_all(c.dir);
}

// --- error vectors -------------------------------------------------------------------------------

TEST(Verify, ChecksTheErrorCodeAnErrorVectorMustBeRejectedWith) {
  const nlohmann::json e = test::suite_manifest().at("error_vectors").at(0);
  const std::string golden = kDir + "/" + e.at("folder").get<std::string>();
  const std::string code = e.at("expected_error").get<std::string>();
  const std::string check = e.at("position").get<std::string>();  // "check ID at SECTION byte B bin N"
  const fs::path cand = temp_dir("error");
  write_text(cand / "error.txt", code + "\nmy decoder's own words\n" + check + "\n");
  vectors::VerifyResult r = vectors::verify_vector(golden, cand.string());
  EXPECT_TRUE(r.match()) << vectors::format_verify_result(r);
  EXPECT_EQ(r.expected_error, code);
  // The same from the stream alone: a golden stream that does not decode is an error vector.
  r = vectors::verify_vector(golden + "/stream.famc", (cand / "error.txt").string());
  EXPECT_TRUE(r.match()) << vectors::format_verify_result(r);

  const std::string other = code == "corrupt" ? "truncated" : "corrupt";
  write_text(cand / "error.txt", other + "\n");
  r = vectors::verify_vector(golden, cand.string());
  ASSERT_FALSE(r.match());
  EXPECT_TRUE(contains(r.files[0].divergence, "reports \"" + other + "\"; the stream must be rejected with " + code))
      << r.files[0].divergence;
  EXPECT_TRUE(contains(r.files[0].divergence, e.at("check").get<std::string>())) << r.files[0].divergence;

  // A decoder that wrote an output instead of rejecting the stream.
  fs::remove(cand / "error.txt");
  write_text(cand / "output.bin", "xx");
  r = vectors::verify_vector(golden, cand.string());
  ASSERT_FALSE(r.match());
  EXPECT_TRUE(contains(r.files[0].divergence, "must be rejected with " + code)) << r.files[0].divergence;
  EXPECT_TRUE(contains(r.files[0].divergence, "the candidate wrote output.bin and no error.txt")) << r.files[0].divergence;

  // And one that rejected a valid stream.
  const Injected c = copy_vector();
  write_text(c.dir / "error.txt", "corrupt\n");
  r = vectors::verify_vector(kDir + "/" + c.vector, c.dir.string());
  ASSERT_FALSE(r.match());
  EXPECT_EQ(r.first_divergence()->file, "error.txt");
  EXPECT_TRUE(contains(r.first_divergence()->divergence, "rejected a valid stream")) << r.first_divergence()->divergence;
  fs::remove_all(c.dir);
  fs::remove_all(cand);
}

// The check that fires and where: a candidate with the right code but another check, or the right check
// at another byte, fails; a position given only to the byte passes; a truncation is held only to its
// check and section. The golden check line comes from the golden decoder (find_error_site), the
// candidate's from the manifest's fields of another error vector.
TEST(Verify, HoldsTheCandidateToTheFirstFailingCheckAndItsPosition) {
  const nlohmann::json list = test::suite_manifest().at("error_vectors");
  auto find = [&](const std::string& id, const std::string& code) {
    for (const nlohmann::json& e : list)
      if (e.at("check_id") == id && e.at("expected_error") == code) return e;
    ADD_FAILURE() << "no error vector of check " << id;
    return list.at(0);
  };
  const nlohmann::json e = find("delta_offset", "corrupt");
  const std::string golden = kDir + "/" + e.at("folder").get<std::string>();
  const std::vector<uint8_t> stream = read_file(golden + "/stream.famc");
  const vectors::ErrorSite site = vectors::find_error_site(stream);
  ASSERT_EQ(std::string(error_name(site.status.error)), "delta_offset");
  EXPECT_EQ(vectors::error_site_line(site), e.at("position").get<std::string>());
  const std::string at = " at " + site.section + " byte ";
  const fs::path cand = temp_dir("check");
  auto verdict = [&](const std::string& line) {
    write_text(cand / "error.txt", "corrupt\n" + line + "\n");
    const vectors::VerifyResult r = vectors::verify_vector(golden, cand.string());
    return r.match() ? std::string() : r.files.at(0).divergence;
  };
  EXPECT_EQ(verdict("check delta_offset" + at + std::to_string(site.byte) + " bin " + std::to_string(site.bin)), "");
  EXPECT_EQ(verdict("check delta_offset" + at + std::to_string(site.byte)), "");  // to the byte only
  // the hardware tiers' message number of the same check
  EXPECT_EQ(verdict("check " + std::to_string(static_cast<int>(ErrorId::delta_offset)) + at + std::to_string(site.byte)), "");
  // a decoder whose p bound is relaxed fires a later check with the same code
  std::string d = verdict("check dimres_sign" + at + std::to_string(site.byte + 3) + " bin " + std::to_string(site.bin + 17));
  EXPECT_TRUE(contains(d, "fires check dimres_sign")) << d;
  EXPECT_TRUE(contains(d, "later than the first failing check in stream order, delta_offset")) << d;
  d = verdict("check delta_offset" + at + std::to_string(site.byte + 1));
  EXPECT_TRUE(contains(d, "fires the check at delta_offset")) << d;
  d = verdict("check delta_offset" + at + std::to_string(site.byte) + " bin " + std::to_string(site.bin + 1));
  EXPECT_TRUE(contains(d, "later than the first failing check")) << d;
  d = verdict("check delta_offset at imesh byte " + std::to_string(site.byte));
  EXPECT_TRUE(contains(d, "not the first failing check")) << d;
  EXPECT_TRUE(contains(verdict("check delta_offset"), "without its section and byte"));
  EXPECT_TRUE(contains(verdict("my decoder's own words"), "has no line \"check ID"));
  // a decoder that says it cannot report the position (the HLS model's and the RTL's error.txt) is
  // held to the check's id: the relaxed p bound's later check still fails it
  EXPECT_EQ(verdict("check delta_offset position unknown"), "");
  d = verdict("check dimres_sign position unknown");
  EXPECT_TRUE(contains(d, "fires check dimres_sign (position unknown), not the first failing check, delta_offset")) << d;

  // truncated: the check and the section, not the byte
  const nlohmann::json t = find("segment_truncated", "truncated");
  const vectors::ErrorSite ts = vectors::find_error_site(read_file(kDir + "/" + t.at("folder").get<std::string>() + "/stream.famc"));
  write_text(cand / "error.txt", "truncated\ncheck segment_truncated at " + ts.section + " byte " + std::to_string(ts.byte + 9) + "\n");
  EXPECT_TRUE(vectors::verify_vector(kDir + "/" + t.at("folder").get<std::string>(), cand.string()).match());
  fs::remove_all(cand);
}

// --- the suite -----------------------------------------------------------------------------------

// Only the vectors the candidate supplies are verified: two valid ones (one with an injected
// difference) and one error vector, out of the whole suite.
TEST(Verify, TheSuiteModeVerifiesOnlyWhatTheCandidateSupplies) {
  const nlohmann::json m = test::suite_manifest();
  const std::string a = m.at("vectors").at(0).at("name"), b = m.at("vectors").at(5).at("name");
  const nlohmann::json e = m.at("error_vectors").at(3);
  const fs::path cand = temp_dir("suite");
  for (const std::string& v : {a, b}) {
    fs::create_directories(cand / v);
    for (const char* f : {"output.bin", "levels.hex", "imesh.hex"}) fs::copy_file(kDir + "/" + v + "/" + f, cand / v / f);
  }
  replace_record(cand / b / "imesh.hex", 1, "1");
  fs::create_directories(cand / e.at("folder").get<std::string>());
  write_text(cand / e.at("folder").get<std::string>() / "error.txt",
             e.at("expected_error").get<std::string>() + "\n" + e.at("position").get<std::string>() + "\n");
  const vectors::SuiteVerifyResult s = vectors::verify_suite(kDir, cand.string());
  ASSERT_EQ(s.supplied.size(), 3u);
  EXPECT_EQ(s.passed(), 2u);
  EXPECT_EQ(s.failed(), 1u);
  EXPECT_EQ(s.missing.size(), m.at("vectors").size() + m.at("error_vectors").size() - 3);
  EXPECT_EQ(s.supplied[1].name, b);
  ASSERT_NE(s.supplied[1].first_divergence(), nullptr);
  EXPECT_EQ(s.supplied[1].first_divergence()->file, "imesh.hex");
  EXPECT_TRUE(contains(s.supplied[1].first_divergence()->divergence, "I mesh position (frame 0), coded vertex 0, coordinate y"))
      << s.supplied[1].first_divergence()->divergence;

  std::string out;
  EXPECT_EQ(run_famc("verify --golden " + kDir + " --candidate " + cand.string(), &out), 1);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n') < 20, true) << out;  // no line per vector not supplied
  EXPECT_TRUE(contains(out, "suite     3 of " + std::to_string(3 + s.missing.size()) +
                                " vectors supplied: 2 passed, 1 failed; " + std::to_string(s.missing.size()) +
                                " not supplied")) << out;
  EXPECT_FALSE(contains(out, "no candidate")) << out;
  EXPECT_EQ(run_famc("verify --golden " + kDir + " --candidate " + cand.string() + " --json", &out, true), 1);
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["summary"]["supplied"], 3);
  EXPECT_EQ(j["summary"]["passed"], 2);
  EXPECT_EQ(j["summary"]["failed"], 1);
  EXPECT_EQ(j["summary"]["missing"], s.missing.size());
  EXPECT_EQ(j["vectors"][1]["first_divergence"]["file"], "imesh.hex");
  EXPECT_EQ(j["exit_code"], 1);

  fs::remove_all(cand / b);
  EXPECT_EQ(run_famc("verify --golden " + kDir + " --candidate " + cand.string(), &out), 0) << out;
  EXPECT_EQ(run_famc("verify --golden " + kDir + " --candidate " + cand.string() + " --require-all", &out), 1) << out;
  fs::remove_all(cand);
}

// --- famc dump -----------------------------------------------------------------------------------

// famc dump --format text of a suite vector's stream writes exactly that vector's files (the suite's
// dumps, frozen for bitstream v1, are the independent reference).
TEST(Dump, OfASuiteStreamIsThatVectorFileForFile) {
  for (const char* name : {"enc_chick_reorder_short", "stress_vertex_order", "stress_k64"}) {
    const fs::path out = temp_dir(std::string("dump_") + name);
    fs::remove_all(out);  // famc dump creates it
    std::string log;
    ASSERT_EQ(run_famc("dump " + kDir + "/" + name + "/stream.famc -o " + out.string() + " --format text", &log), 0)
        << log;
    size_t files = 0;
    for (const auto& f : fs::directory_iterator(kDir + "/" + name)) {
      EXPECT_EQ(read_text(out / f.path().filename()), read_text(f.path())) << name << "/" << f.path().filename();
      ++files;
    }
    EXPECT_EQ(static_cast<size_t>(std::distance(fs::directory_iterator(out), fs::directory_iterator())), files);
    fs::remove_all(out);
  }
}

TEST(Dump, OfAStreamThatDoesNotDecodeIsAnErrorVector) {
  const nlohmann::json e = test::suite_manifest().at("error_vectors").at(7);
  const std::string folder = kDir + "/" + e.at("folder").get<std::string>();
  const fs::path out = temp_dir("dump_error");
  fs::remove_all(out);
  std::string log;
  EXPECT_EQ(run_famc("dump " + folder + "/stream.famc -o " + out.string(), &log), 3) << log;
  EXPECT_EQ(read_text(out / "error.txt"), read_text(folder + "/error.txt"));
  EXPECT_EQ(read_text(out / "stream.famc"), read_text(folder + "/stream.famc"));
  fs::remove_all(out);
}

// dumps.json gives each dump's word or record count (counted here in the files), its width and
// fields, which tile the word; imesh.hex is frame 0 of output.bin, triangles.hex the decoder's
// triangles in coded indices.
TEST(Dump, TheManifestAndTheFrameZeroDumpsAgreeWithTheFiles) {
  const nlohmann::json manifest = test::suite_manifest();
  ASSERT_GE(manifest.at("vectors").size(), 40u);
  for (const auto& v : manifest.at("vectors")) {
    const fs::path dir = kDir + "/" + v.at("name").get<std::string>();
    const nlohmann::json d = nlohmann::json::parse(read_text(dir / "dumps.json"));
    for (const auto& f : d.at("files")) {
      const std::string file = f.at("file");
      if (file == "output.bin") {
        EXPECT_EQ(f.at("bytes"), fs::file_size(dir / file)) << dir;
        continue;
      }
      const size_t lines = data_lines(dir / file).size();
      EXPECT_EQ(f.value(file.size() > 4 && file.substr(file.size() - 4) == ".hex" ? "words" : "records", size_t{0}), lines)
          << dir / file;
      if (!f.contains("fields")) continue;
      int next = f.at("word_bits").get<int>() - 1;  // the fields tile the word, most significant first
      for (const auto& field : f.at("fields")) {
        EXPECT_EQ(field.at("msb"), next) << dir / file;
        next = field.at("lsb").get<int>() - 1;
      }
      EXPECT_EQ(next, -1) << dir / file;
      for (const std::string& w : data_lines(dir / file))
        EXPECT_EQ(w.size(), f.at("hex_digits").get<size_t>()) << dir / file;
    }
    // Frame 0: the first 3 V words of output.bin.
    const std::vector<uint8_t> out = read_file((dir / "output.bin").string());
    const std::vector<std::string> imesh = data_lines(dir / "imesh.hex");
    ASSERT_EQ(imesh.size(), 3u * v.at("header").at("num_vertices").get<size_t>()) << dir;
    for (size_t i = 0; i < imesh.size(); ++i)
      ASSERT_EQ(std::stoul(imesh[i], nullptr, 16), out[2 * i] | out[2 * i + 1] << 8u) << dir << " word " << i;
    // Triangles: mapped to the user's order they are the decoder's triangles.
    test::GridCollector g;
    ASSERT_TRUE(test::decode_grid(read_file((dir / "stream.famc").string()), g).ok());
    const std::vector<std::string> tri = data_lines(dir / "triangles.hex");
    ASSERT_EQ(tri.size(), 3 * g.triangles.size()) << dir;
    for (size_t i = 0; i < tri.size(); ++i)
      ASSERT_EQ(g.order[std::stoul(tri[i], nullptr, 16)], g.triangles[i / 3][i % 3]) << dir << " word " << i;
  }
}

// --- the command-line tool -----------------------------------------------------------------------

TEST(Cli, VerifyExitsZeroOnlyOnAnExactMatch) {
  const Injected c = copy_vector();
  const std::string golden = kDir + "/" + c.vector;
  EXPECT_EQ(run_famc("verify --golden " + golden + " --candidate " + c.dir.string()), 0);
  EXPECT_EQ(run_famc("verify --golden " + golden + " --candidate " + (c.dir / "recon.txt").string()), 0);
  replace_record(c.dir / "recon.hex", 7, "ffff");
  std::string out;
  EXPECT_EQ(run_famc("verify --golden " + golden + " --candidate " + c.dir.string(), &out), 1);
  EXPECT_NE(out.find("reconstructed position"), std::string::npos) << out;
  EXPECT_NE(out.find("first divergence"), std::string::npos) << out;
  fs::remove_all(c.dir);
}


TEST(Cli, VerifyUsageErrorsAreExitTwo) {
  const Injected c = copy_vector();
  const std::string golden = kDir + "/" + c.vector;
  std::string out;
  EXPECT_EQ(run_famc("verify --golden " + golden + " --candidate " + (c.dir / "nothing").string(), &out), 2) << out;
  EXPECT_TRUE(contains(out, "famc: no such candidate")) << out;
  EXPECT_EQ(run_famc("verify --golden " + kDir + "/nothere --candidate " + c.dir.string(), &out), 2) << out;
  write_text(c.dir / "x.dat", "0\n");
  EXPECT_EQ(run_famc("verify --golden " + golden + " --candidate " + (c.dir / "x.dat").string(), &out), 2) << out;
  EXPECT_TRUE(contains(out, "cannot tell which dump")) << out;
  fs::remove_all(c.dir);
}

TEST(Cli, DecodeRawIsTheVectorsOutputBin) {
  const fs::path out = temp_dir("raw");
  for (const char* name : {"enc_dance_auto_reorder", "stress_seg64_short"}) {
    std::string log;
    ASSERT_EQ(run_famc("decode " + kDir + "/" + name + "/stream.famc -o " + (out / name).string() + ".bin", &log), 0) << log;
    EXPECT_EQ(read_text((out / name).string() + ".bin"), read_text(kDir + "/" + name + "/output.bin")) << name;
  }
  fs::remove_all(out);
}

TEST(Cli, VectorsCheckJson) {
  std::string out;
  ASSERT_EQ(run_famc("vectors --check " + kDir + " --no-dumps --json", &out, true), 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out);
  const nlohmann::json m = test::suite_manifest();
  EXPECT_EQ(j["command"], "vectors");
  EXPECT_EQ(j["vectors_checked"], m.at("vectors").size() + m.at("error_vectors").size());
  EXPECT_EQ(j["failures"], 0);
  EXPECT_EQ(j["exit_code"], 0);
}

}  // namespace
}  // namespace famc
