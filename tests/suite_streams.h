// Test helper: every stream of the conformance suite (vectors/*/stream.famc and
// vectors/errors/*/stream.famc) and every frozen stream (tests/codec/frozen/*.famc), sorted.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace famc::test {

inline std::vector<std::filesystem::path> suite_streams(const std::string& vectors_dir, const std::string& frozen_dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(vectors_dir))
    if (e.is_regular_file() && e.path().filename() == "stream.famc") out.push_back(e.path());
  for (const auto& e : fs::directory_iterator(frozen_dir))
    if (e.path().extension() == ".famc") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace famc::test
