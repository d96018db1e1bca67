// Process 1 of the famc HLS decoder: the CABAC arithmetic decoding engine and the syntax parser.
//
// Reads the byte stream, parses the stream header, the I mesh and skinning sections (into on-chip
// arrays where the later syntax needs them) and every segment, and emits the in-band command stream
// (famc_hls_tokens.h) to the inverse delta prediction: the stream-level data (header, vertex order,
// I-mesh positions, triangles, clusters, centres, neighbour lists, weights), each segment's header,
// and per DCT row its side information (p, f) and its non-zero coefficient residuals.
//
// Structure for HLS: one pipelined loop (see parser_process in famc_hls_top.h) whose body is step():
// at most one bin, at most one input byte and at most one output token per iteration. The syntax is
// a flat state machine (st) driving a binarization state machine (FL / UEGk, registers e_*); single
// bins are decoded directly. Every FIFO access is non-blocking: a step that needs a byte that has not
// arrived, or has a token the next FIFO cannot take, stalls without changing any state.
//
// Specification: docs/bitstream.md (syntax, checks and their order), docs/cabac.md (engine).
// The first error ends the stream: the parser emits the end token with the status and then only drains
// its input up to the end-of-stream marker, ready for the next stream.
#pragma once

#include "famc_hls_limits.h"
#include "famc_hls_probe.h"
#include "famc_hls_process.h"
#include "famc_hls_tables.h"
#include "famc_hls_tokens.h"
#include "famc_hls_types.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

#ifndef __SYNTHESIS__
struct ParserStats : ProcessStats {
  uint64_t bins_regular = 0, bins_bypass = 0, bins_terminate = 0, bytes = 0;
};
#endif

class Parser : public Process<Parser, Token, ParserStats> {
 public:
  // Syntax states.
  enum State : uint8_t {
    P_HDR, P_LEN, P_INIT, P_CTXINIT,
    P_IM_VOP, P_IM_CLEAR, P_IM_PERM, P_IM_POS, P_IM_TRI,
    P_SK_K, P_SK_SYM, P_SK_RUN, P_SK_FILL, P_SK_CTR, P_SK_NBC, P_SK_NBI, P_SK_K1, P_SK_ETA, P_SK_W, P_SK_CHK,
    P_SG_N, P_SG_L, P_SG_STEP, P_SG_LK, P_SG_L2, P_SG_EMIT,
    P_R_SKIP, P_R_P, P_R_DIM, P_R_SIGN, P_R_CBF, P_R_SIG, P_R_LAST, P_R_LEV, P_R_LSIGN,
    P_TERM, P_ALIGN, P_COUNT, P_TRAIL, P_FINISH, P_DRAIN
  };
  enum Section : uint8_t { SEC_IMESH = 0, SEC_SKIN = 1, SEC_SEG = 2 };

  // Prepares for a new stream (control registers only; the arrays are always written before read).
  void reset() {
    st = P_HDR;
    code = to_word(famc::StatusCode::ok);
    error = to_word(famc::ErrorId::ok);
    reset_output();
    eos_seen = false;
    drained = false;
    hdr_i = 0;
    cache = 0;
    cache_bits = 0;
#ifndef __SYNTHESIS__
    abs_bytes = 0;
#endif
  }

  // True once this stream's end token has been written and the input drained to its end marker.
  bool finished() const { return drained; }

  // The process's work in one iteration (Process::step): false = stalled on the input.
  template <class In>
  bool work(In& in) {
    if (!fsm(in)) return false;
    if (!ok() && st != P_FINISH && st != P_DRAIN) st = P_FINISH;
    return true;
  }

#ifndef __SYNTHESIS__
  uint64_t abs_bytes = 0;  // data bytes read from the stream (for the probe's bit positions)
#endif

 private:
#ifndef __SYNTHESIS__
  void probe_bin(unsigned kind, int ctx_local, unsigned sb, unsigned mb, unsigned sa, unsigned ma, unsigned bin) {
    if (!probe) return;
    ProbeBin e;
    e.kind = static_cast<uint8_t>(kind);
    const int base = sec == SEC_IMESH ? 0 : sec == SEC_SKIN ? 12 : 18;
    e.ctx = static_cast<int16_t>(ctx_local < 0 ? -1 : base + ctx_local);
    e.state_before = static_cast<uint8_t>(sb);
    e.mps_before = static_cast<uint8_t>(mb);
    e.state_after = static_cast<uint8_t>(sa);
    e.mps_after = static_cast<uint8_t>(ma);
    e.bin = static_cast<uint8_t>(bin);
    e.range = static_cast<uint16_t>(static_cast<unsigned>(range));
    e.offset = static_cast<uint16_t>(static_cast<unsigned>(offset));
    e.bit_position = abs_bytes * 8 - static_cast<unsigned>(cache_bits);
    probe->on_bin(e);
  }
#endif
  // ---- registers -------------------------------------------------------------------------------
  uint_t<6> st;
  uint_t<kStatusCodeBits> code;
  uint_t<kErrorIdBits> error;
  bool eos_seen, drained;

  // stream header
  uint_t<6> hdr_i;
  uint_t<5> G;
  uint_t<4> Qw;
  uint_t<3> fshift;
  uint_t<7> S;
  uint_t<32> V32, T32, F32;
  uint_t<kVertexCountBits> V;
  uint_t<kTriangleCountBits> T;
  uint_t<21> F;
  uint_t<5> vbits;  // index_bits(V)

  // section framing
  uint_t<2> sec;
  uint_t<3> len_i;
  uint_t<32> sec_limit, sec_pos;

  // arithmetic decoding engine
  uint_t<9> range, offset;
  uint_t<16> cache;
  uint_t<5> cache_bits;
  uint_t<7> ctx[kNumContexts];  // (pStateIdx << 1) | valMPS
  uint_t<9> ctx_i, ctx_n;

  // binarization state machine
  enum ElemKind : uint8_t { EK_FL = 0, EK_UEG = 1 };
  enum UegPhase : uint8_t { PH_TU = 0, PH_EGP = 1, PH_EGS = 2, PH_SIGN = 3 };
  uint_t<1> e_kind;
  bool e_byp;
  uint_t<9> e_c0, e_c1;
  uint_t<5> e_m, e_i;
  uint_t<24> e_fl;
  uint_t<2> e_ph;
  uint_t<5> e_ucoff, e_tu;
  uint_t<4> e_k;
  uint_t<6> e_kk, e_j;
  bool e_sgn;
  uint_t<32> e_base;
  uint_t<31> e_suf;
  uint_t<31> e_mag;
  bool e_done;
  int_t<32> e_val;

  // I mesh
  bool vop;
  uint_t<kVertexCountBits> c;
  uint_t<2> axis;
  uint_t<16> prev[3], pos[3];
  uint_t<kTriangleCountBits> t;
  int_t<32> d[3];
  uint_t<kVertexBits> prev0;
  bool seen[kMaxVertices];

  // skinning
  uint_t<kClusterCountBits> K;
  uint_t<3> kbits;
  uint_t<kClusterBits> sym;
  uint_t<kVertexCountBits> vi, fill_left;
  uint_t<kClusterCountBits> k;
  uint_t<4> nbn, nbi;
  int_t<8> nb_last;
  uint_t<16> ctr[3];
  uint_t<kWeightCountBits> W, wi;
  uint_t<4> plane;
  uint_t<16> wsum;
  uint_t<kClusterBits> cluster[kMaxVertices];
  bool eta[kMaxVertices];
  uint_t<4> nnb[kMaxClusters];
  uint_t<13> wl[kMaxWeights];

  // segment
  uint_t<22> frames_done;
  uint_t<7> n;
  uint_t<3> log2N;
  uint_t<7> N, fmax;
  uint_t<2> si, li;
  uint_t<24> step_q[3];
  uint_t<4> lk[4];
  bool two[4];

  // DCT rows
  uint_t<2> arr;
  uint_t<9> cbase;
  uint_t<4> param;
  uint_t<kClusterCountBits> clus;
  uint_t<kVertexCountBits> vtx;
  uint_t<6> p_prev[4], rsat[4];
  uint_t<7> f_pred[4];
  uint_t<6> p;
  uint_t<7> f;
  uint_t<12> delta;
  uint_t<7> kpos, ns;
  uint_t<6> jlev;
  uint_t<18> lmag;
  uint_t<6> sig_pos[kMaxDct];

  // ---- helpers -----------------------------------------------------------------------------------
  bool ok() const { return code == to_word(famc::StatusCode::ok); }
  void fail(famc::ErrorId e) {  // the first error of the stream is kept
    if (ok()) {
      code = to_word(famc::error_status(e));
      error = to_word(e);
    }
  }
  famc::ErrorId truncated_error() const {
    return sec == SEC_IMESH ? famc::ErrorId::imesh_truncated : sec == SEC_SKIN ? famc::ErrorId::skinning_truncated : famc::ErrorId::segment_truncated;
  }
  static unsigned index_bits(uint64_t x) {  // ceil(log2(x)), x >= 1
    unsigned b = 0;
  index_bits_loop:
    for (unsigned i = 0; i < 16; ++i) {
#pragma HLS UNROLL
      if ((uint64_t{1} << i) < x) b = i + 1;
    }
    return b;
  }
  static unsigned renorm_shift(unsigned r) {  // shift bringing r (2..510) to 256..510; 0 if r >= 256
    unsigned s = 0;
  renorm_loop:
    for (unsigned i = 0; i < 8; ++i) {
#pragma HLS UNROLL
      if (r < (256u >> i)) s = i + 1;
    }
    return s;
  }

  // Raw byte (header, byte counts, trailing check): false = stall. got_eos: no byte, data ended.
  template <class In>
  bool raw_read(In& in, unsigned& byte, bool& got_eos) {
    got_eos = false;
    byte = 0;
    if (eos_seen) {
      got_eos = true;
      return true;
    }
    if (in.empty()) return false;
    const InByte b = in.read();
    if (b.eos) {
      eos_seen = true;
      got_eos = true;
    } else {
      byte = static_cast<unsigned>(b.data);
#ifndef __SYNTHESIS__
      ++abs_bytes;
#endif
    }
    return true;
  }

  // One more byte of the current section into the bit cache; false = stall. Past the byte count or
  // the data: zero bits and `truncated` (sticky).
  template <class In>
  bool fetch(In& in) {
    unsigned byte = 0;
    if (sec_pos >= sec_limit) {
      fail(truncated_error());
    } else {
      bool got_eos = false;
      if (!raw_read(in, byte, got_eos)) return false;
      if (got_eos) {
        fail(truncated_error());
      } else {
        sec_pos = sec_pos + 1;
#ifndef __SYNTHESIS__
        ++stats.bytes;
#endif
      }
    }
    cache = (to_u64(cache) << 8) | byte;
    cache_bits = cache_bits + 8;
    return true;
  }
  unsigned take(unsigned nbits) {  // nbits <= cache_bits, nbits <= 9
    const unsigned left = static_cast<unsigned>(cache_bits) - nbits;
    const uint64_t cv = to_u64(cache);
    const unsigned bits = static_cast<unsigned>((cv >> left) & ((1u << nbits) - 1));
    cache = cv & ((uint64_t{1} << left) - 1);
    cache_bits = left;
    return bits;
  }

  // DecodeDecision (H.264 9.3.3.2.1) on context ci.
  template <class In>
  bool bin_dec(unsigned ci, In& in, unsigned& bin) {
    const unsigned s = static_cast<unsigned>(ctx[ci]);
    unsigned pst = s >> 1, mps = s & 1;
#ifndef __SYNTHESIS__
    const unsigned pst0 = pst, mps0 = mps;
#endif
    const unsigned r = static_cast<unsigned>(range);
    const unsigned q = (r >> 6) & 3;
    const unsigned lps = kRangeLps[pst][q];
    const unsigned rmps = r - lps;
    const unsigned off = static_cast<unsigned>(offset);
    unsigned nr, noff, b;
    if (off >= rmps) {
      b = mps ^ 1u;
      noff = off - rmps;
      nr = lps;
    } else {
      b = mps;
      noff = off;
      nr = rmps;
    }
    const unsigned sh = renorm_shift(nr);
    if (sh > static_cast<unsigned>(cache_bits) && !fetch(in)) return false;
    const unsigned bits = take(sh);
    range = nr << sh;
    offset = (noff << sh) | bits;
    if (b != mps) {
      if (pst == 0) mps ^= 1u;
      pst = kTransLps[pst];
    } else {
      pst = kTransMps[pst];
    }
    ctx[ci] = (pst << 1) | mps;
    bin = b;
#ifndef __SYNTHESIS__
    ++stats.bins_regular;
    probe_bin(0, static_cast<int>(ci), pst0, mps0, pst, mps, b);
#endif
    return true;
  }
  // DecodeBypass (9.3.3.2.3).
  template <class In>
  bool bin_byp(In& in, unsigned& bin) {
    if (cache_bits == 0 && !fetch(in)) return false;
    unsigned off = (static_cast<unsigned>(offset) << 1) | take(1);
    const unsigned r = static_cast<unsigned>(range);
    bin = 0;
    if (off >= r) {
      bin = 1;
      off -= r;
    }
    offset = off;
#ifndef __SYNTHESIS__
    ++stats.bins_bypass;
    probe_bin(1, -1, 0, 0, 0, 0, bin);
#endif
    return true;
  }
  // DecodeTerminate (9.3.3.2.2.3): no renormalisation after a 1.
  template <class In>
  bool bin_term(In& in, unsigned& bin) {
    const unsigned nr = static_cast<unsigned>(range) - 2;
    const unsigned off = static_cast<unsigned>(offset);
    if (off >= nr) {
      range = nr;
      bin = 1;
    } else {
      if (nr < 256) {
        if (cache_bits == 0 && !fetch(in)) return false;
        range = nr << 1;
        offset = (off << 1) | take(1);
      } else {
        range = nr;
      }
      bin = 0;
    }
#ifndef __SYNTHESIS__
    ++stats.bins_terminate;
    probe_bin(2, -1, 0, 0, 0, 0, bin);
#endif
    return true;
  }

  // ---- binarizations ---------------------------------------------------------------------------
  void start_fl(unsigned m, bool byp, unsigned ctx0) {
    e_kind = EK_FL;
    e_m = m;
    e_i = 0;
    e_fl = 0;
    e_byp = byp;
    e_c0 = ctx0;
  }
  void start_ueg(unsigned korder, unsigned ucoff, unsigned ctx0, unsigned ctx1, bool is_signed) {
    e_kind = EK_UEG;
    e_k = korder;
    e_ucoff = ucoff;
    e_c0 = ctx0;
    e_c1 = ctx1;
    e_sgn = is_signed;
    e_ph = PH_TU;
    e_tu = 0;
  }
  void finish_mag(uint64_t m) {
    if (m >= (uint64_t{1} << 31)) {
      fail(famc::ErrorId::ueg_magnitude);
      e_done = true;
      return;
    }
    e_mag = m;
    if (e_sgn && m != 0) {
      e_ph = PH_SIGN;
    } else {
      e_val = static_cast<int64_t>(m);
      e_done = true;
    }
  }
  // One bin of the current element (FL: LSB first; UEGk: TU prefix, EGk suffix, sign).
  template <class In>
  bool elem_step(In& in) {
    e_done = false;
    unsigned b = 0;
    if (e_kind == EK_FL) {
      if (e_i == e_m) {  // FL(0): no bin
        e_val = 0;
        e_done = true;
        return true;
      }
      if (e_byp ? !bin_byp(in, b) : !bin_dec(static_cast<unsigned>(e_c0), in, b)) return false;
      e_fl = to_u64(e_fl) | (uint64_t{b} << static_cast<unsigned>(e_i));
      e_i = e_i + 1;
      if (e_i == e_m) {
        e_val = static_cast<int64_t>(to_u64(e_fl));
        e_done = true;
      }
      return true;
    }
    switch (static_cast<unsigned>(e_ph)) {
      case PH_TU: {
        const unsigned ci = e_tu == 0 ? static_cast<unsigned>(e_c0) : static_cast<unsigned>(e_c1);
        if (!bin_dec(ci, in, b)) return false;
        if (b) {
          e_tu = e_tu + 1;
          if (e_tu == e_ucoff) {
            e_ph = PH_EGP;
            e_kk = e_k;
            e_base = 0;
          }
        } else {
          finish_mag(to_u64(e_tu));
        }
        break;
      }
      case PH_EGP: {
        if (!bin_byp(in, b)) return false;
        if (b) {
          e_base = to_u64(e_base) + (uint64_t{1} << static_cast<unsigned>(e_kk));
          e_kk = e_kk + 1;
          if (e_kk == 32) {
            fail(famc::ErrorId::eg_prefix);
            e_done = true;
          }
        } else if (e_kk == 0) {
          finish_mag(to_u64(e_ucoff) + to_u64(e_base));
        } else {
          e_ph = PH_EGS;
          e_j = e_kk;
          e_suf = 0;
        }
        break;
      }
      case PH_EGS: {
        if (!bin_byp(in, b)) return false;
        e_suf = (to_u64(e_suf) << 1) | b;
        e_j = e_j - 1;
        if (e_j == 0) finish_mag(to_u64(e_ucoff) + to_u64(e_base) + to_u64(e_suf));
        break;
      }
      default: {  // PH_SIGN
        if (!bin_byp(in, b)) return false;
        const int64_t m = static_cast<int64_t>(to_u64(e_mag));
        e_val = b ? -m : m;
        e_done = true;
        break;
      }
    }
    return true;
  }

  // ---- section framing ---------------------------------------------------------------------------
  void open_section(unsigned which) {
    sec = which;
    len_i = 0;
    sec_limit = 0;
    st = P_LEN;
  }
  void section_payload_start() {
    if (sec == SEC_IMESH) {
      st = P_IM_VOP;
    } else if (sec == SEC_SKIN) {
      start_fl(6, true, 0);
      st = P_SK_K;
    } else {
      start_fl(6, true, 0);
      st = P_SG_N;
    }
  }
  void next_section() {
    if (sec == SEC_IMESH) {
      open_section(SEC_SKIN);
    } else {
      if (sec == SEC_SEG) frames_done = to_u64(frames_done) + to_u64(S);
      if (frames_done < F)
        open_section(SEC_SEG);
      else
        st = P_TRAIL;
    }
  }

  // ---- stream header -----------------------------------------------------------------------------
  void header_byte(unsigned i, unsigned b) {
    static const uint8_t kMagicBytes[4] = {'F', 'A', 'M', 'C'};
    if (i < 4) {
      if (b != kMagicBytes[i]) fail(famc::ErrorId::bad_magic);
      return;
    }
    // Like the C model, only the magic is checked as it arrives; the other fields once all 40 bytes are
    // in (header_checks), so that a truncated header is reported as truncated.
    if (i == 4) raw_version = b;
    if (i == 5) raw_coder = b;
    if (i == 10 || i == 11) raw_reserved = raw_reserved | b;
    if (i == 6) raw_g = b;
    if (i == 7) raw_qw = b;
    if (i == 8) raw_b = b;
    if (i == 9) raw_s = b;
    if (i >= 12 && i < 16) V32 = to_u64(V32) | (uint64_t{b} << (8 * (i - 12)));
    if (i >= 16 && i < 20) T32 = to_u64(T32) | (uint64_t{b} << (8 * (i - 16)));
    if (i >= 20 && i < 24) F32 = to_u64(F32) | (uint64_t{b} << (8 * (i - 20)));
  }
  void header_checks() {  // docs/bitstream.md: version, coder, reserved, G, Qw, b, S, V, T, F, the hardware profile
    if (raw_version != 1) return fail(famc::ErrorId::version);
    if (raw_coder > 3) return fail(famc::ErrorId::entropy_coder);
    if (raw_coder < 2) return fail(famc::ErrorId::hw_entropy_coder);  // nary and coder1: C model only
    if (raw_reserved != 0) return fail(famc::ErrorId::reserved_bits);
    if (raw_g < v1::kMinGridBits || raw_g > v1::kMaxGridBits) return fail(famc::ErrorId::grid_bits);
    if (raw_qw < v1::kMinWeightBits || raw_qw > v1::kMaxWeightBits) return fail(famc::ErrorId::weight_bits);
    if (raw_b > v1::kMaxFShift) return fail(famc::ErrorId::f_shift);
    if (raw_s < 1 || raw_s > v1::kMaxSegmentFrames) return fail(famc::ErrorId::segment_frames);
    if (V32 < 1 || V32 > v1::kMaxVertices) return fail(famc::ErrorId::num_vertices);
    if (T32 > v1::kMaxTriangles) return fail(famc::ErrorId::num_triangles);
    if (F32 > v1::kMaxFrames) return fail(famc::ErrorId::num_p_frames);
    if (V32 > kMaxVertices) return fail(famc::ErrorId::hw_num_vertices);
    if (T32 > kMaxTriangles) return fail(famc::ErrorId::hw_num_triangles);
    G = raw_g;
    Qw = raw_qw;
    fshift = raw_b;
    S = raw_s;
    V = to_u64(V32);
    T = to_u64(T32);
    F = to_u64(F32);
    vbits = index_bits(to_u64(V));
  }
  uint_t<8> raw_version, raw_coder, raw_reserved, raw_g, raw_qw, raw_b, raw_s;

  // ---- DCT rows ----------------------------------------------------------------------------------
  void start_row() {
    cbase = arr == 0 ? 0 : kDctCtxPerSet;
    st = P_R_SKIP;
  }
  void start_level() {
    const unsigned cb = static_cast<unsigned>(cbase);
    const unsigned a = static_cast<unsigned>(arr);
    start_ueg(static_cast<unsigned>(lk[a]), 16, cb + 134, two[a] ? cb + 135 : cb + 134, false);
    st = P_R_LEV;
  }
  void begin_levels() {  // the significance map is complete: send the row's side information
    emit(row_token(to_u64(arr), to_u64(p), to_u64(f), to_u64(ns)));
    jlev = to_u64(ns) - 1;
    start_level();
  }
  void sig_advance() {  // next frequency index of the significance map
    kpos = kpos + 1;
    if (to_u64(kpos) + 1 == to_u64(N)) {  // reached N - 1 without a last flag: inferred significant
      sig_pos[to_u64(ns)] = to_u64(N) - 1;
      ns = ns + 1;
      begin_levels();
    } else {
      st = P_R_SIG;
    }
  }
  void row_done() {
    const unsigned a = static_cast<unsigned>(arr);
    p_prev[a] = p;
    if (rsat[a] < kMaxDeltaOffset) rsat[a] = rsat[a] + 1;
    if (a == 0) {
      clus = clus + 1;
      if (clus == K) {
        clus = 0;
        param = param + 1;
        if (param == kAffineParams) {
          arr = 1;
          vtx = 0;
        }
      }
    } else {
      if (a == 3) {
        arr = 1;
        vtx = vtx + 1;
        if (vtx == V) {
          st = P_TERM;
          return;
        }
      } else {
        arr = a + 1;
      }
    }
    start_row();
  }

  // ---- the syntax state machine: false = stall ----------------------------------------------------
  template <class In>
  bool fsm(In& in) {
    unsigned b = 0;
    bool got_eos = false;
    const unsigned state = static_cast<unsigned>(st);
    // States that decode a multi-bin element run its bin first; the value is consumed below.
    const bool elem_state = state == P_IM_PERM || state == P_IM_POS || state == P_IM_TRI || state == P_SK_K ||
                            state == P_SK_SYM || state == P_SK_RUN || state == P_SK_CTR || state == P_SK_NBC ||
                            state == P_SK_NBI || state == P_SG_N || state == P_SG_L || state == P_SG_STEP ||
                            state == P_SG_LK || state == P_R_P || state == P_R_DIM || state == P_R_LEV;
    if (elem_state) {
      if (!elem_step(in)) return false;
      if (!e_done || !ok()) return true;
    }
    const int64_t val = static_cast<int64_t>(e_val);
    switch (state) {
      // ---- stream header and section framing ----
      case P_HDR: {
        if (!raw_read(in, b, got_eos)) return false;
        if (got_eos) {
          fail(hdr_i < 4 ? famc::ErrorId::short_magic : famc::ErrorId::header_truncated);
          break;
        }
        if (hdr_i == 0) {
          V32 = 0;
          T32 = 0;
          F32 = 0;
          raw_reserved = 0;
          frames_done = 0;
        }
        header_byte(static_cast<unsigned>(hdr_i), b);
        hdr_i = hdr_i + 1;
        if (ok() && hdr_i == 40) {
          header_checks();
          if (ok()) {
            emit(stream_hdr_token(to_u64(G), to_u64(V), to_u64(Qw), to_u64(fshift), to_u64(F), to_u64(T)));
            open_section(SEC_IMESH);
          }
        }
        break;
      }
      case P_LEN: {
        if (!raw_read(in, b, got_eos)) return false;
        if (got_eos) {
          fail(truncated_error());
          break;
        }
        sec_limit = to_u64(sec_limit) | (uint64_t{b} << (8 * static_cast<unsigned>(len_i)));
        len_i = len_i + 1;
        if (len_i == 4) {
          sec_pos = 0;
          cache = 0;
          cache_bits = 0;
          st = P_INIT;
        }
        break;
      }
      case P_INIT: {  // codIRange = 510, codIOffset = the first 9 bits
        if (cache_bits < 9) {
          if (!fetch(in)) return false;
          if (cache_bits < 9) break;
        }
        range = 510;
        offset = take(9);
        if (offset >= 510) fail(famc::ErrorId::init_offset);
        ctx_i = 0;
        ctx_n = sec == SEC_IMESH ? 12 : sec == SEC_SKIN ? 6 : kNumContexts;
        st = P_CTXINIT;
        break;
      }
      case P_CTXINIT: {  // every context from preCtxState 64: pStateIdx 0, valMPS 1
        ctx[to_u64(ctx_i)] = 1;
        ctx_i = ctx_i + 1;
        if (ctx_i == ctx_n) section_payload_start();
        break;
      }
      case P_TERM: {
        if (!bin_term(in, b)) return false;
        if (b != 1) fail(famc::ErrorId::terminate);
        st = P_ALIGN;
        break;
      }
      case P_ALIGN: {  // the rest of the byte must be zero (no byte is read)
        if (take(static_cast<unsigned>(cache_bits)) != 0) fail(famc::ErrorId::alignment);
        st = P_COUNT;
        break;
      }
      case P_COUNT: {
        if (sec_pos != sec_limit) {
          fail(famc::ErrorId::byte_count);
          break;
        }
        next_section();
        break;
      }
      case P_TRAIL: {
        if (!raw_read(in, b, got_eos)) return false;
        if (!got_eos) fail(famc::ErrorId::trailing_bytes);
        st = P_FINISH;
        break;
      }
      case P_FINISH: {
        emit(end_token(to_u64(code), to_u64(error), famc::ProcessId::parser));
        st = P_DRAIN;
        break;
      }
      case P_DRAIN: {  // discard the rest of this stream, up to its end marker
        if (!eos_seen && !raw_read(in, b, got_eos)) return false;
        if (eos_seen) drained = true;
        break;
      }

      // ---- I mesh section ----
      case P_IM_VOP: {
        if (!bin_byp(in, b)) return false;
        vop = b;
        emit(order_token(b));
        c = 0;
        if (vop) {
          st = P_IM_CLEAR;
        } else {
          axis = 0;
          prev[0] = prev[1] = prev[2] = 0;
          start_ueg(3, 16, 0, 1, true);
          st = P_IM_POS;
        }
        break;
      }
      case P_IM_CLEAR: {
        seen[to_u64(c)] = false;
        c = c + 1;
        if (c == V) {
          c = 0;
          start_fl(static_cast<unsigned>(vbits), true, 0);
          st = P_IM_PERM;
        }
        break;
      }
      case P_IM_PERM: {
        const uint64_t o = static_cast<uint64_t>(val);
        if (o >= to_u64(V) || seen[o]) {
          fail(famc::ErrorId::vertex_order);
          break;
        }
        seen[o] = true;
        emit(perm_token(to_u64(c), val));
        c = c + 1;
        if (c == V) {
          c = 0;
          axis = 0;
          prev[0] = prev[1] = prev[2] = 0;
          start_ueg(3, 16, 0, 1, true);
          st = P_IM_POS;
        } else {
          start_fl(static_cast<unsigned>(vbits), true, 0);
        }
        break;
      }
      case P_IM_POS: {
        const unsigned a = static_cast<unsigned>(axis);
        const int_t<34> vw = static_cast<int64_t>(to_u64(prev[a])) + val;  // 33-bit signed before the check
        const int64_t v = static_cast<int64_t>(vw);
        if (v < 0 || v > (int64_t{1} << static_cast<unsigned>(G)) - 1) {
          fail(famc::ErrorId::position_range);
          break;
        }
        prev[a] = static_cast<uint64_t>(v);
        pos[a] = static_cast<uint64_t>(v);
        if (a == 2) {
          emit(x0_token(to_u64(c), to_u64(pos[0]), to_u64(pos[1]), to_u64(pos[2])));
          axis = 0;
          c = c + 1;
          if (c == V) {
            t = 0;
            if (T == 0) {
              st = P_TERM;
            } else {
              prev0 = 0;
              start_ueg(1, 16, 6, 7, true);
              st = P_IM_TRI;
            }
          } else {
            start_ueg(3, 16, 0, 1, true);
          }
        } else {
          axis = a + 1;
          start_ueg(3, 16, 2 * (a + 1), 2 * (a + 1) + 1, true);
        }
        break;
      }
      case P_IM_TRI: {
        const unsigned corner = static_cast<unsigned>(axis);
        d[corner] = val;
        if (corner < 2) {
          axis = corner + 1;
          start_ueg(1, 16, 6 + 2 * (corner + 1), 7 + 2 * (corner + 1), true);
          break;
        }
        // all three deltas decoded: form the indices, then check them in order
        const int_t<34> i0w = static_cast<int64_t>(to_u64(prev0)) + static_cast<int64_t>(d[0]);
        const int_t<35> i1w = static_cast<int64_t>(i0w) + static_cast<int64_t>(d[1]);
        const int_t<35> i2w = static_cast<int64_t>(i0w) + static_cast<int64_t>(d[2]);
        const int64_t i0 = static_cast<int64_t>(i0w), i1 = static_cast<int64_t>(i1w), i2 = static_cast<int64_t>(i2w);
        const int64_t vmax = static_cast<int64_t>(to_u64(V));
        if (i0 < 0 || i0 >= vmax || i1 < 0 || i1 >= vmax || i2 < 0 || i2 >= vmax) {
          fail(famc::ErrorId::triangle_index);
          break;
        }
        emit(tri_token(to_u64(t), i0, i1, i2));
        prev0 = static_cast<uint64_t>(i0);
        axis = 0;
        t = t + 1;
        if (t == T) {
          st = P_TERM;
        } else {
          start_ueg(1, 16, 6, 7, true);
        }
        break;
      }

      // ---- skinning section ----
      case P_SK_K: {
        K = static_cast<uint64_t>(val) + 1;
        kbits = index_bits(to_u64(K));
        emit(skin_k_token(to_u64(K)));
        if (K > 1) {
          vi = 0;
          start_fl(static_cast<unsigned>(kbits), false, 0);
          st = P_SK_SYM;
        } else {
          k = 0;
          axis = 0;
          start_fl(static_cast<unsigned>(G), true, 0);
          st = P_SK_CTR;
        }
        break;
      }
      case P_SK_SYM: {
        sym = static_cast<uint64_t>(val);
        start_ueg(0, 14, 1, 1, false);
        st = P_SK_RUN;
        break;
      }
      case P_SK_RUN: {  // checked after the pair's run is decoded
        if (to_u64(sym) > to_u64(K) - 1) {
          fail(famc::ErrorId::partition_symbol);
          break;
        }
        if (static_cast<uint64_t>(val) >= to_u64(V) - to_u64(vi)) {
          fail(famc::ErrorId::partition_run);
          break;
        }
        fill_left = static_cast<uint64_t>(val) + 1;
        st = P_SK_FILL;
        break;
      }
      case P_SK_FILL: {
        cluster[to_u64(vi)] = sym;
        vi = vi + 1;
        fill_left = fill_left - 1;
        if (fill_left == 0) {
          if (vi == V) {
            k = 0;
            axis = 0;
            start_fl(static_cast<unsigned>(G), true, 0);
            st = P_SK_CTR;
          } else {
            start_fl(static_cast<unsigned>(kbits), false, 0);
            st = P_SK_SYM;
          }
        }
        break;
      }
      case P_SK_CTR: {
        const unsigned a = static_cast<unsigned>(axis);
        ctr[a] = static_cast<uint64_t>(val);
        if (a < 2) {
          axis = a + 1;
          start_fl(static_cast<unsigned>(G), true, 0);
          break;
        }
        emit(centre_token(to_u64(k), to_u64(ctr[0]), to_u64(ctr[1]), to_u64(ctr[2])));
        axis = 0;
        k = k + 1;
        if (k == K) {
          k = 0;
          if (K > 1) {
            start_ueg(0, 8, 2, 2, false);
            st = P_SK_NBC;
          } else {
            st = P_SK_K1;
          }
        } else {
          start_fl(static_cast<unsigned>(G), true, 0);
        }
        break;
      }
      case P_SK_NBC: {
        const uint64_t nn = static_cast<uint64_t>(val);
        if (nn > kMaxNeighbours || nn >= to_u64(K)) {
          fail(famc::ErrorId::num_neighbours);
          break;
        }
        nbn = nn;
        nnb[to_u64(k)] = nn;
        emit(nb_count_token(to_u64(k), nn));
        nbi = 0;
        nb_last = -1;
        if (nn > 0) {
          start_fl(static_cast<unsigned>(kbits), false, 3);
          st = P_SK_NBI;
        } else {
          next_cluster_list();
        }
        break;
      }
      case P_SK_NBI: {
        const int64_t j = val;
        if (j >= static_cast<int64_t>(to_u64(K)) || j == static_cast<int64_t>(to_u64(k)) ||
            j <= static_cast<int64_t>(nb_last)) {
          fail(famc::ErrorId::neighbour_index);
          break;
        }
        emit(nb_token(to_u64(nbi), to_u64(k), j));
        nb_last = j;
        nbi = nbi + 1;
        if (nbi == nbn)
          next_cluster_list();
        else
          start_fl(static_cast<unsigned>(kbits), false, 3);
        break;
      }
      case P_SK_K1: {  // K = 1: one cluster without neighbours
        nnb[0] = 0;
        emit(nb_count_token(0, 0));
        vi = 0;
        W = 0;
        st = P_SK_ETA;
        break;
      }
      case P_SK_ETA: {
        if (K == 1) {  // no cluster has neighbours: no eta is coded
          begin_weights();
          break;
        }
        const uint64_t v = to_u64(vi);
        const unsigned nb = static_cast<unsigned>(nnb[to_u64(cluster[v])]);
        if (nb > 0) {
          if (!bin_dec(4, in, b)) return false;
          eta[v] = b;
          if (b) W = to_u64(W) + nb;
        } else {
          eta[v] = false;
        }
        vi = vi + 1;
        if (vi == V) begin_weights();
        break;
      }
      case P_SK_W: {  // bit planes, MSB plane first, all W values of a plane before the next
        if (!bin_dec(5, in, b)) return false;
        const uint64_t i = to_u64(wi);
        const unsigned pl = static_cast<unsigned>(plane);
        const uint64_t old = pl == static_cast<unsigned>(Qw) ? 0 : to_u64(wl[i]);
        wl[i] = old | (uint64_t{b} << pl);
        wi = wi + 1;
        if (wi == W) {
          wi = 0;
          if (pl == 0)
            begin_check();
          else
            plane = pl - 1;
        }
        break;
      }
      case P_SK_CHK: {  // per vertex: its weights, the sum check, its own weight
        const uint64_t v = to_u64(vi);
        const uint64_t cl = K > 1 ? to_u64(cluster[v]) : 0;
        const bool e = K > 1 && eta[v];
        const unsigned nb = e ? static_cast<unsigned>(nnb[cl]) : 0;
        const uint64_t total = uint64_t{1} << static_cast<unsigned>(Qw);
        if (to_u64(nbi) < nb) {
          const uint64_t w = to_u64(wl[to_u64(wi)]);
          wsum = to_u64(wsum) + w;
          emit(weight_token(w));
          nbi = nbi + 1;
          wi = wi + 1;
          break;
        }
        if (e && to_u64(wsum) > total) {
          fail(famc::ErrorId::weight_sum);
          break;
        }
        emit(vtx_skin_token(cl, v, e ? 1 : 0, total - to_u64(wsum)));
        nbi = 0;
        wsum = 0;
        vi = vi + 1;
        if (vi == V) st = P_TERM;
        break;
      }

      // ---- segment header ----
      case P_SG_N: {
        n = static_cast<uint64_t>(val) + 1;
        start_fl(3, true, 0);
        st = P_SG_L;
        break;
      }
      case P_SG_L: {
        log2N = static_cast<uint64_t>(val);
        const uint64_t rest = to_u64(F) - to_u64(frames_done);
        const uint64_t expected = rest < to_u64(S) ? rest : to_u64(S);
        if (to_u64(n) != expected || val > kMaxLog2Dct || (int64_t{1} << val) < static_cast<int64_t>(to_u64(n))) {
          fail(famc::ErrorId::segment_frame_count);
          break;
        }
        N = uint64_t{1} << val;
        fmax = 1 + (((to_u64(N) - 1) >> static_cast<unsigned>(fshift)) << static_cast<unsigned>(fshift));
        si = 0;
        start_fl(24, true, 0);
        st = P_SG_STEP;
        break;
      }
      case P_SG_STEP: {
        step_q[to_u64(si)] = static_cast<uint64_t>(val);
        if (val == 0) {
          fail(famc::ErrorId::step_zero);
          break;
        }
        if (si == 2) {
          li = 0;
          start_fl(3, true, 0);
          st = P_SG_LK;
        } else {
          si = si + 1;
          start_fl(24, true, 0);
        }
        break;
      }
      case P_SG_LK: {
        lk[to_u64(li)] = static_cast<uint64_t>(val) + 1;
        st = P_SG_L2;
        break;
      }
      case P_SG_L2: {
        if (!bin_byp(in, b)) return false;
        two[to_u64(li)] = b;
        if (li == 3) {
          st = P_SG_EMIT;
        } else {
          li = li + 1;
          start_fl(3, true, 0);
          st = P_SG_LK;
        }
        break;
      }
      case P_SG_EMIT: {
        emit(seg_hdr_token(to_u64(log2N), to_u64(frames_done) + 1, to_u64(n), to_u64(step_q[0]), to_u64(step_q[1]),
                           to_u64(step_q[2])));
      seg_array_reset:
        for (unsigned a = 0; a < 4; ++a) {
#pragma HLS UNROLL
          p_prev[a] = 0;
          f_pred[a] = fmax;
          rsat[a] = 0;
        }
        arr = 0;
        param = 0;
        clus = 0;
        vtx = 0;
        start_row();
        break;
      }

      // ---- DCT row ----
      case P_R_SKIP: {
        if (!bin_dec(static_cast<unsigned>(cbase), in, b)) return false;
        const unsigned a = static_cast<unsigned>(arr);
        if (b) {
          p = p_prev[a];
          f = f_pred[a];
          st = P_R_CBF;
        } else {
          start_ueg(0, 16, static_cast<unsigned>(cbase) + 1, static_cast<unsigned>(cbase) + 2, false);
          st = P_R_P;
        }
        break;
      }
      case P_R_P: {
        const unsigned a = static_cast<unsigned>(arr);
        if (val > static_cast<int64_t>(to_u64(rsat[a]))) {  // p <= min(r, 32)
          fail(famc::ErrorId::delta_offset);
          break;
        }
        p = static_cast<uint64_t>(val);
        f = f_pred[a];
        if (val == 0) {
          st = P_R_CBF;
        } else {
          start_ueg(0, 16, static_cast<unsigned>(cbase) + 3, static_cast<unsigned>(cbase) + 4, false);
          st = P_R_DIM;
        }
        break;
      }
      case P_R_DIM: {
        const unsigned a = static_cast<unsigned>(arr);
        if (val > static_cast<int64_t>(to_u64(fmax))) {
          fail(famc::ErrorId::dimres_range);
          break;
        }
        if (val == 0) {  // f = f_pred
          st = P_R_CBF;
          break;
        }
        delta = static_cast<uint64_t>(val) << static_cast<unsigned>(fshift);
        const uint64_t fp = to_u64(f_pred[a]);
        const bool pos_ok = fp + to_u64(delta) <= to_u64(fmax);
        const bool neg_ok = to_u64(delta) < fp;
        if (pos_ok && neg_ok) {
          st = P_R_SIGN;
        } else if (pos_ok || neg_ok) {
          f = neg_ok ? fp - to_u64(delta) : fp + to_u64(delta);
          f_pred[a] = f;
          st = P_R_CBF;
        } else {
          fail(famc::ErrorId::dimres_sign);
        }
        break;
      }
      case P_R_SIGN: {
        if (!bin_byp(in, b)) return false;
        const unsigned a = static_cast<unsigned>(arr);
        const uint64_t fp = to_u64(f_pred[a]);
        f = b ? fp - to_u64(delta) : fp + to_u64(delta);
        f_pred[a] = f;
        st = P_R_CBF;
        break;
      }
      case P_R_CBF: {
        if (!bin_dec(static_cast<unsigned>(cbase) + 5, in, b)) return false;
        ns = 0;
        if (!b) {  // all residuals zero
          emit(row_token(to_u64(arr), to_u64(p), to_u64(f), 0));
          row_done();
          break;
        }
        kpos = 0;
        if (N == 1) {  // empty map: coefficient 0 is significant
          sig_pos[0] = 0;
          ns = 1;
          begin_levels();
        } else {
          st = P_R_SIG;
        }
        break;
      }
      case P_R_SIG: {
        const unsigned kk = static_cast<unsigned>(kpos);
        if (!bin_dec(static_cast<unsigned>(cbase) + 6 + kk, in, b)) return false;
        if (b) {
          sig_pos[to_u64(ns)] = kk;
          ns = ns + 1;
          st = P_R_LAST;
        } else {
          sig_advance();
        }
        break;
      }
      case P_R_LAST: {
        const unsigned kk = static_cast<unsigned>(kpos);
        if (!bin_dec(static_cast<unsigned>(cbase) + 70 + kk, in, b)) return false;
        if (b)
          begin_levels();
        else
          sig_advance();
        break;
      }
      case P_R_LEV: {
        if (val >= 2 * ((1 << 17) - 1)) {  // checked before the sign bin
          fail(famc::ErrorId::level_residual);
          break;
        }
        lmag = static_cast<uint64_t>(val) + 1;
        st = P_R_LSIGN;
        break;
      }
      case P_R_LSIGN: {
        if (!bin_byp(in, b)) return false;
        const int64_t m = static_cast<int64_t>(to_u64(lmag));
        emit(coef_token(to_u64(sig_pos[to_u64(jlev)]), b ? -m : m));
        if (jlev == 0) {
          row_done();
        } else {
          jlev = jlev - 1;
          start_level();
        }
        break;
      }
      default:
        break;
    }
    return true;
  }

  void next_cluster_list() {
    k = k + 1;
    if (k == K) {
      vi = 0;
      W = 0;
      st = P_SK_ETA;
    } else {
      start_ueg(0, 8, 2, 2, false);
      st = P_SK_NBC;
    }
  }
  void begin_weights() {
    wi = 0;
    plane = Qw;  // Qw + 1 planes: Qw .. 0
    if (W > 0)
      st = P_SK_W;
    else
      begin_check();
  }
  void begin_check() {
    vi = 0;
    nbi = 0;
    wi = 0;
    wsum = 0;
    st = P_SK_CHK;
  }
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
