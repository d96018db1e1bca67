// `famc verify`: compares a candidate decoder's output or stage dumps with a golden vector and names
// the first divergence (stage, segment, array / vertex, row, coefficient / frame, coordinate, or the
// syntax element and bin, with bit positions). docs/conformance.md describes the files.
#pragma once

#include <string>
#include <vector>

namespace famc::vectors {

struct FileVerdict {
  std::string file;       // the golden file name compared (output.bin, levels.hex, ...)
  bool match = false;
  std::string divergence;  // when !match: where and what
};

struct VerifyResult {
  std::string vector;                  // the golden vector folder
  std::vector<FileVerdict> files;      // in pipeline order
  std::vector<std::string> problems;   // e.g. nothing to compare, golden folder inconsistent
  bool match() const;
  // The first divergence in pipeline order (syntax, bins, levels, ..., output), or empty.
  const FileVerdict* first_divergence() const;
};

// `golden_dir` is one vector's folder (stream.famc and its dumps). `candidate` is a file (its name
// says which dump or output it is: it must end with output.bin or <stage>.txt / <stage>.hex, or
// `stage_file` names it) or a folder holding any of those files.
VerifyResult verify_vector(const std::string& golden_dir, const std::string& candidate, const std::string& stage_file = "");

// The whole suite: `golden_dir` holds manifest.json; `candidate_dir` holds one folder per vector
// (missing ones are reported as problems).
std::vector<VerifyResult> verify_suite(const std::string& golden_dir, const std::string& candidate_dir);

std::string format_verify_result(const VerifyResult& r);

}  // namespace famc::vectors
