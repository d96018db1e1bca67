#include "enc/affine_fit.h"

#include <cassert>
#include <limits>

namespace famc {

std::array<double, 12> Affine::parameters() const {
  std::array<double, 12> p{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) p[static_cast<size_t>(4 * r + c)] = A(r, c);
    p[static_cast<size_t>(4 * r + 3)] = b(r);
  }
  return p;
}

Affine Affine::from_parameters(const std::array<double, 12>& p) {
  Affine a;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a.A(r, c) = p[static_cast<size_t>(4 * r + c)];
    a.b(r) = p[static_cast<size_t>(4 * r + 3)];
  }
  return a;
}

void accumulate_rest_moments(RestMoments& moments, const Eigen::Vector3d& x0, double w) {
  const Eigen::Vector4d h(x0.x(), x0.y(), x0.z(), 1.0);
  moments.noalias() += (w * h) * h.transpose();
}

void accumulate_cross_moments(CrossMoments& moments, const Eigen::Vector3d& x0,
                              const Eigen::Vector3d& xt, double w) {
  const Eigen::Vector4d h(x0.x(), x0.y(), x0.z(), 1.0);
  moments.noalias() += (w * h) * xt.transpose();
}

AffineSolver::AffineSolver(const RestMoments& rest, double ridge) {
  assert(ridge >= 0);
  weight_ = rest(3, 3);
  if (!(weight_ > 0)) return;  // empty set: identity
  mean_ = rest.block<3, 1>(0, 3) / weight_;
  const Eigen::Matrix3d scatter = rest.topLeftCorner<3, 3>() - weight_ * mean_ * mean_.transpose();
  // The scatter is computed from raw moments, so its entries carry a rounding noise of about
  // eps * tr(raw second moment). Below a few hundred times that, the rest positions coincide to
  // working precision and only the translation is meaningful.
  const double spread = scatter.trace();
  const double noise_floor = 1e3 * std::numeric_limits<double>::epsilon() * rest.topLeftCorner<3, 3>().trace();
  if (!(spread > noise_floor)) return;
  translation_only_ = false;
  lambda_ = ridge * spread / 3.0;
  const Eigen::Matrix3d regularised = scatter + lambda_ * Eigen::Matrix3d::Identity();
  inverse_ = regularised.ldlt().solve(Eigen::Matrix3d::Identity());
}

Affine AffineSolver::solve(const CrossMoments& cross) const {
  Affine a;
  if (!(weight_ > 0)) return a;
  const Eigen::Vector3d target_mean = cross.row(3).transpose() / weight_;
  if (translation_only_) {
    a.b = target_mean - mean_;
    return a;
  }
  const Eigen::Matrix3d covariance =
      cross.topRows<3>().transpose() - weight_ * target_mean * mean_.transpose();
  a.A = (covariance + lambda_ * Eigen::Matrix3d::Identity()) * inverse_;
  a.b = target_mean - a.A * mean_;
  return a;
}

Affine fit_affine(const std::vector<Point3>& rest, const std::vector<Point3>& target,
                  const std::vector<double>& weights, double ridge) {
  assert(rest.size() == target.size());
  assert(weights.empty() || weights.size() == rest.size());
  // Moments are taken relative to the rest centroid o (rest and target shifted alike), which keeps
  // the scatter free of cancellation when the vertices lie far from the origin; the fit
  // A (x - o) + b' = y - o is then mapped back to b = b' + o - A o.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  for (const Point3& p : rest) origin += Eigen::Vector3d(p[0], p[1], p[2]);
  if (!rest.empty()) origin /= static_cast<double>(rest.size());
  RestMoments rm = RestMoments::Zero();
  CrossMoments cm = CrossMoments::Zero();
  for (size_t v = 0; v < rest.size(); ++v) {
    const double w = weights.empty() ? 1.0 : weights[v];
    const Eigen::Vector3d x0 = Eigen::Vector3d(rest[v][0], rest[v][1], rest[v][2]) - origin;
    const Eigen::Vector3d xt = Eigen::Vector3d(target[v][0], target[v][1], target[v][2]) - origin;
    accumulate_rest_moments(rm, x0, w);
    accumulate_cross_moments(cm, x0, xt, w);
  }
  Affine a = AffineSolver(rm, ridge).solve(cm);
  a.b += origin - a.A * origin;
  return a;
}

}  // namespace famc
