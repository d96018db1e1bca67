#include "vectors/error_site.h"

#include <cstdlib>
#include <cstring>
#include <sstream>

#include "common/stream_format.h"
#include "dec/decoder.h"
#include "dec/decoder_observer.h"
#include "vectors/dumps.h"

namespace famc::vectors {
namespace {

// Follows the decode: the section being decoded, its bins, and the last byte the engine read.
class SiteTracker final : public DecoderObserver {
 public:
  void on_section(const SectionEvent& e) override {
    kind = e.section, segment = e.segment, bins = 0;
    if (e.section == SectionKind::header) return;
    section_end = e.byte_offset + e.bytes;
    // the engine's first step reads 9 bits: the first two bytes of the payload
    last_byte = e.byte_offset + (e.bytes >= 2 ? 1 : 0);
  }
  void on_bin(const BinEvent& b) override {
    ++bins;
    if (b.bit_position > 0) last_byte = (b.bit_position - 1) / 8;
  }
  SectionKind kind = SectionKind::header;
  uint32_t segment = 0;
  uint64_t bins = 0, last_byte = 0, section_end = 0;
};

class NullSink final : public DecoderSink {};

// The first byte of header field `id` (syntax.def gives the raw fields' widths in stream order).
uint64_t header_field_offset(SyntaxId id) {
  uint64_t bits = 0;
  for (int i = 0; i < static_cast<int>(id); ++i) bits += syntax_spec(static_cast<SyntaxId>(i)).bits;
  return bits / 8;
}

bool header_check(ErrorId e, const std::vector<uint8_t>& s, uint64_t& byte) {
  static const char kMagic[4] = {'F', 'A', 'M', 'C'};
  switch (e) {
    case ErrorId::short_magic:
    case ErrorId::header_truncated: byte = s.size(); return true;
    case ErrorId::bad_magic:
      byte = 0;
      while (byte < 4 && byte < s.size() && s[byte] == static_cast<uint8_t>(kMagic[byte])) ++byte;
      return true;
    case ErrorId::version: byte = header_field_offset(SyntaxId::version); return true;
    case ErrorId::entropy_coder: byte = header_field_offset(SyntaxId::entropy_coder); return true;
    case ErrorId::reserved_bits: byte = header_field_offset(SyntaxId::reserved_zero_16bits); return true;
    case ErrorId::grid_bits: byte = header_field_offset(SyntaxId::grid_bits); return true;
    case ErrorId::weight_bits: byte = header_field_offset(SyntaxId::weight_bits); return true;
    case ErrorId::f_shift: byte = header_field_offset(SyntaxId::f_shift); return true;
    case ErrorId::segment_frames: byte = header_field_offset(SyntaxId::segment_frames); return true;
    case ErrorId::num_vertices: byte = header_field_offset(SyntaxId::num_vertices); return true;
    case ErrorId::num_triangles: byte = header_field_offset(SyntaxId::num_triangles); return true;
    case ErrorId::num_p_frames: byte = header_field_offset(SyntaxId::num_p_frames); return true;
    default: return false;
  }
}

}  // namespace

ErrorSite find_error_site(const std::vector<uint8_t>& stream) {
  SiteTracker t;
  NullSink sink;
  MemoryByteSource src(stream.data(), stream.size());
  ErrorSite s;
  s.status = decode_stream(src, sink, &t);
  if (s.status.ok()) return s;
  if (header_check(s.status.error, stream, s.byte)) {
    s.section = "header";
    return s;
  }
  if (s.status.error == ErrorId::trailing_bytes) {
    s.section = "stream", s.byte = t.section_end;
    return s;
  }
  s.section = section_label(t.kind, t.segment);
  s.byte = t.last_byte;
  s.bin = t.bins;
  return s;
}

std::string error_site_line(const ErrorSite& s) {
  return "check " + std::string(error_name(s.status.error)) + " at " + s.section + " byte " + std::to_string(s.byte) +
         " bin " + std::to_string(s.bin);
}

bool parse_check_line(const std::string& text, ReportedCheck& out) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream w(line);
    std::string word;
    if (!(w >> word) || word != "check") continue;
    out = {};
    if (!(w >> out.id)) return false;
    char* end = nullptr;
    const long n = std::strtol(out.id.c_str(), &end, 10);
    if (end && *end == '\0' && n >= 0 && n < kNumErrorIds) out.id = error_name(static_cast<ErrorId>(n));
    std::string key;
    while (w >> key) {
      std::string value;
      if (!(w >> value)) return false;
      if (key == "at") out.section = value;
      else if (key == "position" && value == "unknown") out.position_unknown = true;
      else if (key == "byte" || key == "bin") {
        const long long v = std::strtoll(value.c_str(), &end, 10);
        if (!end || *end != '\0' || v < 0) return false;
        (key == "byte" ? out.byte : out.bin) = v;
      } else {
        return false;
      }
    }
    return true;
  }
  return false;
}

}  // namespace famc::vectors
