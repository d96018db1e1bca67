// Benchmark figures a reader can trust on a shared, noisy machine (bench/README.md): each figure is
// given next to a baseline measured in the same process, with the repetitions of all benchmarks
// interleaved at random so that a disturbance hits the baseline and the candidate alike, and the
// ratio of their medians is printed with the machine's CPU model and both wall and CPU time.
//
// A benchmark named "GROUP/VARIANT" is compared with "GROUP/BASELINE", where BASELINE is the variant
// the program names (bench_cabac: "ref", the reference engine; bench_codec: "threads:1").
#pragma once

#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

namespace famc::bench {

// What `lscpu` prints as "Model name": the "model name" line of /proc/cpuinfo.
inline std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.compare(0, 10, "model name") == 0) {
      const size_t colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  return "unknown";
}

// The flags every run gets unless the command line sets them: 9 repetitions in random interleaved
// order, medians reported.
inline std::vector<char*> with_default_flags(std::vector<char*> args) {
  static char repetitions[] = "--benchmark_repetitions=9";
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  static char aggregates[] = "--benchmark_report_aggregates_only=true";
  for (char* flag : {repetitions, interleave, aggregates}) {
    const std::string name(flag, std::string(flag).find('='));
    bool given = false;
    for (const char* a : args) given |= a && std::string(a).compare(0, name.size(), name) == 0;
    if (!given) args.insert(args.begin() + 1, flag);
  }
  return args;
}

class RatioReporter final : public benchmark::ConsoleReporter {
 public:
  explicit RatioReporter(std::string baseline) : baseline_(std::move(baseline)) {}

  bool ReportContext(const Context& context) override {
    std::printf("machine: %s, %u CPUs (std::thread::hardware_concurrency)\n", cpu_model().c_str(),
                std::thread::hardware_concurrency());
    return ConsoleReporter::ReportContext(context);
  }

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs)
      if (!r.error_occurred && r.run_type == Run::RT_Aggregate && r.aggregate_name == "median")
        medians_[r.run_name.function_name] = {r.GetAdjustedRealTime(), r.GetAdjustedCPUTime(), r.time_unit};
  }

  // The ratio table: for every GROUP/VARIANT with a GROUP/BASELINE, the medians and baseline / variant
  // (above 1: the variant is faster).
  void Finalize() override {
    ConsoleReporter::Finalize();
    bool header = false;
    for (const auto& [name, m] : medians_) {
      const size_t slash = name.rfind('/');
      if (slash == std::string::npos || name.compare(slash + 1, std::string::npos, baseline_) == 0) continue;
      const auto base = medians_.find(name.substr(0, slash + 1) + baseline_);
      if (base == medians_.end()) continue;
      if (!header) {
        std::printf("\nmedians, and the speed-up over the baseline '%s' run in this process (baseline time / time):\n",
                    baseline_.c_str());
        std::printf("%-44s %12s %12s %14s %14s %9s %9s\n", "benchmark", "wall", "CPU", "baseline wall",
                    "baseline CPU", "x wall", "x CPU");
        header = true;
      }
      const char* unit = benchmark::GetTimeUnitString(m.unit);
      std::printf("%-44s %9.3f %-2s %9.3f %-2s %11.3f %-2s %11.3f %-2s %9.3f %9.3f\n", name.c_str(), m.wall, unit,
                  m.cpu, unit, base->second.wall, unit, base->second.cpu, unit, base->second.wall / m.wall,
                  base->second.cpu / m.cpu);
    }
  }

 private:
  struct Median {
    double wall, cpu;
    benchmark::TimeUnit unit;
  };
  std::string baseline_;
  std::map<std::string, Median> medians_;
};

// Runs the registered benchmarks with the default flags and the ratio table; returns main's code.
inline int run_with_ratios(std::vector<char*> args, const std::string& baseline) {
  args = with_default_flags(std::move(args));
  int argc = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&argc, args.data());
  if (benchmark::ReportUnrecognizedArguments(argc, args.data())) return 1;
  RatioReporter reporter(baseline);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}

}  // namespace famc::bench
