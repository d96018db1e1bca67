// Least-squares 3-D affine motion fit (encoder only, double precision).
//
// FAMC describes the motion of each vertex cluster from the I mesh (frame 0) to every frame by one
// affine map per frame. This file fits such a map to corresponding rest/target positions.
//
// Regularisation. The plain least-squares fit is undetermined when the rest positions of a cluster
// are coplanar, collinear or a single point. We therefore minimise
//
//   sum_v w_v |A x0_v + b - xt_v|^2  +  lambda |A - I|_F^2,   lambda = ridge * tr(C) / 3,
//
// where C = sum_v w_v (x0_v - m)(x0_v - m)^T is the weighted scatter matrix of the rest positions
// around their weighted mean m. The ridge matters only in the directions the data constrain weakly or
// not at all: there A tends to the identity, i.e. the cluster is assumed to translate rigidly along
// them (for a coplanar cluster, A n = n for the plane normal n). It is scaled by the cluster's own
// spread, so the fit is invariant to the units and the size of the cluster. For non-degenerate data
// the bias on A is about ridge * |A - I| * (tr(C) / 3) / sigma_min(C). The default 1e-6 keeps that
// bias far below the precision of the coded affine parameters while bounding the condition number
// of the system by about 3 / ridge, so that even the degenerate directions are solved accurately;
// ridge = 0 gives the plain least-squares fit. When all rest positions coincide (tr(C) = 0 to working
// precision), only the translation is determined and the fit returns A = I.
//
// The 4x4 normal equations in the homogeneous rest coordinates x~ = (x0, 1) are solved by eliminating
// b first (Schur complement on the total-weight entry): b = mean(xt) - A m, and A solves the 3x3
// system A (C + lambda I) = S + lambda I with S = sum_v w_v (xt_v - mean(xt))(x0_v - m)^T. This is the
// exact solution of the regularised 4x4 system, but the centred 3x3 system is far better conditioned
// than the raw 4x4 one when the cluster lies far from the origin.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Dense>

namespace famc {

using Point3 = std::array<double, 3>;

// A 3-D affine map x -> A x + b.
struct Affine {
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return A * x + b; }

  // The 12 parameters in row-major order of the 3x4 matrix [A | b]:
  // a11 a12 a13 b1  a21 a22 a23 b2  a31 a32 a33 b3.
  std::array<double, 12> parameters() const;
  static Affine from_parameters(const std::array<double, 12>& p);
};

// Default relative ridge of the regularised fit (see the file comment).
inline constexpr double kDefaultAffineRidge = 1e-6;

// Moments of one weighted vertex set, from which affine fits are solved. With x~ = (x0, 1):
//   rest  = sum_v w_v x~_v x~_v^T          (4x4, the same for all frames; rest(3,3) = total weight)
//   cross = sum_v w_v x~_v xt_v^T          (4x3, one per target frame)
using RestMoments = Eigen::Matrix4d;
using CrossMoments = Eigen::Matrix<double, 4, 3>;

// Adds w * x~ x~^T of one rest position to rest moments.
void accumulate_rest_moments(RestMoments& moments, const Eigen::Vector3d& x0, double w = 1.0);
// Adds w * x~ xt^T of one rest/target pair to cross moments.
void accumulate_cross_moments(CrossMoments& moments, const Eigen::Vector3d& x0,
                              const Eigen::Vector3d& xt, double w = 1.0);

// Solves affine fits for many target frames of the same weighted rest vertex set: the factorisation
// of the rest moments is done once in the constructor, each solve() is then O(1).
class AffineSolver {
 public:
  // Preconditions: `rest` was accumulated with non-negative weights; ridge >= 0, and ridge > 0 unless
  // the rest positions span 3-D space. An empty set (total weight 0) yields the identity for any
  // target.
  explicit AffineSolver(const RestMoments& rest, double ridge = kDefaultAffineRidge);

  // Returns the regularised least-squares affine for cross moments accumulated over the same vertex
  // set and weights as the rest moments.
  Affine solve(const CrossMoments& cross) const;

 private:
  double weight_ = 0;                                   // total weight
  double lambda_ = 0;                                   // absolute ridge
  Eigen::Vector3d mean_ = Eigen::Vector3d::Zero();      // weighted mean rest position
  Eigen::Matrix3d inverse_ = Eigen::Matrix3d::Zero();   // (C + lambda I)^-1
  bool translation_only_ = true;                        // all rest positions coincide (or empty)
};

// Fits the affine mapping rest[v] to target[v]. `weights` is empty (all weights 1) or has one
// non-negative weight per vertex. Preconditions: rest.size() == target.size(); see AffineSolver.
Affine fit_affine(const std::vector<Point3>& rest, const std::vector<Point3>& target,
                  const std::vector<double>& weights = {}, double ridge = kDefaultAffineRidge);

}  // namespace famc
