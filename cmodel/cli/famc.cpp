// famc: the command-line tool of the famc reference implementation. Every command, option, JSON
// document and exit code is described in docs/cli.md; `famc --help` lists the commands and
// `famc COMMAND --help` the options of one.
//
// Exit codes (errors.h): 0 success; 1 a check failed or the compared animations differ in shape;
// 2 bad usage or bad input (an input file's error is printed as the reader reports it, naming the
// file); 3 a famc stream did not decode; 4 I/O error (a file could not be opened, read, created or
// written, e.g. an output in a folder that does not exist).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "cabac_roundtrip.h"
#include "commands.h"
#include "common/stream_format.h"
#include "errors.h"
#include "version.h"

namespace {

using namespace famc::cli;

// The top-level help lists each command with its synopsis (its positionals and required options,
// taken from the command's own definition) over its one-line summary.
class CommandListFormatter : public CLI::Formatter {
 public:
  std::string make_subcommand(const CLI::App* sub) const override {
    std::string synopsis = "  famc " + sub->get_name();
    for (const CLI::Option* opt : sub->get_options()) {
      if (opt->get_positional()) {
        synopsis += " " + opt->get_name(true, false);
        if (opt->get_expected_max() > 1) synopsis += "...";
      } else if (opt->get_required()) {
        const std::string name =
            opt->get_lnames().empty() ? "-" + opt->get_snames().front() : "--" + opt->get_lnames().front();
        synopsis += " " + name + " " + opt->get_type_name();
      }
    }
    return synopsis + " [options]\n      " + sub->get_description() + "\n";
  }
};

bool is_number(const char* s) {
  char* end = nullptr;
  std::strtod(s, &end);
  return end != s && *end == '\0';
}

// CLI11 checks required options before it reports an argument it does not know, so that
// `famc encode --bogus x` would say "--output is required". Unknown commands and options are named
// here first; returns the message, or empty when every option is known.
std::string unknown_argument(CLI::App& app, int argc, char** argv) {
  if (argc < 2) return "no command given (famc --help lists the commands)";
  const std::string first = argv[1];
  if (first[0] == '-') {
    if (first == "-h" || first == "--help" || first == "--version" || first == "--help-all") return {};
    return "unknown option '" + first + "' (famc --help lists the commands and options)";
  }
  CLI::App* sub = nullptr;
  try {
    sub = app.get_subcommand(first);
  } catch (const CLI::OptionNotFound&) {
    return "unknown command '" + first + "' (famc --help lists the commands)";
  }
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    if (arg.size() < 2 || arg[0] != '-' || is_number(argv[i])) continue;  // a value, "-" (stdout), a number
    const std::string name = arg[1] == '-' ? arg.substr(0, arg.find('=')) : arg.substr(0, 2);
    if (name == "-h" || name == "--help" || sub->get_option_no_throw(name)) continue;
    return first + ": unknown option '" + name + "' (famc " + first + " --help lists the options)";
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  // Reports are read from logs and pipes: each line is written when it is complete, not when a 4 KiB
  // buffer fills, so that a run killed or still running has printed everything so far.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
#ifdef __GLIBC__
  // Large buffers from the heap, not a fresh mmap each: the encoder allocates per-segment buffers for
  // every rate-distortion candidate, and each fresh mapping is page-faulted and zeroed again (dance,
  // 20 frames, --bits 8: 60 000 page faults and 14 % of the CPU time otherwise). Allocation only: the
  // outputs are the same.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif

  CLI::App app{"famc: frame-based animated mesh compression with CABAC (reference implementation)"};
  app.formatter(std::make_shared<CommandListFormatter>());
  app.require_subcommand(1);
  bool version = false;
  app.add_flag("--version", version, "Print the famc release, its git revision and the bitstream version, and exit");
  app.footer(
      "famc COMMAND --help lists a command's options; docs/cli.md documents every command, option, --json "
      "document and exit code.\n"
      "Exit codes: 0 success; 1 a check failed or the compared animations differ in shape; 2 bad usage or "
      "bad input; 3 a famc stream did not decode; 4 I/O error (a file could not be opened, read, created or "
      "written).");

  int exit_code = kExitOk;
  add_encode_command(app, exit_code);
  add_decode_command(app, exit_code);
  add_dump_command(app, exit_code);
  add_cycles_command(app, exit_code);
  add_info_command(app, exit_code);
  add_compare_command(app, exit_code);
  add_trace_command(app, exit_code);
  add_verify_command(app, exit_code);
  add_vectors_command(app, exit_code);
  add_efficiency_command(app, exit_code);

  std::string roundtrip_path;
  auto* roundtrip = app.add_subcommand("cabac-roundtrip", "Code a file's bytes with CABAC and decode them again");
  roundtrip->add_option("file", roundtrip_path, "Any file")->required();
  roundtrip->callback([&] { exit_code = cabac_roundtrip(roundtrip_path); });

  if (argc == 2 && std::strcmp(argv[1], "--version") == 0) {
    std::printf("famc %s (git %s), bitstream version %u, profile %s\n", famc_version(), git_revision(),
                unsigned{famc::kBitstreamVersion}, kProfileName);
    return kExitOk;
  }
  if (const std::string unknown = unknown_argument(app, argc, argv); !unknown.empty()) {
    std::fprintf(stderr, "famc: %s\n", unknown.c_str());
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  return exit_code;
}
