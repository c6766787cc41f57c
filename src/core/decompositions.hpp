// Dense symmetric eigen-solutions, compiled once (core/decompositions.cpp) for every user.
#pragma once

#include <Eigen/Core>

namespace ff {

/// Eigenvalues (ascending) and, if asked, eigenvectors of a symmetric or symmetric-definite problem.
/// `ok` is false when the iteration did not converge (or B was not positive definite).
struct SymmetricEigen {
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;  ///< columns; orthonormal (A x = lambda x) or B-orthonormal (A x = lambda B x)
  bool ok = false;
};

/// A x = lambda x, A symmetric (only its lower triangle is read): Eigen's SelfAdjointEigenSolver.
[[nodiscard]] SymmetricEigen symmetric_eigen(const Eigen::MatrixXd& a, bool vectors = true);

/// A x = lambda B x, A symmetric, B symmetric positive definite: Eigen's GeneralizedSelfAdjointEigenSolver
/// (Cholesky of B, then the standard problem).
[[nodiscard]] SymmetricEigen generalized_symmetric_eigen(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                                         bool vectors = true);

}  // namespace ff
