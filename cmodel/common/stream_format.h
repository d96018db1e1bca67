// famc bitstream version 1: the stream header and the constants of the syntax (docs/bitstream.md is
// the specification; names follow it).
//
// Stream = stream_header, imesh_section, skinning_section, segment * num_segments. Every section is a
// 32-bit little-endian byte count followed by that many bytes of one CABAC segment (fresh engine and
// contexts, ending with a terminating bin and zero bits to the byte boundary), so a decoder can skip
// to any temporal segment given the header, the I mesh and the skinning section.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/byte_source.h"
#include "common/context_model.h"
#include "common/imesh_v2_contexts.h"
#include "common/profile.h"
#include "common/range_coder.h"
#include "common/status.h"

namespace famc {

constexpr uint8_t kMagic[4] = {'F', 'A', 'M', 'C'};
// kBitstreamVersion, kBitstreamVersionMax: spec/famc_spec.h (every tier reads them).
constexpr uint32_t kStreamHeaderBytes = 40;

// entropy_coder: how the segments are coded (paper sec. 7). coder2 and coder3 share the syntax of
// sec. 5 (they differ in the encoder's choices only); coder1 is the first CABAC design of sec. 4;
// nary codes the segments with the N-ary arithmetic coder (common/range_coder.h), the original FAMC's
// baseline. The I mesh and skinning sections are the same in all four. nary and coder1 are decoded by
// the C model only.
enum class EntropyCoder : uint8_t { nary = 0, coder1 = 1, coder2 = 2, coder3 = 3 };

struct StreamHeader {
  uint8_t version = kBitstreamVersion;
  EntropyCoder entropy_coder = EntropyCoder::coder2;
  uint8_t grid_bits = 16;        // G
  uint8_t weight_bits = 8;       // Qw
  uint8_t f_shift = 2;           // b
  uint8_t segment_frames = 64;   // P frames per segment (the last may be shorter), 1..64
  uint32_t num_vertices = 0;     // V
  uint32_t num_triangles = 0;
  uint32_t num_p_frames = 0;     // F; the stream holds F + 1 frames (the I mesh is frame 0)
  // Grid to float mapping, not used by the decoding process: coordinate a of a grid point q is
  // bbox_min[a] + q * grid_step, all three IEEE-754 binary32 values kept as their bit patterns.
  uint32_t bbox_min_bits[3] = {0, 0, 0};
  uint32_t grid_step_bits = 0;

  uint32_t num_segments() const {
    return (num_p_frames + segment_frames - 1) / segment_frames;
  }
  // Segment s (< num_segments()) holds the P frames first .. first + n - 1 with first = 1 + s S and
  // n = min(S, F - s S) (docs/bitstream.md, "Stream structure").
  uint32_t segment_first_frame(uint32_t s) const { return 1 + s * segment_frames; }
  uint32_t segment_num_frames(uint32_t s) const {
    const uint32_t left = num_p_frames - s * segment_frames;
    return left < segment_frames ? left : segment_frames;
  }
};

// Serialises the header (kStreamHeaderBytes bytes, little-endian).
void write_stream_header(const StreamHeader& h, std::vector<uint8_t>& out);
// Reads and validates the header against the profile. Never reads more than kStreamHeaderBytes bytes.
Status read_stream_header(ByteSource& src, StreamHeader& h);
// Reads a 32-bit little-endian value (section byte counts).
bool read_u32le(ByteSource& src, uint32_t& value);
void write_u32le(uint32_t value, std::vector<uint8_t>& out);

// ceil(log2(n)) for n >= 1: the FL length of an index below n.
constexpr unsigned index_bits(uint32_t n) {
  unsigned b = 0;
  while ((uint64_t{1} << b) < n) ++b;
  return b;
}

// --- Context sets. Every context starts from kEquiprobableInit (preCtxState 64) at the start of each
// section; the init tables are kept per set so that a future profile can tune them.

struct ImeshContexts {
  ContextModel position_prefix[3][2];  // signed UEG3 of the position delta, per axis
  ContextModel triangle_prefix[3][2];  // signed UEG1 of the triangle index deltas, per corner
  void init();
};

struct SkinningContexts {
  ContextModel partition_symbol;     // FL bins of the cluster index
  ContextModel partition_run;        // UEG0 prefix bins of run - 1
  ContextModel neighbour_count;      // UEG0 prefix bins of the number of adjacent clusters
  ContextModel neighbour_index;      // FL bins of adjacent cluster indices
  ContextModel eta;                  // eta(v)
  ContextModel weight;               // bit planes of the weights
  void init();
};

// The DCT stage (paper sec. 5): one set for the affine motion array and one for the residual arrays.
struct DctContexts {
  ContextModel skip_flag;
  ContextModel p_prefix[2];
  ContextModel dimres_prefix[2];
  ContextModel coded_block_flag;
  ContextModel significant_coeff_flag[profile::kMaxDctLength];
  ContextModel last_significant_coeff_flag[profile::kMaxDctLength];
  ContextModel abs_level_prefix[2];
  void init();
};

// The DCT stage of coder1 (paper sec. 4.3): p and f - 1 in UEG0, a one-context significance map,
// magnitudes as bit planes on one context.
struct Coder1Contexts {
  ContextModel p_prefix;
  ContextModel f_prefix;
  ContextModel significant;
  ContextModel magnitude;
  void init();
};

// The models of the nary segments, one set for the motion array and one for the residual arrays.
struct NaryModels {
  AdaptiveSymbolModel p;
  AdaptiveSymbolModel f_minus1;
  AdaptiveSymbolModel coefficient;
};

// The context structs above hold their contexts in the order of spec/contexts.def.
#define FAMC_CTX(layout, name, index, rows, cols, used_by)                                         \
  static_assert(offsetof(ContextLayout_##layout, name) == (index) * sizeof(ContextModel) &&          \
                    sizeof(ContextLayout_##layout::name) == (rows) * (cols) * sizeof(ContextModel), \
                "context " #layout "." #name " differs from spec/contexts.def");
using ContextLayout_imesh = ImeshContexts;
using ContextLayout_skinning = SkinningContexts;
using ContextLayout_dct = DctContexts;
using ContextLayout_coder1 = Coder1Contexts;
using ContextLayout_imesh_v2 = ImeshV2Contexts;
#include "spec/contexts.def"
#undef FAMC_CTX
static_assert(sizeof(ImeshContexts) == ctx::imesh_count * sizeof(ContextModel) &&
                  sizeof(SkinningContexts) == ctx::skinning_count * sizeof(ContextModel) &&
                  sizeof(DctContexts) == ctx::motion_count * sizeof(ContextModel) &&
                  sizeof(Coder1Contexts) == ctx::coder1_motion_count * sizeof(ContextModel) &&
                  sizeof(ImeshV2Contexts) == ctx::imesh_v2_count * sizeof(ContextModel),
              "context sets differ from spec/contexts.def");

// UEGk parameters of the fixed-parameter syntax elements (spec/syntax.def).
constexpr unsigned kPositionK = syntax_spec(SyntaxId::position_delta).k;
constexpr unsigned kTriangleK = syntax_spec(SyntaxId::corner0_delta).k;
constexpr unsigned kSideInfoUcoff = syntax_spec(SyntaxId::p).ucoff;  // p and |dimRes|: UEG0, two prefix contexts
static_assert(syntax_spec(SyntaxId::position_delta).ucoff == 16 && syntax_spec(SyntaxId::corner0_delta).ucoff == 16,
              "the I mesh deltas are sUEGk with uCoff 16 (decode_signed_uegk)");
static_assert(syntax_spec(SyntaxId::abs_dim_res).ucoff == kSideInfoUcoff &&
                  syntax_spec(SyntaxId::abs_level_minus1).ucoff == profile::kLevelPrefixLength,
              "binarization parameters differ from spec/syntax.def");

// Per-array coding parameters (paper sec. 5.3: 4 bits per array).
struct LevelCoding {
  uint8_t k = 1;               // 1..8
  bool two_prefix_ctx = false;
};

}  // namespace famc
