// `famc dump`: the golden files of any coder2/coder3 stream, as a conformance vector has them
// (docs/conformance.md): stream.famc, output.bin and output.md5, every stage dump as text and hex
// (frame 0 and the triangles included) and dumps.json, their word counts and field layouts. A stream
// that does not decode gives an error vector instead (stream.famc and error.txt; exit 3). The folder
// appears complete or not at all, and replaces an old one only with --force (outputs.h).
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "console.h"
#include "errors.h"
#include "io/file_output.h"
#include "outputs.h"
#include "vectors/dumps.h"
#include "vectors/suite.h"

namespace famc::cli {
namespace {

struct DumpOptions {
  std::string stream, output;
  bool force = false;
};

int run_dump(const DumpOptions& o) {
  check_input(o.stream);
  refuse_output_over_input(o.output, {o.stream});
  check_folder_output(o.output, o.force);
  std::vector<uint8_t> stream;
  try {
    stream = vectors::read_file_bytes(o.stream);
  } catch (const std::runtime_error& e) {
    throw IoError(e.what());
  }
  const vectors::DecodeDump d = vectors::decode_with_dumps(stream);
  const EntropyCoder coder = d.header.entropy_coder;
  if (d.status.ok() && coder != EntropyCoder::coder2 && coder != EntropyCoder::coder3)
    throw UsageError(o.stream + ": the conformance dumps are defined for entropy_coder 2 and 3 (the hardware "
                     "profile); this stream has entropy_coder " + std::to_string(static_cast<int>(coder)));
  StagedFolder staged(o.output);
  nlohmann::json files;
  try {
    files = vectors::write_vector_files(staged.path(), stream, d);
  } catch (const std::runtime_error& e) {
    throw IoError(e.what());
  }
  staged.commit();
  uint64_t bytes = 0;
  for (const auto& [file, info] : files.items()) bytes += info.at("bytes").get<uint64_t>();
  if (!d.status.ok()) {
    report("wrote     %s: an error vector (stream.famc, error.txt: %s), %llu bytes\n", o.output.c_str(),
           status_code_name(d.status.code), static_cast<unsigned long long>(bytes));
    throw StreamError(d.status, o.stream);
  }
  report("wrote     %s: %zu files, %llu bytes (%u vertices, %llu frames, %llu bins, %llu syntax elements)\n",
         o.output.c_str(), files.size(), static_cast<unsigned long long>(bytes), d.header.num_vertices,
         static_cast<unsigned long long>(d.header.num_p_frames) + 1, static_cast<unsigned long long>(d.num_bins),
         static_cast<unsigned long long>(d.num_elements));
  return kExitOk;
}

}  // namespace

void add_dump_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<DumpOptions>();
  CLI::App* cmd = app.add_subcommand(
      "dump", "Write a stream's golden decoder output and stage dumps, as a conformance vector has them");
  cmd->add_option("STREAM", o->stream, "famc stream (entropy_coder 2 or 3)")->required();
  cmd->add_option("-o,--output", o->output, "Folder to write (new, empty, or replaced with --force)")
      ->required()
      ->type_name("DIR");
  add_force_flag(cmd, o->force);
  cmd->callback([o, &exit_code] { exit_code = run_command([&] { return run_dump(*o); }); });
}

}  // namespace famc::cli
