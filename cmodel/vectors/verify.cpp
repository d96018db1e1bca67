#include "vectors/verify.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "io/mesh_io.h"
#include "vectors/dump_compression.h"
#include "vectors/dumps.h"
#include "vectors/error_site.h"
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

uint32_t SuiteVerifyResult::passed() const {
  return static_cast<uint32_t>(std::count_if(supplied.begin(), supplied.end(), [](const VerifyResult& r) { return r.match(); }));
}

uint32_t SuiteVerifyResult::failed() const { return static_cast<uint32_t>(supplied.size()) - passed(); }

namespace {

constexpr const char* kErrorFile = "error.txt";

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

class HeaderSink final : public DecoderSink {
 public:
  void on_header(const StreamHeader& h) override { header = h; }
  StreamHeader header;
};

// The golden side: the stream, what each of its records is, and its files, read from the vector's
// folder or produced from the stream when the folder lacks them (or when the golden is a stream).
class Golden {
 public:
  explicit Golden(const std::string& golden) : path_(golden) {
    std::error_code ec;
    if (fs::is_directory(golden, ec)) {
      dir_ = golden;
      name = fs::path(golden).filename().string();
      if (name.empty()) name = fs::path(golden).parent_path().filename().string();
      if (!fs::exists(dir_ + "/stream.famc"))
        throw VerifyUsageError("the golden folder " + golden + " holds no stream.famc (give a vector folder of the "
                               "suite, a folder written by famc dump, or a stream)");
      stream = read_file_bytes(dir_ + "/stream.famc");
    } else if (fs::exists(golden, ec)) {
      name = fs::path(golden).stem().string();
      stream = read_file_bytes(golden);
    } else {
      throw VerifyUsageError("no such golden vector or stream: " + golden);
    }
    HeaderSink sink;
    MemoryByteSource src(stream.data(), stream.size());
    const Status st = decode_stream(src, sink, &map);
    header = sink.header;
    if (!dir_.empty() && fs::exists(dir_ + "/" + kErrorFile)) {
      const std::vector<uint8_t> e = read_file_bytes(dir_ + "/" + kErrorFile);
      const std::string text(e.begin(), e.end());
      expected_error = text.substr(0, text.find('\n'));
      check = text.find('\n') == std::string::npos ? "" : text.substr(text.find('\n') + 1);
      check = check.substr(0, check.find('\n'));
      while (!check.empty() && check.back() == '\r') check.pop_back();
      if (!parse_check_line(text, site)) parse_check_line(error_site_line(find_error_site(stream)), site);
    } else if (!st.ok()) {
      expected_error = status_code_name(st.code);
      check = st.message;
      parse_check_line(error_site_line(find_error_site(stream)), site);
    }
  }

  // The contents of golden file `file` (a dump or output.bin).
  const std::string& file(const std::string& file) {
    auto it = files_.find(file);
    if (it != files_.end()) return it->second;
    if (!dir_.empty() && fs::exists(dir_ + "/" + file)) {
      const std::vector<uint8_t> b = read_file_bytes(dir_ + "/" + file);
      return files_[file] = std::string(b.begin(), b.end());
    }
    const std::string packed = dir_ + "/" + file + kCompressedSuffix;  // famc dump's compact form
    if (!dir_.empty() && fs::exists(packed)) {
      const std::vector<uint8_t> b = read_file_bytes(packed);
      return files_[file] = decompress_dump(std::string(b.begin(), b.end()), packed);
    }
    if (!produced_) {  // the folder lacks it: the golden decoder's dumps of the stream
      produced_ = std::make_unique<DecodeDump>(decode_with_dumps(stream));
      files_["output.bin"].assign(produced_->output.begin(), produced_->output.end());
      for (const auto& [f, text] : produced_->files) files_.emplace(f, text);
    }
    return files_[file];
  }

  std::string name, expected_error, check;
  ReportedCheck site;  // error vectors: the check that fires first and where
  std::vector<uint8_t> stream;
  MapObserver map;
  StreamHeader header;

 private:
  std::string path_, dir_;
  std::map<std::string, std::string> files_;
  std::unique_ptr<DecodeDump> produced_;
};

// The golden file names, in pipeline order (error.txt last).
const std::vector<std::string>& golden_files() {
  static const std::vector<std::string> files = [] {
    std::vector<std::string> f;
    for (Stage st : kStages) {
      f.push_back(std::string(stage_name(st)) + ".txt");
      f.push_back(std::string(stage_name(st)) + ".hex");
    }
    f.push_back("output.bin");
    f.push_back(kErrorFile);
    return f;
  }();
  return files;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The golden file a candidate file name stands for: the one its name ends with (case-insensitive),
// the compact form's suffix aside.
std::string golden_name_of(const std::string& candidate_file) {
  const std::string name = without_compressed_suffix(fs::path(candidate_file).filename().string());
  for (const std::string& g : golden_files())
    if (ends_with_ignoring_case(name, g)) return g;
  return {};
}

// --- reading the dumps ---------------------------------------------------------------------------

struct Record {
  std::string text;   // hex: the word as written; text: the record
  std::string value;  // hex: the value (lower case, no '_', no leading zeros); text: = text
  size_t line = 0;    // 1-based line in its file; 0 for a word an @address skipped
};

// The records of a text dump: its lines without '#' comments and blank lines.
std::vector<Record> text_records(const std::string& text) {
  std::vector<Record> out;
  std::istringstream in(text);
  std::string line;
  for (size_t n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    out.push_back({line, line, n});
  }
  return out;
}

// The words of a $readmemh file: several per line allowed, '//' comments, '_' in numbers, and
// "@address" lines ($writememh writes them) placing the next word at that word index. A word an
// address skips stays empty (line 0). `problem` says what could not be read (an address going back).
std::vector<Record> hex_words(const std::string& text, std::string& problem) {
  std::vector<Record> out;
  std::istringstream in(text);
  std::string line;
  for (size_t n = 1; std::getline(in, line); ++n) {
    const size_t c = line.find("//");
    if (c != std::string::npos) line.resize(c);
    std::istringstream words(line);
    std::string w;
    while (words >> w) {
      if (w[0] == '@') {
        const size_t address = std::strtoull(w.c_str() + 1, nullptr, 16);
        if (address < out.size() && problem.empty())
          problem = "line " + std::to_string(n) + ": address " + w + " goes back to a word already read";
        if (address > out.size()) out.resize(address);
        continue;
      }
      std::string v = lower(w);
      v.erase(std::remove(v.begin(), v.end(), '_'), v.end());
      const size_t nz = v.find_first_not_of('0');
      v = nz == std::string::npos ? "0" : v.substr(nz);
      out.push_back({w, v, n});
    }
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

// --- naming a record -----------------------------------------------------------------------------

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

// Index of the row record holding word `word` (rows of `per_row(row)` words each) and the index within.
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

// What word `word` of a stage's hex dump (record, for syntax and bins) is.
std::string describe_word(Stage st, size_t word, const Golden& g) {
  const MapObserver& m = g.map;
  std::ostringstream o;
  size_t row = 0, within = 0;
  switch (st) {
    case Stage::syntax:
      if (word < m.elements.size()) return "syntax element " + m.elements[word];
      break;
    case Stage::bins:
      if (word < m.bins.size()) return m.bins[word];
      break;
    case Stage::imesh:
      if (word / 3 < g.header.num_vertices) {
        o << "I mesh position (frame 0), coded vertex " << word / 3 << ", coordinate " << "xyz"[word % 3];
        return o.str();
      }
      break;
    case Stage::triangles:
      if (word / 3 < g.header.num_triangles) {
        o << "triangle " << word / 3 << ", corner " << word % 3 << " (coded vertex index)";
        return o.str();
      }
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
          << 1 + r.segment * g.header.segment_frames + within << ")";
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

// "word 361 (line 363 of the golden file, line 365 of the candidate)".
std::string position(const char* what, size_t index, const Record* golden, const Record* candidate) {
  std::ostringstream o;
  o << what << " " << index << " (";
  if (golden && golden->line) o << "line " << golden->line << " of the golden file";
  if (golden && golden->line && candidate && candidate->line) o << ", ";
  if (candidate && candidate->line) o << "line " << candidate->line << " of the candidate";
  if (!(candidate && candidate->line)) o << (golden && golden->line ? ", " : "") << "not in the candidate";
  o << ")";
  return o.str();
}

// The fields of two words of a multi-field stage that differ: "bin: golden 1, candidate 0; ...".
std::string differing_fields(Stage st, const std::string& golden, const std::string& candidate) {
  auto parse = [](const std::string& v, unsigned __int128& out) {
    if (v.size() > 32) return false;
    out = 0;
    for (char c : v) {
      if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
      out = out << 4 | static_cast<unsigned>(std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : c - 'a' + 10);
    }
    return true;
  };
  unsigned __int128 g = 0, k = 0;
  if (!parse(golden, g)) return {};
  if (!parse(candidate, k)) return "the candidate word is not a hex number";
  std::string out;
  for (const DumpField& f : stage_fields(st)) {
    const int width = f.msb - f.lsb + 1;
    const unsigned __int128 mask = (static_cast<unsigned __int128>(1) << width) - 1;
    auto field = [&](unsigned __int128 w) {
      const uint64_t u = static_cast<uint64_t>((w >> f.lsb) & mask);
      if (f.is_signed && width < 64 && (u >> (width - 1) & 1)) return std::to_string(static_cast<int64_t>(u - (uint64_t{1} << width)));
      return std::to_string(u);
    };
    const std::string fg = field(g), fk = field(k);
    if (fg != fk) out += (out.empty() ? "" : "; ") + std::string(f.name) + "[" + std::to_string(f.msb) + ":" +
                         std::to_string(f.lsb) + "] golden " + fg + ", candidate " + fk;
  }
  if ((k >> stage_hex_bits(st)) != 0) out += (out.empty() ? "" : "; ") + std::string("bits above the word's width");
  return out;
}

std::string compare_hex(Stage st, const std::string& golden, const std::string& cand, const Golden& gv) {
  std::string problem, ignored;
  const std::vector<Record> g = hex_words(golden, ignored), k = hex_words(cand, problem);
  if (!problem.empty()) return "cannot read the candidate: " + problem;
  const size_t n = std::min(g.size(), k.size());
  for (size_t i = 0; i < n; ++i) {
    if (g[i].value == k[i].value) continue;
    std::ostringstream o;
    o << describe_word(st, i, gv) << ": " << position("word", i, &g[i], &k[i]) << ": golden word " << g[i].text
      << ", candidate " << (k[i].line ? k[i].text : "(none: skipped by an @address)");
    if (k[i].line && stage_fields(st).size() > 1) o << "; fields differ: " << differing_fields(st, g[i].value, k[i].value);
    return o.str();
  }
  if (g.size() != k.size()) {
    std::ostringstream o;
    o << (k.size() < g.size() ? "candidate ends early: " : "candidate has extra words: ") << k.size()
      << " words, golden " << g.size();
    if (k.size() < g.size()) o << "; the first missing one is word " << k.size() << ", " << describe_word(st, k.size(), gv);
    return o.str();
  }
  return {};
}

// Text record of a row or vertex dump: "s0 M 5 p=1 f=3 : v0 v1 ..." -> the value index of the first
// difference (-1 if the part before ':' differs, -2 if only the white space does).
int first_value_difference(const std::string& a, const std::string& b) {
  const std::vector<std::string> ta = tokens(a), tb = tokens(b);
  size_t colon = 0;
  while (colon < ta.size() && ta[colon] != ":") ++colon;
  for (size_t i = 0; i <= colon && i < ta.size(); ++i)
    if (i >= tb.size() || ta[i] != tb[i]) return -1;
  for (size_t i = colon + 1; i < std::max(ta.size(), tb.size()); ++i)
    if (i >= ta.size() || i >= tb.size() || ta[i] != tb[i]) return static_cast<int>(i - colon - 1);
  return -2;
}

// The column of a syntax or bins record that differs first, named by the golden file's header line.
std::string differing_column(const std::string& header, const std::string& golden, const std::string& candidate) {
  const std::vector<std::string> names = tokens(header.substr(header.find(": ") == std::string::npos ? 0 : header.find(": ") + 2));
  const std::vector<std::string> tg = tokens(golden), tk = tokens(candidate);
  for (size_t i = 0; i < std::max(tg.size(), tk.size()); ++i)
    if (i >= tg.size() || i >= tk.size() || tg[i] != tk[i])
      return i < names.size() ? names[i] : "column " + std::to_string(i + 1);
  return {};
}

std::string compare_text(Stage st, const std::string& golden, const std::string& cand, const Golden& gv) {
  const std::vector<Record> g = text_records(golden), k = text_records(cand);
  const size_t n = std::min(g.size(), k.size());
  for (size_t i = 0; i < n; ++i) {
    if (g[i].text == k[i].text) continue;
    std::ostringstream o;
    if (st == Stage::syntax || st == Stage::bins) {
      if (tokens(g[i].text) == tokens(k[i].text)) continue;
      o << describe_word(st, i, gv) << ": " << position("record", i, &g[i], &k[i]) << ": "
        << differing_column(golden.substr(0, golden.find('\n')), g[i].text, k[i].text) << " differs: golden \""
        << g[i].text << "\", candidate \"" << k[i].text << "\"";
      return o.str();
    }
    const int v = first_value_difference(g[i].text, k[i].text);
    if (v == -2) continue;
    if (v < 0) {
      o << position("record", i, &g[i], &k[i]) << " is labelled differently: golden \"" << g[i].text
        << "\", candidate \"" << k[i].text << "\"";
      return o.str();
    }
    // The word index of the differing value, to name it as the hex comparison does.
    size_t word = static_cast<size_t>(v);
    if (st == Stage::levels || st == Stage::coeffs || st == Stage::idct) {
      const auto& rows = st == Stage::levels ? gv.map.rows : gv.map.coeff_rows;
      for (size_t r = 0; r < i && r < rows.size(); ++r) word += st == Stage::idct ? rows[r].outputs : rows[r].length;
    } else {
      word += 3 * i;
    }
    const std::vector<std::string> tg = tokens(g[i].text), tk = tokens(k[i].text);
    size_t colon = 0;
    while (colon < tg.size() && tg[colon] != ":") ++colon;
    const size_t at = colon + 1 + static_cast<size_t>(v);
    o << describe_word(st, word, gv) << ": " << position("record", i, &g[i], &k[i]) << ": golden "
      << (at < tg.size() ? tg[at] : "(none)") << ", candidate " << (at < tk.size() ? tk[at] : "(none)");
    return o.str();
  }
  if (g.size() != k.size()) {
    std::ostringstream o;
    o << (k.size() < g.size() ? "candidate ends early: " : "candidate has extra records: ") << k.size()
      << " records, golden " << g.size();
    if (k.size() < g.size()) o << "; the first missing one is " << describe_word(st, k.size(), gv);
    return o.str();
  }
  return {};
}

std::string compare_output(const std::string& g, const std::string& k, const Golden& gv) {
  const uint64_t V = gv.header.num_vertices;
  const size_t n = std::min(g.size(), k.size());
  auto u16 = [](const std::string& b, size_t p) {
    return p + 1 < b.size() ? static_cast<unsigned>(static_cast<uint8_t>(b[p]) | static_cast<uint8_t>(b[p + 1]) << 8) : 0u;
  };
  for (size_t i = 0; i < n; ++i) {
    if (g[i] == k[i]) continue;
    const size_t word = i / 2, at = word * 2;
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

std::string first_line(const std::string& text) {
  std::string l = text.substr(0, text.find('\n'));
  while (!l.empty() && std::isspace(static_cast<unsigned char>(l.back()))) l.pop_back();
  size_t b = 0;
  while (b < l.size() && std::isspace(static_cast<unsigned char>(l[b]))) ++b;
  return l.substr(b);
}

std::string describe(const ReportedCheck& c) {
  std::string s = c.id;
  if (!c.section.empty()) s += " at " + c.section;
  if (c.byte >= 0) s += " byte " + std::to_string(c.byte);
  if (c.bin >= 0) s += " bin " + std::to_string(c.bin);
  return s;
}

// The candidate's check line against the golden one (docs/conformance.md, "What conformant means"): the
// check id and the section always, the byte unless the code is `truncated`, the bin when the candidate
// reports one; the check id only when it says "position unknown". A different check at a later
// position is a later check than the first failing one.
std::string compare_check(const std::string& candidate, const Golden& g) {
  const ReportedCheck& want = g.site;
  ReportedCheck got;
  if (!parse_check_line(candidate, got))
    return "the candidate's error.txt has no line \"check ID at SECTION byte B [bin N]\"; the golden decoder's is "
           "\"check " + describe(want) + "\"";
  if (got.position_unknown)  // a decoder that cannot say where: held to the check's identity only
    return got.id == want.id ? ""
                             : "the candidate fires check " + got.id + " (position unknown), not the first failing check, " +
                                   describe(want) + " (" + g.check + ")";
  const bool truncated = g.expected_error == status_code_name(StatusCode::truncated);
  const bool same_place = got.section == want.section && (truncated || got.byte == want.byte) &&
                          (truncated || got.bin < 0 || got.bin == want.bin);
  if (got.id == want.id && same_place) return "";
  if (got.section.empty() || (!truncated && got.byte < 0))
    return "the candidate reports check \"" + describe(got) + "\" without its section and byte; the golden decoder's is \"" +
           describe(want) + "\"";
  const bool later = got.section == want.section ? got.byte > want.byte || (got.byte == want.byte && got.bin > want.bin)
                                                 : got.byte > want.byte;
  std::string what = got.id != want.id ? "the candidate fires check " + describe(got) : "the candidate fires the check at " + describe(got);
  what += later ? ", later than the first failing check in stream order, " : ", not the first failing check, ";
  return what + describe(want) + " (" + g.check + ")";
}

FileVerdict compare_file(const std::string& file, const std::string& cand_path, Golden& g) {
  FileVerdict v;
  v.file = file;
  v.candidate = cand_path;
  const std::vector<uint8_t> kb = read_file_bytes(cand_path);
  const std::string k = is_compressed_name(cand_path) ? decompress_dump(std::string(kb.begin(), kb.end()), cand_path)
                                                      : std::string(kb.begin(), kb.end());
  if (file == kErrorFile) {
    const std::string code = first_line(k);
    if (g.expected_error.empty())
      v.divergence = "the candidate rejected a valid stream (error.txt: " + code + ")";
    else if (code != g.expected_error)
      v.divergence = "the candidate reports \"" + code + "\"; the stream must be rejected with " + g.expected_error +
                     " (the golden decoder's check: " + g.check + ")";
    else
      v.divergence = compare_check(k, g);
    v.match = v.divergence.empty();
    return v;
  }
  const std::string& golden = g.file(file);
  if (golden == k) {
    v.match = true;
    return v;
  }
  if (file == "output.bin") {
    v.divergence = compare_output(golden, k, g);
  } else {
    for (Stage st : kStages) {
      const std::string base = stage_name(st);
      if (file == base + ".txt") v.divergence = compare_text(st, golden, k, g);
      if (file == base + ".hex") v.divergence = compare_hex(st, golden, k, g);
    }
  }
  // Records equal but bytes not (line endings, comments, case, leading zeros): conformant content.
  v.match = v.divergence.empty();
  return v;
}

// The candidate files to compare: golden file name -> candidate path.
std::vector<std::pair<std::string, std::string>> candidate_files(const std::string& candidate,
                                                                 const std::string& stage_file) {
  std::vector<std::pair<std::string, std::string>> pairs;
  std::error_code ec;
  if (fs::is_directory(candidate, ec)) {
    std::map<std::string, std::string> found;
    for (const auto& e : fs::directory_iterator(candidate, ec)) {
      if (!e.is_regular_file(ec)) continue;
      const std::string g = golden_name_of(e.path().string());
      if (g.empty()) continue;
      if (found.count(g))
        throw VerifyUsageError("two candidate files stand for " + g + " in " + candidate + ": " +
                               fs::path(found[g]).filename().string() + " and " + e.path().filename().string());
      found[g] = e.path().string();
    }
    for (const std::string& g : golden_files())
      if (found.count(g)) pairs.emplace_back(g, found[g]);
    if (pairs.empty())
      throw VerifyUsageError("the candidate folder " + candidate + " holds none of the dump files (names ending with "
                             "output.bin, error.txt, <stage>.txt or <stage>.hex, or those with .zst)");
  } else if (fs::exists(candidate, ec)) {
    const std::string which = stage_file.empty() ? golden_name_of(candidate) : lower(stage_file);
    if (std::find(golden_files().begin(), golden_files().end(), which) == golden_files().end())
      throw VerifyUsageError(stage_file.empty()
                                 ? "cannot tell which dump " + candidate +
                                       " is: name it *output.bin, *error.txt, *<stage>.txt or *<stage>.hex, or give --stage"
                                 : "--stage " + stage_file + " names no golden file (e.g. levels.hex, output.bin, error.txt)");
    pairs.emplace_back(which, candidate);
  } else {
    throw VerifyUsageError("no such candidate: " + candidate);
  }
  return pairs;
}

}  // namespace

VerifyResult verify_vector(const std::string& golden_path, const std::string& candidate, const std::string& stage_file) {
  const std::vector<std::pair<std::string, std::string>> pairs = candidate_files(candidate, stage_file);
  Golden g(golden_path);
  VerifyResult r;
  r.name = g.name;
  r.golden = golden_path;
  r.expected_error = g.expected_error;
  if (!g.expected_error.empty()) r.expected_check = "check " + describe(g.site);
  const bool error_vector = !g.expected_error.empty();
  bool reported_error = false;
  for (const auto& [file, path] : pairs) {
    reported_error |= file == kErrorFile;
    if (error_vector && file != kErrorFile) continue;  // an error vector has no output or dumps to compare
    r.files.push_back(compare_file(file, path, g));
  }
  if (error_vector && !reported_error) {
    std::string wrote;
    for (const auto& [file, path] : pairs) wrote += (wrote.empty() ? "" : ", ") + file;
    r.files.push_back({kErrorFile, "", false,
                       "the stream must be rejected with " + g.expected_error + " (" + g.check +
                           "), but the candidate wrote " + wrote + " and no error.txt"});
  }
  return r;
}

SuiteVerifyResult verify_suite(const std::string& golden_dir, const std::string& candidate_dir,
                               const std::function<void(double, const std::string&)>& progress) {
  std::error_code ec;
  if (!fs::is_directory(candidate_dir, ec))
    throw VerifyUsageError("with the suite folder as the golden side, the candidate must be a folder of vector "
                           "folders (<name>/ and errors/<name>/): " + candidate_dir);
  const std::vector<uint8_t> m = read_file_bytes(golden_dir + "/manifest.json");
  const nlohmann::json manifest = nlohmann::json::parse(m.begin(), m.end());
  std::vector<std::string> folders;  // relative to the suite folder
  for (const auto& v : manifest.at("vectors")) folders.push_back(v.at("name").get<std::string>());
  for (const auto& v : manifest.value("error_vectors", nlohmann::json::array()))
    folders.push_back(v.at("folder").get<std::string>());
  SuiteVerifyResult out;
  std::vector<std::string> supplied;
  for (const std::string& f : folders)
    (fs::is_directory(candidate_dir + "/" + f, ec) ? supplied : out.missing).push_back(f);
  if (supplied.empty())
    throw VerifyUsageError("the candidate folder " + candidate_dir + " holds no folder named after a vector of the "
                           "suite (<name>/ or errors/<name>/)");
  for (size_t i = 0; i < supplied.size(); ++i) {
    if (progress) progress(static_cast<double>(i) / static_cast<double>(supplied.size()), supplied[i]);
    try {
      out.supplied.push_back(verify_vector(golden_dir + "/" + supplied[i], candidate_dir + "/" + supplied[i]));
    } catch (const VerifyUsageError& e) {  // an empty or unreadable candidate folder: a failure of that vector
      VerifyResult r;
      r.name = fs::path(supplied[i]).filename().string();
      r.golden = golden_dir + "/" + supplied[i];
      r.problems.push_back(e.what());
      out.supplied.push_back(r);
    }
  }
  if (progress) progress(1.0, "done");
  return out;
}

std::string format_verify_result(const VerifyResult& r) {
  std::ostringstream o;
  o << "vector    " << r.golden
    << (r.expected_error.empty() ? "" : " (error vector: " + r.expected_error + ", " + r.expected_check + ")") << "\n";
  for (const std::string& p : r.problems) o << "problem   " << p << "\n";
  for (const FileVerdict& f : r.files)
    o << (f.match ? "match     " : "DIFFERS   ") << f.file << (f.match ? "" : ": " + f.divergence) << "\n";
  if (const FileVerdict* d = r.first_divergence())
    o << "first divergence (pipeline order): " << d->file << ": " << d->divergence << "\n";
  o << (r.match() ? "result    exact match\n" : "result    MISMATCH\n");
  return o.str();
}

}  // namespace famc::vectors
