#include "famc_hls_stage_dump.h"

#include <cinttypes>
#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace famc_hls {
namespace {

void appendf(std::string& s, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
void appendf(std::string& s, const char* fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  const int n = std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  if (n > 0) s.append(buf, static_cast<size_t>(n) < sizeof buf ? static_cast<size_t>(n) : sizeof buf - 1);
}

const char* array_label(unsigned a) {
  static const char* const kLabel[4] = {"M", "Rx", "Ry", "Rz"};
  return a < 4 ? kLabel[a] : "?";
}

}  // namespace

const char* dump_stage_name(DumpStage s) {
  static const char* const kName[kNumDumpStages] = {"bins", "levels", "coeffs", "idct", "pred", "recon"};
  return kName[static_cast<int>(s)];
}

StageDumper::StageDumper() {
  text_[0] = "# famc bin trace v1: bit_position kind ctx pStateIdx(before>after) valMPS(before>after) bin codIRange codIOffset\n";
  text_[1] = "# famc levels v1: segment array row p f : N levels after inverse delta prediction\n";
  text_[2] = "# famc coeffs v1: segment array row : N dequantised coefficients\n";
  text_[3] = "# famc idct v1: segment array row : n inverse DCT outputs (clipped)\n";
  text_[4] = "# famc pred v1: segment vertex frame : skinned prediction x y z (Q24 grid units)\n";
  text_[5] = "# famc recon v1: segment vertex frame : reconstructed grid position x y z\n";
}

void StageDumper::on_bin(const ProbeBin& b) {
  if (b.kind == 0)
    appendf(text_[0], "%" PRIu64 " D %d %u>%u %u>%u %u %u %u\n", b.bit_position, b.ctx, b.state_before,
            b.state_after, b.mps_before, b.mps_after, b.bin, b.range, b.offset);
  else
    appendf(text_[0], "%" PRIu64 " %c - - - %u %u %u\n", b.bit_position, b.kind == 1 ? 'B' : 'T', b.bin, b.range,
            b.offset);
}

void StageDumper::on_levels(unsigned segment, unsigned array, unsigned row, unsigned p, unsigned f, unsigned N,
                            const int64_t* levels) {
  std::string& t = text_[1];
  appendf(t, "s%u %s %u p=%u f=%u :", segment, array_label(array), row, p, p > 0 ? f : 0);
  for (unsigned k = 0; k < N; ++k) appendf(t, " %" PRId64, levels[k]);
  t += '\n';
}

void StageDumper::on_idct(unsigned segment, unsigned array, unsigned row, unsigned N, unsigned n,
                          const int64_t* coeffs, const int64_t* samples) {
  std::string& c = text_[2];
  appendf(c, "s%u %s %u :", segment, array_label(array), row);
  for (unsigned k = 0; k < N; ++k) appendf(c, " %" PRId64, coeffs[k]);
  c += '\n';
  std::string& i = text_[3];
  appendf(i, "s%u %s %u :", segment, array_label(array), row);
  for (unsigned t = 0; t < n; ++t) appendf(i, " %" PRId64, samples[t]);
  i += '\n';
}

void StageDumper::on_vertex(unsigned segment, unsigned vertex, unsigned frame, const int64_t* prediction,
                            const int64_t*, const uint16_t* position) {
  appendf(text_[4], "s%u v%u t%u : %" PRId64 " %" PRId64 " %" PRId64 "\n", segment, vertex, frame, prediction[0],
          prediction[1], prediction[2]);
  appendf(text_[5], "s%u v%u t%u : %u %u %u\n", segment, vertex, frame, position[0], position[1], position[2]);
}

bool StageDumper::write(const std::string& prefix) const {
  for (int s = 0; s < kNumDumpStages; ++s) {
    std::ofstream f(prefix + dump_stage_name(static_cast<DumpStage>(s)) + ".txt", std::ios::binary);
    f << text_[s];
    if (!f) return false;
  }
  return true;
}

std::string first_line_difference(const std::string& got, const std::string& want) {
  std::istringstream g(got), w(want);
  std::string lg, lw;
  for (size_t line = 1;; ++line) {
    const bool hg = static_cast<bool>(std::getline(g, lg)), hw = static_cast<bool>(std::getline(w, lw));
    if (!hg && !hw) return {};
    if (hg != hw || lg != lw) {
      std::ostringstream o;
      o << "line " << line << ": HLS \"" << (hg ? lg : "<end>") << "\", golden \"" << (hw ? lw : "<end>") << "\"";
      return o.str();
    }
  }
}

}  // namespace famc_hls
