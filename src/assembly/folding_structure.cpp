// DFAL17 folding structure: frame assembly with fold angle, strip axes, condensation, dumbbell forms.
#include "assembly/folding_structure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <queue>
#include <stdexcept>

#include <fmt/format.h>

#include "core/decompositions.hpp"
#include "core/derived_store.hpp"
#include "core/diagnostics.hpp"
#include "model/spanwise_table.hpp"

namespace ff::assembly {

// The folding model's types (data/folding_model.hpp, data/flutter.hpp) keep the analyses' namespace.
using analysis::FoldingBeamSections;
using analysis::FoldingEnergyGroup;
using analysis::FoldingMode;
using analysis::FoldingModel;
using analysis::FoldingModes;
using analysis::FoldingPylonStrip;
using analysis::FoldingStrip;
using analysis::StripKind;
using analysis::folding_blade_element_name;
using analysis::folding_blade_name;
using analysis::folding_hub_element_name;
using analysis::folding_wing_element_name;
using analysis::kFoldingMastElementName;

const char* folding_delta3_note() {
  return "delta-3 (rotor.delta3_deg) is not used by the folding structure: the gimbal is locked out before "
         "the blades are feathered and folded (report l. 2404, 2410), so there is no flapping for the eq. 70 "
         "pitch-flap coupling -(beta - a_0) tan delta3 to act on; blade pitch enters through the inboard and "
         "outboard feathering springs";
}

using structure::BeamStiffness;
using structure::BeamStiffnessPart;
using structure::FrameModel;
using structure::FrameSystem;
using structure::Matrix6;

namespace {

constexpr double kPiLocal = 3.14159265358979323846;

// ---------- section tables ----------

void check_sections(const FoldingBeamSections& t, const std::string& what, bool need_chord) {
  const std::size_t n = t.station.size();
  if (n == 0) throw std::invalid_argument(what + ": section table is empty");
  auto same = [&](const std::vector<double>& v, const char* col, bool optional) {
    if (optional && v.empty()) return;
    if (v.size() != n)
      throw std::invalid_argument(fmt::format("{}: column '{}' has {} values for {} stations", what, col, v.size(), n));
  };
  same(t.ei_beam, "ei_beam", false);
  same(t.ei_chord, "ei_chord", false);
  same(t.gj, "gj", false);
  same(t.ea, "ea", true);
  same(t.mass_per_length, "mass_per_length", false);
  same(t.cg_ahead, "cg_ahead", true);
  same(t.torsional_inertia, "torsional_inertia", true);
  same(t.chord, "chord", !need_chord);
  same(t.elastic_axis, "elastic_axis", true);
  for (std::size_t i = 1; i < n; ++i)
    if (!(t.station[i] > t.station[i - 1]))
      throw std::invalid_argument(fmt::format("{}: stations must increase (row {})", what, i + 1));
  for (std::size_t i = 0; i < n; ++i) {
    if (!(t.ei_beam[i] > 0) || !(t.ei_chord[i] > 0) || !(t.gj[i] > 0))
      throw std::invalid_argument(fmt::format("{}: EI and GJ must be > 0 (row {})", what, i + 1));
    if (!(t.mass_per_length[i] >= 0))
      throw std::invalid_argument(fmt::format("{}: mass per length must be >= 0 (row {})", what, i + 1));
  }
}

double section_value(const FoldingBeamSections& t, const std::vector<double>& col, double s, double fallback) {
  if (col.empty()) return fallback;
  const auto& x = t.station;
  const std::size_t n = x.size();
  if (n == 1 || s <= x.front()) return col.front();
  if (s >= x.back()) return col.back();
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), s) - x.begin()) - 1;
  if (t.interpolation == FoldingBeamSections::Interpolation::step) return col[k];
  const double w = (s - x[k]) / (x[k + 1] - x[k]);
  return (1 - w) * col[k] + w * col[k + 1];
}

// Integral over [a, b] of f(s): the spanwise tables' one rule (split at the stations, 3-point Gauss per
// piece; exact for the piecewise-linear and step tables and their products of two columns).
template <class F>
double integrate(const FoldingBeamSections& t, double a, double b, F f) {
  return model::integrate_pieces(t.station, a, b, f, 3);
}

// Element stiffness of [a, b]: compliance average of each property (a uniform element with the same
// end-moment rotation); EA defaults to an effectively inextensible value.
BeamStiffness element_stiffness(const FoldingBeamSections& t, double a, double b) {
  const double L = b - a;
  auto harmonic = [&](const std::vector<double>& col) {
    return L / integrate(t, a, b, [&](double s) { return 1.0 / section_value(t, col, s, 1.0); });
  };
  BeamStiffness k;
  k.ei_y = harmonic(t.ei_beam);
  k.ei_z = harmonic(t.ei_chord);
  k.gj = harmonic(t.gj);
  // inextensible default: EA h^2 / EI = 1e4 puts axial modes far above bending (see docs)
  k.ea = t.ea.empty() ? 1e4 * std::max(k.ei_y, k.ei_z) / (L * L) : harmonic(t.ea);
  return k;
}

Dumbbell station_dumbbell(const FoldingBeamSections& t, double a, double b) {
  Dumbbell d;
  d.mass = integrate(t, a, b, [&](double s) { return section_value(t, t.mass_per_length, s, 0.0); });
  d.unbalance = -integrate(t, a, b, [&](double s) {
    return section_value(t, t.mass_per_length, s, 0.0) * section_value(t, t.cg_ahead, s, 0.0);
  });
  d.inertia = integrate(t, a, b, [&](double s) { return section_value(t, t.torsional_inertia, s, 0.0); });
  return d;
}

// Tributary interval of station j (1-based) of n stations at spacing h on [0, L] (L = (n + 1/2) h): the
// first reaches the root, the last the tip (so the beam's whole mass is kept).
std::pair<double, double> tributary(int j, int n, double h, double L) {
  const double a = j == 1 ? 0.0 : (j - 0.5) * h;
  const double b = j == n ? L : (j + 0.5) * h;
  return {a, b};
}

Eigen::Matrix3d axes_rows(const Eigen::Vector3d& x, const Eigen::Vector3d& y, const Eigen::Vector3d& z) {
  Eigen::Matrix3d r;
  r.row(0) = x.transpose();
  r.row(1) = y.transpose();
  r.row(2) = z.transpose();
  return r;
}

Matrix6 block2(const Eigen::Matrix3d& r) {
  Matrix6 b = Matrix6::Zero();
  b.topLeftCorner<3, 3>() = r;
  b.bottomRightCorner<3, 3>() = r;
  return b;
}

// Nodal mass of a dumbbell station in its normal-section axes (s, c, n): m on the three translations, S
// coupling n with the pitch about the beam axis s, I_e on that pitch (eq. 161); rotary inertia of bending
// neglected (as the report).
Matrix6 dumbbell_nodal_mass(const Dumbbell& d, const Eigen::Matrix3d& strip_axes) {
  Matrix6 m = Matrix6::Zero();
  m(0, 0) = m(1, 1) = m(2, 2) = d.mass;
  m(2, 3) = m(3, 2) = d.unbalance;
  m(3, 3) = d.inertia;
  const Matrix6 b = block2(strip_axes);
  return b.transpose() * m * b;
}

// Beam / joint-release tags for the energy bookkeeping.
struct BeamTag {
  int kind = 0;  // 0 wing, 1 mast, 2 hub, 3 blade
  int blade = -1;
};
struct ReleaseTag {
  int joint = 0, release = 0;
  FoldingEnergyGroup group = FoldingEnergyGroup::fold_hinge;
  int blade = -1;
  double stiffness = 0;
};

struct StripNode {
  int node = 0;
  Eigen::Matrix3d axes;  // rows x_s, y, n
  std::string name;
};

// Everything the builder knows beyond the FoldingStructure fields.
struct BuiltFolding {
  FoldingStructure s;
  std::vector<BeamTag> beam_tags;
  std::vector<ReleaseTag> release_tags;
};

// Frame builder that records connectivity and dependent nodes.
class Builder {
 public:
  FrameModel frame;
  std::vector<std::pair<int, int>> links;
  std::vector<bool> dependent;
  std::vector<std::string> names;
  std::vector<BeamTag> beam_tags;

  int node(const Eigen::Vector3d& p, const std::string& name) {
    names.push_back(name);
    dependent.push_back(false);
    return frame.add_node(p, name);
  }
  void beam(int i, int j, const BeamStiffness& k, const Eigen::Vector3d& ref, const std::string& name, BeamTag tag) {
    frame.add_beam(i, j, k, structure::SectionMass::Zero(), ref, structure::MassModel::lumped, name);
    links.emplace_back(i, j);
    beam_tags.push_back(tag);
  }
  void rigid(int master, int slave) {
    frame.add_rigid_link(master, slave);
    links.emplace_back(master, slave);
    dependent[static_cast<std::size_t>(slave)] = true;
  }
  int joint(int a, int b, std::vector<FrameModel::Release> r, const std::string& name) {
    const int j = frame.add_joint(a, b, std::move(r), name);
    links.emplace_back(a, b);
    dependent[static_cast<std::size_t>(b)] = true;
    return j;
  }
};

void add_release(std::vector<FrameModel::Release>& r, std::vector<ReleaseTag>& tags, int joint, const Eigen::Vector3d& axis,
                 double k, const std::string& name, FoldingEnergyGroup g, int blade) {
  if (std::isinf(k)) return;  // rigid: no release
  r.push_back({axis, k, name});
  tags.push_back({joint, static_cast<int>(r.size()) - 1, g, blade, k});
}

void validate(const FoldingModel& m) {
  auto positive = [](double v, const std::string& what) {
    if (!(v > 0) || !std::isfinite(v)) throw std::invalid_argument(fmt::format("{} must be > 0, found {}", what, v));
  };
  positive(m.wing.length, "wing length");
  if (!(std::abs(m.sideslip) <= 0.25 * kPiLocal))
    throw std::invalid_argument(fmt::format("sideslip must be within +-45 deg, found {:g} deg", m.sideslip * 180.0 / kPiLocal));
  if (m.wing.element_count < 1) throw std::invalid_argument("wing element count must be >= 1");
  check_sections(m.wing.sections, "wing", false);
  if (!(m.pylon.mass >= 0)) throw std::invalid_argument("pylon mass must be >= 0");
  if (m.pylon.strips.size() > 2) throw std::invalid_argument("at most two pylon strips (report II.B.1.b)");
  for (double k : {m.pylon.pitch_spring, m.pylon.yaw_spring, m.hub.inboard_feathering_spring, m.hub.fold_spring,
                   m.hub.outboard_feathering_spring})
    if (!(k >= 0)) throw std::invalid_argument(fmt::format("spring rates must be >= 0 or rigid, found {}", k));
  if (m.blades.count < 0 || m.blades.count > 8) throw std::invalid_argument("blade count must be in 0..8");
  if (m.blades.count > 0) {
    if (m.blades.elastic_element_count < 1) throw std::invalid_argument("blade elastic element count must be >= 1");
    if (!(m.hub.fold_hinge_radius >= 0)) throw std::invalid_argument("fold hinge radius must be >= 0");
    if (!(m.blades.radius > m.hub.fold_hinge_radius))
      throw std::invalid_argument(fmt::format("blade radius {} must exceed the fold hinge radius {}", m.blades.radius,
                                              m.hub.fold_hinge_radius));
    check_sections(m.blades.sections, "blade", false);
  }
}

std::string fmt_deg(double rad) { return fmt::format("{:g} deg", rad * 180.0 / kPiLocal); }

BuiltFolding build_tagged(const FoldingModel& m, double fold) {
  validate(m);
  BuiltFolding out;
  FoldingStructure& S = out.s;
  S.fold_angle = fold;
  Builder b;
  std::vector<StripNode> strip_nodes;
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();

  // ---- wing (elements 1..n+1, beta = sweep) ----
  const int nw = m.wing.element_count;
  const double L = m.wing.length, hw = L / (nw + 0.5);
  const Eigen::Vector3d ew(std::cos(m.wing.sweep), std::sin(m.wing.sweep), 0.0);
  const Eigen::Vector3d wing_ref = Z.cross(ew);  // local y in the chord plane, local z = down
  const int root = b.node(Eigen::Vector3d::Zero(), "wing root");
  int prev = root;
  const auto& ws = m.wing.sections;
  std::vector<Dumbbell> wing_db(static_cast<std::size_t>(nw));
  for (int j = 1; j <= nw + 1; ++j) {
    const double s1 = j <= nw ? j * hw : L;
    const std::string nm = j <= nw ? fmt::format("wing station {}", j) : "wing tip";
    const int nd = b.node(s1 * ew, nm);
    b.beam(prev, nd, element_stiffness(ws, (j - 1) * hw, s1), wing_ref, folding_wing_element_name(j), {0, -1});
    if (j <= nw) {
      strip_nodes.push_back({nd, axes_rows(ew, wing_ref, Z), nm});
      const auto [a, c] = tributary(j, nw, hw, L);
      wing_db[static_cast<std::size_t>(j - 1)] = station_dumbbell(ws, a, c);
    }
    prev = nd;
  }
  const int wing_tip = prev;
  for (const auto& lm : m.wing.lumped_masses) {
    if (!(lm.station >= 0 && lm.station <= L * (1 + 1e-12)))
      throw std::invalid_argument(fmt::format("wing lumped mass '{}': station outside the wing", lm.name));
    int j = static_cast<int>(std::floor(lm.station / hw + 0.5));
    j = std::clamp(j, 1, nw);
    auto& d = wing_db[static_cast<std::size_t>(j - 1)];
    d.mass += lm.mass;
    d.unbalance -= lm.mass * lm.cg_ahead;
    d.inertia += lm.torsional_inertia + lm.mass * lm.cg_ahead * lm.cg_ahead;
  }
  S.wing_dumbbells = wing_db;
  b.frame.fix(root, 0);
  for (int d = 1; d < 6; ++d) b.frame.fix(root, d);

  // ---- pylon: EA-CA offset (7, inelastic), mast offset (8, inelastic), attachment springs ----
  const Eigen::Vector3d p_tip = L * ew;
  const int ca = b.node(p_tip + m.pylon.ca_aft_of_ea * Y, "conversion axis");
  b.rigid(wing_tip, ca);
  const int shaft = b.node(p_tip + m.pylon.ca_aft_of_ea * Y + m.pylon.mast_offset * X, "shaft centreline");
  b.rigid(ca, shaft);
  const Eigen::Vector3d p_pylon = b.frame.nodes()[static_cast<std::size_t>(shaft)].position;
  const int pylon = b.node(p_pylon, "pylon");
  {
    std::vector<FrameModel::Release> r;
    const int jidx = static_cast<int>(b.frame.joints().size());
    add_release(r, out.release_tags, jidx, X, m.pylon.pitch_spring, "pitch", FoldingEnergyGroup::pylon_pitch, -1);
    add_release(r, out.release_tags, jidx, Z, m.pylon.yaw_spring, "yaw", FoldingEnergyGroup::pylon_yaw, -1);
    b.joint(shaft, pylon, std::move(r), "pylon attachment");
  }
  // ---- mast (9) and hub ----
  const Eigen::Vector3d p_hub = p_pylon - m.mast.length * Y;
  const int hub = b.node(p_hub, "hub");
  b.beam(pylon, hub, m.mast.stiffness, Z, kFoldingMastElementName, {1, -1});
  if (m.hub.mass > 0 || m.hub.polar_inertia > 0 || m.hub.diametral_inertia > 0)
    b.frame.add_point_mass(hub, m.hub.mass, Eigen::Vector3d::Zero(),
                           Eigen::Vector3d(m.hub.diametral_inertia, m.hub.polar_inertia, m.hub.diametral_inertia)
                               .asDiagonal());

  // ---- blades (hub elements 10/17/24, fold joints, blade elements) ----
  const int nb = m.blades.count;
  const int ne = m.blades.elastic_element_count;
  S.blade_dumbbells.assign(static_cast<std::size_t>(nb), {});
  std::vector<std::vector<Eigen::Vector3d>> blade_axes_normal(static_cast<std::size_t>(nb));
  const double rh = m.hub.fold_hinge_radius;
  const double Lb = nb > 0 ? m.blades.radius - rh : 0.0;
  const double hb = nb > 0 ? Lb / (ne + 0.5) : 0.0;
  struct BladeGeom {
    Eigen::Vector3d er, fold_axis, n, xs, span;
  };
  std::vector<BladeGeom> geom;
  for (int k = 0; k < nb; ++k) {
    const double psi = 2.0 * kPiLocal * k / nb;
    BladeGeom g;
    g.er = Eigen::Vector3d(std::cos(psi), 0.0, -std::sin(psi));
    g.fold_axis = g.er.cross(Y);
    // strip normal: the fold axis, signed to point down (z^IV of eq. 177 for blades 2 and 3)
    g.n = g.fold_axis;
    if (g.n.z() < -1e-12 || (std::abs(g.n.z()) <= 1e-12 && g.n.x() < 0)) g.n = -g.n;
    g.xs = Y.cross(g.n);
    g.span = std::cos(fold) * g.er + std::sin(fold) * Y;
    geom.push_back(g);
    const std::string bn = folding_blade_name(k);
    const Eigen::Vector3d p_h = p_hub + rh * g.er;
    const int hinge = b.node(p_h, bn + " fold hinge (hub side)");
    if (m.hub.rigid_hub_elements) b.rigid(hub, hinge);
    else b.beam(hub, hinge, m.hub.hub_element, Y, folding_hub_element_name(k), {2, k});
    const int broot = b.node(p_h, bn + " root");
    {
      std::vector<FrameModel::Release> r;
      const int jidx = static_cast<int>(b.frame.joints().size());
      add_release(r, out.release_tags, jidx, g.er, m.hub.inboard_feathering_spring, "inboard feathering",
                  FoldingEnergyGroup::inboard_feathering, k);
      add_release(r, out.release_tags, jidx, g.fold_axis, m.hub.fold_spring, "fold", FoldingEnergyGroup::fold_hinge, k);
      add_release(r, out.release_tags, jidx, g.span, m.hub.outboard_feathering_spring, "outboard feathering",
                  FoldingEnergyGroup::outboard_feathering, k);
      b.joint(hinge, broot, std::move(r), bn + " fold hinge");
    }
    const Eigen::Vector3d ref = g.n.cross(g.span);  // local y in the chord plane, local z = strip normal
    // Normal-section strip axes (s, c, n): right-handed with the chord axis c pointing aft (downstream), as
    // the strip aerodynamics assume (pitch nose up = aft points toward n), and n pointing down. For blades 2
    // and 3 the outward span and a downward normal would put c forward, which reverses the aerodynamic
    // pitch; there s runs inboard instead, as the report's x^IV (eq. 177: y aft, z^IV down, x^IV = y x z^IV).
    // c: the fold's rotation of the stream direction y about the fold axis e_r x y, in closed form. With the
    // span s = cos(f) e_r + sin(f) y (e_r normal to y), y - (y.s) s = cos(f) (cos(f) y - sin(f) e_r), so that
    // projection normalised is sign(cos f) c: at 90 deg a ~1e-16 vector of rounding direction, which one ulp of
    // fold turns end for end. c = cos(f) y - sin(f) e_r is unit, normal to s, and n = s x c = e_r x y
    // for every fold (docs/THEORY.md, "Axes and the fold"); at 90 deg c = -e_r. Beyond 90 deg (outside the
    // case files' 0-90) it keeps rotating with the blade: no strip there has an airload (its streamwise width
    // is cos(f) clipped at 0; the flutter model refuses strips swept 90 deg or more).
    const Eigen::Vector3d chord_aft = std::cos(fold) * Y - std::sin(fold) * g.er;
    Eigen::Vector3d strip_span = g.span;
    Eigen::Vector3d strip_normal = strip_span.cross(chord_aft);
    if (strip_normal.z() < -1e-12 || (std::abs(strip_normal.z()) <= 1e-12 && strip_normal.x() < 0)) {
      strip_span = -strip_span;
      strip_normal = -strip_normal;
    }
    const Eigen::Matrix3d saxes = axes_rows(strip_span, chord_aft, strip_normal);
    int pv = broot;
    for (int j = 1; j <= ne; ++j) {
      const std::string nm = fmt::format("{} station {}", bn, j);
      const int nd = b.node(p_h + j * hb * g.span, nm);
      b.beam(pv, nd, element_stiffness(m.blades.sections, rh + (j - 1) * hb, rh + j * hb), ref,
             folding_blade_element_name(k, j), {3, k});
      strip_nodes.push_back({nd, saxes, nm});
      const auto [a, c] = tributary(j, ne, hb, Lb);
      S.blade_dumbbells[static_cast<std::size_t>(k)].push_back(station_dumbbell(m.blades.sections, rh + a, rh + c));
      pv = nd;
    }
    const int tip = b.node(p_h + Lb * g.span, bn + " tip");
    b.rigid(pv, tip);  // inelastic tip element (its mass is in the last station's dumbbell)
    FoldingBladeFrame bf;
    bf.inboard_pitch_axis = g.er;
    bf.outboard_pitch_axis = g.span;
    bf.fold_axis = g.n;
    bf.in_plane = Y.cross(g.er);
    bf.out_of_plane = std::sin(fold) * g.er - std::cos(fold) * Y;
    bf.inboard_flexible = !std::isinf(m.hub.inboard_feathering_spring);
    bf.outboard_flexible = !std::isinf(m.hub.outboard_feathering_spring);
    bf.hub_node = hub;
    bf.tip_node = tip;
    S.blade_frames.push_back(bf);
  }
  if (nb > 0) {
    S.blade_mass = 0;
    for (const auto& d : S.blade_dumbbells[0]) S.blade_mass += d.mass;
  }

  // ---- masses: dumbbells at the strip nodes, pylon rigid body ----
  {
    std::size_t iw = 0;
    for (const auto& sn : strip_nodes) {
      const Dumbbell* d = nullptr;
      if (iw < wing_db.size()) d = &wing_db[iw];
      else {
        const std::size_t q = iw - wing_db.size();
        d = &S.blade_dumbbells[q / static_cast<std::size_t>(ne)][q % static_cast<std::size_t>(ne)];
      }
      b.frame.add_nodal_mass(sn.node, dumbbell_nodal_mass(*d, sn.axes));
      ++iw;
    }
    Matrix6 mp = structure::rigid_body_mass(
        m.pylon.mass, -m.pylon.cg_ahead_of_ca * Y,
        Eigen::Vector3d(m.pylon.pitch_inertia, m.pylon.roll_inertia, m.pylon.yaw_inertia).asDiagonal());
    if (m.pylon.includes_blade_weights)
      for (int k = 0; k < nb; ++k)
        mp -= structure::rigid_body_mass(S.blade_mass, p_hub - p_pylon, Eigen::Matrix3d::Zero());
    // the dynamic-size solver compiled once (core/decompositions), not a fixed-size one instantiated here
    const SymmetricEigen es = symmetric_eigen(Eigen::MatrixXd(mp), false);
    if (!es.ok || es.values.minCoeff() < -1e-9 * std::max(1.0, es.values.maxCoeff()))
      throw std::invalid_argument(
          "pylon: removing the blades' weight (includes_blade_weights) leaves a negative mass or inertia; the pylon "
          "data cannot include blades this heavy");
    b.frame.add_nodal_mass(pylon, mp);
  }

  check_frame_connected(b.frame.node_count(), b.names, b.links, root);

  S.system = b.frame.assemble();
  S.physical_dof_count = 6 * b.frame.node_count();
  out.beam_tags = b.beam_tags;

  // ---- node axes (eqs. 177-179): strip axes at strip nodes, global elsewhere ----
  const Eigen::Index n = S.system.stiffness.rows();
  S.axes_transformation = Eigen::MatrixXd::Identity(n, n);
  S.full_dof_names = S.system.dof_names;
  std::vector<int> first_dof(static_cast<std::size_t>(b.frame.node_count()), -1);
  {
    int c = 0;
    for (int nd = 0; nd < b.frame.node_count(); ++nd) {
      if (b.dependent[static_cast<std::size_t>(nd)] || nd == root) continue;
      first_dof[static_cast<std::size_t>(nd)] = c;
      c += 6;
    }
  }
  static const char* local_names[6] = {"translation s (beam axis)", "translation c (chordwise)",
                                       "translation n (strip normal)", "rotation about s (pitch)",
                                       "rotation about c", "rotation about n"};
  std::vector<int> strip_first;
  for (const auto& sn : strip_nodes) {
    const int f = first_dof[static_cast<std::size_t>(sn.node)];
    FF_ASSERT(f >= 0, "strip node must be independent");
    strip_first.push_back(f);
    S.axes_transformation.block(f, f, 6, 6) = block2(sn.axes).transpose();  // q_global = R^T q_local
    for (int d = 0; d < 6; ++d)
      S.full_dof_names[static_cast<std::size_t>(f + d)] = "node '" + sn.name + "' " + local_names[d];
  }
  const Eigen::MatrixXd& U3 = S.axes_transformation;
  S.full_stiffness = U3.transpose() * S.system.stiffness * U3;
  S.full_mass = U3.transpose() * S.system.mass * U3;
  S.full_stiffness = 0.5 * (S.full_stiffness + S.full_stiffness.transpose()).eval();
  S.full_mass = 0.5 * (S.full_mass + S.full_mass.transpose()).eval();
  {
    FrameSystem local{S.full_stiffness, S.full_mass, Eigen::MatrixXd(), S.full_dof_names};
    try {
      structure::check_no_mechanism(local, fmt::format("folding structure at fold {}", fmt_deg(fold)));
    } catch (const SolverError& e) {
      // name the released rotations left without a spring (the usual cause)
      std::string free;
      for (const auto& j : b.frame.joints())
        for (const auto& r : j.releases)
          if (r.stiffness == 0.0) free += fmt::format("{}joint '{}' {}", free.empty() ? "" : ", ", j.name, r.name);
      if (free.empty()) throw;
      throw SolverError(std::string(e.what()) + "; released rotations with a zero spring: " + free);
    }
  }

  // ---- pylon strips on the full DOFs ----
  struct PylonStripRows {
    Eigen::RowVectorXd h, alpha;
  };
  std::vector<PylonStripRows> pylon_rows;
  const Eigen::MatrixXd Tp = S.system.transformation.middleRows(6 * pylon, 6) * U3;  // pylon node motion
  for (const auto& ps : m.pylon.strips) {
    const Eigen::Vector3d nrm = ps.orientation == FoldingPylonStrip::Orientation::vertical ? Z : X;
    const Eigen::Vector3d xs = Y.cross(nrm);
    const Eigen::Vector3d r = -ps.ahead_of_ca * Y;
    // h = n . (u + theta x r), alpha = x_s . theta
    const Eigen::RowVectorXd h = nrm.transpose() * (Tp.topRows(3) - structure::skew(r) * Tp.bottomRows(3));
    const Eigen::RowVectorXd al = xs.transpose() * Tp.bottomRows(3);
    pylon_rows.push_back({h, al});
  }

  // ---- retained coordinates: strip-node (x_s, y, n, pitch), every DOF carrying mass, pylon-strip DOFs ----
  std::vector<bool> keep(static_cast<std::size_t>(n), false);
  for (int f : strip_first)
    for (int d = 0; d < 4; ++d) keep[static_cast<std::size_t>(f + d)] = true;
  const double mscale = std::max(S.full_mass.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  for (Eigen::Index i = 0; i < n; ++i)
    if (S.full_mass.row(i).cwiseAbs().maxCoeff() > 1e-13 * mscale) keep[static_cast<std::size_t>(i)] = true;
  for (const auto& pr : pylon_rows)
    for (Eigen::Index i = 0; i < n; ++i)
      if (std::abs(pr.h(i)) > 1e-12 || std::abs(pr.alpha(i)) > 1e-12) keep[static_cast<std::size_t>(i)] = true;
  std::vector<int> pos(static_cast<std::size_t>(n), -1);
  for (Eigen::Index i = 0; i < n; ++i)
    if (keep[static_cast<std::size_t>(i)]) {
      pos[static_cast<std::size_t>(i)] = static_cast<int>(S.retained.size());
      S.retained.push_back(static_cast<int>(i));
      S.retained_names.push_back(S.full_dof_names[static_cast<std::size_t>(i)]);
    }
  const Eigen::Index nr = static_cast<Eigen::Index>(S.retained.size());

  // ---- condensation (eq. 180) and static recovery ----
  S.stiffness = eliminate_coordinates(S.full_stiffness, S.retained, S.full_dof_names);
  S.recovery = structure::static_condensation(S.full_stiffness, S.retained).recovery;
  S.mass.resize(nr, nr);
  for (Eigen::Index r = 0; r < nr; ++r)
    for (Eigen::Index c = 0; c < nr; ++c)
      S.mass(r, c) = S.full_mass(S.retained[static_cast<std::size_t>(r)], S.retained[static_cast<std::size_t>(c)]);
  S.flexibility = S.stiffness.ldlt().solve(Eigen::MatrixXd::Identity(nr, nr));  // eq. 181

  // ---- strips ----
  S.dumbbell_transformation = Eigen::MatrixXd::Identity(nr, nr);
  S.dumbbell_names = S.retained_names;
  for (std::size_t i = 0; i < strip_nodes.size(); ++i) {
    const auto& sn = strip_nodes[i];
    FoldingStrip st;
    st.name = sn.name;
    const bool is_wing = i < static_cast<std::size_t>(nw);
    st.kind = is_wing ? StripKind::wing : StripKind::blade;
    const int kb = is_wing ? -1 : static_cast<int>((i - static_cast<std::size_t>(nw)) / static_cast<std::size_t>(ne));
    st.blade = kb;
    st.station = is_wing ? static_cast<int>(i) : static_cast<int>((i - static_cast<std::size_t>(nw)) % static_cast<std::size_t>(ne));
    st.position = b.frame.nodes()[static_cast<std::size_t>(sn.node)].position;
    st.span_axis = sn.axes.row(0).transpose();
    st.normal = sn.axes.row(2).transpose();
    const FoldingBeamSections& tab = is_wing ? m.wing.sections : m.blades.sections;
    double s_at = 0, width = 0;
    if (is_wing) {
      const auto [a, c] = tributary(st.station + 1, nw, hw, L);
      s_at = (st.station + 1) * hw;
      width = c - a;
      st.sweep = m.wing.sweep;
      st.lift_curve_slope = m.wing.lift_curve_slope;
    } else {
      const auto [a, c] = tributary(st.station + 1, ne, hb, Lb);
      s_at = rh + (st.station + 1) * hb;
      width = c - a;
      st.sweep = fold;
      st.lift_curve_slope = m.blades.lift_curve_slope;
    }
    const double chord = section_value(tab, tab.chord, s_at, 0.0);
    const double xea = section_value(tab, tab.elastic_axis, s_at, 0.25);
    st.semichord = 0.5 * chord;
    st.width = width;
    // The free stream in the strip's chord plane (Sideslip, docs/THEORY.md): with sideslip its component along
    // the normal is a steady incidence, which the linear strip theory about the undeflected state leaves out;
    // the sweep is the angle between the span and the plane normal to that stream. Without sideslip the
    // stream Y lies in every wing and blade chord plane and the sweep is the wing's or the fold angle.
    Eigen::Vector3d stream = Y;
    if (m.sideslip != 0.0) {
      const Eigen::Vector3d v(std::sin(m.sideslip), std::cos(m.sideslip), 0.0);
      const Eigen::Vector3d nrm = sn.axes.row(2).transpose();
      stream = (v - v.dot(nrm) * nrm).normalized();  // |v.n| <= sin 45 deg: never the normal itself
      st.sweep = std::asin(std::clamp(stream.dot(sn.axes.row(0).transpose()), -1.0, 1.0));
    }
    const double cs = std::cos(st.sweep);
    st.streamwise_semichord = cs > 1e-9 ? st.semichord / cs : 0.0;
    st.streamwise_width = width * std::max(cs, 0.0);
    st.a = 2.0 * xea - 1.0;
    st.gust_width_factor = st.normal.z();
    st.plunge_index = pos[static_cast<std::size_t>(strip_first[i] + 2)];
    st.pitch_index = pos[static_cast<std::size_t>(strip_first[i] + 3)];
    st.to_retained = Eigen::MatrixXd::Zero(2, nr);
    st.to_retained(0, st.plunge_index) = 1.0;
    st.to_retained(1, st.pitch_index) = 1.0;
    // streamwise angle of attack: rotation about x_cs = y x n; in the strip axes x_cs = (y.c) s - (y.s) c,
    // so alpha_s = (y.c) theta_s - (y.s) theta_c with theta_c = -dh/ds (Bisplinghoff & Ashley 1962 sec. 7-3:
    // an upward bending slope is an incidence -w' sin(Lambda) in the streamwise plane)
    st.cross_stream_axis = stream.cross(st.normal).normalized();
    const Eigen::Vector3d chord_axis = st.normal.cross(st.span_axis);
    st.bending_slope = -S.recovery.row(strip_first[i] + 4);
    st.streamwise_motion = st.to_retained;
    st.streamwise_motion.row(1) = stream.dot(chord_axis) * st.to_retained.row(1) + stream.dot(st.span_axis) * st.bending_slope;
    // dumbbell points: quarter and three-quarter chord of the streamwise section (eqs. 156-160)
    st.dumbbell_d = st.semichord > 0 ? st.semichord : 1.0;
    st.dumbbell_xbar = st.semichord > 0 ? (xea - 0.25) * chord : 0.0;
    const Eigen::Matrix2d u1 = dumbbell_matrix(st.dumbbell_d, st.dumbbell_xbar);
    const int ip = st.plunge_index, ia = st.pitch_index;
    S.dumbbell_transformation(ip, ip) = u1(0, 0);
    S.dumbbell_transformation(ip, ia) = u1(0, 1);
    S.dumbbell_transformation(ia, ip) = u1(1, 0);
    S.dumbbell_transformation(ia, ia) = u1(1, 1);
    S.dumbbell_names[static_cast<std::size_t>(ip)] = "node '" + sn.name + "' h1 (quarter chord)";
    S.dumbbell_names[static_cast<std::size_t>(ia)] = "node '" + sn.name + "' h2 (three-quarter chord)";
    S.strips.push_back(std::move(st));
  }
  for (std::size_t i = 0; i < m.pylon.strips.size(); ++i) {
    const auto& ps = m.pylon.strips[i];
    FoldingStrip st;
    st.name = ps.name.empty() ? fmt::format("pylon strip {}", i + 1) : ps.name;
    st.kind = StripKind::pylon;
    st.station = static_cast<int>(i);
    st.normal = ps.orientation == FoldingPylonStrip::Orientation::vertical ? Z : X;
    st.span_axis = Y.cross(st.normal);
    st.position = p_pylon - ps.ahead_of_ca * Y;
    st.semichord = st.streamwise_semichord = ps.semichord;
    st.width = st.streamwise_width = ps.width;
    st.a = ps.a;
    st.lift_curve_slope = ps.lift_curve_slope;
    st.gust_width_factor = st.normal.z();
    st.to_retained = Eigen::MatrixXd::Zero(2, nr);
    for (Eigen::Index c = 0; c < nr; ++c) {
      st.to_retained(0, c) = pylon_rows[i].h(S.retained[static_cast<std::size_t>(c)]);
      st.to_retained(1, c) = pylon_rows[i].alpha(S.retained[static_cast<std::size_t>(c)]);
    }
    // pylon strips lie along the stream with their pitch about the cross-stream axis already
    st.cross_stream_axis = st.span_axis;
    st.streamwise_motion = st.to_retained;
    st.bending_slope = Eigen::RowVectorXd::Zero(nr);
    S.strips.push_back(std::move(st));
  }

  // ---- dumbbell forms (eqs. 162, 182-186) ----
  const Eigen::MatrixXd& U = S.dumbbell_transformation;
  const Eigen::MatrixXd Uinv = U.inverse();  // block 2x2 / identity: well conditioned
  S.dumbbell_stiffness = U.transpose() * S.stiffness * U;
  S.dumbbell_mass = U.transpose() * S.mass * U;
  S.dumbbell_flexibility = Uinv * S.flexibility * Uinv.transpose();  // U4^T SIC U4, U4 = U^-T
  S.frame = std::move(b.frame);
  return out;
}

}  // namespace

void check_frame_connected(int node_count, const std::vector<std::string>& names,
                           const std::vector<std::pair<int, int>>& connections, int root) {
  std::vector<std::vector<int>> adj(static_cast<std::size_t>(node_count));
  for (const auto& [a, c] : connections) {
    if (a < 0 || c < 0 || a >= node_count || c >= node_count)
      throw std::invalid_argument(fmt::format("connection {}-{} refers to a node that does not exist", a, c));
    adj[static_cast<std::size_t>(a)].push_back(c);
    adj[static_cast<std::size_t>(c)].push_back(a);
  }
  std::vector<bool> seen(static_cast<std::size_t>(node_count), false);
  std::queue<int> q;
  q.push(root);
  seen[static_cast<std::size_t>(root)] = true;
  while (!q.empty()) {
    const int v = q.front();
    q.pop();
    for (int w : adj[static_cast<std::size_t>(v)])
      if (!seen[static_cast<std::size_t>(w)]) {
        seen[static_cast<std::size_t>(w)] = true;
        q.push(w);
      }
  }
  for (int v = 0; v < node_count; ++v)
    if (!seen[static_cast<std::size_t>(v)])
      throw std::invalid_argument(fmt::format(
          "folding structure: node '{}' is not connected to the wing root (no element, rigid link or joint "
          "reaches it)",
          static_cast<std::size_t>(v) < names.size() ? names[static_cast<std::size_t>(v)] : std::to_string(v)));
}

Eigen::MatrixXd eliminate_coordinates(const Eigen::MatrixXd& k, const std::vector<int>& kept,
                                      const std::vector<std::string>& names) {
  const Eigen::Index n = k.rows();
  std::vector<bool> is_kept(static_cast<std::size_t>(n), false);
  for (int i : kept) {
    FF_ASSERT(i >= 0 && i < n, "kept coordinate out of range");
    is_kept[static_cast<std::size_t>(i)] = true;
  }
  Eigen::MatrixXd w = k;
  for (Eigen::Index e = 0; e < n; ++e) {
    if (is_kept[static_cast<std::size_t>(e)]) continue;
    const double piv = w(e, e);
    // pivot relative to the coordinate's own stiffness: a vanishing pivot is a mechanism among the
    // eliminated coordinates
    if (!(piv > 1e-12 * std::abs(k(e, e))) || !(k(e, e) > 0))
      throw SolverError(fmt::format(
          "coordinate elimination (eq. 180): zero pivot at {}: the stiffness is singular (a mechanism)",
          static_cast<std::size_t>(e) < names.size() ? names[static_cast<std::size_t>(e)] : std::to_string(e)));
    const Eigen::VectorXd col = w.col(e);
    w.noalias() -= col * (col.transpose() / piv);  // eq. 180: K_ij - K_in K_nj / K_nn
  }
  const Eigen::Index a = static_cast<Eigen::Index>(kept.size());
  Eigen::MatrixXd r(a, a);
  for (Eigen::Index i = 0; i < a; ++i)
    for (Eigen::Index j = 0; j < a; ++j) r(i, j) = w(kept[static_cast<std::size_t>(i)], kept[static_cast<std::size_t>(j)]);
  return 0.5 * (r + r.transpose());
}

Eigen::Matrix2d dumbbell_matrix(double d, double xbar) {
  if (!(d > 0)) throw std::invalid_argument(fmt::format("dumbbell length must be > 0, found {}", d));
  const double ybar = d - xbar;  // eq. 159
  Eigen::Matrix2d u;
  u << ybar / d, xbar / d, -1.0 / d, 1.0 / d;  // eq. 160
  return u;
}

Eigen::Matrix2d dumbbell_mass_matrix(const Dumbbell& db, double d, double xbar) {
  const Eigen::Matrix2d u = dumbbell_matrix(d, xbar);
  Eigen::Matrix2d m;
  m << db.mass, db.unbalance, db.unbalance, db.inertia;  // eq. 161
  return u.transpose() * m * u;                          // eq. 162
}

const char* folding_energy_group_name(FoldingEnergyGroup g) {
  switch (g) {
    case FoldingEnergyGroup::wing_beam: return "wing beam";
    case FoldingEnergyGroup::wing_chord: return "wing chord";
    case FoldingEnergyGroup::wing_torsion: return "wing torsion";
    case FoldingEnergyGroup::wing_axial: return "wing axial";
    case FoldingEnergyGroup::pylon_pitch: return "pylon pitch";
    case FoldingEnergyGroup::pylon_yaw: return "pylon yaw";
    case FoldingEnergyGroup::mast_torsion: return "mast torsion";
    case FoldingEnergyGroup::mast_bending: return "mast bending";
    case FoldingEnergyGroup::hub: return "hub";
    case FoldingEnergyGroup::blade_beam: return "blade beam";
    case FoldingEnergyGroup::blade_chord: return "blade chord";
    case FoldingEnergyGroup::blade_torsion: return "blade torsion";
    case FoldingEnergyGroup::blade_axial: return "blade axial";
    case FoldingEnergyGroup::inboard_feathering: return "inboard feathering";
    case FoldingEnergyGroup::fold_hinge: return "fold hinge";
    case FoldingEnergyGroup::outboard_feathering: return "outboard feathering";
    case FoldingEnergyGroup::count: break;
  }
  return "?";
}

namespace {
FoldingModes modes_of(const FoldingStructure& s, const std::vector<BeamTag>& beams,
                      const std::vector<ReleaseTag>& releases, int count, int blade_count) {
  FrameSystem red{s.stiffness, s.mass, Eigen::MatrixXd(), s.retained_names};
  const auto fm = structure::frame_normal_modes(red, count);
  FoldingModes out;
  out.fold_angle = s.fold_angle;
  out.retained_count = static_cast<int>(s.retained.size());
  out.full_count = static_cast<int>(s.full_stiffness.rows());
  for (Eigen::Index k = 0; k < fm.omega_squared.size(); ++k) {
    FoldingMode md;
    md.frequency = std::sqrt(std::max(fm.omega_squared(k), 0.0));
    md.shape = fm.shapes.col(k);
    const Eigen::VectorXd q = s.axes_transformation * (s.recovery * md.shape);  // independent, global axes
    const Eigen::VectorXd u = s.system.transformation * q;
    const auto e = s.frame.beam_strain_energy(u);
    std::array<double, static_cast<int>(FoldingEnergyGroup::count)> g{};
    std::vector<double> per_blade(static_cast<std::size_t>(blade_count), 0.0);
    for (std::size_t i = 0; i < e.size(); ++i) {
      const auto& t = beams[i];
      const auto add = [&](FoldingEnergyGroup grp, double v) { g[static_cast<std::size_t>(grp)] += v; };
      const double tot = e[i][0] + e[i][1] + e[i][2] + e[i][3];
      if (t.kind == 0) {
        add(FoldingEnergyGroup::wing_axial, e[i][0]);
        add(FoldingEnergyGroup::wing_torsion, e[i][1]);
        add(FoldingEnergyGroup::wing_beam, e[i][2]);
        add(FoldingEnergyGroup::wing_chord, e[i][3]);
      } else if (t.kind == 1) {
        add(FoldingEnergyGroup::mast_torsion, e[i][1]);
        add(FoldingEnergyGroup::mast_bending, e[i][0] + e[i][2] + e[i][3]);
      } else if (t.kind == 2) {
        add(FoldingEnergyGroup::hub, tot);
      } else {
        add(FoldingEnergyGroup::blade_axial, e[i][0]);
        add(FoldingEnergyGroup::blade_torsion, e[i][1]);
        add(FoldingEnergyGroup::blade_beam, e[i][2]);
        add(FoldingEnergyGroup::blade_chord, e[i][3]);
      }
      if (t.blade >= 0) per_blade[static_cast<std::size_t>(t.blade)] += tot;
    }
    for (const auto& r : releases) {
      const double phi = q(s.frame.release_dof_index(r.joint, r.release));
      const double v = 0.5 * r.stiffness * phi * phi;
      g[static_cast<std::size_t>(r.group)] += v;
      if (r.blade >= 0) per_blade[static_cast<std::size_t>(r.blade)] += v;
    }
    double total = 0;
    for (double v : g) total += v;
    if (total <= 0) total = 1;
    std::size_t best = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      md.energy_share[i] = g[i] / total;
      if (g[i] > g[best]) best = i;
    }
    for (double& v : per_blade) v /= total;
    md.blade_energy_share = per_blade;
    md.name = folding_energy_group_name(static_cast<FoldingEnergyGroup>(best));
    out.modes.push_back(std::move(md));
  }
  return out;
}
}  // namespace

namespace {

void add_sections(KeyWriter& k, const FoldingBeamSections& t) {
  k.add(static_cast<int>(t.interpolation));
  for (const auto* v : {&t.station, &t.ei_beam, &t.ei_chord, &t.gj, &t.ea, &t.mass_per_length, &t.cg_ahead,
                        &t.torsional_inertia, &t.chord, &t.elastic_axis})
    k.add(*v);
}

void add_stiffness(KeyWriter& k, const BeamStiffness& s) {
  for (double v : {s.ea, s.gj, s.ei_y, s.ei_z}) k.add(v);
}

}  // namespace

std::string folding_structure_key(const FoldingModel& m, double fold_angle) {
  KeyWriter k;
  k.add(fold_angle);
  k.add(m.name);
  k.add(m.sideslip);
  const auto& w = m.wing;
  for (double v : {w.length, w.sweep, w.lift_curve_slope}) k.add(v);
  k.add(w.element_count);
  add_sections(k, w.sections);
  k.add(static_cast<int>(w.lumped_masses.size()));
  for (const auto& l : w.lumped_masses) {
    k.add(l.name);
    for (double v : {l.station, l.mass, l.cg_ahead, l.torsional_inertia}) k.add(v);
  }
  const auto& p = m.pylon;
  for (double v : {p.mass, p.cg_ahead_of_ca, p.pitch_inertia, p.yaw_inertia, p.roll_inertia, p.ca_aft_of_ea,
                   p.mast_offset, p.pitch_spring, p.yaw_spring})
    k.add(v);
  k.add(p.includes_blade_weights ? 1 : 0);
  k.add(static_cast<int>(p.strips.size()));
  for (const auto& s : p.strips) {
    k.add(s.name);
    k.add(static_cast<int>(s.orientation));
    for (double v : {s.ahead_of_ca, s.semichord, s.width, s.a, s.lift_curve_slope}) k.add(v);
  }
  k.add(m.mast.length);
  add_stiffness(k, m.mast.stiffness);
  const auto& h = m.hub;
  for (double v : {h.mass, h.polar_inertia, h.diametral_inertia, h.fold_hinge_radius, h.inboard_feathering_spring,
                   h.fold_spring, h.outboard_feathering_spring})
    k.add(v);
  k.add(h.rigid_hub_elements ? 1 : 0);
  add_stiffness(k, h.hub_element);
  const auto& b = m.blades;
  k.add(b.count);
  k.add(b.elastic_element_count);
  for (double v : {b.radius, b.lift_curve_slope}) k.add(v);
  add_sections(k, b.sections);
  return k.text();
}

FoldingStructure build_folding_structure(const FoldingModel& model, double fold_angle) {
  return build_tagged(model, fold_angle).s;
}

std::string folding_structure_store_key(const FoldingModel& model, double fold_angle) {
  return "folding structure\n" + folding_structure_key(model, fold_angle);
}

std::shared_ptr<const FoldingStructure> shared_folding_structure(const FoldingModel& model, double fold_angle) {
  return shared_derived<FoldingStructure>(folding_structure_store_key(model, fold_angle),
                                          [&] { return build_folding_structure(model, fold_angle); });
}

FoldingModes folding_normal_modes(const FoldingStructure& s, int count) {
  // tags are rebuilt from the frame's beam and joint names (the structure is self-contained)
  std::vector<BeamTag> beams;
  int blade_count = 0;
  for (const auto& bm : s.frame.beams()) {
    BeamTag t;
    int k = 0;
    if (bm.name.rfind("wing", 0) == 0) t.kind = 0;
    else if (bm.name == "mast") t.kind = 1;
    else if (std::sscanf(bm.name.c_str(), "blade %d", &k) == 1) {
      t.kind = bm.name.find("hub element") != std::string::npos ? 2 : 3;
      t.blade = k - 1;
      blade_count = std::max(blade_count, k);
    }
    beams.push_back(t);
  }
  std::vector<ReleaseTag> rel;
  for (std::size_t j = 0; j < s.frame.joints().size(); ++j) {
    const auto& jt = s.frame.joints()[j];
    int k = 0;
    const int blade = std::sscanf(jt.name.c_str(), "blade %d", &k) == 1 ? k - 1 : -1;
    blade_count = std::max(blade_count, blade + 1);
    for (std::size_t r = 0; r < jt.releases.size(); ++r) {
      const auto& rr = jt.releases[r];
      FoldingEnergyGroup g = rr.name == "pitch"                ? FoldingEnergyGroup::pylon_pitch
                             : rr.name == "yaw"                ? FoldingEnergyGroup::pylon_yaw
                             : rr.name == "inboard feathering" ? FoldingEnergyGroup::inboard_feathering
                             : rr.name == "fold"               ? FoldingEnergyGroup::fold_hinge
                                                               : FoldingEnergyGroup::outboard_feathering;
      rel.push_back({static_cast<int>(j), static_cast<int>(r), g, blade, rr.stiffness});
    }
  }
  return modes_of(s, beams, rel, count, blade_count);
}

std::vector<FoldingModes> folding_modes_versus_fold(const FoldingModel& model, const std::vector<double>& folds,
                                                    int count) {
  std::vector<FoldingModes> out;
  for (double f : folds) out.push_back(folding_normal_modes(build_folding_structure(model, f), count));
  return out;
}

}  // namespace ff::assembly
