#include "common/skinning_prediction.h"

namespace famc {

void cluster_predict_q24(const int32_t x0[3], const int32_t centre[3], const ClusterMotion& m,
                         int64_t q[3]) {
  const int64_t d[3] = {int64_t{x0[0]} - centre[0], int64_t{x0[1]} - centre[1], int64_t{x0[2]} - centre[2]};
  for (int i = 0; i < 3; ++i) {
    // x0 + D (x0 - c) + b: |d| < 2^16, |D| <= 2^26, so each product < 2^42 and their sum < 2^44;
    // x0 * 2^24 < 2^40, b * 2^12 <= 2^42.
    int64_t acc = int64_t{x0[i]} * (int64_t{1} << 24);
    acc += m.d[3 * i + 0] * d[0] + m.d[3 * i + 1] * d[1] + m.d[3 * i + 2] * d[2];
    acc += m.b[i] * (int64_t{1} << 12);
    q[i] = acc;
  }
}

void skinned_predict_q24(const int32_t x0[3], const int32_t* const* centres,
                         const ClusterMotion* const* motions, const uint32_t* weights, uint32_t count,
                         int weight_bits, int64_t p[3]) {
  int64_t acc[3] = {0, 0, 0};  // weights sum to 2^Qw <= 2^12 and |q| < 2^45: |acc| < 2^57
  for (uint32_t j = 0; j < count; ++j) {
    if (weights[j] == 0) continue;
    int64_t q[3];
    cluster_predict_q24(x0, centres[j], *motions[j], q);
    for (int i = 0; i < 3; ++i) acc[i] += int64_t{weights[j]} * q[i];
  }
  for (int i = 0; i < 3; ++i) p[i] = (acc[i] + (int64_t{1} << (weight_bits - 1))) >> weight_bits;
}

}  // namespace famc
