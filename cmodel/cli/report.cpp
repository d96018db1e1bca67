#include "report.h"

#include <cstdio>
#include <string>

#include "io/metrics.h"

namespace famc::cli {
namespace {

constexpr uint64_t kSectionCountBytes = 4;

void print_part(const char* name, uint64_t bytes, uint64_t total, const std::string& note = "") {
  std::printf("  %-10s %12llu bytes %6.2f %%%s\n", name, static_cast<unsigned long long>(bytes),
              total ? 100.0 * static_cast<double>(bytes) / static_cast<double>(total) : 0.0, note.c_str());
}

}  // namespace

void print_stream_parts(const StreamInfo& info) {
  std::printf("parts     (each section with its 4-byte byte count)\n");
  uint64_t segments = 0;
  for (uint32_t bytes : info.segment_bytes) segments += kSectionCountBytes + bytes;
  print_part("header", kStreamHeaderBytes, info.total_bytes);
  print_part("I mesh", kSectionCountBytes + info.imesh_bytes, info.total_bytes);
  print_part("skinning", kSectionCountBytes + info.skinning_bytes, info.total_bytes);
  const size_t count = info.segment_bytes.size();
  print_part("segments", segments, info.total_bytes,
             "  (" + std::to_string(count) + (count == 1 ? " segment)" : " segments)"));
  print_part("total", info.total_bytes, info.total_bytes);
}

void print_distortion(const char* label, const AnimatedMesh& reference, const AnimatedMesh& test) {
  std::printf("%sKG error %.6f %%, RMSE %.6g, max abs error %.6g\n", label, kg_error_percent(reference, test),
              rmse(reference, test), max_abs_error(reference, test));
}

}  // namespace famc::cli
