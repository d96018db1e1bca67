#include "json_report.h"

#include <cstdio>

#include "common/stream_format.h"
#include "console.h"
#include "errors.h"
#include "version.h"

namespace famc::cli {

constexpr int kSchemaVersion = 1;

JsonReport::JsonReport(const char* command, bool enabled) : command_(command), enabled_(enabled) {
  if (enabled_) set_report_stream(nullptr);
}

void JsonReport::emit(int exit_code, const std::string& error, const char* decode_status) {
  Json doc = {{"famc",
               {{"version", famc_version()},
                {"git_revision", git_revision()},
                {"bitstream_version", kBitstreamVersion},
                {"profile", kProfileName}}},
              {"command", command_},
              {"schema_version", kSchemaVersion}};
  for (auto& [key, value] : body_.items()) doc[key] = value;
  doc["warnings"] = warnings();
  doc["exit_code"] = exit_code;
  doc["exit_status"] = exit_code_name(exit_code);
  if (error.empty()) {
    doc["error"] = nullptr;
  } else {
    doc["error"] = {{"message", error}};
    if (decode_status) doc["error"]["decode_status"] = decode_status;
  }
  const std::string text = doc.dump(2) + "\n";
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
}

}  // namespace famc::cli
