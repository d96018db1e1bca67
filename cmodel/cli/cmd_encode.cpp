// `famc encode`: reads an animation, encodes it (at a quality Q, or searched for an error target with
// --kg / --rmse / --max-error), writes the stream and reports its rate and the reconstruction's
// distortion. With --check, decodes the written stream with the golden decoder and
// requires its output to equal the encoder's reconstruction bit for bit. The stream never replaces
// an input and appears complete or not at all (outputs.h).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>

#include "codec/codec.h"
#include "commands.h"
#include "common/byte_source.h"
#include "console.h"
#include "enc/encoder.h"
#include "enc/target_quality.h"
#include "errors.h"
#include "io/mesh_io.h"
#include "io/metrics.h"
#include "json_report.h"
#include "mpeg_ref.h"
#include "mesh_input.h"
#include "outputs.h"
#include "progress.h"
#include "report.h"
#include "stream_file.h"

namespace famc::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct EncodeOptions {
  std::string input, output, pc2, format = "famc", key_frame;
  ReadOptions read;
  EncoderConfig config;
  std::string coder = "coder3";
  bool check = false, json = false, quiet = false;
  // An error target instead of Q (at most one is set, > 0).
  double kg = 0, rmse = 0, max_error = 0;
  bool grid_units = false;
};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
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

bool has_target(const EncodeOptions& o) { return o.kg > 0 || o.rmse > 0 || o.max_error > 0; }
const char* target_option(const EncodeOptions& o) { return o.kg > 0 ? "--kg" : o.rmse > 0 ? "--rmse" : "--max-error"; }

// `quality`: the q = Q + offset the stream was coded at (an error target's search chose it).
void report_result(const EncodeOptions& o, const AnimatedMesh& mesh, const EncodeResult& r, const StreamInfo& info,
                   double quality, JsonReport& json) {
  const StreamHeader& h = r.header;
  char q_text[64];
  if (has_target(o))
    std::snprintf(q_text, sizeof q_text, "Q %.3f (chosen by the %s search)", quality, target_option(o));
  else
    std::snprintf(q_text, sizeof q_text, "Q %d", o.config.quant_bits);
  report("coding    %s, %s, %s, affine %d bits, grid %u bits, %u clusters%s, %u P frames per segment, "
         "max p %u, %s\n",
         o.coder.c_str(), o.config.rate_distortion ? "rate-distortion decisions" : "fixed rules", q_text,
         o.config.affine_bits, unsigned{h.grid_bits}, r.stats.clusters,
         o.config.clusters == 0 ? " (chosen by the encoder)" : "", unsigned{h.segment_frames}, r.stats.max_p,
         h.version == 2        ? "vertices in the I mesh traversal's order (bitstream version 2)"
         : r.stats.reordered ? "vertices reordered breadth first"
                             : "vertices in input order");
  report("stream    %s: %llu bytes\n", o.output.c_str(), static_cast<unsigned long long>(info.total_bytes));
  print_stream_parts(info);
  report("  in the segments: motion %llu bits, residuals %llu bits\n",
         static_cast<unsigned long long>(r.stats.motion_bits), static_cast<unsigned long long>(r.stats.residual_bits));
  const Rate rate = measure_rate(info);
  print_rate(info, rate);
  const AnimatedMesh decoded = grid_frames_to_mesh(h, r.reconstruction, mesh.triangles);
  const Distortion input_units = measure_distortion(mesh, decoded);
  const Distortion grid = measure_distortion(grid_units_mesh(r.input_on_grid), grid_units_mesh(r.reconstruction));
  print_distortion("error     input units: ", input_units);
  print_distortion("          grid units:  ", grid);

  json.body()["coding"] = {{"coder", o.coder},
                           {"rate_distortion", o.config.rate_distortion},
                           {"rdoq", o.config.rate_distortion && o.config.rdoq},
                           // with an error target the search's q is fractional: quality alone says it
                           {"quant_bits", has_target(o) ? Json(nullptr) : Json(o.config.quant_bits)},
                           {"quality", quality},
                           {"quality_chosen_by", has_target(o) ? Json(target_option(o)) : Json(nullptr)},
                           {"affine_bits", o.config.affine_bits},
                           {"grid_bits", h.grid_bits},
                           {"clusters", r.stats.clusters},
                           {"clusters_chosen_by_encoder", o.config.clusters == 0},
                           {"segment_frames", h.segment_frames},
                           {"max_p", r.stats.max_p},
                           {"reorder_vertices", r.stats.reordered},
                           {"reorder_triangles", o.config.reorder_triangles}};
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
// what the encoder reconstructed; returns the mismatch, or empty. With --reorder-triangles the
// stream's triangles come in another order: then the triangle sets are compared.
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
  const bool same_triangles = o.config.reorder_triangles || o.config.bitstream_version == 2
                                  ? canonical_triangles(decoded.mesh.triangles) == canonical_triangles(mesh.triangles)
                                  : decoded.mesh.triangles == mesh.triangles;
  if (!same_triangles) return "the decoded triangle list differs from the input's";
  return {};
}

// The rate-distortion encoder's residual step is 2^(G + 3 - Q) / 256 grid steps: at Q = G - 3 it is a
// quarter of a grid step, and a finer one leaves the reconstruction on the same grid points while
// costing more bits (measured on the chicken excerpt: Q 13 and Q 14 on the 16-bit grid give the same
// reconstruction, exactly the input on the grid, with 22 % more bits at 14). A higher --bits is clamped
// to G - 3 with a warning, in the report and the JSON document's "warnings".
void clamp_quality_to_grid(EncodeOptions& o, JsonReport& json) {
  if (!o.config.rate_distortion || has_target(o)) return;
  const int highest = std::max(4, o.config.grid_bits - 3);
  if (o.config.quant_bits <= highest) return;
  warn("--bits " + std::to_string(o.config.quant_bits) + " is finer than the " + std::to_string(o.config.grid_bits) +
       "-bit grid can use: from Q " + std::to_string(highest) +
       " the residual step is a quarter of a grid step or less, so a higher Q gives the same reconstruction with "
       "more bits; coding at Q " + std::to_string(highest));
  json.body()["requested_quant_bits"] = o.config.quant_bits;
  o.config.quant_bits = highest;
}

// The encode the options ask for: at Q, or searched for an error target (then `note` is the report's
// line on what it reached, and the JSON document's "target" says the same).
// `quality` is set to the q the stream is coded at.
EncodeResult encode_as_asked(const EncodeOptions& o, const AnimatedMesh& mesh, std::string& note, double& quality,
                             JsonReport& json) {
  quality = o.config.quant_bits + o.config.quant_offset;
  if (!has_target(o)) return encode_animation(mesh, o.config);
  QualityTarget t;
  t.metric = o.kg > 0 ? QualityMetric::kg_percent : o.rmse > 0 ? QualityMetric::rmse : QualityMetric::max_error;
  t.value = o.kg > 0 ? o.kg : o.rmse > 0 ? o.rmse : o.max_error;
  t.grid_units = o.grid_units;
  TargetResult r = encode_to_target(mesh, o.config, t);
  quality = r.quality;
  const char* name = o.kg > 0 ? "KG error" : o.rmse > 0 ? "RMSE" : "max abs error";
  const char* unit = o.kg > 0 ? " %" : o.grid_units ? " grid steps" : " input units";
  char buf[256];
  std::snprintf(buf, sizeof buf, "target    %s %g%s: %s %.6g%s at q %.3f (%u encodes)\n", name, t.value, unit,
                r.met ? "reached" : "NOT MET, closest", r.reached, unit, r.quality, r.encodes);
  note = buf;
  json.body()["target"] = {{"metric", o.kg > 0 ? "kg_error_percent" : o.rmse > 0 ? "rmse" : "max_abs_error"},
                           {"value", t.value},
                           {"grid_units", o.kg > 0 ? false : o.grid_units},
                           {"reached", r.reached},
                           {"met", r.met},
                           {"quality", r.quality},
                           {"encodes", r.encodes}};
  return std::move(r.encoded);
}

int run_encode(EncodeOptions& o, JsonReport& json) {
  check_input(o.input);
  if (!o.pc2.empty()) check_input(o.pc2);
  if (is_stdout(o.output)) {
    if (o.json) throw UsageError("-o - and --json both want standard output: give -o a file name");
    set_report_stream(stderr);
  }
  refuse_output_over_input(o.output, {o.input, o.pc2});
  clamp_quality_to_grid(o, json);

  const Clock::time_point read_start = Clock::now();
  const AnimatedMesh mesh = read_input(o.input, o.pc2, o.read);
  const double read_seconds = seconds_since(read_start);
  report_input(o, mesh, read_seconds, json);
  if (o.format == "mpeg-ref") {
    if (has_target(o)) throw UsageError("--format mpeg-ref takes --bits (qCoord), not an error target");
    return run_mpeg_encode(mesh, o.output, o.key_frame, o.config.segment_frames, o.config.quant_bits, json);
  }

  Progress progress("famc encode", o.quiet);
  if (has_target(o)) {
    // The search runs up to kSearchEncodes encodes (enc/target_quality.h), each reporting 0 .. 1: the
    // run's fraction is the encodes done over that bound (the search may end sooner, never later).
    constexpr int kSearchEncodes = 12;
    struct Search {
      std::mutex mutex;  // the encoder reports from its worker threads
      int encodes = 0;   // finished
      bool started = false;
    };
    auto search = std::make_shared<Search>();
    o.config.progress = [&progress, search](double fraction, const char* stage) {
      std::lock_guard<std::mutex> lock(search->mutex);
      if (fraction <= 0.0 && search->started) ++search->encodes;  // an encode starts at 0
      search->started = true;
      const std::string what = "search encode " + std::to_string(search->encodes + 1) + " (of at most " +
                               std::to_string(kSearchEncodes) + "): " + stage;
      progress.update((search->encodes + fraction) / kSearchEncodes, what);
    };
  } else {
    o.config.progress = [&progress](double fraction, const char* stage) { progress.update(fraction, stage); };
  }
  const Clock::time_point encode_start = Clock::now();
  o.config.coder = o.coder == "nary"     ? EntropyCoder::nary
                   : o.coder == "coder1" ? EntropyCoder::coder1
                   : o.coder == "coder2" ? EntropyCoder::coder2
                                         : EntropyCoder::coder3;
  std::string target_note;
  double quality = 0;
  const EncodeResult r = encode_as_asked(o, mesh, target_note, quality, json);
  const double encode_seconds = seconds_since(encode_start);
  progress.update(1.0, "done");
  progress.finish();

  // Parsing the stream's own byte counts makes the report say what `famc info` will say.
  StreamInfo info;
  MemoryByteSource src(r.stream.data(), r.stream.size());
  const Status st = read_stream_info(src, info);
  if (!st.ok()) throw StreamError(st);
  write_stream_file(o.output, r.stream);

  report_result(o, mesh, r, info, quality, json);
  if (!target_note.empty()) report("%s", target_note.c_str());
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
  cmd->add_option("--format", o->format,
                  "famc (default) or mpeg-ref: a stream of the MPEG-4 AFX reference software's syntax, DCT mode "
                  "(docs/mpeg_reference.md); --bits is then qCoord and --segment the frames per AU")
      ->check(CLI::IsMember({"famc", "mpeg-ref"}));
  cmd->add_option("--key-frame", o->key_frame,
                  "With --format mpeg-ref: where to write the key frame (VRML; default OUT without its extension + "
                  "FF.wrl)");
  add_mesh_input_options(cmd, o->read);
  CLI::Option* bits = cmd->add_option("--bits", o->config.quant_bits,
                                      "Q: the quality; rate-distortion encoder, residual step 2^(G + 3 - Q) grid steps/256 "
                                      "in the orthonormal DCT domain; fixed rules, quantisation bits of the residuals")
                          ->capture_default_str()
                          ->check(CLI::Range(4, 16));
  CLI::Option* kg = cmd->add_option("--kg", o->kg,
                                    "Instead of --bits: the smallest stream whose KG error (percent) is at most this "
                                    "(a search over the quality; reported with what it reached)")
                        ->check(CLI::PositiveNumber);
  CLI::Option* rmse = cmd->add_option("--rmse", o->rmse, "Instead of --bits: an RMSE target (input units, or --grid-units)")
                          ->check(CLI::PositiveNumber);
  CLI::Option* max_error =
      cmd->add_option("--max-error", o->max_error,
                      "Instead of --bits: a target for the largest coordinate error (input units, or --grid-units)")
          ->check(CLI::PositiveNumber);
  kg->excludes(bits)->excludes(rmse)->excludes(max_error);
  rmse->excludes(bits)->excludes(max_error);
  max_error->excludes(bits);
  cmd->add_flag("--grid-units", o->grid_units, "--rmse and --max-error are in grid steps");
  // Flags that clear a setting, by a callback: the help then names them plainly (no "{false}").
  cmd->add_flag_callback("--no-rdoq", [o] { o->config.rdoq = false; },
                         "Rate-distortion encoder: round the residual coefficients instead of choosing them by rate "
                         "and distortion (RDOQ)");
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
  cmd->add_option_function<int>(
         "--bitstream-version", [o](int v) { o->config.bitstream_version = static_cast<uint8_t>(v); },
         "1 (default, every tier decodes it) or 2 (the C model only: the traversal-coded I mesh, "
         "docs/bitstream.md \"Version 2\")")
      ->check(CLI::Range(1, 2));
  cmd->add_flag("--reorder", o->config.reorder_vertices, "Code the vertices in breadth-first order over the mesh");
  cmd->add_flag("--reorder-triangles", o->config.reorder_triangles,
                "Code the triangles sorted (the same triangles and windings; the decoder outputs them in that order): "
                "a smaller I mesh");
  cmd->add_flag_callback("--fixed-rules", [o] { o->config.rate_distortion = false; },
                         "No rate-distortion decisions: steps from the largest coefficient per segment (--bits, "
                         "--affine-bits), rounding, K by prediction error (the conformance suite's encoder)");
  cmd->add_option("--threads", o->config.threads,
                  "Encoder threads (segments and segmentation trials in parallel; the stream is the same for any "
                  "count); 0 uses every hardware thread")
      ->capture_default_str();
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
