#include "vectors/suite.h"

#include <cstdio>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "enc/encoder.h"
#include "io/file_output.h"
#include "vectors/boundaries.h"
#include "vectors/content.h"
#include "vectors/dump_compression.h"
#include "vectors/error_site.h"
#include "vectors/errors.h"
#include "vectors/md5.h"
#include "vectors/stress.h"

namespace famc::vectors {
namespace fs = std::filesystem;
using nlohmann::json;

std::vector<uint8_t> read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_file_bytes(const std::string& path, const void* data, size_t size) {
  write_file_atomically(path, std::string_view(static_cast<const char*>(data), size));
}

namespace {

void log_line(const SuiteOptions& o, const std::string& s) {
  if (o.log) o.log(s);
}

void report_progress(const std::function<void(double, const std::string&)>& progress, size_t done, size_t total,
                     const std::string& stage) {
  if (progress) progress(total ? static_cast<double>(done) / static_cast<double>(total) : 1.0, stage);
}

json header_json(const StreamHeader& h) {
  return {{"num_vertices", h.num_vertices},
          {"num_triangles", h.num_triangles},
          {"num_p_frames", h.num_p_frames},
          {"num_segments", h.num_segments()},
          {"segment_frames", h.segment_frames},
          {"grid_bits", h.grid_bits},
          {"weight_bits", h.weight_bits},
          {"f_shift", h.f_shift},
          {"entropy_coder", static_cast<int>(h.entropy_coder)}};
}

json stats_json(const DecodeDump& d) {
  const SyntaxStats& s = d.stats;
  auto max_of = [&](SyntaxId id) { return s.count[static_cast<int>(id)] ? s.max[static_cast<int>(id)] : 0; };
  auto count_of = [&](SyntaxId id) { return s.count[static_cast<int>(id)]; };
  json codings = json::array();
  for (int k = 1; k <= 8; ++k)
    for (int two = 0; two < 2; ++two)
      if (s.codings >> (k - 1 + 8 * two) & 1) codings.push_back("k" + std::to_string(k) + (two ? "/2ctx" : "/1ctx"));
  json lengths = json::array();
  for (int l = 0; l <= 6; ++l)
    if (s.dct_lengths >> l & 1) lengths.push_back(1 << l);
  json last = json::array();
  for (int k = 0; k < 64; ++k)
    if (s.last_positions >> k & 1) last.push_back(k);
  uint64_t regular = 0, bypass = 0;
  for (size_t i = 0; i < d.contexts.zeros.size(); ++i) regular += d.contexts.zeros[i] + d.contexts.ones[i];
  bypass = d.num_bins - regular;  // bypass and terminating bins
  return {{"syntax_elements", d.num_elements},
          {"bins", d.num_bins},
          {"regular_bins", regular},
          {"bypass_and_terminating_bins", bypass},
          {"dct_rows", d.num_rows},
          {"clusters", max_of(SyntaxId::num_clusters_minus1) + 1},
          {"vertex_order_present", max_of(SyntaxId::vertex_order_present)},
          {"max_num_neighbours", max_of(SyntaxId::num_neighbours)},
          {"eta_1", count_of(SyntaxId::eta) ? max_of(SyntaxId::eta) : 0},
          {"dct_lengths", lengths},
          {"level_codings", codings},
          {"max_p", max_of(SyntaxId::p)},
          {"max_abs_dim_res", max_of(SyntaxId::abs_dim_res)},
          {"dim_res_sign_coded", s.dim_res_sign_coded},
          {"dim_res_sign_inferred", s.dim_res_sign_inferred},
          {"skip_rows", s.skip_rows},
          {"explicit_rows", s.explicit_rows},
          {"empty_rows", s.empty_rows},
          {"coded_rows", s.coded_rows},
          {"last_coefficient_positions", last},
          {"max_abs_level_minus1", max_of(SyntaxId::abs_level_minus1)},
          {"max_step", std::max({max_of(SyntaxId::step_d), max_of(SyntaxId::step_b), max_of(SyntaxId::step_residual)})}};
}

// Writes one vector's folder and returns its manifest entry.
json write_vector(const std::string& dir, const std::string& name, const std::vector<uint8_t>& stream,
                  const DecodeDump& d, uint64_t& total_bytes) {
  const json files = write_vector_files(dir + "/" + name, stream, d);
  for (const auto& [file, info] : files.items()) total_bytes += info.at("bytes").get<uint64_t>();
  return {{"name", name},
          {"header", header_json(d.header)},
          {"profile", "famc-v1"},
          {"stream_md5", md5_hex(stream)},
          {"output_md5", md5_hex(d.output)},
          {"stream_bytes", stream.size()},
          {"output_bytes", d.output.size()},
          {"stats", stats_json(d)},
          {"files", files}};
}

void require(bool ok, const std::string& what) {
  if (!ok) throw GenerationError(what);
}

}  // namespace

namespace {

// The dumps manifest of the compact form: its entries of the hex dumps and output.bin (the text
// dumps are not written).
std::string hex_only_manifest(const std::string& manifest) {
  nlohmann::ordered_json m = nlohmann::ordered_json::parse(manifest);
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const auto& f : m.at("files")) {
    const std::string name = f.at("file");
    if (name.size() < 4 || name.compare(name.size() - 4, 4, ".txt") != 0) files.push_back(f);
  }
  m["files"] = files;
  return m.dump(1) + "\n";
}

}  // namespace

json write_vector_files(const std::string& dir, const std::vector<uint8_t>& stream, const DecodeDump& d,
                        bool compact) {
  fs::create_directories(dir);
  json files = json::object();
  auto put = [&](const std::string& file, const void* data, size_t size) {
    write_file_bytes(dir + "/" + file, data, size);
    files[file] = {{"bytes", size}, {"md5", md5_hex(static_cast<const uint8_t*>(data), size)}};
  };
  put("stream.famc", stream.data(), stream.size());
  if (!d.status.ok()) {
    const std::string error = std::string(status_code_name(d.status.code)) + "\n" + d.status.message + "\n" +
                              error_site_line(find_error_site(stream)) + "\n";
    put("error.txt", error.data(), error.size());
    return files;
  }
  put("output.bin", d.output.data(), d.output.size());
  const std::string md5_line = md5_hex(d.output) + "  output.bin\n";
  put("output.md5", md5_line.data(), md5_line.size());
  for (const auto& [file, text] : d.files) {
    if (!compact) {
      put(file, text.data(), text.size());
    } else if (file == "dumps.json") {
      const std::string manifest = hex_only_manifest(text);
      put(file, manifest.data(), manifest.size());
    } else if (file.size() > 4 && file.compare(file.size() - 4, 4, ".hex") == 0) {
      const std::string packed = compress_dump(text);
      put(file + kCompressedSuffix, packed.data(), packed.size());
    }
  }
  return files;
}

SuiteSummary generate_suite(const SuiteOptions& o) {
  SuiteSummary sum;
  const std::string out = o.out_dir;
  fs::create_directories(out);
  const std::string src_out = out + "/sources";
  fs::create_directories(src_out);
  const std::string sources = o.sources_dir.empty() ? src_out : o.sources_dir;

  // Sources: cut anew from the data, or taken from `sources` (and copied when it is elsewhere).
  json source_list = json::array();
  for (const SourceCut& cut : source_cuts()) {
    if (!o.data_dir.empty()) {
      log_line(o, "cut       " + cut.name + " from " + o.data_dir);
      write_source(cut_source(o.data_dir, cut), src_out, cut.name);
    } else if (fs::weakly_canonical(sources) != fs::weakly_canonical(src_out)) {
      for (const char* ext : {".obj", ".pc2"})
        fs::copy_file(sources + "/" + cut.name + ext, src_out + "/" + cut.name + ext,
                      fs::copy_options::overwrite_existing);
    }
    json files = json::object();
    for (const char* ext : {".obj", ".pc2"}) {
      const std::vector<uint8_t> b = read_file_bytes(src_out + "/" + cut.name + ext);
      files[cut.name + ext] = {{"bytes", b.size()}, {"md5", md5_hex(b)}};
      sum.total_bytes += b.size();
    }
    source_list.push_back({{"name", cut.name},
                           {"from", cut.sequence},
                           {"frame_files", cut.frame_pattern},
                           {"first_frame", cut.first_frame},
                           {"frames", cut.num_frames},
                           {"seed_vertex", cut.seed_vertex},
                           {"vertices", cut.num_vertices},
                           {"files", files}});
  }

  // Progress counts vectors; the boundary and the error vectors count as one step each.
  const size_t steps = encoder_suite().size() + stress_suite().size() + 2;
  size_t step = 0;
  json vectors = json::array();
  for (const EncoderSpec& spec : encoder_suite()) {
    report_progress(o.progress, step++, steps, "encoder vectors");
    if (!o.only.empty() && spec.name.find(o.only) == std::string::npos) continue;
    AnimatedMesh mesh = read_source(src_out, spec.source);
    require(spec.frames <= mesh.frames.size(), spec.name + ": the source has too few frames");
    mesh.frames.resize(spec.frames);
    const EncodeResult enc = encode_animation(mesh, spec.config);
    const DecodeDump d = decode_with_dumps(enc.stream);
    require(d.status.ok(), spec.name + ": the golden decoder rejects the stream: " + d.status.message);
    std::vector<uint8_t> out_plain;
    require(decode_output(enc.stream, out_plain).ok() && out_plain == d.output,
            spec.name + ": output differs with and without the observer");
    // The encoder's own reconstruction (user order) is what the decoder outputs (coded order).
    const size_t V = mesh.num_vertices;
    require(d.output.size() == enc.reconstruction.size() * V * 6 && d.coded_to_original.size() == V,
            spec.name + ": output size");
    for (size_t f = 0; f < enc.reconstruction.size(); ++f)
      for (size_t c = 0; c < V; ++c)
        for (int a = 0; a < 3; ++a) {
          const size_t at = (f * V + c) * 6 + 2 * static_cast<size_t>(a);
          const uint16_t got = static_cast<uint16_t>(d.output[at] | d.output[at + 1] << 8);
          require(got == enc.reconstruction[f][d.coded_to_original[c]][a],
                  spec.name + ": the decoder's output differs from the encoder's reconstruction at frame " +
                      std::to_string(f));
        }
    json e = write_vector(out, spec.name, enc.stream, d, sum.total_bytes);
    e["kind"] = "encoder";
    e["description"] = spec.description;
    e["source"] = spec.source;
    e["source_frames"] = spec.frames;
    e["encoder_settings"] = describe_config(spec.config);
    vectors.push_back(e);
    sum.contexts.add(d.contexts);
    ++sum.vectors;
    log_line(o, "vector    " + spec.name + ": " + std::to_string(enc.stream.size()) + " bytes, " +
                    std::to_string(d.num_bins) + " bins");
  }

  // The valid streams the error vectors are mutated from (small, and between them every section kind).
  static const char* const kErrorBases[] = {
      "stress_minimal",   "stress_v1_dct1", "stress_seg2_short",  "stress_k9_max_neighbours", "stress_weights_qw1",
      "stress_dimres_b0", "stress_escape_max", "stress_max_coeff", "stress_vertex_order",      "stress_p32",
      "stress_k2_eta_none"};
  std::vector<NamedStream> error_bases;
  for (const StressSpec& spec : stress_suite()) {
    report_progress(o.progress, step++, steps, "stress vectors");
    const bool base = std::find_if(std::begin(kErrorBases), std::end(kErrorBases),
                                   [&](const char* n) { return spec.name == n; }) != std::end(kErrorBases);
    if (base && o.only.empty()) error_bases.push_back({spec.name, generate_stress_vector(spec).stream});
    if (!o.only.empty() && spec.name.find(o.only) == std::string::npos) continue;
    const StressVector sv = generate_stress_vector(spec);
    const DecodeDump d = decode_with_dumps(sv.stream);
    require(d.status.ok(), spec.name + ": the golden decoder rejects the stream: " + d.status.message);
    require(d.row_levels == sv.row_levels, spec.name + ": decoded levels differ from the generated ones");
    std::vector<uint8_t> out_plain;
    require(decode_output(sv.stream, out_plain).ok() && out_plain == d.output,
            spec.name + ": output differs with and without the observer");
    json e = write_vector(out, spec.name, sv.stream, d, sum.total_bytes);
    e["kind"] = "stress";
    e["description"] = spec.description;
    char seed[32];
    std::snprintf(seed, sizeof seed, "0x%llx", static_cast<unsigned long long>(spec.seed));
    e["seed"] = seed;
    e["features"] = sv.features;
    vectors.push_back(e);
    sum.contexts.add(d.contexts);
    ++sum.vectors;
    log_line(o, "vector    " + spec.name + ": " + std::to_string(sv.stream.size()) + " bytes, " +
                    std::to_string(d.num_bins) + " bins");
  }

  // Boundary vectors: valid ones join the vectors, rejected ones the error vectors (after the found ones).
  report_progress(o.progress, step++, steps, "boundary vectors");
  std::vector<std::pair<BoundaryVector, DecodeDump>> rejected;
  for (BoundaryVector& bv : boundary_vectors()) {
    if (!o.only.empty() && bv.name.find(o.only) == std::string::npos) continue;
    DecodeDump d = decode_with_dumps(bv.stream);
    for (const std::string& t : bv.targets) {
      const std::string name = t.substr(0, t.find(':')), side = t.substr(t.find(':') + 1);
      const auto& all = targets();
      const auto it = std::find_if(all.begin(), all.end(), [&](const Target& x) { return name == x.name; });
      require(it != all.end(), bv.name + ": no target " + name + " in spec/checks.def");
      const std::vector<std::string> sides = target_sides(*it);
      require(std::find(sides.begin(), sides.end(), side) != sides.end(), bv.name + ": " + name + " has no side " + side);
      const bool fires = !d.status.ok() && it->check == std::string(error_name(d.status.error));
      if (side == "past" && std::string(it->kind) != "clip")
        require(fires, bv.name + ": " + t + " must fail check " + it->check + ", not " + error_name(d.status.error));
      else if (side == "at" && std::string(it->kind) == "bound")
        require(!fires, bv.name + ": " + t + " must pass check " + it->check);
      else
        require(d.status.ok(), bv.name + ": " + t + " must decode, not fail " + error_name(d.status.error));
    }
    if (!d.status.ok()) {
      rejected.push_back({std::move(bv), std::move(d)});
      continue;
    }
    json e = write_vector(out, bv.name, bv.stream, d, sum.total_bytes);
    e["kind"] = "boundary";
    e["description"] = bv.description;
    e["targets"] = bv.targets;
    vectors.push_back(e);
    sum.contexts.add(d.contexts);
    ++sum.vectors;
    log_line(o, "boundary  " + bv.name + ": " + std::to_string(bv.stream.size()) + " bytes");
  }

  // Error vectors: streams to reject, each with the error code a decoder must report.
  json errors = json::array();
  report_progress(o.progress, step++, steps, "error vectors");
  for (const ErrorVector& e : find_error_vectors(error_bases)) {
    const DecodeDump d = decode_with_dumps(e.stream);
    require(d.status.code == e.code && e.message == d.status.message, e.name + ": the observer changes the error");
    const json files = write_vector_files(out + "/errors/" + e.name, e.stream, d);
    for (const auto& [file, info] : files.items()) sum.total_bytes += info.at("bytes").get<uint64_t>();
    errors.push_back({{"name", e.name},
                      {"folder", "errors/" + e.name},
                      {"expected_error", status_code_name(e.code)},
                      {"check", e.message},
                      {"check_id", error_name(d.status.error)},
                      {"position", error_site_line(find_error_site(e.stream))},
                      {"made_from", e.base},
                      {"mutation", e.mutation},
                      {"last_element_before_the_error", e.last_element},
                      {"stream_md5", md5_hex(e.stream)},
                      {"stream_bytes", e.stream.size()},
                      {"files", files}});
    log_line(o, "error     " + e.name + ": " + e.mutation + " of " + e.base);
    ++sum.error_vectors;
  }

  for (const auto& [bv, d] : rejected) {
    const std::string name = std::string("err_") + status_code_name(d.status.code) + "_" + bv.name;
    const json files = write_vector_files(out + "/errors/" + name, bv.stream, d);
    for (const auto& [file, info] : files.items()) sum.total_bytes += info.at("bytes").get<uint64_t>();
    errors.push_back({{"name", name},
                      {"folder", "errors/" + name},
                      {"expected_error", status_code_name(d.status.code)},
                      {"check", d.status.message},
                      {"check_id", error_name(d.status.error)},
                      {"position", error_site_line(find_error_site(bv.stream))},
                      {"made_from", "boundary"},
                      {"mutation", bv.description},
                      {"targets", bv.targets},
                      {"stream_md5", md5_hex(bv.stream)},
                      {"stream_bytes", bv.stream.size()},
                      {"files", files}});
    log_line(o, "error     " + name + ": " + bv.description);
    ++sum.error_vectors;
  }

  const auto [both, reachable] = context_coverage_count(sum.contexts);
  json contexts = json::array();
  for (int g = 0; g < kNumGlobalContexts; ++g)
    contexts.push_back({{"index", g},
                        {"name", context_name(g)},
                        {"reachable", context_reachable(g)},
                        {"zeros", sum.contexts.zeros[static_cast<size_t>(g)]},
                        {"ones", sum.contexts.ones[static_cast<size_t>(g)]}});
  json manifest = {{"suite", "famc conformance vectors"},
                   {"format_version", 1},
                   {"bitstream_version", 1},
                   {"profile", "famc-v1"},
                   {"generator", "famc vectors (cmodel/vectors)"},
                   {"layout", "docs/conformance.md"},
                   {"num_vectors", sum.vectors},
                   {"sources", source_list},
                   {"vectors", vectors},
                   {"num_error_vectors", errors.size()},
                   {"error_vectors", errors},
                   {"context_coverage", {{"reachable", reachable}, {"coded_with_both_values", both}, {"contexts", contexts}}}};
  const std::string text = manifest.dump(1) + "\n";
  sum.total_bytes += text.size();
  // total_bytes of the manifest itself cannot be inside it; it is reported by the tool.
  write_file_bytes(out + "/manifest.json", text);
  report_progress(o.progress, steps, steps, "done");
  return sum;
}

CheckResult check_suite(const std::string& dir, bool dumps, const std::function<void(const std::string&)>& log,
                        const std::function<void(double, const std::string&)>& progress) {
  CheckResult r;
  const std::vector<uint8_t> mbytes = read_file_bytes(dir + "/manifest.json");
  const json manifest = json::parse(mbytes.begin(), mbytes.end());
  const size_t total = manifest.at("vectors").size() + manifest.value("error_vectors", json::array()).size();
  for (const json& v : manifest.at("vectors")) {
    report_progress(progress, r.vectors, total, "valid vectors");
    const std::string name = v.at("name").get<std::string>();
    const std::string vdir = dir + "/" + name;
    ++r.vectors;
    auto fail = [&](const std::string& what) {
      ++r.failures;
      r.messages.push_back(name + ": " + what);
      if (log) log("FAIL      " + name + ": " + what);
    };
    std::vector<uint8_t> stream;
    try {
      stream = read_file_bytes(vdir + "/stream.famc");
    } catch (const std::exception& e) {
      fail(e.what());
      continue;
    }
    if (md5_hex(stream) != v.at("stream_md5").get<std::string>()) fail("stream.famc differs from its md5");
    std::vector<uint8_t> output;
    StreamHeader h;
    const Status st = decode_output(stream, output, &h);
    if (!st.ok()) {
      fail(std::string("does not decode: ") + st.message);
      continue;
    }
    if (md5_hex(output) != v.at("output_md5").get<std::string>()) fail("decoded output differs from output_md5");
    if (!dumps) {
      if (log) log("ok        " + name);
      continue;
    }
    const DecodeDump d = decode_with_dumps(stream);
    r.contexts.add(d.contexts);
    if (!d.status.ok() || d.output != output) fail("decoding with the observer changes the output");
    bool same = true;
    for (const auto& [file, text] : d.files) {
      std::vector<uint8_t> golden;
      try {
        golden = read_file_bytes(vdir + "/" + file);
      } catch (const std::exception& e) {
        fail(e.what());
        same = false;
        continue;
      }
      if (golden.size() != text.size() || std::memcmp(golden.data(), text.data(), text.size()) != 0) {
        fail(file + " differs from the golden decoder's dump");
        same = false;
      }
    }
    if (same && log) log("ok        " + name);
  }
  if (manifest.contains("error_vectors"))
    for (const json& v : manifest.at("error_vectors")) {
      report_progress(progress, r.vectors, total, "error vectors");
      const std::string name = v.at("name").get<std::string>();
      ++r.vectors;
      std::vector<uint8_t> stream, out;
      try {
        stream = read_file_bytes(dir + "/" + v.at("folder").get<std::string>() + "/stream.famc");
      } catch (const std::exception& e) {
        ++r.failures;
        r.messages.push_back(name + ": " + e.what());
        continue;
      }
      const Status st = decode_output(stream, out);
      if (status_code_name(st.code) != v.at("expected_error").get<std::string>() || v.at("check").get<std::string>() != st.message) {
        ++r.failures;
        r.messages.push_back(name + ": expected " + v.at("expected_error").get<std::string>() + " (" +
                             v.at("check").get<std::string>() + "), got " + status_code_name(st.code) + " (" + st.message + ")");
        if (log) log("FAIL      " + r.messages.back());
        continue;
      }
      // the check and the position it fired at, as error.txt records them
      const std::string folder = dir + "/" + v.at("folder").get<std::string>();
      std::string recorded;
      try {
        const std::vector<uint8_t> t = read_file_bytes(folder + "/error.txt");
        recorded.assign(t.begin(), t.end());
      } catch (const std::exception& e) {
        recorded.clear();
      }
      const std::string site = error_site_line(find_error_site(stream));
      if (recorded.find("\n" + site + "\n") == std::string::npos) {
        ++r.failures;
        r.messages.push_back(name + ": error.txt does not record \"" + site + "\"");
        if (log) log("FAIL      " + r.messages.back());
        continue;
      }
      if (dumps) decode_with_dumps(stream);  // the observer on invalid streams (coverage of its error paths)
      if (log) log("ok        " + name + " (" + status_code_name(st.code) + ")");
    }
  report_progress(progress, total, total, "done");
  return r;
}

std::string boundary_coverage_table(const json& manifest, std::vector<std::string>* missing) {
  std::map<std::string, std::map<std::string, std::vector<std::string>>> by;  // target -> side -> vectors
  for (const char* list : {"vectors", "error_vectors"})
    for (const json& v : manifest.value(list, json::array()))
      for (const json& t : v.value("targets", json::array())) {
        const std::string s = t.get<std::string>();
        by[s.substr(0, s.find(':'))][s.substr(s.find(':') + 1)].push_back(
            (std::string(list) == "error_vectors" ? "errors/" : "") + v.at("name").get<std::string>());
      }
  std::string out =
      "| target | check | kind | at (or the tie) | past | vectors |\n|---|---|---|---|---|---|\n";
  for (const Target& t : targets()) {
    std::string cell;
    for (const std::string& side : target_sides(t)) {
      const std::vector<std::string>& names = by[t.name][side];
      if (names.empty() && missing) missing->push_back(std::string(t.name) + ":" + side);
      cell += (cell.empty() ? "" : "; ") + side + ": ";
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "`" : ", `") + n + "`";
      cell += names.empty() ? "**none**" : list;
    }
    out += std::string("| ") + t.name + " | " + (std::string(t.check) == "none" ? "-" : "`" + std::string(t.check) + "`") +
           " | " + t.kind + " | " + t.at + " | " + t.past + " | " + cell + " |\n";
  }
  return out;
}

std::pair<int, int> context_coverage_count(const ContextCoverage& c) {
  int both = 0, reachable = 0;
  for (int g = 0; g < kNumGlobalContexts; ++g) {
    if (!context_reachable(g)) continue;
    ++reachable;
    if (c.zeros[static_cast<size_t>(g)] && c.ones[static_cast<size_t>(g)]) ++both;
  }
  return {both, reachable};
}

std::string context_coverage_report(const ContextCoverage& c, bool only_missing) {
  std::string s;
  char buf[160];
  for (int g = 0; g < kNumGlobalContexts; ++g) {
    const uint64_t z = c.zeros[static_cast<size_t>(g)], o = c.ones[static_cast<size_t>(g)];
    const bool reachable = context_reachable(g);
    const bool ok = !reachable || (z && o);
    if (only_missing && ok) continue;
    std::snprintf(buf, sizeof buf, "%3d %-44s %10llu %10llu %s\n", g, context_name(g).c_str(),
                  static_cast<unsigned long long>(z), static_cast<unsigned long long>(o),
                  !reachable ? "unreachable (k = 63 has no flags)" : ok ? "both" : "MISSING");
    s += buf;
  }
  const auto [both, reachable] = context_coverage_count(c);
  std::snprintf(buf, sizeof buf, "contexts coded with both bin values: %d of %d reachable (%d in all)\n", both,
                reachable, kNumGlobalContexts);
  s += buf;
  return s;
}

}  // namespace famc::vectors
