// Symmetric band matrices in LAPACK's lower band storage: the dense matrix, Cholesky factor, substitutions and
// quadratic form (the finite-element blade modes' K and M; banded_generalized_eigenvalues takes the same storage).
#pragma once

#include <Eigen/Core>

namespace ff {

// Storage: a (kd + 1) x n matrix with band(i - j, j) = A(i, j) for 0 <= i - j <= kd (kd the half-bandwidth).

/// The dense symmetric matrix of a band matrix.
[[nodiscard]] Eigen::MatrixXd symmetric_from_band(const Eigen::MatrixXd& band);

/// x' A x.
[[nodiscard]] double band_quadratic_form(const Eigen::MatrixXd& band, const Eigen::VectorXd& x);

/// In place: the Cholesky factor L of A = L L' (the same bandwidth); false when A is not positive definite.
[[nodiscard]] bool band_cholesky(Eigen::MatrixXd& band);

/// In place X <- X L^-T for a band Cholesky factor L (column by column).
void band_solve_right_transpose(const Eigen::MatrixXd& l, Eigen::MatrixXd& x);

/// In place y <- L^-T y (back substitution) for a band Cholesky factor L.
void band_solve_transpose(const Eigen::MatrixXd& l, Eigen::Ref<Eigen::VectorXd> y);

}  // namespace ff
