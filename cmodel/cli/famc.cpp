// famc: the command-line tool of the famc reference implementation.
//
//   famc encode INPUT -o OUT.famc [options]   encode an animated mesh
//   famc decode IN.famc -o OUT [--format F]   decode with the C model (golden) decoder
//   famc info IN.famc                         header and bytes per part
//   famc compare A B                          distortion of B against A
//   famc cabac-roundtrip FILE                 check the CABAC engine on a file's bytes
//   famc vectors --out DIR | --check DIR      generate or check the conformance suite
//   famc trace IN.famc [--bins]               readable syntax trace
//   famc verify --golden DIR --candidate X    first divergence of a decoder's output or dumps
//
// Exit codes (errors.h): 0 success; 1 a check failed or the compared animations differ in shape;
// 2 bad usage or bad input (an input file's error is printed as the reader reports it, naming the
// file); 3 a famc stream did not decode; 4 I/O error (a file could not be opened, read, created or
// written, e.g. an output in a folder that does not exist).
#include <CLI/CLI.hpp>

#include "cabac_roundtrip.h"
#include "commands.h"
#include "errors.h"

int main(int argc, char** argv) {
  using namespace famc::cli;
  CLI::App app{"famc: frame-based animated mesh compression with CABAC (reference implementation)"};
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success; 1 a check failed or the compared animations differ in shape; 2 bad usage or "
      "bad input; 3 a famc stream did not decode; 4 I/O error (a file could not be opened, read, created or "
      "written).");

  int exit_code = kExitOk;
  add_encode_command(app, exit_code);
  add_decode_command(app, exit_code);
  add_info_command(app, exit_code);
  add_compare_command(app, exit_code);
  add_vectors_command(app, exit_code);
  add_trace_command(app, exit_code);
  add_efficiency_command(app, exit_code);
  add_verify_command(app, exit_code);

  std::string roundtrip_path;
  auto* roundtrip = app.add_subcommand("cabac-roundtrip", "Code a file's bytes with CABAC and decode them again");
  roundtrip->add_option("file", roundtrip_path, "Any file")->required()->check(CLI::ExistingFile);
  roundtrip->callback([&] { exit_code = cabac_roundtrip(roundtrip_path); });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  return exit_code;
}
