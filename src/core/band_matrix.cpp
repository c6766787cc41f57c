// Symmetric band matrices in LAPACK's lower band storage (core/band_matrix.hpp).
#include "core/band_matrix.hpp"

#include <algorithm>
#include <cmath>

namespace ff {

using Eigen::Index;

Eigen::MatrixXd symmetric_from_band(const Eigen::MatrixXd& band) {
  const Index n = band.cols(), kd = band.rows() - 1;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (Index j = 0; j < n; ++j)
    for (Index i = j; i <= std::min(n - 1, j + kd); ++i) a(i, j) = a(j, i) = band(i - j, j);
  return a;
}

double band_quadratic_form(const Eigen::MatrixXd& band, const Eigen::VectorXd& x) {
  const Index n = band.cols(), kd = band.rows() - 1;
  double s = 0.0;
  for (Index j = 0; j < n; ++j) {
    double off = 0.0;
    for (Index i = j + 1; i <= std::min(n - 1, j + kd); ++i) off += band(i - j, j) * x(i);
    s += x(j) * (band(0, j) * x(j) + 2.0 * off);
  }
  return s;
}

bool band_cholesky(Eigen::MatrixXd& band) {
  const Index n = band.cols(), kd = band.rows() - 1;
  for (Index j = 0; j < n; ++j) {
    double d = band(0, j);
    for (Index k = std::max<Index>(0, j - kd); k < j; ++k) d -= band(j - k, k) * band(j - k, k);
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    const double ljj = std::sqrt(d);
    band(0, j) = ljj;
    for (Index i = j + 1; i <= std::min(n - 1, j + kd); ++i) {
      double s = band(i - j, j);
      for (Index k = std::max<Index>(0, i - kd); k < j; ++k) s -= band(i - k, k) * band(j - k, k);
      band(i - j, j) = s / ljj;
    }
  }
  return true;
}

// X(:, j) L(j, j) = X(:, j) - sum_k X(:, k) L(j, k)
void band_solve_right_transpose(const Eigen::MatrixXd& l, Eigen::MatrixXd& x) {
  const Index n = l.cols(), kd = l.rows() - 1;
  for (Index j = 0; j < n; ++j) {
    for (Index k = std::max<Index>(0, j - kd); k < j; ++k) x.col(j) -= l(j - k, k) * x.col(k);
    x.col(j) /= l(0, j);
  }
}

void band_solve_transpose(const Eigen::MatrixXd& l, Eigen::Ref<Eigen::VectorXd> y) {
  const Index n = l.cols(), kd = l.rows() - 1;
  for (Index i = n; i-- > 0;) {
    double s = y(i);
    for (Index k = i + 1; k <= std::min(n - 1, i + kd); ++k) s -= l(k - i, i) * y(k);
    y(i) = s / l(0, i);
  }
}

}  // namespace ff
