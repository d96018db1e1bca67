// The --json document of a command (docs/cli.md, "JSON output"): one JSON object on stdout, with an
// envelope every command shares and the command's own fields:
//
//   {"famc": {"version", "git_revision", "bitstream_version", "profile"},
//    "command": "info", "schema_version": 1,
//    ...the command's fields...,
//    "warnings": [...], "exit_code": 0, "exit_status": "ok", "error": null | {"message", "decode_status"}}
//
// The document is printed even when the command fails (run_command), so that a script always gets
// one object to read; fields the command did not reach are absent or null.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace famc::cli {

using Json = nlohmann::ordered_json;

class JsonReport {
 public:
  // A disabled report prints nothing; with `enabled`, the human-readable report is switched off
  // (console.h) so that stdout carries the document alone.
  JsonReport(const char* command, bool enabled);

  bool enabled() const { return enabled_; }
  // The command's own fields, in the order they are set.
  Json& body() { return body_; }

  // Prints the document to stdout. `error` is empty on success; `decode_status` names the stream
  // error's code (status.h) when there is one.
  void emit(int exit_code, const std::string& error, const char* decode_status);

 private:
  const char* command_;
  bool enabled_;
  Json body_ = Json::object();
};

}  // namespace famc::cli
