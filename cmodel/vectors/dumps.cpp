#include "vectors/dumps.h"

#include <algorithm>
#include <cinttypes>
#include <cstdarg>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace famc::vectors {

void appendf(std::string& s, const char* fmt, ...) {
  va_list ap, again;
  va_start(ap, fmt);
  va_copy(again, ap);
  const int n = std::vsnprintf(nullptr, 0, fmt, ap);
  va_end(ap);
  if (n > 0) {
    const size_t at = s.size();
    s.resize(at + static_cast<size_t>(n) + 1);
    std::vsnprintf(&s[at], static_cast<size_t>(n) + 1, fmt, again);
    s.resize(at + static_cast<size_t>(n));
  }
  va_end(again);
}

namespace {

// One word of `bits` bits (two's complement), as bits/4 hex digits (rounded up), lower case.
void append_hex(std::string& s, uint64_t value, int bits) {
  const int digits = (bits + 3) / 4;
  const uint64_t mask = bits >= 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1;
  appendf(s, "%0*" PRIx64 "\n", digits, value & mask);
}

// A wider word (up to 128 bits) given as high and low 64-bit halves.
void append_hex128(std::string& s, uint64_t hi, uint64_t lo, int bits) {
  const int hi_digits = (bits - 64 + 3) / 4;
  appendf(s, "%0*" PRIx64 "%016" PRIx64 "\n", hi_digits, hi, lo);
}

// Lines of a dump after its one comment line: its records (text) or words (hex).
size_t data_lines(const std::string& dump) {
  const size_t lines = static_cast<size_t>(std::count(dump.begin(), dump.end(), '\n'));
  return lines > 0 ? lines - 1 : 0;
}

// dumps.json: for each dump file its record or word count, and for the hex files the word width and
// bit fields, so that a testbench can size its arrays and split its words without reading the dumps.
std::string dump_manifest(const DecodeDump& d, const std::string* text, const std::string* hex,
                          const DumpSelection& sel) {
  using Json = nlohmann::ordered_json;
  Json files = Json::array();
  for (Stage st : kStages) {
    if (!sel.stage[static_cast<int>(st)]) continue;
    const std::string name = stage_name(st);
    const std::string& t = text[static_cast<int>(st)];
    files.push_back({{"file", name + ".txt"},
                     {"stage", name},
                     {"records", data_lines(t)},
                     {"first_record_line", 2},
                     {"columns", t.substr(t.find(": ") + 2, t.find('\n') - t.find(": ") - 2)}});
    Json fields = Json::array();
    for (const DumpField& f : stage_fields(st))
      fields.push_back({{"name", f.name}, {"msb", f.msb}, {"lsb", f.lsb}, {"signed", f.is_signed}});
    files.push_back({{"file", name + ".hex"},
                     {"stage", name},
                     {"words", data_lines(hex[static_cast<int>(st)])},
                     {"word_bits", stage_hex_bits(st)},
                     {"hex_digits", (stage_hex_bits(st) + 3) / 4},
                     {"first_word_line", 2},
                     {"unit", stage_unit(st)},
                     {"fields", fields}});
  }
  const uint64_t V = d.coded_to_original.size();
  files.push_back({{"file", "output.bin"},
                   {"bytes", d.output.size()},
                   {"words", d.output.size() / 2},
                   {"word_bits", 16},
                   {"vertices", V},
                   {"frames", V ? d.output.size() / (6 * V) : 0},
                   {"unit", "x, y, z of each coded vertex of each frame 0 .. F, u16 little-endian; coordinate a of "
                            "vertex c at frame f at byte ((f * V + c) * 3 + a) * 2"}});
  Json manifest = {{"format", "famc dumps manifest v1"}, {"layout", "docs/conformance.md"}, {"files", files}};
  if (!sel.everything()) manifest["selection"] = Json::parse(sel.describe());
  return manifest.dump(1) + "\n";
}

class DumpObserver final : public DecoderObserver {
 public:
  explicit DumpObserver(DecodeDump& d, const DumpSelection& sel = {}) : d_(d), sel_(sel) {
    for (Stage st : kStages) {
      std::string& t = txt(st);
      std::string& h = hex(st);
      appendf(h, "// famc %s dump v1: one %d-bit word per line (docs/conformance.md)\n", stage_name(st),
              stage_hex_bits(st));
      switch (st) {
        case Stage::syntax: t += "# famc syntax trace v1: bit_position section element value\n"; break;
        case Stage::bins:
          t += "# famc bin trace v1: bit_position kind ctx pStateIdx(before>after) valMPS(before>after) bin codIRange codIOffset\n";
          break;
        case Stage::imesh: t += "# famc imesh v1: coded vertex : I mesh position x y z (frame 0, grid units)\n"; break;
        case Stage::triangles: t += "# famc triangles v1: triangle : coded vertex indices of corners 0 1 2\n"; break;
        case Stage::levels: t += "# famc levels v1: segment array row p f : N levels after inverse delta prediction\n"; break;
        case Stage::coeffs: t += "# famc coeffs v1: segment array row : N dequantised coefficients\n"; break;
        case Stage::idct: t += "# famc idct v1: segment array row : n inverse DCT outputs (clipped)\n"; break;
        case Stage::pred: t += "# famc pred v1: segment vertex frame : skinned prediction x y z (Q24 grid units)\n"; break;
        case Stage::recon: t += "# famc recon v1: segment vertex frame : reconstructed grid position x y z\n"; break;
      }
    }
  }

  void on_syntax(const SyntaxEvent& e) override {
    ++d_.num_elements;
    collect(e);
    if (!wanted(Stage::syntax, e.section, e.segment)) return;
    appendf(txt(Stage::syntax), "%" PRIu64 " %s %s %" PRId64 "\n", e.bit_position,
            section_label(e.section, e.segment).c_str(), element_label(e).c_str(), e.value);
    // {id[71:64], bit_position[63:32], value[31:0]}
    append_hex128(hex(Stage::syntax), static_cast<uint64_t>(e.id),
                  (e.bit_position & 0xffffffffu) << 32 | (static_cast<uint64_t>(e.value) & 0xffffffffu), 72);
  }

  void on_bin(const BinEvent& b) override {
    ++d_.num_bins;
    if (b.kind == BinKind::regular && b.ctx >= 0 && b.ctx < kNumGlobalContexts)
      (b.bin ? d_.contexts.ones : d_.contexts.zeros)[static_cast<size_t>(b.ctx)]++;
    if (!wanted(Stage::bins, b.section, b.segment)) return;
    std::string& t = txt(Stage::bins);
    if (b.kind == BinKind::regular)
      appendf(t, "%" PRIu64 " D %d %u>%u %u>%u %u %u %u\n", b.bit_position, b.ctx, b.state_before, b.state_after,
              b.mps_before, b.mps_after, b.bin, b.range, b.offset);
    else
      appendf(t, "%" PRIu64 " %c - - - %u %u %u\n", b.bit_position, b.kind == BinKind::bypass ? 'B' : 'T', b.bin,
              b.range, b.offset);
    // {kind[47:46], ctx[45:37], pStateIdx_before[36:31], valMPS_before[30], pStateIdx_after[29:24],
    //  valMPS_after[23], bin[22], codIRange[21:13], codIOffset[12:4], 0[3:0]}
    const uint64_t ctx = b.ctx < 0 ? 0x1ff : static_cast<uint64_t>(b.ctx);
    const uint64_t word = uint64_t{static_cast<uint8_t>(b.kind)} << 46 | ctx << 37 |
                          uint64_t{b.state_before} << 31 | uint64_t{b.mps_before} << 30 |
                          uint64_t{b.state_after} << 24 | uint64_t{b.mps_after} << 23 | uint64_t{b.bin} << 22 |
                          uint64_t{b.range & 0x1ffu} << 13 | uint64_t{b.offset & 0x1ffu} << 4;
    append_hex(hex(Stage::bins), word, 48);
  }

  void levels(const RowEvent& r, const char* arr) {
    std::string& lt = txt(Stage::levels);
    appendf(lt, "s%u %s %u p=%u f=%u :", r.segment, arr, r.row, r.p, r.p > 0 ? r.f : 0);
    for (uint32_t k = 0; k < r.length; ++k) {
      appendf(lt, " %d", r.levels[k]);
      append_hex(hex(Stage::levels), static_cast<uint64_t>(int64_t{r.levels[k]}), 20);
    }
    lt += '\n';
  }

  void on_row(const RowEvent& r) override {
    ++d_.num_rows;
    d_.row_levels.emplace_back(r.levels, r.levels + r.length);
    const char* arr = array_label(r.array);
    if (wanted(Stage::levels, SectionKind::segment, r.segment)) levels(r, arr);
    if (!r.coeffs) return;
    if (wanted(Stage::coeffs, SectionKind::segment, r.segment)) coeffs(r, arr);
    if (wanted(Stage::idct, SectionKind::segment, r.segment)) idct(r, arr);
  }

  void coeffs(const RowEvent& r, const char* arr) {
    std::string& ct = txt(Stage::coeffs);
    appendf(ct, "s%u %s %u :", r.segment, arr, r.row);
    for (uint32_t k = 0; k < r.length; ++k) {
      appendf(ct, " %d", r.coeffs[k]);
      append_hex(hex(Stage::coeffs), static_cast<uint64_t>(int64_t{r.coeffs[k]}), 32);
    }
    ct += '\n';
  }

  void idct(const RowEvent& r, const char* arr) {
    std::string& it = txt(Stage::idct);
    appendf(it, "s%u %s %u :", r.segment, arr, r.row);
    for (uint32_t t = 0; t < r.outputs; ++t) {
      appendf(it, " %" PRId64, r.samples[t]);
      append_hex(hex(Stage::idct), static_cast<uint64_t>(r.samples[t]), 32);
    }
    it += '\n';
  }

  void on_vertex(const VertexEvent& v) override {
    if (!frame_wanted(v.segment, v.frame)) return;
    if (sel_.stage[static_cast<int>(Stage::pred)]) pred(v);
    if (sel_.stage[static_cast<int>(Stage::recon)]) recon(v);
  }

  void pred(const VertexEvent& v) {
    appendf(txt(Stage::pred), "s%u v%u t%u : %" PRId64 " %" PRId64 " %" PRId64 "\n", v.segment, v.vertex, v.frame,
            v.prediction[0], v.prediction[1], v.prediction[2]);
    for (int a = 0; a < 3; ++a) append_hex(hex(Stage::pred), static_cast<uint64_t>(v.prediction[a]), 48);
  }

  void recon(const VertexEvent& v) {
    appendf(txt(Stage::recon), "s%u v%u t%u : %u %u %u\n", v.segment, v.vertex, v.frame, v.position[0], v.position[1],
            v.position[2]);
    for (int a = 0; a < 3; ++a) append_hex(hex(Stage::recon), v.position[a], 16);
  }

  // The stream header, which the decoder hands to its sink: the segments' frames.
  void header(const StreamHeader& h) { header_ = h; }

  // The I mesh section's output, which the decoder hands to its sink, not to the observer.
  void imesh(const ImeshOutput& im) {
    if (wanted(Stage::imesh, SectionKind::imesh, 0))
      for (size_t c = 0; c < im.positions.size(); ++c) {
        const auto& p = im.positions[c];
        appendf(txt(Stage::imesh), "v%zu : %u %u %u\n", c, p[0], p[1], p[2]);
        for (uint16_t x : p) append_hex(hex(Stage::imesh), x, 16);
      }
    if (wanted(Stage::triangles, SectionKind::imesh, 0))
      for (size_t t = 0; t < im.triangles.size(); ++t) {
        const auto& tri = im.triangles[t];
        appendf(txt(Stage::triangles), "t%zu : %u %u %u\n", t, tri[0], tri[1], tri[2]);
        for (uint32_t i : tri) append_hex(hex(Stage::triangles), i, 20);
      }
  }

  void collect(const SyntaxEvent& e) {
    SyntaxStats& st = d_.stats;
    const int id = static_cast<int>(e.id);
    if (st.count[id]++ == 0 || e.value > st.max[id]) st.max[id] = e.value;
    if (sign_pending_) {
      (e.id == SyntaxId::dim_res_sign ? st.dim_res_sign_coded : st.dim_res_sign_inferred)++;
      sign_pending_ = false;
    }
    switch (e.id) {
      case SyntaxId::log2_dct_length: n_ = 1u << e.value, st.dct_lengths |= uint64_t{1} << e.value; break;
      case SyntaxId::level_k_minus1: k_ = static_cast<uint32_t>(e.value); break;
      case SyntaxId::level_two_prefix_ctx: st.codings |= 1u << (k_ + 8 * static_cast<uint32_t>(e.value)); break;
      case SyntaxId::skip_flag: (e.value ? st.skip_rows : st.explicit_rows)++; break;
      case SyntaxId::abs_dim_res: sign_pending_ = e.value != 0; break;
      case SyntaxId::coded_block_flag:
        (e.value ? st.coded_rows : st.empty_rows)++;
        last_pending_ = e.value != 0;
        break;
      case SyntaxId::last_significant_coeff_flag:
        if (e.value) st.last_positions |= uint64_t{1} << e.idx[2], last_pending_ = false;
        break;
      case SyntaxId::abs_level_minus1:
        if (last_pending_) st.last_positions |= uint64_t{1} << (n_ - 1), last_pending_ = false;
        break;
      default: break;
    }
  }

  void finish() {
    d_.files["dumps.json"] = dump_manifest(d_, text_, hexs_, sel_);
    for (Stage st : kStages) {
      if (!sel_.stage[static_cast<int>(st)]) continue;
      d_.files[std::string(stage_name(st)) + ".txt"] = std::move(txt(st));
      d_.files[std::string(stage_name(st)) + ".hex"] = std::move(hex(st));
    }
  }

 private:
  // Whether the selection holds a record of the stage in the section (frame 0 but in segments).
  bool wanted(Stage st, SectionKind section, uint32_t segment) const {
    if (!sel_.stage[static_cast<int>(st)]) return false;
    if (sel_.first_frame == 0 && sel_.last_frame == UINT32_MAX && sel_.segments.empty()) return true;
    if (section != SectionKind::segment) return sel_.first_frame == 0 && sel_.segments.empty();
    if (!segment_listed(segment)) return false;
    const uint64_t first = 1 + uint64_t{segment} * header_.segment_frames;
    const uint64_t last = std::min<uint64_t>(first + header_.segment_frames - 1, header_.num_p_frames);
    return first <= sel_.last_frame && last >= sel_.first_frame;
  }
  bool frame_wanted(uint32_t segment, uint32_t frame) const {
    return segment_listed(segment) && frame >= sel_.first_frame && frame <= sel_.last_frame;
  }
  bool segment_listed(uint32_t segment) const {
    return sel_.segments.empty() || std::find(sel_.segments.begin(), sel_.segments.end(), segment) != sel_.segments.end();
  }

  std::string& txt(Stage s) { return text_[static_cast<int>(s)]; }
  std::string& hex(Stage s) { return hexs_[static_cast<int>(s)]; }

  DecodeDump& d_;
  DumpSelection sel_;
  StreamHeader header_;
  std::string text_[std::size(kStages)], hexs_[std::size(kStages)];
  bool sign_pending_ = false, last_pending_ = false;
  uint32_t n_ = 1, k_ = 0;
};

// Collects the output: frames 0..F in coded vertex order (and hands the I mesh to the dumps).
class OutputSink final : public DecoderSink {
 public:
  OutputSink(std::vector<uint8_t>& out, StreamHeader& h, std::vector<uint32_t>* order = nullptr,
             DumpObserver* dumps = nullptr)
      : out_(out), h_(h), order_(order), dumps_(dumps) {}
  void on_header(const StreamHeader& h) override {
    h_ = h;
    if (dumps_) dumps_->header(h);
  }
  void on_imesh(const ImeshOutput& im) override {
    if (order_) *order_ = im.coded_to_original;
    if (dumps_) dumps_->imesh(im);
    for (const auto& p : im.positions) put(p);
  }
  void on_segment(const SegmentOutput& s) override {
    for (const auto& p : s.positions) put(p);
  }

 private:
  void put(const std::array<uint16_t, 3>& p) {
    for (uint16_t x : p) out_.push_back(static_cast<uint8_t>(x)), out_.push_back(static_cast<uint8_t>(x >> 8));
  }
  std::vector<uint8_t>& out_;
  StreamHeader& h_;
  std::vector<uint32_t>* order_;
  DumpObserver* dumps_;
};

}  // namespace

const char* stage_name(Stage s) {
  switch (s) {
    case Stage::syntax: return "syntax";
    case Stage::bins: return "bins";
    case Stage::imesh: return "imesh";
    case Stage::triangles: return "triangles";
    case Stage::levels: return "levels";
    case Stage::coeffs: return "coeffs";
    case Stage::idct: return "idct";
    case Stage::pred: return "pred";
    case Stage::recon: return "recon";
  }
  return "?";
}

int stage_hex_bits(Stage s) {
  switch (s) {
    case Stage::syntax: return 72;
    case Stage::bins: return 48;
    case Stage::imesh: return 16;
    case Stage::triangles: return 20;
    case Stage::levels: return 20;
    case Stage::coeffs: return 32;
    case Stage::idct: return 32;
    case Stage::pred: return 48;
    case Stage::recon: return 16;
  }
  return 0;
}

const std::vector<DumpField>& stage_fields(Stage s) {
  static const std::vector<DumpField> kSyntax = {
      {"id", 71, 64, false}, {"bit_position", 63, 32, false}, {"value", 31, 0, true}};
  static const std::vector<DumpField> kBins = {
      {"kind", 47, 46, false},          {"ctx", 45, 37, false},         {"pStateIdx_before", 36, 31, false},
      {"valMPS_before", 30, 30, false}, {"pStateIdx_after", 29, 24, false}, {"valMPS_after", 23, 23, false},
      {"bin", 22, 22, false},           {"codIRange", 21, 13, false},   {"codIOffset", 12, 4, false},
      {"zero", 3, 0, false}};
  static const std::vector<DumpField> kImesh = {{"position", 15, 0, false}};
  static const std::vector<DumpField> kTriangles = {{"vertex", 19, 0, false}};
  static const std::vector<DumpField> kLevels = {{"level", 19, 0, true}};
  static const std::vector<DumpField> kCoeffs = {{"coefficient", 31, 0, true}};
  static const std::vector<DumpField> kIdct = {{"output", 31, 0, true}};
  static const std::vector<DumpField> kPred = {{"prediction", 47, 0, true}};
  static const std::vector<DumpField> kRecon = {{"position", 15, 0, false}};
  switch (s) {
    case Stage::syntax: return kSyntax;
    case Stage::bins: return kBins;
    case Stage::imesh: return kImesh;
    case Stage::triangles: return kTriangles;
    case Stage::levels: return kLevels;
    case Stage::coeffs: return kCoeffs;
    case Stage::idct: return kIdct;
    case Stage::pred: return kPred;
    case Stage::recon: return kRecon;
  }
  return kRecon;
}

const char* stage_unit(Stage s) {
  switch (s) {
    case Stage::syntax: return "one word per syntax element, in decoding order";
    case Stage::bins: return "one word per bin (regular, bypass, terminating), in decoding order";
    case Stage::imesh: return "x, y, z of each coded vertex of the I mesh (frame 0)";
    case Stage::triangles: return "corners 0, 1, 2 of each triangle, as coded vertex indices";
    case Stage::levels: return "N words per DCT row (the levels after inverse delta prediction), rows in stream order";
    case Stage::coeffs: return "N words per DCT row (the dequantised coefficients), rows in stream order";
    case Stage::idct: return "n words per DCT row (the segment's frames of the inverse DCT output), rows in stream order";
    case Stage::pred: return "x, y, z of the skinned prediction (Q24) of each coded vertex and frame, per segment";
    case Stage::recon: return "x, y, z of the reconstructed position of each coded vertex and frame, per segment";
  }
  return "";
}

void ContextCoverage::add(const ContextCoverage& o) {
  for (size_t i = 0; i < zeros.size(); ++i) zeros[i] += o.zeros[i], ones[i] += o.ones[i];
}

bool context_reachable(int g) {
  if (g < kMotionCtxBase) return true;
  const int i = (g - kMotionCtxBase) % 136;
  return i != 6 + 63 && i != 70 + 63;
}

const char* array_label(int32_t array) {
  static const char* const names[4] = {"M", "Rx", "Ry", "Rz"};
  return array >= 0 && array < 4 ? names[array] : "?";
}

std::string section_label(SectionKind s, uint32_t segment) {
  switch (s) {
    case SectionKind::header: return "header";
    case SectionKind::imesh: return "imesh";
    case SectionKind::skinning: return "skinning";
    case SectionKind::segment: return "seg" + std::to_string(segment);
  }
  return "?";
}

std::string element_label(const SyntaxEvent& e) {
  std::string s = syntax_name(e.id);
  const bool row_element = e.id >= SyntaxId::skip_flag && e.id <= SyntaxId::f_minus1;
  for (int i = 0; i < 3; ++i) {
    if (e.idx[i] < 0) continue;
    s += '[';
    s += row_element && i == 0 ? array_label(e.idx[0]) : std::to_string(e.idx[i]);
    s += ']';
  }
  return s;
}

DumpWriter::DumpWriter(DecodeDump& d) : impl_(std::make_unique<DumpObserver>(d)) {}
DumpWriter::~DumpWriter() = default;
DecoderObserver& DumpWriter::observer() { return *impl_; }
void DumpWriter::imesh(const ImeshOutput& im) { static_cast<DumpObserver&>(*impl_).imesh(im); }
void DumpWriter::finish() { static_cast<DumpObserver&>(*impl_).finish(); }

Status decode_output(const std::vector<uint8_t>& stream, std::vector<uint8_t>& output, StreamHeader* header) {
  output.clear();
  StreamHeader h;
  OutputSink sink(output, h);
  MemoryByteSource src(stream.data(), stream.size());
  const Status st = decode_stream(src, sink);
  if (header) *header = h;
  return st;
}

bool DumpSelection::everything() const {
  return std::all_of(std::begin(stage), std::end(stage), [](bool b) { return b; }) && first_frame == 0 &&
         last_frame == UINT32_MAX && segments.empty();
}

std::string DumpSelection::describe() const {
  if (everything()) return "";
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();
  for (Stage st : kStages)
    if (stage[static_cast<int>(st)]) stages.push_back(stage_name(st));
  const nlohmann::ordered_json j = {
      {"stages", stages},
      {"first_frame", first_frame},
      {"last_frame", last_frame == UINT32_MAX ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(last_frame)},
      {"segments", segments.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(segments)}};
  return j.dump();
}

DecodeDump decode_with_dumps(const std::vector<uint8_t>& stream, bool with_dumps, const DumpSelection& selection) {
  DecodeDump d;
  if (!with_dumps) {
    d.status = decode_output(stream, d.output, &d.header);
    return d;
  }
  DumpObserver obs(d, selection);
  OutputSink sink(d.output, d.header, &d.coded_to_original, &obs);
  MemoryByteSource src(stream.data(), stream.size());
  d.status = decode_stream(src, sink, &obs);
  obs.finish();
  return d;
}

}  // namespace famc::vectors
