// Stage dumps of the famc HLS decoder in the text format of the conformance vectors
// (vectors/<name>/{bins,levels,coeffs,idct,pred,recon}.txt, written by the C model's dump observer,
// cmodel/vectors/dumps.cpp): a Probe that formats every bin, DCT row and vertex of the HLS model as
// the golden files do, so that a vector's dumps can be compared line by line. Testbench side only.
#pragma once

#include <string>

#include "famc_hls_probe.h"

namespace famc_hls {

enum class DumpStage { bins = 0, levels, coeffs, idct, pred, recon };
constexpr int kNumDumpStages = 6;
const char* dump_stage_name(DumpStage s);  // "bins", ... (the file is <name>.txt)

class StageDumper final : public Probe {
 public:
  StageDumper();
  void on_bin(const ProbeBin& b) override;
  void on_levels(unsigned segment, unsigned array, unsigned row, unsigned p, unsigned f, unsigned N,
                 const int64_t* levels) override;
  void on_idct(unsigned segment, unsigned array, unsigned row, unsigned N, unsigned n, const int64_t* coeffs,
               const int64_t* samples) override;
  void on_vertex(unsigned segment, unsigned vertex, unsigned frame, const int64_t* prediction,
                 const int64_t* residual, const uint16_t* position) override;

  const std::string& text(DumpStage s) const { return text_[static_cast<int>(s)]; }
  // Writes <prefix><stage>.txt for every stage; false on a file error.
  bool write(const std::string& prefix) const;

 private:
  std::string text_[kNumDumpStages];
};

// Line-by-line comparison: empty when equal, else "line L: got ... / want ...".
std::string first_line_difference(const std::string& got, const std::string& want);

}  // namespace famc_hls
