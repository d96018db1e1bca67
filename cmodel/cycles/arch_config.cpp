#include "cycles/arch_config.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace famc::cycles {

namespace {

// The knobs of spec/knobs.def; a knob's name is its config file key.
using Field = famc::knobs::Knob;
constexpr const auto& kFields = famc::knobs::kKnobs;

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

uint64_t splitmix(uint64_t& s) {
  uint64_t z = (s += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace

bool ArchConfig::operator==(const ArchConfig& o) const {
  for (const Field& f : kFields)
    if (this->*f.member != o.*f.member) return false;
  return true;
}

const std::vector<std::string>& preset_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const famc::knobs::Preset& p : famc::knobs::kPresets) n.push_back(p.name);
    return n;
  }();
  return names;
}

bool preset(const std::string& name, ArchConfig& out) {
  for (const famc::knobs::Preset& p : famc::knobs::kPresets) {
    if (name != p.name) continue;
    out = ArchConfig{p.values};
    return true;
  }
  return false;
}

std::string check(const ArchConfig& c) {
  for (const Field& f : kFields) {
    const int v = c.*f.member;
    if (f.power_of_two && (v < f.min || v > f.max || (v & (v - 1)) != 0))
      return std::string(f.name) + " must be a power of two from " + std::to_string(f.min) + " to " + std::to_string(f.max);
    if (v < f.min || v > f.max) return std::string(f.name) + " must be " + std::to_string(f.min) + " .. " + std::to_string(f.max);
  }
  return "";
}

std::string check_within(const ArchConfig& c, const ArchConfig& max) {
  const std::string e = check(c);
  if (!e.empty()) return e;
  for (const Field& f : kFields)
    if (c.*f.member > max.*f.member)
      return std::string(f.name) + " " + std::to_string(c.*f.member) + " is above this hardware's " +
             std::to_string(max.*f.member);
  return "";
}

std::string set_field(ArchConfig& c, const std::string& key, const std::string& value) {
  for (const Field& f : kFields) {
    if (key != f.name) continue;
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0' || errno != 0 || v < 0)
      return "`" + key + "`: not a whole number: '" + value + "'";
    // the knob's range of spec/knobs.def (before the value is narrowed to an int; check() adds the rest)
    if (v < f.min || v > f.max) return "`" + key + "` must be " + std::to_string(f.min) + " .. " + std::to_string(f.max);
    c.*f.member = static_cast<int>(v);
    return "";
  }
  std::string keys;
  for (const Field& f : kFields) keys += std::string(keys.empty() ? "" : ", ") + f.name;
  return "unknown setting `" + key + "` (the settings: " + keys + ")";
}

std::string read_config_file(const std::string& path, ArchConfig& out) {
  std::ifstream in(path);
  if (!in) return path + ": cannot open";
  ArchConfig c;
  std::string line;
  int n = 0;
  std::map<std::string, int> first_line;  // key -> the line that set it
  while (std::getline(in, line)) {
    ++n;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    line = trim(line);
    if (line.empty()) continue;
    const size_t eq = line.find('=');
    if (eq == std::string::npos) return path + ":" + std::to_string(n) + ": expected `key = value`";
    const std::string key = trim(line.substr(0, eq));
    // a repeated key is refused: which of the two values was meant cannot be told
    const auto [first, fresh] = first_line.emplace(key, n);
    if (!fresh)
      return path + ":" + std::to_string(n) + ": `" + key + "` is set again (first on line " +
             std::to_string(first->second) + ")";
    const std::string e = set_field(c, key, trim(line.substr(eq + 1)));
    if (!e.empty()) return path + ":" + std::to_string(n) + ": " + e;
  }
  const std::string e = check(c);
  if (!e.empty()) return path + ": " + e;
  out = c;
  return "";
}

std::string to_config_text(const ArchConfig& c) {
  std::ostringstream o;
  for (const Field& f : kFields) o << f.name << " = " << c.*f.member << "\n";
  return o.str();
}

std::string describe(const ArchConfig& c) {
  std::ostringstream o;
  o << "bypass " << c.bypass_per_cycle << ", " << c.idct_lanes << " IDCT lanes, FIFO depths " << c.depth_bytes << " "
    << c.depth_parse << " " << c.depth_levels << " " << c.depth_samples << " " << c.depth_out;
  return o.str();
}

ArchConfig random_config(uint64_t& state, const ArchConfig& max) {
  ArchConfig c;
  c.bypass_per_cycle = static_cast<int>(splitmix(state) % static_cast<uint64_t>(max.bypass_per_cycle + 1));
  int lanes_log2 = 0;
  while ((2 << lanes_log2) <= max.idct_lanes) ++lanes_log2;
  c.idct_lanes = 1 << (splitmix(state) % static_cast<uint64_t>(lanes_log2 + 1));
  for (const Field& f : kFields) {
    if (f.member == &ArchConfig::bypass_per_cycle || f.member == &ArchConfig::idct_lanes) continue;
    const uint64_t limit = static_cast<uint64_t>(max.*f.member);
    // half the time at most 4 words (where back-pressure is common), else anything up to the maximum
    const uint64_t range = splitmix(state) % 2 == 0 && limit > 4 ? 4 : limit;
    c.*f.member = 1 + static_cast<int>(splitmix(state) % range);
  }
  return c;
}

}  // namespace famc::cycles
