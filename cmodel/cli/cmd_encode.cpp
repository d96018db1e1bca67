// `famc encode`: reads an animation, encodes it, writes the stream and reports its rate and the
// reconstruction's distortion. With --check, decodes the written file with the golden decoder and
// requires its output to equal the encoder's reconstruction bit for bit.
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "codec/codec.h"
#include "commands.h"
#include "common/byte_source.h"
#include "enc/encoder.h"
#include "enc/target_quality.h"
#include "errors.h"
#include "io/mesh_io.h"
#include "io/metrics.h"
#include "progress.h"
#include "report.h"
#include "stream_file.h"

namespace famc::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct EncodeOptions {
  std::string input, output, pc2;
  double fps = 0.0;  // glTF input: 0 samples at the keyframe times
  EncoderConfig config;
  std::string coder = "coder3";
  bool check = false;
  // An error target instead of Q (at most one is set, > 0).
  double kg = 0, rmse = 0, max_error = 0;
  bool grid_units = false;
};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void print_rate(const StreamInfo& info) {
  const uint32_t V = info.header.num_vertices, F = info.header.num_p_frames;
  const uint64_t stream_bits = 8 * info.total_bytes;
  std::printf("rate      %.4f bits per vertex per frame = %llu stream bits / (%u vertices * %u frames, "
              "I mesh included)\n",
              bits_per_vertex_per_frame(stream_bits, V, F + 1), static_cast<unsigned long long>(stream_bits), V, F + 1);
  if (F == 0) {
    std::printf("          no P frames\n");
    return;
  }
  uint64_t segment_bits = 0;
  for (uint32_t bytes : info.segment_bytes) segment_bits += 8 * (4 + uint64_t{bytes});
  std::printf("          %.4f bits per vertex per frame = %llu segment bits (with their byte counts) / "
              "(%u vertices * %u P frames)\n",
              bits_per_vertex_per_frame(segment_bits, V, F), static_cast<unsigned long long>(segment_bits), V, F);
}

void print_summary(const EncodeOptions& o, const AnimatedMesh& mesh, const EncodeResult& r, const StreamInfo& info) {
  const StreamHeader& h = r.header;
  std::printf("input     %s: %u vertices, %zu triangles, %zu frames (I mesh + %u P frames)\n", o.input.c_str(),
              mesh.num_vertices, mesh.triangles.size(), mesh.frames.size(), h.num_p_frames);
  std::printf("coding    %s, %s, Q %d, affine %d bits, grid %u bits, %u clusters%s, %u P frames per segment, "
              "max p %u, %s\n",
              o.coder.c_str(), o.config.rate_distortion ? "rate-distortion decisions" : "fixed rules",
              o.config.quant_bits, o.config.affine_bits, unsigned{h.grid_bits}, r.stats.clusters,
              o.config.clusters == 0 ? " (chosen by the encoder)" : "", unsigned{h.segment_frames}, r.stats.max_p,
              r.stats.reordered ? "vertices reordered breadth first" : "vertices in input order");
  std::printf("stream    %s: %llu bytes\n", o.output.c_str(), static_cast<unsigned long long>(info.total_bytes));
  print_stream_parts(info);
  std::printf("  in the segments: motion %llu bits, residuals %llu bits\n",
              static_cast<unsigned long long>(r.stats.motion_bits),
              static_cast<unsigned long long>(r.stats.residual_bits));
  print_rate(info);
  const AnimatedMesh decoded = grid_frames_to_mesh(h, r.reconstruction, mesh.triangles);
  print_distortion("error     input units: ", mesh, decoded);
  print_distortion("          grid units:  ", grid_units_mesh(r.input_on_grid), grid_units_mesh(r.reconstruction));
}

// Decodes the file just written and compares it with what the encoder reconstructed.
// triangles_reordered: the stream's triangles may come in another order (--reorder-triangles).
int check_stream(const std::string& path, const EncodeResult& r, const AnimatedMesh& mesh, bool triangles_reordered) {
  const DecodedAnimation decoded = decode_stream_file(path);
  if (decoded.grid.size() != r.reconstruction.size()) {
    std::printf("C model decoder: MISMATCH: %zu frames decoded, the encoder reconstructed %zu\n",
                decoded.grid.size(), r.reconstruction.size());
    return kExitCheckFailed;
  }
  for (size_t f = 0; f < decoded.grid.size(); ++f) {
    for (size_t v = 0; v < decoded.grid[f].size(); ++v) {
      const auto& d = decoded.grid[f][v];
      const auto& e = r.reconstruction[f][v];
      if (d != e) {
        std::printf("C model decoder: MISMATCH at frame %zu, vertex %zu: decoded (%u %u %u), encoder (%u %u %u)\n", f,
                    v, unsigned{d[0]}, unsigned{d[1]}, unsigned{d[2]}, unsigned{e[0]}, unsigned{e[1]}, unsigned{e[2]});
        return kExitCheckFailed;
      }
    }
  }
  if (triangles_reordered ? canonical_triangles(decoded.mesh.triangles) != canonical_triangles(mesh.triangles)
                          : decoded.mesh.triangles != mesh.triangles) {
    std::printf("C model decoder: MISMATCH: the decoded triangle list differs from the input's\n");
    return kExitCheckFailed;
  }
  std::printf("C model decoder: bit-exact with the encoder's reconstruction (%llu vertex-frames)\n",
              static_cast<unsigned long long>(uint64_t{r.header.num_vertices} * r.reconstruction.size()));
  return kExitOk;
}

// The encode the options ask for: at Q, or searched for an error target (then `note` says what it reached).
EncodeResult encode_as_asked(const EncodeOptions& o, const AnimatedMesh& mesh, std::string& note) {
  if (o.kg <= 0 && o.rmse <= 0 && o.max_error <= 0) return encode_animation(mesh, o.config);
  QualityTarget t;
  t.metric = o.kg > 0 ? QualityMetric::kg_percent : o.rmse > 0 ? QualityMetric::rmse : QualityMetric::max_error;
  t.value = o.kg > 0 ? o.kg : o.rmse > 0 ? o.rmse : o.max_error;
  t.grid_units = o.grid_units;
  TargetResult r = encode_to_target(mesh, o.config, t);
  const char* name = o.kg > 0 ? "KG error" : o.rmse > 0 ? "RMSE" : "max abs error";
  const char* unit = o.kg > 0 ? " %" : o.grid_units ? " grid steps" : " input units";
  char buf[256];
  std::snprintf(buf, sizeof buf, "target    %s %g%s: %s %.6g%s at q %.3f (%u encodes)\n", name, t.value, unit,
                r.met ? "reached" : "NOT MET, closest", r.reached, unit, r.quality, r.encodes);
  note = buf;
  return std::move(r.encoded);
}

int run_encode(EncodeOptions& o) {
  const Clock::time_point read_start = Clock::now();
  const AnimatedMesh mesh = read_animation(o.input, o.pc2, o.fps);
  const double read_seconds = seconds_since(read_start);

  ProgressBar bar;
  o.config.progress = [&bar](double fraction, const char* stage) { bar.update(fraction, stage); };
  const Clock::time_point encode_start = Clock::now();
  o.config.coder = o.coder == "nary"     ? EntropyCoder::nary
                   : o.coder == "coder1" ? EntropyCoder::coder1
                   : o.coder == "coder2" ? EntropyCoder::coder2
                                         : EntropyCoder::coder3;
  std::string target_note;
  const EncodeResult r = encode_as_asked(o, mesh, target_note);
  const double encode_seconds = seconds_since(encode_start);
  bar.finish();

  // Parsing the stream's own byte counts makes the report say what `famc info` will say.
  StreamInfo info;
  MemoryByteSource src(r.stream.data(), r.stream.size());
  const Status st = read_stream_info(src, info);
  if (!st.ok()) throw StreamError(st);
  write_stream_file(o.output, r.stream);

  print_summary(o, mesh, r, info);
  std::fputs(target_note.c_str(), stdout);
  std::printf("time      read %.2f s, encode %.2f s\n", read_seconds, encode_seconds);
  return o.check ? check_stream(o.output, r, mesh, o.config.reorder_triangles) : kExitOk;
}

}  // namespace

void add_encode_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<EncodeOptions>();
  CLI::App* cmd = app.add_subcommand("encode", "Encode an animated mesh into a famc stream");
  cmd->add_option("input", o->input,
                  "Folder of OBJ or OFF frames, a base OBJ/OFF mesh (with --pc2), or a glTF/GLB file animated by "
                  "morph targets")
      ->required();
  cmd->add_option("-o,--output", o->output, "Stream file to write (replaced only when encoding succeeds)")
      ->required();
  cmd->add_option("--pc2", o->pc2, "PC2 point cache holding all the frames; the input mesh gives the triangles");
  cmd->add_option("--fps", o->fps,
                  "glTF input: sample the morph-weight animation at this many frames per second (linear, step "
                  "or cubic-spline interpolation as the file says); 0 takes one frame per keyframe")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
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
  cmd->add_flag("!--no-rdoq", o->config.rdoq,
                "Rate-distortion encoder: round the residual coefficients instead of choosing them by rate and "
                "distortion (RDOQ)");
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
  cmd->add_flag("--reorder-triangles", o->config.reorder_triangles,
                "Code the triangles sorted (the same triangles and windings; the decoder outputs them in that order): "
                "a smaller I mesh");
  cmd->add_flag("!--fixed-rules", o->config.rate_distortion,
                "No rate-distortion decisions: steps from the largest coefficient per segment (--bits, --affine-bits), "
                "rounding, K by prediction error (the conformance suite's encoder)");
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
  cmd->callback([o, &exit_code] { exit_code = run_command([&] { return run_encode(*o); }); });
}

}  // namespace famc::cli
