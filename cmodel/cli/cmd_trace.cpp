// `famc trace`: a readable syntax trace of a stream (JM/HM style): every syntax element with its bit
// position and value; --bins adds every bin with the engine registers, --vertices the prediction and
// reconstruction of every vertex and frame.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "errors.h"
#include "mpeg_ref.h"
#include "outputs.h"
#include "vectors/suite.h"
#include "vectors/trace.h"

namespace famc::cli {
namespace {

struct TraceCliOptions {
  std::string input, output = "-", key_frame;
  bool bins = false, no_rows = false, vertices = false;
};

int run_trace(const TraceCliOptions& o) {
  check_input(o.input);
  if (is_mpeg_ref_file(o.input)) return run_mpeg_trace(o.input, o.key_frame, o.output, o.bins);
  refuse_output_over_input(o.output, {o.input});
  std::vector<uint8_t> stream;
  try {
    stream = vectors::read_file_bytes(o.input);
  } catch (const std::runtime_error& e) {
    throw IoError(e.what());
  }
  vectors::TraceOptions to;
  to.bins = o.bins, to.rows = !o.no_rows, to.vertices = o.vertices;
  std::string text;
  const Status st = vectors::trace_stream(stream, to, text);
  write_output_file(o.output, text, false);
  if (!st.ok()) throw StreamError(st);
  return kExitOk;
}

}  // namespace

void add_trace_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<TraceCliOptions>();
  CLI::App* cmd = app.add_subcommand("trace", "Print a readable syntax trace of a famc stream");
  cmd->add_option("STREAM", o->input, "famc stream")->required();
  cmd->add_option("-o,--output", o->output, "Write the trace to this file (default -: standard output)");
  cmd->add_option("--key-frame", o->key_frame,
                  "A reference (MPEG-4 AFX) stream's key frame, VRML (docs/mpeg_reference.md)");
  cmd->add_flag("--bins", o->bins, "Every bin under its element: context, state, MPS, codIRange, codIOffset");
  cmd->add_flag("--no-rows", o->no_rows, "Leave out the per-row levels, coefficients and inverse DCT outputs");
  cmd->add_flag("--vertices", o->vertices, "Add the prediction and reconstruction of every vertex and frame");
  cmd->callback([o, &exit_code] { exit_code = run_command([&] { return run_trace(*o); }); });
}

}  // namespace famc::cli
