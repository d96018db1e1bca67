// `famc cycles`: the cycles the famc hardware decoder (rtl_sim/famc_dec_top) takes for a stream in a
// configuration, exactly as the RTL simulation counts them (cycles/cycle_model.h; docs/cycles.md), per
// section, segment or frame, with each process's busy and stall cycles, the bottleneck of each phase,
// the decode time and frame rate at a clock, the profile's worst case per frame, what a decoder of
// the stream has to hold and, at a level with external vertex memory, the memory traffic and the DRAM
// bandwidth (cycles/memory_traffic.h).
//
//   famc cycles STREAM [--config NAME|FILE] [--bypass-per-cycle N] [--idct-lanes N] [--depth-* N]
//                      [--clock 250MHz] [--fps 30] [--per frame|segment|section] [--level N]
//                      [--mem-width 64|128] [--threads N] [--json]
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "common/byte_source.h"
#include "common/stream_format.h"
#include "console.h"
#include "cycles/arch_config.h"
#include "cycles/cycle_model.h"
#include "cycles/memory_traffic.h"
#include "errors.h"
#include "json_report.h"

namespace famc::cli {
namespace {

using ull = unsigned long long;

struct CyclesOptions {
  std::string stream, config, clock, per = "section";
  std::optional<int> bypass, lanes, depth_bytes, depth_parse, depth_levels, depth_samples, depth_out;
  std::optional<double> fps;
  unsigned threads = 0;  // 0: every core
  int level = profile::decoder_level::rtl;  // the hardware level of the decoder estimated
  int mem_width = 64;                       // the external memory's data width in bits (64 or 128)
  bool json = false;
};

// "250MHz", "250 MHz", "1.2GHz", "800kHz", "250e6Hz": the clock in Hz. The unit is required: a bare
// "250" would be 250 Hz, almost never what was meant.
double parse_clock(const std::string& text) {
  std::string s;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  double scale = 0;
  for (const auto& [unit, f] : {std::pair<const char*, double>{"ghz", 1e9}, {"mhz", 1e6}, {"khz", 1e3}, {"hz", 1}}) {
    const std::string u = unit;
    if (s.size() > u.size() && s.compare(s.size() - u.size(), u.size(), u) == 0) {
      s.resize(s.size() - u.size());
      scale = f;
      break;
    }
  }
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size() || !(v > 0) || !std::isfinite(v))
    throw UsageError("--clock " + text + ": give a frequency with its unit, such as 250MHz, 1.2GHz or 800kHz");
  if (scale == 0)
    throw UsageError("--clock " + text + ": give the unit (Hz, kHz, MHz or GHz), e.g. " + text + "MHz");
  return v * scale;
}

// The configuration: a preset or a file, then the single knobs over it; checked.
cycles::ArchConfig configuration(const CyclesOptions& o, std::string& name) {
  cycles::ArchConfig a;
  name = "standard";
  if (!o.config.empty()) {
    if (cycles::preset(o.config, a)) {
      name = o.config;
    } else {
      std::ifstream probe(o.config);
      if (!probe) {
        std::string names;
        for (const std::string& n : cycles::preset_names()) names += (names.empty() ? "" : ", ") + n;
        throw UsageError("--config " + o.config + ": neither a configuration file nor a preset (" + names + ")");
      }
      const std::string err = cycles::read_config_file(o.config, a);
      if (!err.empty()) throw UsageError(err);
      name = o.config;
    }
  }
  bool changed = false;
  auto set = [&](const std::optional<int>& v, int& field) {
    if (v) {
      changed = changed || field != *v;
      field = *v;
    }
  };
  set(o.bypass, a.bypass_per_cycle);
  set(o.lanes, a.idct_lanes);
  set(o.depth_bytes, a.depth_bytes);
  set(o.depth_parse, a.depth_parse);
  set(o.depth_levels, a.depth_levels);
  set(o.depth_samples, a.depth_samples);
  set(o.depth_out, a.depth_out);
  const std::string err = cycles::check(a);
  if (!err.empty()) throw UsageError("configuration: " + err);
  if (changed) {
    name.clear();
    for (const std::string& n : cycles::preset_names()) {
      cycles::ArchConfig p;
      cycles::preset(n, p);
      if (p == a) name = n;
    }
  }
  return a;
}

std::vector<uint8_t> read_stream(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open " + path);
  std::vector<uint8_t> b{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw IoError("cannot read " + path);
  return b;
}

double ratio(uint64_t a, uint64_t b) { return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b); }

bool is_segment(const cycles::Phase& ph) { return ph.name.rfind("segment", 0) == 0; }

// The cycles of the frames: frame 0 (the I mesh) takes the header, I mesh and skinning phases; the P
// frames of a segment share its cycles (the decoder works on a segment's frames together: each
// vertex's rows cover all of them).
struct FrameCycles {
  uint32_t frame, segment;
  double cycles;
};
std::vector<FrameCycles> frame_cycles(const cycles::Estimate& e) {
  std::vector<FrameCycles> out;
  uint64_t first = 0;
  for (const cycles::Phase& ph : e.phases)
    if (ph.name == "header" || ph.name == "imesh" || ph.name == "skinning") first += ph.cycles;
  out.push_back({0, 0, static_cast<double>(first)});
  for (const cycles::Phase& ph : e.phases)
    if (is_segment(ph))
      for (uint32_t f = 0; f < ph.frames; ++f)
        out.push_back({ph.first_frame + f, ph.segment, ratio(ph.cycles, ph.frames)});
  return out;
}

// The P frames' rates: the slowest segment's cycles per frame (what a decoder must sustain when each
// segment has to be ready within its frames' time) and the mean over all P frames.
struct Rates {
  double worst_cycles_per_frame = 0, mean_cycles_per_frame = 0;
};
Rates p_frame_rates(const cycles::Estimate& e) {
  Rates r;
  uint64_t cycles = 0, frames = 0;
  for (const cycles::Phase& ph : e.phases)
    if (is_segment(ph) && ph.frames > 0) {
      r.worst_cycles_per_frame = std::max(r.worst_cycles_per_frame, ratio(ph.cycles, ph.frames));
      cycles += ph.cycles;
      frames += ph.frames;
    }
  r.mean_cycles_per_frame = ratio(cycles, frames);
  return r;
}

// The process names of cycles/cycle_model.h, by index.
const char* process_name(int p) { return cycles::process_name(static_cast<cycles::Process>(p)); }

Json config_json(const cycles::ArchConfig& a, const std::string& name) {
  return cycles::arch_config_json(a, name.empty() ? Json(nullptr) : Json(name));
}

Json phase_json(const cycles::Phase& ph) {
  Json busy = Json::object();
  for (int p = 0; p < cycles::kProcesses; ++p) busy[process_name(p)] = ph.busy[p];
  const uint64_t bins = ph.bins_regular + ph.bins_bypass + ph.bins_terminate;
  Json j = {{"name", ph.name},
            {"segment", is_segment(ph) ? Json(ph.segment) : Json(nullptr)},
            {"first_frame", is_segment(ph) ? Json(ph.first_frame) : Json(nullptr)},
            {"frames", ph.frames},
            {"bins", {{"regular", ph.bins_regular}, {"bypass", ph.bins_bypass}, {"terminate", ph.bins_terminate}}},
            {"parser_steps", ph.parser_steps},
            {"end_cycle", ph.end},
            {"cycles", ph.cycles},
            {"bins_per_cycle", ratio(bins, ph.cycles)},
            {"busy", busy},
            {"bottleneck", cycles::process_name(ph.bottleneck)}};
  return j;
}

void print_phase_rows(const cycles::Estimate& e, bool segments_only) {
  report("%-12s %7s %11s %12s %12s %6s %11s %11s %11s %11s  %s\n", segments_only ? "segment" : "section", "frames",
         "bins", "parser steps", "cycles", "bins/c", "busy parser", "delta", "idct", "recon", "bottleneck");
  for (const cycles::Phase& ph : e.phases) {
    if (segments_only && !is_segment(ph)) continue;
    const uint64_t bins = ph.bins_regular + ph.bins_bypass + ph.bins_terminate;
    report("%-12s %7u %11llu %12llu %12llu %6.3f %11llu %11llu %11llu %11llu  %s\n", ph.name.c_str(), ph.frames,
           (ull)bins, (ull)ph.parser_steps, (ull)ph.cycles, ratio(bins, ph.cycles), (ull)ph.busy[0], (ull)ph.busy[1],
           (ull)ph.busy[2], (ull)ph.busy[3], cycles::process_name(ph.bottleneck));
  }
}

// The bus bytes of a frame: frame 0 the I mesh and skinning sections', a P frame its segment's share.
double frame_memory_bytes(const cycles::MemoryTraffic& m, const FrameCycles& f) {
  if (f.frame == 0) return static_cast<double>(m.frame0_bus_bytes);
  const cycles::SectionTraffic& sec = m.sections[2 + f.segment];
  return ratio(sec.bus_bytes(), sec.frames);
}

// "812.3 MB/s", "3.42 GB/s" (decimal units, as DRAM bandwidth is quoted).
std::string rate_text(double bytes_per_second) {
  char b[64];
  if (bytes_per_second >= 1e9)
    std::snprintf(b, sizeof b, "%.3g GB/s", bytes_per_second / 1e9);
  else
    std::snprintf(b, sizeof b, "%.4g MB/s", bytes_per_second / 1e6);
  return b;
}

Json bus_json(const cycles::BusTraffic& t) {
  return {{"words", t.words}, {"beats", t.beats}, {"bursts", t.bursts}, {"bus_bytes", t.bus_bytes}, {"bytes", t.bytes}};
}

const char* memory_section_name(cycles::MemorySection s) {
  switch (s) {
    case cycles::MemorySection::imesh: return "imesh";
    case cycles::MemorySection::skinning: return "skinning";
    case cycles::MemorySection::segment: return "segment";
  }
  return "?";
}

// The memory table and the bandwidth (docs/cycles.md, "Memory traffic"): each section's bus bytes over
// its cycles; per frame at --fps, the peak bytes per cycle at --clock.
Json report_memory(const CyclesOptions& o, const cycles::Estimate& e, const cycles::MemoryTraffic& m, double clock_hz) {
  report("memory      external (level %d), %d-bit bus: bus bytes (beats x %d); the cycles are the decoder's compute "
         "alone (memory stalls are not modelled yet), so the bandwidth is an estimate\n",
         o.level, m.data_width, m.data_width / 8);
  report("%-12s %14s %14s %10s %10s %12s %11s\n", "section", "read bytes", "write bytes", "rd bursts", "wr bursts",
         "cycles", "bytes/cycle");
  double peak_per_cycle = 0;
  std::string peak_section, bound;
  // R and W each carry a beat per cycle at most: a section that needs more in either is memory-bound
  const double channel = m.data_width / 8.0;
  std::map<std::string, uint64_t> phase_cycles;
  for (const cycles::Phase& ph : e.phases) phase_cycles[ph.name] = ph.cycles;
  Json sections = Json::array(), segments = Json::array();
  for (const cycles::SectionTraffic& sec : m.sections) {
    const uint64_t cycles = phase_cycles[sec.name];
    const double per_cycle = ratio(sec.bus_bytes(), cycles), read_per_cycle = ratio(sec.read.bus_bytes, cycles),
                 write_per_cycle = ratio(sec.write.bus_bytes, cycles);
    if (per_cycle > peak_per_cycle) {
      peak_per_cycle = per_cycle;
      peak_section = sec.name;
    }
    const bool memory_bound = read_per_cycle > channel || write_per_cycle > channel;
    if (memory_bound) {
      char b[96];
      std::snprintf(b, sizeof b, "%s%s (%.3f read, %.3f written per cycle)", bound.empty() ? "" : ", ",
                    sec.name.c_str(), read_per_cycle, write_per_cycle);
      bound += b;
    }
    report("%-12s %14llu %14llu %10llu %10llu %12llu %11.3f\n", sec.name.c_str(), (ull)sec.read.bus_bytes,
           (ull)sec.write.bus_bytes, (ull)sec.read.bursts, (ull)sec.write.bursts, (ull)cycles, per_cycle);
    Json j = {{"name", sec.name},
              {"read_bytes", sec.read.bus_bytes},
              {"write_bytes", sec.write.bus_bytes},
              {"read", bus_json(sec.read)},
              {"write", bus_json(sec.write)},
              {"cycles", cycles},
              {"bytes_per_cycle", per_cycle},
              {"memory_bound", memory_bound}};
    if (sec.section == cycles::MemorySection::segment) {
      j["segment"] = sec.segment;
      j["first_frame"] = sec.first_frame;
      j["frames"] = sec.frames;
      j["bytes_per_frame"] = ratio(sec.bus_bytes(), sec.frames);
      segments.push_back(j);
    } else {
      sections.push_back(j);
    }
  }
  const double mean_per_cycle = ratio(m.read.bus_bytes + m.write.bus_bytes, e.cycles);
  report("%-12s %14llu %14llu %10llu %10llu %12llu %11.3f\n", "total", (ull)m.read.bus_bytes, (ull)m.write.bus_bytes,
         (ull)m.read.bursts, (ull)m.write.bursts, (ull)e.cycles, mean_per_cycle);
  report("per frame   mean %.1f bytes, peak %.1f bytes (frame %u); bytes per cycle mean %.3f, peak %.3f (%s); "
         "written bytes strobed %llu of %llu\n",
         m.mean_frame_bus_bytes, m.peak_frame_bus_bytes, m.peak_frame, mean_per_cycle, peak_per_cycle,
         peak_section.c_str(), (ull)m.write.bytes, (ull)m.write.bus_bytes);
  if (!bound.empty())
    report("bus         at most %.0f bytes per cycle each way; memory-bound, so longer than estimated: %s\n", channel,
           bound.c_str());
  Json at_clock = nullptr, at_fps = nullptr;
  if (clock_hz > 0) {
    at_clock = {{"hz", clock_hz},
                {"mean_bytes_per_second", mean_per_cycle * clock_hz},
                {"peak_bytes_per_second", peak_per_cycle * clock_hz}};
    report("dram        at %.6g MHz: %s mean, %s peak (bytes per cycle x clock)\n", clock_hz / 1e6,
           rate_text(mean_per_cycle * clock_hz).c_str(), rate_text(peak_per_cycle * clock_hz).c_str());
  }
  if (o.fps) {
    at_fps = {{"fps", *o.fps},
              {"mean_bytes_per_second", m.mean_frame_bus_bytes * *o.fps},
              {"peak_bytes_per_second", m.peak_frame_bus_bytes * *o.fps}};
    report("dram        at %.6g fps: %s mean, %s peak frame (bytes per frame x fps)\n", *o.fps,
           rate_text(m.mean_frame_bus_bytes * *o.fps).c_str(), rate_text(m.peak_frame_bus_bytes * *o.fps).c_str());
  }
  Json passes = Json::array();
  for (const cycles::MemoryPass& p : m.passes)
    passes.push_back({{"name", p.name},
                      {"section", memory_section_name(p.section)},
                      {"segment", p.section == cycles::MemorySection::segment ? Json(p.segment) : Json(nullptr)},
                      {"read", bus_json(p.read)},
                      {"write", bus_json(p.write)}});
  return {{"data_width", m.data_width},
          {"stalls_modelled", false},
          {"channel_bytes_per_cycle", channel},
          {"read_bytes", m.read.bus_bytes},
          {"write_bytes", m.write.bus_bytes},
          {"read", bus_json(m.read)},
          {"write", bus_json(m.write)},
          {"sections", sections},
          {"segments", segments},
          {"passes", passes},
          {"per_frame", {{"frame0_bytes", m.frame0_bus_bytes},
                         {"mean_bytes", m.mean_frame_bus_bytes},
                         {"peak_bytes", m.peak_frame_bus_bytes},
                         {"peak_frame", m.peak_frame}}},
          {"bytes_per_cycle", {{"mean", mean_per_cycle}, {"peak", peak_per_cycle}, {"peak_section", peak_section}}},
          {"bandwidth", {{"at_clock", at_clock}, {"at_fps", at_fps}}}};
}

int run_cycles(const CyclesOptions& o, JsonReport& json) {
  if (o.per != "frame" && o.per != "segment" && o.per != "section")
    throw UsageError("--per " + o.per + ": frame, segment or section");
  if (o.fps && !(*o.fps > 0)) throw UsageError("--fps: a frame rate above 0");
  const double clock_hz = o.clock.empty() ? 0.0 : parse_clock(o.clock);
  if (o.level < 1 || o.level > profile::kNumLevels)
    throw UsageError("--level " + std::to_string(o.level) + ": a hardware level of spec/profile.def, 1 .. " +
                     std::to_string(profile::kNumLevels));
  if (o.mem_width != 64 && o.mem_width != 128)
    throw UsageError("--mem-width " + std::to_string(o.mem_width) + ": the memory's data width in bits, 64 or 128");
  // At a level with external vertex memory a frame rate alone gives the DRAM bandwidth.
  const bool external = profile::level(o.level).vertex_memory == profile::VertexMemory::external;
  if (o.fps && clock_hz == 0 && !external)
    throw UsageError("--fps needs --clock (the frame rate is checked at a clock)");
  check_input(o.stream);
  std::string name;
  const cycles::ArchConfig arch = configuration(o, name);
  const std::vector<uint8_t> stream = read_stream(o.stream);
  // A version the C model decodes but the hardware does not: refused at its header (byte 4, "version").
  if (stream.size() > 4 && std::equal(kMagic, kMagic + 4, stream.begin()) && stream[4] != kBitstreamVersion &&
      stream[4] <= kBitstreamVersionMax)
    throw UsageError(o.stream + ": bitstream version " + std::to_string(stream[4]) +
                     "; the hardware decoder, and so famc cycles, decodes version 1 only (famc decode decodes it; "
                     "famc encode --bitstream-version 1 writes version 1)");
  json.body()["stream"] = {{"path", o.stream}, {"bytes", stream.size()}};
  json.body()["config"] = config_json(arch, name);
  json.body()["level"] = o.level;

  const cycles::Estimate e = cycles::estimate(stream.data(), stream.size(), arch, o.threads, o.level);
  if (e.status.error == ErrorId::hw_entropy_coder)
    throw UsageError(o.stream + ": an nary or coder1 stream; the hardware decoder, and so famc cycles, decodes "
                     "coder2 and coder3 streams only (famc encode --coder coder2|coder3)");
  if (!e.status.ok()) throw StreamError(e.status, o.stream + " does not decode, so it has no cycle count");
  const cycles::MemoryTraffic traffic =
      external ? cycles::memory_traffic(cycles::memory_stream(stream.data(), stream.size(), e), o.mem_width) : cycles::MemoryTraffic{};

  const uint64_t bins = e.bins_regular + e.bins_bypass + e.bins_terminate;
  report("stream      %s: %u vertices, 1 + %u frames, %u segment%s\n", o.stream.c_str(), e.vertices, e.frames,
         e.segments, e.segments == 1 ? "" : "s");
  report("config      %s%s%s; hardware level %d\n", name.empty() ? "" : name.c_str(), name.empty() ? "" : ": ",
         cycles::describe(arch).c_str(), o.level);
  report("cycles      %llu (famc_dec_top from reset to the end word; no input gaps, no output back-pressure)\n",
         (ull)e.cycles);
  report("bins        %llu (%llu regular + %llu bypass + %llu terminate): %.3f bins per cycle\n", (ull)bins,
         (ull)e.bins_regular, (ull)e.bins_bypass, (ull)e.bins_terminate, ratio(bins, e.cycles));
  report("process          steps         busy     stall in    stall out\n");
  Json processes = Json::array();
  for (int p = 0; p < cycles::kProcesses; ++p) {
    const cycles::ProcessCycles& c = e.process[p];
    report("%-12s %12llu %12llu %12llu %12llu\n", process_name(p), (ull)c.steps, (ull)c.busy, (ull)c.stall_in,
           (ull)c.stall_out);
    processes.push_back({{"name", process_name(p)},
                         {"steps", c.steps},
                         {"busy", c.busy},
                         {"stall_in", c.stall_in},
                         {"stall_out", c.stall_out}});
  }
  const std::pair<const char*, const cycles::FifoStats*> fifos[] = {
      {"parse", &e.parse}, {"levels", &e.levels}, {"samples", &e.samples}, {"out", &e.out}};
  Json fifo_list = Json::array();
  std::string fifo_line;
  for (const auto& [n, f] : fifos) {
    fifo_line += std::string(fifo_line.empty() ? "" : ", ") + n + " " + std::to_string(f->peak) + "/" +
                 std::to_string(f->depth);
    fifo_list.push_back({{"name", n}, {"depth", f->depth}, {"words", f->words}, {"peak", f->peak}});
  }
  report("FIFO peaks  %s (words held / depth)\n", fifo_line.c_str());
  json.body()["stream"]["vertices"] = e.vertices;
  json.body()["stream"]["p_frames"] = e.frames;
  json.body()["stream"]["segments"] = e.segments;
  json.body()["cycles"] = e.cycles;
  json.body()["bins"] = {{"regular", e.bins_regular},
                         {"bypass", e.bins_bypass},
                         {"terminate", e.bins_terminate},
                         {"per_cycle", ratio(bins, e.cycles)}};
  json.body()["processes"] = processes;
  json.body()["fifos"] = fifo_list;

  Json phases = Json::array();
  for (const cycles::Phase& ph : e.phases) phases.push_back(phase_json(ph));
  json.body()["phases"] = phases;
  const std::vector<FrameCycles> frames = frame_cycles(e);
  if (o.per == "frame") {
    report("frame      segment        cycles%s  (a segment's P frames share its cycles%s)\n",
           external ? "    bus bytes" : "", external ? " and memory traffic" : "");
    Json list = Json::array();
    for (const FrameCycles& f : frames) {
      report("%5u      %7s %13.1f", f.frame, f.frame == 0 ? "-" : std::to_string(f.segment).c_str(), f.cycles);
      Json j = {{"frame", f.frame}, {"segment", f.frame == 0 ? Json(nullptr) : Json(f.segment)}, {"cycles", f.cycles}};
      if (external) {
        report(" %12.1f", frame_memory_bytes(traffic, f));
        j["memory_bytes"] = frame_memory_bytes(traffic, f);
      }
      report("\n");
      list.push_back(j);
    }
    json.body()["frames"] = list;
  } else {
    print_phase_rows(e, o.per == "segment");
  }

  const Rates rates = p_frame_rates(e);
  Json clock = nullptr;
  if (clock_hz > 0) {
    const double seconds = static_cast<double>(e.cycles) / clock_hz;
    const double worst_fps = rates.worst_cycles_per_frame > 0 ? clock_hz / rates.worst_cycles_per_frame : 0;
    const double mean_fps = rates.mean_cycles_per_frame > 0 ? clock_hz / rates.mean_cycles_per_frame : 0;
    report("clock       %.6g MHz: the stream in %.3f ms, the I mesh frame in %.3f ms; P frames at %.1f fps "
           "(slowest segment), %.1f fps (mean)\n",
           clock_hz / 1e6, 1e3 * seconds, 1e3 * frames[0].cycles / clock_hz, worst_fps, mean_fps);
    clock = {{"hz", clock_hz},
             {"stream_seconds", seconds},
             {"imesh_frame_seconds", frames[0].cycles / clock_hz},
             {"p_frame_fps_slowest_segment", worst_fps},
             {"p_frame_fps_mean", mean_fps}};
    if (o.fps) {
      const bool keeps_up = worst_fps >= *o.fps;
      const double needed_hz = rates.worst_cycles_per_frame * *o.fps;
      report("fps         %.6g: %s (the slowest segment needs %.6g MHz for it)\n", *o.fps,
             keeps_up ? "keeps up" : "does NOT keep up", needed_hz / 1e6);
      clock["fps"] = {{"target", *o.fps}, {"keeps_up", keeps_up}, {"required_hz", needed_hz}};
    }
  }
  json.body()["p_frame_cycles"] = {{"slowest_segment", rates.worst_cycles_per_frame},
                                   {"mean", rates.mean_cycles_per_frame}};
  json.body()["clock"] = clock;
  if (external) {
    json.body()["memory"] = report_memory(o, e, traffic, clock_hz);
  } else {
    report("memory      none external: at hardware level %d the vertex state is on chip (--level 2 for the "
           "external-memory decoder's traffic)\n",
           o.level);
    json.body()["memory"] = nullptr;
  }

  // The level's worst case bounds this stream only when the stream is within the level's limits.
  const cycles::Needs& n = e.needs;
  const bool fits_profile = n.above_profile.empty();
  if (fits_profile) {
    report("worst case  %llu cycles per frame for the profile's largest stream (V %u, K %u, N %u, largest "
           "codes), which bounds this stream (within the profile)",
           (ull)e.worst_case_frame_cycles, profile::level(o.level).max_vertices, profile::kMaxClusters,
           profile::kMaxDctLength);
    if (clock_hz > 0)
      report(": %.2f fps at %.6g MHz", clock_hz / static_cast<double>(e.worst_case_frame_cycles), clock_hz / 1e6);
    report("\n");
  } else {
    report("worst case  none applies: the stream is above the hardware profile (below), so the profile's worst "
           "case does not bound it\n");
  }
  json.body()["fits_profile"] = fits_profile;
  json.body()["worst_case_frame_cycles"] = fits_profile ? Json(e.worst_case_frame_cycles) : Json(nullptr);

  report("needs       V %u, triangles %u, K %u, neighbours <= %u, W %llu, N <= %u, n <= %u: %llu memory bits\n",
         n.vertices, n.triangles, n.clusters, n.max_neighbours, (ull)n.weights, n.max_dct_length,
         n.max_segment_frames, (ull)n.memory_bits);
  Json memories = Json::array();
  for (const cycles::Needs::Memory& m : n.memories) memories.push_back({{"name", m.name}, {"bits", m.bits}});
  if (!n.above_profile.empty()) {
    std::string list;
    for (const std::string& s : n.above_profile) list += (list.empty() ? "" : "; ") + s;
    report("profile     above hardware level %d (its RTL decoder refuses it with hw_limit): %s\n", o.level,
           list.c_str());
  }
  if (n.level == 0)
    report("level       above every hardware level of spec/profile.def (1 .. %d): no hardware decoder takes it\n",
           profile::kNumLevels);
  else
    report("level       the stream needs hardware level %d (famc cycles --level %d)\n", n.level, n.level);
  json.body()["needs"] = {{"vertices", n.vertices},
                          {"triangles", n.triangles},
                          {"clusters", n.clusters},
                          {"max_neighbours", n.max_neighbours},
                          {"weights", n.weights},
                          {"max_dct_length", n.max_dct_length},
                          {"max_segment_frames", n.max_segment_frames},
                          {"memory_bits", n.memory_bits},
                          {"memories", memories},
                          {"above_profile", n.above_profile},
                          {"level", n.level == 0 ? Json(nullptr) : Json(n.level)}};
  return kExitOk;
}

}  // namespace

void add_cycles_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CyclesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "cycles", "Estimate the cycles of the famc hardware decoder (the RTL's count, exactly) for a stream and a configuration");
  cmd->add_option("STREAM", o->stream, "famc stream (coder2 or coder3)")->required();
  std::string presets;
  for (const std::string& n : cycles::preset_names()) presets += (presets.empty() ? "" : ", ") + n;
  cmd->add_option("--config", o->config, "A configuration: a preset (" + presets + ") or a key = value file (docs/cycles.md)");
  cmd->add_option("--bypass-per-cycle", o->bypass, "Bypass bins per cycle after a bin of the same element (0 .. 3)");
  cmd->add_option("--idct-lanes", o->lanes, "Inverse DCT multiply-accumulates per cycle (1, 2, 4 .. 64)");
  cmd->add_option("--depth-bytes", o->depth_bytes, "Depth of the input byte FIFO");
  cmd->add_option("--depth-parse", o->depth_parse, "Depth of the parser -> delta FIFO");
  cmd->add_option("--depth-levels", o->depth_levels, "Depth of the delta -> dequant_idct FIFO");
  cmd->add_option("--depth-samples", o->depth_samples, "Depth of the dequant_idct -> recon FIFO");
  cmd->add_option("--depth-out", o->depth_out, "Depth of the output FIFO");
  cmd->add_option("--clock", o->clock, "Clock frequency with its unit (250MHz, 1.2GHz, 800kHz): decode time and frame rate");
  cmd->add_option("--fps", o->fps,
                  "Frame rate to check the decoder keeps up with (needs --clock), and at an external-memory "
                  "level the DRAM bandwidth it needs");
  cmd->add_option("--level", o->level,
                  "The hardware level of the decoder (spec/profile.def; default " +
                      std::to_string(profile::decoder_level::rtl) + "): its limits and worst case");
  cmd->add_option("--mem-width", o->mem_width,
                  "Data width in bits of the external memory at a level that has one (64 or 128; default 64): "
                  "its traffic and bandwidth");
  cmd->add_option("--per", o->per, "Rows of the table: section (default), segment or frame");
  cmd->add_option("--threads", o->threads,
                  "N > 1: parse the skinning section and the segments (on N - 1 threads) beside the I mesh and "
                  "the pipeline model (default: 0, every core; 1: one thread; the same estimate for any N)");
  add_json_flag(cmd, o->json);
  cmd->callback([o, &exit_code] {
    JsonReport json("cycles", o->json);
    exit_code = run_command([&] { return run_cycles(*o, json); }, &json);
  });
}

}  // namespace famc::cli
