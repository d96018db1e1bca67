// Reader of the FAMC streams that the MPEG-4 AFX reference software (openFAMC: ISO/IEC 14496-16
// FAMC, FAMCEncoder / FAMCDecoder) writes: the byte layer (access units, section byte counts) and the
// entropy layer (every CABAC section decoded with famc's engine and binarizations, common/). The
// syntax, and where it differs from famc's own bitstream, is docs/mpeg_reference.md.
//
// A stream is a sequence of access units (AU), each starting with the start code 0x000001F0; all
// integers and floats are little-endian. Decoding the CABAC sections needs the number of vertices of
// the key frame (it is not in the stream); walking the byte layer does not.
//
// The reader never trusts a count: every read is checked against the data, every loop is bounded,
// and errors come back as a RefStatus (code, message, byte offset), never as a crash.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/context_model.h"
#include "common/status.h"

namespace famc::mpeg {

constexpr uint32_t kStartCode = 0x000001F0;
// The largest AU this reader accepts (frames per AU; the reference encoder's default is 65).
constexpr uint32_t kMaxFramesPerAu = 1024;

// True when the data starts with the start code of an AU.
bool is_ref_stream(const uint8_t* data, size_t size);

struct RefStatus {
  StatusCode code = StatusCode::ok;
  const char* message = "ok";
  uint64_t offset = 0;      // byte offset in the stream where the check failed
  std::string where;        // the AU and part
  bool ok() const { return code == StatusCode::ok; }
};

// The AU's mask byte.
enum : uint8_t {
  kMaskCoord = 1,
  kMaskNormal = 2,
  kMaskColor = 4,
  kMaskOther = 8,
  kMaskInterpolation = 128,
};
enum class RefTransform : uint8_t { lifting = 0, dct = 1, ld = 2, lifting_ld = 3, dct_ld = 4 };
const char* transform_name(uint8_t transform);

// One CABAC section: its byte count field and its coded bytes.
struct RefSection {
  uint64_t size_offset = 0;  // offset of the i32 byte count
  uint64_t data_offset = 0;  // offset of the first coded byte
  uint32_t bytes = 0;
};

// A ResidualCoder section decoded: `len` values per row and axis, after delta prediction.
struct ResidualLayer {
  RefSection section;
  uint32_t len = 0;   // frequencies of this SNR band
  uint32_t first = 0; // first frequency of the band
  uint32_t golomb_k = 0, cutoff = 0;
};

// A block of residuals (the reference's ScalableResiduals): header, SNR bands and the merged levels.
struct ResidualBlock {
  uint64_t offset = 0;
  uint8_t nbits = 0;  // 0: nothing coded, every level is 0
  float fmax[3] = {0, 0, 0}, fmin[3] = {0, 0, 0};
  uint8_t max_layers = 0, layers = 0;
  uint32_t len = 0, rows = 0;
  std::vector<ResidualLayer> band;  // the coded bands (layers of them)
  std::vector<int32_t> level;       // [(row * len + k) * 3 + axis], filled by the entropy layer
};

struct AccessUnit {
  uint64_t offset = 0;
  uint32_t au_size = 0;
  uint8_t static_mesh_type = 0, mask = 0, normal_pred = 0;
  uint32_t n_frames = 0;  // 1 + F: the key frame and the F frames the AU codes
  std::vector<uint32_t> time_stamps;
  uint8_t transform() const { return static_cast<uint8_t>((mask >> 4) & 7); }
  uint32_t frames() const { return n_frames - 1; }

  ResidualBlock global_motion;  // 1 row (the barycentre's trajectory)
  int32_t clusters = 0;         // K
  RefSection partition_section;
  std::vector<uint32_t> partition;  // cluster of each vertex
  ResidualBlock affine;             // 4K rows: the trajectories of 4 control points per cluster
  uint8_t weight_bits = 0;
  float weight_min = 0, weight_max = 0;
  RefSection weight_section;
  std::vector<uint8_t> weighted;                // filter[v]: the vertex has coded weights
  std::vector<std::vector<uint32_t>> adjacent;  // per cluster: itself, then its coded neighbours
  std::vector<uint32_t> weight_levels;          // in coding order (vertex, then its clusters)
  ResidualBlock coords;                         // V rows, in the traversal order of the key frame
};

// Receives every syntax element (and, when wants_bins(), every bin) as it is decoded. `bit` is the
// position in the stream, in bits from its first byte, before the element (or bin).
class RefSyntaxSink {
 public:
  virtual ~RefSyntaxSink() = default;
  virtual void element(uint64_t bit, const std::string& name, int64_t value) = 0;
  virtual bool wants_bins() const { return false; }
  // ctx: the context before the bin (nullptr: bypass); range/offset: the engine after it.
  virtual void bin(uint64_t /*bit*/, const ContextModel* /*ctx*/, int /*bin*/, uint16_t /*range*/,
                   uint16_t /*offset*/) {}
};

struct RefStream {
  std::vector<AccessUnit> aus;
  uint64_t total_bytes = 0;
};

// Walks the byte layer (no entropy decoding): every AU's header, block headers and section byte
// counts. Features this reader does not parse (normals, colours, other attributes, the LD modes)
// stop the walk with StatusCode::unsupported_version naming them. `out` keeps the AUs read before an
// error.
RefStatus read_ref_structure(const uint8_t* data, size_t size, RefStream& out);

// Walks and entropy decodes every AU for a key frame of `num_vertices` vertices, reporting to `sink`
// (may be null).
RefStatus decode_ref_stream(const uint8_t* data, size_t size, uint32_t num_vertices, RefStream& out,
                            RefSyntaxSink* sink = nullptr);

}  // namespace famc::mpeg
