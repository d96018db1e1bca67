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

}  // namespace famc
