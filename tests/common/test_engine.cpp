// The production CABAC engines against the literal reference transcription of H.264 clause 9.3, on
// millions of seeded random bins: byte-identical encoder output, and a decoder that agrees with the
// reference in every register after every bin.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "common/bin_script.h"
#include "common/reference_cabac.h"
#include "common/cabac_decoder.h"
#include "common/cabac_encoder.h"
#include "test_seed.h"

namespace famc {
namespace {

using test::BinKind;
using test::ScriptedBin;

std::vector<uint8_t> encode_production(const std::vector<ScriptedBin>& script) {
  std::vector<uint8_t> out;
  CabacWriter w(out);
  ContextModel ctx[test::kScriptContexts];
  for (auto& c : ctx) c = ContextModel::from_init(kEquiprobableInit);
  for (const auto& b : script) {
    switch (b.kind) {
      case BinKind::regular: w.encode_decision(ctx[b.ctx], b.bin); break;
      case BinKind::bypass: w.encode_bypass(b.bin); break;
      case BinKind::terminate: w.encode_terminate(b.bin); break;
    }
  }
  return out;
}

std::vector<uint8_t> encode_reference(const std::vector<ScriptedBin>& script) {
  reference::RefEncoder e;
  reference::RefContext ctx[test::kScriptContexts];
  for (auto& c : ctx) c = {0, 1};  // init value 64
  for (const auto& b : script) {
    switch (b.kind) {
      case BinKind::regular: e.EncodeDecision(ctx[b.ctx], b.bin); break;
      case BinKind::bypass: e.EncodeBypass(b.bin); break;
      case BinKind::terminate: e.EncodeTerminate(b.bin); break;
    }
  }
  return e.bytes();
}

struct Divergence {
  bool found = false;
  std::string report;
};

// Decodes `data` with both decoders in lockstep along `script`; reports the first bin at which any
// register, context or decoded value differs, or the decoded bin differs from the scripted one.
Divergence decode_lockstep(const std::vector<uint8_t>& data, const std::vector<ScriptedBin>& script) {
  MemoryByteSource src(data.data(), data.size());
  CabacDecoder dec(src);
  reference::RefDecoder ref(data);
  ContextModel ctx[test::kScriptContexts];
  reference::RefContext rctx[test::kScriptContexts];
  for (int i = 0; i < test::kScriptContexts; ++i) {
    ctx[i] = ContextModel::from_init(kEquiprobableInit);
    rctx[i] = {0, 1};
  }
  for (size_t i = 0; i < script.size(); ++i) {
    const ScriptedBin& b = script[i];
    int got = 0, want = 0;
    switch (b.kind) {
      case BinKind::regular:
        got = dec.decode_decision(ctx[b.ctx]);
        want = ref.DecodeDecision(rctx[b.ctx]);
        break;
      case BinKind::bypass:
        got = dec.decode_bypass();
        want = ref.DecodeBypass();
        break;
      case BinKind::terminate:
        got = dec.decode_terminate();
        want = ref.DecodeTerminate();
        break;
    }
    const CabacDecoderState st = dec.state();
    std::ostringstream diff;
    if (got != want) diff << " bin " << got << " vs " << want << ";";
    if (got != b.bin) diff << " bin " << got << " vs scripted " << int(b.bin) << ";";
    if (st.codIRange != ref.codIRange) diff << " codIRange " << st.codIRange << " vs " << ref.codIRange << ";";
    if (st.codIOffset != ref.codIOffset) diff << " codIOffset " << st.codIOffset << " vs " << ref.codIOffset << ";";
    if (st.bit_position != ref.bit_pos) diff << " bit position " << st.bit_position << " vs " << ref.bit_pos << ";";
    if (b.kind == BinKind::regular) {
      if (ctx[b.ctx].pStateIdx != rctx[b.ctx].pStateIdx)
        diff << " pStateIdx " << int(ctx[b.ctx].pStateIdx) << " vs " << rctx[b.ctx].pStateIdx << ";";
      if (ctx[b.ctx].valMPS != rctx[b.ctx].valMPS)
        diff << " valMPS " << int(ctx[b.ctx].valMPS) << " vs " << rctx[b.ctx].valMPS << ";";
    }
    if (!diff.str().empty()) {
      std::ostringstream r;
      r << "first divergence at bin " << i << " (kind " << int(b.kind) << ", ctx " << b.ctx
        << "), production vs reference:" << diff.str();
      return {true, r.str()};
    }
  }
  if (!dec.ok()) return {true, std::string("production decoder reported: ") + dec.status().message};
  if (ref.past_end) return {true, "reference decoder read past the end"};
  if (ref.bit_pos != dec.state().bit_position)
    return {true, "decoders stopped at different bit positions"};
  return {};
}

TEST(CabacEngine, WriterMatchesReferenceEncoderAndDecodersAgreeOnMillionsOfBins) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  const double bypass_shares[] = {0.0, 0.1, 0.5, 0.9};
  size_t total_bins = 0;
  for (int segment = 0; segment < 16; ++segment) {
    const auto script = test::make_bin_script(rng, 150000, bypass_shares[segment % 4]);
    total_bins += script.size();
    const auto prod = encode_production(script);
    const auto ref = encode_reference(script);
    ASSERT_EQ(prod.size(), ref.size()) << "segment " << segment << " " << test::seed_note(seed);
    for (size_t i = 0; i < prod.size(); ++i)
      ASSERT_EQ(prod[i], ref[i]) << "first differing byte " << i << " of segment " << segment << " "
                                 << test::seed_note(seed);
    const Divergence d = decode_lockstep(prod, script);
    ASSERT_FALSE(d.found) << "segment " << segment << ": " << d.report << " " << test::seed_note(seed);
  }
  EXPECT_GE(total_bins, 2000000u);
}

TEST(CabacEngine, SegmentEndsExactlyAtItsLastByte) {
  const uint64_t seed = test::test_seed(7);
  std::mt19937_64 rng(seed);
  for (int n : {0, 1, 2, 7, 100, 1000}) {
    const auto script = test::make_bin_script(rng, static_cast<size_t>(n), 0.3);
    auto data = encode_production(script);
    data.push_back(0xA5);  // the next segment's first byte must stay unread
    MemoryByteSource src(data.data(), data.size());
    CabacDecoder dec(src);
    ContextModel ctx[test::kScriptContexts];
    for (auto& c : ctx) c = ContextModel::from_init(kEquiprobableInit);
    for (const auto& b : script) {
      int got = b.kind == BinKind::regular  ? dec.decode_decision(ctx[b.ctx])
                : b.kind == BinKind::bypass ? dec.decode_bypass()
                                            : dec.decode_terminate();
      ASSERT_EQ(got, b.bin) << test::seed_note(seed);
    }
    dec.finish_segment();
    EXPECT_TRUE(dec.ok()) << dec.status().message;
    EXPECT_EQ(src.position(), data.size() - 1) << "n=" << n << " " << test::seed_note(seed);
  }
}

}  // namespace
}  // namespace famc
