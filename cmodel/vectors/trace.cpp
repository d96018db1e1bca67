#include "vectors/trace.h"

#include <cinttypes>
#include <cstdio>

#include "dec/decoder.h"
#include "vectors/dumps.h"

namespace famc::vectors {
namespace {

class TraceObserver final : public DecoderObserver {
 public:
  TraceObserver(const TraceOptions& o, std::string& out) : o_(o), out_(out) {}

  void on_section(const SectionEvent& s) override {
    switch (s.section) {
      case SectionKind::header: appendf(out_, "\n== stream header: %u bytes at byte %" PRIu64 "\n", s.bytes, s.byte_offset); break;
      case SectionKind::imesh: appendf(out_, "\n== I mesh section: %u bytes at byte %" PRIu64 "\n", s.bytes, s.byte_offset); break;
      case SectionKind::skinning:
        appendf(out_, "\n== skinning section: %u bytes at byte %" PRIu64 "\n", s.bytes, s.byte_offset);
        break;
      case SectionKind::segment:
        appendf(out_, "\n== segment %u: %u bytes at byte %" PRIu64 "\n", s.segment, s.bytes, s.byte_offset);
        break;
    }
  }

  void on_syntax(const SyntaxEvent& e) override {
    const std::string label = element_label(e);
    if (e.id == SyntaxId::magic || e.id == SyntaxId::bbox_min_x || e.id == SyntaxId::bbox_min_y ||
        e.id == SyntaxId::bbox_min_z || e.id == SyntaxId::grid_step)
      appendf(out_, "@%-9" PRIu64 " %-44s = 0x%08" PRIx64 "\n", e.bit_position, label.c_str(), e.value);
    else
      appendf(out_, "@%-9" PRIu64 " %-44s = %" PRId64 "\n", e.bit_position, label.c_str(), e.value);
    if (o_.bins) out_ += bins_, bins_.clear();
  }

  void on_bin(const BinEvent& b) override {
    if (!o_.bins) return;
    if (b.kind == BinKind::regular)
      appendf(bins_, "             bin %u  ctx %3d %-36s state %2u>%-2u mps %u>%u  range %3u offset %3u  @%" PRIu64 "\n",
              b.bin, b.ctx, context_name(b.ctx).c_str(), b.state_before, b.state_after, b.mps_before, b.mps_after,
              b.range, b.offset, b.bit_position);
    else
      appendf(bins_, "             bin %u  %-44s                         range %3u offset %3u  @%" PRIu64 "\n", b.bin,
              b.kind == BinKind::bypass ? "bypass" : "terminate", b.range, b.offset, b.bit_position);
  }

  void on_row(const RowEvent& r) override {
    if (!o_.rows) return;
    appendf(out_, "           -> row %s[%u]: p = %u", array_label(r.array), r.row, r.p);
    if (r.p > 0) appendf(out_, ", f = %u", r.f);
    out_ += "\n              levels:";
    for (uint32_t k = 0; k < r.length; ++k) appendf(out_, " %d", r.levels[k]);
    if (r.coeffs) {
      out_ += "\n              coefficients:";
      for (uint32_t k = 0; k < r.length; ++k) appendf(out_, " %d", r.coeffs[k]);
      out_ += "\n              inverse DCT:";
      for (uint32_t t = 0; t < r.outputs; ++t) appendf(out_, " %" PRId64, r.samples[t]);
    }
    out_ += "\n";
  }

  void on_vertex(const VertexEvent& v) override {
    if (!o_.vertices) return;
    appendf(out_,
            "           -> vertex %u frame %u: prediction (%" PRId64 ", %" PRId64 ", %" PRId64
            ") Q24, residual (%" PRId64 ", %" PRId64 ", %" PRId64 ") Q8, position (%u, %u, %u)\n",
            v.vertex, v.frame, v.prediction[0], v.prediction[1], v.prediction[2], v.residual[0], v.residual[1],
            v.residual[2], v.position[0], v.position[1], v.position[2]);
  }

 private:
  const TraceOptions& o_;
  std::string& out_;
  std::string bins_;
};

}  // namespace

Status trace_stream(const std::vector<uint8_t>& stream, const TraceOptions& options, std::string& out) {
  out += "famc syntax trace (docs/bitstream.md names; @ = bits consumed before the element's first bin)\n";
  TraceObserver obs(options, out);
  DecoderSink sink;
  MemoryByteSource src(stream.data(), stream.size());
  const Status st = decode_stream(src, sink, &obs);
  if (st.ok())
    out += "\n== end of stream: decoded without error\n";
  else
    appendf(out, "\n== decoding stopped: %s: %s\n", status_code_name(st.code), st.message);
  return st;
}

}  // namespace famc::vectors
