// `famc decode`: decodes a stream with the golden decoder and writes the animation as a folder of OBJ
// or OFF frames, a PC2 point cache, or the raw output.bin of the conformance suite. The stream is
// decoded before anything is written, and the output appears complete or not at all (outputs.h), so
// a stream that does not decode, a write error or an interrupted run leave the old output as it was.
// With --keep-going a damaged stream's frames before the damage are written (exit 3 all the same).
// --md5 prints the fingerprint of the decoded positions in the conformance suite's layout, to compare
// with another decoder's (famc_hls_run, an RTL testbench). --threads N decodes the segments on N
// threads (codec/parallel_decode.h; the same output, damage and exit code for any N).
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "codec/output_files.h"
#include "commands.h"
#include "console.h"
#include "errors.h"
#include "io/file_output.h"
#include "io/mesh_io.h"
#include "json_report.h"
#include "mpeg_ref.h"
#include "outputs.h"
#include "report.h"
#include "stream_file.h"
#include "vectors/md5.h"

namespace famc::cli {
namespace {

struct DecodeOptions {
  std::string input, output, format, key_frame, reconstruction = "fixed";
  bool md5 = false, keep_going = false, force = false, json = false;
  unsigned threads = 0;  // 0: every core
};

std::string output_format(const DecodeOptions& o) {
  if (!o.format.empty()) return o.format;
  return ends_with_ignoring_case(o.output, ".pc2") ? "pc2" : ends_with_ignoring_case(o.output, ".bin") ? "raw" : "obj";
}

void write_output(const DecodedFrames& d, const std::string& format, const std::string& path, unsigned threads) {
  if (format == "obj" || format == "off") {
    StagedFolder staged(path);
    write_text_frames(d, format == "off" ? TextFormat::off : TextFormat::obj, staged.path(), threads);
    staged.commit();
    report("wrote     %s: 1.%s .. %u.%s\n", path.c_str(), format.c_str(), d.frames, format.c_str());
  } else if (format == "pc2") {
    write_output_file(path, pc2_file_bytes(d, threads).view(), true);
    report("wrote     %s: %u PC2 samples (positions only: PC2 holds no triangles)\n", path.c_str(), d.frames);
  } else {
    std::vector<uint8_t> scratch;
    const std::string_view raw = raw_output_bytes(d, scratch);
    write_output_file(path, raw, true);
    report("wrote     %s: %zu bytes, the conformance suite's output.bin layout (frames 0..%u, coded vertex order, "
           "x y z u16 little-endian)\n",
           path.c_str(), raw.size(), d.frames - 1);
  }
}

int run_decode(const DecodeOptions& o, JsonReport& json) {
  check_input(o.input);
  if (is_mpeg_ref_file(o.input))
    return run_mpeg_decode({o.input, o.key_frame, o.output, o.format, o.reconstruction, o.force}, json);
  const std::string format = output_format(o);
  const bool folder = format == "obj" || format == "off";
  if (is_stdout(o.output)) {
    if (folder) throw UsageError("-o - writes one file to standard output: give --format pc2 or raw");
    if (o.json) throw UsageError("-o - and --json both want standard output: give -o a file name");
    set_report_stream(stderr);
  }
  refuse_output_over_input(o.output, {o.input});
  if (folder) check_folder_output(o.output, o.force);

  const auto start = std::chrono::steady_clock::now();
  DecodedFrames decoded;
  const Status st = decode_stream_file(o.input, decoded, o.threads);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  json.body()["stream"] = {{"path", o.input}};
  json.body()["damage"] = damage_json(decoded.damage, decoded.header);
  if (!st.ok() && (!o.keep_going || decoded.frames == 0)) throw_stream_error(decoded.damage, decoded.header);

  report("decoded   %s: %u vertices, %zu triangles, %u frames in %.2f s\n", o.input.c_str(), decoded.num_vertices(),
         decoded.triangles.size(), decoded.frames, seconds);
  json.body()["decoded"] = {{"vertices", decoded.num_vertices()},
                            {"triangles", decoded.triangles.size()},
                            {"frames", decoded.frames},
                            {"segments", decoded.segments},
                            {"seconds", seconds}};
  json.body()["partial"] = !st.ok();
  if (o.md5) {
    std::vector<uint8_t> scratch;
    const std::string_view bytes = raw_output_bytes(decoded, scratch);
    const std::string md5 = vectors::md5_hex(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    report("md5       %s (positions, frame-major, coded vertex order, u16 little-endian)\n", md5.c_str());
    json.body()["output_md5"] = md5;
  }
  write_output(decoded, format, o.output, o.threads);
  json.body()["output"] = {{"path", o.output}, {"format", format}, {"frames", decoded.frames}};
  if (!st.ok()) {
    report("partial   frames 0..%u of %llu: decoding stopped in %s\n", decoded.frames - 1,
           static_cast<unsigned long long>(decoded.header.num_p_frames),
           describe_damage(decoded.damage, decoded.header).c_str());
    throw StreamError(st, describe_damage(decoded.damage, decoded.header) + "; --keep-going wrote the " +
                              std::to_string(decoded.frames) + " frames decoded before it to " + o.output);
  }
  return kExitOk;
}

}  // namespace

void add_decode_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<DecodeOptions>();
  CLI::App* cmd = app.add_subcommand("decode", "Decode a famc stream with the C model (golden) decoder");
  cmd->add_option("STREAM", o->input, "famc stream")->required();
  cmd->add_option("-o,--output", o->output,
                  "Output folder (obj, off: 1.obj .. N.obj), .pc2 file, raw .bin file, or - (standard output; pc2 "
                  "and raw)")
      ->required()
      ->type_name("OUT");
  cmd->add_option("--format", o->format,
                  "obj, off, pc2 or raw (output.bin of the conformance suite); default: pc2 for an output ending in "
                  ".pc2, raw for .bin, else obj")
      ->check(CLI::IsMember({"obj", "off", "pc2", "raw", "f32"}));
  cmd->add_option("--key-frame", o->key_frame,
                  "A reference (MPEG-4 AFX) stream's key frame, VRML (docs/mpeg_reference.md); such a stream decodes to "
                  "obj, off, pc2 or f32 (float32 x y z)");
  cmd->add_option("--reconstruction", o->reconstruction,
                  "A reference stream's arithmetic: fixed (default, integer) or reference (the reference decoder's "
                  "float operations)")
      ->check(CLI::IsMember({"fixed", "reference"}));
  cmd->add_option("--threads", o->threads, "Decode the segments on N threads (default: 0, every core)");
  cmd->add_flag("--md5", o->md5,
                "Also print the md5 of the decoded positions as the conformance suite's output.md5 takes it "
                "(frame-major, coded vertex order, u16 little-endian)");
  cmd->add_flag("--keep-going", o->keep_going,
                "On a damaged stream, write the frames decoded before the damage (the I mesh and the whole segments "
                "before it), report them as partial and exit 3");
  add_force_flag(cmd, o->force);
  add_json_flag(cmd, o->json);
  cmd->callback([o, &exit_code] {
    JsonReport json("decode", o->json);
    exit_code = run_command([&] { return run_decode(*o, json); }, &json);
  });
}

}  // namespace famc::cli
