// Folding flutter analysis: k-method against p-k on the semispan folding model, crossing detection, case input.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analysis/flutter/folding_flutter.hpp"
#include "io/flutter_input.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;
using namespace ff::analysis;

namespace {
io::FoldingFlutterCase semispan() {
  return io::load_folding_flutter_case(std::string(FEATHERFOLD_EXAMPLES_DIR) + "/semispan/folding.yaml");
}
}  // namespace

// The k-method's g = 0 crossing and the p-k method's zero true damping are the same neutral-stability
// solution of eq. 155; the two differ only by the linear interpolation of g between sweep points (100
// reduced frequencies log-spaced from 3 to 0.01, airspeeds 200-500 in/s apart) and the p-k iteration
// tolerance: 3 % covers both.
TEST(FoldingFlutter, KMethodAndPkAgreeOnSemispanFoldingModel) {
  // At 45 and 60 deg fold the semispan model flutters inside the p-k airspeed range of the example.
  constexpr double kMethodAgreement = 0.03;
  auto c = semispan();
  c.request.fold_angles = {45.0 * kDegToRad, 60.0 * kDegToRad};
  c.request.reduced_frequencies.clear();
  for (int i = 0; i < 100; ++i) c.request.reduced_frequencies.push_back(3.0 * std::pow(0.01 / 3.0, i / 99.0));
  const auto r = run_folding_flutter(c.model, c.request);
  ASSERT_EQ(r.points.size(), 2u);
  for (const auto& p : r.points) {
    ASSERT_GE(p.k.flutter, 0) << "no k-method flutter at fold " << p.fold_angle / kDegToRad;
    ASSERT_GE(p.pk.flutter, 0) << "no p-k flutter at fold " << p.fold_angle / kDegToRad;
    const auto& ck = p.k.crossings[static_cast<std::size_t>(p.k.flutter)];
    const auto& cp = p.pk.crossings[static_cast<std::size_t>(p.pk.flutter)];
    EXPECT_NEAR(ck.velocity / cp.velocity, 1.0, kMethodAgreement) << "fold " << p.fold_angle / kDegToRad;
    EXPECT_NEAR(ck.frequency / cp.frequency, 1.0, kMethodAgreement) << "fold " << p.fold_angle / kDegToRad;
  }
}

// Strip aerodynamics assume right-handed normal-section axes (s, c, n) with the chord axis c pointing
// downstream: a nose-up pitch moves aft points toward n. For blades 2 and 3 an outward span with a
// downward normal would put c upstream and reverse the aerodynamic pitch (wash-in instead of wash-out of
// the folded blades); this checks every strip at every fold angle.
TEST(FoldingFlutter, StripChordAxesPointDownstream) {
  const auto c = semispan();
  const Eigen::Vector3d stream(0.0, 1.0, 0.0);  // y: free stream, aft (report section II.B.1)
  for (double fold_deg : {0.0, 30.0, 60.0, 89.0}) {
    const auto s = build_folding_structure(c.model, fold_deg * kDegToRad);
    for (const auto& strip : s.strips) {
      const Eigen::Vector3d chord = strip.normal.cross(strip.span_axis);
      EXPECT_GT(chord.dot(stream), 0.0) << strip.name << " at fold " << fold_deg;
    }
  }
}

// Section IV.A.4.b: "for zero fold the mode of instability is wing torsional divergence ... As the blades are
// folded, the divergence speed increases rapidly since the proprotor aerodynamic center moves aft." On the
// D270A deck (reconstructed wing and hub, see its header) the divergence speed must rise with fold angle.
TEST(FoldingFlutter, D270ADivergenceSpeedRisesAsTheBladesFold) {
  const auto c = io::load_folding_flutter_case(std::string(FEATHERFOLD_EXAMPLES_DIR) + "/d270a/folding.yaml");
  double previous = 0.0;
  for (double fold_deg : {0.0, 15.0, 30.0}) {
    const auto s = build_folding_structure(c.model, fold_deg * kDegToRad);
    const auto d = solve_divergence(folding_flutter_model(s, 0.0, 0.0), c.request.density);
    ASSERT_TRUE(d.found) << fold_deg;
    EXPECT_GT(d.velocity, previous) << "fold " << fold_deg;
    previous = d.velocity;
  }
}

// A blade folded 90 deg lies along the stream: strip theory gives it no load (cos 90 deg = 0), so its strips
// are left out of the flutter model instead of being rejected.
TEST(FoldingFlutter, StreamwiseBladeStripsCarryNoLoad) {
  const auto c = semispan();
  const auto s = build_folding_structure(c.model, 90.0 * kDegToRad);
  const auto fm = folding_flutter_model(s, 0.0, 0.0);
  std::size_t streamwise = 0;
  for (const auto& strip : s.strips)
    if (std::abs(std::cos(strip.sweep)) < 1e-9) ++streamwise;
  EXPECT_GT(streamwise, 0u);
  EXPECT_EQ(fm.strips().size(), s.strips.size() - streamwise);
}

// A root with no aerodynamic coupling has g = 0 to round-off; its sign changes are noise, not flutter.
TEST(FoldingFlutter, RoundOffDampingIsNoCrossing) {
  FlutterResult r;
  TrackedMode quiet{"quiet", {}};
  TrackedMode real{"real", {}};
  for (int i = 0; i < 6; ++i) {
    FlutterPoint p;
    p.velocity = 10.0 * (i + 1);
    p.frequency = 5.0;
    p.damping = (i % 2 == 0 ? 1.0 : -1.0) * 1e-14;
    quiet.points.push_back(p);
    p.damping = -0.05 + 0.02 * i;  // zero at i = 2.5, i.e. V = 35 m/s
    real.points.push_back(p);
  }
  r.modes = {quiet, real};
  find_crossings(r);
  ASSERT_EQ(r.crossings.size(), 1u);
  EXPECT_EQ(r.crossings[0].name, "real");
  EXPECT_NEAR(r.crossings[0].velocity, 35.0, 1e-9);  // g is linear in V, so the interpolation is exact
}

TEST(FoldingFlutter, MissingDensityIsAnError) {
  std::string text = R"(units: SI
folding: {}
flutter:
  methods: [k]
)";
  try {
    (void)io::parse_folding_flutter_case(text, "case.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("flutter.density: expected a value in kg/m^3 > 0 (and <= 1e18), found nothing"), std::string::npos) << msg;
  }
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
