#include "common/skinning_prediction.h"

namespace famc {

ClusterAffine cluster_affine(const ClusterMotion& m, const int32_t centre[3]) {
  ClusterAffine f;
  for (int i = 0; i < 3; ++i) {
    // |D c| < 3 * 2^26 * 2^16 < 2^44, |b 2^12| <= 2^42.
    int64_t t = m.b[i] * kOneQ12;
    for (int j = 0; j < 3; ++j) {
      f.a[3 * i + j] = m.d[3 * i + j] + (i == j ? kOneQ24 : 0);
      t -= m.d[3 * i + j] * centre[j];
    }
    f.t[i] = t;
  }
  return f;
}

void cluster_predict_q24(const int32_t x0[3], const ClusterAffine& m, int64_t q[3]) {
  for (int i = 0; i < 3; ++i) q[i] = m.a[3 * i] * x0[0] + m.a[3 * i + 1] * x0[1] + m.a[3 * i + 2] * x0[2] + m.t[i];
}

void skinned_predict_q24(const int32_t x0[3], const VertexSkin& skin, const ClusterAffine* affines, int weight_bits,
                         int64_t p[3]) {
  if (skin.count == 1) {  // w = 2^Qw: (2^Qw q + 2^(Qw-1)) >> Qw = q
    cluster_predict_q24(x0, affines[skin.cluster[0]], p);
    return;
  }
  int64_t acc[3] = {0, 0, 0};  // weights sum to 2^Qw <= 2^12 and |q| < 2^44.1: |acc| < 2^56.1
  for (uint32_t j = 0; j < skin.count; ++j) {
    if (skin.weight[j] == 0) continue;
    int64_t q[3];
    cluster_predict_q24(x0, affines[skin.cluster[j]], q);
    for (int i = 0; i < 3; ++i) acc[i] += int64_t{skin.weight[j]} * q[i];
  }
  for (int i = 0; i < 3; ++i) p[i] = (acc[i] + (int64_t{1} << (weight_bits - 1))) >> weight_bits;
}

}  // namespace famc
