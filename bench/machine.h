// The machine a benchmark ran on, for its report: the CPU model as `lscpu` names it ("Model name"),
// falling back to /proc/cpuinfo's "model name", and the number of hardware threads.
#pragma once

#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

namespace famc::bench {

inline std::string cpu_model_name() {
  auto value_after = [](const std::string& line, const std::string& key) -> std::string {
    if (line.compare(0, key.size(), key) != 0) return {};
    const size_t colon = line.find(':');
    if (colon == std::string::npos) return {};
    const size_t start = line.find_first_not_of(" \t", colon + 1);
    return start == std::string::npos ? std::string() : line.substr(start);
  };
  if (FILE* p = popen("lscpu 2>/dev/null", "r")) {
    char buf[512];
    std::string model;
    while (std::fgets(buf, sizeof buf, p)) {
      std::string line(buf);
      if (!line.empty() && line.back() == '\n') line.pop_back();
      if (model.empty()) model = value_after(line, "Model name");
    }
    pclose(p);
    if (!model.empty()) return model;
  }
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (std::string m = value_after(line, "model name"); !m.empty()) return m;
  return "unknown";
}

inline std::string machine_description() {
  return cpu_model_name() + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
}

}  // namespace famc::bench
