// Airframe normal modes: builds the beam/rigid-pylon frame, solves K x = omega^2 M x, extracts eq. 92 mode
// data and evaluates eq. 95.
#include "airframe/airframe_modes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/eigen_solvers.hpp"
#include "core/derived_store.hpp"
#include "core/diagnostics.hpp"
#include "core/interpolation.hpp"
#include "core/thread_pool.hpp"
#include "core/units.hpp"

namespace ff::airframe {

using structure::FrameModel;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("airframe model: " + what);
}

// Rows: elastic axis outboard (x), chordwise forward (y), wing normal up (z = x cross y), fixed axes.
Matrix3d wing_axes(const AirframeModel& m) {
  const double cl = std::cos(m.sweep), sl = std::sin(m.sweep), cg = std::cos(m.dihedral), sg = std::sin(m.dihedral);
  const Vector3d ex(-sl * cg, cl * cg, -sg);  // Z_F down: a tip-up dihedral has a negative Z component
  return structure::beam_axes(Vector3d::Zero(), ex, Vector3d(1, 0, 0));
}

WingSection section_at(const WingTable& t, double s) {
  std::vector<double> v(t.span.size());
  auto field = [&](double WingSection::*f) {
    for (std::size_t i = 0; i < t.span.size(); ++i) v[i] = t.sections[i].*f;
    return interp_linear(t.span, v, s);
  };
  WingSection w;
  w.ei_beam = field(&WingSection::ei_beam);
  w.ei_chord = field(&WingSection::ei_chord);
  w.gj = field(&WingSection::gj);
  w.ea = field(&WingSection::ea);
  w.mass_per_length = field(&WingSection::mass_per_length);
  w.cg_offset = field(&WingSection::cg_offset);
  w.torsional_inertia = field(&WingSection::torsional_inertia);
  return w;
}

// Pylon axes X, Y, Z (columns) in fixed axes at conversion angle theta_pc (report section II.A.1).
Matrix3d pylon_axes(double theta_pc) {
  const double c = std::cos(theta_pc), s = std::sin(theta_pc);
  Matrix3d a;
  a.col(0) = Vector3d(-s, 0, -c);
  a.col(1) = Vector3d(0, 1, 0);
  a.col(2) = Vector3d(c, 0, -s);
  return a;
}
Vector3d yaw_axis(double theta_pc) { return -pylon_axes(theta_pc).col(0); }  // e_2 of eq. 90

// Nodal 6x6 mass (fixed axes) of a strip lump: mass m, chordwise offset y, torsional inertia about the
// elastic axis i_ea, in the strip form of eq. 95.
structure::Matrix6 strip_lump(const Matrix3d& axes, double m, double y, double i_ea) {
  structure::Matrix6 b = structure::Matrix6::Zero();
  b.topLeftCorner<3, 3>() = axes;
  b.bottomRightCorner<3, 3>() = axes;
  return b.transpose() * structure::strip_section_mass(m, y, i_ea) * b;
}

struct Built {
  FrameModel frame;
  std::vector<int> wing_nodes;
  std::vector<double> node_span;
  int pylon_node = -1;
  int joint = -1;
  int pitch_release = -1;
  int yaw_release = -1;
  Matrix3d axes;
  // node-lumped strip masses (eq. 95 with strips at the nodes)
  std::vector<double> node_mass, node_moment, node_inertia;
  std::vector<std::pair<int, int>> root_free_dofs;  // root DOFs left free (free-free models)
  std::vector<int> fuselage_nodes;                  // elastic fuselage, nose to tail (the root among them)
  int fuselage_first_beam = -1;                     // beams from here on are fuselage elements
  int crew_node = -1, cg_node = -1, empennage_node = -1;
};

FuselageSection fuselage_section_at(const ElasticFuselage& f, double x) {
  std::vector<double> v(f.stations.size());
  auto field = [&](double FuselageSection::*m) {
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = f.sections[i].*m;
    return interp_linear(f.stations, v, x);
  };
  return {field(&FuselageSection::ei_vertical), field(&FuselageSection::ei_lateral), field(&FuselageSection::gj),
          field(&FuselageSection::mass_per_length), field(&FuselageSection::roll_inertia)};
}

// Uniform stations over [lo, hi] with n elements; each special station takes the nearest unclaimed interior
// node, or a node of its own when none is free (as the wing's lumped masses do).
std::vector<double> stations_with(double lo, double hi, int n, const std::vector<double>& special) {
  std::vector<double> s;
  for (int k = 0; k <= n; ++k) s.push_back(lo + (hi - lo) * k / n);
  std::vector<bool> claimed(s.size(), false);
  const double merge = 1e-6 * (hi - lo);
  std::vector<double> extra;
  for (double x : special) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < s.size(); ++k)
      if (std::abs(s[k] - x) < std::abs(s[best] - x)) best = k;
    if (std::abs(s[best] - x) < merge) {
      claimed[best] = true;
    } else if (!claimed[best] && best > 0 && best + 1 < s.size()) {
      s[best] = x;
      claimed[best] = true;
    } else {
      extra.push_back(x);
    }
  }
  for (double x : extra) {
    bool near = false;
    for (double y : s) near = near || std::abs(x - y) < merge;
    if (!near) s.push_back(x);
  }
  std::sort(s.begin(), s.end());
  return s;
}

int nearest(const std::vector<double>& s, double x) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < s.size(); ++k)
    if (std::abs(s[k] - x) < std::abs(s[best] - x)) best = k;
  return static_cast<int>(best);
}

// Half the elastic fuselage on the X_F axis (the semispan model's share, like the rigid fuselage's), the
// root node at the wing station; the plane-of-symmetry DOFs of the root condition fixed at every node.
void add_elastic_fuselage(const AirframeModel& m, const AirframeOptions& opt, Built& b,
                          const std::array<int, 3>& fixed) {
  const auto& f = m.elastic_fuselage;
  const std::vector<double> st = stations_with(f.stations.front(), f.stations.back(), opt.fuselage_element_count,
                                               {f.wing_station, f.empennage_station, f.crew_station, f.cg_station});
  const int root = b.wing_nodes.front();
  const int at_wing = nearest(st, f.wing_station);
  for (std::size_t k = 0; k < st.size(); ++k)
    b.fuselage_nodes.push_back(static_cast<int>(k) == at_wing
                                   ? root
                                   : b.frame.add_node(Vector3d(f.wing_station - st[k], 0, 0),
                                                      fmt::format("fuselage station {:.4g} m", st[k])));
  b.fuselage_first_beam = static_cast<int>(b.frame.beams().size());
  for (std::size_t k = 0; k + 1 < st.size(); ++k) {
    const double h = st[k + 1] - st[k];
    const FuselageSection c = fuselage_section_at(f, 0.5 * (st[k] + st[k + 1]));
    const double ei_max = std::max(c.ei_vertical, c.ei_lateral);
    // local x aft, local y = Y_F: EI about local y is the vertical bending, about local z the lateral
    structure::BeamStiffness bs{0.5 * 1e3 * ei_max / (h * h), 0.5 * (c.gj > 0 ? c.gj : 1e4 * ei_max),
                                0.5 * c.ei_vertical, 0.5 * c.ei_lateral};  // EA, and GJ when 0: effectively rigid
    const auto sm = structure::strip_section_mass(0.5 * c.mass_per_length, 0.0, 0.5 * c.roll_inertia);
    b.frame.add_beam(b.fuselage_nodes[k], b.fuselage_nodes[k + 1], bs, sm, Vector3d(0, 1, 0), opt.mass_model,
                     fmt::format("fuselage element {} ({:.4g} to {:.4g} m)", k + 1, st[k], st[k + 1]));
  }
  if (f.empennage_mass > 0.0) {
    Matrix3d j = Matrix3d::Zero();
    j.diagonal() << 0.5 * f.empennage_roll_inertia, 0.5 * f.empennage_pitch_inertia, 0.5 * f.empennage_yaw_inertia;
    b.frame.add_point_mass(b.fuselage_nodes[nearest(st, f.empennage_station)], 0.5 * f.empennage_mass,
                           Vector3d::Zero(), j);
  }
  b.crew_node = b.fuselage_nodes[nearest(st, f.crew_station)];
  b.empennage_node = b.fuselage_nodes[nearest(st, f.empennage_station)];
  b.cg_node = b.fuselage_nodes[nearest(st, f.cg_station)];
  for (int n : b.fuselage_nodes)
    for (int d : fixed)
      if (n != root) b.frame.fix(n, d);
}

std::vector<double> node_stations(const AirframeModel& m, int n) {
  // Uniform nodes; each lumped mass takes the nearest free interior node (so no element gets shorter than
  // half the uniform length), or a node of its own when none is free.
  std::vector<double> spans;
  for (const auto& lm : m.lumped_masses) spans.push_back(lm.span);
  return stations_with(0.0, m.wing_length, n, spans);
}

Built build(const AirframeModel& m, const AirframeOptions& opt, double theta_pc, bool with_pylon) {
  Built b;
  b.axes = wing_axes(m);
  const Vector3d ex = b.axes.row(0).transpose();
  b.node_span = node_stations(m, opt.element_count);
  const std::size_t nn = b.node_span.size();
  b.node_mass.assign(nn, 0.0);
  b.node_moment.assign(nn, 0.0);
  b.node_inertia.assign(nn, 0.0);
  for (std::size_t k = 0; k < nn; ++k)
    b.wing_nodes.push_back(b.frame.add_node(ex * b.node_span[k], fmt::format("wing {:.4g} m", b.node_span[k])));
  for (std::size_t k = 0; k + 1 < nn; ++k) {
    const double h = b.node_span[k + 1] - b.node_span[k];
    const WingSection w = section_at(m.wing, 0.5 * (b.node_span[k] + b.node_span[k + 1]));
    structure::BeamStiffness st{w.ea, w.gj, w.ei_beam, w.ei_chord};
    if (st.ea <= 0.0) st.ea = 1e3 * std::max(w.ei_beam, w.ei_chord) / (h * h);  // effectively rigid axially
    const auto sm = structure::strip_section_mass(w.mass_per_length, w.cg_offset, w.torsional_inertia);
    b.frame.add_beam(b.wing_nodes[k], b.wing_nodes[k + 1], st, sm, Vector3d(1, 0, 0), opt.mass_model,
                     fmt::format("wing element {} ({:.4g} to {:.4g} m)", k + 1, b.node_span[k], b.node_span[k + 1]));
    for (std::size_t e : {k, k + 1}) {
      b.node_mass[e] += 0.5 * h * w.mass_per_length;
      b.node_moment[e] += 0.5 * h * w.mass_per_length * w.cg_offset;
      b.node_inertia[e] += 0.5 * h * w.torsional_inertia;
    }
  }
  for (const auto& lm : m.lumped_masses) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < nn; ++k)
      if (std::abs(b.node_span[k] - lm.span) < std::abs(b.node_span[best] - lm.span)) best = k;
    const double i_ea = lm.torsional_inertia + lm.mass * lm.cg_offset * lm.cg_offset;
    b.frame.add_nodal_mass(b.wing_nodes[best], strip_lump(b.axes, lm.mass, lm.cg_offset, i_ea));
    b.node_mass[best] += lm.mass;
    b.node_moment[best] += lm.mass * lm.cg_offset;
    b.node_inertia[best] += i_ea;
  }
  const int root = b.wing_nodes.front();
  if (m.root == RootCondition::cantilever) {
    for (int d = 0; d < 6; ++d) b.frame.fix(root, d);
  } else {
    const std::array<int, 3> fixed = m.root == RootCondition::free_free_symmetric ? std::array<int, 3>{1, 3, 5}
                                                                                  : std::array<int, 3>{0, 2, 4};
    if (m.elastic_fuselage.present()) {
      add_elastic_fuselage(m, opt, b, fixed);
    } else {
      const auto& f = m.fuselage;
      Matrix3d j = Matrix3d::Zero();
      j.diagonal() << 0.5 * f.roll_inertia, 0.5 * f.pitch_inertia, 0.5 * f.yaw_inertia;
      b.frame.add_point_mass(root, 0.5 * f.mass, Vector3d(f.cg_x, 0, f.cg_z), j);
    }
    for (int d = 0; d < 6; ++d) {
      if (std::find(fixed.begin(), fixed.end(), d) != fixed.end())
        b.frame.fix(root, d);
      else
        b.root_free_dofs.emplace_back(root, d);
    }
  }
  if (!with_pylon) return b;
  const int tip = b.wing_nodes.back();
  const Vector3d ca_offset(m.pylon.ca_x, m.pylon.ca_y, m.pylon.ca_z);
  const Vector3d ca = b.frame.nodes()[tip].position + ca_offset;
  int wing_side = tip;
  if (ca_offset.norm() > 0.0) {
    wing_side = b.frame.add_node(ca, "conversion axis (wing side)");
    b.frame.add_rigid_link(tip, wing_side);
  }
  b.pylon_node = b.frame.add_node(ca, "pylon at CA");
  std::vector<FrameModel::Release> rel;
  if (std::isfinite(m.attachment.pitch_spring)) {
    b.pitch_release = static_cast<int>(rel.size());
    rel.push_back({Vector3d(0, 1, 0), m.attachment.pitch_spring, "pylon pitch"});
  }
  if (std::isfinite(m.attachment.yaw_spring)) {
    b.yaw_release = static_cast<int>(rel.size());
    rel.push_back({yaw_axis(theta_pc), m.attachment.yaw_spring, "pylon yaw"});
  }
  b.joint = b.frame.add_joint(wing_side, b.pylon_node, rel, "pylon attachment");
  const Matrix3d a = pylon_axes(theta_pc);
  const auto& p = m.pylon;
  const Matrix3d jp = a * Vector3d(p.yaw_inertia, p.pitch_inertia, p.roll_inertia).asDiagonal() * a.transpose();
  b.frame.add_point_mass(b.pylon_node, p.mass, a * Vector3d(p.x_p, p.y_p, p.z_p), jp);
  Matrix3d jr = Matrix3d::Zero();
  if (m.rotor.gimbal == Gimbal::locked)
    jr = m.rotor.diametral_inertia * (a.col(0) * a.col(0).transpose() + a.col(1) * a.col(1).transpose());
  b.frame.add_point_mass(b.pylon_node, m.hub.mass + m.rotor.mass, a.col(2) * m.hub.mast_length, jr);
  return b;
}

std::string ordinal(int n) {
  if (n == 1) return "1st";
  if (n == 2) return "2nd";
  if (n == 3) return "3rd";
  return fmt::format("{}th", n);
}

// Strip stations, and masses for eq. 95 at them.
void strip_masses(const AirframeModel& m, const Built& b, AirframeModes& out) {
  auto& e = out.eq95;
  if (m.strip_span.empty()) {
    out.strip_span = b.node_span;
    e.strip_mass = b.node_mass;
    e.strip_inertia = b.node_inertia;
    for (std::size_t k = 0; k < b.node_mass.size(); ++k)
      e.strip_cg_offset.push_back(b.node_mass[k] > 0 ? b.node_moment[k] / b.node_mass[k] : 0.0);
    return;
  }
  out.strip_span = m.strip_span;
  const std::size_t ns = m.strip_span.size();
  std::vector<double> mass(ns, 0.0), moment(ns, 0.0), inertia(ns, 0.0);
  for (std::size_t k = 0; k < ns; ++k) {
    const double lo = k == 0 ? 0.0 : 0.5 * (m.strip_span[k - 1] + m.strip_span[k]);
    const double hi = k + 1 == ns ? m.wing_length : 0.5 * (m.strip_span[k] + m.strip_span[k + 1]);
    constexpr int kSub = 32;  // midpoint rule on the tributary width
    for (int i = 0; i < kSub; ++i) {
      const double s = lo + (hi - lo) * (i + 0.5) / kSub;
      const WingSection w = section_at(m.wing, s);
      const double ds = (hi - lo) / kSub;
      mass[k] += w.mass_per_length * ds;
      moment[k] += w.mass_per_length * w.cg_offset * ds;
      inertia[k] += w.torsional_inertia * ds;
    }
  }
  for (const auto& lm : m.lumped_masses) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < ns; ++k)
      if (std::abs(m.strip_span[k] - lm.span) < std::abs(m.strip_span[best] - lm.span)) best = k;
    mass[best] += lm.mass;
    moment[best] += lm.mass * lm.cg_offset;
    inertia[best] += lm.torsional_inertia + lm.mass * lm.cg_offset * lm.cg_offset;
  }
  e.strip_mass = mass;
  e.strip_inertia = inertia;
  for (std::size_t k = 0; k < ns; ++k) e.strip_cg_offset.push_back(mass[k] > 0 ? moment[k] / mass[k] : 0.0);
}

}  // namespace

void validate(const AirframeModel& m) {
  require(m.wing_length > 0 && std::isfinite(m.wing_length),
          fmt::format("wing length must be > 0, found {}", m.wing_length));
  require(std::abs(m.sweep) < 80 * kDegToRad, "sweep must be within +-80 deg");
  require(std::abs(m.dihedral) < 80 * kDegToRad, "dihedral must be within +-80 deg");
  const auto& t = m.wing;
  require(t.span.size() == t.sections.size() && !t.span.empty(), "wing table must have at least one station");
  require(strictly_increasing(t.span) || t.span.size() == 1, "wing stations must be strictly increasing");
  for (std::size_t i = 0; i < t.span.size(); ++i) {
    const auto& w = t.sections[i];
    const std::string at = fmt::format("wing station {} (span {} m)", i, t.span[i]);
    require(w.ei_beam > 0, at + fmt::format(": EI_beam must be > 0, found {}", w.ei_beam));
    require(w.ei_chord > 0, at + fmt::format(": EI_chord must be > 0, found {}", w.ei_chord));
    require(w.gj > 0, at + fmt::format(": GJ must be > 0, found {}", w.gj));
    require(w.ea >= 0, at + fmt::format(": EA must be >= 0 (0: axially rigid), found {}", w.ea));
    require(w.mass_per_length > 0, at + fmt::format(": mass per length must be > 0, found {}", w.mass_per_length));
    require(w.torsional_inertia >= 0,
            at + fmt::format(": torsional inertia must be >= 0, found {}", w.torsional_inertia));
    require(std::isfinite(w.cg_offset), at + ": cg offset is not finite");
  }
  for (const auto& lm : m.lumped_masses) {
    require(lm.mass > 0, fmt::format("lumped mass '{}': mass must be > 0, found {}", lm.name, lm.mass));
    require(lm.span >= 0 && lm.span <= m.wing_length * (1 + 1e-12),
            fmt::format("lumped mass '{}': span {} m is outside the wing [0, {}]", lm.name, lm.span, m.wing_length));
    require(lm.torsional_inertia >= 0, fmt::format("lumped mass '{}': inertia must be >= 0", lm.name));
  }
  const auto& p = m.pylon;
  require(p.mass > 0, fmt::format("pylon mass must be > 0, found {}", p.mass));
  require(p.pitch_inertia >= 0 && p.yaw_inertia >= 0 && p.roll_inertia >= 0, "pylon inertias must be >= 0");
  require(std::abs(p.incidence) <= kMaxPylonIncidence,
          fmt::format("pylon incidence must be within +-30 deg, found {} deg", p.incidence / kDegToRad));
  // 0 is accepted: a free hinge, which the solver reports as a mechanism unless something else restrains it.
  require(m.attachment.pitch_spring >= 0,
          fmt::format("pylon pitch spring must be >= 0 (or rigid), found {}", m.attachment.pitch_spring));
  require(m.attachment.yaw_spring >= 0,
          fmt::format("pylon yaw spring must be >= 0 (or rigid), found {}", m.attachment.yaw_spring));
  require(m.hub.mass >= 0 && m.rotor.mass >= 0 && m.rotor.diametral_inertia >= 0, "hub and rotor masses must be >= 0");
  require(m.hub.mast_length >= 0, "mast length must be >= 0");
  const auto& ef = m.elastic_fuselage;
  if (m.root != RootCondition::cantilever && !ef.present())
    require(m.fuselage.mass > 0, "a free-free model needs a fuselage mass > 0");
  if (ef.present()) {
    require(m.root != RootCondition::cantilever, "an elastic fuselage needs a free-free root condition");
    require(m.fuselage.mass == 0 && m.fuselage.roll_inertia == 0 && m.fuselage.pitch_inertia == 0 &&
                m.fuselage.yaw_inertia == 0 && m.fuselage.cg_x == 0 && m.fuselage.cg_z == 0,
            "an elastic fuselage replaces the rigid one: rigid fuselage mass, inertias and cg must be 0");
    require(ef.stations.size() == ef.sections.size() && ef.stations.size() >= 2 && strictly_increasing(ef.stations),
            "elastic fuselage stations: at least two, strictly increasing");
    for (std::size_t i = 0; i < ef.stations.size(); ++i) {
      const auto& c = ef.sections[i];
      const std::string at = fmt::format("fuselage station {} ({} m)", i, ef.stations[i]);
      require(c.ei_vertical > 0 && c.ei_lateral > 0,
              at + fmt::format(": EI vertical and lateral must be > 0, found {} and {}", c.ei_vertical, c.ei_lateral));
      require(c.gj >= 0, at + fmt::format(": GJ must be >= 0 (0: torsionally rigid), found {}", c.gj));
      require(c.mass_per_length > 0, at + fmt::format(": mass per length must be > 0, found {}", c.mass_per_length));
      require(c.roll_inertia >= 0, at + fmt::format(": roll inertia per length must be >= 0, found {}", c.roll_inertia));
    }
    const double lo = ef.stations.front(), hi = ef.stations.back();
    for (const auto& [what, x] : {std::pair<const char*, double>{"wing", ef.wing_station},
                                  {"empennage", ef.empennage_station}, {"crew", ef.crew_station}, {"cg", ef.cg_station}})
      require(x >= lo && x <= hi, fmt::format("{} station {} m is outside the fuselage [{}, {}]", what, x, lo, hi));
    require(ef.empennage_mass >= 0 && ef.empennage_roll_inertia >= 0 && ef.empennage_pitch_inertia >= 0 &&
                ef.empennage_yaw_inertia >= 0,
            "empennage mass and inertias must be >= 0");
    require(ef.tail_area >= 0 && ef.tail_lift_slope >= 0 && ef.tail_downwash_gradient >= 0 &&
                ef.tail_downwash_gradient < 1,
            "horizontal tail area and lift slope must be >= 0, its downwash gradient in [0, 1)");
  }
  for (std::size_t k = 0; k < m.strip_span.size(); ++k)
    require(m.strip_span[k] >= 0 && m.strip_span[k] <= m.wing_length * (1 + 1e-12) &&
                (k == 0 || m.strip_span[k] > m.strip_span[k - 1]),
            "strip stations must increase within the wing");
}

double generalized_mass_eq95(const ConversionAxisModeData& a, const StripModeData& s, const Eq95Masses& e) {
  double mw = 0.0;
  for (std::size_t i = 0; i < e.strip_mass.size(); ++i) {
    const double m = e.strip_mass[i];
    mw += m * (s.phi_x[i] * s.phi_x[i] + s.phi_z[i] * s.phi_z[i]) + e.strip_inertia[i] * s.phi_theta[i] * s.phi_theta[i] -
          2.0 * m * e.strip_cg_offset[i] * s.phi_z[i] * s.phi_theta[i];
  }
  const double c = std::cos(e.conversion_angle), sn = std::sin(e.conversion_angle);
  const double X = a.phi_x, Y = a.phi_y, Z = a.phi_z, ps = a.phi_psi, th = a.phi_theta;
  const double xp = e.x_p, yp = e.y_p, zp = e.z_p;
  const double t2 = X * X + Y * Y + Z * Z;
  // Y_p * psi terms with the signs of eq. 90 (printed eq. 95: -2 X_p Y_p, +2 Y_p cos, -2 Y_p sin).
  const double mp = e.pylon_mass * (t2 + (zp * zp + yp * yp) * ps * ps + (zp * zp + xp * xp) * th * th -
                                    (2 * zp * sn + 2 * xp * c) * th * X + 2 * xp * yp * th * ps -
                                    2 * yp * c * ps * X + 2 * zp * Y * ps - (2 * zp * c - 2 * xp * sn) * Z * th +
                                    2 * yp * sn * Z * ps);
  const double zh = e.mast_length;
  const double mh = e.hub_mass * (t2 + zh * zh * (ps * ps + th * th) - 2 * zh * (sn * th * X - Y * ps + c * Z * th));
  return mw + mp + mh + e.pitch_inertia * th * th + e.yaw_inertia * ps * ps;
}

std::string modes_key(const AirframeModel& m, const AirframeOptions& o, double theta_pc) {
  KeyWriter k;
  k.add(m.name);
  for (double v : {m.wing_length, m.sweep, m.dihedral, theta_pc}) k.add(v);
  k.add(static_cast<int>(m.root));
  k.add(m.wing.span);
  for (const auto& s : m.wing.sections)
    for (double v : {s.ei_beam, s.ei_chord, s.gj, s.ea, s.mass_per_length, s.cg_offset, s.torsional_inertia}) k.add(v);
  for (const auto& l : m.lumped_masses) {
    k.add(l.name);
    for (double v : {l.span, l.mass, l.cg_offset, l.torsional_inertia}) k.add(v);
  }
  const auto& f = m.fuselage;
  const auto& p = m.pylon;
  for (double v : {f.mass, f.roll_inertia, f.pitch_inertia, f.yaw_inertia, f.cg_x, f.cg_z, p.mass, p.x_p, p.y_p, p.z_p,
                   p.pitch_inertia, p.yaw_inertia, p.roll_inertia, p.ca_x, p.ca_y, p.ca_z, p.incidence, m.attachment.pitch_spring,
                   m.attachment.yaw_spring, m.hub.mass, m.hub.mast_length, m.rotor.mass, m.rotor.diametral_inertia})
    k.add(v);
  k.add(static_cast<int>(m.rotor.gimbal));
  k.add(m.strip_span);
  if (const auto& ef = m.elastic_fuselage; ef.present()) {
    k.add(ef.stations);
    for (const auto& c : ef.sections)
      for (double v : {c.ei_vertical, c.ei_lateral, c.gj, c.mass_per_length, c.roll_inertia}) k.add(v);
    for (double v : {ef.wing_station, ef.empennage_station, ef.empennage_mass, ef.empennage_roll_inertia,
                     ef.empennage_pitch_inertia, ef.empennage_yaw_inertia, ef.crew_station, ef.cg_station})
      k.add(v);
    k.add(o.fuselage_element_count);
  }
  k.add(o.mode_count);
  k.add(static_cast<int>(o.rigid_plunge) + 2 * static_cast<int>(o.rigid_pitch));
  k.add(o.element_count);
  k.add(static_cast<int>(o.mass_model));
  return k.text();
}

namespace {
AirframeModes compute_modes_at(const AirframeModel& m, const AirframeOptions& opt, double theta_pc);
}  // namespace

AirframeModes airframe_modes_at(const AirframeModel& m, const AirframeOptions& opt, double theta_pc) {
  if (current_derived_store() == nullptr) return compute_modes_at(m, opt, theta_pc);
  return *shared_derived<AirframeModes>("airframe modes\n" + modes_key(m, opt, theta_pc),
                                        [&] { return compute_modes_at(m, opt, theta_pc); });
}

namespace {
AirframeModes compute_modes_at(const AirframeModel& m, const AirframeOptions& opt, double theta_pc) {
  validate(m);
  if (opt.element_count < 1 || opt.element_count > 200)
    throw std::invalid_argument(fmt::format("airframe options: element count must be in [1, 200], found {}",
                                            opt.element_count));
  if (opt.mode_count < 1) throw std::invalid_argument("airframe options: mode count must be >= 1");
  if (m.elastic_fuselage.present() && (opt.fuselage_element_count < 1 || opt.fuselage_element_count > 200))
    throw std::invalid_argument(fmt::format("airframe options: fuselage element count must be in [1, 200], found {}",
                                            opt.fuselage_element_count));
  if ((opt.rigid_plunge || opt.rigid_pitch) && m.root != RootCondition::free_free_symmetric)
    throw std::invalid_argument("airframe options: rigid-body plunge and pitch need a free_free_symmetric wing root");
  const double theta = m.pylon.axes_angle(theta_pc);
  Built b = build(m, opt, theta, true);
  const std::string where = fmt::format("airframe '{}' at conversion angle {:.4g} deg", m.name, theta_pc / kDegToRad);
  const int rigid = m.root == RootCondition::cantilever ? 0 : 3;
  auto sys = b.frame.assemble();
  try {
    if (rigid > 0)
      structure::check_no_mechanism(b.frame.assemble(b.root_free_dofs), where);
    else
      structure::check_no_mechanism(sys, where);
  } catch (const SolverError& e) {
    throw SolverError(std::string(e.what()) +
                      " (a free pylon pitch or yaw needs a spring: give pylon.pitch_spring / yaw_spring or 'rigid')");
  }
  const auto fm = structure::frame_normal_modes(sys, opt.mode_count, rigid);

  AirframeModes out;
  out.conversion_angle = theta_pc;
  out.rigid_body_modes_removed = rigid;
  out.dof_count = static_cast<int>(sys.stiffness.rows());
  out.elastic_fuselage = m.elastic_fuselage.present();
  strip_masses(m, b, out);
  auto& e = out.eq95;
  e.pylon_mass = m.pylon.mass;
  e.x_p = m.pylon.x_p;
  e.y_p = m.pylon.y_p;
  e.z_p = m.pylon.z_p;
  const double rotor_j = m.rotor.gimbal == Gimbal::locked ? m.rotor.diametral_inertia : 0.0;
  e.pitch_inertia = m.pylon.pitch_inertia + rotor_j;
  e.yaw_inertia = m.pylon.yaw_inertia + rotor_j;
  e.hub_mass = m.hub.mass + m.rotor.mass;
  e.mast_length = m.hub.mast_length;
  e.conversion_angle = theta;  // the pylon axes' angle (eq. 95's theta_pc with the incidence)

  const Vector3d ex = b.axes.row(0).transpose(), ey = b.axes.row(1).transpose(), ez = b.axes.row(2).transpose();
  const Vector3d e_yaw = yaw_axis(theta);
  const Vector3d hub_arm = pylon_axes(theta).col(2) * m.hub.mast_length;
  const Eigen::MatrixXd phys_m = b.frame.physical_mass();
  std::array<int, 9> counts{};
  static const std::array<std::string, 9> kKinds{"beam",  "chord",    "torsion", "axial",  "pitch",
                                                 "yaw",   "vertical", "lateral", "torsion"};
  // A mode's data from its shape q (independent DOFs) and u = T q (physical), normalised by `scale`.
  auto make_mode = [&](Eigen::VectorXd q, Eigen::VectorXd u, double scale, double omega_squared) {
    q *= scale;
    u *= scale;
    AirframeMode mode;
    mode.frequency = std::sqrt(std::max(0.0, omega_squared));
    mode.generalized_mass = u.dot(phys_m * u);
    mode.ca.phi_x = u(6 * b.pylon_node);
    mode.ca.phi_y = u(6 * b.pylon_node + 1);
    mode.ca.phi_z = u(6 * b.pylon_node + 2);
    const Vector3d th = u.segment<3>(6 * b.pylon_node + 3);
    mode.ca.phi_theta = th.y();
    mode.ca.phi_psi = th.dot(e_yaw);
    std::vector<double> nx, nz, nt;
    for (int n : b.wing_nodes) {
      nx.push_back(ey.dot(u.segment<3>(6 * n)));
      nz.push_back(-ez.dot(u.segment<3>(6 * n)));
      nt.push_back(ex.dot(u.segment<3>(6 * n + 3)));
    }
    for (double s : out.strip_span) {
      mode.strips.phi_x.push_back(interp_linear(b.node_span, nx, s));
      mode.strips.phi_z.push_back(interp_linear(b.node_span, nz, s));
      mode.strips.phi_theta.push_back(interp_linear(b.node_span, nt, s));
    }
    mode.generalized_mass_eq95 = generalized_mass_eq95(mode.ca, mode.strips, e);
    if (b.crew_node >= 0)
      for (int i = 0; i < 3; ++i) {
        mode.crew_station[i] = u(6 * b.crew_node + i);
        mode.cg_station[i] = u(6 * b.cg_node + i);
        mode.empennage[i] = u(6 * b.empennage_node + i);
      }
    if (b.empennage_node >= 0) mode.empennage_pitch = u(6 * b.empennage_node + 4);
    return std::pair<AirframeMode, Eigen::VectorXd>{std::move(mode), q};
  };

  // The largest translation (signed) of a wing or fuselage node, CA or the hub: each mode is normalised to make it 1.
  auto largest_translation = [&](const Eigen::VectorXd& u) {
    double big = 0.0, signed_big = 0.0;
    auto consider = [&](const Vector3d& v) {
      for (int i = 0; i < 3; ++i)
        if (std::abs(v(i)) > big) {
          big = std::abs(v(i));
          signed_big = v(i);
        }
    };
    for (int n : b.wing_nodes) consider(u.segment<3>(6 * n));
    for (int n : b.fuselage_nodes) consider(u.segment<3>(6 * n));
    const Vector3d u_ca = u.segment<3>(6 * b.pylon_node);
    const Vector3d th_ca = u.segment<3>(6 * b.pylon_node + 3);
    consider(u_ca);
    consider(u_ca + th_ca.cross(hub_arm));
    FF_ASSERT(big > 0.0, "mode with no translation");
    return signed_big;
  };

  // Mass and cg of the model from its mass matrix: rigid translations along X_F and Z_F and a rotation about
  // Y_F through the centreline node, as physical DOFs (a point r moves theta e_Y x r = theta (r_z, 0, -r_x)).
  const int nodes = b.frame.node_count();
  Eigen::VectorXd surge = Eigen::VectorXd::Zero(6 * nodes), plunge = surge, pitch = surge;
  for (int n = 0; n < nodes; ++n) {
    const Vector3d r = b.frame.nodes()[n].position;
    surge(6 * n) = 1.0;
    plunge(6 * n + 2) = 1.0;
    pitch(6 * n) = r.z();
    pitch(6 * n + 2) = -r.x();
    pitch(6 * n + 4) = 1.0;
  }
  out.model_mass = plunge.dot(phys_m * plunge);
  if (m.root == RootCondition::free_free_symmetric && out.model_mass > 0.0) {
    // <pitch about the node, translation> = mass x the translation of the cg per unit rotation
    out.cg_x = -plunge.dot(phys_m * pitch) / out.model_mass;
    out.cg_z = surge.dot(phys_m * pitch) / out.model_mass;
  }
  if (opt.rigid_plunge || opt.rigid_pitch) {
    // Pitch about the cg: the rotation less its surge and plunge parts (Gram-Schmidt in the mass metric), so
    // plunge and pitch are orthogonal to each other and to the surge left out.
    pitch -= (surge.dot(phys_m * pitch) / surge.dot(phys_m * surge)) * surge +
             (plunge.dot(phys_m * pitch) / out.model_mass) * plunge;
    // On the independent DOFs: T q = u (exact for a rigid motion, which every joint and link allows).
    const ThinSvd svd = thin_svd(sys.transformation);
    if (!svd.ok) throw SolverError(fmt::format("{}: the SVD of the DOF transformation did not converge", where));
    auto independent = [&](const Eigen::VectorXd& u, const char* what) {
      Eigen::VectorXd w = svd.u.transpose() * u;
      for (Eigen::Index i = 0; i < w.size(); ++i)
        w(i) = svd.singular_values(i) > 1e-12 * svd.singular_values(0) ? w(i) / svd.singular_values(i) : 0.0;
      Eigen::VectorXd q = svd.v * w;
      const double miss = (sys.transformation * q - u).norm();
      if (!(miss <= 1e-8 * u.norm()))
        throw SolverError(fmt::format("{}: the rigid-body {} is not a motion of the model (residual {:.3g})", where,
                                      what, miss / u.norm()));
      return q;
    };
    if (opt.rigid_plunge) {
      auto [mode, q] = make_mode(independent(plunge, "plunge"), plunge, 1.0, 0.0);
      mode.name = "rigid-body plunge";
      mode.rigid_body = true;
      out.modes.push_back(std::move(mode));
      ++out.rigid_body_modes_kept;
    }
    if (opt.rigid_pitch) {
      // normalised as every mode (a largest translation of 1, so q is a length): generalized mass I_yy theta^2
      auto [mode, q] = make_mode(independent(pitch, "pitch"), pitch, 1.0 / largest_translation(pitch), 0.0);
      mode.name = "rigid-body pitch";
      mode.rigid_body = true;
      out.modes.push_back(std::move(mode));
      ++out.rigid_body_modes_kept;
    }
    out.rigid_body_modes_removed = rigid - out.rigid_body_modes_kept;
  }
  for (Eigen::Index k = rigid; k < fm.omega_squared.size(); ++k) {
    const Eigen::VectorXd q0 = fm.shapes.col(k);
    const Eigen::VectorXd u0 = sys.transformation * q0;
    auto [mode, q] = make_mode(q0, u0, 1.0 / largest_translation(u0), fm.omega_squared(k));
    const Eigen::VectorXd u = sys.transformation * q;
    // strain-energy shares
    std::array<double, 9> en{};  // the six wing and pylon shares, then fuselage vertical, lateral, torsion
    const auto beam_energy = b.frame.beam_strain_energy(u);
    for (std::size_t i = 0; i < beam_energy.size(); ++i) {
      const auto& be = beam_energy[i];
      if (b.fuselage_first_beam >= 0 && static_cast<int>(i) >= b.fuselage_first_beam) {
        en[6] += be[2];
        en[7] += be[3];
        en[8] += be[1];  // the (effectively rigid) axial share is left out
        continue;
      }
      en[0] += be[2];
      en[1] += be[3];
      en[2] += be[1];
      en[3] += be[0];
    }
    if (b.pitch_release >= 0) {
      const double r = q(b.frame.release_dof_index(b.joint, b.pitch_release));
      en[4] = 0.5 * m.attachment.pitch_spring * r * r;
    }
    if (b.yaw_release >= 0) {
      const double r = q(b.frame.release_dof_index(b.joint, b.yaw_release));
      en[5] = 0.5 * m.attachment.yaw_spring * r * r;
    }
    double total = 0.0;
    for (double x : en) total += x;
    int dom = 0;
    for (int i = 0; i < 9; ++i) {
      const double share = total > 0 ? en[i] / total : 0.0;
      (i < 6 ? mode.strain_energy_share[i] : mode.fuselage_strain_energy_share[i - 6]) = share;
      if (en[i] > en[dom]) dom = i;
    }
    const int nth = ++counts[dom];
    // "wing 2nd chord" by the dominant strain energy; "pylon pitch" (a second one: "pylon 2nd pitch");
    // "fuselage vertical" / "fuselage lateral" (Table V), "fuselage 2nd vertical".
    if (dom < 4)
      mode.name = "wing " + ordinal(nth) + " " + kKinds[dom];
    else
      mode.name = (dom < 6 ? "pylon " : "fuselage ") + (nth == 1 ? std::string() : ordinal(nth) + " ") + kKinds[dom];
    out.modes.push_back(std::move(mode));
  }
  return out;
}

}  // namespace

std::vector<AirframeModes> airframe_modes(const AirframeModel& m, const AirframeOptions& opt, int jobs) {
  if (opt.conversion_angles.empty()) throw std::invalid_argument("airframe options: no conversion angle given");
  std::vector<AirframeModes> out(opt.conversion_angles.size());
  parallel_for(out.size(), jobs, [&](std::size_t i) { out[i] = airframe_modes_at(m, opt, opt.conversion_angles[i]); });
  return out;
}

WingTipSpringRates wing_tip_spring_rates(const AirframeModel& m, int element_count) {
  validate(m);
  AirframeModel cm = m;
  cm.root = RootCondition::cantilever;
  AirframeOptions opt;
  opt.element_count = element_count;
  Built b = build(cm, opt, 0.0, false);
  // Loads at the conversion axis point (Table I-V: "referenced to the proprotor shaft centreline").
  const int tip = b.wing_nodes.back();
  const Vector3d off(m.pylon.ca_x, m.pylon.ca_y, m.pylon.ca_z);
  int at = tip;
  if (off.norm() > 0.0) {
    at = b.frame.add_node(b.frame.nodes()[tip].position + off, "conversion axis");
    b.frame.add_rigid_link(tip, at);
  }
  const auto sys = b.frame.assemble();
  Eigen::LDLT<Eigen::MatrixXd> ldlt(sys.stiffness);
  const Eigen::MatrixXd& t = sys.transformation;
  const Vector3d ex = b.axes.row(0).transpose(), ey = b.axes.row(1).transpose(), ez = b.axes.row(2).transpose();
  auto response = [&](const Vector3d& force, const Vector3d& moment) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(6 * b.frame.node_count());
    f.segment<3>(6 * at) = force;
    f.segment<3>(6 * at + 3) = moment;
    return Eigen::VectorXd(t * ldlt.solve(t.transpose() * f));
  };
  WingTipSpringRates r;
  r.beamwise = 1.0 / ez.dot(response(ez, Vector3d::Zero()).segment<3>(6 * at));
  r.chordwise = 1.0 / ey.dot(response(ey, Vector3d::Zero()).segment<3>(6 * at));
  r.torsional = 1.0 / ex.dot(response(Vector3d::Zero(), ex).segment<3>(6 * at + 3));
  return r;
}

AirframeModes pylon_only_modes(const PylonOnlyInput& in) {
  auto req = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("pylon-only modes: " + what);
  };
  req(in.pitch_frequency >= 0 && in.yaw_frequency >= 0 && in.pitch_frequency + in.yaw_frequency > 0,
      "give a pitch or a yaw frequency > 0");
  req(in.pylon_mass > 0 && in.pylon_inertia >= 0 && in.hub_mass >= 0, "pylon mass must be > 0, inertias >= 0");
  req(in.cg_to_hub > 0 && in.mast_length > 0, "cg-to-hub distance and mast length must be > 0");
  AirframeModes out;
  out.conversion_angle = in.conversion_angle;
  auto& e = out.eq95;
  e.pylon_mass = in.pylon_mass;  // at the reference point: X_p = Y_p = Z_p = 0
  e.pitch_inertia = in.pylon_inertia;
  e.yaw_inertia = in.pylon_inertia;
  e.hub_mass = in.hub_mass;
  e.mast_length = in.cg_to_hub;
  e.conversion_angle = in.conversion_angle;
  const double deflection = in.cg_to_hub / in.mast_length;
  auto add = [&](double w, bool pitch) {
    if (w <= 0) return;
    AirframeMode md;
    md.frequency = w;
    (pitch ? md.ca.phi_theta : md.ca.phi_psi) = deflection;
    md.generalized_mass_eq95 = generalized_mass_eq95(md.ca, md.strips, e);
    md.generalized_mass = md.generalized_mass_eq95;
    md.name = pitch ? "pylon pitch" : "pylon yaw";
    md.strain_energy_share[pitch ? 4 : 5] = 1.0;
    out.modes.push_back(md);
  };
  add(in.pitch_frequency, true);
  add(in.yaw_frequency, false);
  std::sort(out.modes.begin(), out.modes.end(),
            [](const AirframeMode& a, const AirframeMode& b) { return a.frequency < b.frequency; });
  return out;
}

}  // namespace ff::airframe
