// The thread pool (order of results, exceptions, progress, worker indices), the eigen-solver dispatch (LAPACK against Eigen), the
// thin SVD and the flutter solvers' independence of the thread count.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "analysis/flutter/k_method.hpp"
#include "analysis/flutter/pk_method.hpp"
#include "core/band_matrix.hpp"
#include "core/decompositions.hpp"
#include "core/eigen_solvers.hpp"
#include "core/thread_pool.hpp"
#include "core/units.hpp"
#include "flutter_test_models.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace {

TEST(ThreadPool, EveryIndexOnceAndProgressInOrder) {
  for (int jobs : {1, 2, 3}) {
    std::vector<int> hits(50, 0);
    std::vector<std::size_t> done;
    ff::parallel_for(hits.size(), jobs, [&](std::size_t i) { ++hits[i]; }, [&](std::size_t i) { done.push_back(i); });
    for (int h : hits) EXPECT_EQ(h, 1);
    ASSERT_EQ(done.size(), hits.size());
    for (std::size_t i = 0; i < done.size(); ++i) EXPECT_EQ(done[i], i);
  }
}

TEST(ThreadPool, RethrowsTheLowestFailingIndex) {
  // indices 7 and 3 fail: a single thread meets 3 first, so must any thread count
  for (int jobs : {1, 2, 4}) {
    try {
      ff::parallel_for(20, jobs, [](std::size_t i) {
        if (i == 7 || i == 3) throw std::runtime_error("index " + std::to_string(i));
      });
      ADD_FAILURE() << "no exception with " << jobs << " jobs";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "index 3");
    }
  }
}

TEST(ThreadPool, EachWorkerIndexIsOneThreadsOwn) {
  // a per-thread workspace by worker index: no two iterations of one worker at once, one worker with one job
  for (int jobs : {1, 2, 3}) {
    const std::size_t workers = ff::worker_count(40, jobs);
    EXPECT_EQ(workers, static_cast<std::size_t>(jobs));
    std::vector<std::atomic<int>> busy(workers);
    std::vector<std::size_t> worker_of(40, workers);
    std::atomic<bool> overlap{false};
    ff::parallel_for_workers(40, jobs, [&](std::size_t i, std::size_t w) {
      ASSERT_LT(w, workers);
      if (busy[w].fetch_add(1) != 0) overlap = true;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      worker_of[i] = w;
      busy[w].fetch_sub(1);
    });
    EXPECT_FALSE(overlap.load()) << jobs << " jobs";
    if (jobs == 1) {
      for (std::size_t w : worker_of) EXPECT_EQ(w, 0u);
    }
  }
  EXPECT_EQ(ff::worker_count(0, 4), 1u);
  EXPECT_EQ(ff::worker_count(3, 8), 3u);
}

Eigen::MatrixXcd random_complex(Eigen::Index n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXcd a(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) a(i, j) = {u(gen), u(gen)};
  return a;
}

// Both backends must give the same spectrum (to round-off of the matrix norm) and true eigenpairs.
TEST(EigenSolvers, LapackAndEigenAgreeOnAComplexMatrix) {
  if (!ff::lapack_available()) GTEST_SKIP() << "built without LAPACK";
  const Eigen::MatrixXcd a = random_complex(60, 7);
  ff::ComplexEigenSolve le(ff::EigenBackend::lapack), ee(ff::EigenBackend::eigen);
  ASSERT_TRUE(le.compute(a, true));
  ASSERT_TRUE(ee.compute(a, true));
  const double tol = 1e-11 * a.norm();
  for (Eigen::Index j = 0; j < a.rows(); ++j) {
    const std::complex<double> l = le.eigenvalues()(j);
    double nearest = 1e300;
    for (Eigen::Index i = 0; i < a.rows(); ++i) nearest = std::min(nearest, std::abs(ee.eigenvalues()(i) - l));
    EXPECT_LT(nearest, tol);
    EXPECT_NEAR(le.eigenvectors().col(j).norm(), 1.0, 1e-12);
    EXPECT_LT((a * le.eigenvectors().col(j) - l * le.eigenvectors().col(j)).norm(), tol);
  }
}

TEST(EigenSolvers, LapackRealPairsAreTrueEigenvectors) {
  if (!ff::lapack_available()) GTEST_SKIP() << "built without LAPACK";
  const Eigen::MatrixXd a = random_complex(50, 3).real();
  ff::RealEigenSolve le(ff::EigenBackend::lapack);
  ASSERT_TRUE(le.compute(a, true));
  const Eigen::MatrixXcd ac = a.cast<std::complex<double>>();
  for (Eigen::Index j = 0; j < a.rows(); ++j) {
    const auto v = le.eigenvectors().col(j);
    EXPECT_NEAR(v.norm(), 1.0, 1e-12);
    EXPECT_LT((ac * v - le.eigenvalues()(j) * v).norm(), 1e-11 * a.norm());
  }
}

// OpenBLAS on one thread after the first LAPACK solve (core/eigen_solvers.cpp: the pool of independent points is
// the parallelism; BLAS threads would oversubscribe the cores). OpenBLAS's default is the core count, so on this
// 2-core machine the test fails without the call (checked); on one core it cannot fail.
TEST(EigenSolvers, LapackRunsOpenBlasOnOneThread) {
  if (!ff::lapack_available()) GTEST_SKIP() << "built without LAPACK";
  for (const char* v : {"OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS", "OMP_NUM_THREADS"})
    if (std::getenv(v) != nullptr) GTEST_SKIP() << v << " is set: OpenBLAS keeps it";
  ff::ComplexEigenSolve le(ff::EigenBackend::lapack);
  ASSERT_TRUE(le.compute(random_complex(30, 5), false));
  EXPECT_EQ(ff::blas_thread_count(), 1);
}

// The test program stopped OpenBLAS's idle workers as it started (app/one_blas_thread.cpp), so the process has
// gtest's thread only (every thread pool of the other tests is joined when it is destroyed). Without that,
// OpenBLAS keeps one worker per further core from its load on, so on this 2-core machine the process has 2 threads
// and the test fails (checked); on one core it cannot fail.
TEST(EigenSolvers, ProgramStopsOpenBlasWorkersAtStart) {
  if (!ff::lapack_available()) GTEST_SKIP() << "built without LAPACK";
  for (const char* v : {"OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS", "OMP_NUM_THREADS"})
    if (std::getenv(v) != nullptr) GTEST_SKIP() << v << " is set: OpenBLAS keeps it";
  std::size_t threads = 0;
  for ([[maybe_unused]] const auto& task : std::filesystem::directory_iterator("/proc/self/task")) ++threads;
  EXPECT_EQ(threads, 1u);
  EXPECT_EQ(ff::blas_thread_count(), 1);
}

TEST(EigenSolvers, LapackAndEigenPencilsAgree) {
  if (!ff::lapack_available()) GTEST_SKIP() << "built without LAPACK";
  Eigen::MatrixXd a = random_complex(30, 11).real(), b = Eigen::MatrixXd::Identity(30, 30);
  b(29, 29) = 0.0;  // one infinite eigenvalue, as in the Rosenbrock pencils of the transfer-function zeros
  Eigen::VectorXcd al, ae;
  Eigen::VectorXd bl, be;
  ASSERT_TRUE(ff::generalized_eigenvalues(a, b, al, bl, ff::EigenBackend::lapack));
  ASSERT_TRUE(ff::generalized_eigenvalues(a, b, ae, be, ff::EigenBackend::eigen));
  int finite = 0;
  for (Eigen::Index j = 0; j < al.size(); ++j) {
    if (std::abs(bl(j)) < 1e-12 * a.norm()) continue;
    ++finite;
    const std::complex<double> z = al(j) / bl(j);
    double nearest = 1e300;
    for (Eigen::Index i = 0; i < ae.size(); ++i)
      if (std::abs(be(i)) > 1e-12 * a.norm()) nearest = std::min(nearest, std::abs(ae(i) / be(i) - z));
    EXPECT_LT(nearest, 1e-9 * std::max(1.0, std::abs(z)));
  }
  EXPECT_EQ(finite, 29);
}

// The thin SVD (dgesdd with LAPACK, BDCSVD without) on a tall, a wide and a rank-3 matrix: A = U S V' and U, V
// orthonormal to round-off (1e-13 of the norm: 10^2 eps for orders of ten), s descending, and s^2 the eigenvalues
// of A'A from the symmetric eigen-solver (an independent algorithm: tridiagonal QR; its error is eps s_max^2).
TEST(ThinSvd, FactorsAndMatchesTheEigenvaluesOfTheNormalMatrix) {
  const Eigen::MatrixXd tall = random_complex(9, 13).real().leftCols(6);
  const Eigen::MatrixXd rank3 = tall.leftCols(3) * random_complex(3, 17).real().topRows(3).leftCols(3) *
                                random_complex(9, 19).real().topRows(3).leftCols(5);
  for (const Eigen::MatrixXd& a : {tall, Eigen::MatrixXd(tall.transpose()), rank3}) {
    const ff::ThinSvd svd = ff::thin_svd(a);
    ASSERT_TRUE(svd.ok);
    const Eigen::Index k = std::min(a.rows(), a.cols());
    ASSERT_EQ(svd.singular_values.size(), k);
    ASSERT_EQ(svd.u.cols(), k);
    ASSERT_EQ(svd.v.cols(), k);
    const double tol = 1e-13 * a.norm();
    EXPECT_LT((svd.u * svd.singular_values.asDiagonal() * svd.v.transpose() - a).norm(), tol);
    EXPECT_LT((svd.u.transpose() * svd.u - Eigen::MatrixXd::Identity(k, k)).norm(), 1e-13);
    EXPECT_LT((svd.v.transpose() * svd.v - Eigen::MatrixXd::Identity(k, k)).norm(), 1e-13);
    for (Eigen::Index i = 1; i < k; ++i) EXPECT_LE(svd.singular_values(i), svd.singular_values(i - 1));
    const Eigen::MatrixXd normal = a.cols() == k ? Eigen::MatrixXd(a.transpose() * a) : Eigen::MatrixXd(a * a.transpose());
    const ff::SymmetricEigen eig = ff::symmetric_eigen(normal, false);  // ascending
    ASSERT_TRUE(eig.ok);
    const double s0 = svd.singular_values(0);
    for (Eigen::Index i = 0; i < k; ++i)
      EXPECT_NEAR(svd.singular_values(i) * svd.singular_values(i), eig.values(k - 1 - i), 1e-13 * s0 * s0);
  }
  const ff::ThinSvd r3 = ff::thin_svd(rank3);
  EXPECT_LT(r3.singular_values(3), 1e-13 * r3.singular_values(0));  // rank 3 of 5 (round-off: a few eps)
  EXPECT_GT(r3.singular_values(2), 1e-3 * r3.singular_values(0));
}

// The wanted eigenpairs only (dsyevr with LAPACK): the second-difference matrix tridiag(-1, 2, -1) of order n has the
// eigenvalues 2 - 2 cos(j pi / (n + 1)) and the sine vectors sin(i j pi / (n + 1)); its 6 largest of n = 120 and the
// whole spectrum of a 7 x 7 one, each pair A v = lambda v and orthonormal to round-off (tolerance 1e-13 of |A|).
TEST(SymmetricEigenLargest, TheWantedPairsOfTheSecondDifferenceMatrix) {
  for (const auto& [n, count] : {std::pair<Eigen::Index, Eigen::Index>{120, 6}, {7, 7}, {5, 0}}) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      a(i, i) = 2.0;
      if (i + 1 < n) a(i, i + 1) = a(i + 1, i) = -1.0;
    }
    const ff::SymmetricEigen e = ff::symmetric_eigen_largest(a, count);
    ASSERT_TRUE(e.ok);
    ASSERT_EQ(e.values.size(), count);
    ASSERT_EQ(e.vectors.cols(), count);
    for (Eigen::Index k = 0; k < count; ++k) {
      const Eigen::Index j = n - count + 1 + k;  // ascending: the largest last
      const double exact = 2.0 - 2.0 * std::cos(static_cast<double>(j) * ff::kPi / static_cast<double>(n + 1));
      EXPECT_NEAR(e.values(k), exact, 1e-13 * 4.0) << "n " << n << ", eigenvalue " << j;
      EXPECT_LT((a * e.vectors.col(k) - e.values(k) * e.vectors.col(k)).norm(), 1e-13 * 4.0);
    }
    EXPECT_LT((e.vectors.transpose() * e.vectors - Eigen::MatrixXd::Identity(count, count)).norm(), 1e-13);
  }
}

// The eigenvalues of a banded pencil (dsbgv with LAPACK, the dense generalized solver without) against the dense
// solver on the same matrices: a random pencil of half-bandwidth 3 with eigenvalues spread over 1e-2..1e5, to
// round-off of the largest (the accuracy of either direct solution); and a B that is not positive definite.
TEST(BandedGeneralizedEigenvalues, AgreeWithTheDenseSolution) {
  const Eigen::Index n = 40, kd = 3;
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd a_band = Eigen::MatrixXd::Zero(kd + 1, n), b_band = Eigen::MatrixXd::Zero(kd + 1, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index d = 0; d <= kd && j + d < n; ++d) {
      a_band(d, j) = u(gen);
      b_band(d, j) = 0.2 * u(gen);
    }
  for (Eigen::Index j = 0; j < n; ++j) {
    a_band(0, j) += std::pow(10.0, -2.0 + 7.0 * static_cast<double>(j) / static_cast<double>(n - 1));
    b_band(0, j) += 2.0;
  }
  const Eigen::MatrixXd a = ff::symmetric_from_band(a_band), b = ff::symmetric_from_band(b_band);
  EXPECT_EQ(a(2, 5), a_band(3, 2));
  EXPECT_EQ(a(5, 2), a_band(3, 2));
  EXPECT_EQ(a(0, 4), 0.0);
  const ff::SymmetricEigen banded = ff::banded_generalized_eigenvalues(a_band, b_band);
  const ff::SymmetricEigen dense = ff::generalized_symmetric_eigen(a, b, false);
  ASSERT_TRUE(banded.ok && dense.ok);
  ASSERT_EQ(banded.values.size(), n);
  const double scale = dense.values.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < n; ++i) EXPECT_NEAR(banded.values(i), dense.values(i), 1e-13 * scale) << i;
  for (Eigen::Index i = 1; i < n; ++i) EXPECT_LE(banded.values(i - 1), banded.values(i));
  Eigen::MatrixXd indefinite = b_band;
  indefinite(0, 10) = -3.0;
  EXPECT_FALSE(ff::banded_generalized_eigenvalues(a_band, indefinite).ok);
  // the dense solution reports the indefinite B too (Eigen's solver alone would return a spectrum)
  EXPECT_FALSE(ff::generalized_symmetric_eigen(a, ff::symmetric_from_band(indefinite), false).ok);
  EXPECT_FALSE(ff::generalized_symmetric_eigen(a, ff::symmetric_from_band(indefinite), true).ok);
}

// The complex SVD (zgesvd with LAPACK, JacobiSVD without) with full U and V: both unitary, A = U S V^H to
// round-off, s descending; each factor alone is the same factorization's (singular values equal to round-off).
TEST(ComplexSvd, FullFactorsAreUnitaryAndReproduceTheMatrix) {
  const Eigen::MatrixXcd a = random_complex(7, 23).leftCols(4);
  const ff::ComplexSvd svd = ff::complex_svd(a, true, true);
  ASSERT_TRUE(svd.ok);
  ASSERT_EQ(svd.u.rows(), 7);
  ASSERT_EQ(svd.u.cols(), 7);
  ASSERT_EQ(svd.v.rows(), 4);
  ASSERT_EQ(svd.v.cols(), 4);
  EXPECT_LT((svd.u.adjoint() * svd.u - Eigen::MatrixXcd::Identity(7, 7)).norm(), 1e-13);
  EXPECT_LT((svd.v.adjoint() * svd.v - Eigen::MatrixXcd::Identity(4, 4)).norm(), 1e-13);
  const Eigen::MatrixXcd us = svd.u.leftCols(4) * svd.singular_values.cast<std::complex<double>>().asDiagonal();
  EXPECT_LT((us * svd.v.adjoint() - a).norm(), 1e-13 * a.norm());
  for (Eigen::Index i = 1; i < 4; ++i) EXPECT_LE(svd.singular_values(i), svd.singular_values(i - 1));
  const ff::ComplexSvd only_v = ff::complex_svd(a, false, true), only_u = ff::complex_svd(a, true, false);
  ASSERT_TRUE(only_v.ok && only_u.ok);
  EXPECT_EQ(only_v.u.size(), 0);
  EXPECT_EQ(only_u.v.size(), 0);
  EXPECT_LT((only_v.singular_values - svd.singular_values).norm(), 1e-13 * a.norm());
  EXPECT_LT((only_u.singular_values - svd.singular_values).norm(), 1e-13 * a.norm());
}

void expect_same(const ff::analysis::FlutterResult& a, const ff::analysis::FlutterResult& b) {
  ASSERT_EQ(a.modes.size(), b.modes.size());
  for (std::size_t m = 0; m < a.modes.size(); ++m) {
    EXPECT_EQ(a.modes[m].name, b.modes[m].name);
    ASSERT_EQ(a.modes[m].points.size(), b.modes[m].points.size());
    for (std::size_t i = 0; i < a.modes[m].points.size(); ++i) {
      const auto &p = a.modes[m].points[i], &q = b.modes[m].points[i];
      EXPECT_EQ(p.eigenvalue, q.eigenvalue);  // bit for bit
      EXPECT_EQ(p.velocity, q.velocity);
      EXPECT_EQ(p.valid, q.valid);
    }
  }
  EXPECT_EQ(a.summary.counters.iterations, b.summary.counters.iterations);
  EXPECT_EQ(a.summary.message, b.summary.message);
}

// The threads change who computes, never what: one and two jobs give the same bits.
TEST(FlutterJobs, KMethodAndPkIdenticalForOneAndTwoJobs) {
  const auto model = fftest::uniform_wing_model({});
  ff::analysis::KMethodOptions ko;
  ko.density = 1.225;
  for (int i = 0; i < 40; ++i) ko.reduced_frequencies.push_back(2.0 * std::pow(0.02 / 2.0, i / 39.0));
  auto k1 = ko, k2 = ko;
  k1.jobs = 1;
  k2.jobs = 2;
  expect_same(ff::analysis::solve_k_method(model, k1), ff::analysis::solve_k_method(model, k2));
  ff::analysis::PkOptions po;
  po.density = 1.225;
  for (int i = 1; i <= 12; ++i) po.velocities.push_back(15.0 * i);
  po.mode_count = 6;
  auto p1 = po, p2 = po;
  p1.jobs = 1;
  p2.jobs = 2;
  expect_same(ff::analysis::solve_pk_method(model, p1), ff::analysis::solve_pk_method(model, p2));
}

}  // namespace

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
