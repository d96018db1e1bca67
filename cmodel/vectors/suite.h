// The conformance suite (docs/conformance.md): generation (`famc vectors`), and the check that the
// golden decoder reproduces every committed vector.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "vectors/dumps.h"

namespace famc::vectors {

struct SuiteOptions {
  std::string out_dir;       // the suite is written here (vectors/)
  std::string sources_dir;   // cut sources to read (default: <out_dir>/sources); copied into <out_dir>/sources
  std::string data_dir;      // if set: cut the sources anew from the unpacked sequences in this folder
  std::string only;          // if set: only the vectors whose name contains this
  std::function<void(const std::string&)> log;
  // Called with the fraction done (0..1) and the stage ("encoder vectors", ...), for a progress display.
  std::function<void(double, const std::string&)> progress;
};

struct SuiteSummary {
  uint32_t vectors = 0, error_vectors = 0;
  uint64_t total_bytes = 0;  // every file written (sources and manifest included)
  ContextCoverage contexts;
};

// One of the generator's own checks failed: a vector the golden decoder does not decode, or decodes
// differently from what the generator intended.
class GenerationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Generates the suite; throws GenerationError when a check fails, and std::runtime_error on any other
// failure (a file that cannot be read or written).
SuiteSummary generate_suite(const SuiteOptions& options);

struct CheckResult {
  uint32_t vectors = 0, failures = 0;
  std::vector<std::string> messages;  // one per failure
  ContextCoverage contexts;
};

// Decodes every vector of the manifest in `dir` with the golden decoder and compares the output with
// output.bin and its md5; with `dumps` also decodes with the observer and compares every dump file
// byte for byte (and the output of the two decodes).
// `log` gets one line per vector, `progress` the fraction done and the stage.
CheckResult check_suite(const std::string& dir, bool dumps, const std::function<void(const std::string&)>& log = {},
                        const std::function<void(double, const std::string&)>& progress = {});

// The coverage table of docs/conformance.md ("Boundary vectors"): every target of spec/checks.def with
// the vectors of `manifest` that name it, per side; `missing` (if given) gets each "target:side" that
// has none.
std::string boundary_coverage_table(const nlohmann::json& manifest, std::vector<std::string>* missing = nullptr);

// A table of the contexts: how often each was coded with 0 and with 1; the unreachable ones marked.
std::string context_coverage_report(const ContextCoverage& c, bool only_missing);
// Number of reachable contexts coded with both bin values, and the number of reachable contexts.
std::pair<int, int> context_coverage_count(const ContextCoverage& c);

// Writes the files of one vector into `dir` (created if needed): for a stream that decodes,
// stream.famc, output.bin, output.md5 and every dump of `d` (decode_with_dumps of `stream`); for one
// that does not (an error vector), stream.famc and error.txt (the error code, then the golden
// decoder's message). With `compact`, the stage dumps are their hex words only, each X.hex as
// X.hex.zst (dump_compression.h), and dumps.json lists those. Returns {file: {"bytes", "md5"}} of
// what it wrote.
nlohmann::json write_vector_files(const std::string& dir, const std::vector<uint8_t>& stream, const DecodeDump& d,
                                  bool compact = false);

// Files and folders as the suite writes them; each file is written atomically (io/file_output.h).
std::vector<uint8_t> read_file_bytes(const std::string& path);
void write_file_bytes(const std::string& path, const void* data, size_t size);
inline void write_file_bytes(const std::string& path, const std::string& s) { write_file_bytes(path, s.data(), s.size()); }
inline void write_file_bytes(const std::string& path, const std::vector<uint8_t>& v) {
  write_file_bytes(path, v.data(), v.size());
}

}  // namespace famc::vectors
