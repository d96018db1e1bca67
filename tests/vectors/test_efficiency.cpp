// The entropy coder's efficiency report (vectors/efficiency.h) on a real excerpt: its accounting is
// re-derived here independently (the sub-range of every regular bin from rangeTabLPS and the context
// state, the ideal code length from the encoder's Q15 cost tables) and must add up to the stream.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "synthetic.h"
#include "common/byte_source.h"
#include "common/cabac_tables.h"
#include "dec/decoder.h"
#include "enc/encoder.h"
#include "io/mesh_io.h"
#include "vectors/dumps.h"
#include "vectors/efficiency.h"
#include "vectors/trace.h"

namespace famc {
namespace {

using vectors::EfficiencyReport;
using vectors::PartTally;

const AnimatedMesh& excerpt() {
  static const AnimatedMesh m = [] {
    AnimatedMesh a = read_animation(FAMC_EXCERPT_FRAMES);
    a.frames.resize(17);  // 16 P frames: one segment, enough bins (~10^5) for the ratios
    return a;
  }();
  return m;
}

const char* coder_name(EntropyCoder c) {
  static const char* const names[] = {"nary", "coder1", "coder2", "coder3"};
  return names[static_cast<int>(c)];
}

std::vector<uint8_t> encode(EntropyCoder coder, int q = 8) {
  EncoderConfig cfg;
  cfg.coder = coder;
  cfg.quant_bits = q;
  cfg.clusters = 8;
  return encode_animation(excerpt(), cfg).stream;
}

// What the engine spent on each bin, from the tables: log2(codIRange / sub-range), the sub-range being
// rangeTabLPS[state][(codIRange >> 6) & 3] for an LPS and the rest for an MPS; 1 bit per bypass bin.
// And the ideal code length from the rate estimator's Q15 tables.
class TableCost final : public DecoderObserver {
 public:
  void on_section(const SectionEvent& s) override {
    if (s.section != SectionKind::header) range_ = 510;
  }
  void on_bin(const BinEvent& b) override {
    if (b.kind == BinKind::regular) {
      const unsigned lps = kRangeTabLps[b.state_before][(range_ >> 6) & 3];
      const bool is_mps = b.bin == b.mps_before;
      coded += std::log2(double(range_) / double(is_mps ? range_ - lps : lps));
      ideal_q15 += is_mps ? kCostMps[b.state_before] : kCostLps[b.state_before];
      ++regular;
    } else if (b.kind == BinKind::bypass) {
      coded += 1;
      ideal_q15 += uint64_t{1} << kCostFracBits;
      ++bypass;
    }
    range_ = b.range;
  }
  double coded = 0;
  uint64_t ideal_q15 = 0, regular = 0, bypass = 0;

 private:
  unsigned range_ = 510;
};

TEST(CoderEfficiency, TheAccountingAddsUpToTheStreamAndMatchesTheTables) {
  for (EntropyCoder coder : {EntropyCoder::coder1, EntropyCoder::coder2, EntropyCoder::coder3}) {
    SCOPED_TRACE(coder_name(coder));
    const std::vector<uint8_t> s = encode(coder);
    EfficiencyReport r;
    const Status st = vectors::measure_coder_efficiency(s, r);
    ASSERT_TRUE(st.ok()) << st.message;

    TableCost table;
    DecoderSink sink;
    MemoryByteSource src(s.data(), s.size());
    ASSERT_TRUE(decode_stream(src, sink, &table).ok());

    const PartTally t = r.total();
    EXPECT_EQ(t.regular_bins, table.regular);
    EXPECT_EQ(t.bypass_bins, table.bypass);
    EXPECT_NEAR(t.coded_bits, table.coded, 1e-6 * table.coded);
    // The Q15 table rounds each cost by at most 2^-16 bit.
    EXPECT_NEAR(t.ideal_bits, std::ldexp(double(table.ideal_q15), -kCostFracBits),
                double(t.regular_bins + t.bypass_bins) * std::ldexp(1.0, -16));

    // The raw part is the 40-byte header and a 4-byte count per section.
    EXPECT_EQ(r.raw_bits, uint64_t{40 + 4 * r.cabac_sections} * 8);
    EXPECT_EQ(r.raw_bits + r.section_bits, r.stream_bits);
    EXPECT_EQ(r.stream_bits, uint64_t{s.size()} * 8);
    // Framing per section: the terminating bin (log2(codIRange / 2), 7 to 8 bits), the flush's last
    // bits and the byte alignment (0 to 7): not a mere remainder, or the per-bin attribution is wrong.
    const double framing = r.framing_bits / double(r.cabac_sections);
    EXPECT_GE(framing, 7.0);
    EXPECT_LE(framing, 18.0);

    // The M coder is within a few per mille of its model's code length (rangeTabLPS approximates
    // p_LPS * codIRange); a broken attribution or a wrong probability model would not be.
    EXPECT_GT(t.coded_bits / t.ideal_bits, 0.99);
    EXPECT_LT(t.coded_bits / t.ideal_bits, 1.02);
    for (int p = 0; p < vectors::kNumEfficiencyParts; ++p) {
      const PartTally& part = r.parts[p];
      if (part.regular_bins > 1000) {
        EXPECT_NEAR(part.coded_bits / part.ideal_bits, 1.0, 0.03) << vectors::efficiency_part_name(p);
      }
    }
    // Signs are bypass bins; the residual significance map is regular bins only.
    EXPECT_EQ(r.parts[vectors::kPartResidualSigns].regular_bins, 0u);
    EXPECT_GT(r.parts[vectors::kPartResidualSigns].bypass_bins, 0u);
    EXPECT_GT(r.parts[vectors::kPartResidualSigMap].regular_bins, 0u);
    EXPECT_EQ(r.parts[vectors::kPartResidualSigMap].bypass_bins, 0u);
    EXPECT_GT(r.parts[vectors::kPartImeshPositions].regular_bins + r.parts[vectors::kPartImeshPositions].bypass_bins,
              0u);
    std::printf("[ result   ] %s: %llu bytes, %llu regular + %llu bypass bins, coded / ideal %.4f, framing %.1f "
                "bits per section\n",
                coder_name(coder), (unsigned long long)s.size(), (unsigned long long)t.regular_bins,
                (unsigned long long)t.bypass_bins, t.coded_bits / t.ideal_bits, framing);
  }
}

TEST(CoderEfficiency, ReportsOfSeveralStreamsAreSums) {
  const std::vector<uint8_t> a = encode(EntropyCoder::coder3, 6), b = encode(EntropyCoder::coder3, 10);
  EfficiencyReport ra, rb, both;
  ASSERT_TRUE(vectors::measure_coder_efficiency(a, ra).ok());
  ASSERT_TRUE(vectors::measure_coder_efficiency(b, rb).ok());
  ASSERT_TRUE(vectors::measure_coder_efficiency(a, both).ok());
  ASSERT_TRUE(vectors::measure_coder_efficiency(b, both).ok());
  EXPECT_EQ(both.streams, 2u);
  EXPECT_EQ(both.stream_bits, ra.stream_bits + rb.stream_bits);
  EXPECT_EQ(both.total().regular_bins, ra.total().regular_bins + rb.total().regular_bins);
  EXPECT_NEAR(both.total().coded_bits, ra.total().coded_bits + rb.total().coded_bits, 1e-6);
  const std::string table = vectors::format_efficiency(both);
  EXPECT_NE(table.find("residual: significance map"), std::string::npos) << table;
  EXPECT_NE(table.find("**all bins**"), std::string::npos) << table;
}

TEST(CoderEfficiency, NaryAndBrokenStreamsAreRefusedAndLeaveTheReportUnchanged) {
  EfficiencyReport r;
  EXPECT_EQ(vectors::measure_coder_efficiency(encode(EntropyCoder::nary), r).code, StatusCode::unsupported_version);
  std::vector<uint8_t> s = encode(EntropyCoder::coder3);
  s.resize(s.size() - 3);
  EXPECT_EQ(vectors::measure_coder_efficiency(s, r).code, StatusCode::truncated);
  EXPECT_EQ(r.streams, 0u);
  EXPECT_EQ(r.total().regular_bins, 0u);
}

// The observer hooks behind the efficiency report, the trace and the stage dumps, on the software-only
// configurations too (the conformance suite holds coder2/3 streams only).
TEST(DecoderObserver, EveryConfigurationIsTracedWithNamedContextsAndUnchangedOutput) {
  for (EntropyCoder coder : {EntropyCoder::nary, EntropyCoder::coder1, EntropyCoder::coder2, EntropyCoder::coder3}) {
    SCOPED_TRACE(coder_name(coder));
    EncoderConfig cfg;
    cfg.coder = coder;
    cfg.segment_frames = 8;
    const AnimatedMesh m = test::synthetic_animation(12, 10, 10);  // a segment of 8 P frames and one of 1
    const std::vector<uint8_t> s = encode_animation(m, cfg).stream;
    vectors::TraceOptions o;
    o.bins = true;
    std::string text;
    ASSERT_TRUE(vectors::trace_stream(s, o, text).ok());
    EXPECT_EQ(text.find(" ?"), std::string::npos) << "a bin without a context name";
    EXPECT_NE(text.find("== segment 1:"), std::string::npos);
    if (coder == EntropyCoder::coder1) {
      for (const char* want : {"magnitude_planes[3]", "f_minus1[", "significant_coeff_flag[Rz][", "abs_level_minus1[Rx][",
                               "coeff_sign_flag[Ry][", "coder1.residual.magnitude", "coder1.motion.p_prefix"})
        EXPECT_NE(text.find(want), std::string::npos) << want;
    }
    std::vector<uint8_t> plain;
    ASSERT_TRUE(vectors::decode_output(s, plain).ok());
    const vectors::DecodeDump d = vectors::decode_with_dumps(s);
    ASSERT_TRUE(d.status.ok());
    EXPECT_EQ(d.output, plain);
  }
}

TEST(CoderEfficiency, TheCliPrintsTheTable) {
  const std::string path = testing::TempDir() + "famc_efficiency.famc";
  const std::vector<uint8_t> s = encode(EntropyCoder::coder3);
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fwrite(s.data(), 1, s.size(), f);
  std::fclose(f);
  const std::string out_path = path + ".txt";
  const std::string cmd = std::string(FAMC_CLI) + " efficiency " + path + " > " + out_path;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  FILE* o = std::fopen(out_path.c_str(), "rb");
  ASSERT_NE(o, nullptr);
  std::string text(1 << 16, '\0');
  text.resize(std::fread(text.data(), 1, text.size(), o));
  std::fclose(o);
  EXPECT_NE(text.find("| residual: levels |"), std::string::npos) << text;
  EXPECT_NE(text.find("**stream** (" + std::to_string(s.size()) + " bytes)"), std::string::npos) << text;
}

}  // namespace
}  // namespace famc
