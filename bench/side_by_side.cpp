// side_by_side: famc's speed on the commands a user runs, against the MPEG-4 AFX reference software's.
//
// For each sequence (the first 20 frames of dance, the whole of dance and of horse-gallop) it encodes
// the frames with `famc encode` (default settings; the dance cut at --kg 0.193, the error of the
// reference's recorded run), then times `famc decode STREAM -o OUT --format pc2|raw|obj --threads T`
// as processes (median of --repeat runs: wall time and the CPU time of all threads), and prints
// vertex-frames per second (V x all frames, the I mesh counted) with the ratios to the reference's
// recorded figures (../shared/anchors/README.md) and to the target of 16 M vertex-frames/s.
//
// With --reference DIR (a build of RufaelDev/openFAMC holding FAMCEncoder and FAMCDecoder,
// bench/mpeg_ref/build_reference.sh) it also runs the reference on the same frames: DCT, one
// cluster, qAT 12, qCoord 8, one access unit per 64 P frames (bench/mpeg_ref/make_vectors.sh's way);
// measures the KG error of its decoded output against the input with `famc compare`, encodes with
// famc at that KG, and times both decoders and both encoders in the same run. The reference's decode
// is its whole process (key frame parse and VRML output included), famc's its whole command.
//
// usage: side_by_side [--famc PATH] [--data DIR] [--work DIR] [--reference DIR] [--repeat N]
//                     [--threads N] [--sequences dance20,dance,horse-gallop]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "machine.h"

namespace fs = std::filesystem;

namespace {

struct Times {
  double wall = 0, cpu = 0;  // seconds
};

// Runs argv in `dir` with its output to `log` and returns its wall and CPU time (user + system, all
// threads); exits when it fails.
Times run(const std::vector<std::string>& argv, const fs::path& dir, const fs::path& log) {
  timespec t0, t1;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(126);
    FILE* out = std::fopen(log.c_str(), "w");
    if (out) dup2(fileno(out), 1), dup2(fileno(out), 2);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  clock_gettime(CLOCK_MONOTONIC, &t1);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string command;
    for (const std::string& a : argv) command += a + " ";
    std::fprintf(stderr, "side_by_side: failed (see %s): %s\n", log.c_str(), command.c_str());
    std::exit(1);
  }
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; };
  const double wall = static_cast<double>(t1.tv_sec - t0.tv_sec) + static_cast<double>(t1.tv_nsec - t0.tv_nsec) * 1e-9;
  return {wall, seconds(usage.ru_utime) + seconds(usage.ru_stime)};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

// Medians of `repeat` runs; `before` runs outside the timing (removes the previous output).
template <class Before>
Times timed(int repeat, const std::vector<std::string>& argv, const fs::path& dir, const fs::path& log, Before before) {
  std::vector<double> wall, cpu;
  for (int i = 0; i < repeat; ++i) {
    before();
    const Times t = run(argv, dir, log);
    wall.push_back(t.wall);
    cpu.push_back(t.cpu);
  }
  return {median(wall), median(cpu)};
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The number after "key": in a JSON document (famc's --json output is flat enough for this).
double json_number(const std::string& json, const std::string& key) {
  const size_t at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return -1;
  return std::atof(json.c_str() + at + key.size() + 3);
}

struct Sequence {
  std::string name;
  fs::path frames;     // folder of numbered OBJ frames
  uint32_t count = 0;  // frames used (0: all)
  // The reference's figures recorded in ../shared/anchors/README.md for this input (0: none).
  double ref_decode_s = 0, ref_encode_s = 0, ref_kg = 0;
};

// The first `count` frames of `frames` (numeric order) as symbolic links in `dir`.
fs::path cut(const Sequence& s, const fs::path& dir) {
  if (s.count == 0) return s.frames;
  std::vector<std::pair<long, fs::path>> files;
  for (const auto& e : fs::directory_iterator(s.frames))
    if (e.path().extension() == ".obj") files.emplace_back(std::atol(e.path().stem().c_str()), e.path());
  std::sort(files.begin(), files.end());
  fs::create_directories(dir);
  for (uint32_t i = 0; i < s.count && i < files.size(); ++i) {
    const fs::path link = dir / files[i].second.filename();
    if (!fs::exists(link)) fs::create_symlink(fs::absolute(files[i].second), link);
  }
  return dir;
}

size_t frame_count(const fs::path& frames) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(frames)) n += e.path().extension() == ".obj";
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  std::string famc = FAMC_BIN, data = FAMC_DATA_DIR, work = "side_by_side_work", reference;
  std::string sequences = "dance20,dance,horse-gallop";
  int repeat = 5;
  unsigned threads = 2;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--famc") famc = v;
    else if (k == "--data") data = v;
    else if (k == "--work") work = v;
    else if (k == "--reference") reference = v;
    else if (k == "--repeat") repeat = std::max(1, std::atoi(v.c_str()));
    else if (k == "--threads") threads = static_cast<unsigned>(std::atoi(v.c_str()));
    else if (k == "--sequences") sequences = v;
    else {
      std::fprintf(stderr, "side_by_side: unknown option %s\n", k.c_str());
      return 2;
    }
  }
  const std::map<std::string, Sequence> known = {
      // dance, 20 frames: the side-by-side run of the anchors (idle machine; the reference's decode is
      // its DecodeAU loop there, key frame parsed before the clock).
      {"dance20", {"dance20", fs::path(data) / "dance/pdance", 20, 0.0404, 9.17, 0.193}},
      {"dance", {"dance", fs::path(data) / "dance/pdance", 0}},
      {"horse-gallop", {"horse-gallop", fs::path(data) / "horse-gallop/horse-gallop", 0}},
  };
  constexpr double kTargetVframes = 16e6;
  fs::create_directories(work);
  const fs::path w = fs::absolute(work);
  std::printf("# side_by_side: famc %s, %s, threads %u, median of %d runs\n", famc.c_str(),
              famc::bench::machine_description().c_str(), threads, repeat);
  std::printf("# load average at start: %s\n", slurp("/proc/loadavg").substr(0, 14).c_str());
  std::printf("| sequence | V x frames | stream bytes | KG %% | command | wall ms | CPU ms | M vertex-frames/s | x target 16 M | reference | x reference |\n");
  std::printf("|---|---|---:|---:|---|---:|---:|---:|---:|---:|---:|\n");
  std::stringstream names(sequences);
  for (std::string name; std::getline(names, name, ',');) {
    const auto it = known.find(name);
    if (it == known.end()) {
      std::fprintf(stderr, "side_by_side: unknown sequence %s\n", name.c_str());
      return 2;
    }
    Sequence s = it->second;
    if (!fs::is_directory(s.frames)) {
      std::printf("| %s | (absent: %s) | | | | | | | | | |\n", name.c_str(), s.frames.c_str());
      continue;
    }
    const fs::path dir = w / name;
    fs::create_directories(dir);
    const fs::path frames = cut(s, dir / "frames");
    const size_t F = frame_count(frames);

    // The reference first: its KG is the one famc is encoded at.
    double ref_decode = s.ref_decode_s, ref_encode = s.ref_encode_s, kg = s.ref_kg;
    std::string ref_note = ref_decode > 0 ? "recorded" : "";
    if (!reference.empty()) {
      const fs::path rd = dir / "ref";
      fs::remove_all(rd);
      fs::create_directories(rd);
      const std::string bin = fs::absolute(reference).string();
      const std::string script = fs::path(FAMC_SOURCE_DIR) / "bench/mpeg_ref/frames_to_vrml.py";
      double encode_s = 0;
      std::vector<std::string> aus;
      for (size_t first = 0, au = 0; first + 1 < F; first += 64, ++au) {
        const size_t count = std::min<size_t>(64, F - 1 - first);
        const std::string a = "au" + std::to_string(au);
        run({"python3", script, frames.string(), (rd / (a + ".wrl")).string(), "--key", "0", "--first",
             std::to_string(first), "--count", std::to_string(count + 1)},
            rd, rd / "vrml.log");
        encode_s += run({bin + "/FAMCEncoder", a, "-1", "1", "0", "0.05", "12", "8", "8", "8", "8", "0", "1", "1", "-1",
                         "3", "1", "1", "1", "1", "stat.txt"},
                        rd, rd / (a + ".log"))
                        .wall;
        aus.push_back(a);
      }
      {
        std::ofstream mp4(rd / "ref.mp4", std::ios::binary);
        for (const std::string& a : aus) mp4 << std::ifstream(rd / (a + ".mp4"), std::ios::binary).rdbuf();
      }
      fs::copy_file(rd / "au0FF.wrl", rd / "refFF.wrl", fs::copy_options::overwrite_existing);
      ref_decode = timed(repeat, {bin + "/FAMCDecoder", "ref", "0"}, rd, rd / "dec.log", [] {}).wall;
      ref_encode = encode_s;
      ref_note = "run";
      // Its KG error: the decoded float32 coordinates (x y z per vertex, frame after frame) as a PC2
      // cache of the first frame's mesh, compared with the input by famc compare.
      const std::string f32 = slurp(rd / "ref_dec.f32");
      const std::string first_obj = (frames / "1.obj").string();
      const fs::path pc2 = rd / "ref_dec.pc2";
      {
        const uint32_t samples = static_cast<uint32_t>(F), version = 1;
        const uint32_t verts = static_cast<uint32_t>(f32.size() / 12 / samples);
        const float start = 0, rate = 1;
        std::ofstream out(pc2, std::ios::binary);
        out.write("POINTCACHE2\0", 12);
        out.write(reinterpret_cast<const char*>(&version), 4);
        out.write(reinterpret_cast<const char*>(&verts), 4);
        out.write(reinterpret_cast<const char*>(&start), 4);
        out.write(reinterpret_cast<const char*>(&rate), 4);
        out.write(reinterpret_cast<const char*>(&samples), 4);
        out.write(f32.data(), static_cast<std::streamsize>(verts) * 12 * samples);
      }
      run({famc, "compare", frames.string(), first_obj, "--pc2-b", pc2.string(), "--json"}, rd, rd / "compare.json");
      kg = json_number(slurp(rd / "compare.json"), "kg_error_percent");
    }

    const fs::path stream = dir / "famc.famc";
    std::vector<std::string> encode = {famc, "encode", frames.string(), "-o", stream.string()};
    if (kg > 0) encode.insert(encode.end(), {"--kg", std::to_string(kg)});
    const Times enc = run(encode, dir, dir / "encode.log");
    run({famc, "info", stream.string(), "--json"}, dir, dir / "info.json");
    const std::string info = slurp(dir / "info.json");
    run({famc, "compare", frames.string(), stream.string(), "--json"}, dir, dir / "compare.json");
    const double famc_kg = json_number(slurp(dir / "compare.json"), "kg_error_percent");
    const double V = json_number(info, "num_vertices");
    const double bytes = json_number(info, "bytes");
    const double vframes = V * static_cast<double>(F);
    char shape[64];
    std::snprintf(shape, sizeof shape, "%.0f x %zu", V, F);
    for (const char* format : {"pc2", "raw", "obj"}) {
      const fs::path out = dir / (std::string("out.") + format);
      const Times t = timed(repeat,
                            {famc, "decode", stream.string(), "-o", out.string(), "--format", format, "--threads",
                             std::to_string(threads)},
                            dir, dir / "decode.log", [&] { fs::remove_all(out); });
      const double rate = vframes / t.wall;
      std::string ref = "n/r", ratio = "";
      if (ref_decode > 0) {
        char b[64];
        std::snprintf(b, sizeof b, "%.1f ms (%s)", ref_decode * 1e3, ref_note.c_str());
        ref = b;
        std::snprintf(b, sizeof b, "%.1fx", ref_decode / t.wall);
        ratio = b;
      }
      std::printf("| %s | %s | %.0f | %.4f | decode -o FILE --format %s | %.1f | %.1f | %.2f | %.2fx | %s | %s |\n",
                  name.c_str(), shape, bytes, famc_kg, format, t.wall * 1e3, t.cpu * 1e3, rate / 1e6, rate / kTargetVframes,
                  ref.c_str(), ratio.c_str());
    }
    std::string ref = "n/r", ratio = "";
    if (ref_encode > 0) {
      char b[64];
      std::snprintf(b, sizeof b, "%.2f s (%s)", ref_encode, ref_note.c_str());
      ref = b;
      std::snprintf(b, sizeof b, "%.1fx", ref_encode / enc.wall);
      ratio = b;
    }
    std::printf("| %s | %s | %.0f | %.4f | encode%s | %.0f | %.0f | | | %s | %s |\n", name.c_str(), shape, bytes, famc_kg,
                kg > 0 ? (" --kg " + std::to_string(kg)).c_str() : " (default)", enc.wall * 1e3, enc.cpu * 1e3, ref.c_str(),
                ratio.c_str());
  }
  std::printf("# n/r: no figure of the reference recorded for this input (give --reference DIR to run it)\n");
  return 0;
}
