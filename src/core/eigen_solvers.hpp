// Dense eigen-solutions of the flutter and response analyses (Eigen for small matrices, LAPACK above a size), the
// wanted pairs of a symmetric eigenproblem, the eigenvalues of a banded symmetric pencil and the singular value
// decompositions (LAPACK where built with it).
#pragma once

#include <complex>

#include <Eigen/Dense>

#include "core/decompositions.hpp"

namespace ff {

/// Which implementation solves: automatic picks by size (Eigen below, LAPACK from lapack_from_size() up).
enum class EigenBackend { automatic, eigen, lapack };

/// True when the library was built with LAPACK (LAPACKE over OpenBLAS); otherwise every solve uses Eigen.
[[nodiscard]] bool lapack_available();
/// Threads OpenBLAS uses (1 without LAPACK). The first LAPACK solve sets it to 1 unless OPENBLAS_NUM_THREADS,
/// GOTO_NUM_THREADS or OMP_NUM_THREADS is set: featherfold's parallelism is its own pool of independent points.
[[nodiscard]] int blas_thread_count();
/// Smallest order at which `automatic` uses LAPACK for a complex general matrix (zgeev), a real general matrix
/// (dgeev) and a real pencil (dggev). Measured on the benchmark models (docs/VALIDATION.md, benchmarks).
[[nodiscard]] Eigen::Index lapack_from_size_complex();
[[nodiscard]] Eigen::Index lapack_from_size_real();
[[nodiscard]] Eigen::Index lapack_from_size_pencil();

/// Eigenvalues (and right eigenvectors, unit 2-norm columns) of a complex general matrix. Keeps its
/// workspace between calls: one object per thread.
class ComplexEigenSolve {
 public:
  explicit ComplexEigenSolve(EigenBackend backend = EigenBackend::automatic) : backend_(backend) {}
  /// False when the QR iteration did not converge.
  bool compute(const Eigen::MatrixXcd& a, bool vectors);
  [[nodiscard]] const Eigen::VectorXcd& eigenvalues() const { return values_; }
  [[nodiscard]] const Eigen::MatrixXcd& eigenvectors() const { return vectors_; }

 private:
  EigenBackend backend_;
  Eigen::VectorXcd values_;
  Eigen::MatrixXcd vectors_, work_a_;
  Eigen::VectorXcd work_;
  Eigen::VectorXd rwork_;
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> eigen_;
};

/// Eigenvalues (and right eigenvectors as complex unit 2-norm columns) of a real general matrix.
class RealEigenSolve {
 public:
  explicit RealEigenSolve(EigenBackend backend = EigenBackend::automatic) : backend_(backend) {}
  bool compute(const Eigen::MatrixXd& a, bool vectors);
  [[nodiscard]] const Eigen::VectorXcd& eigenvalues() const { return values_; }
  [[nodiscard]] const Eigen::MatrixXcd& eigenvectors() const { return vectors_; }

 private:
  EigenBackend backend_;
  Eigen::VectorXcd values_;
  Eigen::MatrixXcd vectors_;
  Eigen::MatrixXd work_a_, work_vr_;
  Eigen::VectorXd wr_, wi_, work_;
  Eigen::EigenSolver<Eigen::MatrixXd> eigen_;
};

/// Generalized eigenvalues alpha_i / beta_i of the real pencil (a, b), eigenvalues only (beta_i = 0: infinite).
/// False when the QZ iteration did not converge.
bool generalized_eigenvalues(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::VectorXcd& alphas,
                             Eigen::VectorXd& betas, EigenBackend backend = EigenBackend::automatic);

/// The `count` largest eigenvalues (ascending) of A (symmetric, lower triangle read) and their orthonormal
/// eigenvectors: LAPACK's dsyevr (Householder tridiagonal reduction, MRRR for the wanted pairs only, their
/// back-transformation) where the library is built with LAPACK, else the last `count` of symmetric_eigen.
/// For a few modes of a large system this is several times cheaper than every pair.
[[nodiscard]] SymmetricEigen symmetric_eigen_largest(const Eigen::MatrixXd& a, Eigen::Index count);

/// Every eigenvalue (ascending, no vectors) of A x = lambda B x, A symmetric and B symmetric positive definite,
/// both in lower band storage (core/band_matrix.hpp; B's bandwidth at most A's): LAPACK's dsbgv (split Cholesky of B, reduction to a
/// banded standard problem and to tridiagonal form by rotations, O(n^2 kd)) where the library is built with
/// LAPACK, else generalized_symmetric_eigen of the dense matrices. `ok` is false when B is not positive definite
/// or the iteration did not converge.
[[nodiscard]] SymmetricEigen banded_generalized_eigenvalues(const Eigen::MatrixXd& a_band,
                                                            const Eigen::MatrixXd& b_band);

/// Thin singular value decomposition A = U diag(s) V' (s descending, U and V with min(rows, cols) orthonormal
/// columns): LAPACK's dgesdd where the library is built with LAPACK, otherwise Eigen's BDCSVD (the same
/// divide-and-conquer method). `ok` is false when the iteration did not converge.
struct ThinSvd {
  Eigen::VectorXd singular_values;
  Eigen::MatrixXd u, v;
  bool ok = false;
};
[[nodiscard]] ThinSvd thin_svd(const Eigen::MatrixXd& a);

/// Singular value decomposition of a complex matrix A = U diag(s) V^H (s descending) with the full square U
/// and/or V asked for (an empty matrix otherwise): LAPACK's zgesvd where the library is built with LAPACK,
/// otherwise Eigen's JacobiSVD. A singular vector is defined to a unit complex factor, which the backends choose
/// differently. `ok` is false when the iteration did not converge.
struct ComplexSvd {
  Eigen::VectorXd singular_values;
  Eigen::MatrixXcd u, v;
  bool ok = false;
};
[[nodiscard]] ComplexSvd complex_svd(const Eigen::MatrixXcd& a, bool full_u, bool full_v);

}  // namespace ff
