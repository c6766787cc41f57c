// The decompositions' template code lives in this one file: each Eigen solver is instantiated once per
// build instead of once in every file (or unity batch) that solves (compile times: docs/VALIDATION.md).
#include "core/decompositions.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace ff {

SymmetricEigen symmetric_eigen(const Eigen::MatrixXd& a, bool vectors) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(a, vectors ? Eigen::ComputeEigenvectors
                                                                      : Eigen::EigenvaluesOnly);
  SymmetricEigen r;
  r.ok = es.info() == Eigen::Success;
  if (!r.ok) return r;
  r.values = es.eigenvalues();
  if (vectors) r.vectors = es.eigenvectors();
  return r;
}

SymmetricEigen generalized_symmetric_eigen(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, bool vectors) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(
      a, b, (vectors ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly) | Eigen::Ax_lBx);
  SymmetricEigen r;
  r.ok = es.info() == Eigen::Success;
  if (!r.ok) return r;
  r.values = es.eigenvalues();
  if (vectors) r.vectors = es.eigenvectors();
  return r;
}

ThinSvd thin_svd(const Eigen::MatrixXd& a) {
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  return {svd.singularValues(), svd.matrixU(), svd.matrixV()};
}

}  // namespace ff
