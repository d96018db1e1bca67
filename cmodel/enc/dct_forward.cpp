#include "enc/dct_forward.h"

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <utility>

namespace famc {
namespace {

// DCT matrix of the forward transform: X = C x.
Eigen::MatrixXd dct_matrix(uint32_t len) {
  const double pi = std::acos(-1.0);
  Eigen::MatrixXd c(len, len);
  for (uint32_t k = 0; k < len; ++k)
    for (uint32_t n = 0; n < len; ++n)
      c(k, n) = std::cos(pi * (2.0 * n + 1.0) * k / (2.0 * len)) * (2.0 / len) * (k == 0 ? std::sqrt(0.5) : 1.0);
  return c;
}

// The padding operator P (len - n_in rows, n_in columns): the padded samples y = P x minimise
// sum_k k^2 X_k^2, the energy of the padded signal's coefficients weighted towards high frequencies.
// A short segment is coded with a DCT longer than itself; the decoder drops the padded frames, so the
// encoder may fill them with whatever costs the fewest bits: the smoothest continuation.
const Eigen::MatrixXd& padding_operator(uint32_t n_in, uint32_t len) {
  thread_local std::map<std::pair<uint32_t, uint32_t>, Eigen::MatrixXd> cache;
  auto it = cache.find({n_in, len});
  if (it != cache.end()) return it->second;
  const Eigen::MatrixXd c = dct_matrix(len);
  Eigen::VectorXd w(len);
  for (uint32_t k = 0; k < len; ++k) w(k) = double(k) * double(k);
  const Eigen::MatrixXd ca = c.leftCols(n_in), cb = c.rightCols(len - n_in);
  const Eigen::MatrixXd gram = cb.transpose() * w.asDiagonal() * cb;
  const Eigen::MatrixXd rhs = cb.transpose() * w.asDiagonal() * ca;
  Eigen::MatrixXd p = -gram.ldlt().solve(rhs);
  return cache.emplace(std::make_pair(n_in, len), std::move(p)).first->second;
}

}  // namespace

void forward_dct(const double* x, uint32_t n_in, int log2n, double* coeffs) {
  const uint32_t len = 1u << log2n;
  Eigen::VectorXd full(len);
  for (uint32_t n = 0; n < n_in; ++n) full(n) = x[n];
  if (n_in < len) full.tail(len - n_in) = padding_operator(n_in, len) * Eigen::Map<const Eigen::VectorXd>(x, n_in);
  thread_local std::map<uint32_t, Eigen::MatrixXd> matrices;
  auto it = matrices.find(len);
  if (it == matrices.end()) it = matrices.emplace(len, dct_matrix(len)).first;
  const Eigen::VectorXd out = it->second * full;
  for (uint32_t k = 0; k < len; ++k) coeffs[k] = out(k);
}

}  // namespace famc
