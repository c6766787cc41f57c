// Control-system (pitch-link) load stations and blade tip deflections of the folding response, statically on a
// one-blade folding structure: closed forms of statics and beam theory, the two fold-hinge arrangements of the
// report's Figure 108 (IV.B.5.d), and the gust case's input errors for the control quantities.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "assembly/folding_structure.hpp"
#include "analysis/response/folding_response.hpp"
#include "core/diagnostics.hpp"
#include "io/gust_input.hpp"
#include "folding_test_models.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace {

using namespace ff;
using namespace ff::analysis;
using namespace ff::assembly;  // the folding structure (assembly/folding_structure.hpp)

// Condensed solve of a ~60-coordinate structure whose wing is 1e7 times stiffer than the blade: relative round-off
// of the flexibility (eq. 181, LDLT) about cond * eps ~ 1e-9; 1e-7 leaves a margin and fails any wrong lever arm,
// axis or sign (those are O(1)).
constexpr double kRoundOff = 1e-7;

// One uniform blade on a stiff wing-pylon-hub, fold spring rigid.
FoldingModel one_blade(double k_inboard, double k_outboard) {
  return fftest::one_blade_on_stiff_hub(fftest::uniform_sections(0, 1.0, 1e9, 1e9, 1e9, 1.0), 4, k_inboard,
                                        kFoldingRigid, k_outboard);
}

LoadStation control(LoadStation::Quantity q) {
  LoadStation st;
  st.name = "pitch link";
  st.element = "blade 1 element 1";
  st.end = 0;
  st.quantity = q;
  return st;
}

Eigen::Vector3d node_position(const FoldingStructure& s, const std::string& name) {
  for (const auto& n : s.frame.nodes())
    if (n.name == name) return n.position;
  ADD_FAILURE() << "no node " << name;
  return Eigen::Vector3d::Zero();
}

// Static response x = SIC f (eq. 181) to a generalized force on one retained coordinate.
Eigen::VectorXd static_response(const FoldingStructure& s, Eigen::Index coordinate, double value) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(s.stiffness.rows());
  f(coordinate) = value;
  return s.flexibility * f;
}

// Rotation of a joint release (a full DOF, not retained) under the static response x.
double release_rotation(const FoldingStructure& s, const std::string& joint, const std::string& release,
                        const Eigen::VectorXd& x) {
  const auto& joints = s.frame.joints();
  for (std::size_t j = 0; j < joints.size(); ++j)
    for (std::size_t r = 0; r < joints[j].releases.size(); ++r)
      if (joints[j].name == joint && joints[j].releases[r].name == release)
        return (s.recovery * x)(s.frame.release_dof_index(static_cast<int>(j), static_cast<int>(r)));
  ADD_FAILURE() << "no release " << joint << " " << release;
  return 0.0;
}

Eigen::Index retained_index(const FoldingStructure& s, const std::string& name) {
  for (std::size_t i = 0; i < s.retained_names.size(); ++i)
    if (s.retained_names[i] == name) return static_cast<Eigen::Index>(i);
  ADD_FAILURE() << "no retained coordinate " << name;
  return 0;
}

}  // namespace

TEST(ResponseFoldingControl, PitchLinkMomentIsTheStaticMomentAboutItsFeatheringAxis) {
  // Statics of the blade outboard of the fold hinge: a force F n at the strip node (lever d from the hinge) and a
  // pitching moment M about the strip's span axis s load the hinge with M_h = d x F n + M s; the control load about a
  // feathering axis e is e . M_h, and a flexible spring on e carries it as k theta (theta = M_e / k).
  constexpr double kSpring = 1.6321e6 * 0.112985;  // the D270A's 1.6321e6 in-lb/rad in N m/rad (value immaterial)
  constexpr double kF = 10.0, kM = 3.0;
  for (bool d270a : {true, false}) {
    const FoldingModel m = d270a ? one_blade(kFoldingRigid, kSpring) : one_blade(kSpring, kFoldingRigid);
    for (double fold_deg : {0.0, 35.0, 90.0}) {
      SCOPED_TRACE(std::string(d270a ? "D270A" : "alternate") + " fold " + std::to_string(fold_deg));
      const auto s = build_folding_structure(m, fold_deg * kDegToRad);
      const FoldingBladeFrame& bf = s.blade_frames.at(0);
      const Eigen::Vector3d hinge = node_position(s, "blade 1 fold hinge (hub side)");
      const auto in = folding_station_rows(s, control(LoadStation::Quantity::control_inboard));
      const auto out = folding_station_rows(s, control(LoadStation::Quantity::control_outboard));
      const auto flexible = folding_station_rows(s, control(LoadStation::Quantity::control));
      for (const auto& st : s.strips) {
        if (st.kind != StripKind::blade) continue;
        const Eigen::Vector3d d = st.position - hinge;
        // flap force along the strip normal
        const Eigen::VectorXd xf = static_response(s, st.plunge_index, kF);
        const Eigen::Vector3d mf = d.cross(kF * st.normal);
        const double scale = kF * d.norm();
        EXPECT_NEAR(in.row(3).dot(xf), bf.inboard_pitch_axis.dot(mf), kRoundOff * scale) << st.name;
        EXPECT_NEAR(out.row(3).dot(xf), bf.outboard_pitch_axis.dot(mf), kRoundOff * scale) << st.name;
        // pitching moment about the strip's span axis
        const Eigen::VectorXd xm = static_response(s, st.pitch_index, kM);
        EXPECT_NEAR(in.row(3).dot(xm), kM * bf.inboard_pitch_axis.dot(st.span_axis), kRoundOff * kM) << st.name;
        EXPECT_NEAR(out.row(3).dot(xm), kM * bf.outboard_pitch_axis.dot(st.span_axis), kRoundOff * kM) << st.name;
        // the flexible spring carries the control load as k theta
        const double theta = release_rotation(s, "blade 1 fold hinge", d270a ? "outboard feathering" : "inboard feathering", xm);
        EXPECT_NEAR(kSpring * theta, flexible.row(3).dot(xm), kRoundOff * kM) << st.name;
        EXPECT_NEAR(flexible.row(3).dot(xm), (d270a ? out : in).row(3).dot(xm), kRoundOff * kM) << st.name;
      }
    }
  }
}

TEST(ResponseFoldingControl, FoldedBladeFlapLoadReachesOnlyTheInboardControlSystem) {
  // Report IV.A.6.a (l. 3049) and IV.B.5.d (l. 3253): with the fold hinge inboard of the pitch-change spindle
  // (the D270A) the folded blade's bending does not enter the control system; with the hinge outboard of the
  // spindle it does. Closed form of the statics above: a flap force F along the strip normal at lever d gives
  // e_span . (d x F n) = 0 (d is along the span) and e_r . (d x F n) = F d sin(fold) in magnitude (n = the fold axis).
  constexpr double kSpring = 1.0e5, kF = 10.0;
  for (double fold_deg : {45.0, 90.0}) {
    const double f = fold_deg * kDegToRad;
    const auto d270a = build_folding_structure(one_blade(kFoldingRigid, kSpring), f);
    const auto alternate = build_folding_structure(one_blade(kSpring, kFoldingRigid), f);
    const auto& tip = d270a.strips.back();  // the outermost blade strip
    ASSERT_EQ(tip.kind, StripKind::blade);
    const double d = (tip.position - node_position(d270a, "blade 1 fold hinge (hub side)")).norm();
    const auto station = control(LoadStation::Quantity::control);
    const double m_d270a = folding_station_rows(d270a, station).row(3).dot(static_response(d270a, tip.plunge_index, kF));
    const double m_alt =
        folding_station_rows(alternate, station).row(3).dot(static_response(alternate, alternate.strips.back().plunge_index, kF));
    EXPECT_NEAR(m_d270a, 0.0, kRoundOff * kF * d) << fold_deg;
    EXPECT_NEAR(std::abs(m_alt), kF * d * std::sin(f), kRoundOff * kF * d) << fold_deg;
  }
}

TEST(ResponseFoldingControl, TipDeflectionOfAStaticLoadIsTheCantileverBeamDeflection) {
  // The blade is clamped to the hub (fold and feathering springs rigid, rigid hub elements): its tip deflection
  // relative to the hub under a load P at the last strip node (a from the hinge; rigid tip element to L) is the
  // uniform cantilever's P a^3 / (3 EI) + P a^2 / (2 EI) (L - a) (Timoshenko & Gere, Mechanics of Materials, the
  // cantilever with an end load), with EI the flatwise value for a load along the strip normal (in-plane on the
  // axes of docs/THEORY.md) and the chordwise value for a chordwise load (out-of-plane). Cubic beam elements are
  // exact for nodal loads on a uniform beam, and the hub's own motion (wing and mast bending) is taken out.
  constexpr double kP = 2.0, kEiFlat = 100.0, kEiChord = 400.0;
  for (double fold_deg : {0.0, 60.0, 90.0}) {
    SCOPED_TRACE(fold_deg);
    const auto s = build_folding_structure(one_blade(kFoldingRigid, kFoldingRigid), fold_deg * kDegToRad);
    const auto& tip = s.strips.back();
    const FoldingBladeFrame& bf = s.blade_frames.at(0);
    const Eigen::Vector3d hinge = node_position(s, "blade 1 fold hinge (hub side)");
    const double a = (tip.position - hinge).norm();
    const double L = (node_position(s, "blade 1 tip") - hinge).norm();
    ASSERT_GT(L, a);
    const auto rows = folding_tip_rows(s);
    ASSERT_EQ(rows.rows(), 2);
    auto cantilever = [&](double ei) { return kP * a * a * a / (3.0 * ei) + kP * a * a / (2.0 * ei) * (L - a); };
    const Eigen::VectorXd xn = static_response(s, tip.plunge_index, kP);
    EXPECT_NEAR(std::abs(rows.row(0).dot(xn)), cantilever(kEiFlat), kRoundOff * cantilever(kEiFlat));
    EXPECT_NEAR(rows.row(1).dot(xn), 0.0, kRoundOff * cantilever(kEiFlat));
    EXPECT_NEAR(std::abs(bf.in_plane.dot(tip.normal)), 1.0, 1e-12);  // the flatwise load is in the rotor plane
    const Eigen::VectorXd xc = static_response(s, retained_index(s, "node '" + tip.name + "' translation c (chordwise)"), kP);
    EXPECT_NEAR(std::abs(rows.row(1).dot(xc)), cantilever(kEiChord), kRoundOff * cantilever(kEiChord));
    EXPECT_NEAR(rows.row(0).dot(xc), 0.0, kRoundOff * cantilever(kEiChord));
  }
}

TEST(ResponseFoldingControl, AlternateFoldHingeCarriesTheFoldedBladeGustLoadsThroughTheControlSystem) {
  // Report IV.B.5.d (l. 3255): with the fold hinge outboard of the pitch-change spindle "the gust limit ... would
  // be greatly reduced". The D270A deck (control spring outboard of the hinge) against the same deck with its
  // feathering springs exchanged, 50-fps 1-cosine gust at 175 kt, state-space method (a short run: 8 modes, 0.8 s).
  // At zero fold the two pitch axes coincide (e_r = span): the same structure, the same control load to round-off.
  // Folded, the alternate's pitch link carries the blade's flap bending: measured ~600 times the D270A's at 60 deg
  // in the full example (docs/VALIDATION.md, Figure 108); asserted: more than 10 times, which only the flap moment
  // reaching the control (not the blade's torsion alone) can give.
  const std::string text =
      "units: in-lbf-s\ngust:\n  folding_case: d270a/folding.yaml\n  fold_angles_deg: [0, 60]\n  airspeeds: [3544.4]\n"
      "  density: 1.1463e-7\n  modal_basis: 8\n  amplitude: 600\n  wing_chord: 157\n  duration: 0.8\n"
      "  shapes: [one_minus_cosine]\n  methods: [state_space]\n  maneuver: false\n"
      "  aircraft: {weight: 66000, rigid_body_vertical: true}\n  loads:\n"
      "    - {name: pitch link, element: blade 1 element 1, end: i, quantity: control}\n";
  auto c = io::parse_folding_gust_case(text, "test.yaml", FEATHERFOLD_EXAMPLES_DIR);
  const auto d270a = run_folding_gust(c.model, c.request);
  c.model.hub.inboard_feathering_spring = c.model.hub.outboard_feathering_spring;
  c.model.hub.outboard_feathering_spring = kFoldingRigid;
  const auto alternate = run_folding_gust(c.model, c.request);
  ASSERT_EQ(d270a.points.size(), 2u);
  ASSERT_EQ(alternate.points.size(), 2u);
  auto per_unit = [](const FoldingGustResult& r, std::size_t point) { return r.points[point].runs.at(0).peaks.at(0).per_unit_gust; };
  constexpr double kSameStructure = 1e-6;  // two assemblies of one structure: round-off of the eigen-solutions
  EXPECT_NEAR(per_unit(alternate, 0) / per_unit(d270a, 0), 1.0, kSameStructure);
  const double ratio = per_unit(alternate, 1) / per_unit(d270a, 1);
  ::testing::Test::RecordProperty("control_per_unit_gust_ratio_fold60", std::to_string(ratio));
  EXPECT_GT(ratio, 10.0);
  // the blade tip deflections are channels of every run: per blade, in-plane and out-of-plane
  EXPECT_EQ(d270a.points[1].runs.at(0).tip_peaks.size(), 6u);
  EXPECT_GT(d270a.points[1].runs.at(0).tip_peaks.at(0).peak, 0.0);
}

TEST(ResponseFoldingControl, ControlStationInputErrorsNameTheKey) {
  const std::string head =
      "units: in-lbf-s\ngust:\n  folding_case: d270a/folding.yaml\n  fold_angles_deg: [30]\n  airspeeds: [3544.4]\n"
      "  density: 1.1463e-7\n  amplitude: 600\n  wing_chord: 157\n  loads:\n";
  auto error = [&](const std::string& load) {
    try {
      (void)io::parse_folding_gust_case(head + load, "test.yaml", FEATHERFOLD_EXAMPLES_DIR);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // the D270A deck's inboard spring is rigid, the outboard flexible: `control` is the outboard one and reads
  EXPECT_NO_THROW((void)io::parse_folding_gust_case(
      head + "    - {name: pl, element: blade 2 element 1, end: i, quantity: control, allowable: 1e5}\n", "test.yaml",
      FEATHERFOLD_EXAMPLES_DIR));
  const std::string wing = error("    - {name: pl, element: wing element 1, end: i, quantity: control}\n");
  EXPECT_NE(wing.find("gust.loads[0].element"), std::string::npos) << wing;
  EXPECT_NE(wing.find("'blade 1 element 1'"), std::string::npos) << wing;
  const std::string end = error("    - {name: pl, element: blade 1 element 1, end: j, quantity: control_inboard}\n");
  EXPECT_NE(end.find("gust.loads[0].end"), std::string::npos) << end;
  // both feathering springs flexible (the D270A aircraft with the inboard spring overridden): `control` is ambiguous
  const std::string both = [&] {
    try {
      (void)io::parse_folding_gust_case(
          "units: in-lbf-s\naircraft: " FEATHERFOLD_EXAMPLES_DIR "/d270a/aircraft.yaml\noverrides: {folding.hub.inboard_feathering_spring: 1.0e6}\n"
          "gust:\n  fold_angles_deg: [30]\n  airspeeds: [3544.4]\n  density: 1.1463e-7\n  amplitude: 600\n"
          "  wing_chord: 157\n  loads:\n    - {name: pl, element: blade 1 element 1, end: i, quantity: control}\n",
          "test.yaml", FEATHERFOLD_EXAMPLES_DIR);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  }();
  EXPECT_NE(both.find("gust.loads[0].quantity"), std::string::npos) << both;
  EXPECT_NE(both.find("both flexible"), std::string::npos) << both;
  // and the analysis, for a request built in C++
  auto c = io::parse_folding_gust_case(head + "    - {name: pl, element: blade 1 element 1, end: i, quantity: control}\n",
                                       "test.yaml", FEATHERFOLD_EXAMPLES_DIR);
  c.model.hub.inboard_feathering_spring = 1.0e5;
  const auto s = build_folding_structure(c.model, 0.5);
  EXPECT_THROW((void)folding_station_rows(s, c.request.loads[0]), std::invalid_argument);
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
