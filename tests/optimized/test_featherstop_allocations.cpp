// No heap allocation per feather-stop right-hand side or Jacobian once the workspace is sized (issue 14): the
// calls counted by the executable's own malloc. Optimized builds only (the sanitizers own malloc).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "allocation_counter.hpp"
#include "analysis/featherstop/featherstop_dynamics.hpp"
#include "featherstop_test_models.hpp"

namespace {

using namespace ff;
using namespace ff::featherstop;
namespace test_models = ff::featherstop::testing;

TEST(FeatherStopWorkspace, RightHandSideAndJacobianAllocateNothingPerCall) {
  if (!test_alloc::counting_available()) GTEST_SKIP() << "no allocation count in this build (a sanitizer or no glibc)";
  const FeatherStopDynamics d(test_models::semispan_like(true, true));
  DynamicsWorkspace ws(d);
  const Eigen::VectorXd x = test_models::busy_state(d);
  const int N = d.layout().state_size;
  Eigen::VectorXd xd(N);
  Eigen::MatrixXd J(N, N);
  ASSERT_TRUE(d.rhs(0.45, x.data(), false, xd.data(), ws));  // first calls may size internal buffers
  ASSERT_TRUE(d.jacobian(0.45, x.data(), false, J.data(), ws));
  const long before = test_alloc::count();
  for (int i = 0; i < 20; ++i) {
    (void)d.rhs(0.45 + 1e-3 * i, x.data(), false, xd.data(), ws);
    (void)d.rhs(0.45 + 1e-3 * i, x.data(), true, xd.data(), ws);
  }
  const long after_rhs = test_alloc::count();
  (void)d.jacobian(0.5, x.data(), false, J.data(), ws);
  const long after_jacobian = test_alloc::count();
  EXPECT_EQ(after_rhs - before, 0) << "heap allocations in 40 right-hand sides";
  EXPECT_EQ(after_jacobian - after_rhs, 0) << "heap allocations in one Jacobian";
}

}  // namespace
