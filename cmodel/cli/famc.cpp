// famc: the command-line tool of the famc reference implementation.
// Exit codes: 0 success, 1 a check failed (mismatch), 2 bad input or usage.
#include <CLI/CLI.hpp>

#include "cabac_roundtrip.h"

int main(int argc, char** argv) {
  CLI::App app{"famc: frame-based animated mesh compression with CABAC (reference implementation)"};
  app.require_subcommand(1);

  std::string roundtrip_path;
  auto* roundtrip = app.add_subcommand("cabac-roundtrip", "Code a file's bytes with CABAC and decode them again");
  roundtrip->add_option("file", roundtrip_path, "Any file")->required()->check(CLI::ExistingFile);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (*roundtrip) return famc::cli::cabac_roundtrip(roundtrip_path);
  return 2;
}
