// `famc dump`: the golden files of any coder2/coder3 stream, as a conformance vector has them
// (docs/conformance.md): stream.famc, output.bin and output.md5, every stage dump as text and hex
// (frame 0 and the triangles included) and dumps.json, their word counts and field layouts. The dumps
// are compact by default (their hex words only, each X.hex as X.hex.zst, dump_compression.h;
// --format text writes them as the vectors have them, text and hex); --stages, --frames and
// --segments select what they hold (DumpSelection). A stream that does not decode gives an error
// vector instead (stream.famc and error.txt; exit 3). The folder appears complete or not at all, and
// replaces an old one only with --force (outputs.h).
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "console.h"
#include "errors.h"
#include "io/file_output.h"
#include "outputs.h"
#include "vectors/dump_compression.h"
#include "vectors/dumps.h"
#include "vectors/suite.h"

namespace famc::cli {
namespace {

struct DumpOptions {
  std::string stream, output, format = "compact", stages, frames, segments;
  bool force = false;
};

uint32_t parse_index(const std::string& text, const std::string& option) {
  size_t used = 0;
  unsigned long v = 0;
  try {
    v = std::stoul(text, &used, 10);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || text[0] == '-' || text[0] == '+' || v > UINT32_MAX - 1)
    throw UsageError(option + ": " + text + " is not a frame or segment number");
  return static_cast<uint32_t>(v);
}

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> items;
  size_t from = 0;
  for (;;) {
    const size_t comma = list.find(',', from);
    items.push_back(list.substr(from, comma - from));
    if (comma == std::string::npos) return items;
    from = comma + 1;
  }
}

// --stages LIST, --frames A..B (or A.., ..B, A), --segments LIST.
vectors::DumpSelection selection(const DumpOptions& o) {
  vectors::DumpSelection sel;
  if (!o.stages.empty()) {
    for (bool& b : sel.stage) b = false;
    for (const std::string& name : split_list(o.stages)) {
      bool known = false;
      for (vectors::Stage st : vectors::kStages)
        if (name == vectors::stage_name(st)) sel.stage[static_cast<int>(st)] = known = true;
      if (!known)
        throw UsageError("--stages: no stage " + name +
                         " (syntax, bins, imesh, triangles, levels, coeffs, idct, pred, recon)");
    }
  }
  if (!o.frames.empty()) {
    const size_t dots = o.frames.find("..");
    const std::string a = dots == std::string::npos ? o.frames : o.frames.substr(0, dots);
    const std::string b = dots == std::string::npos ? o.frames : o.frames.substr(dots + 2);
    sel.first_frame = a.empty() ? 0 : parse_index(a, "--frames");
    sel.last_frame = b.empty() ? UINT32_MAX : parse_index(b, "--frames");
    if (sel.first_frame > sel.last_frame) throw UsageError("--frames " + o.frames + ": the first frame is after the last");
  }
  if (!o.segments.empty())
    for (const std::string& s : split_list(o.segments)) sel.segments.push_back(parse_index(s, "--segments"));
  return sel;
}

int run_dump(const DumpOptions& o) {
  if (o.format != "compact" && o.format != "text") throw UsageError("--format " + o.format + ": compact or text");
  const vectors::DumpSelection sel = selection(o);
  check_input(o.stream);
  refuse_output_over_input(o.output, {o.stream});
  check_folder_output(o.output, o.force);
  std::vector<uint8_t> stream;
  try {
    stream = vectors::read_file_bytes(o.stream);
  } catch (const std::runtime_error& e) {
    throw IoError(e.what());
  }
  const vectors::DecodeDump d = vectors::decode_with_dumps(stream, true, sel);
  const EntropyCoder coder = d.header.entropy_coder;
  if (d.status.ok() && coder != EntropyCoder::coder2 && coder != EntropyCoder::coder3)
    throw UsageError(o.stream + ": the conformance dumps are defined for entropy_coder 2 and 3 (the hardware "
                     "profile); this stream has entropy_coder " + std::to_string(static_cast<int>(coder)));
  StagedFolder staged(o.output);
  nlohmann::json files;
  try {
    files = vectors::write_vector_files(staged.path(), stream, d, o.format == "compact");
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
  // The size of each stage's dumps as written, and as text and hex (the vectors' form).
  const bool compact = o.format == "compact";
  for (vectors::Stage st : vectors::kStages) {
    if (!sel.stage[static_cast<int>(st)]) continue;
    uint64_t written = 0, plain = 0;
    std::string names;
    for (const char* ext : {".txt", ".hex"}) {
      const std::string file = std::string(vectors::stage_name(st)) + ext;
      plain += d.files.at(file).size();
      const std::string name = compact ? file + vectors::kCompressedSuffix : file;
      if (!files.contains(name)) continue;  // compact: the hex words only
      written += files.at(name).at("bytes").get<uint64_t>();
      names += (names.empty() ? "" : ", ") + name;
    }
    report("  %-10s %12llu bytes (%s; %llu as text and hex)\n", vectors::stage_name(st),
           static_cast<unsigned long long>(written), names.c_str(), static_cast<unsigned long long>(plain));
  }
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
  cmd->add_option("--format", o->format,
                  "compact (default: the hex dumps, each X.hex as X.hex.zst, Zstandard) or text (the vectors' text and "
                  "$readmemh hex files)");
  cmd->add_option("--stages", o->stages,
                  "Stages to write, comma separated: syntax, bins, imesh, triangles, levels, coeffs, idct, pred, recon "
                  "(default: all)")
      ->type_name("LIST");
  cmd->add_option("--frames", o->frames,
                  "Only the records of frames A..B (A.., ..B or one frame A; frame 0: the I mesh and the sections "
                  "before the segments)")
      ->type_name("A..B");
  cmd->add_option("--segments", o->segments, "Only the records of these segments, comma separated (e.g. 0,3)")
      ->type_name("LIST");
  add_force_flag(cmd, o->force);
  cmd->callback([o, &exit_code] { exit_code = run_command([&] { return run_dump(*o); }); });
}

}  // namespace famc::cli
