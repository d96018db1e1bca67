#include "report.h"

#include <string>

#include "console.h"
#include "io/metrics.h"

namespace famc::cli {
namespace {

constexpr uint64_t kSectionCountBytes = 4;

void print_part(const char* name, uint64_t bytes, uint64_t total, const std::string& note = "") {
  report("  %-10s %12llu bytes %6.2f %%%s\n", name, static_cast<unsigned long long>(bytes),
         total ? 100.0 * static_cast<double>(bytes) / static_cast<double>(total) : 0.0, note.c_str());
}

uint64_t segments_bytes(const StreamInfo& info) {
  uint64_t segments = 0;
  for (uint32_t bytes : info.segment_bytes) segments += kSectionCountBytes + bytes;
  return segments;
}

}  // namespace

void print_stream_parts(const StreamInfo& info) {
  report("parts     (each section with its 4-byte byte count)\n");
  print_part("header", kStreamHeaderBytes, info.total_bytes);
  print_part("I mesh", kSectionCountBytes + info.imesh_bytes, info.total_bytes);
  print_part("skinning", kSectionCountBytes + info.skinning_bytes, info.total_bytes);
  const size_t count = info.segment_bytes.size();
  print_part("segments", segments_bytes(info), info.total_bytes,
             "  (" + std::to_string(count) + (count == 1 ? " segment)" : " segments)"));
  print_part("total", info.total_bytes, info.total_bytes);
}

Json stream_parts_json(const StreamInfo& info) {
  return {{"header_bytes", kStreamHeaderBytes},
          {"imesh_bytes", kSectionCountBytes + info.imesh_bytes},
          {"skinning_bytes", kSectionCountBytes + info.skinning_bytes},
          {"segments_bytes", segments_bytes(info)},
          {"total_bytes", info.total_bytes}};
}

Distortion measure_distortion(const AnimatedMesh& reference, const AnimatedMesh& test) {
  return {kg_error_percent(reference, test), rmse(reference, test), max_abs_error(reference, test)};
}

void print_distortion(const char* label, const Distortion& d) {
  report("%sKG error %.6f %%, RMSE %.6g, max abs error %.6g\n", label, d.kg_error_percent, d.rmse, d.max_abs_error);
}

Json distortion_json(const Distortion& d) {
  return {{"kg_error_percent", d.kg_error_percent}, {"rmse", d.rmse}, {"max_abs_error", d.max_abs_error}};
}

Json damage_json(const StreamDamage& d, const StreamHeader& h) {
  if (d.status.ok()) return nullptr;
  static const char* const kParts[] = {"header", "imesh", "skinning", "segment", "trailer"};
  Json j = {{"part", kParts[static_cast<int>(d.part)]}};
  if (d.part == StreamPart::segment) j["segment"] = d.segment;
  j["offset"] = d.part_offset;
  j["stop_offset"] = d.stop_offset;
  j["status"] = status_code_name(d.status.code);
  j["message"] = d.status.message;
  j["description"] = describe_damage(d, h);
  return j;
}

}  // namespace famc::cli
