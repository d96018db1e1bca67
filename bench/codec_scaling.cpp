// codec_scaling: how encode time, decode time and peak memory grow with the number of frames and the
// number of vertices. A plain program (not Google Benchmark) that prints a table; see bench/README.md.
//
// Input: the dance sequence (7061 vertices, 201 frames). Two series are derived from it:
//   frames   : k x 201 frames (k = 1, 2, 5, 10) by repeating the frames forwards then backwards
//              (ping-pong: 0..200, 199..0, 1..200, ...), so that the motion stays continuous;
//   vertices : k x 7061 vertices and k x 14118 triangles (k = 1, 2, 5, 10) on the first 65 frames, by
//              tiling k offset copies of the mesh side by side on a near-square grid in the x-z plane
//              (copy j moved by (column * 1.1 * width_x, 0, row * 1.1 * width_z), bounding box over all
//              frames), so that the copies do not overlap and the bounding box stays compact.
// Every row is encoded (EncoderConfig: quant_bits 8, clusters K = 16 as in bench_codec, threads from
// --threads, default 1, the rest at defaults: the rate-distortion encoder) and the stream decoded with
// decode_stream from memory into a sink that only touches the output.
//
// Isolation: every encode and every decode runs in its own forked child. The child builds what it
// needs (the derived mesh, or it holds only the stream), releases the inherited dance mesh (and returns
// the freed pages to the kernel with malloc_trim), resets its
// peak-RSS counter (writing "5" to /proc/self/clear_refs) and reads VmHWM from /proc/self/status after
// the measured call: "peak" is the process's resident high-water mark during the call, which includes
// the program image and, for the encoder, its input mesh (the API takes the whole AnimatedMesh), and
// "work" is peak minus the resident size just before the call. When clear_refs is not available the
// child's ru_maxrss from wait4 is used instead (then the inherited memory is included; the table says
// so). Times are wall-clock (steady_clock) around encode_animation / decode_stream only; the decode
// time is the minimum of up to 3 runs within the same child (runs repeat until 1 s has been spent).
// The process CPU time of the same calls is measured too (the encode's is printed: on a shared machine
// it is the steadier figure, and the growth criterion, 10x the vertices in at most 11x the time, is
// read from it); the last column gives the larger wall/CPU ratio of the row's encode and decode (about
// 1.00 on a quiet machine with one encoder thread; more means the run was competing for a core and its
// wall times are inflated). The machine (lscpu's model name) is printed above the table.
// The decoded output is checked against the encoder's reconstruction (an order-independent xor).
//
// Usage: codec_scaling [--dance=DIR] [--clusters=K] [--quant=Q] [--tile-frames=N] [--factors=1,2,5,10]
//                      [--only=frames|vertices] [--threads=N]
#include <malloc.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/byte_source.h"
#include "dec/decoder.h"
#include "enc/encoder.h"
#include "io/mesh_io.h"
#include "machine.h"
#include "tiling.h"
#include "touch_sink.h"

#ifndef FAMC_BENCH_DANCE_DIR
#define FAMC_BENCH_DANCE_DIR ""
#endif

namespace famc {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// A field of /proc/self/status in kB ("VmHWM", "VmRSS"); -1 when unavailable.
long status_kb(const char* field) {
  std::ifstream f("/proc/self/status");
  std::string line;
  const size_t n = std::strlen(field);
  while (std::getline(f, line))
    if (line.compare(0, n, field) == 0 && line.size() > n && line[n] == ':') return std::atol(line.c_str() + n + 1);
  return -1;
}

bool reset_peak_rss() {
  std::ofstream f("/proc/self/clear_refs");
  if (!f) return false;
  f << "5";
  f.close();
  return static_cast<bool>(f);
}

// ---- derived sequences

AnimatedMesh ping_pong(const AnimatedMesh& base, uint32_t frames) {
  AnimatedMesh m;
  m.num_vertices = base.num_vertices;
  m.triangles = base.triangles;
  const uint32_t n = static_cast<uint32_t>(base.frames.size());
  const uint32_t period = n > 1 ? 2 * (n - 1) : 1;
  m.frames.reserve(frames);
  for (uint32_t i = 0; i < frames; ++i) {
    uint32_t f = i % period;
    if (f >= n) f = period - f;
    m.frames.push_back(base.frames[f]);
  }
  return m;
}

// ---- the measured children

struct Options {
  std::string dance = FAMC_BENCH_DANCE_DIR;
  uint32_t clusters = 16;
  int quant = 8;
  uint32_t tile_frames = 65;
  std::vector<uint32_t> factors = {1, 2, 5, 10};
  std::string only;
  uint32_t threads = 1;  // encoder threads
};

struct Row {
  std::string series;
  uint32_t factor = 1, frames = 0, vertices = 0;
  uint64_t bytes = 0;
  double enc_s = 0, enc_cpu = 0, dec_s = 0;
  double contention = 0;  // max(wall / CPU) of the encode and the decode
  long enc_peak_kb = 0, enc_work_kb = 0, dec_peak_kb = 0, dec_work_kb = 0;
  bool ok = false;
  std::string error;
};

// What a child reports through its pipe (plus, for the encoder, the stream bytes after it).
struct ChildReport {
  int32_t ok = 0;
  int32_t clear_refs_ok = 0;  // the peak was reset before the call
  double seconds = 0, cpu = 0;
  int64_t peak_kb = -1, before_kb = -1;
  uint32_t checksum = 0;
  uint32_t frames = 0, vertices = 0;
  uint64_t stream_bytes = 0;
  char error[200] = {};
};

bool write_all(int fd, const void* p, size_t n) {
  const char* c = static_cast<const char*>(p);
  while (n) {
    const ssize_t w = ::write(fd, c, n);
    if (w <= 0) return false;
    c += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

bool read_all(int fd, void* p, size_t n) {
  char* c = static_cast<char*>(p);
  while (n) {
    const ssize_t r = ::read(fd, c, n);
    if (r <= 0) return false;
    c += r;
    n -= static_cast<size_t>(r);
  }
  return true;
}

uint32_t xor_of(const GridFrames& g) {
  uint32_t acc = 0;
  for (const auto& f : g)
    for (const auto& p : f) acc ^= static_cast<uint32_t>(p[0] ^ p[1] ^ p[2]);
  return acc;
}

using bench::TouchSink;

bool g_have_clear_refs = true;

// Runs `body` in a forked child that writes a ChildReport (and maybe extra bytes) to the pipe.
// Returns the report; `extra` receives the stream bytes when the child sends them. ru_maxrss of the
// child (wait4) is returned in `ru_kb`.
template <class Body>
ChildReport run_child(Body body, std::vector<uint8_t>* extra, long& ru_kb) {
  ChildReport rep;
  int fds[2];
  if (pipe(fds) != 0) {
    std::snprintf(rep.error, sizeof rep.error, "pipe failed");
    return rep;
  }
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    ::close(fds[0]);
    std::vector<uint8_t> bytes;
    ChildReport r = body(bytes);
    write_all(fds[1], &r, sizeof r);
    if (!bytes.empty()) write_all(fds[1], bytes.data(), bytes.size());
    ::close(fds[1]);
    std::_Exit(0);
  }
  ::close(fds[1]);
  bool got = read_all(fds[0], &rep, sizeof rep);
  if (got && extra && rep.stream_bytes) {
    extra->resize(rep.stream_bytes);
    got = read_all(fds[0], extra->data(), extra->size());
  }
  ::close(fds[0]);
  int status = 0;
  struct rusage ru {};
  wait4(pid, &status, 0, &ru);
  ru_kb = ru.ru_maxrss;
  if (!got || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    rep.ok = 0;
    if (!rep.error[0]) std::snprintf(rep.error, sizeof rep.error, "child failed (status 0x%x)", status);
  }
  return rep;
}

Row measure(const std::string& series, uint32_t factor, AnimatedMesh& base, const Options& opt) {
  Row row;
  row.series = series;
  row.factor = factor;

  // Encode child: build the derived mesh, drop the base, reset the peak, encode.
  std::vector<uint8_t> stream;
  long ru_kb = 0;
  ChildReport enc = run_child(
      [&](std::vector<uint8_t>& out) {
        ChildReport r;
        try {
          AnimatedMesh m = series == "frames" ? ping_pong(base, factor * static_cast<uint32_t>(base.frames.size()))
                                              : tiled(base, factor, opt.tile_frames);
          std::vector<std::vector<Position>>().swap(base.frames);  // release the inherited mesh
          malloc_trim(0);  // and hand its pages back, so that they are not counted as resident
          r.frames = static_cast<uint32_t>(m.frames.size());
          r.vertices = m.num_vertices;
          EncoderConfig cfg;
          cfg.quant_bits = opt.quant;
          cfg.clusters = opt.clusters;
          cfg.threads = opt.threads;
          r.clear_refs_ok = reset_peak_rss();
          r.before_kb = status_kb("VmRSS");
          const auto t0 = Clock::now();
          const double c0 = cpu_seconds();
          EncodeResult res = encode_animation(m, cfg);
          r.cpu = cpu_seconds() - c0;
          r.seconds = seconds_since(t0);
          r.peak_kb = status_kb("VmHWM");
          r.checksum = xor_of(res.reconstruction);
          r.stream_bytes = res.stream.size();
          out = std::move(res.stream);
          r.ok = 1;
        } catch (const std::exception& e) {
          std::snprintf(r.error, sizeof r.error, "encode: %s", e.what());
        }
        return r;
      },
      &stream, ru_kb);
  row.frames = enc.frames;
  row.vertices = enc.vertices;
  row.bytes = enc.stream_bytes;
  row.enc_s = enc.seconds;
  row.enc_cpu = enc.cpu;
  row.contention = enc.cpu > 0 ? enc.seconds / enc.cpu : 0;
  if (!enc.clear_refs_ok) g_have_clear_refs = false;
  row.enc_peak_kb = g_have_clear_refs ? enc.peak_kb : ru_kb;
  row.enc_work_kb = enc.peak_kb - enc.before_kb;
  if (!enc.ok) {
    row.error = enc.error;
    return row;
  }

  // Decode child: holds the stream (inherited), drops the base, resets the peak, decodes.
  ChildReport dec = run_child(
      [&](std::vector<uint8_t>&) {
        ChildReport r;
        std::vector<std::vector<Position>>().swap(base.frames);
        malloc_trim(0);
        r.clear_refs_ok = reset_peak_rss();
        r.before_kb = status_kb("VmRSS");
        double best = 1e300, best_cpu = 0, spent = 0;
        for (int run = 0; run < 3 && (run == 0 || spent < 1.0); ++run) {
          MemoryByteSource src(stream.data(), stream.size());
          TouchSink sink;
          const auto t0 = Clock::now();
          const double c0 = cpu_seconds();
          const Status st = decode_stream(src, sink);
          const double c = cpu_seconds() - c0;
          const double s = seconds_since(t0);
          spent += s;
          if (s < best) best = s, best_cpu = c;
          if (!st.ok()) {
            std::snprintf(r.error, sizeof r.error, "decode: %s: %s", status_code_name(st.code), st.message);
            return r;
          }
          r.checksum = sink.acc;
        }
        r.peak_kb = status_kb("VmHWM");
        r.seconds = best;
        r.cpu = best_cpu;
        r.ok = 1;
        return r;
      },
      nullptr, ru_kb);
  row.dec_s = dec.seconds;
  row.contention = std::max(row.contention, dec.cpu > 0 ? dec.seconds / dec.cpu : 0);
  if (!dec.clear_refs_ok) g_have_clear_refs = false;
  row.dec_peak_kb = g_have_clear_refs ? dec.peak_kb : ru_kb;
  row.dec_work_kb = dec.peak_kb - dec.before_kb;
  if (!dec.ok) {
    row.error = dec.error;
    return row;
  }
  if (dec.checksum != enc.checksum) {
    row.error = "decoded output differs from the encoder's reconstruction";
    return row;
  }
  row.ok = true;
  return row;
}

void print_header() {
  std::printf("| series | k | frames | vertices | stream bytes | encode s, wall / CPU | decode s | decode vertex-frames/s | "
              "encode peak MiB (work) | decode peak MiB (work) | ratio to 1x: vf / enc CPU s / enc s / dec s / enc MiB / dec MiB | check | wall/CPU |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---:|\n");
}

void print_row(const Row& r, const Row& ref) {
  const double mib = 1.0 / 1024.0;
  const double vf = double(r.vertices) * r.frames;
  const double ref_vf = double(ref.vertices) * ref.frames;
  if (!r.error.empty()) {
    std::printf("| %s | %u | %u | %u | | | | | | | | FAILED: %s | |\n", r.series.c_str(), r.factor, r.frames, r.vertices,
                r.error.c_str());
    return;
  }
  std::printf("| %s | %u | %u | %u | %llu | %.2f / %.2f | %.3f | %.3g | %.1f (%.1f) | %.1f (%.1f) | "
              "%.2f / %.2f / %.2f / %.2f / %.2f / %.2f | ok | %.2f |\n",
              r.series.c_str(), r.factor, r.frames, r.vertices, static_cast<unsigned long long>(r.bytes), r.enc_s,
              r.enc_cpu, r.dec_s, vf / r.dec_s, double(r.enc_peak_kb) * mib, double(r.enc_work_kb) * mib,
              double(r.dec_peak_kb) * mib, double(r.dec_work_kb) * mib, vf / ref_vf, r.enc_cpu / ref.enc_cpu,
              r.enc_s / ref.enc_s, r.dec_s / ref.dec_s,
              double(r.enc_peak_kb) / double(ref.enc_peak_kb), double(r.dec_peak_kb) / double(ref.dec_peak_kb), r.contention);
  std::fflush(stdout);
}

std::vector<uint32_t> parse_list(const std::string& s) {
  std::vector<uint32_t> v;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) v.push_back(static_cast<uint32_t>(std::stoul(item)));
  return v;
}

}  // namespace
}  // namespace famc

int main(int argc, char** argv) {
  using namespace famc;
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto val = [&](const char* flag) -> const char* {
      const size_t n = std::strlen(flag);
      return a.compare(0, n, flag) == 0 ? argv[i] + n : nullptr;
    };
    if (const char* v = val("--dance=")) opt.dance = v;
    else if (const char* v2 = val("--clusters=")) opt.clusters = static_cast<uint32_t>(std::atoi(v2));
    else if (const char* v3 = val("--quant=")) opt.quant = std::atoi(v3);
    else if (const char* v4 = val("--tile-frames=")) opt.tile_frames = static_cast<uint32_t>(std::atoi(v4));
    else if (const char* v5 = val("--factors=")) opt.factors = parse_list(v5);
    else if (const char* v6 = val("--only=")) opt.only = v6;
    else if (const char* v7 = val("--threads=")) opt.threads = static_cast<uint32_t>(std::atoi(v7));
    else if (a.rfind("--", 0) != 0) opt.dance = a;
    else {
      std::fprintf(stderr,
                   "usage: codec_scaling [--dance=DIR] [--clusters=K] [--quant=Q] [--tile-frames=N] "
                   "[--factors=1,2,5,10] [--only=frames|vertices] [--threads=N]\n");
      return 2;
    }
  }
  if (opt.dance.empty()) {
    std::printf("codec_scaling: the dance sequence is absent (configure with ../shared/data/dance/dance.tar.xz, "
                "or pass --dance=DIR); nothing measured\n");
    return 0;
  }
  AnimatedMesh base;
  try {
    base = read_animation(opt.dance);
  } catch (const std::exception& e) {
    std::printf("codec_scaling: cannot read %s: %s; nothing measured\n", opt.dance.c_str(), e.what());
    return 0;
  }
  std::printf("codec_scaling: dance %u vertices, %zu frames, %zu triangles; encoder Q = %d, K = %u clusters, %u "
              "thread(s), other EncoderConfig defaults; vertex series on %u frames\nmachine: %s\n\n",
              base.num_vertices, base.frames.size(), base.triangles.size(), opt.quant, opt.clusters, opt.threads,
              std::min<uint32_t>(opt.tile_frames, static_cast<uint32_t>(base.frames.size())),
              bench::machine_description().c_str());
  const auto t0 = Clock::now();
  bool all_ok = true;
  print_header();
  for (const char* series : {"frames", "vertices"}) {
    if (!opt.only.empty() && opt.only != series) continue;
    Row ref;
    bool have_ref = false;
    for (uint32_t k : opt.factors) {
      const Row r = measure(series, k, base, opt);
      if (!have_ref && r.error.empty()) ref = r, have_ref = true;
      print_row(r, have_ref ? ref : r);
      all_ok = all_ok && r.error.empty();
    }
  }
  std::printf("\npeak = VmHWM of the forked child during the call (%s); work = peak minus the resident size "
              "just before the call. Total %.0f s.\n",
              g_have_clear_refs ? "peak reset with /proc/self/clear_refs after the child built its input"
                                : "clear_refs unavailable: wait4 ru_maxrss, inherited memory included",
              seconds_since(t0));
  return all_ok ? 0 : 1;
}
