// The symmetric eigen-solutions' template code lives in this one file: each Eigen solver is instantiated once
// per build instead of once in every file (or unity batch) that solves (compile times: docs/VALIDATION.md).
#include "core/decompositions.hpp"

#include <Eigen/Eigenvalues>

namespace ff {
namespace {

template <class Solver>
SymmetricEigen result_of(const Solver& es, bool vectors) {
  SymmetricEigen r;
  r.ok = es.info() == Eigen::Success;
  if (!r.ok) return r;
  r.values = es.eigenvalues();
  if (vectors) r.vectors = es.eigenvectors();
  return r;
}

}  // namespace

SymmetricEigen symmetric_eigen(const Eigen::MatrixXd& a, bool vectors) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(a, vectors ? Eigen::ComputeEigenvectors
                                                                      : Eigen::EigenvaluesOnly);
  return result_of(es, vectors);
}

SymmetricEigen generalized_symmetric_eigen(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, bool vectors) {
  // Eigen's solver factors B without reporting a failed factorization (its info() is the standard problem's), so
  // B is checked here: an indefinite or singular B is `ok` false, not a spectrum of garbage.
  if (Eigen::LLT<Eigen::MatrixXd>(b).info() != Eigen::Success) return {};
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(
      a, b, (vectors ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly) | Eigen::Ax_lBx);
  return result_of(es, vectors);
}

}  // namespace ff
