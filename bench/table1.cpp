// Table 1 of the paper, reproduced on the shared sequences: the bit-rate savings of coder1, coder2 and
// coder3 relative to the N-ary arithmetic coder baseline (nary), at identical reconstruction, averaged
// over the quantisation bit depths Q = 4, 6, 8, 10, 12, 14 (residuals; everything else as the
// encoder's defaults, K = 16). Every stream is decoded by the C model and the four decoded animations
// are checked to be identical. Rates count the segments (the P frames' motion and residuals), the
// part in which the configurations differ: the I mesh and skinning sections are the same in all four.
// Usage: table1 [NAME=FOLDER ...]   (the CMake target passes the unpacked shared sequences)
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "codec/codec.h"
#include "common/byte_source.h"
#include "enc/encoder.h"
#include "io/mesh_io.h"

namespace {

using famc::EntropyCoder;

// The paper's Table 1 figures for the sequences it shares with ../shared/data.
const std::map<std::string, std::array<double, 3>> kPaper = {
    {"chicken", {17.3, 21.6, 22.1}},     {"cow", {12.2, 13.8, 14.3}},
    {"dance", {29.2, 33.9, 35.1}},       {"horse-gallop", {17.4, 25.1, 27.5}},
    {"horse-collapse", {2.2, 4.4, 9.3}},
};
constexpr double kPaperAverage[3] = {23.7, 28.8, 31.0};  // over the paper's 13 sequences

double saving(uint64_t bytes, uint64_t baseline) {
  return 100.0 * (1.0 - static_cast<double>(bytes) / static_cast<double>(baseline));
}

}  // namespace

int main(int argc, char** argv) {
  const int qs[] = {4, 6, 8, 10, 12, 14};
  const EntropyCoder coders[4] = {EntropyCoder::nary, EntropyCoder::coder1, EntropyCoder::coder2, EntropyCoder::coder3};
  std::vector<std::pair<std::string, std::array<double, 3>>> rows;
  bool all_identical = true;
  for (int i = 1; i < argc; ++i) {
    const char* eq = std::strchr(argv[i], '=');
    if (!eq || eq[1] == 0) continue;  // a sequence whose archive is absent
    const std::string name(argv[i], static_cast<size_t>(eq - argv[i]));
    const famc::AnimatedMesh mesh = famc::read_animation(eq + 1);
    std::array<double, 3> saving_sum = {0, 0, 0};
    std::printf("%s (%u vertices, %zu frames): segment bytes per Q for nary / coder1 / coder2 / coder3\n",
                name.c_str(), mesh.num_vertices, mesh.frames.size());
    for (int q : qs) {
      uint64_t bytes[4];
      famc::GridFrames decoded[4];
      for (int c = 0; c < 4; ++c) {
        famc::EncoderConfig cfg;
        cfg.rate_distortion = false;  // the fixed rules: the four configurations code the same levels
        cfg.quant_bits = q;
        cfg.clusters = 16;
        cfg.coder = coders[c];
        const famc::EncodeResult r = famc::encode_animation(mesh, cfg);
        bytes[c] = r.stats.segment_bytes;
        famc::MemoryByteSource src(r.stream.data(), r.stream.size());
        famc::DecodedAnimation d;
        const famc::Status st = famc::decode_animation(src, d);
        if (!st.ok()) {
          std::fprintf(stderr, "table1: %s Q%d coder %d did not decode: %s\n", name.c_str(), q, c, st.message);
          return 1;
        }
        decoded[c] = std::move(d.grid);
      }
      const bool identical = decoded[1] == decoded[0] && decoded[2] == decoded[0] && decoded[3] == decoded[0];
      all_identical = all_identical && identical;
      std::printf("  Q%-2d %10llu %10llu %10llu %10llu   savings %6.1f %% %6.1f %% %6.1f %%   decoded %s\n", q,
                  (unsigned long long)bytes[0], (unsigned long long)bytes[1], (unsigned long long)bytes[2],
                  (unsigned long long)bytes[3], saving(bytes[1], bytes[0]), saving(bytes[2], bytes[0]),
                  saving(bytes[3], bytes[0]),
                  identical ? "identical" : "DIFFERENT");
      for (int c = 1; c < 4; ++c) saving_sum[c - 1] += saving(bytes[c], bytes[0]);
    }
    for (double& s : saving_sum) s /= static_cast<double>(sizeof qs / sizeof qs[0]);
    rows.emplace_back(name, saving_sum);
  }
  std::printf("\n| Mesh sequence | Coder 1 | Coder 2 | Coder 3 | paper: Coder 1 | Coder 2 | Coder 3 |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  std::array<double, 3> avg = {0, 0, 0};
  for (const auto& [name, s] : rows) {
    const auto paper = kPaper.count(name) ? kPaper.at(name) : std::array<double, 3>{NAN, NAN, NAN};
    std::printf("| %s | %.1f %% | %.1f %% | %.1f %% | %.1f %% | %.1f %% | %.1f %% |\n", name.c_str(), s[0], s[1], s[2],
                paper[0], paper[1], paper[2]);
    for (int c = 0; c < 3; ++c) avg[c] += s[c] / static_cast<double>(rows.size());
  }
  std::printf("| Average | %.1f %% | %.1f %% | %.1f %% | %.1f %% | %.1f %% | %.1f %% |\n", avg[0], avg[1], avg[2],
              kPaperAverage[0], kPaperAverage[1], kPaperAverage[2]);
  std::printf("\nall four configurations decoded to identical animations: %s\n", all_identical ? "yes" : "NO");
  return all_identical ? 0 : 1;
}
