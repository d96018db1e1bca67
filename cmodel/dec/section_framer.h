// CABAC segment framing (docs/bitstream.md, "CABAC segment framing"), for the sections of the golden
// decoder: a section is its 32-bit byte count and its bytes (read_section, dec/decoder.h, reads them);
// a CABAC section (the I mesh, the skinning section, a coder1/coder2/coder3 segment) is decoded by an
// OpenSection: the engine on exactly those bytes, started on their first 9 bits, and ended by the
// terminating bin, the zero alignment bits and the check that every declared byte was consumed.
#pragma once

#include <cstdint>

#include "common/status.h"
#include "dec/decoder.h"
#include "dec/trace.h"

namespace famc::detail {

// Tells the observer about a section (before its first bin) and its byte count.
template <class T>
void announce_section(T& trace, SectionKind section, uint32_t segment, const SectionBytes& b) {
  const SyntaxId id = section == SectionKind::imesh      ? SyntaxId::imesh_section_bytes
                      : section == SectionKind::skinning ? SyntaxId::skinning_section_bytes
                                                         : SyntaxId::segment_bytes;
  const int32_t i0 = section == SectionKind::segment ? static_cast<int32_t>(segment) : -1;
  trace.section({section, segment, b.count_offset + 4, b.declared});
  trace.syntax({section, segment, id, {i0, -1, -1}, b.declared, b.count_offset * 8});
}

// A section's status as the stream reports it: running out of data is the section's own error.
inline Status section_status(Status st, ErrorId what_truncated) {
  return st.code == StatusCode::truncated ? Status::of(what_truncated) : st;
}

// A CABAC section being decoded: the engine on its bytes and the trace policy's hooks for it (T: a
// policy of dec/trace.h), and the errors it reports as the stream does (running out of data is the
// section's own `truncated` error). Precondition: `b` outlives the OpenSection.
template <class T>
class OpenSection {
 public:
  // Announces the section to the observer (before its first bin) and starts the engine.
  OpenSection(const SectionBytes& b, T& trace, SectionKind kind, uint32_t segment, ErrorId what_truncated)
      : bytes_(b), engine_(trace.engine(b.data.data(), b.data.size())), hooks_(trace, kind, segment, b.count_offset + 4, engine_),
        what_truncated_(what_truncated) {
    announce_section(trace, kind, segment, b);
  }
  typename T::Section& hooks() { return hooks_; }
  typename T::Section::Bins& bins() { return hooks_.bins(); }
  // An element with subscripts [i0][i1] decoded by `decode` (detail::element).
  template <class Decode>
  auto element(SyntaxId id, int32_t i0, int32_t i1, Decode&& decode) {
    return detail::element(hooks_, id, i0, i1, -1, decode);
  }
  // False when the first 9 bits are missing or corrupt; status() then says why.
  bool started() const { return engine_.ok(); }
  Status status() const { return section_status(engine_.status(), what_truncated_); }
  // Ends the section: the terminating bin, zero alignment bits, and every byte of it consumed.
  Status close() {
    typename T::Section::Bins& dec = hooks_.bins();
    if (dec.ok()) {
      const int end = detail::element(hooks_, SyntaxId::end_of_section, -1, -1, -1, [&] { return dec.decode_terminate(); });
      if (end != 1) dec.fail(ErrorId::terminate);
    }
    if (dec.ok()) dec.finish_segment();
    if (dec.ok() && engine_.consumed_bytes() != bytes_.declared) dec.fail(ErrorId::byte_count);
    return status();
  }

 private:
  const SectionBytes& bytes_;
  typename T::Section::Engine engine_;
  typename T::Section hooks_;
  ErrorId what_truncated_;
};

}  // namespace famc::detail
