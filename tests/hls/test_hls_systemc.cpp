// The SystemC model of the famc HLS decoder (famc_hls_sc: SC_MODULEs with clocked threads and
// sc_fifo channels) against the golden C model: the frozen streams, the synthetic streams and damaged
// streams are simulated back to back in one simulation (which also exercises the restart of every
// process between streams), once with the standard FIFO depths and once with every FIFO of depth 1;
// each dump is compared with the C model field by field (status, header, vertex order, triangles,
// every position). Then every conformance vector (vectors/manifest.json, when present) is simulated
// with the stage probes attached to the SC_MODULEs' processes: output md5 and the stage dumps bins,
// levels, coeffs, idct, pred, recon compared line by line with the golden files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/stream_format.h"
#include "famc_hls_stage_dump.h"
#include "hls_test_util.h"
#include "md5.h"
#include "nlohmann/json.hpp"

using namespace famc_hls_test;

namespace {

struct Case {
  std::string name;
  std::vector<uint8_t> bytes;
  uint32_t expected_code;  // what the HLS decoder must report (the C model's unless noted)
  bool compare_output;     // the C model's output must be reproduced
  std::string md5;         // frozen streams: the published md5 of the output
};

std::vector<Case> cases() {
  std::vector<Case> v;
  for (const FrozenStream& f : frozen_streams()) v.push_back({f.name, f.bytes, 0, true, f.output_md5});
  for (const SyntheticCase& c : synthetic_cases()) v.push_back({c.name, encode(c), 0, true, ""});
  const std::vector<uint8_t> small = robustness_stream();
  auto damaged = [&](const std::string& name, std::vector<uint8_t> b) {
    const Reference r = decode_reference(b, false);
    v.push_back({name, b, static_cast<uint32_t>(r.status.code), true, ""});
  };
  damaged("truncated_half", std::vector<uint8_t>(small.begin(), small.begin() + static_cast<std::ptrdiff_t>(small.size() / 2)));
  damaged("truncated_last_byte", std::vector<uint8_t>(small.begin(), small.end() - 1));
  std::vector<uint8_t> t = small;
  t.push_back(0);
  damaged("trailing_byte", t);
  for (size_t bit : {size_t{400}, size_t{2000}, small.size() * 8 - 20}) {
    std::vector<uint8_t> f = small;
    f[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    damaged("bit_flip_" + std::to_string(bit), f);
  }
  std::vector<uint8_t> coder1 = small;
  coder1[5] = 1;
  v.push_back({"coder1_rejected", coder1, famc_hls::to_word(famc::StatusCode::unsupported_version), false, ""});
  famc::StreamHeader h;
  h.num_vertices = famc_hls::kMaxVertices + 1;
  std::vector<uint8_t> big;
  famc::write_stream_header(h, big);
  v.push_back({"above_hardware_profile", big, famc_hls::to_word(famc::StatusCode::hw_limit), false, ""});
  damaged("empty", {});
  return v;
}

void simulate(const std::vector<Case>& cs, bool minimal) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(FAMC_HLS_WORK_DIR) / (minimal ? "minimal" : "standard");
  fs::create_directories(dir);
  std::string cmd = std::string(FAMC_HLS_SC) + (minimal ? " --minimal-depths" : "");
  for (const Case& c : cs) {
    const fs::path in = dir / (c.name + ".famc"), out = dir / (c.name + ".hlsdump");
    std::ofstream(in, std::ios::binary).write(reinterpret_cast<const char*>(c.bytes.data()),
                                              static_cast<std::streamsize>(c.bytes.size()));
    fs::remove(out);
    cmd += " " + in.string() + " " + out.string();
  }
  cmd += " > " + (dir / "famc_hls_sc.log").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  // exit 3 when a stream does not decode (its dump holds the status), else 0
  const bool all_ok = std::all_of(cs.begin(), cs.end(), [](const Case& c) { return c.expected_code == 0; });
  ASSERT_TRUE(WIFEXITED(rc)) << "famc_hls_sc was killed; see " << (dir / "famc_hls_sc.log").string();
  ASSERT_EQ(WEXITSTATUS(rc), all_ok ? 0 : 3) << "famc_hls_sc failed; see " << (dir / "famc_hls_sc.log").string();
  for (const Case& c : cs) {
    Decoded d;
    ASSERT_TRUE(famc_hls::read_dump((dir / (c.name + ".hlsdump")).string(), d)) << c.name << ": no dump";
    EXPECT_EQ(d.code, c.expected_code) << c.name << ": " << famc_hls::status_code_name(d.code) << " ("
                                       << famc_hls::error_message(d.error) << ")";
    if (c.compare_output) {
      const Reference ref = decode_reference(c.bytes, false);
      EXPECT_EQ(first_divergence(ref.out, d), "") << c.name;
    }
    if (!c.md5.empty()) {
      EXPECT_EQ(famc::test::md5_hex(d.position_bytes()), c.md5) << c.name;
    }
    std::printf("[ systemc  ] %-34s %-8s %-20s %9llu cycles\n", c.name.c_str(), minimal ? "minimal" : "standard",
                famc_hls::status_code_name(d.code), static_cast<unsigned long long>(d.cycles));
  }
}

}  // namespace

TEST(HlsSystemC, EveryStreamSimulatesBitExactlyWithStandardFifos) { simulate(cases(), false); }

TEST(HlsSystemC, EveryStreamSimulatesBitExactlyWithFifosOfDepthOne) { simulate(cases(), true); }

TEST(HlsSystemC, EveryVectorReproducesItsOutputAndStageDumps) {
  namespace fs = std::filesystem;
  const std::string dir = FAMC_VECTORS_DIR;
  const nlohmann::json m = famc::test::suite_manifest();
  const fs::path work = fs::path(FAMC_HLS_WORK_DIR) / "vectors";
  fs::create_directories(work);
  std::vector<std::string> names;
  std::string cmd = std::string(FAMC_HLS_SC) + " --stages";
  for (const auto& v : m.at("vectors")) {
    const int coder = v.at("header").at("entropy_coder");
    if (coder != 2 && coder != 3) continue;  // decoded by the C model only
    names.push_back(v.at("name"));
    const fs::path out = work / (names.back() + ".hlsdump");
    fs::remove(out);
    cmd += " " + dir + "/" + names.back() + "/stream.famc " + out.string();
  }
  cmd += " > " + (work / "famc_hls_sc.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "famc_hls_sc failed; see " << (work / "famc_hls_sc.log").string();
  size_t stage_files = 0;
  for (const auto& v : m.at("vectors")) {
    const std::string name = v.at("name");
    if (std::find(names.begin(), names.end(), name) == names.end()) continue;
    const std::string dump = (work / (name + ".hlsdump")).string();
    Decoded d;
    ASSERT_TRUE(famc_hls::read_dump(dump, d)) << name;
    EXPECT_EQ(d.code, 0u) << name << ": " << famc_hls::status_code_name(d.code) << " ("
                          << famc_hls::error_message(d.error) << ")";
    EXPECT_EQ(famc::test::md5_hex(d.position_bytes()), v.at("output_md5").get<std::string>()) << name;
    for (int st = 0; st < famc_hls::kNumDumpStages; ++st) {
      const std::string stage = famc_hls::dump_stage_name(static_cast<famc_hls::DumpStage>(st));
      const std::vector<uint8_t> got = read_file(dump + "." + stage + ".txt");
      const std::vector<uint8_t> want = read_file(dir + "/" + name + "/" + stage + ".txt");
      EXPECT_EQ(famc_hls::first_line_difference(std::string(got.begin(), got.end()), std::string(want.begin(), want.end())), "")
          << name << "/" << stage << ".txt";
      ++stage_files;
    }
  }
  std::printf("[ result   ] %zu vectors simulated in SystemC: output md5 and %zu stage dumps identical to the golden files\n",
              names.size(), stage_files);
}

TEST(HlsSystemC, EveryErrorVectorEndsWithItsError) {
  namespace fs = std::filesystem;
  const std::string dir = FAMC_VECTORS_DIR;
  const nlohmann::json m = famc::test::suite_manifest();
  const fs::path work = fs::path(FAMC_HLS_WORK_DIR) / "error_vectors";
  fs::create_directories(work);
  std::string cmd = std::string(FAMC_HLS_SC);
  for (const auto& v : m.at("error_vectors")) {
    const fs::path out = work / (v.at("name").get<std::string>() + ".hlsdump");
    fs::remove(out);
    cmd += " " + dir + "/" + v.at("folder").get<std::string>() + "/stream.famc " + out.string();
  }
  cmd += " > " + (work / "famc_hls_sc.log").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());  // no error vector decodes: exit 3
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 3) << "famc_hls_sc failed; see " << (work / "famc_hls_sc.log").string();
  size_t n = 0, adjusted = 0;
  for (const auto& v : m.at("error_vectors")) {
    const std::string name = v.at("name");
    Decoded d;
    ASSERT_TRUE(famc_hls::read_dump((work / (name + ".hlsdump")).string(), d)) << name;
    const std::vector<uint8_t> stream = read_file(dir + "/" + v.at("folder").get<std::string>() + "/stream.famc");
    const Reference ref = decode_reference(stream, false);
    const uint32_t want = expected_code(stream, ref);  // the C model's, unless this decoder's limits differ
    if (want != ref.out.code) {
      EXPECT_EQ(d.code, want) << name;
      ++adjusted;
    } else {
      EXPECT_EQ(std::string(famc_hls::status_code_name(d.code)), v.at("expected_error").get<std::string>()) << name;
      EXPECT_EQ(std::string(famc_hls::error_message(d.error)), v.at("check").get<std::string>()) << name;
    }
    ++n;
  }
  std::printf("[ result   ] %zu error vectors simulated back to back in SystemC: each ends with its error code and "
              "message (%zu above this decoder's limits: hw_limit / unsupported_version)\n", n, adjusted);
}

// The command lines of famc_hls_sc and famc_hls_run (hls/tb/famc_tb_cli.h): every option, input and
// output checked before the first cycle; the famc CLI's exit codes (0 decoded, 2 usage, 3 a stream did
// not decode, 4 I/O) with a line that says why.
TEST(HlsTools, CheckTheirCommandLineAndExitWithTheCliCodes) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(FAMC_HLS_WORK_DIR) / "tools";
  const famc_hls_test::ToolInputs in = famc_hls_test::tool_inputs(dir);
  const std::string &good = in.good, &cut = in.cut, &log = in.log;
  const std::string out = (dir / "out.hlsdump").string();
  auto sc = [&](const std::string& args) { return famc_hls_test::run_tool(std::string(FAMC_HLS_SC) + " " + args, log); };
  auto run = [&](const std::string& args) { return famc_hls_test::run_tool(std::string(FAMC_HLS_RUN) + " " + args, log); };

  famc_hls_test::ToolRun r = sc(good + " " + out);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("output md5"), std::string::npos) << r.out;
  r = sc(cut + " " + out);  // truncated: simulated to its end word, which says so, then exit 3
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("1 of 1 stream(s) did not decode"), std::string::npos) << r.err;
  Decoded d;
  ASSERT_TRUE(famc_hls::read_dump(out, d));
  EXPECT_NE(d.code, 0u);
  r = sc(good + " " + out + " " + cut + " " + (dir / "out2.hlsdump").string());
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  for (const char* bad : {"--max-cycles abc", "--max-cycles 0", "--max-cycles -5", "--bogus", "--max-cycles"}) {
    r = sc(std::string(bad) + " " + good + " " + out);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("famc_hls_sc: "), std::string::npos) << bad << ": " << r.err;
    EXPECT_EQ(r.out, "") << bad;  // nothing simulated
  }
  r = sc((dir / "nothere.famc").string() + " " + out);
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("cannot open"), std::string::npos) << r.err;
  r = sc(good + " " + (dir / "no_folder" / "x.hlsdump").string());
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("no folder"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");

  r = run(good);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  r = run(cut);
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  // a stream of bitstream version 2, which only the C model decodes: bad input, before any cycle
  const std::string v2 = FAMC_FROZEN_DIR "/../frozen_v2/chicken4_v2_k4.famc";
  for (const famc_hls_test::ToolRun& refused : {run(v2), sc(v2 + " " + out)}) {
    EXPECT_EQ(refused.code, 2) << refused.out << refused.err;
    EXPECT_NE(refused.err.find("bitstream version 2, which only the C model decodes"), std::string::npos) << refused.err;
    EXPECT_EQ(refused.out, "");
  }
  r = run("--table " + good + " " + cut);
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  for (const char* bad : {"--depths shallow", "--depths", "--bogus"}) {
    r = run(std::string(bad) + " " + good);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_EQ(r.out, "") << bad;
  }
  r = run((dir / "nothere.famc").string());
  EXPECT_EQ(r.code, 4) << r.err;
  r = run("--dump " + (dir / "no_folder" / "x.hlsdump").string() + " " + good);
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_EQ(r.out, "");
}

// famc_hls_run --json and famc_hls_sc --json: one document each, with the HLS model's figures
// (cycles, bins, busy and stall counts, FIFO peaks, output md5) as the model gives them in process.
TEST(HlsTools, JsonDocumentsHoldTheModelsFigures) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(FAMC_HLS_WORK_DIR) / "tools_json";
  const famc_hls_test::ToolInputs in = famc_hls_test::tool_inputs(dir);
  const std::vector<uint8_t>& whole = in.whole;
  const std::string &good = in.good, &cut = in.cut, &log = in.log;
  for (famc_hls::Depths depths : {famc_hls::Depths::standard, famc_hls::Depths::minimal}) {
    const famc_hls_test::HlsRun ref = famc_hls_test::decode_hls(whole, depths);
    famc_hls_test::ToolRun r = famc_hls_test::run_tool(
        std::string(FAMC_HLS_RUN) + " --json --depths " + famc_hls::depths_name(depths) + " " + good, log);
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("tool"), "famc_hls_run");
    EXPECT_EQ(j.at("exit_status"), "ok");
    EXPECT_EQ(j.at("config").at("name"), famc_hls::depths_name(depths));
    EXPECT_EQ(j.at("cycles"), ref.report.cycles);
    EXPECT_EQ(j.at("bins").at("regular"), ref.report.parser.bins_regular);
    EXPECT_EQ(j.at("bins").at("bypass"), ref.report.parser.bins_bypass);
    EXPECT_EQ(j.at("bins").at("terminate"), ref.report.parser.bins_terminate);
    const famc_hls::ProcessStats* stats[] = {&ref.report.parser, &ref.report.delta, &ref.report.dequant_idct,
                                             &ref.report.recon};
    ASSERT_EQ(j.at("processes").size(), 4u);
    for (size_t p = 0; p < 4; ++p) {
      const nlohmann::json& q = j.at("processes")[p];
      EXPECT_EQ(q.at("busy"), stats[p]->steps - stats[p]->stall_in - stats[p]->stall_out) << q;
      EXPECT_EQ(q.at("stall_in"), stats[p]->stall_in) << q;
      EXPECT_EQ(q.at("stall_out"), stats[p]->stall_out) << q;
    }
    const famc_hls::FifoReport* fifos[] = {&ref.report.fifo_parse, &ref.report.fifo_levels, &ref.report.fifo_samples,
                                           &ref.report.fifo_out};
    ASSERT_EQ(j.at("fifos").size(), 4u);
    for (size_t f = 0; f < 4; ++f) {
      EXPECT_EQ(j.at("fifos")[f].at("peak"), fifos[f]->peak) << j.at("fifos")[f];
      EXPECT_EQ(j.at("fifos")[f].at("depth"), fifos[f]->depth) << j.at("fifos")[f];
    }
    EXPECT_EQ(j.at("output_md5"), famc::test::md5_hex(ref.out.position_bytes()));
  }
  famc_hls_test::ToolRun r = famc_hls_test::run_tool(std::string(FAMC_HLS_RUN) + " --json " + cut, log);
  EXPECT_EQ(r.code, 3);
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("exit_status"), "decode_error");
  EXPECT_TRUE(j.at("output_md5").is_null());
  r = famc_hls_test::run_tool(std::string(FAMC_HLS_RUN) + " --json --depths shallow " + good, log);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(nlohmann::json::parse(r.out).at("exit_status"), "bad_input");

  r = famc_hls_test::run_tool(std::string(FAMC_HLS_SC) + " --json " + good + " " + (dir / "a.hlsdump").string() + " " +
                                  cut + " " + (dir / "b.hlsdump").string(),
                              log);
  EXPECT_EQ(r.code, 3) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("tool"), "famc_hls_sc");
  EXPECT_EQ(j.at("exit_status"), "decode_error");
  ASSERT_EQ(j.at("streams").size(), 2u);
  EXPECT_EQ(j.at("streams")[0].at("status").at("code"), "ok");
  EXPECT_EQ(j.at("streams")[0].at("output_md5"), famc::test::md5_hex(famc_hls_test::decode_hls(whole).out.position_bytes()));
  EXPECT_GT(j.at("streams")[0].at("cycles").get<uint64_t>(), 0u);
  EXPECT_EQ(j.at("streams")[1].at("status").at("code"), "truncated");
  EXPECT_TRUE(j.at("streams")[1].at("output_md5").is_null());
  EXPECT_GT(j.at("busy").at("parser").get<uint64_t>(), 0u);
}

// famc_hls_run --json's phases and frames (the HLS cycle model's per-phase figures): every phase's end
// cycle, cycles, bins, parser steps and busy cycles of each process, and every frame's cycles, equal
// `famc cycles --json --per frame`'s (whose phases are those of --per section and --per segment) on
// every frozen stream and vector, with the standard FIFOs and every FIFO of depth 1 (the two
// configurations the model has); each process's busy cycles over the phases sum to its total, the
// last phase ends at the end word's cycle. A mismatch names the stream, the depths, the phase and the field.
TEST(HlsTools, JsonPhasesAndFramesAreFamcCycles) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(FAMC_HLS_WORK_DIR) / "phases";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string log = (dir / "log").string();
  std::vector<std::pair<std::string, std::string>> streams;  // name, path
  for (const FrozenStream& f : frozen_streams()) {
    const fs::path p = dir / (f.name + ".famc");
    std::ofstream(p, std::ios::binary)
        .write(reinterpret_cast<const char*>(f.bytes.data()), static_cast<std::streamsize>(f.bytes.size()));
    streams.push_back({f.name, p.string()});
  }
  const nlohmann::json m = famc::test::suite_manifest();  // a local: a range-for over a temporary's member dangles
  for (const auto& v : m.at("vectors")) {
    const int coder = v.at("header").at("entropy_coder");
    if (coder == 2 || coder == 3) streams.push_back({v.at("name"), std::string(FAMC_VECTORS_DIR) + "/" +
                                                                        v.at("name").get<std::string>() + "/stream.famc"});
  }
  ASSERT_GT(streams.size(), 3u);
  static const char* const kProcess[4] = {"parser", "delta", "dequant_idct", "recon"};
  size_t runs = 0, phases = 0, frames = 0;
  for (const auto& [name, path] : streams)
    for (const char* depths : {"standard", "minimal"}) {
      const std::string what = name + " (" + depths + ")";
      famc_hls_test::ToolRun r =
          famc_hls_test::run_tool(std::string(FAMC_HLS_RUN) + " --json --depths " + depths + " " + path, log);
      ASSERT_EQ(r.code, 0) << what << ": " << r.err;
      const nlohmann::json run = nlohmann::json::parse(r.out);
      r = famc_hls_test::run_tool(std::string(FAMC_CLI) + " cycles --json --per frame --config " + depths + " " + path, log);
      ASSERT_EQ(r.code, 0) << what << ": " << r.err;
      const nlohmann::json est = nlohmann::json::parse(r.out);
      ASSERT_EQ(run.at("cycles"), est.at("cycles")) << what;
      const nlohmann::json &got = run.at("phases"), &want = est.at("phases");
      ASSERT_TRUE(got.is_array()) << what << ": phases " << got;
      ASSERT_EQ(got.size(), want.size()) << what << ": phases " << got << " against " << want;
      for (size_t p = 0; p < want.size(); ++p) {
        const std::string phase = want[p].at("name");
        EXPECT_EQ(got[p].at("name"), phase) << what;
        for (const char* field : {"segment", "first_frame", "frames", "bins", "parser_steps", "end_cycle", "cycles",
                                  "bins_per_cycle", "busy", "bottleneck"})
          EXPECT_EQ(got[p].at(field), want[p].at(field)) << what << ", phase " << phase << ": " << field << " differs";
      }
      EXPECT_EQ(got.back().at("end_cycle").get<uint64_t>() + 1, run.at("cycles").get<uint64_t>()) << what << ": the end word";
      for (int k = 1; k < 4; ++k) {
        uint64_t sum = 0;
        for (const nlohmann::json& ph : got) sum += ph.at("busy").at(kProcess[k]).get<uint64_t>();
        EXPECT_EQ(sum, run.at("processes")[k].at("busy").get<uint64_t>()) << what << ": " << kProcess[k] << "'s busy cycles";
      }
      EXPECT_EQ(run.at("frames"), est.at("frames")) << what;
      EXPECT_EQ(run.at("stream").at("segments"), est.at("stream").at("segments")) << what;
      ++runs;
      phases += want.size();
      frames += est.at("frames").size();
    }
  std::printf("[ result   ] %zu runs (%zu streams, standard and minimal FIFOs), %zu phases and %zu frames: equal to "
              "famc cycles'\n",
              runs, streams.size(), phases, frames);
}
