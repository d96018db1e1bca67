// famc_rtl_run: decodes famc streams with the RTL decoder (famc_dec_top, Verilated) and prints the
// status, the cycles and the per-process counters as famc_hls_run does; --table prints the same
// markdown rows (docs/hls_counts.md), --dump writes the output and the stage dumps in the vectors'
// formats (every stage: famc_rtl_dumps.h), so that `famc verify` checks them; --json
// prints one JSON document instead of the report, with the fields of `famc cycles --json`
// (hls/tb/famc_tb_json.h), its phases and frames included (from the probes: Report::phases).
//
//   famc_rtl_run [CONFIG] [--build B | --level N] [--x-seed S] [--seed S] [--stall P] [MEMORY] [--trace out.fst] [--dump DIR] [--json] STREAM.famc
//   famc_rtl_run --table [CONFIG] [--build B | --level N] [--seed S] [--stall P] [MEMORY] STREAM.famc [STREAM.famc ...]
//   famc_rtl_run --configs      the named configurations and the builds
//
// --level N: the first build of hardware level N of spec/profile.def (famc_dec_top's LEVEL: "famc" is
// level 1, "level2" level 2); with --build, the build must be of that level.
//
// CONFIG: --config NAME|FILE (a named configuration or a `key = value` file, cmodel/cycles/
// arch_config.h; default standard), then any of --bypass-per-cycle N, --idct-lanes N,
// --depth-bytes N, --depth-parse N, --depth-levels N, --depth-samples N, --depth-out N.
// --stall P: in every cycle the input has a gap and the output is not ready, each with probability P
// (the output must not change; the cycles do); at most 0.99 (famc_tb_cli.h: at 1 the testbench would
// never offer input).
// MEMORY: the testbench's memory behind the m_axi_* port (famc_axi_mem.h, docs/memory.md):
// --mem-latency N (cycles from an AR handshake to the first R beat and from a last W beat to B,
// default 20), --mem-jitter MAX (random extra latency 0 .. MAX per burst), --mem-ready P (probability
// per cycle of arready/awready/wready low and of an R beat or B withheld, 0 .. 0.99), --mem-outstanding N
// (read and write bursts outstanding at most, default 16), --mem-base ADDR (the window's address,
// cfg_mem_base_i, a multiple of 4096, default 0x80000000); the random timing is drawn from --seed.
// A protocol failure or an access outside the window fails the run as an assertion does.
// --x-seed S: every register, memory and X assignment of the model drawn from seed S before the
// decode (Decoder::randomise_initial_state); only the xrand build (-DFAMC_RTL_XRAND=ON) draws
// anything, so it needs --build xrand.
//
// Every option, input and output (the --trace file's folder, the --dump folder, created first) is
// checked before the first cycle. Exit codes, the famc CLI's (docs/rtl.md): 0 every stream decoded;
// 1 the design misbehaved (an assertion failed, a memory or output protocol error, a deadlock); 2 bad usage;
// 3 a stream did not decode (the decoder ended it with another status than ok); 4 a file could not be
// read, created or written.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "famc_hls_report.h"
#include "famc_rtl_decoder.h"
#include "famc_rtl_dumps.h"
#include "famc_tb_cli.h"
#include "famc_tb_json.h"
#include "spec/famc_profile.h"
#include "vectors/dumps.h"

namespace {

using famc_tb::IoError;
using famc_tb::UsageError;

constexpr const char* kUsage =
    "usage: famc_rtl_run [CONFIG] [--build B | --level N] [--x-seed S] [--seed S] [--stall P] [--trace OUT.fst] "
    "[--dump DIR] [--json] STREAM.famc\n"
    "       famc_rtl_run --table [CONFIG] [--build B | --level N] [--seed S] [--stall P] [MEMORY] STREAM.famc...\n"
    "       famc_rtl_run --configs\n"
    "CONFIG: --config NAME|FILE, --bypass-per-cycle N, --idct-lanes N, --depth-bytes N, --depth-parse N,\n"
    "        --depth-levels N, --depth-samples N, --depth-out N\n"
    "MEMORY: --mem-latency N (20), --mem-jitter MAX (0), --mem-ready P (0), --mem-outstanding N (16),\n"
    "        --mem-base ADDR (0x80000000); random memory timing from --seed\n"
    "--stall P: 0 .. 0.99. Exit codes: 0 every stream decoded; 1 an assertion, memory or output protocol\n"
    "error or deadlock; 2 bad usage; 3 a stream did not decode; 4 a file could not be read or written.\n";

void write_file(const std::string& path, const std::string& data) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw IoError("cannot create " + path + ": " + std::strerror(errno));
  const bool written = std::fwrite(data.data(), 1, data.size(), f) == data.size();
  if (std::fclose(f) != 0 || !written) throw IoError("cannot write " + path);
}

// The configuration's name: the named one it equals, else the --config file, else none.
famc_tb::Json config_json(const famc::cycles::ArchConfig& a, const std::string& file) {
  famc_tb::Json name = file.empty() ? famc_tb::Json(nullptr) : famc_tb::Json(file);
  for (const std::string& n : famc::cycles::preset_names()) {
    famc::cycles::ArchConfig p;
    famc::cycles::preset(n, p);
    if (p == a) name = n;
  }
  return famc::cycles::arch_config_json(a, name);
}

famc_tb::Json traffic_json(const famc_rtl::AxiCounts& c) {
  return {{"read", {{"bursts", c.read.bursts}, {"beats", c.read.beats}, {"bus_bytes", c.read.bytes}}},
          {"write",
           {{"bursts", c.write.bursts}, {"beats", c.write.beats}, {"bus_bytes", c.write.bytes}, {"bytes", c.written_bytes}}}};
}

// The memory model's options, traffic (total and per region of docs/memory.md) and failures; null
// for a build without the m_axi_* port.
famc_tb::Json memory_json(const famc_rtl::MemoryReport& m, const famc_rtl::MemoryOptions& o, uint64_t seed) {
  if (!m.port) return nullptr;
  famc_tb::Json doc = traffic_json(m.total);
  doc["data_width"] = m.data_w;
  doc["base"] = m.base;
  doc["window_bytes"] = m.size;
  doc["latency"] = o.latency;
  doc["jitter"] = o.jitter;
  doc["ready_gap"] = o.ready_gap;
  doc["outstanding"] = o.outstanding;
  doc["seed"] = seed;
  doc["regions"] = famc_tb::Json::array();
  for (size_t i = 0; i < m.regions.size(); ++i) {
    famc_tb::Json region = traffic_json(m.per_region[i]);
    region["name"] = m.regions[i].name;
    region["offset"] = m.regions[i].offset;
    region["size"] = m.regions[i].size;
    doc["regions"].push_back(std::move(region));
  }
  doc["peak_outstanding"] = {{"read", m.peak_reads}, {"write", m.peak_writes}};
  doc["protocol_failures"] = m.failures;
  doc["messages"] = m.messages;
  return doc;
}

void print_memory(const famc_rtl::MemoryReport& m, const famc_rtl::MemoryOptions& o) {
  if (!m.port) return;
  const bool accessed = m.total.read.bursts + m.total.write.bursts > 0;
  std::printf("  memory: AXI4 %d-bit at 0x%llx (%llu bytes), latency %u, jitter %u, ready gaps %g, outstanding %u%s\n",
              m.data_w, static_cast<unsigned long long>(m.base), static_cast<unsigned long long>(m.size), o.latency,
              o.jitter, o.ready_gap, o.outstanding, accessed ? "" : ": no access");
  auto line = [](const char* name, const famc_rtl::AxiCounts& c) {
    std::printf("    %-9s read %llu bursts %llu beats %llu bytes, written %llu bursts %llu beats %llu bytes (%llu strobed)\n",
                name, static_cast<unsigned long long>(c.read.bursts), static_cast<unsigned long long>(c.read.beats),
                static_cast<unsigned long long>(c.read.bytes), static_cast<unsigned long long>(c.write.bursts),
                static_cast<unsigned long long>(c.write.beats), static_cast<unsigned long long>(c.write.bytes),
                static_cast<unsigned long long>(c.written_bytes));
  };
  if (accessed) {
    line("total", m.total);
    for (size_t i = 0; i < m.regions.size(); ++i) line(m.regions[i].name.c_str(), m.per_region[i]);
    std::printf("    peak outstanding %u reads, %u writes\n", m.peak_reads, m.peak_writes);
  }
  if (m.failures) std::printf("  %llu memory failures:\n", static_cast<unsigned long long>(m.failures));
  for (const std::string& s : m.messages) std::printf("    %s\n", s.c_str());
}

int run(int argc, char** argv, bool& json) {
  std::vector<std::string> inputs;
  std::string dump_dir, build = "famc", config_file;
  bool table = false, build_given = false;
  uint64_t level = 0;  // --level: 0 = any
  famc_rtl::RunOptions opt;
  uint64_t x_seed = 0;
  bool x_seeded = false;
  famc_tb::Args args(argc, argv);
  while (args.more()) {
    const std::string a = args.next();
    if (a.rfind("--depth-", 0) == 0 || a == "--bypass-per-cycle" || a == "--idct-lanes") {
      std::string key = a.substr(2);
      for (char& c : key)
        if (c == '-') c = '_';
      const std::string e = famc::cycles::set_field(opt.arch, key, args.value(a));
      if (!e.empty()) throw UsageError(a + ": " + e);
    } else if (a == "--table") {
      table = true;
    } else if (a == "--json") {
      json = true;
    } else if (a == "--seed") {
      opt.seed = famc_tb::parse_count(a, args.value(a), "the seed of the stall pattern");
    } else if (a == "--x-seed") {
      x_seed = famc_tb::parse_count(a, args.value(a), "the seed of the initial state");
      x_seeded = true;
    } else if (a == "--stall") {
      opt.stall = famc_tb::parse_stall(a, args.value(a));
    } else if (a == "--mem-latency") {
      opt.memory.latency = static_cast<uint32_t>(
          famc_tb::parse_count(a, args.value(a), 1, 100000, "cycles from an AR handshake to its first R beat"));
    } else if (a == "--mem-jitter") {
      opt.memory.jitter = static_cast<uint32_t>(
          famc_tb::parse_count(a, args.value(a), 0, 100000, "the most random extra latency of a burst"));
    } else if (a == "--mem-ready") {
      opt.memory.ready_gap = famc_tb::parse_number(a, args.value(a), 0, famc_tb::kMaxStall,
                                                   "the probability per cycle of a memory ready low or a response withheld");
    } else if (a == "--mem-outstanding") {
      opt.memory.outstanding = static_cast<uint32_t>(
          famc_tb::parse_count(a, args.value(a), 1, 256, "the most read or write bursts outstanding"));
    } else if (a == "--mem-base") {
      opt.memory.base = static_cast<uint32_t>(
          famc_tb::parse_count(a, args.value(a), 0, 0xffffffffu, "the memory window's byte address"));
    } else if (a == "--trace") {
      opt.trace_path = args.value(a);
    } else if (a == "--config") {
      const std::string c = args.value(a);
      if (!famc::cycles::preset(c, opt.arch)) {
        const std::string e = famc::cycles::read_config_file(c, opt.arch);
        if (!e.empty()) throw UsageError("--config " + c + ": not a named configuration (--configs), and " + e);
        config_file = c;
      }
    } else if (a == "--build") {
      build = args.value(a);
      build_given = true;
    } else if (a == "--level") {
      level = famc_tb::parse_count(a, args.value(a), 1, famc::profile::kNumLevels, "a hardware level of spec/profile.def");
    } else if (a == "--configs") {
      for (const std::string& c : famc::cycles::preset_names()) {
        famc::cycles::ArchConfig arch;
        famc::cycles::preset(c, arch);
        std::printf("configuration %s: %s\n", c.c_str(), famc::cycles::describe(arch).c_str());
      }
      for (const std::string& b : famc_rtl::build_names())
        std::printf("build %s: %s (hardware level %d)\n", b.c_str(), famc_rtl::make_decoder(b)->description(),
                    famc_rtl::make_decoder(b)->level());
      return famc_tb::kExitOk;
    } else if (a == "--dump") {
      dump_dir = args.value(a);
    } else if (a == "--help" || a == "-h") {
      std::printf("%s", kUsage);
      return famc_tb::kExitOk;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option " + a);
    } else {
      inputs.push_back(a);
    }
  }
  if (inputs.empty()) throw UsageError("no stream given");
  if ((!dump_dir.empty() || !opt.trace_path.empty()) && inputs.size() != 1)
    throw UsageError("--dump and --trace take one stream");
  if (table && (!dump_dir.empty() || !opt.trace_path.empty())) throw UsageError("--table takes no --dump or --trace");
  if (json && (table || inputs.size() != 1)) throw UsageError("--json takes one stream, without --table");

  if (level != 0 && !build_given) {
    build.clear();
    for (const std::string& b : famc_rtl::build_names())
      if (build.empty() && static_cast<uint64_t>(famc_rtl::make_decoder(b)->level()) == level) build = b;
    if (build.empty()) throw UsageError("--level " + std::to_string(level) + ": no build of that hardware level here (--configs)");
  }
  const std::unique_ptr<famc_rtl::Decoder> dec = famc_rtl::make_decoder(build);
  if (!dec) throw UsageError("no build " + build + " here (--configs)");
  if (level != 0 && static_cast<uint64_t>(dec->level()) != level)
    throw UsageError("build " + build + " is of hardware level " + std::to_string(dec->level()) + ", not " +
                     std::to_string(level));
  if (x_seeded) {
    if (build != "xrand") throw UsageError("--x-seed needs --build xrand (the other builds start from zeros)");
    dec->randomise_initial_state(static_cast<uint32_t>(x_seed));
  }
  if (!opt.trace_path.empty() && !dec->can_trace())
    throw UsageError("build " + build + " is built without waveform tracing");
  const std::string fits = famc::cycles::check_within(opt.arch, dec->hardware());
  if (!fits.empty())
    throw UsageError("the configuration does not fit build " + build + " (" + dec->description() + "): " + fits);
  const std::string memory_fits = famc_rtl::check_memory(opt.memory, dec->level());
  if (!memory_fits.empty()) throw UsageError("--mem-base: " + memory_fits);
  // Every input and output is checked before the first cycle is simulated.
  std::vector<std::vector<uint8_t>> streams;
  for (const std::string& in : inputs) streams.push_back(famc_tb::read_stream_input(in));
  if (!opt.trace_path.empty()) famc_tb::check_output_file(opt.trace_path, "waveform");
  if (!dump_dir.empty()) famc_tb::prepare_output_folder(dump_dir, "dump folder");

  if (table) famc_hls::print_table_header();
  famc_tb::Outcome outcome;
  std::vector<famc_tb::Json> documents;  // --json: the stream's
  for (size_t k = 0; k < inputs.size(); ++k) {
    const std::string& in = inputs[k];
    const std::vector<uint8_t>& bytes = streams[k];
    famc_hls::Decoded out;
    famc_hls::Collector sink(out);
    famc::vectors::DecodeDump dumps;
    std::unique_ptr<famc::vectors::DumpWriter> writer;
    if (!dump_dir.empty()) {
      writer = std::make_unique<famc::vectors::DumpWriter>(dumps);
      opt.observer = &writer->observer();
    }
    const famc_rtl::Report r = dec->decode(bytes.data(), bytes.size(), sink, opt);
    const bool misbehaved = r.deadlock || r.watchdog || r.assertion_failures > 0 || r.memory.failures > 0 ||
                            !out.protocol_error.empty();
    std::string why = std::string(famc_hls::status_code_name(r.status.code)) + " (" +
                      famc_hls::error_message(r.status.error) + ", from " + famc_hls::process_name(r.status.process) + ")";
    if (r.assertion_failures) why += ", " + std::to_string(r.assertion_failures) + " assertion failures";
    if (r.memory.failures) why += ", " + std::to_string(r.memory.failures) + " memory failures (" + r.memory.messages.front() + ")";
    if (!out.protocol_error.empty()) why += ", output protocol error: " + out.protocol_error;
    outcome.add(in, misbehaved, r.ok(), why);
    if (json) {
      famc_tb::Json doc = famc_tb::report_json("famc_rtl_run", in, bytes.size(), out, r, false);
      // the phases and frames as famc cycles lists them (the stream header's segment_frames: byte 9)
      famc_tb::add_phases(doc, r.phases, r.ok(), out.F, bytes.size() > 9 ? bytes[9] : 0);
      doc["config"] = config_json(opt.arch, config_file);
      doc["build"] = build;
      doc["level"] = dec->level();
      doc["stall"] = {{"probability", opt.stall}, {"seed", opt.seed}};
      if (x_seeded) doc["x_seed"] = x_seed;
      doc["deadlock"] = r.deadlock;
      doc["watchdog"] = r.watchdog;
      doc["assertion_failures"] = r.assertion_failures;
      doc["memory"] = memory_json(r.memory, opt.memory, opt.seed);
      doc["protocol_error"] = out.protocol_error.empty() ? famc_tb::Json(nullptr) : famc_tb::Json(out.protocol_error);
      documents.push_back(std::move(doc));
    } else if (table) {
      famc_hls::print_table_row(famc_hls::short_name(in), out.V, out.F, r);
    } else {
      famc_hls::print_report(in, r, std::string("RTL ") + famc::cycles::describe(opt.arch));
      if (!out.protocol_error.empty()) std::printf("  output protocol error: %s\n", out.protocol_error.c_str());
      if (r.assertion_failures) std::printf("  %d assertion failures\n", r.assertion_failures);
      print_memory(r.memory, opt.memory);
      if (r.ok()) std::printf("  output md5 %s (positions, frame-major, coded vertex order, u16 little-endian)\n",
                              out.position_md5().c_str());
    }
    if (writer) {
      famc_rtl::write_imesh(*writer, out);
      writer->finish();
      const std::vector<uint8_t> pos = out.position_bytes();
      write_file(dump_dir + "/output.bin", std::string(pos.begin(), pos.end()));
      for (const famc::vectors::Stage stage : famc_rtl::kDumpedStages)
        for (const char* ext : {".txt", ".hex"}) {
          const std::string name = std::string(famc::vectors::stage_name(stage)) + ext;
          write_file(dump_dir + "/" + name, dumps.files[name]);
        }
    }
  }
  if (json) famc_tb::emit_json(documents.front(), outcome.code(), outcome.message());
  return famc_tb::finish("famc_rtl_run", outcome);
}

}  // namespace

int main(int argc, char** argv) {
  bool json = false;
  return famc_tb::run(
      "famc_rtl_run", [&] { return run(argc, argv, json); },
      [&](int code, const std::string& message) {
        if (json) famc_tb::emit_json({{"tool", "famc_rtl_run"}, {"schema_version", 1}}, code, message);
      });
}
