// `famc verify`: compares a candidate decoder's output, stage dumps or reported error with a golden
// vector and names the first divergence (stage, segment, array / vertex, row, coefficient / frame,
// coordinate, or the syntax element and bin, with bit positions and the differing fields of a hex
// word). docs/conformance.md describes the files, docs/cli.md the command.
//
// The golden side is a vector folder of the suite, a folder holding only a stream (`stream.famc`),
// or a stream file: whatever golden file a folder lacks is produced from its stream on the fly
// (decode_with_dumps). A golden stream that does not decode (or a folder with error.txt) is an
// error vector: the candidate must report its error code in an error.txt of its own.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace famc::vectors {

// A command line verify cannot act on (no such golden or candidate, a candidate file whose name does
// not say which dump it is, a candidate folder holding none of the files, two candidates for one).
class VerifyUsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct FileVerdict {
  std::string file;         // the golden file name compared (output.bin, levels.hex, error.txt, ...)
  std::string candidate;    // the candidate file's path
  bool match = false;
  std::string divergence;   // when !match: where and what
};

struct VerifyResult {
  std::string name;                    // the vector's name (its folder name, or the stream's file name)
  std::string golden;                  // the golden folder or stream
  std::string expected_error;          // error vectors: the code the candidate must report; else empty
  std::string expected_check;          // error vectors: "check ID at SECTION byte B bin N" (error_site.h)
  std::vector<FileVerdict> files;      // in pipeline order
  std::vector<std::string> problems;   // what could not be compared (e.g. a candidate folder of none of the files)
  bool match() const;
  // The first divergence in pipeline order (syntax, bins, imesh, ..., recon, output, error), or null.
  const FileVerdict* first_divergence() const;
};

// `golden` is a vector folder or a stream file; `candidate` a file (its name ends with the golden file
// name it is, e.g. my_levels.hex, case-insensitive, or `stage_file` names it) or a folder holding any
// of those files under such names. Throws VerifyUsageError as above, std::runtime_error when a file
// cannot be read.
VerifyResult verify_vector(const std::string& golden, const std::string& candidate, const std::string& stage_file = "");

struct SuiteVerifyResult {
  std::vector<VerifyResult> supplied;  // one per vector the candidate supplied, in manifest order
  std::vector<std::string> missing;    // the vectors it did not supply
  uint32_t passed() const;
  uint32_t failed() const;
};

// The whole suite: `golden_dir` holds manifest.json; `candidate_dir` mirrors the suite's layout, a
// folder per valid vector (<name>/) and per error vector (errors/<name>/), each holding any of the
// files above. Only the vectors the candidate supplies are compared. `progress` gets the fraction done
// and the vector's name. Throws VerifyUsageError when `candidate_dir` is not a folder or supplies no
// vector.
SuiteVerifyResult verify_suite(const std::string& golden_dir, const std::string& candidate_dir,
                               const std::function<void(double, const std::string&)>& progress = {});

std::string format_verify_result(const VerifyResult& r);

}  // namespace famc::vectors
