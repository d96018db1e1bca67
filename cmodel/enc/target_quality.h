// Target-quality encoding (famc encode --kg / --rmse / --max-error): the smallest stream of the
// rate-distortion encoder whose reconstruction meets an error target, found by a search over the
// quality q = quant_bits + quant_offset (and, through the encoder's own choice, K).
#pragma once

#include <cstdint>

#include "enc/encoder.h"

namespace famc {

enum class QualityMetric {
  kg_percent,  // Karni-Gotsman error in percent (io/metrics.h)
  rmse,        // root mean square coordinate error
  max_error,   // largest absolute coordinate error
};

struct QualityTarget {
  QualityMetric metric = QualityMetric::kg_percent;
  double value = 0.1;
  // rmse and max_error: in grid steps (against the input on the grid) instead of input units.
  bool grid_units = false;
};

struct TargetResult {
  EncodeResult encoded;   // the stream chosen
  double reached = 0;     // its error, in the target's metric and units
  double quality = 0;     // its q = quant_bits + quant_offset
  bool met = false;       // reached <= the target
  uint32_t encodes = 0;   // full encodes the search ran
};

// The error of an encoding in a metric (in grid steps: the reconstruction against the input on the
// grid). Precondition: `encoded` is encode_animation(mesh, ...).
double encoding_error(const AnimatedMesh& mesh, const EncodeResult& encoded, QualityMetric metric, bool grid_units);

// The grid frames as plain coordinates, so that the metrics measure in grid steps.
AnimatedMesh grid_units_mesh(const GridFrames& grid);

// Searches q in 0..16 for the largest error at most target.value, aiming at 99 % of it and stopping
// within [98 %, 100 %] of it (or after 12 encodes). The first encode (at q = config's Q) chooses K
// and the vertex order by rate; when q moves by more than one from there they are chosen once more;
// the other encodes keep them, so that the error moves with q alone. When no q meets the target
// (below the grid's floor, or an error that will not fall), the most accurate stream is returned
// with met = false. Preconditions: config.rate_distortion; target.value > 0; config is valid for
// the mesh (as encode_animation).
TargetResult encode_to_target(const AnimatedMesh& mesh, const EncoderConfig& config, const QualityTarget& target);

}  // namespace famc
