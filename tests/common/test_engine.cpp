// The production CABAC engines against the literal reference transcription of H.264 clause 9.3, on
// millions of seeded random bins: byte-identical encoder output, and decoders (the golden decoder's
// fast engine and the reference engine, common/cabac_decoder_ref.h) that agree with the transcription
// in every register after every bin, and with each other on where damaged data ends.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "common/bin_script.h"
#include "common/reference_cabac.h"
#include "common/cabac_decoder.h"
#include "common/cabac_decoder_ref.h"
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

// The engine under test, on `data`: the fast engine on the bytes, the reference engine through a
// byte source.
struct FastEngine {
  explicit FastEngine(const std::vector<uint8_t>& data, size_t size) : dec(data.data(), size) {}
  uint64_t consumed_bytes() const { return dec.consumed_bytes(); }
  CabacDecoder dec;
};
struct ReferenceEngine {
  explicit ReferenceEngine(const std::vector<uint8_t>& data, size_t size) : src(data.data(), size), dec(src) {}
  uint64_t consumed_bytes() const { return src.position(); }
  MemoryByteSource src;
  CabacDecoderRef dec;
};

template <class E>
int decode_scripted(E& e, const ScriptedBin& b, ContextModel* ctx) {
  switch (b.kind) {
    case BinKind::regular: return e.dec.decode_decision(ctx[b.ctx]);
    case BinKind::bypass: return e.dec.decode_bypass();
    case BinKind::terminate: return e.dec.decode_terminate();
  }
  return -1;
}

// Decodes `data` with engine E and the transcription in lockstep along `script`; reports the first bin
// at which any register, context or decoded value differs, or the decoded bin differs from the
// scripted one.
template <class E>
Divergence decode_lockstep(const std::vector<uint8_t>& data, const std::vector<ScriptedBin>& script) {
  E e(data, data.size());
  reference::RefDecoder ref(data);
  ContextModel ctx[test::kScriptContexts];
  reference::RefContext rctx[test::kScriptContexts];
  for (int i = 0; i < test::kScriptContexts; ++i) {
    ctx[i] = ContextModel::from_init(kEquiprobableInit);
    rctx[i] = {0, 1};
  }
  for (size_t i = 0; i < script.size(); ++i) {
    const ScriptedBin& b = script[i];
    const int got = decode_scripted(e, b, ctx);
    int want = 0;
    switch (b.kind) {
      case BinKind::regular: want = ref.DecodeDecision(rctx[b.ctx]); break;
      case BinKind::bypass: want = ref.DecodeBypass(); break;
      case BinKind::terminate: want = ref.DecodeTerminate(); break;
    }
    const CabacDecoderState st = e.dec.state();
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
  if (!e.dec.ok()) return {true, std::string("production decoder reported: ") + e.dec.status().message};
  if (ref.past_end) return {true, "reference decoder read past the end"};
  if (ref.bit_pos != e.dec.state().bit_position)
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
    const Divergence fast = decode_lockstep<FastEngine>(prod, script);
    ASSERT_FALSE(fast.found) << "fast engine, segment " << segment << ": " << fast.report << " " << test::seed_note(seed);
    const Divergence reference = decode_lockstep<ReferenceEngine>(prod, script);
    ASSERT_FALSE(reference.found) << "reference engine, segment " << segment << ": " << reference.report << " "
                                  << test::seed_note(seed);
  }
  EXPECT_GE(total_bins, 2000000u);
}

// The consumed-byte count of docs/bitstream.md ("CABAC segment framing"): after the terminating bin
// and the alignment bits, exactly the segment's bytes, never the next segment's first byte (which
// the fast engine may have in its window: it is given it here).
template <class E>
void expect_segment_ends_at_its_last_byte(const char* engine) {
  const uint64_t seed = test::test_seed(7);
  std::mt19937_64 rng(seed);
  for (int n : {0, 1, 2, 7, 100, 1000}) {
    const auto script = test::make_bin_script(rng, static_cast<size_t>(n), 0.3);
    auto data = encode_production(script);
    data.push_back(0xA5);  // the next segment's first byte
    E e(data, data.size());
    ContextModel ctx[test::kScriptContexts];
    for (auto& c : ctx) c = ContextModel::from_init(kEquiprobableInit);
    for (const auto& b : script) ASSERT_EQ(decode_scripted(e, b, ctx), b.bin) << engine << " " << test::seed_note(seed);
    e.dec.finish_segment();
    EXPECT_TRUE(e.dec.ok()) << engine << ": " << e.dec.status().message;
    EXPECT_EQ(e.consumed_bytes(), data.size() - 1) << engine << " n=" << n << " " << test::seed_note(seed);
  }
}

TEST(CabacEngine, SegmentEndsExactlyAtItsLastByte) {
  expect_segment_ends_at_its_last_byte<FastEngine>("fast engine");
  expect_segment_ends_at_its_last_byte<ReferenceEngine>("reference engine");
}

// Damaged data: on every prefix of a segment and on random bytes, the fast engine and the reference
// engine decode the same bins with the same registers and report the end of the data (truncated) at
// the same bin; decoding goes on with zero bits, as in both. The engines are compared while
// codIOffset < codIRange, which the engine keeps from its start: only a corrupt first codIOffset or a
// terminating bin of 1 leaves it, and the golden decoder decodes no further bin after either.
TEST(CabacEngine, FastAndReferenceEnginesAgreeOnTruncatedAndRandomData) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  auto compare = [&](const std::vector<uint8_t>& data, size_t size, const std::vector<ScriptedBin>& script,
                     const std::string& what) {
    FastEngine fast(data, size);
    ReferenceEngine ref(data, size);
    ContextModel fctx[test::kScriptContexts], rctx[test::kScriptContexts];
    for (int i = 0; i < test::kScriptContexts; ++i) fctx[i] = rctx[i] = ContextModel::from_init(kEquiprobableInit);
    ASSERT_EQ(fast.dec.ok(), ref.dec.ok()) << what << " at the start " << test::seed_note(seed);
    for (size_t i = 0; i < script.size() && fast.dec.status().code != StatusCode::corrupt; ++i) {
      const int f = decode_scripted(fast, script[i], fctx);
      const int r = decode_scripted(ref, script[i], rctx);
      const CabacDecoderState fs = fast.dec.state(), rs = ref.dec.state();
      ASSERT_TRUE(f == r && fs.codIRange == rs.codIRange && fs.codIOffset == rs.codIOffset &&
                  fs.bit_position == rs.bit_position && fast.dec.status().code == ref.dec.status().code &&
                  fctx[script[i].ctx] == rctx[script[i].ctx])
          << what << ", bin " << i << ": fast (bin " << f << ", codIRange " << fs.codIRange << ", codIOffset "
          << fs.codIOffset << ", bit " << fs.bit_position << ", " << status_code_name(fast.dec.status().code)
          << ") vs reference (bin " << r << ", " << rs.codIRange << ", " << rs.codIOffset << ", bit "
          << rs.bit_position << ", " << status_code_name(ref.dec.status().code) << ") " << test::seed_note(seed);
      if (script[i].kind == BinKind::terminate && f == 1) break;
    }
  };
  const auto script = test::make_bin_script(rng, 4000, 0.3);
  const auto data = encode_production(script);
  for (size_t len = 0; len <= data.size(); ++len) compare(data, len, script, "prefix of " + std::to_string(len) + " bytes");
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint8_t> noise(rng() % 40);
    for (auto& b : noise) b = static_cast<uint8_t>(rng());
    compare(noise, noise.size(), test::make_bin_script(rng, 600, 0.4), "random bytes, trial " + std::to_string(trial));
  }
}

}  // namespace
}  // namespace famc
