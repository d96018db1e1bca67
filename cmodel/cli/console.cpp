#include "console.h"

#include <cstdarg>

namespace famc::cli {
namespace {

std::FILE* report_stream = stdout;
std::vector<std::string> collected_warnings;

}  // namespace

void set_report_stream(std::FILE* stream) { report_stream = stream; }

void report(const char* fmt, ...) {
  if (!report_stream) return;
  va_list ap;
  va_start(ap, fmt);
  std::vfprintf(report_stream, fmt, ap);
  va_end(ap);
}

void warn(const std::string& message) {
  std::fprintf(stderr, "famc: warning: %s\n", message.c_str());
  collected_warnings.push_back(message);
}

const std::vector<std::string>& warnings() { return collected_warnings; }

}  // namespace famc::cli
