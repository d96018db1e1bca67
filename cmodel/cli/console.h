// Where famc's human-readable output goes. A command's report (what it did and found) goes to stdout,
// or to stderr when stdout carries the command's data (`-o -`), or nowhere when stdout carries the
// --json document. Warnings and progress always go to stderr. stdout is line buffered (main), so a
// log of a run that is killed holds every line printed before.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace famc::cli {

// nullptr: the report is not printed.
void set_report_stream(std::FILE* stream);
void report(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// Prints "famc: warning: <message>" on stderr and keeps it for the --json document.
void warn(const std::string& message);
const std::vector<std::string>& warnings();

}  // namespace famc::cli
