#include "vectors/verify.h"

#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "vectors/dumps.h"
#include "vectors/suite.h"

namespace famc::vectors {
namespace fs = std::filesystem;

bool VerifyResult::match() const {
  if (!problems.empty() || files.empty()) return false;
  for (const FileVerdict& f : files)
    if (!f.match) return false;
  return true;
}

const FileVerdict* VerifyResult::first_divergence() const {
  for (const FileVerdict& f : files)
    if (!f.match) return &f;
  return nullptr;
}

namespace {

// What each record of each golden dump is, from a decode of the golden stream.
struct Row {
  uint32_t segment;
  int32_t array;
  uint32_t row, length, outputs;
};
struct Vertex {
  uint32_t segment, vertex, frame;
};

class MapObserver final : public DecoderObserver {
 public:
  std::vector<std::string> elements, bins;
  std::vector<Row> rows, coeff_rows;
  std::vector<Vertex> vertices;
  uint32_t clusters = 1;

  void on_syntax(const SyntaxEvent& e) override {
    if (e.id == SyntaxId::num_clusters_minus1) clusters = static_cast<uint32_t>(e.value) + 1;
    std::string label = section_label(e.section, e.segment) + " " + element_label(e) + " (element #" +
                        std::to_string(elements.size()) + ", at bit " + std::to_string(e.bit_position) + ")";
    for (size_t i : pending_) bins[i] += " of " + label;
    pending_.clear();
    elements.push_back(std::move(label));
  }
  void on_bin(const BinEvent& b) override {
    std::string s = "bin #" + std::to_string(bins.size()) + " (" +
                    (b.kind == BinKind::regular ? "regular, ctx " + std::to_string(b.ctx) + " " + context_name(b.ctx)
                     : b.kind == BinKind::bypass ? std::string("bypass")
                                                 : std::string("terminating")) +
                    ", ending at bit " + std::to_string(b.bit_position) + ")";
    pending_.push_back(bins.size());
    bins.push_back(std::move(s));
  }
  void on_row(const RowEvent& r) override {
    rows.push_back({r.segment, r.array, r.row, r.length, r.outputs});
    if (r.coeffs) coeff_rows.push_back(rows.back());
  }
  void on_vertex(const VertexEvent& v) override { vertices.push_back({v.segment, v.vertex, v.frame}); }

 private:
  std::vector<size_t> pending_;
};

class NullSink final : public DecoderSink {
 public:
  void on_header(const StreamHeader& h) override { header = h; }
  StreamHeader header;
};

std::string row_label(const Row& r, uint32_t clusters) {
  std::ostringstream o;
  o << "segment " << r.segment << ", array " << array_label(r.array) << " row " << r.row;
  if (r.array == kArrayMotion) {
    const uint32_t param = r.row / clusters;
    o << " (cluster " << r.row % clusters << ", param " << param;
    if (param < 9) o << " = D[" << param / 3 << "][" << param % 3 << "]";
    else o << " = b[" << param - 9 << "]";
    o << ")";
  } else {
    o << " (coded vertex " << r.row << ", " << "xyz"[r.array - 1] << ")";
  }
  return o.str();
}

// Records of a dump: text lines without comments ('#'), or hex words without comments ('//').
std::vector<std::string> records(const std::string& text, bool hex) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (hex) {
      const size_t c = line.find("//");
      if (c != std::string::npos) line.resize(c);
      while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.pop_back();
      size_t b = 0;
      while (b < line.size() && (line[b] == ' ' || line[b] == '\t')) ++b;
      line = line.substr(b);
      for (char& ch : line) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      if (line.empty()) continue;
      // compare values, not spellings: leading zeros do not matter
      const size_t nz = line.find_first_not_of('0');
      line = nz == std::string::npos ? "0" : line.substr(nz);
    } else if (line.empty() || line[0] == '#') {
      continue;
    }
    out.push_back(line);
  }
  return out;
}

std::vector<std::string> tokens(const std::string& s) {
  std::vector<std::string> t;
  std::istringstream in(s);
  std::string w;
  while (in >> w) t.push_back(w);
  return t;
}

struct Context {
  MapObserver map;
  StreamHeader header;
};

// Index of the row record holding hex word `word` (rows of `per_row(row)` words each) and the index within.
template <class PerRow>
bool locate(const std::vector<Row>& rows, size_t word, PerRow per_row, size_t& row, size_t& within) {
  size_t at = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    const size_t n = per_row(rows[i]);
    if (word < at + n) {
      row = i, within = word - at;
      return true;
    }
    at += n;
  }
  return false;
}

std::string describe_word(Stage st, size_t word, const Context& c) {
  const MapObserver& m = c.map;
  std::ostringstream o;
  size_t row = 0, within = 0;
  switch (st) {
    case Stage::syntax:
      if (word < m.elements.size()) return "syntax element " + m.elements[word];
      break;
    case Stage::bins:
      if (word < m.bins.size()) return m.bins[word];
      break;
    case Stage::levels:
      if (locate(m.rows, word, [](const Row& r) { return size_t{r.length}; }, row, within)) {
        o << "quantised level (after inverse delta prediction), " << row_label(m.rows[row], m.clusters)
          << ", coefficient k = " << within;
        return o.str();
      }
      break;
    case Stage::coeffs:
      if (locate(m.coeff_rows, word, [](const Row& r) { return size_t{r.length}; }, row, within)) {
        o << "dequantised coefficient, " << row_label(m.coeff_rows[row], m.clusters) << ", coefficient k = " << within;
        return o.str();
      }
      break;
    case Stage::idct:
      if (locate(m.coeff_rows, word, [](const Row& r) { return size_t{r.outputs}; }, row, within)) {
        const Row& r = m.coeff_rows[row];
        o << "inverse DCT output, " << row_label(r, m.clusters) << ", t = " << within << " (frame "
          << 1 + r.segment * c.header.segment_frames + within << ")";
        return o.str();
      }
      break;
    case Stage::pred:
    case Stage::recon:
      if (word / 3 < m.vertices.size()) {
        const Vertex& v = m.vertices[word / 3];
        o << (st == Stage::pred ? "prediction (Q24)" : "reconstructed position") << ", segment " << v.segment
          << ", coded vertex " << v.vertex << ", frame " << v.frame << ", coordinate " << "xyz"[word % 3];
        return o.str();
      }
      break;
  }
  o << "record " << word << " (beyond the golden records)";
  return o.str();
}

// Text record `rec` of a row dump: "s0 M 5 p=1 f=3 : v0 v1 ..." -> the value index of the first
// difference (or -1 if the part before ':' differs).
int first_value_difference(const std::string& a, const std::string& b) {
  const std::vector<std::string> ta = tokens(a), tb = tokens(b);
  size_t colon = 0;
  while (colon < ta.size() && ta[colon] != ":") ++colon;
  for (size_t i = 0; i <= colon && i < ta.size(); ++i)
    if (i >= tb.size() || ta[i] != tb[i]) return -1;
  for (size_t i = colon + 1; i < std::max(ta.size(), tb.size()); ++i)
    if (i >= ta.size() || i >= tb.size() || ta[i] != tb[i]) return static_cast<int>(i - colon - 1);
  return -2;  // equal tokens (whitespace differs)
}

std::string compare_dump(Stage st, bool hex, const std::string& golden, const std::string& cand, const Context& c) {
  const std::vector<std::string> g = records(golden, hex), k = records(cand, hex);
  const size_t n = std::min(g.size(), k.size());
  for (size_t i = 0; i < n; ++i) {
    if (g[i] == k[i]) continue;
    std::ostringstream o;
    if (hex) {
      o << describe_word(st, i, c) << ": golden word " << g[i] << ", candidate " << k[i] << " (hex line " << i << ")";
      return o.str();
    }
    // text: name the value within the record
    size_t word = i;
    if (st == Stage::syntax || st == Stage::bins) {
      o << describe_word(st, i, c) << ": golden \"" << g[i] << "\", candidate \"" << k[i] << "\"";
      return o.str();
    }
    const int v = first_value_difference(g[i], k[i]);
    if (v == -2) continue;
    if (st == Stage::pred || st == Stage::recon) {
      word = 3 * i + static_cast<size_t>(v < 0 ? 0 : v);
    } else {
      const auto& rows = st == Stage::levels ? c.map.rows : c.map.coeff_rows;
      word = 0;
      for (size_t r = 0; r < i && r < rows.size(); ++r) word += st == Stage::idct ? rows[r].outputs : rows[r].length;
      word += static_cast<size_t>(v < 0 ? 0 : v);
    }
    if (v < 0)
      o << "record " << i << " is labelled differently: golden \"" << g[i] << "\", candidate \"" << k[i] << "\"";
    else {
      const std::vector<std::string> tg = tokens(g[i]), tk = tokens(k[i]);
      size_t colon = 0;
      while (colon < tg.size() && tg[colon] != ":") ++colon;
      const size_t at = colon + 1 + static_cast<size_t>(v);
      o << describe_word(st, word, c) << ": golden " << (at < tg.size() ? tg[at] : "(none)") << ", candidate "
        << (at < tk.size() ? tk[at] : "(none)");
    }
    return o.str();
  }
  if (g.size() != k.size()) {
    std::ostringstream o;
    o << (k.size() < g.size() ? "candidate ends early: " : "candidate has extra records: ") << k.size()
      << " records, golden " << g.size();
    if (k.size() < g.size()) o << "; the first missing one is " << describe_word(st, k.size(), c);
    return o.str();
  }
  return {};
}

std::string compare_output(const std::vector<uint8_t>& g, const std::vector<uint8_t>& k, const Context& c) {
  const uint64_t V = c.header.num_vertices;
  const size_t n = std::min(g.size(), k.size());
  for (size_t i = 0; i < n; ++i) {
    if (g[i] == k[i]) continue;
    const size_t word = i / 2;
    const size_t at = word * 2;
    auto u16 = [](const std::vector<uint8_t>& b, size_t p) {
      return p + 1 < b.size() ? static_cast<unsigned>(b[p] | b[p + 1] << 8) : 0u;
    };
    std::ostringstream o;
    o << "decoded output, frame " << word / (3 * V) << ", coded vertex " << (word / 3) % V << ", coordinate "
      << "xyz"[word % 3] << " (byte " << at << "): golden " << u16(g, at) << ", candidate " << u16(k, at);
    return o.str();
  }
  if (g.size() != k.size()) {
    std::ostringstream o;
    o << "decoded output has " << k.size() << " bytes, golden " << g.size() << " (" << g.size() / (6 * V)
      << " frames of " << V << " vertices)";
    return o.str();
  }
  return {};
}

// Golden file names in pipeline order.
std::vector<std::string> golden_files() {
  std::vector<std::string> f;
  for (Stage st : kStages) {
    f.push_back(std::string(stage_name(st)) + ".txt");
    f.push_back(std::string(stage_name(st)) + ".hex");
  }
  f.push_back("output.bin");
  return f;
}

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

FileVerdict compare_file(const std::string& file, const std::string& golden_path, const std::string& cand_path,
                         const Context& c) {
  FileVerdict v;
  v.file = file;
  const std::vector<uint8_t> g = read_file_bytes(golden_path), k = read_file_bytes(cand_path);
  if (g == k) {
    v.match = true;
    return v;
  }
  if (file == "output.bin") {
    v.divergence = compare_output(g, k, c);
  } else {
    for (Stage st : kStages) {
      const std::string base = stage_name(st);
      if (file == base + ".txt" || file == base + ".hex") {
        v.divergence = compare_dump(st, ends_with(file, ".hex"), std::string(g.begin(), g.end()),
                                    std::string(k.begin(), k.end()), c);
      }
    }
  }
  // Records equal but bytes not (line endings, comments, case): conformant content.
  v.match = v.divergence.empty();
  return v;
}

}  // namespace

VerifyResult verify_vector(const std::string& golden_dir, const std::string& candidate, const std::string& stage_file) {
  VerifyResult r;
  r.vector = golden_dir;
  Context c;
  std::vector<uint8_t> stream;
  try {
    stream = read_file_bytes(golden_dir + "/stream.famc");
  } catch (const std::exception& e) {
    r.problems.push_back(e.what());
    return r;
  }
  {
    NullSink sink;
    MemoryByteSource src(stream.data(), stream.size());
    const Status st = decode_stream(src, sink, &c.map);
    c.header = sink.header;
    if (!st.ok()) {
      r.problems.push_back(std::string("the golden stream does not decode: ") + st.message);
      return r;
    }
  }
  std::vector<std::pair<std::string, std::string>> pairs;  // golden file, candidate path
  if (fs::is_directory(candidate)) {
    for (const std::string& f : golden_files())
      if (fs::exists(candidate + "/" + f)) pairs.emplace_back(f, candidate + "/" + f);
    if (pairs.empty()) r.problems.push_back("the candidate folder " + candidate + " holds none of the dump files");
  } else if (fs::exists(candidate)) {
    std::string which = stage_file;
    if (which.empty())
      for (const std::string& f : golden_files())
        if (ends_with(fs::path(candidate).filename().string(), f)) which = f;
    if (which.empty())
      r.problems.push_back("cannot tell which dump " + candidate + " is: name it *output.bin, *<stage>.txt or *<stage>.hex, or give --stage");
    else
      pairs.emplace_back(which, candidate);
  } else {
    r.problems.push_back("no such candidate: " + candidate);
  }
  for (const auto& [file, path] : pairs) {
    try {
      r.files.push_back(compare_file(file, golden_dir + "/" + file, path, c));
    } catch (const std::exception& e) {
      r.problems.push_back(e.what());
    }
  }
  return r;
}

std::vector<VerifyResult> verify_suite(const std::string& golden_dir, const std::string& candidate_dir) {
  std::vector<VerifyResult> out;
  const std::vector<uint8_t> m = read_file_bytes(golden_dir + "/manifest.json");
  const nlohmann::json manifest = nlohmann::json::parse(m.begin(), m.end());
  for (const auto& v : manifest.at("vectors")) {
    const std::string name = v.at("name").get<std::string>();
    if (!fs::is_directory(candidate_dir + "/" + name)) {
      VerifyResult r;
      r.vector = golden_dir + "/" + name;
      r.problems.push_back("no candidate folder " + candidate_dir + "/" + name);
      out.push_back(r);
      continue;
    }
    out.push_back(verify_vector(golden_dir + "/" + name, candidate_dir + "/" + name));
  }
  return out;
}

std::string format_verify_result(const VerifyResult& r) {
  std::ostringstream o;
  o << "vector    " << r.vector << "\n";
  for (const std::string& p : r.problems) o << "problem   " << p << "\n";
  for (const FileVerdict& f : r.files) o << (f.match ? "match     " : "DIFFERS   ") << f.file << (f.match ? "" : ": " + f.divergence) << "\n";
  if (const FileVerdict* d = r.first_divergence())
    o << "first divergence (pipeline order): " << d->file << ": " << d->divergence << "\n";
  o << (r.match() ? "result    exact match\n" : "result    MISMATCH\n");
  return o.str();
}

}  // namespace famc::vectors
