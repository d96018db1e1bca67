// `famc encode`: reads an animation, encodes it, writes the stream and reports its rate and the
// reconstruction's distortion. With --check, decodes the written stream with the golden decoder and
// requires its output to equal the encoder's reconstruction bit for bit. The stream never replaces
// an input and appears complete or not at all (outputs.h).
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "codec/codec.h"
#include "commands.h"
#include "common/byte_source.h"
#include "console.h"
#include "enc/encoder.h"
#include "errors.h"
#include "io/mesh_io.h"
#include "io/metrics.h"
#include "json_report.h"
#include "mesh_input.h"
#include "outputs.h"
#include "progress.h"
#include "report.h"
#include "stream_file.h"

namespace famc::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct EncodeOptions {
  std::string input, output, pc2;
  ReadOptions read;
  EncoderConfig config;
  std::string coder = "coder3";
  bool check = false, json = false, quiet = false;
};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Grid positions as plain numbers, so that the metrics measure in grid steps.
AnimatedMesh grid_units(const GridFrames& grid) {
  AnimatedMesh mesh;
  mesh.num_vertices = static_cast<uint32_t>(grid[0].size());
  mesh.frames.resize(grid.size());
  for (size_t f = 0; f < grid.size(); ++f)
    for (const auto& q : grid[f])
      mesh.frames[f].push_back({static_cast<double>(q[0]), static_cast<double>(q[1]), static_cast<double>(q[2])});
  return mesh;
}

struct Rate {
  uint64_t stream_bits, segment_bits;
  double bpvf, segment_bpvf;  // bits per vertex per frame: all frames; P frames only (0 without P frames)
};

Rate measure_rate(const StreamInfo& info) {
  const uint32_t V = info.header.num_vertices, F = info.header.num_p_frames;
  Rate r{8 * info.total_bytes, 0, 0.0, 0.0};
  for (uint32_t bytes : info.segment_bytes) r.segment_bits += 8 * (4 + uint64_t{bytes});
  r.bpvf = bits_per_vertex_per_frame(r.stream_bits, V, F + 1);
  if (F > 0) r.segment_bpvf = bits_per_vertex_per_frame(r.segment_bits, V, F);
  return r;
}

void print_rate(const StreamInfo& info, const Rate& r) {
  const uint32_t V = info.header.num_vertices, F = info.header.num_p_frames;
  report("rate      %.4f bits per vertex per frame = %llu stream bits / (%u vertices * %u frames, I mesh included)\n",
         r.bpvf, static_cast<unsigned long long>(r.stream_bits), V, F + 1);
  if (F == 0) {
    report("          no P frames\n");
    return;
  }
  report("          %.4f bits per vertex per frame = %llu segment bits (with their byte counts) / "
         "(%u vertices * %u P frames)\n",
         r.segment_bpvf, static_cast<unsigned long long>(r.segment_bits), V, F);
}

void report_input(const EncodeOptions& o, const AnimatedMesh& mesh, double read_seconds, JsonReport& json) {
  report("input     %s: %u vertices, %zu triangles, %zu frames (I mesh + %zu P frames)\n", o.input.c_str(),
         mesh.num_vertices, mesh.triangles.size(), mesh.frames.size(), mesh.frames.size() - 1);
  json.body()["input"] = {{"path", o.input},
                          {"pc2", o.pc2.empty() ? Json(nullptr) : Json(o.pc2)},
                          {"vertices", mesh.num_vertices},
                          {"triangles", mesh.triangles.size()},
                          {"frames", mesh.frames.size()},
                          {"read_seconds", read_seconds}};
}

void report_result(const EncodeOptions& o, const AnimatedMesh& mesh, const EncodeResult& r, const StreamInfo& info,
                   JsonReport& json) {
  const StreamHeader& h = r.header;
  report("coding    %s, Q %d, affine %d bits, grid %u bits, %u clusters%s, %u P frames per segment, "
         "max p %u, %s\n",
         o.coder.c_str(), o.config.quant_bits, o.config.affine_bits, unsigned{h.grid_bits}, r.stats.clusters,
         o.config.clusters == 0 ? " (chosen by the encoder)" : "", unsigned{h.segment_frames}, o.config.max_p,
         o.config.reorder_vertices ? "vertices reordered breadth first" : "vertices in input order");
  report("stream    %s: %llu bytes\n", o.output.c_str(), static_cast<unsigned long long>(info.total_bytes));
  print_stream_parts(info);
  report("  in the segments: motion %llu bits, residuals %llu bits\n",
         static_cast<unsigned long long>(r.stats.motion_bits), static_cast<unsigned long long>(r.stats.residual_bits));
  const Rate rate = measure_rate(info);
  print_rate(info, rate);
  const AnimatedMesh decoded = grid_frames_to_mesh(h, r.reconstruction, mesh.triangles);
  const Distortion input_units = measure_distortion(mesh, decoded);
  const Distortion grid = measure_distortion(grid_units(r.input_on_grid), grid_units(r.reconstruction));
  print_distortion("error     input units: ", input_units);
  print_distortion("          grid units:  ", grid);

  json.body()["coding"] = {{"coder", o.coder},
                           {"quant_bits", o.config.quant_bits},
                           {"affine_bits", o.config.affine_bits},
                           {"grid_bits", h.grid_bits},
                           {"clusters", r.stats.clusters},
                           {"clusters_chosen_by_encoder", o.config.clusters == 0},
                           {"segment_frames", h.segment_frames},
                           {"max_p", o.config.max_p},
                           {"reorder_vertices", o.config.reorder_vertices}};
  json.body()["stream"] = {{"path", o.output},
                           {"bytes", info.total_bytes},
                           {"parts", stream_parts_json(info)},
                           {"motion_bits", r.stats.motion_bits},
                           {"residual_bits", r.stats.residual_bits}};
  json.body()["rate"] = {{"stream_bits", rate.stream_bits},
                         {"bits_per_vertex_per_frame", rate.bpvf},
                         {"segment_bits", rate.segment_bits},
                         {"segment_bits_per_vertex_per_p_frame", rate.segment_bpvf}};
  json.body()["distortion"] = {{"input_units", distortion_json(input_units)}, {"grid_units", distortion_json(grid)}};
}

// Decodes the stream as written (the file, or the bytes sent to standard output) and compares it with
// what the encoder reconstructed; returns the mismatch, or empty.
std::string check_stream(const EncodeOptions& o, const EncodeResult& r, const AnimatedMesh& mesh) {
  DecodedAnimation decoded;
  if (is_stdout(o.output)) {
    MemoryByteSource src(r.stream.data(), r.stream.size());
    decode_animation(src, decoded);
  } else {
    decode_stream_file(o.output, decoded);
  }
  if (!decoded.damage.status.ok()) throw_stream_error(decoded.damage, decoded.header);
  if (decoded.grid.size() != r.reconstruction.size())
    return std::to_string(decoded.grid.size()) + " frames decoded, the encoder reconstructed " +
           std::to_string(r.reconstruction.size());
  for (size_t f = 0; f < decoded.grid.size(); ++f) {
    for (size_t v = 0; v < decoded.grid[f].size(); ++v) {
      const auto& d = decoded.grid[f][v];
      const auto& e = r.reconstruction[f][v];
      if (d != e) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "at frame %zu, vertex %zu: decoded (%u %u %u), encoder (%u %u %u)", f, v,
                      unsigned{d[0]}, unsigned{d[1]}, unsigned{d[2]}, unsigned{e[0]}, unsigned{e[1]}, unsigned{e[2]});
        return buf;
      }
    }
  }
  if (decoded.mesh.triangles != mesh.triangles) return "the decoded triangle list differs from the input's";
  return {};
}

int run_encode(EncodeOptions& o, JsonReport& json) {
  if (is_stdout(o.output)) {
    if (o.json) throw UsageError("-o - and --json both want standard output: give -o a file name");
    set_report_stream(stderr);
  }
  refuse_output_over_input(o.output, {o.input, o.pc2});

  const Clock::time_point read_start = Clock::now();
  const AnimatedMesh mesh = read_input(o.input, o.pc2, o.read);
  const double read_seconds = seconds_since(read_start);
  report_input(o, mesh, read_seconds, json);

  Progress progress("famc encode", o.quiet);
  o.config.progress = [&progress](double fraction, const char* stage) { progress.update(fraction, stage); };
  const Clock::time_point encode_start = Clock::now();
  o.config.coder = o.coder == "nary"     ? EntropyCoder::nary
                   : o.coder == "coder1" ? EntropyCoder::coder1
                   : o.coder == "coder2" ? EntropyCoder::coder2
                                         : EntropyCoder::coder3;
  const EncodeResult r = encode_animation(mesh, o.config);
  const double encode_seconds = seconds_since(encode_start);
  progress.finish();

  // Parsing the stream's own byte counts makes the report say what `famc info` will say.
  StreamInfo info;
  MemoryByteSource src(r.stream.data(), r.stream.size());
  const Status st = read_stream_info(src, info);
  if (!st.ok()) throw StreamError(st);
  write_stream_file(o.output, r.stream);

  report_result(o, mesh, r, info, json);
  report("time      read %.2f s, encode %.2f s\n", read_seconds, encode_seconds);
  json.body()["encode_seconds"] = encode_seconds;
  if (!o.check) return kExitOk;
  const std::string mismatch = check_stream(o, r, mesh);
  json.body()["check"] = {{"bit_exact", mismatch.empty()}, {"mismatch", mismatch.empty() ? Json(nullptr) : Json(mismatch)}};
  if (!mismatch.empty()) {
    report("C model decoder: MISMATCH %s\n", mismatch.c_str());
    return kExitCheckFailed;
  }
  report("C model decoder: bit-exact with the encoder's reconstruction (%llu vertex-frames)\n",
         static_cast<unsigned long long>(uint64_t{r.header.num_vertices} * r.reconstruction.size()));
  return kExitOk;
}

}  // namespace

void add_encode_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<EncodeOptions>();
  CLI::App* cmd = app.add_subcommand("encode", "Encode an animated mesh into a famc stream");
  cmd->add_option("INPUT", o->input,
                  "Folder of OBJ or OFF frames, a base OBJ/OFF mesh (with --pc2), an OBJ file of one object per "
                  "frame (with --objects-as-frames), or a glTF/GLB file animated by morph targets or a skin")
      ->required();
  cmd->add_option("-o,--output", o->output,
                  "Stream file to write (replaced only when encoding succeeds), or - for standard output")
      ->required()
      ->type_name("OUT.famc");
  cmd->add_option("--pc2", o->pc2, "PC2 point cache holding all the frames; the input mesh gives the triangles");
  add_mesh_input_options(cmd, o->read);
  cmd->add_option("--bits", o->config.quant_bits, "Q: quantisation bits of the residuals")
      ->capture_default_str()
      ->check(CLI::Range(4, 16));
  cmd->add_option("--affine-bits", o->config.affine_bits, "Quantisation bits of the affine motion parameters")
      ->capture_default_str()
      ->check(CLI::Range(4, 16));
  cmd->add_option("--clusters", o->config.clusters, "K: motion clusters; 0 lets the encoder choose")
      ->capture_default_str()
      ->check(CLI::Range(0u, profile::kMaxClusters));
  cmd->add_option("--segment", o->config.segment_frames, "P frames per temporal segment")
      ->capture_default_str()
      ->check(CLI::Range(1u, profile::kMaxSegmentFrames));
  cmd->add_option("--grid-bits", o->config.grid_bits, "G: bits per coordinate of the quantisation grid")
      ->capture_default_str()
      ->check(CLI::Range(profile::kMinGridBits, profile::kMaxGridBits));
  cmd->add_option("--max-p", o->config.max_p, "Delta prediction search range")
      ->capture_default_str()
      ->check(CLI::Range(0u, profile::kMaxDeltaOffset));
  cmd->add_flag("--reorder", o->config.reorder_vertices, "Code the vertices in breadth-first order over the mesh");
  cmd->add_option("--coder", o->coder,
                  "Entropy-coding configuration (paper sec. 7), all decoding to the same positions: coder3 (sec. 6: "
                  "delta prediction chosen by estimated bits), coder2 (sec. 5, by sum of absolute residuals), "
                  "coder1 (sec. 4) or nary (the N-ary arithmetic coder baseline); nary and coder1 are decoded by the "
                  "C model only")
      ->check(CLI::IsMember({"nary", "coder1", "coder2", "coder3"}))
      ->capture_default_str();
  cmd->add_flag("--check", o->check,
                "Decode the written stream with the C model decoder; exit 1 unless it equals the encoder's "
                "reconstruction bit for bit (the stream is kept, for inspection)");
  add_json_flag(cmd, o->json);
  add_quiet_flag(cmd, o->quiet);
  cmd->callback([o, &exit_code] {
    JsonReport json("encode", o->json);
    exit_code = run_command([&] { return run_encode(*o, json); }, &json);
  });
}

}  // namespace famc::cli
