// Eigen-solver dispatch: Eigen's solvers for small orders, LAPACK's zgeev, dgeev and dggev for larger ones; LAPACK's
// dsyevr, dsbgv and SVDs where the library is built with it.
#include "core/eigen_solvers.hpp"

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <vector>

#include "core/band_matrix.hpp"
#include "core/blas_threads.hpp"

#ifndef FEATHERFOLD_HAVE_LAPACK
#include <Eigen/SVD>
#endif

#ifdef FEATHERFOLD_HAVE_LAPACK
#include <complex>
// LAPACK's complex types as std::complex (the layout Eigen stores), as lapack.h allows
#define lapack_complex_float std::complex<float>
#define lapack_complex_double std::complex<double>
#include <lapacke.h>

// OpenBLAS's thread control (every OpenBLAS build has it; declared here rather than through the variant's cblas.h)
extern "C" void openblas_set_num_threads(int num_threads);
extern "C" int openblas_get_num_threads(void);
// Stops the worker threads (exported by the threaded builds, for OpenBLAS's own fork handler; weak: other builds
// may lack it). Later calls on one thread run in the caller.
extern "C" int blas_thread_shutdown_(void) __attribute__((weak));
#endif

namespace ff {
namespace {

// Orders from which LAPACK beats Eigen (measured on random matrices, docs/VALIDATION.md, Benchmarks): Eigen's
// unblocked Hessenberg reduction and its QZ lose to LAPACK's blocked ones as the order grows, while at small orders
// LAPACK's per-call set-up (balancing, workspace, norms) costs more than it saves.
constexpr Eigen::Index kComplexFrom = 24;
constexpr Eigen::Index kRealFrom = 16;
constexpr Eigen::Index kPencilFrom = 8;

bool use_lapack(EigenBackend b, Eigen::Index n, Eigen::Index from) {
  if (!lapack_available()) return false;
  const bool lapack = b == EigenBackend::lapack || (b == EigenBackend::automatic && n >= from);
  if (lapack) use_one_blas_thread();
  return lapack;
}

}  // namespace

// OpenBLAS runs on one thread unless the environment says otherwise (OPENBLAS_NUM_THREADS, GOTO_NUM_THREADS or
// OMP_NUM_THREADS, the variables OpenBLAS reads). featherfold runs independent points on its own pool (--jobs),
// and its matrices (tens to a few hundred) gain nothing from BLAS threads, whose idle threads spin in sched_yield:
// on the shared 2-core machine that made a k-method sweep 4.3x slower in wall time (docs/VALIDATION.md).
// openblas_set_num_threads only ever adds workers, so the ones started at load are stopped explicitly.
void use_one_blas_thread() {
#ifdef FEATHERFOLD_HAVE_LAPACK
  static std::once_flag once;
  std::call_once(once, [] {
    for (const char* v : {"OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS", "OMP_NUM_THREADS"})
      if (std::getenv(v) != nullptr) return;
    openblas_set_num_threads(1);
    if (blas_thread_shutdown_ != nullptr) blas_thread_shutdown_();
  });
#endif
}

bool lapack_available() {
#ifdef FEATHERFOLD_HAVE_LAPACK
  return true;
#else
  return false;
#endif
}
int blas_thread_count() {
#ifdef FEATHERFOLD_HAVE_LAPACK
  return openblas_get_num_threads();
#else
  return 1;
#endif
}
Eigen::Index lapack_from_size_complex() { return kComplexFrom; }
Eigen::Index lapack_from_size_real() { return kRealFrom; }
Eigen::Index lapack_from_size_pencil() { return kPencilFrom; }

bool ComplexEigenSolve::compute(const Eigen::MatrixXcd& a, bool vectors) {
  const Eigen::Index n = a.rows();
  if (!use_lapack(backend_, n, kComplexFrom) || n == 0) {
    eigen_.compute(a, vectors);
    if (eigen_.info() != Eigen::Success) return false;
    values_ = eigen_.eigenvalues();
    if (vectors) vectors_ = eigen_.eigenvectors();
    return true;
  }
#ifdef FEATHERFOLD_HAVE_LAPACK
  work_a_ = a;
  values_.resize(n);
  vectors_.resize(vectors ? n : 1, vectors ? n : 1);
  rwork_.resize(2 * n);
  const char jobvr = vectors ? 'V' : 'N';
  const auto ln = static_cast<lapack_int>(n);
  const auto ldvr = static_cast<lapack_int>(vectors_.rows());
  std::complex<double> query;
  std::complex<double> dummy;
  lapack_int info = LAPACKE_zgeev_work(LAPACK_COL_MAJOR, 'N', jobvr, ln, work_a_.data(), ln, values_.data(), &dummy, 1,
                                       vectors_.data(), ldvr, &query, -1, rwork_.data());
  if (info != 0) return false;
  const auto lwork = std::max<lapack_int>(static_cast<lapack_int>(query.real()), 2 * ln);
  if (work_.size() < lwork) work_.resize(lwork);
  info = LAPACKE_zgeev_work(LAPACK_COL_MAJOR, 'N', jobvr, ln, work_a_.data(), ln, values_.data(), &dummy, 1,
                            vectors_.data(), ldvr, work_.data(), static_cast<lapack_int>(work_.size()), rwork_.data());
  return info == 0;
#else
  return false;
#endif
}

bool RealEigenSolve::compute(const Eigen::MatrixXd& a, bool vectors) {
  const Eigen::Index n = a.rows();
  if (!use_lapack(backend_, n, kRealFrom) || n == 0) {
    eigen_.compute(a, vectors);
    if (eigen_.info() != Eigen::Success) return false;
    values_ = eigen_.eigenvalues();
    if (vectors) vectors_ = eigen_.eigenvectors();
    return true;
  }
#ifdef FEATHERFOLD_HAVE_LAPACK
  work_a_ = a;
  wr_.resize(n);
  wi_.resize(n);
  work_vr_.resize(vectors ? n : 1, vectors ? n : 1);
  const char jobvr = vectors ? 'V' : 'N';
  const auto ln = static_cast<lapack_int>(n);
  const auto ldvr = static_cast<lapack_int>(work_vr_.rows());
  double query = 0.0, dummy = 0.0;
  lapack_int info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', jobvr, ln, work_a_.data(), ln, wr_.data(), wi_.data(), &dummy, 1,
                                       work_vr_.data(), ldvr, &query, -1);
  if (info != 0) return false;
  const auto lwork = std::max<lapack_int>(static_cast<lapack_int>(query), 4 * ln);
  if (work_.size() < lwork) work_.resize(lwork);
  info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', jobvr, ln, work_a_.data(), ln, wr_.data(), wi_.data(), &dummy, 1,
                            work_vr_.data(), ldvr, work_.data(), static_cast<lapack_int>(work_.size()));
  if (info != 0) return false;
  values_.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) values_(j) = {wr_(j), wi_(j)};
  if (vectors) {
    // a complex pair is stored as (Re v, Im v) in columns j, j+1 (dgeev), already of unit 2-norm
    vectors_.resize(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      if (wi_(j) == 0.0) {
        vectors_.col(j) = work_vr_.col(j).cast<std::complex<double>>();
      } else if (j + 1 < n) {
        for (Eigen::Index i = 0; i < n; ++i) {
          vectors_(i, j) = {work_vr_(i, j), work_vr_(i, j + 1)};
          vectors_(i, j + 1) = {work_vr_(i, j), -work_vr_(i, j + 1)};
        }
        ++j;
      }
    }
  }
  return true;
#else
  return false;
#endif
}

bool generalized_eigenvalues(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::VectorXcd& alphas,
                             Eigen::VectorXd& betas, EigenBackend backend) {
  const Eigen::Index n = a.rows();
  if (!use_lapack(backend, n, kPencilFrom) || n == 0) {
    Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> ges(a, b, false);
    if (ges.info() != Eigen::Success) return false;
    alphas = ges.alphas();
    betas = ges.betas();
    return true;
  }
#ifdef FEATHERFOLD_HAVE_LAPACK
  Eigen::MatrixXd wa = a, wb = b;
  Eigen::VectorXd ar(n), ai(n);
  betas.resize(n);
  const auto ln = static_cast<lapack_int>(n);
  double dummy = 0.0;
  const lapack_int info = LAPACKE_dggev(LAPACK_COL_MAJOR, 'N', 'N', ln, wa.data(), ln, wb.data(), ln, ar.data(), ai.data(),
                                        betas.data(), &dummy, 1, &dummy, 1);
  if (info != 0) return false;
  alphas.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) alphas(j) = {ar(j), ai(j)};
  return true;
#else
  return false;
#endif
}

// Without LAPACK, Eigen's BDCSVD; with it, dgesdd, whose compiled code replaces Eigen's costliest template to
// compile (BDCSVD: about 30 s of the -O3 build and 80 s of the sanitizer build, docs/VALIDATION.md).
SymmetricEigen symmetric_eigen_largest(const Eigen::MatrixXd& a, Eigen::Index count) {
  const Eigen::Index n = a.rows();
  count = std::clamp<Eigen::Index>(count, 0, n);
  SymmetricEigen r;
  if (count == 0) {
    r.values.resize(0);
    r.vectors.resize(n, 0);
    r.ok = true;
    return r;
  }
#ifdef FEATHERFOLD_HAVE_LAPACK
  use_one_blas_thread();
  Eigen::MatrixXd work = a;
  Eigen::VectorXd w(n);
  r.vectors.resize(n, count);
  std::vector<lapack_int> support(2 * static_cast<std::size_t>(count));
  lapack_int found = 0;
  const auto ln = static_cast<lapack_int>(n);
  const lapack_int info = LAPACKE_dsyevr(LAPACK_COL_MAJOR, 'V', 'I', 'L', ln, work.data(), ln, 0.0, 0.0,
                                         static_cast<lapack_int>(n - count + 1), ln, 0.0, &found, w.data(),
                                         r.vectors.data(), ln, support.data());
  r.ok = info == 0 && found == static_cast<lapack_int>(count);
  r.values = w.head(count);
#else
  const SymmetricEigen all = symmetric_eigen(a, true);
  r.ok = all.ok;
  if (r.ok) {
    r.values = all.values.tail(count);
    r.vectors = all.vectors.rightCols(count);
  }
#endif
  return r;
}

SymmetricEigen banded_generalized_eigenvalues(const Eigen::MatrixXd& a_band, const Eigen::MatrixXd& b_band) {
  SymmetricEigen r;
  const Eigen::Index n = a_band.cols();
  if (b_band.cols() != n || b_band.rows() > a_band.rows()) return r;
  if (n == 0) {
    r.values.resize(0);
    r.ok = true;
    return r;
  }
#ifdef FEATHERFOLD_HAVE_LAPACK
  use_one_blas_thread();
  Eigen::MatrixXd ab = a_band, bb = b_band;
  r.values.resize(n);
  double dummy = 0.0;
  const lapack_int info = LAPACKE_dsbgv(LAPACK_COL_MAJOR, 'N', 'L', static_cast<lapack_int>(n),
                                        static_cast<lapack_int>(ab.rows() - 1), static_cast<lapack_int>(bb.rows() - 1),
                                        ab.data(), static_cast<lapack_int>(ab.rows()), bb.data(),
                                        static_cast<lapack_int>(bb.rows()), r.values.data(), &dummy, 1);
  r.ok = info == 0;
  return r;
#else
  return generalized_symmetric_eigen(symmetric_from_band(a_band), symmetric_from_band(b_band), false);  // B checked there
#endif
}

ThinSvd thin_svd(const Eigen::MatrixXd& a) {
  ThinSvd r;
  const Eigen::Index m = a.rows(), n = a.cols(), k = std::min(m, n);
  if (k == 0) {
    r.u.resize(m, 0);
    r.v.resize(n, 0);
    r.ok = true;
    return r;
  }
#ifdef FEATHERFOLD_HAVE_LAPACK
  use_one_blas_thread();
  Eigen::MatrixXd work = a, vt(k, n);
  r.singular_values.resize(k);
  r.u.resize(m, k);
  const lapack_int info = LAPACKE_dgesdd(LAPACK_COL_MAJOR, 'S', static_cast<lapack_int>(m), static_cast<lapack_int>(n),
                                         work.data(), static_cast<lapack_int>(m), r.singular_values.data(), r.u.data(),
                                         static_cast<lapack_int>(m), vt.data(), static_cast<lapack_int>(k));
  r.ok = info == 0;
  r.v = vt.transpose();
#else
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  r.ok = svd.info() == Eigen::Success;
  r.singular_values = svd.singularValues();
  r.u = svd.matrixU();
  r.v = svd.matrixV();
#endif
  return r;
}

ComplexSvd complex_svd(const Eigen::MatrixXcd& a, bool full_u, bool full_v) {
  ComplexSvd r;
  const Eigen::Index m = a.rows(), n = a.cols(), k = std::min(m, n);
  if (k == 0) {
    r.u = full_u ? Eigen::MatrixXcd::Identity(m, m) : Eigen::MatrixXcd();
    r.v = full_v ? Eigen::MatrixXcd::Identity(n, n) : Eigen::MatrixXcd();
    r.ok = true;
    return r;
  }
#ifdef FEATHERFOLD_HAVE_LAPACK
  use_one_blas_thread();
  Eigen::MatrixXcd work = a, vh;
  r.singular_values.resize(k);
  if (full_u) r.u.resize(m, m);
  if (full_v) vh.resize(n, n);
  Eigen::VectorXd superb(std::max<Eigen::Index>(k - 1, 1));
  std::complex<double> dummy;
  const lapack_int info = LAPACKE_zgesvd(
      LAPACK_COL_MAJOR, full_u ? 'A' : 'N', full_v ? 'A' : 'N', static_cast<lapack_int>(m), static_cast<lapack_int>(n),
      work.data(), static_cast<lapack_int>(m), r.singular_values.data(), full_u ? r.u.data() : &dummy,
      full_u ? static_cast<lapack_int>(m) : 1, full_v ? vh.data() : &dummy, full_v ? static_cast<lapack_int>(n) : 1,
      superb.data());
  r.ok = info == 0;
  if (full_v) r.v = vh.adjoint();
#else
  unsigned options = 0;
  if (full_u) options |= Eigen::ComputeFullU;
  if (full_v) options |= Eigen::ComputeFullV;
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(a, options);
  r.ok = svd.info() == Eigen::Success;
  r.singular_values = svd.singularValues();
  if (full_u) r.u = svd.matrixU();
  if (full_v) r.v = svd.matrixV();
#endif
  return r;
}

}  // namespace ff
