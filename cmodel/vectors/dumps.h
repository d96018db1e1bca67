// Golden dumps of the decoder's stages (docs/conformance.md, "Dump files"): a DecoderObserver that
// writes every syntax element, bin, DCT row and reconstructed vertex as text and as $readmemh hex,
// and the decoded output as bytes.
#pragma once

#include <array>
#include <cstdint>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/status.h"
#include "dec/decoder.h"
#include "dec/decoder_observer.h"

namespace famc::vectors {

// printf into the end of `s` (the text dumps, the trace and the efficiency report).
void appendf(std::string& s, const char* fmt, ...) __attribute__((format(printf, 2, 3)));

// The dump stages, in decoding-pipeline order. File names: <stage>.txt and <stage>.hex. imesh and
// triangles are the I mesh section's output: frame 0 (x0 of every coded vertex) and the triangles in
// coded vertex indices.
enum class Stage { syntax, bins, imesh, triangles, levels, coeffs, idct, pred, recon };
constexpr Stage kStages[] = {Stage::syntax, Stage::bins,   Stage::imesh, Stage::triangles, Stage::levels,
                             Stage::coeffs, Stage::idct, Stage::pred,  Stage::recon};
const char* stage_name(Stage s);
// Width in bits of one word of <stage>.hex (one word per line, two's complement where signed).
int stage_hex_bits(Stage s);

// A bit field of a <stage>.hex word, most significant field first (docs/conformance.md, "Dump files").
struct DumpField {
  const char* name;
  int msb, lsb;
  bool is_signed;
};
const std::vector<DumpField>& stage_fields(Stage s);
// What the records (text) and words (hex) of a stage are, one line for the dumps manifest.
const char* stage_unit(Stage s);

// How often each context (global numbering, dec/decoder_observer.h) was coded with bin 0 and bin 1.
struct ContextCoverage {
  std::array<uint64_t, kNumGlobalContexts> zeros{}, ones{};
  void add(const ContextCoverage& o);
};

// True for the contexts that some stream can code (significant/last flags of k = 63 never are).
bool context_reachable(int global_index);

// What a stream exercises, from its syntax elements (for the manifest).
struct SyntaxStats {
  uint64_t count[kNumSyntaxIds] = {};
  int64_t max[kNumSyntaxIds] = {};
  uint64_t dim_res_sign_coded = 0, dim_res_sign_inferred = 0;
  uint64_t last_positions = 0;   // bit k: a row whose last significant coefficient is k
  uint32_t codings = 0;          // bit (k - 1) + 8 * two_prefix_ctx: level codings used
  uint64_t dct_lengths = 0;      // bit log2 N
  uint64_t skip_rows = 0, explicit_rows = 0, empty_rows = 0, coded_rows = 0;
};

struct DecodeDump {
  Status status;
  StreamHeader header;
  std::vector<uint8_t> output;                 // frames 0..F, coded vertex, x y z, u16 little-endian
  std::vector<uint32_t> coded_to_original;     // from the I mesh section
  // file name -> contents: <stage>.txt and <stage>.hex of every stage, and dumps.json, the manifest of
  // the dumps (their word counts, word widths and field layouts).
  std::map<std::string, std::string> files;
  ContextCoverage contexts;
  SyntaxStats stats;
  uint64_t num_bins = 0, num_elements = 0, num_rows = 0;
  // Levels of every row after inverse delta prediction, in decoding order (for generator checks).
  std::vector<std::vector<int32_t>> row_levels;
};

// What a dump writes (`famc dump --stages --frames --segments`, docs/cli.md): the stages listed, and
// of them the records of frames first_frame .. last_frame and of the segments listed (empty: every
// segment). Frame 0 is the I mesh: the header, I mesh and skinning sections' syntax and bins, imesh
// and triangles, written when the frames include 0 and no segment is listed; a segment's syntax, bins
// and DCT rows cover its frames (written when one of them is selected), pred and recon records are
// of one frame. The default selects everything.
struct DumpSelection {
  bool stage[std::size(kStages)] = {true, true, true, true, true, true, true, true, true};
  uint32_t first_frame = 0, last_frame = UINT32_MAX;
  std::vector<uint32_t> segments;
  bool everything() const;
  // The selection as JSON text, or "" for everything (the dumps manifest records it).
  std::string describe() const;
};

// Writes the stage dumps of the events it is told, exactly as decode_with_dumps writes the golden
// decoder's: for the events of another decoder (the RTL testbench). finish() moves the files into the
// DecodeDump's `files`.
class DumpWriter {
 public:
  explicit DumpWriter(DecodeDump& d);
  ~DumpWriter();
  DecoderObserver& observer();
  // The I mesh section's output (the imesh and triangles dumps), which a decoder hands to its output,
  // not to its observer: before finish().
  void imesh(const ImeshOutput& im);
  void finish();

 private:
  std::unique_ptr<DecoderObserver> impl_;
};

// Decodes `stream` with the golden decoder and the dump observer. With `with_dumps` false only the
// output (and the status) is produced, without an observer. `selection`: the stages and records the
// dumps hold (the output, the statistics and the counts are the whole stream's whatever it selects).
DecodeDump decode_with_dumps(const std::vector<uint8_t>& stream, bool with_dumps = true,
                             const DumpSelection& selection = {});

// The output bytes of a decode without any observer (the plain golden decoder).
Status decode_output(const std::vector<uint8_t>& stream, std::vector<uint8_t>& output, StreamHeader* header = nullptr);

// Text form of a syntax element's name with its subscripts, e.g. "position_delta[3][1]",
// "significant_coeff_flag[Rx][5][2]".
std::string element_label(const SyntaxEvent& e);
std::string section_label(SectionKind s, uint32_t segment);
const char* array_label(int32_t array);  // "M", "Rx", "Ry", "Rz"

}  // namespace famc::vectors
