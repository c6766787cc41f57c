// Galilean consistency of the gust forcing with the flutter model's streamwise strips: a uniform vertical gust w is
// the whole aircraft moving vertically at -w, on the folding model with the fuselage plunge free (D270A, semispan).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "analysis/flutter/folding_flutter.hpp"
#include "assembly/folding_structure.hpp"
#include "analysis/response/folding_response.hpp"
#include "io/gust_input.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace {

using namespace ff::analysis;
using namespace ff::assembly;  // the folding structure (assembly/folding_structure.hpp)
using ff::kDegToRad;

const std::string kExamples = FEATHERFOLD_EXAMPLES_DIR;

// The plunge velocity is taken from the in-vacuo rigid mode, whose elastic contamination by the eigen-solver is of order
// eps (omega_max / omega_1)^2 (eigenvector perturbation over the gap to the first elastic mode, mass-normalised); 10x
// that as the tolerance (1.6e-5 on the D270A deck, 20 modes).
constexpr double kEigenSafety = 10.0;
double tolerance(const ResponseSystem& s) {
  const auto& w = s.model.in_vacuo_frequencies();
  const double ratio = w(w.size() - 1) / w(1);
  return kEigenSafety * std::numeric_limits<double>::epsilon() * ratio * ratio;
}

struct Deck {
  std::string name, folding_case, speed, density, weight;
};

// D270A at 175 kt (examples/d270a/gust.yaml); the semispan model at its example speed with an assumed aircraft weight
// (the example runs without the freedom): the check holds for any weight, the mass does not enter it.
const Deck kDecks[] = {{"d270a", "d270a/folding.yaml", "3544.4", "1.1463e-7", "66000"},
                       {"semispan", "semispan/folding.yaml", "1293", "1.1463e-7", "400"}};

ResponseSystem plunge_free_system(const Deck& d, double fold_deg) {
  const auto c = ff::io::parse_folding_gust_case(
      fmt::format("units: in-lbf-s\ngust:\n  folding_case: {}\n  fold_angles_deg: [{}]\n  airspeeds: [{}]\n"
                  "  density: {}\n  modal_basis: 500\n  amplitude: 1\n  wing_chord: 12\n"
                  "  aircraft: {{weight: {}, rigid_body_vertical: true}}\n"
                  "  loads:\n    - {{name: lug, element: blade 1 element 1, end: i}}\n",
                  d.folding_case, fold_deg, d.speed, d.density, d.weight),
      "consistency.yaml", kExamples);
  const auto st = build_folding_structure(c.model, fold_deg * kDegToRad);
  return folding_response_system(st, c.request, c.request.airspeeds[0]);
}

// Modal coordinates of a unit downward velocity of the whole aircraft: mode 1 is the fuselage plunge (zero
// frequency, asserted by ResponseFolding.FuselageFreedomAddsOneRigidMode); it moves the first wing strip, whose normal
// is z (no dihedral), by its own amplitude.
Eigen::VectorXd unit_plunge(const ResponseSystem& s) {
  const double h = s.model.strips().front().motion(0, 0);
  return Eigen::VectorXd::Unit(s.model.size(), 0) / h;
}

double relative_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / std::max(a.norm(), b.norm());
}

TEST(ResponseGustConsistency, UniformGustIsTheAircraftPlungingAtMinusTheGust) {
  for (const auto& d : kDecks) {
    for (double fold : {0.0, 30.0, 60.0}) {
      SCOPED_TRACE(fmt::format("{} at {} deg fold", d.name, fold));
      const ResponseSystem s = plunge_free_system(d, fold);
      const Eigen::Index n = s.model.size();
      const auto ns = static_cast<Eigen::Index>(s.model.strips().size());
      const Eigen::VectorXd v = unit_plunge(s);
      const double tol = tolerance(s);
      // A rigid translation moves each strip along its normal by n.z: the gust's share (the report's 1/2 dY of
      // blades 2 and 3, note to eq. 214), with no pitch and no bending slope.
      for (std::size_t i = 0; i < s.gust.size(); ++i) {
        const auto& st = s.model.strips()[i];
        EXPECT_NEAR(st.motion.row(0).dot(v), s.gust[i].gust_factor, tol) << st.name;
        EXPECT_NEAR(st.motion.row(1).dot(v), 0.0, tol) << st.name;
      }
      Excitation e;
      e.has_gust = true;
      const Eigen::VectorXd unit_gust = Eigen::VectorXd::Ones(ns);

      // Quasi-steady: the gust force (eq. 214, per unit gust at every strip) = the force of a downward unit
      // velocity; a rigid displacement makes no force. Compared as accelerations (same mass matrix on both sides).
      const auto qs = build_state_space(s, e, StateSpaceOptions{false, false});
      const Eigen::VectorXd gust_qs = qs.b.middleRows(n, n) * unit_gust;
      const Eigen::VectorXd plunge_rate_qs = qs.a.block(n, n, n, n) * v;
      const double qs_diff = relative_difference(gust_qs, plunge_rate_qs);
      EXPECT_LT(qs_diff, tol);
      // displacement force against the plunge-rate force times V / b_r (the circulatory force scale of a unit angle)
      const double scale = s.speed / s.model.reference_semichord();
      const double displacement = (qs.a.block(n, 0, n, n) * v).norm() / (scale * plunge_rate_qs.norm());
      EXPECT_LT(displacement, tol);
      // The transfer-function method's gust forces (eq. 214, quasi_steady_input_forces) are the same vector: as a
      // generalized force input its acceleration is the gust's.
      Excitation tf_as_force;
      tf_as_force.forces.push_back({quasi_steady_input_forces(s, e) * unit_gust, {}});
      const auto qs_force = build_state_space(s, tf_as_force, StateSpaceOptions{false, false});
      const double tf_diff = relative_difference(qs_force.b.middleRows(n, n).col(0), gust_qs);
      EXPECT_LT(tf_diff, tol);

      // Lag states at their final value (Kussner for the gust, Wagner for the plunge rate: both tend to 1).
      const auto lag = build_state_space(s, e, StateSpaceOptions{true, true});
      const Eigen::Index nw = 2 * ns, z0 = 2 * n + nw;
      const Eigen::VectorXd kussner_ss =
          -lag.a.block(z0, z0, 2 * ns, 2 * ns).partialPivLu().solve(lag.b.middleRows(z0, 2 * ns) * unit_gust);
      const Eigen::VectorXd gust_final = lag.b.middleRows(n, n) * unit_gust + lag.a.block(n, z0, n, 2 * ns) * kussner_ss;
      const Eigen::VectorXd wagner_ss =
          -lag.a.block(2 * n, 2 * n, nw, nw).partialPivLu().solve(lag.a.block(2 * n, n, nw, n) * v);
      const Eigen::VectorXd plunge_final = lag.a.block(n, n, n, n) * v + lag.a.block(n, 2 * n, n, nw) * wagner_ss;
      const double lag_diff = relative_difference(gust_final, plunge_final);
      EXPECT_LT(lag_diff, tol);
      ::testing::Test::RecordProperty(fmt::format("{}_{:.0f}_quasi_steady", d.name, fold), fmt::format("{:.3g}", qs_diff));
      ::testing::Test::RecordProperty(fmt::format("{}_{:.0f}_displacement", d.name, fold), fmt::format("{:.3g}", displacement));
      ::testing::Test::RecordProperty(fmt::format("{}_{:.0f}_lag_final", d.name, fold), fmt::format("{:.3g}", lag_diff));
      ::testing::Test::RecordProperty(fmt::format("{}_{:.0f}_eq214", d.name, fold), fmt::format("{:.3g}", tf_diff));
    }
  }
}

}  // namespace

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
