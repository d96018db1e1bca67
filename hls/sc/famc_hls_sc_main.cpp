// famc_hls_sc: the SystemC simulation of the famc HLS decoder and its testbench.
//
//   famc_hls_sc [--minimal-depths] [--stages] [--max-cycles N] [--json] IN1.famc OUT1.hlsdump [IN2.famc OUT2.hlsdump ...]
//
// --json prints one JSON document instead of the report (famc_tb_json.h's envelope): "streams", one
// {"stream": {"path", "bytes", "vertices", "p_frames"}, "status", "cycles", "output_md5",
// "protocol_error"} per stream, and "busy" {parser, delta, dequant_idct, recon} over the simulation.
//
// --stages also writes the stage dumps of each stream in the text format of the conformance vectors,
// OUTi.hlsdump.<stage>.txt for the stages bins, levels, coeffs, idct, pred, recon (probes attached
// to the four SC_MODULEs' processes, stream by stream).
//
// A clocked source thread feeds the streams one after the other into the decoder's byte FIFO (each
// followed by its end-of-stream marker); a clocked sink thread collects the output words of each stream
// and writes them as a dump (tb/famc_hls_output.h), then stops the simulation after the last one. A
// watchdog stops it if no output word appears for --max-cycles cycles (default 50 000 000): a hang is
// reported as an error, never waited out. Options, inputs and the outputs' folders are checked before
// the simulation starts. Exit codes, the famc CLI's (hls/README.md): 0 every stream decoded (status
// ok); 1 a hang or an output protocol error; 2 bad usage; 3 a stream did not decode (refused,
// truncated, above the profile: its dump holds the status); 4 a file could not be read or written.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <systemc>
#include <vector>

#include "famc_hls_output.h"
#include "famc_hls_sc.h"
#include "famc_hls_stage_dump.h"
#include "famc_tb_cli.h"
#include "famc_tb_json.h"

using namespace famc_hls;

namespace {

struct Job {
  std::string in, out;
  std::vector<uint8_t> bytes;
  std::unique_ptr<StageDumper> stages;
};

class Testbench : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk;
  sc_core::sc_fifo_out<InByte> to_dut;
  sc_core::sc_fifo_in<OutToken> from_dut;
  sc_core::sc_in<sc_dt::sc_uint<16>> status;
  sc_core::sc_in<bool> status_valid;

  SC_HAS_PROCESS(Testbench);
  Testbench(sc_core::sc_module_name nm, std::vector<Job>& jobs, uint64_t max_idle, bool text)
      : sc_core::sc_module(nm), jobs_(jobs), max_idle_(max_idle), text_(text) {
    SC_CTHREAD(source, clk.pos());
    SC_CTHREAD(sink, clk.pos());
  }

  bool hang = false;
  bool all_done = false;
  famc_tb::Outcome outcome;
  size_t write_errors = 0;
  famc_tb::Json streams = famc_tb::Json::array();  // for --json

 private:
  void source() {
    for (const Job& j : jobs_) {
      size_t i = 0;
      bool eos = false;
      while (!eos) {
        if (to_dut.num_free() > 0) {
          InByte b;
          if (i < j.bytes.size()) {
            b.data = j.bytes[i++];
            b.eos = false;
          } else {
            b.data = 0;
            b.eos = true;
            eos = true;
          }
          to_dut.write(b);
        }
        wait();
      }
    }
    for (;;) wait();
  }

  void sink() {
    uint64_t cycle = 0, last_progress = 0, stream_start = 0;
    for (size_t s = 0; s < jobs_.size(); ++s) {
      Decoded d;
      Collector c(d);
      bool end = false;
      while (!end) {
        wait();
        ++cycle;
        if (from_dut.num_available() > 0) {
          const OutToken t = from_dut.read();
          c.on_token(t);
          last_progress = cycle;
          end = kind_of(t) == famc::OutKind::end;
        } else if (cycle - last_progress > max_idle_) {
          std::fprintf(stderr, "famc_hls_sc: %s: no output for %llu cycles: hang\n", jobs_[s].in.c_str(),
                       static_cast<unsigned long long>(max_idle_));
          hang = true;
          sc_core::sc_stop();
          for (;;) wait();
        }
      }
      d.cycles = cycle - stream_start;
      stream_start = cycle;
      if (text_) {
        std::printf("famc_hls_sc: %s: %s (%s, from %s), %llu cycles\n", jobs_[s].in.c_str(), status_code_name(d.code),
                    error_message(d.error), process_name(d.process), static_cast<unsigned long long>(d.cycles));
        if (d.code == 0) std::printf("famc_hls_sc: %s: output md5 %s\n", jobs_[s].in.c_str(), d.position_md5().c_str());
      }
      streams.push_back(
          {{"stream", {{"path", jobs_[s].in}, {"bytes", jobs_[s].bytes.size()}, {"vertices", d.V}, {"p_frames", d.F}}},
           {"status",
            {{"code", status_code_name(d.code)}, {"error", error_message(d.error)}, {"process", process_name(d.process)}}},
           {"cycles", d.cycles},
           {"output_md5", d.code == 0 ? famc_tb::Json(d.position_md5()) : famc_tb::Json(nullptr)},
           {"protocol_error", d.protocol_error.empty() ? famc_tb::Json(nullptr) : famc_tb::Json(d.protocol_error)}});
      std::string why = std::string(status_code_name(d.code)) + " (" + error_message(d.error) + ", from " +
                        process_name(d.process) + ")";
      if (!d.protocol_error.empty()) {
        if (text_) std::printf("famc_hls_sc: %s: output protocol: %s\n", jobs_[s].in.c_str(), d.protocol_error.c_str());
        why += ", output protocol error: " + d.protocol_error;
      }
      outcome.add(jobs_[s].in, !d.protocol_error.empty(), d.code == 0, why);
      if (!write_dump(jobs_[s].out, d)) {
        std::fprintf(stderr, "famc_hls_sc: cannot write %s\n", jobs_[s].out.c_str());
        ++write_errors;
      }
      if (jobs_[s].stages && !jobs_[s].stages->write(jobs_[s].out + ".")) {
        std::fprintf(stderr, "famc_hls_sc: cannot write the stage dumps of %s\n", jobs_[s].out.c_str());
        ++write_errors;
      }
    }
    all_done = true;
    sc_core::sc_stop();
    for (;;) wait();
  }

  std::vector<Job>& jobs_;
  uint64_t max_idle_;
  bool text_;
};

int run(int argc, char* argv[], bool& minimal, bool& stages, bool& json, uint64_t& max_idle, std::vector<Job>& jobs) {
  std::vector<std::string> files;
  famc_tb::Args args(argc, argv);
  while (args.more()) {
    const std::string a = args.next();
    if (a == "--minimal-depths") {
      minimal = true;
    } else if (a == "--stages") {
      stages = true;
    } else if (a == "--json") {
      json = true;
    } else if (a == "--max-cycles") {
      max_idle = famc_tb::parse_count(a, args.value(a), 1, UINT64_MAX, "the cycles without an output word that make a hang");
    } else if (a == "--help" || a == "-h") {
      std::printf("usage: famc_hls_sc [--minimal-depths] [--stages] [--max-cycles N] [--json] IN.famc OUT.hlsdump [...]\n"
                  "Exit codes: 0 every stream decoded; 1 a hang or an output protocol error; 2 bad usage;\n"
                  "3 a stream did not decode; 4 a file could not be read or written.\n");
      return famc_tb::kExitOk;
    } else if (!a.empty() && a[0] == '-') {
      throw famc_tb::UsageError("unknown option " + a);
    } else {
      files.push_back(a);
    }
  }
  if (files.empty() || files.size() % 2 != 0) throw famc_tb::UsageError("give pairs IN.famc OUT.hlsdump");
  for (size_t i = 0; i < files.size(); i += 2) {
    Job j;
    j.in = files[i];
    j.out = files[i + 1];
    j.bytes = famc_tb::read_stream_input(j.in);
    famc_tb::check_output_file(j.out, "dump");
    if (stages) j.stages = std::make_unique<StageDumper>();
    jobs.push_back(std::move(j));
  }
  return -1;  // go on: simulate
}

}  // namespace

int sc_main(int argc, char* argv[]) {
  sc_core::sc_report_handler::set_actions("/IEEE_Std_1666/deprecated", sc_core::SC_DO_NOTHING);
  bool minimal = false, stages = false, json = false;
  uint64_t max_idle = 50000000;
  std::vector<Job> jobs;
  const famc_tb::Json envelope = {{"tool", "famc_hls_sc"}, {"schema_version", 1}};
  const int early = famc_tb::run(
      "famc_hls_sc", [&] { return run(argc, argv, minimal, stages, json, max_idle, jobs); },
      [&](int code, const std::string& message) {
        if (json) famc_tb::emit_json(envelope, code, message);
      });
  if (early >= 0) return early;
  if (json) {  // stdout carries the document alone: no banner, no "simulation stopped" line
    setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
    sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  }

  sc_core::sc_clock clk("clk", 10, sc_core::SC_NS);  // 100 MHz
  sc_core::sc_fifo<InByte> in_fifo("in_fifo", minimal ? 1 : kDepthBytes);
  sc_core::sc_fifo<OutToken> out_fifo("out_fifo", minimal ? 1 : kDepthOut);
  sc_core::sc_signal<sc_dt::sc_uint<16>> status("status");
  sc_core::sc_signal<bool> status_valid("status_valid");
  auto dut = std::make_unique<FamcHlsDecoder>("famc_hls_decoder", minimal);
  auto tb = std::make_unique<Testbench>("testbench", jobs, max_idle, !json);
  std::vector<Probe*> probes;
  for (const Job& j : jobs) probes.push_back(j.stages.get());
  if (stages) {
    dut->parser.probes = &probes;
    dut->delta.probes = &probes;
    dut->dequant_idct.probes = &probes;
    dut->recon.probes = &probes;
  }
  dut->clk(clk);
  dut->in(in_fifo);
  dut->out(out_fifo);
  dut->status(status);
  dut->status_valid(status_valid);
  tb->clk(clk);
  tb->to_dut(in_fifo);
  tb->from_dut(out_fifo);
  tb->status(status);
  tb->status_valid(status_valid);

  sc_core::sc_start();
  if (json) {
    int code = tb->hang || !tb->all_done ? famc_tb::kExitCheckFailed : tb->outcome.code();
    if (tb->write_errors > 0 && code != famc_tb::kExitCheckFailed) code = famc_tb::kExitIoError;
    famc_tb::Json doc = envelope;
    doc["config"] = {{"depths", minimal ? "minimal" : "standard"}};
    doc["streams"] = tb->streams;
    doc["busy"] = {{"parser", dut->parser.busy_cycles},
                   {"delta", dut->delta.busy_cycles},
                   {"dequant_idct", dut->dequant_idct.busy_cycles},
                   {"recon", dut->recon.busy_cycles}};
    famc_tb::emit_json(doc, code, tb->hang ? "a hang (no output word for --max-cycles cycles)" : tb->outcome.message());
  } else {
    std::printf("famc_hls_sc: %zu stream(s), %s, simulated %s; busy cycles parser %llu delta %llu dequant_idct %llu recon %llu\n",
              jobs.size(), minimal ? "minimal FIFO depths" : "standard FIFO depths",
              sc_core::sc_time_stamp().to_string().c_str(), static_cast<unsigned long long>(dut->parser.busy_cycles),
              static_cast<unsigned long long>(dut->delta.busy_cycles),
              static_cast<unsigned long long>(dut->dequant_idct.busy_cycles),
              static_cast<unsigned long long>(dut->recon.busy_cycles));
  }
  if (tb->hang || !tb->all_done) return famc_tb::kExitCheckFailed;
  if (tb->write_errors > 0 && tb->outcome.code() != famc_tb::kExitCheckFailed) return famc_tb::kExitIoError;
  return famc_tb::finish("famc_hls_sc", tb->outcome);
}
