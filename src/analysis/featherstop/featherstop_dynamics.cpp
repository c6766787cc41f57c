#include "analysis/featherstop/featherstop_dynamics.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include "analysis/featherstop/featherstop_airloads.hpp"
#include "analysis/featherstop/featherstop_excitation.hpp"
#include "analysis/featherstop/featherstop_jet.hpp"
#include "core/units.hpp"
#include "rotor/blade_kinematics.hpp"  // kin::, the templated kinematics (eqs. 1-24)
#include "rotor/special_provisions_generic.hpp"

namespace ff::featherstop {

namespace {

// Local coordinates of a blade point (the Jet gradient index).
enum Local : int { kX0 = 0, kY0, kZ0, kThetaP, kPsiP, kPsiK, kBetaK, kCollective, kFirstMode };
// The local coordinates whose rows of the map u_k = L_k q are every blade's (the hub's motion, the azimuth).
constexpr int kCommonRows = kBetaK;

template <class S>
[[gnu::always_inline]] inline void cross3(const S* a, const S* b, S* r) {
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}

using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
namespace kin = rotor::kin;

// Integral from 0 to t of a piecewise-linear schedule held constant beyond its ends.
double schedule_integral(const rotor::CollectiveSchedule& s, double t) {
  const auto& ts = s.times();
  const auto& vs = s.values();
  if (ts.size() == 1) return vs.front() * t;
  auto f = [&](double x) { return s.value(x); };
  // Breakpoints between 0 and t, trapezoid exact on each linear piece (no list: called per right-hand side).
  const double lo = std::min(0.0, t), hi = std::max(0.0, t);
  double sum = 0.0, prev = lo;
  for (double b : ts)
    if (b > lo && b < hi) {
      sum += 0.5 * (b - prev) * (f(prev) + f(b));
      prev = b;
    }
  sum += 0.5 * (hi - prev) * (f(prev) + f(hi));
  return t >= 0 ? sum : -sum;
}

}  // namespace

// A blade's sums for its hub angles' rows (double evaluations: station_mass_rows, BladeAero, station_mass_hub).
struct StationMassSums {
  double Q[6];                         // sum m p p' + I chord chord': xx, yy, zz, xy, xz, yz
  double X[3 * kMaxLocalCoordinates];  // X_j at 3 j (the blade's own columns j = 0 .. nu - kPsiK - 1)
  double mp[3], pf[3];                 // sum m p; sum (p x f + chord x fr) and the strips' b x f
  double I_sp2;                        // sum I sin^2(pitch): the flap column's part of I J1'J1
};

namespace {
std::atomic<long> systems_built{0};
}  // namespace

long FeatherStopDynamics::built_count() { return systems_built.load(); }

FeatherStopDynamics::FeatherStopDynamics(const FeatherStopModel& model) : model_(model) {
  ++systems_built;
  validate(model_);
  const Rotor& rotor = model_.rotor;
  const int nw = static_cast<int>(model_.wing_pylon.modes.size());
  const int nb = rotor.blade_count;
  modes_ = static_cast<int>(rotor.blade_modes.modes.size());
  local_ = kFirstMode + modes_;
  if (local_ > kMaxLocalCoordinates)
    throw std::invalid_argument("featherstop: at most " + std::to_string(kMaxLocalCoordinates - kFirstMode) +
                                " blade modes are supported, found " + std::to_string(modes_));
  precone_ = rotor.precone;
  tan_delta3_ = std::tan(rotor.controls.delta3);

  // ---- coordinate layout
  CoordinateLayout& L = layout_;
  L.wing_modes = nw;
  for (int i = 0; i < nw; ++i) L.names.push_back("q" + std::to_string(i + 1));
  int next = nw;
  if (rotor.speed.mode == RotorSpeedMode::free) {
    L.psi = next++;
    L.names.push_back("psi");
  }
  if (rotor.flapping == FlappingModel::gimbal) {
    L.a_prime = next++;
    L.b_prime = next++;
    L.names.push_back("a_prime");
    L.names.push_back("b_prime");
  }
  L.blade_first = next;
  // Blade coordinate map zeta_kj = sum_l W_k(j, l) q_l.
  cos_k_.resize(static_cast<std::size_t>(nb));
  sin_k_.resize(static_cast<std::size_t>(nb));
  for (int k = 0; k < nb; ++k) {
    const double pk = 2.0 * kPi * k / nb;
    cos_k_[static_cast<std::size_t>(k)] = std::cos(pk);
    sin_k_[static_cast<std::size_t>(k)] = std::sin(pk);
  }
  struct Entry {
    int blade, mode, coord;
    double weight;
  };
  std::vector<Entry> entries;
  const auto& bm = rotor.blade_modes;
  if (bm.coupling == BladeModeCoupling::multiblade) {
    for (int j = 0; j < modes_; ++j) {
      const auto& mode = bm.modes[static_cast<std::size_t>(j)];
      if (mode.kind == BladeModeKind::collective) {
        const int c = next++;
        L.names.push_back(mode.name.empty() ? "zeta" + std::to_string(j + 1) : mode.name);
        for (int k = 0; k < nb; ++k) entries.push_back({k, j, c, 1.0});  // eq. 57
      } else {
        const int ca = next++, cb = next++;
        const std::string base = mode.name.empty() ? "zeta" + std::to_string(j + 1) : mode.name;
        L.names.push_back(base + "_a");
        L.names.push_back(base + "_b");
        for (int k = 0; k < nb; ++k) {  // eqs. 60-62 for N blades
          entries.push_back({k, j, ca, cos_k_[static_cast<std::size_t>(k)]});
          entries.push_back({k, j, cb, sin_k_[static_cast<std::size_t>(k)]});
        }
      }
    }
  } else {
    for (int k = 0; k < nb; ++k)
      for (int j = 0; j < modes_; ++j) {
        const auto& mode = bm.modes[static_cast<std::size_t>(j)];
        const int c = next++;
        // "<mode>_blade<k>": not "blade<k>_<mode>", which could clash with the blade<k>_flap channel.
        L.names.push_back((mode.name.empty() ? "zeta" + std::to_string(j + 1) : mode.name) + "_blade" +
                          std::to_string(k + 1));
        entries.push_back({k, j, c, 1.0});
      }
  }
  L.blade_coordinates = next - L.blade_first;
  L.n = next;
  int extra = 2 * L.n;
  if (rotor.inflow == InflowModel::momentum) L.inflow = extra++;
  L.work = extra++;
  L.state_size = extra;

  blade_map_.assign(static_cast<std::size_t>(nb), MatrixXd::Zero(modes_, L.n));
  for (const auto& e : entries) blade_map_[static_cast<std::size_t>(e.blade)](e.mode, e.coord) += e.weight;

  // ---- mass points: a station's mass at its cg, or (with pitch inertia) split into a pair at
  // cg +- h e9 with h = sqrt(I_c / m), which keeps mass, cg and I_c about the span (chordwise dumbbell,
  // so the propeller moment has the sign of a chordwise mass distribution).
  const auto& st = rotor.stations;
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (st[i].mass <= 0.0) continue;
    if (st[i].pitch_inertia > 0.0) {
      const double h = std::sqrt(st[i].pitch_inertia / st[i].mass);
      points_.push_back({i, 0.5 * st[i].mass, st[i].cg_offset + h});
      points_.push_back({i, 0.5 * st[i].mass, st[i].cg_offset - h});
    } else {
      points_.push_back({i, st[i].mass, st[i].cg_offset});
    }
  }

  // ---- per station: the points' mass, cg and chordwise inertia about the cg (the closed-form sums).
  station_mass_.assign(st.size(), StationMass{});
  for (const Point& p : points_) station_mass_[p.station].mass += p.mass;
  for (const Point& p : points_) station_mass_[p.station].cg += p.mass * p.chordwise / station_mass_[p.station].mass;
  for (const Point& p : points_) {
    StationMass& sm = station_mass_[p.station];
    sm.inertia += p.mass * (p.chordwise - sm.cg) * (p.chordwise - sm.cg);
  }
  {
    const auto sz = [](int k) { return static_cast<std::size_t>(k); };
    chord_inertia_ = {0.0, std::vector<double>(sz(modes_), 0.0), std::vector<double>(sz(modes_ * modes_), 0.0)};
    for (std::size_t i = 0; i < st.size(); ++i) {
      const StationMass& sm = station_mass_[i];
      if (!(sm.mass > 0.0)) continue;
      chord_inertia_.I += sm.inertia;
      for (int a = 0; a < modes_; ++a) {
        const double ta = bm.modes[sz(a)].torsion[i];
        chord_inertia_.T1[sz(a)] += sm.inertia * ta;
        for (int b = 0; b < modes_; ++b) chord_inertia_.T2[sz(a * modes_ + b)] += sm.inertia * ta * bm.modes[sz(b)].torsion[i];
      }
    }
  }

  // ---- foreshortening forms: delta_i = 1/2 zeta' S_i zeta, S_i(j,l) = sum over intervals from the first
  // station of d phi_j d phi_l / dr (the discrete 1/2 int w'^2 of rotor::foreshortening_from_deflections).
  s_eta_.assign(st.size(), MatrixXd::Zero(modes_, modes_));
  s_xi_.assign(st.size(), MatrixXd::Zero(modes_, modes_));
  for (std::size_t i = 1; i < st.size(); ++i) {
    const double dr = st[i].radius - st[i - 1].radius;
    VectorXd de(modes_), dx(modes_);
    for (int j = 0; j < modes_; ++j) {
      const auto& m = bm.modes[static_cast<std::size_t>(j)];
      de(j) = m.flap[i] - m.flap[i - 1];
      dx(j) = m.lag[i] - m.lag[i - 1];
    }
    s_eta_[i] = s_eta_[i - 1] + de * de.transpose() / dr;
    s_xi_[i] = s_xi_[i - 1] + dx * dx.transpose() / dr;
  }

  // ---- blade modal stiffness and damping (eqs. 47-48) with the centrifugal part taken out.
  stiffness_ = blade_stiffness(rotor.controls.collective.value(0.0));

  // ---- local maps u_k = L_k q (row-major, both gimbal states) for the per-blade loops.
  for (int lock = 0; lock < 2; ++lock)
    for (int k = 0; k < nb; ++k) {
      const MatrixXd Lk = local_map(k, lock == 1);
      std::vector<double> rows(static_cast<std::size_t>(local_ * L.n));
      for (int i = 0; i < local_; ++i)
        for (int j = 0; j < L.n; ++j) rows[static_cast<std::size_t>(i * L.n + j)] = Lk(i, j);
      local_map_rows_[lock].push_back(std::move(rows));
    }
}

BladeModeStiffness FeatherStopDynamics::blade_stiffness(double theta0) const {
  const auto& st = model_.rotor.stations;
  const auto& bm = model_.rotor.blade_modes;
  const int n = layout_.n;
  BladeModeStiffness b;
  b.effective_mass.assign(static_cast<std::size_t>(modes_), 0.0);
  b.k_cf_ref = MatrixXd::Zero(modes_, modes_);
  b.k_el = MatrixXd::Zero(modes_, modes_);
  b.c_el = MatrixXd::Zero(modes_, modes_);
  if (modes_ > 0) {
    // eq. 53 from the stations at rest (psi, Omega do not enter): mass, cg and pitch inertia about the axis
    for (std::size_t i = 0; i < st.size(); ++i) {
      const auto& s = st[i];
      const double inertia_axis = s.pitch_inertia + s.mass * s.cg_offset * s.cg_offset;
      for (int j = 0; j < modes_; ++j) {
        const auto& m = bm.modes[static_cast<std::size_t>(j)];
        b.effective_mass[static_cast<std::size_t>(j)] += rotor::effective_mass_term(
            s.mass, s.cg_offset, inertia_axis, theta0 + s.twist, m.flap[i], m.lag[i], m.torsion[i]);
      }
    }
    b.k_cf_ref = centrifugal_stiffness(bm.reference_rotor_speed, theta0);
    for (int j = 0; j < modes_; ++j) {
      const auto& m = bm.modes[static_cast<std::size_t>(j)];
      const double me = b.effective_mass[static_cast<std::size_t>(j)];
      b.k_el(j, j) = me * m.frequency * m.frequency;
      b.c_el(j, j) = 2.0 * m.damping_ratio * m.frequency * me;  // eq. 48
    }
    b.k_el -= b.k_cf_ref;
  }
  b.k_blades = MatrixXd::Zero(n, n);
  b.c_blades = MatrixXd::Zero(n, n);
  for (const auto& W : blade_map_) {
    b.k_blades += W.transpose() * b.k_el * W;
    b.c_blades += W.transpose() * b.c_el * W;
  }
  return b;
}

FeatherStopDynamics::RotorMotion FeatherStopDynamics::rotor_motion(double t, const VectorXd& x) const {
  RotorMotion m;
  const auto& sched = model_.rotor.speed.schedule;
  if (layout_.psi >= 0) {
    m.psi = x(layout_.psi);
    m.omega = x(layout_.n + layout_.psi);
  } else {
    m.psi = schedule_integral(sched, t);
    m.omega = sched.value(t);
    m.omega_dot = sched.rate(t);
  }
  return m;
}

VectorXd FeatherStopDynamics::undeflected_state() const {
  VectorXd x = VectorXd::Zero(layout_.state_size);
  if (layout_.psi >= 0) x(layout_.n + layout_.psi) = model_.rotor.speed.schedule.values().front();
  return x;
}

// Generalized inertial force of one blade's modal coordinates on a fixed hub at constant rotor speed,
// linearised at zeta = 0 by central differences (setup only): K_cf = -dF/dzeta, symmetrised.
MatrixXd FeatherStopDynamics::centrifugal_stiffness(double omega, double collective) const {
  const auto& st = model_.rotor.stations;
  const auto& bm = model_.rotor.blade_modes;
  const rotor::HubGeometry hub{model_.rotor.mast_length, precone_};
  auto force = [&](const VectorXd& zeta) {
    VectorXd f = VectorXd::Zero(modes_);
    for (const Point& p : points_) {
      const auto& s = st[p.station];
      kin::Coordinates<Jet> c;
      const int nz = modes_;
      Jet psi(0.0, nz);
      psi.d1 = omega;
      c.X0 = Jet(0.0, nz);
      c.Y0 = c.X0;
      c.Z0 = c.X0;
      c.theta_p = c.X0;
      c.psi_p = c.X0;
      c.psi = psi;
      c.beta = Jet(precone_, nz);
      std::vector<Jet> z(static_cast<std::size_t>(nz));
      for (int j = 0; j < nz; ++j) {
        z[static_cast<std::size_t>(j)] = Jet(zeta(j), nz);
        z[static_cast<std::size_t>(j)].g[static_cast<std::size_t>(j)] = 1.0;
      }
      c.theta = Jet(collective + s.twist, nz);  // the modes' pitch: collective and twist
      Jet tf(0.0, nz), eta(0.0, nz), xi(0.0, nz), dl(0.0, nz), ep(0.0, nz);
      for (int j = 0; j < nz; ++j) {
        const auto& m = bm.modes[static_cast<std::size_t>(j)];
        const Jet& zj = z[static_cast<std::size_t>(j)];
        tf += m.torsion[p.station] * zj;
        eta += m.flap[p.station] * zj;
        xi += m.lag[p.station] * zj;
        Jet we(0.0, nz), wx(0.0, nz);
        for (int l = 0; l < nz; ++l) {
          we += s_eta_[p.station](j, l) * z[static_cast<std::size_t>(l)];
          wx += s_xi_[p.station](j, l) * z[static_cast<std::size_t>(l)];
        }
        dl += 0.5 * (zj * we);
        ep += 0.5 * (zj * wx);
      }
      c.theta_f = tf;
      c.eta = eta;
      c.xi = xi;
      c.delta = dl;
      c.epsilon = ep;
      const auto R = kin::position_fixed(c, {s.radius, p.chordwise}, hub);
      for (int j = 0; j < nz; ++j) {
        double jd = 0.0;
        for (int a = 0; a < 3; ++a) jd += R[static_cast<std::size_t>(a)].g[static_cast<std::size_t>(j)] *
                                          R[static_cast<std::size_t>(a)].d2;
        f(j) -= p.mass * jd;
      }
    }
    return f;
  };
  MatrixXd K = MatrixXd::Zero(modes_, modes_);
  for (int j = 0; j < modes_; ++j) {
    const auto& m = bm.modes[static_cast<std::size_t>(j)];
    double scale = 0.0;
    for (std::size_t i = 0; i < st.size(); ++i)
      scale = std::max({scale, std::abs(m.flap[i]), std::abs(m.lag[i]), std::abs(m.torsion[i]) * std::max(st[i].chord, 1e-3)});
    const double h = 1e-4 / std::max(scale, 1e-12);  // deflection 1e-4 m: F is smooth, error O(h^2)
    VectorXd zp = VectorXd::Zero(modes_), zm = VectorXd::Zero(modes_);
    zp(j) = h;
    zm(j) = -h;
    K.col(j) = -(force(zp) - force(zm)) / (2.0 * h);
  }
  return 0.5 * (K + K.transpose());
}

MatrixXd FeatherStopDynamics::local_map(int k, bool gimbal_locked) const {
  const CoordinateLayout& L = layout_;
  const auto& wp = model_.wing_pylon;
  MatrixXd Lk = MatrixXd::Zero(local_, L.n);
  for (int i = 0; i < L.wing_modes; ++i) {
    const auto& d = wp.modes[static_cast<std::size_t>(i)].ca;
    Lk(kX0, i) = d.phi_x;
    Lk(kY0, i) = d.phi_y;
    Lk(kZ0, i) = d.phi_z;
    Lk(kThetaP, i) = d.phi_theta;
    Lk(kPsiP, i) = d.phi_psi;
  }
  if (L.psi >= 0) Lk(kPsiK, L.psi) = 1.0;
  if (L.a_prime >= 0 && !gimbal_locked) {
    Lk(kBetaK, L.a_prime) = cos_k_[static_cast<std::size_t>(k)];
    Lk(kBetaK, L.b_prime) = sin_k_[static_cast<std::size_t>(k)];
  }
  if (modes_ > 0) Lk.bottomRows(modes_) = blade_map_[static_cast<std::size_t>(k)];
  return Lk;
}

// ------------------------------------------------------------------------------- blade kinematics

// The kinematics one blade's subsystems share: the rotating frame A(theta_p, psi_p, psi_k) once per blade,
// the flapped and pitched frame and modal offset once per station, and from these any point's partial
// velocities, velocity and bias acceleration (eqs. 1-24 by the product rule on R = X0 + A b).
template <class S>
struct FeatherStopDynamics::BladeKinematics {
  struct PointRot {
    S b[3], v[3], acc[3];  // offset in the rotating frame, velocity and bias acceleration (rotating)
  };
  int blade = 0, nu = 0, nbd = 0;
  // ---- the blade: u, u_dot (Evaluation::uv, ud), A (row-major) with A' A_dot, A' A_ddot, W_c = A' dA/du_c
  std::array<S, 9> Av, M1, M2;
  std::array<std::array<S, 9>, 3> W;
  S w_hub[3][3], w_rot[3];  // the axial vectors of W_c (the hub angles' partial angular velocities) and of M1
  S X0v[3], X0d_rot[3], gz[3];  // X0, A' X0_dot, A' e_Z (gravity along +Z_F)
  kin::Vec3<S> e5, e6, e3, hub_centre;
  S bv{0.0}, bd{0.0}, bdd{0.0}, cb{0.0}, sb{0.0};  // flap beta_k: value, rate, acceleration, cos, sin
  // eq. 70 without theta_f: its value, rate, acceleration and gradient on the blade's own coordinates.
  S pc_v{0.0}, pc_d1{0.0}, pc_d2{0.0};
  std::array<S, kMaxLocalCoordinates> pc_g;
  double ca = 1, sa = 0;  // precone
  // span = F e_x, chord = F e_y of F = flap(beta) pitch(theta_bar) (rotations (4), (5) of Figure 6):
  // span = (cb, 0, sb), chord = (-sb st, ct, cb st).
  S span[3], span_d1[3], span_d2[3], span_db[3];
  // ---- the station: offset b0 = -xi e6 - (delta + epsilon) e7' + eta e8' + z_H e3 (eq. 3, rotating
  // components; gradient gb0 on the zeta entries), total pitch theta + theta_f (eq. 70) and its gradient gp.
  std::size_t station = 0;
  double radius = 0;
  std::size_t points_begin = 0, points_end = 0;  // the station's mass points (FeatherStopDynamics::points())
  std::array<std::array<S, kMaxLocalCoordinates>, 3> gb0;
  std::array<S, kMaxLocalCoordinates> gp;
  S b0[3], b0d1[3], b0d2[3];
  S pv{0.0}, pd1{0.0}, pd2{0.0}, sin_pitch{0.0};
  S chord[3], chord_d1[3], chord_d2[3], chord_db[3], chord_dp[3];
  // ---- the station's strip point (quarter chord), when it has a strip: its kinematics and J.
  bool has_strip = false;
  PointRot strip;
  std::array<S, 3 * kMaxLocalCoordinates> J_strip;

  void mul3(const std::array<S, 9>& Mx, const S* v, S* r) const {
    for (std::size_t i = 0; i < 3; ++i) r[i] = Mx[3 * i] * v[0] + Mx[3 * i + 1] * v[1] + Mx[3 * i + 2] * v[2];
  }
  // w x v: a skew-symmetric A' dA (W_c, A' A_dot: A' A = I) applied by its axial vector (6 products, not 9).
  static void cross(const S* w, const S* v, S* r) { cross3(w, v, r); }
  static void axial(const std::array<S, 9>& Wx, S* w) { w[0] = Wx[7], w[1] = Wx[2], w[2] = Wx[3]; }
  void mul3_t(const S* v, S* r) const {  // A' v
    for (std::size_t i = 0; i < 3; ++i) r[i] = Av[i] * v[0] + Av[3 + i] * v[1] + Av[6 + i] * v[2];
  }
  void mul3_a(const S* v, S* r) const {  // A v
    for (std::size_t i = 0; i < 3; ++i) r[i] = Av[3 * i] * v[0] + Av[3 * i + 1] * v[1] + Av[3 * i + 2] * v[2];
  }

  // The blade k: the frame and the blade's own coordinates as jets (NB: their jets' size).
  template <int NB>
  void begin_blade(const FeatherStopDynamics& d, int k, Evaluation<S>& e) {
    using std::cos;
    using std::sin;
    using ff::cos;
    using ff::sin;
    const auto z = [](int i) { return static_cast<std::size_t>(i); };
    using AJ = JetT<S, 3>;   // on the hub angles theta_p, psi_p, psi_k
    using BJ = JetT<S, NB>;  // on the blade's own coordinates psi_k, beta_k, theta_c, zeta_k
    const CoordinateLayout& L = d.layout_;
    const Rotor& rotor = d.model_.rotor;
    const int nb = rotor.blade_count;
    const auto kk = static_cast<std::size_t>(k);
    const S* q = e.q();
    const S* qd = e.qd();
    blade = k;
    nu = d.local_;
    nbd = nu - kPsiK;
    // Local coordinates and rates: u = L_k q (+ the hub's conversion angle, the blade's azimuth, precone
    // and collective), u_dot = L_k q_dot.
    // Over the nonzeros of L_k (row by row, coordinates ascending: the sums of the dense loop).
    for (int c = 0; c < nu; ++c) e.uv[z(c)] = e.ud[z(c)] = S(0.0);
    for (const auto& [l, j, w] : e.map_nonzeros[e.gimbal_locked ? 1 : 0][kk]) {
      e.uv[z(l)] += w * q[j];
      e.ud[z(l)] += w * qd[j];
    }
    e.uv[kThetaP] += e.conversion_angle;
    // The gimbal's flap enters even when locked (held at its value).
    S beta(d.precone_);
    if (L.a_prime >= 0) beta = d.precone_ + d.cos_k_[kk] * q[L.a_prime] + d.sin_k_[kk] * q[L.b_prime];
    e.uv[kBetaK] = beta;
    e.uv[kPsiK] = e.psi + 2.0 * kPi * k / nb;
    e.uv[kCollective] = S(e.collective);
    // Prescribed inputs along the trajectory.
    if (L.psi < 0) e.ud[kPsiK] = e.omega;
    e.ud[kCollective] = S(e.collective_rate);
    const S psi_dd = L.psi < 0 ? e.omega_dot : S(0.0);

    // A point is R = X0 + A(theta_p, psi_p, psi) b, with b its offset in the rotating frame, a function
    // of the blade's own coordinates (psi through the cyclic, beta, collective, blade modes). Both factors
    // are jets on their own few coordinates: A on (theta_p, psi_p, psi) = local 3..5, b on local 5..nu-1.
    // In rotating components (A' A = I) the partial velocities are A' e_c (translations), W_c b (the hub
    // angles, W_c = A' dA/du_c) plus db/du_c, the velocity A' X0_dot + (A' A_dot) b + b_dot and the bias
    // acceleration (A' A_ddot) b + 2 (A' A_dot) b_dot + b_ddot (X0_ddot = 0: the modes are free).
    std::array<AJ, 3> ang;
    for (int a = 0; a < 3; ++a) {
      ang[z(a)] = AJ(e.uv[z(kThetaP + a)], 3);
      ang[z(a)].g[z(a)] = S(1.0);
      ang[z(a)].d1 = e.ud[z(kThetaP + a)];
    }
    ang[2].d2 = psi_dd;
    const kin::Mat3<AJ> Aj = kin::rotating_frame(ang[0], ang[1], ang[2]);
    for (std::size_t i = 0; i < 9; ++i) Av[i] = Aj[i].v;
    auto at_times = [&](auto entry) {  // A' X for X(i) = entry(Aj[i]), row-major
      std::array<S, 9> r;
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j)
          r[3 * i + j] = Av[i] * entry(Aj[j]) + Av[3 + i] * entry(Aj[3 + j]) + Av[6 + i] * entry(Aj[6 + j]);
      return r;
    };
    M1 = at_times([](const AJ& x) { return x.d1; });
    M2 = at_times([](const AJ& x) { return x.d2; });
    for (int c = 0; c < 3; ++c) W[z(c)] = at_times([c](const AJ& x) { return x.grad(c); });
    for (int c = 0; c < 3; ++c) axial(W[z(c)], w_hub[c]);
    axial(M1, w_rot);
    for (int a = 0; a < 3; ++a) X0v[a] = e.uv[z(kX0 + a)];
    const S X0d[3] = {e.ud[kX0], e.ud[kY0], e.ud[kZ0]};
    mul3_t(X0d, X0d_rot);
    gz[0] = Av[6], gz[1] = Av[7], gz[2] = Av[8];

    // The blade's own coordinates as jets (entry c - kPsiK).
    auto body = [&](int c) {
      BJ r(e.uv[z(c)], nbd);
      r.g[z(c - kPsiK)] = S(1.0);
      r.d1 = e.ud[z(c)];
      return r;
    };
    BJ psi_b = body(kPsiK), beta_b = body(kBetaK), coll_b = body(kCollective);
    psi_b.d2 = psi_dd;
    const auto& ctl = rotor.controls;
    // eq. 70 without theta_f: collective - A1 cos psi_k - B1 sin psi_k + twist - (beta_k - a0) tan delta3.
    // With the swept cyclic excitation A_1(t), B_1(t) are jets (eqs. 143-150): the product rule puts their
    // rates in the pitch rate and their accelerations in the bias (prescribed motion, like the collective).
    BJ a1(S(e.cyclic_active ? e.cyclic.a1 : ctl.lateral_cyclic)), b1(S(e.cyclic_active ? e.cyclic.b1 : ctl.longitudinal_cyclic));
    if (e.cyclic_active) {
      a1.d1 = S(e.cyclic.a1_rate);
      a1.d2 = S(e.cyclic.a1_acceleration);
      b1.d1 = S(e.cyclic.b1_rate);
      b1.d2 = S(e.cyclic.b1_acceleration);
      e.cyclic_pitch_rate[kk] = -e.cyclic.a1_rate * cos(psi_b.v) - e.cyclic.b1_rate * sin(psi_b.v);
    }
    const BJ pitch_ctrl = coll_b - a1 * cos(psi_b) - b1 * sin(psi_b) - d.tan_delta3_ * (beta_b - d.precone_);
    pc_v = pitch_ctrl.v, pc_d1 = pitch_ctrl.d1, pc_d2 = pitch_ctrl.d2;
    for (int c = 0; c < nbd; ++c) pc_g[z(c)] = pitch_ctrl.grad(c);

    // The flap beta_k (its jet: the unit gradient on entry kBetaK) by value, rate and acceleration.
    bv = beta_b.v, bd = beta_b.d1, bdd = beta_b.d2;
    cb = cos(bv), sb = sin(bv);
    // Modal deflections are linear (eta, xi, theta_f) and quadratic (delta, epsilon) in the blade's own
    // zeta, which are never prescribed: their gradients sit on the zeta entries only (d1 from zeta_dot,
    // d2 = zeta_dot' S zeta_dot for the quadratic forms, zero for the linear ones).
    for (int j = 0; j < d.modes_; ++j) {
      e.zv[z(j)] = e.uv[z(kFirstMode + j)];
      e.zd[z(j)] = e.ud[z(kFirstMode + j)];
    }
    ca = std::cos(d.precone_), sa = std::sin(d.precone_);
    // span and chord depend on beta and the pitch alone, so their gradients are d/dbeta on entry kBetaK
    // plus d/dpitch times the pitch's gradient.
    span[0] = cb, span[1] = S(0.0), span[2] = sb;
    span_db[0] = -sb, span_db[1] = S(0.0), span_db[2] = cb;
    const S bd_sq = bd * bd;
    span_d1[0] = -sb * bd, span_d1[1] = S(0.0), span_d1[2] = cb * bd;
    span_d2[0] = -cb * bd_sq - sb * bdd, span_d2[1] = S(0.0), span_d2[2] = -sb * bd_sq + cb * bdd;
    e5 = {Av[0], Av[3], Av[6]}, e6 = {Av[1], Av[4], Av[7]}, e3 = {Av[2], Av[5], Av[8]};
    const double zh = rotor.mast_length;
    hub_centre = {X0v[0] + e3[0] * zh, X0v[1] + e3[1] * zh, X0v[2] + e3[2] * zh};
  }

  // Station i: its rotation F = flap(beta) pitch(theta + theta_f) and offset in the rotating frame.
  void begin_station(const FeatherStopDynamics& d, std::size_t i, const Evaluation<S>& e) {
    using std::cos;
    using std::sin;
    using ff::cos;
    using ff::sin;
    const auto z = [](int c) { return static_cast<std::size_t>(c); };
    constexpr int kFirstModeBody = kFirstMode - kPsiK;
    const auto& st = d.model_.rotor.stations;
    const auto& bm = d.model_.rotor.blade_modes;
    station = i;
    radius = st[i].radius;
    S tf(0.0), tf1(0.0), eta(0.0), eta1(0.0), xi(0.0), xi1(0.0);
    S ax(0.0), ax1(0.0), ax2(0.0);  // axial = -(delta + epsilon)
    const MatrixXd &Se = d.s_eta_[i], &Sx = d.s_xi_[i];
    for (int j = 0; j < d.modes_; ++j) {
      const BladeMode& m = bm.modes[z(j)];
      const S zj = e.zv[z(j)], zdj = e.zd[z(j)];
      tf += m.torsion[i] * zj, tf1 += m.torsion[i] * zdj;
      eta += m.flap[i] * zj, eta1 += m.flap[i] * zdj;
      xi += m.lag[i] * zj, xi1 += m.lag[i] * zdj;
      S sz(0.0), szd(0.0);  // (S_eta + S_xi) zeta, (S_eta + S_xi) zeta_dot: row j
      for (int l = 0; l < d.modes_; ++l) {
        const double sjl = Se(j, l) + Sx(j, l);
        sz += sjl * e.zv[z(l)];
        szd += sjl * e.zd[z(l)];
      }
      ax -= 0.5 * (zj * sz), ax1 -= zdj * sz, ax2 -= zdj * szd;
      const int cc = kFirstModeBody + j;
      gb0[0][z(cc)] = -(sz * ca) - m.flap[i] * sa;
      gb0[1][z(cc)] = S(-m.lag[i]);
      gb0[2][z(cc)] = -(sz * sa) + m.flap[i] * ca;
      gp[z(cc)] = pc_g[z(cc)] + m.torsion[i];
    }
    for (int cc = 0; cc < kFirstModeBody && cc < nbd; ++cc) gp[z(cc)] = pc_g[z(cc)];
    b0[0] = ax * ca - eta * sa, b0[1] = -xi, b0[2] = ax * sa + eta * ca + d.model_.rotor.mast_length;
    b0d1[0] = ax1 * ca - eta1 * sa, b0d1[1] = -xi1, b0d1[2] = ax1 * sa + eta1 * ca;
    b0d2[0] = ax2 * ca, b0d2[1] = S(0.0), b0d2[2] = ax2 * sa;
    pv = pc_v + st[i].twist + tf, pd1 = pc_d1 + tf1, pd2 = pc_d2;
    const S sp = sin(pv), cp = cos(pv);
    sin_pitch = sp;
    chord[0] = -(sb * sp), chord[1] = cp, chord[2] = cb * sp;
    chord_db[0] = -(cb * sp), chord_db[1] = S(0.0), chord_db[2] = -(sb * sp);
    chord_dp[0] = -(sb * cp), chord_dp[1] = -sp, chord_dp[2] = cb * cp;
    // d2 = C_bb bd^2 + 2 C_bp bd pd1 + C_pp pd1^2 + C_b bdd + C_p pd2
    const S bd_sq = bd * bd, bp = 2.0 * (bd * pd1), p_sq = pd1 * pd1;
    for (std::size_t a = 0; a < 3; ++a) chord_d1[a] = chord_db[a] * bd + chord_dp[a] * pd1;
    chord_d2[0] = sb * sp * bd_sq - cb * cp * bp + sb * sp * p_sq + chord_db[0] * bdd + chord_dp[0] * pd2;
    chord_d2[1] = -(cp * p_sq) + chord_dp[1] * pd2;
    chord_d2[2] = -(cb * sp) * bd_sq - sb * cp * bp - cb * sp * p_sq + chord_db[2] * bdd + chord_dp[2] * pd2;
    station_affine();
  }

  // Every per-point quantity of the station is affine in the chordwise offset y (b = b0 + span r +
  // chord y, with span and chord, hence their rates, the same for the whole station): the station's
  // partial velocities J(y) = J0 + y J1 (rows a, columns kThetaP..nu-1, rotating components; for doubles
  // columns kPsiK..nu-1 without the hub angles' part, hub_columns), offset b(y) = bb + y chord, velocity
  // v0 + y v1 and bias acceleration acc0 + y acc1, formed once here.
  std::array<S, 3 * kMaxLocalCoordinates> J0, J1;
  S bb[3], v0[3], v1[3], acc0[3], acc1[3];
  S j1_psi[3];  // J1's psi_k column without the hub angles' part (station_mass_rows: the psi_k column of J0 is 0)
  void station_affine() {
    const auto z = [](int c) { return static_cast<std::size_t>(c); };
    constexpr int kFirstModeBody = kFirstMode - kPsiK, kBetaBody = kBetaK - kPsiK;
    S bd1[3], bd2[3];
    for (std::size_t a = 0; a < 3; ++a) {
      S* J0a = J0.data() + a * static_cast<std::size_t>(nu) + kPsiK;
      S* J1a = J1.data() + a * static_cast<std::size_t>(nu) + kPsiK;
      for (int cc = 0; cc < kFirstModeBody; ++cc) J0a[cc] = S(0.0), J1a[cc] = chord_dp[a] * gp[z(cc)];
      for (int cc = kFirstModeBody; cc < nbd; ++cc) J0a[cc] = gb0[a][z(cc)], J1a[cc] = chord_dp[a] * gp[z(cc)];
      J0a[kBetaBody] += span_db[a] * radius;
      J1a[kBetaBody] += chord_db[a];
      j1_psi[a] = J1a[0];
      bb[a] = b0[a] + span[a] * radius;
      bd1[a] = b0d1[a] + span_d1[a] * radius;
      bd2[a] = b0d2[a] + span_d2[a] * radius;
    }
    // Doubles keep the blade's own columns only: their inertia rows and strip projection take the hub angles'
    // part w_c x b through the blade's sums (station_mass_rows, BladeAero), the outputs add it (hub_columns).
    if constexpr (!std::is_same_v<S, double>) hub_columns(J0.data(), J1.data());
    S t1[3], t2[3];
    cross(w_rot, bb, t1);
    for (std::size_t a = 0; a < 3; ++a) v0[a] = X0d_rot[a] + t1[a] + bd1[a];
    cross(w_rot, chord, t1);
    for (std::size_t a = 0; a < 3; ++a) v1[a] = t1[a] + chord_d1[a];
    mul3(M2, bb, t1);
    cross(w_rot, bd1, t2);
    for (std::size_t a = 0; a < 3; ++a) acc0[a] = t1[a] + 2.0 * t2[a] + bd2[a];
    mul3(M2, chord, t1);
    cross(w_rot, chord_d1, t2);
    for (std::size_t a = 0; a < 3; ++a) acc1[a] = t1[a] + 2.0 * t2[a] + chord_d2[a];
  }

  // The hub angles' part of J0 and J1 (columns kThetaP..kPsiK), added to their own columns' (psi_k's):
  // W_c b = w_c x b.
  void hub_columns(S* J0o, S* J1o) const {
    S w0[3], w1[3];
    for (int cc = 0; cc < 3; ++cc) {
      cross(w_hub[cc], bb, w0);
      cross(w_hub[cc], chord, w1);
      for (std::size_t a = 0; a < 3; ++a) {
        const std::size_t at = a * static_cast<std::size_t>(nu) + static_cast<std::size_t>(kThetaP + cc);
        J0o[at] = cc == 2 ? J0o[at] + w0[a] : w0[a];
        J1o[at] = cc == 2 ? J1o[at] + w1[a] : w1[a];
      }
    }
  }

  // The station's point at chordwise y: J (rows a, columns kThetaP..nu-1; for doubles kPsiK..nu-1 without
  // the hub angles' part, as J0 and J1), b, velocity, bias acceleration.
  PointRot point(double y, S* J) const {
    constexpr int first = std::is_same_v<S, double> ? kPsiK : kThetaP;
    for (std::size_t a = 0; a < 3; ++a)
      for (int cc = first; cc < nu; ++cc) {
        const std::size_t at = a * static_cast<std::size_t>(nu) + static_cast<std::size_t>(cc);
        J[at] = J0[at] + y * J1[at];
      }
    return point_state(y);
  }
  // The same without J.
  PointRot point_state(double y) const {
    PointRot p;
    for (std::size_t a = 0; a < 3; ++a) {
      p.b[a] = bb[a] + y * chord[a];
      p.v[a] = v0[a] + y * v1[a];
      p.acc[a] = acc0[a] + y * acc1[a];
    }
    return p;
  }
};

// ------------------------------------------------------------------------------- evaluation buffers

// Everything one evaluation accumulates, in scalar type S. Sized once (DynamicsWorkspace); every call
// overwrites it, so the right-hand side allocates nothing.
template <class S>
struct Evaluation {
  int n = 0, nu = 0, nb = 0, modes = 0, state = 0;
  std::vector<S> x;        // the state
  std::vector<S> M, Q;     // n x n row-major, n (Q - bias)
  std::vector<S> M_u, f_u; // per blade: nu x nu row-major, nu
  std::vector<S> ud, uv, zv, zd, Sz;  // scratch
  // M += sum_k L_k' M_u L_k with L_k's first kCommonRows rows (the hub's translations and angles, the
  // azimuth) the same for every blade: those rows' part once for the rotor (blade_terms).
  std::vector<S> T;        // (nu - kCommonRows) x n column-major: rows kCommonRows.. of M_u L_k
  std::vector<S> S_hub;    // kCommonRows x n column-major: sum_k rows 0..kCommonRows-1 of M_u L_k
  std::vector<S> H_hub, f_hub;  // sum_k M_u's kCommonRows x kCommonRows block (row-major) and f_u's first rows
  std::array<S, 3 * kMaxLocalCoordinates> J;  // a point's partial velocities, row a: dR_a/du (rotating)
  std::array<S, 3 * kMaxLocalCoordinates> sJ;  // per blade: sum m J over its points, column-major
  std::array<S, 3> f_sum;  // per blade: sum of the points' forces (rotating components)
  StationMassSums mass_sums;  // per blade (double evaluations): the stations' sums for the hub angles' rows
  double m_sum = 0;        // per blade: sum of the point masses
  Vec3S<S> strip_interference;        // the wing's perturbation at the station's strip point
  aero::WingFieldTrig interference_trig;  // the wing placement's trigonometry, formed once (size())
  std::vector<const aero::AirfoilTable*> station_airfoil;  // per blade station (null without airfoils)
  std::vector<aero::generic::AxisHints> strip_hints;       // per blade and station: the last table intervals
  bool strip_interference_on = false;
  FeatherStopDynamics::BladeKinematics<S> blade;  // the blade and station at hand
  S kinetic{0.0}, potential{0.0}, p_nc{0.0}, aero_power{0.0}, thrust{0.0}, torque{0.0};
  S spring_torque_psi{0.0}, drive{0.0};
  S psi{0.0}, omega{0.0}, omega_dot{0.0};
  double collective = 0, collective_rate = 0, collective_offset = 0;
  const BladeModeStiffness* stiffness = nullptr;  // the workspace's (its collective), else the system's
  // The workspace's operating point (DynamicsWorkspace::set_*): NaN / true: the model's.
  double fixed_collective = std::nan(""), rotor_speed = std::nan(""), airspeed = 0;
  bool interference = true, blade_aero = true, oscillation = true;
  // The workspace's gust (set_gust; else the model's) and the angles set_tilt raises (else the model's).
  const Gust* gust_input = nullptr;
  const std::vector<double>* steady_force = nullptr;  // set_steady_force's (null: the model's)
  double conversion_angle = 0, wing_angle_of_attack = 0;
  double gravity = 0;       // along Z_F: the model's, raised by set_frame_acceleration's
  bool rigid_held = false;  // set_rigid_body_held: the rigid-body coordinates' rates and accelerations zero
  aero::WingPlacement placement;  // the interference's wing, with interference_trig
  bool gimbal_locked = false, want_outputs = false;
  bool cyclic_active = false;
  CyclicPitch cyclic;
  std::vector<S> cyclic_pitch_rate;
  Eigen::Vector3d gust = Eigen::Vector3d::Zero();
  double time = 0;
  S inflow{0.0};
  std::vector<S> qdd, udd;
  std::vector<S> x_seed;  // the seeded state of a Jacobian pass
  struct MapEntry {
    int local, coord;
    double weight;
  };
  std::vector<std::vector<MapEntry>> map_nonzeros[2];  // of L_k per blade, [unlocked, locked gimbal]
  std::vector<MapEntry> common_nonzeros[2];               // of its rows < kCommonRows (every blade's)
  std::vector<std::vector<MapEntry>> blade_nonzeros[2];   // of its rows >= kCommonRows, per blade
  double prescribed_power = 0, holding_torque = 0;  // of the last double evaluation (for the outputs)
  // Outputs (double evaluations with outputs wanted). A point's acceleration is affine in its chordwise
  // offset y, as its partial velocities: a = u_ddot(X0) + A (J0 u_ddot + acc0 + y (J1 u_ddot + acc1)) with
  // the station's J0, J1 (rotating components, columns kThetaP..nu-1) kept once per station, not per point.
  struct StationState {
    std::array<double, 3 * kMaxLocalCoordinates> J0, J1;
    double acc0[3], acc1[3];
  };
  struct PointState {
    int blade = 0;
    std::size_t station = 0;  // its StationState (blade-major, as the points)
    double mass = 0, y = 0;
    Vector3d R, force;
  };
  std::vector<StationState> stations_out;  // per blade and station
  std::vector<PointState> points;
  mutable std::vector<Vector3d> point_acc;  // per point: the acceleration fill_outputs forms (station_loads reuses it)
  std::vector<std::pair<Vector3d, Vector3d>> aero_loads;  // (R, F) per strip
  std::vector<int> aero_blade;
  std::vector<std::size_t> aero_station;
  std::vector<kin::Mat3<double>> frames;

  const S* q() const { return x.data(); }
  S* qd() { return x.data() + n; }
  const S* qd() const { return x.data() + n; }
  S& Mat(int i, int j) { return M[static_cast<std::size_t>(i * n + j)]; }

  void size(const FeatherStopDynamics& d) {
    const auto& L = d.layout();
    n = L.n;
    nu = d.local_coordinates();
    nb = d.model().rotor.blade_count;
    modes = nu - kFirstMode;
    airspeed = d.model().flight.airspeed;
    state = L.state_size;
    const auto sz = [](int k) { return static_cast<std::size_t>(k); };
    x.assign(sz(state), S(0.0));
    M.assign(sz(n * n), S(0.0));
    Q.assign(sz(n), S(0.0));
    M_u.assign(sz(nb * nu * nu), S(0.0));
    f_u.assign(sz(nb * nu), S(0.0));
    ud.assign(sz(nu), S(0.0));
    uv.assign(sz(nu), S(0.0));
    zv.assign(sz(modes), S(0.0));
    zd.assign(sz(modes), S(0.0));
    Sz.assign(sz(modes), S(0.0));
    T.assign(sz((nu - kCommonRows) * n), S(0.0));
    S_hub.assign(sz(kCommonRows * n), S(0.0));
    H_hub.assign(sz(kCommonRows * kCommonRows), S(0.0));
    f_hub.assign(sz(kCommonRows), S(0.0));
    cyclic_pitch_rate.assign(sz(nb), S(0.0));
    qdd.assign(sz(n), S(0.0));
    udd.assign(sz(nu), S(0.0));
    x_seed.assign(sz(state), S(0.0));
    gust_input = &d.model().excitation.gust;
    conversion_angle = d.model().wing_pylon.conversion_angle;
    wing_angle_of_attack = d.model().flight.wing_angle_of_attack;
    gravity = d.model().flight.gravity;
    placement = d.model().interference.placement;
    interference_trig = aero::wing_field_trig(placement);
    const auto& stations = d.model().rotor.stations;
    station_airfoil.assign(stations.size(), nullptr);
    strip_hints.assign(sz(nb) * stations.size(), {});
    if (d.model().rotor.airfoils != nullptr && !d.model().rotor.airfoils->sections().empty())
      for (std::size_t i = 0; i < stations.size(); ++i) station_airfoil[i] = &station_airfoil_of(d.model(), stations[i]);
    for (int lock = 0; lock < 2; ++lock) {
      map_nonzeros[lock].assign(sz(nb), {});
      for (int k = 0; k < nb; ++k) {
        const std::vector<double>& Lk = d.local_map_rows_[lock][sz(k)];
        for (int l = 0; l < nu; ++l)
          for (int j = 0; j < n; ++j)
            if (Lk[sz(l * n + j)] != 0.0) map_nonzeros[lock][sz(k)].push_back({l, j, Lk[sz(l * n + j)]});
      }
      // The common rows (FeatherStopDynamics::local_map: the wing modes' hub motion and the azimuth) and each
      // blade's own rows (the gimbal's flap, the blade modes).
      common_nonzeros[lock].clear();
      blade_nonzeros[lock].assign(sz(nb), {});
      for (int k = 0; k < nb; ++k) {
        std::vector<MapEntry> common;
        for (const MapEntry& m : map_nonzeros[lock][sz(k)]) (m.local < kCommonRows ? common : blade_nonzeros[lock][sz(k)]).push_back(m);
        if (k == 0) common_nonzeros[lock] = common;
        const auto same = [](const MapEntry& a, const MapEntry& b) {
          return a.local == b.local && a.coord == b.coord && a.weight == b.weight;
        };
        if (!std::equal(common.begin(), common.end(), common_nonzeros[lock].begin(), common_nonzeros[lock].end(), same))
          throw std::logic_error("featherstop: the local maps' hub rows differ between blades");
      }
    }
  }
};

struct DynamicsWorkspace::Impl {
  Evaluation<double> value;
  Evaluation<JacobianDual> dual;
  // Solve of the free coordinates, [unlocked, locked gimbal] and the same with the rigid-body coordinates held
  // (set_rigid_body_held): slot lock + 2 held (free_slot).
  std::vector<int> free[4];
  MatrixXd Mf[4];
  VectorXd bf[4], sol[4];
  // constructed in place at their size: assigning a sized LDLT would copy its uninitialised status (UBSan)
  std::optional<Eigen::LDLT<MatrixXd>> ldlt[4];
  // The Cholesky factor of Mf (row-major, lower) when Mf is positive definite beyond round-off (a mass
  // matrix), else Eigen's LDLT above; sized once.
  std::vector<double> chol[4];
  std::vector<int> rigid;  // the rigid-body coordinates (AirframeMode::rigid_body)
  std::vector<JacobianDual> x_dot_dual;
  std::vector<double> x_dot;
  // The evaluation parameters: collective offset or constant collective and the blade stiffness at that
  // collective (none: the system's), the operating point (rotor speed, airspeed, interference, blade strips).
  const FeatherStopDynamics* dynamics = nullptr;
  double collective_offset = 0, fixed_collective = std::nan(""), rotor_speed = std::nan(""), airspeed = 0;
  bool interference = true, blade_aero = true, oscillation = true;
  std::optional<BladeModeStiffness> stiffness;
  Gust gust;                                       // set_gust's (used once has_gust)
  bool has_gust = false;
  double tilt = std::nan("");                      // set_tilt's (NaN: none)
  std::vector<double> steady_force;                // set_steady_force's (used once has_steady_force)
  bool has_steady_force = false;
  double conversion_angle = 0, wing_angle_of_attack = 0;  // the model's, raised by the tilt
  double frame_acceleration = 0;                   // set_frame_acceleration's (0: none)
  bool rigid_held = false;                         // set_rigid_body_held's
  [[nodiscard]] int free_slot(bool gimbal_locked) const { return (gimbal_locked ? 1 : 0) + (rigid_held ? 2 : 0); }
  template <class S>
  void tilt_placement(Evaluation<S>& e) const {
    e.placement = dynamics->model().interference.placement;
    if (!std::isnan(tilt)) e.placement.angle_of_attack += tilt;
    e.interference_trig = aero::wing_field_trig(e.placement);
  }
  template <class S>
  void parameters(Evaluation<S>& e) const {
    e.collective_offset = collective_offset;
    e.fixed_collective = fixed_collective;
    e.rotor_speed = rotor_speed;
    e.airspeed = airspeed;
    e.interference = interference;
    e.blade_aero = blade_aero;
    e.oscillation = oscillation;
    e.stiffness = stiffness ? &*stiffness : nullptr;
    e.gust_input = has_gust ? &gust : &dynamics->model().excitation.gust;
    e.conversion_angle = conversion_angle;
    e.wing_angle_of_attack = wing_angle_of_attack;
    e.steady_force = has_steady_force ? &steady_force : nullptr;
    const double g = dynamics->model().flight.gravity;
    e.gravity = frame_acceleration == 0.0 ? g : g + frame_acceleration;  // as a model with flight.gravity raised
    e.rigid_held = rigid_held;
  }
};

DynamicsWorkspace::DynamicsWorkspace(const FeatherStopDynamics& d) : impl(std::make_unique<Impl>()) {
  Impl& w = *impl;
  w.dynamics = &d;
  w.airspeed = d.model().flight.airspeed;
  w.conversion_angle = d.model().wing_pylon.conversion_angle;
  w.wing_angle_of_attack = d.model().flight.wing_angle_of_attack;
  w.value.size(d);
  w.dual.size(d);
  const auto& L = d.layout();
  for (int i = 0; i < L.wing_modes; ++i)
    if (d.model().wing_pylon.modes[static_cast<std::size_t>(i)].rigid_body) w.rigid.push_back(i);
  for (int slot = 0; slot < 4; ++slot) {
    const bool lock = (slot & 1) != 0, held = (slot & 2) != 0;
    for (int i = 0; i < L.n; ++i) {
      if (lock && (i == L.a_prime || i == L.b_prime)) continue;
      if (held && std::find(w.rigid.begin(), w.rigid.end(), i) != w.rigid.end()) continue;
      w.free[slot].push_back(i);
    }
    const auto nf = static_cast<Eigen::Index>(w.free[slot].size());
    w.Mf[slot] = MatrixXd::Zero(nf, nf);
    w.bf[slot] = VectorXd::Zero(nf);
    w.sol[slot] = VectorXd::Zero(nf);
    w.ldlt[slot].emplace(nf);
    w.chol[slot].assign(static_cast<std::size_t>(nf * nf), 0.0);
  }
  w.x_dot_dual.assign(static_cast<std::size_t>(L.state_size), JacobianDual(0.0));
  w.x_dot.assign(static_cast<std::size_t>(L.state_size), 0.0);
  // The outputs' point and station lists, sized for every blade point and station.
  const auto nb = static_cast<std::size_t>(d.model().rotor.blade_count);
  w.value.points.resize(d.points().size() * nb);
  w.value.point_acc.resize(d.points().size() * nb);
  w.value.stations_out.resize(d.model().rotor.stations.size() * nb);
}
DynamicsWorkspace::~DynamicsWorkspace() = default;
void DynamicsWorkspace::update_stiffness() {
  Impl& w = *impl;
  w.stiffness.reset();
  const FeatherStopDynamics& d = *w.dynamics;
  if (d.modes_ == 0) return;
  if (!std::isnan(w.fixed_collective)) w.stiffness = d.blade_stiffness(w.fixed_collective);
  else if (w.collective_offset != 0.0)
    w.stiffness = d.blade_stiffness(d.model_.rotor.controls.collective.value(0.0) + w.collective_offset);
}
void DynamicsWorkspace::set_collective_offset(double offset) {
  if (offset == impl->collective_offset) return;
  impl->collective_offset = offset;
  update_stiffness();
}
double DynamicsWorkspace::collective_offset() const { return impl->collective_offset; }
void DynamicsWorkspace::set_collective(double collective) {
  // NaN == NaN is false: compare the bits' meaning
  const double old = impl->fixed_collective;
  if (collective == old || (std::isnan(collective) && std::isnan(old))) return;
  impl->fixed_collective = collective;
  update_stiffness();
}
void DynamicsWorkspace::set_rotor_speed(double omega) {
  if (!std::isnan(omega) && impl->dynamics->layout().psi >= 0)
    throw std::logic_error("featherstop: a rotor speed parameter on a system whose rotor speed is free");
  impl->rotor_speed = omega;
}
void DynamicsWorkspace::set_airspeed(double airspeed) {
  impl->airspeed = std::isnan(airspeed) ? impl->dynamics->model().flight.airspeed : airspeed;
}
void DynamicsWorkspace::set_interference(bool on) { impl->interference = on; }
void DynamicsWorkspace::set_gust(const Gust& gust) {
  validate_gust(gust, impl->airspeed);
  impl->gust = gust;
  impl->has_gust = true;
}
void DynamicsWorkspace::reset_gust() { impl->has_gust = false; }
const Gust& DynamicsWorkspace::gust() const { return impl->has_gust ? impl->gust : impl->dynamics->model().excitation.gust; }
void DynamicsWorkspace::set_tilt(double dalpha) {
  Impl& w = *impl;
  const FeatherStopModel& m = w.dynamics->model();
  w.tilt = dalpha;
  // as featherstop::tilted: each angle += dalpha (NaN: the model's)
  w.conversion_angle = m.wing_pylon.conversion_angle;
  w.wing_angle_of_attack = m.flight.wing_angle_of_attack;
  if (!std::isnan(dalpha)) {
    w.conversion_angle += dalpha;
    w.wing_angle_of_attack += dalpha;
  }
  w.tilt_placement(w.value);
  w.tilt_placement(w.dual);
}
double DynamicsWorkspace::tilt() const { return impl->tilt; }
void DynamicsWorkspace::set_steady_force(const std::vector<double>& force) {
  const std::size_t n = impl->dynamics->model().wing_pylon.modes.size();
  if (!force.empty() && force.size() != n)
    throw std::invalid_argument("featherstop: steady force: expected " + std::to_string(n) + " values (one per mode), found " +
                                std::to_string(force.size()));
  impl->steady_force = force;
  impl->has_steady_force = true;
}
void DynamicsWorkspace::reset_steady_force() { impl->has_steady_force = false; }
void DynamicsWorkspace::set_frame_acceleration(double up) {
  if (!std::isfinite(up))
    throw std::invalid_argument("featherstop: frame acceleration: expected a finite value, found " + std::to_string(up));
  impl->frame_acceleration = up;
}
double DynamicsWorkspace::frame_acceleration() const { return impl->frame_acceleration; }
double DynamicsWorkspace::gravity() const {
  const double g = impl->dynamics->model().flight.gravity;
  return impl->frame_acceleration == 0.0 ? g : g + impl->frame_acceleration;
}
void DynamicsWorkspace::set_rigid_body_held(bool held) { impl->rigid_held = held; }
bool DynamicsWorkspace::rigid_body_held() const { return impl->rigid_held; }
double DynamicsWorkspace::airspeed() const { return impl->airspeed; }
double DynamicsWorkspace::collective(double t) const {
  const auto& sched = impl->dynamics->model().rotor.controls.collective;
  if (!std::isnan(impl->fixed_collective)) return impl->fixed_collective;
  double c = sched.value(t);
  if (impl->collective_offset != 0.0) c += impl->collective_offset;
  return c;
}
void DynamicsWorkspace::set_blade_aerodynamics(bool on) { impl->blade_aero = on; }
void DynamicsWorkspace::set_oscillation(bool on) { impl->oscillation = on; }
DynamicsWorkspace::DynamicsWorkspace(DynamicsWorkspace&&) noexcept = default;

FeatherStopDynamics::RotorMotion FeatherStopDynamics::rotor_motion(double t, const VectorXd& x,
                                                                  const DynamicsWorkspace& ws) const {
  const double omega = ws.impl->rotor_speed;
  if (layout_.psi >= 0 || std::isnan(omega)) return rotor_motion(t, x);
  RotorMotion m;
  m.psi = omega * t;  // as a constant schedule's integral
  m.omega = omega;
  return m;
}
DynamicsWorkspace& DynamicsWorkspace::operator=(DynamicsWorkspace&&) noexcept = default;

namespace {

// Engine (governed until the clutch release) and brake torque at the rotor speed omega (eq. 134 family).
template <class S>
S engine_torque_of(const DriveTrain& d, double t, const S& omega) {
  using std::tanh;
  using ff::tanh;
  S q(0.0);
  if (t < d.clutch_release_time) {
    const S gov = d.engine_torque + d.governor_gain * (d.governed_speed - omega);
    const double gv = value_of(gov);
    q = gv < 0.0 ? S(0.0) : gv > d.max_engine_torque ? S(d.max_engine_torque) : gov;
  }
  if (t >= d.brake_time && d.brake_torque > 0.0)
    q -= d.brake_torque * tanh(omega / std::max(d.brake_smoothing_speed, 1e-12));
  return q;
}

// L L' = A (n x n, A's lower triangle read; L row-major) unless a pivot falls to 1e-13 of its diagonal or
// below (false: not positive definite beyond round-off). About n^3 / 6 multiply-adds, no allocation.
bool mass_cholesky_factor(const MatrixXd& A, double* L, int n) {
  for (int j = 0; j < n; ++j) {
    const double* Lj = L + j * n;
    double dj = A(j, j);
    for (int k = 0; k < j; ++k) dj -= Lj[k] * Lj[k];
    if (!(dj > 1e-13 * std::abs(A(j, j)))) return false;
    const double ljj = std::sqrt(dj), inv = 1.0 / ljj;
    L[j * n + j] = ljj;
    for (int i = j + 1; i < n; ++i) {
      const double* Li = L + i * n;
      double v = A(i, j);
      for (int k = 0; k < j; ++k) v -= Li[k] * Lj[k];
      L[i * n + j] = v * inv;
    }
  }
  return true;
}
// x <- (L L')^-1 x in place.
void mass_cholesky_solve(const double* L, int n, double* x) {
  for (int i = 0; i < n; ++i) {
    double v = x[i];
    for (int k = 0; k < i; ++k) v -= L[i * n + k] * x[k];
    x[i] = v / L[i * n + i];
  }
  for (int i = n - 1; i >= 0; --i) {
    double v = x[i];
    for (int k = i + 1; k < n; ++k) v -= L[k * n + i] * x[k];
    x[i] = v / L[i * n + i];
  }
}

template <int K>
bool is_zero(const Dual<K>& a) {
  if (a.v != 0.0) return false;
  for (double d : a.d)
    if (d != 0.0) return false;
  return true;
}

template <class S>
S dot3(const kin::Vec3<S>& a, const kin::Vec3<S>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

}  // namespace

// ------------------------------------------------------------------------------------- subsystems
//
// Each subsystem is a type with `template <class S> void add(const Context<S>&, Evaluation<S>&) const`
// adding to M and Q - bias (and to the energies and powers). evaluate() runs them in one fixed order
// (for_each_subsystem), without virtual calls: the excitation first, then the blade-station subsystems inside the
// loop over blades and stations (they share each station's kinematics, BladeKinematics), then the rest.

template <class S>
struct FeatherStopDynamics::Context {
  const FeatherStopDynamics& d;
  const BladeKinematics<S>* blade = nullptr;  // in the blade loop: the blade and station at hand
};

// Excitation (eqs. 142-152): the gust velocity and the swept cyclic pitch at t, which the blade aero,
// wing aero and blade kinematics read; inactive parts leave the arithmetic exactly as without them.
struct FeatherStopDynamics::Excitation {
  static constexpr Scope scope = Scope::inputs;
  template <class S>
  void add(const Context<S>& c, Evaluation<S>& e) const {
    const FeatherStopModel& model = c.d.model_;
    e.gust = gust_active(*e.gust_input) ? gust_velocity(*e.gust_input, e.time, e.airspeed) : Vector3d::Zero();
    e.cyclic_active = e.oscillation && cyclic_excitation_active(model);
    for (auto& v : e.cyclic_pitch_rate) v = S(0.0);
    e.cyclic = cyclic_pitch(model, e.time);
  }
};

namespace {

// One station's inertia rows (double evaluations), the hub angles' part summed over the blade's stations
// before it is multiplied out (eqs. 25-40 in closed form over the station's points, BladeInertia). With
// J = J0 + c J1 the partial velocities at the station's cg c (rows of stride nu, rotating components), the hub
// angles' columns are w_h x p and w_h x chord (p = b(c) the cg's offset, w_h the axial vector of W_h, the
// same for the whole blade: BladeKinematics::begin_blade), the blade's own columns B = J(c) and B1 = J1 there
// (BladeKinematics keeps only these for doubles). So m J'J + I J1'J1 splits into
//   hub x hub:  w_h' Theta w_l, Theta = tr(Q) I - Q with Q = sum m p p' + I chord chord' (the blade's inertia
//               tensor about the hub, the chordwise inertia's included: 6 sums a station, not 6 x 6 products),
//   hub x own:  w_h . X_j with X_j = sum m p x B_j + I chord x B1_j (3 sums a column, not 3 x 6 products),
//   own x own:  m B'B per station; I B1'B1 = I (g g' + sin^2(pitch) e_beta e_beta') since dp and db are
//               orthogonal with |dp| = 1, |db| = |sin(pitch)|, and g = the control's gradient (per blade) plus
//               the station's modal torsion (constant): sums formed once (FeatherStopDynamics::ChordInertiaSums), per blade only
//               sum I sin^2(pitch) (chord_inertia_rows),
// and likewise f_u(hub h) = w_h . sum (p x f + chord x fr), sJ(hub h) = w_h x sum m p. The station adds to
// `acc` and its own columns' rows to M_u, f_u, sJ; station_mass_hub forms the hub rows once per blade. NB =
// nu - kPsiK own columns as a compile-time count (0: run time), so the small products unroll. The sums are
// those of the former per-station rows up to round-off.
//
// The station's frame data the rows use (BladeKinematics, rotating components): the cg's offset p, the chord,
// its derivatives along the pitch (dp) and the flap (db), and the pitch's gradient g on the blade's own
// coordinates: J1's own columns are dp g' + db e_beta' (station_affine).
struct StationRowsFrame {
  const double *p, *chord, *dp, *db, *g;
  double sin_pitch;
};
template <int NB>
[[gnu::always_inline]] inline void station_mass_rows_n(int nu, const double* J0, const double* J1, const double* j1_psi,
                                                       const StationRowsFrame& fr3, double c, double m, double I,
                                                       const double* f, const double* fr, double* __restrict Mu,
                                                       double* __restrict fu, double* __restrict sJ,
                                                       StationMassSums& __restrict acc) {
  constexpr int kBetaBody = kBetaK - kPsiK, kFirstModeBody = kFirstMode - kPsiK;
  const double *p = fr3.p, *chord = fr3.chord;
  const int nb = NB > 0 ? NB : nu - kPsiK;
  constexpr int kCap = NB > 0 ? NB : kMaxLocalCoordinates;
  // B (rows b0..b2) and B1 (rows k0..k2) on the blade's own columns psi_k, beta_k, collective, modes.
  double b0[kCap], b1[kCap], b2[kCap], k0[kCap], k1[kCap], k2[kCap];
  k0[0] = j1_psi[0], k1[0] = j1_psi[1], k2[0] = j1_psi[2];
  b0[0] = c * k0[0], b1[0] = c * k1[0], b2[0] = c * k2[0];  // J0's own psi_k entry is zero
  const double *J00 = J0 + kPsiK, *J01 = J0 + nu + kPsiK, *J02 = J0 + 2 * nu + kPsiK;
  const double *J10 = J1 + kPsiK, *J11 = J1 + nu + kPsiK, *J12 = J1 + 2 * nu + kPsiK;
  for (int i = 1; i < nb; ++i) {
    k0[i] = J10[i], k1[i] = J11[i], k2[i] = J12[i];
    b0[i] = J00[i] + c * k0[i];
    b1[i] = J01[i] + c * k1[i];
    b2[i] = J02[i] + c * k2[i];
  }
  const double mp[3] = {m * p[0], m * p[1], m * p[2]};
  const double Ic[3] = {I * chord[0], I * chord[1], I * chord[2]};
  acc.Q[0] += mp[0] * p[0] + Ic[0] * chord[0];
  acc.Q[1] += mp[1] * p[1] + Ic[1] * chord[1];
  acc.Q[2] += mp[2] * p[2] + Ic[2] * chord[2];
  acc.Q[3] += mp[0] * p[1] + Ic[0] * chord[1];
  acc.Q[4] += mp[0] * p[2] + Ic[0] * chord[2];
  acc.Q[5] += mp[1] * p[2] + Ic[1] * chord[2];
  double t[3], u[3];
  cross3(p, f, t);
  cross3(chord, fr, u);
  for (int a = 0; a < 3; ++a) acc.mp[a] += mp[a], acc.pf[a] += t[a] + u[a];
  acc.I_sp2 += I * (fr3.sin_pitch * fr3.sin_pitch);
  // X_i += m p x B_i + I chord x B1_i = m p x J0_i + r x B1_i with r = m c p + I chord (B = J0 + c B1), and
  // r x B1_i = g_i (r x dp) + [i = beta] (r x db); J0's own columns are zero but for beta and the modes.
  const double r[3] = {c * mp[0] + Ic[0], c * mp[1] + Ic[1], c * mp[2] + Ic[2]};
  double rd[3];
  cross3(r, fr3.dp, rd);
  for (int i = 0; i < nb; ++i) {
    double* x = acc.X + 3 * i;
    const double gi = fr3.g[i];
    x[0] += gi * rd[0], x[1] += gi * rd[1], x[2] += gi * rd[2];
  }
  {
    const double j0b[3] = {J00[kBetaBody], J01[kBetaBody], J02[kBetaBody]};
    cross3(r, fr3.db, t);
    cross3(mp, j0b, u);
    double* x = acc.X + 3 * kBetaBody;
    x[0] += t[0] + u[0], x[1] += t[1] + u[1], x[2] += t[2] + u[2];
  }
  for (int i = kFirstModeBody; i < nb; ++i) {
    const double j0i[3] = {J00[i], J01[i], J02[i]};
    cross3(mp, j0i, u);
    double* x = acc.X + 3 * i;
    x[0] += u[0], x[1] += u[1], x[2] += u[2];
  }
  for (int i = 0; i < nb; ++i) {
    double* s = sJ + 3 * (kPsiK + i);
    s[0] += m * b0[i];
    s[1] += m * b1[i];
    s[2] += m * b2[i];
    const double a0 = m * b0[i], a1 = m * b1[i], a2 = m * b2[i];
    double* row = Mu + (kPsiK + i) * nu + kPsiK;
    for (int j = 0; j <= i; ++j) row[j] += a0 * b0[j] + a1 * b1[j] + a2 * b2[j];
    fu[kPsiK + i] += (b0[i] * f[0] + b1[i] * f[1] + b2[i] * f[2]) + (k0[i] * fr[0] + k1[i] * fr[1] + k2[i] * fr[2]);
  }
}
[[gnu::always_inline]] inline void station_mass_rows(int nu, const double* J0, const double* J1, const double* j1_psi,
                                                     const StationRowsFrame& fr3, double c, double m, double I,
                                                     const double* f, const double* fr, double* Mu, double* fu,
                                                     double* sJ, StationMassSums& acc) {
  switch (nu - kPsiK) {  // 1 .. 8 blade modes
#define FF_ROWS(NB) \
  case NB: return station_mass_rows_n<NB>(nu, J0, J1, j1_psi, fr3, c, m, I, f, fr, Mu, fu, sJ, acc);
    FF_ROWS(4) FF_ROWS(5) FF_ROWS(6) FF_ROWS(7) FF_ROWS(8) FF_ROWS(9) FF_ROWS(10) FF_ROWS(11)
#undef FF_ROWS
    default: return station_mass_rows_n<0>(nu, J0, J1, j1_psi, fr3, c, m, I, f, fr, Mu, fu, sJ, acc);
  }
}
// The blade's chordwise inertia on its own columns (after its stations): sum_s I_s J1_s'J1_s with J1_s = dp g_s' +
// db e_beta' (station_mass_rows_n), g_s = c + t_s, c the control's gradient (pitch_ctrl: psi_k, beta_k, collective
// entries, the same at every station) and t_s the station's modal torsion (the mode entries):
//   sum I (c + t)(c + t)' = (sum I) c c' + c T1' + T1 c' + T2,  T1 = sum I t, T2 = sum I t t',
// plus e_beta e_beta' sum I sin^2(pitch). Lower triangle of M_u's own block.
// I_sum, T1, T2: FeatherStopDynamics::ChordInertiaSums.
void chord_inertia_rows(int nu, const double* c, double I_sum, const double* T1, const double* T2, double I_sp2,
                        double* Mu) {
  constexpr int kBetaBody = kBetaK - kPsiK, kFirstModeBody = kFirstMode - kPsiK;
  const int nb = nu - kPsiK, modes = nb - kFirstModeBody;
  for (int i = 0; i < kFirstModeBody; ++i) {
    double* row = Mu + (kPsiK + i) * nu + kPsiK;
    for (int j = 0; j <= i; ++j) row[j] += I_sum * c[i] * c[j];
  }
  Mu[(kPsiK + kBetaBody) * nu + kPsiK + kBetaBody] += I_sp2;
  for (int a = 0; a < modes; ++a) {
    const int i = kFirstModeBody + a;
    double* row = Mu + (kPsiK + i) * nu + kPsiK;
    const double t1 = T1[a];
    for (int j = 0; j < kFirstModeBody; ++j) row[j] += t1 * c[j];
    for (int b = 0; b <= a; ++b) row[kFirstModeBody + b] += T2[a * modes + b];
  }
}

// The hub angles' rows of the blade (after its stations): with w_h (h = 0, 1, 2: theta_p, psi_p, psi_k) the
// axial vectors of W_h, M_u(h, l) += w_h' Theta w_l, M_u(own j, h) += w_h . X_j (psi_k's diagonal twice: its
// column is both a hub angle and the blade's own), f_u(h) += w_h . sum (p x f + chord x fr),
// sJ(h) += w_h x sum m p.
void station_mass_hub(int nu, const double (*w)[3], const StationMassSums& acc, double* Mu, double* fu, double* sJ) {
  const double* Q = acc.Q;
  // Theta = tr(Q) I - Q, its diagonal summed directly (tr(Q) - Q_xx would lose the small Q_yy + Q_zz of a
  // blade along x to the large Q_xx).
  const double Th[9] = {Q[1] + Q[2], -Q[3], -Q[4], -Q[3], Q[0] + Q[2], -Q[5], -Q[4], -Q[5], Q[0] + Q[1]};
  double Tw[3][3];  // Theta w_l
  for (int l = 0; l < 3; ++l)
    for (int a = 0; a < 3; ++a) Tw[l][a] = Th[3 * a] * w[l][0] + Th[3 * a + 1] * w[l][1] + Th[3 * a + 2] * w[l][2];
  for (int h = 0; h < 3; ++h) {
    double* row = Mu + (kThetaP + h) * nu + kThetaP;
    for (int l = 0; l <= h; ++l) row[l] += w[h][0] * Tw[l][0] + w[h][1] * Tw[l][1] + w[h][2] * Tw[l][2];
  }
  for (int j = 0; j < nu - kPsiK; ++j) {
    const double* x = acc.X + 3 * j;
    double* row = Mu + (kPsiK + j) * nu + kThetaP;
    for (int h = 0; h < 3; ++h) {
      const double v = w[h][0] * x[0] + w[h][1] * x[1] + w[h][2] * x[2];
      row[h] += (j == 0 && h == 2) ? 2.0 * v : v;
    }
  }
  for (int h = 0; h < 3; ++h) {
    fu[kThetaP + h] += w[h][0] * acc.pf[0] + w[h][1] * acc.pf[1] + w[h][2] * acc.pf[2];
    double t[3];
    cross3(w[h], acc.mp, t);
    double* s = sJ + 3 * (kThetaP + h);
    s[0] += t[0], s[1] += t[1], s[2] += t[2];
  }
}

}  // namespace

// Blade inertia of the station's mass points: Kane's M_u = sum m J'J and f_u = sum J'(F_gravity - m a_bias)
// on the blade's local coordinates u (eqs. 25-40, gravity eq. 94), with the kinetic and potential energy.
// J and a_bias are affine in the chordwise offset (BladeKinematics::station_affine), so the station's
// points sum in closed form: with mass m at the station's cg c and chordwise inertia I about it,
// sum m_p J_p'J_p = m J(c)'J(c) + I J1'J1 and sum J_p'f_p = J(c)' m (g e_Z - a(c)) - J1' I a1: two rows
// (one without pitch inertia) instead of one per point.
struct FeatherStopDynamics::BladeInertia {
  static constexpr Scope scope = Scope::blade_station;
  template <class S>
  void add(const Context<S>& c, Evaluation<S>& e) const {
    constexpr bool is_double = std::is_same_v<S, double>;
    const FeatherStopDynamics& d = c.d;
    const BladeKinematics<S>& b = *c.blade;
    const StationMass& sm = d.station_mass_[b.station];
    if (!(sm.mass > 0.0)) return;
    const auto z = [](int i) { return static_cast<std::size_t>(i); };
    const int nu = b.nu, k = b.blade;
    const double g = e.gravity;  // the model's, or the accelerating frame's (set_frame_acceleration)
    S* Mu = e.M_u.data() + static_cast<std::size_t>(k * nu * nu);
    S* fu = e.f_u.data() + static_cast<std::size_t>(k * nu);
    const double m = sm.mass, I = sm.inertia;
    // Doubles: the kernel forms J(cg) = J0 + cg J1 itself.
    const auto p = is_double ? b.point_state(sm.cg) : b.point(sm.cg, e.J.data());
    const S* J = e.J.data();
    const S* J1 = b.J1.data();
    const S f[3] = {m * g * b.gz[0] - m * p.acc[0], m * g * b.gz[1] - m * p.acc[1], m * g * b.gz[2] - m * p.acc[2]};
    const S fr[3] = {-I * b.acc1[0], -I * b.acc1[1], -I * b.acc1[2]};  // the chordwise inertia's row
    e.m_sum += m;
    for (int a = 0; a < 3; ++a) e.f_sum[z(a)] += f[a];
    if constexpr (is_double) {
      const StationRowsFrame fr3{p.b, b.chord, b.chord_dp, b.chord_db, b.gp.data(), b.sin_pitch};
      station_mass_rows(nu, b.J0.data(), J1, b.j1_psi, fr3, sm.cg, m, I, f, fr, Mu, fu, e.sJ.data(), e.mass_sums);
    } else {
      for (int a = 0; a < 3; ++a)
        for (int ii = kThetaP; ii < nu; ++ii) e.sJ[z(3 * ii + a)] += m * J[a * nu + ii];
      const auto row = [&](const S* Jr, double w, const S* fw) {
        for (int a = 0; a < 3; ++a) {
          const S* Ja = Jr + a * nu;
          for (int ii = kThetaP; ii < nu; ++ii) {
            if (is_zero(Ja[ii])) continue;  // structural zeros of the partial velocities (a dual costs 8)
            const S mJ = w * Ja[ii];
            S* Mrow = Mu + ii * nu;
            for (int j = kThetaP; j <= ii; ++j) Mrow[j] += mJ * Ja[j];
            fu[ii] += Ja[ii] * fw[a];
          }
        }
      };
      row(J, m, f);
      if (I > 0.0) row(J1, I, fr);
    }
    if constexpr (is_double) {
      // Z_F of R = X0 + A b at the cg (the fixed-frame velocity and bias only for the outputs).
      const auto& Av = b.Av;
      const double Rz = (Av[6] * p.b[0] + Av[7] * p.b[1] + Av[8] * p.b[2]) + b.X0v[2];
      e.kinetic += 0.5 * (m * (p.v[0] * p.v[0] + p.v[1] * p.v[1] + p.v[2] * p.v[2]) +
                          I * (b.v1[0] * b.v1[0] + b.v1[1] * b.v1[1] + b.v1[2] * b.v1[2]));
      e.potential -= m * g * Rz;
      if (e.want_outputs) {  // the station's affine data and each point's position for the loads
        const std::size_t slot = static_cast<std::size_t>(k) * d.model_.rotor.stations.size() + b.station;
        auto& so = e.stations_out[slot];
        for (int a = 0; a < 3; ++a) {
          for (int cc = kPsiK; cc < nu; ++cc) {
            so.J0[z(a * nu + cc)] = b.J0[z(a * nu + cc)];
            so.J1[z(a * nu + cc)] = J1[a * nu + cc];
          }
          so.acc0[a] = b.acc0[a];
          so.acc1[a] = b.acc1[a];
        }
        b.hub_columns(so.J0.data(), so.J1.data());  // the full J0, J1 (doubles keep their own columns only)
        for (std::size_t pi = b.points_begin; pi < b.points_end; ++pi) {
          const Point& pt = d.points_[pi];
          const auto pp = b.point_state(pt.chordwise);
          Vector3d pos;
          b.mul3_a(pp.b, pos.data());
          pos += Vector3d(b.X0v[0], b.X0v[1], b.X0v[2]);
          auto& ps = e.points[static_cast<std::size_t>(k) * d.points_.size() + pi];
          ps.blade = k;
          ps.station = slot;
          ps.mass = pt.mass;
          ps.y = pt.chordwise;
          ps.R = pos;
          ps.force = Vector3d(0.0, 0.0, pt.mass * g);
        }
      }
    }
  }
  // After the blade's stations: the translations' rows.
  template <class S>
  void end_blade(const Context<S>& c, Evaluation<S>& e) const {
    const BladeKinematics<S>& b = *c.blade;
    const auto z = [](int i) { return static_cast<std::size_t>(i); };
    const int nu = b.nu, k = b.blade;
    S* Mu = e.M_u.data() + static_cast<std::size_t>(k * nu * nu);
    S* fu = e.f_u.data() + static_cast<std::size_t>(k * nu);
    // Doubles: the hub angles' rows from the stations' sums (station_mass_hub), before sJ is used below.
    if constexpr (std::is_same_v<S, double>) {
      station_mass_hub(nu, b.w_hub, e.mass_sums, Mu, fu, e.sJ.data());
      const auto& ci = c.d.chord_inertia_;
      chord_inertia_rows(nu, b.pc_g.data(), ci.I, ci.T1.data(), ci.T2.data(), e.mass_sums.I_sp2, Mu);
    }
    // The translations' rows: J_X0 = e_X (fixed), so M_u(X0_a, c) = (A sum m j_c)_a, f_u(X0_a) = (A sum f)_a.
    const auto& Av = b.Av;
    for (int a = 0; a < 3; ++a) {
      Mu[a * nu + a] += e.m_sum;
      fu[a] += Av[z(3 * a)] * e.f_sum[0] + Av[z(3 * a + 1)] * e.f_sum[1] + Av[z(3 * a + 2)] * e.f_sum[2];
      for (int ii = kThetaP; ii < nu; ++ii)
        Mu[ii * nu + a] += Av[z(3 * a)] * e.sJ[z(3 * ii)] + Av[z(3 * a + 1)] * e.sJ[z(3 * ii + 1)] +
                           Av[z(3 * a + 2)] * e.sJ[z(3 * ii + 2)];
    }
  }
};

// Wing-blade interference (eqs. 108-133): the wing's perturbation velocity at the strip point, which the
// blade aero adds to the air velocity of eq. 63; for duals with its analytic gradient along the position.
struct FeatherStopDynamics::WingInterference {
  static constexpr Scope scope = Scope::blade_station;
  template <class S>
  void add(const Context<S>& c, Evaluation<S>& e) const {
    const BladeKinematics<S>& b = *c.blade;
    e.strip_interference_on = b.has_strip && c.d.model_.interference.enabled && e.interference;
    if (!e.strip_interference_on) return;
    S off[3];
    b.mul3_a(b.strip.b, off);
    const Vec3S<S> o{off[0], off[1], off[2]};
    e.strip_interference = wing_interference_velocity_of(c.d.model_, e.placement, e.airspeed, e.interference_trig, o);
  }
  template <class S>
  void end_blade(const Context<S>&, Evaluation<S>&) const {}
};

// Blade aero: airloads at the quarter-chord point of the station's strip (eqs. 63-79), projected on its
// partial velocities; the pitching moment on the partial angular velocity of the total pitch.
struct FeatherStopDynamics::BladeAero {
  static constexpr Scope scope = Scope::blade_station;
  template <class S>
  void add(const Context<S>& c, Evaluation<S>& e) const {
    const BladeKinematics<S>& b = *c.blade;
    if (!b.has_strip) return;
    const FeatherStopDynamics& d = c.d;
    const auto z = [](int i) { return static_cast<std::size_t>(i); };
    const int nu = b.nu, k = b.blade;
    S* fu = e.f_u.data() + static_cast<std::size_t>(k * nu);
    const auto& p = b.strip;
    const S* J = b.J_strip.data();
    // Unit vectors of the flapped blade in fixed components (columns of A * flap(beta)).
    BladeStripKinematicsOf<S> bk;
    S off[3], vel[3];
    b.mul3_a(p.b, off);
    b.mul3_a(p.v, vel);
    for (std::size_t a = 0; a < 3; ++a) {
      bk.offset_from_ca[a] = off[a];
      bk.velocity[a] = vel[a];
      bk.e_span[a] = b.cb * b.e5[a] + b.sb * b.e3[a];
      bk.e_lead[a] = b.e6[a];
      bk.e_normal[a] = -b.sb * b.e5[a] + b.cb * b.e3[a];
      bk.shaft[a] = b.e3[a];
    }
    bk.pitch = b.pv;
    bk.pitch_rate = b.pd1;
    bk.flap = b.bv;
    bk.gust = e.gust;
    const BladeStripAirloadOf<S> load = blade_strip_airload_of(
        d.model_, e.airspeed, d.model_.rotor.stations[b.station], bk, e.inflow, false,
        e.strip_interference_on ? &e.strip_interference : nullptr, e.station_airfoil[b.station],
        &e.strip_hints[static_cast<std::size_t>(k) * e.station_airfoil.size() + b.station]);
    // The force acts at the quarter-chord point, so only the couple of eqs. 73-74 goes on the pitch
    // (the force's arm about the feathering axis supplies the rest of eq. 79's dQ).
    S f_rot[3];
    b.mul3_t(load.force.data(), f_rot);
    for (int a = 0; a < 3; ++a) fu[a] += load.force[z(a)];
    int first = kThetaP;
    if constexpr (std::is_same_v<S, double>) {
      // The hub angles' columns w_c x b: f_u(c) += w_c . (b x f), summed over the blade (station_mass_hub);
      // J holds the blade's own columns.
      double t[3];
      cross3(p.b, f_rot, t);
      for (int a = 0; a < 3; ++a) e.mass_sums.pf[a] += t[a];
      first = kPsiK;
    }
    for (int cc = first; cc < nu; ++cc)
      fu[cc] += J[cc] * f_rot[0] + J[nu + cc] * f_rot[1] + J[2 * nu + cc] * f_rot[2];
    for (int cc = kPsiK; cc < nu; ++cc) fu[cc] += load.couple * b.gp[z(cc - kPsiK)];
    e.aero_power += load.force[0] * bk.velocity[0] + load.force[1] * bk.velocity[1] +
                    load.force[2] * bk.velocity[2] + load.couple * b.pd1;
    const S R[3] = {b.X0v[0] + off[0], b.X0v[1] + off[1], b.X0v[2] + off[2]};
    const kin::Vec3<S> arm{R[0] - b.hub_centre[0], R[1] - b.hub_centre[1], R[2] - b.hub_centre[2]};
    e.thrust += dot3(load.force, b.e3);
    // opposing rotation about +e3 is negative torque: -(arm x F) . e3
    const kin::Vec3<S> mom{arm[1] * load.force[2] - arm[2] * load.force[1],
                           arm[2] * load.force[0] - arm[0] * load.force[2],
                           arm[0] * load.force[1] - arm[1] * load.force[0]};
    e.torque -= dot3(mom, b.e3);
    if constexpr (std::is_same_v<S, double>)
      if (e.want_outputs) {
        e.aero_loads.emplace_back(Vector3d(R[0], R[1], R[2]), Vector3d(load.force[0], load.force[1], load.force[2]));
        e.aero_blade.push_back(k);
        e.aero_station.push_back(b.station);
      }
  }
  template <class S>
  void end_blade(const Context<S>&, Evaluation<S>&) const {}
};

// Wing-pylon-hub modes (eq. 93): modal mass, stiffness, damping, gravity.
struct FeatherStopDynamics::WingModes {
  static constexpr Scope scope = Scope::system;
  template <class S>
  void add(const Context<S>& c, Evaluation<S>& e) const {
    const FeatherStopDynamics& d = c.d;
    const auto& wp = d.model_.wing_pylon;
    const double g = e.gravity;
    const S* q = e.q();
    const S* qd = e.qd();
    for (int i = 0; i < d.layout_.wing_modes; ++i) {
      const auto& md = wp.modes[static_cast<std::size_t>(i)];
      const double me = md.generalized_mass, w = md.frequency;
      const double tau = wp.damping_ratio.empty() ? 0.0 : wp.damping_ratio[static_cast<std::size_t>(i)];
      e.Mat(i, i) += me;
      const S damp = 2.0 * tau * w * me * qd[i];
      e.Q[static_cast<std::size_t>(i)] += -me * w * w * q[i] - damp;
      e.p_nc -= damp * qd[i];
      if constexpr (std::is_same_v<S, double>) {
        e.kinetic += 0.5 * me * qd[i] * qd[i];
        e.potential += 0.5 * me * w * w * q[i] * q[i];
      }
      const std::vector<double>& sf = e.steady_force != nullptr ? *e.steady_force : wp.steady_force;
      if (!sf.empty()) {  // the start's balance of the rigid-body modes (constant: no work counted)
        e.Q[static_cast<std::size_t>(i)] += sf[static_cast<std::size_t>(i)];
        if constexpr (std::is_same_v<S, double>) e.potential -= sf[static_cast<std::size_t>(i)] * q[i];
      }
      if (!wp.gravity_generalized_force.empty()) {
        const double gf = wp.gravity_generalized_force[static_cast<std::size_t>(i)] * g;
        e.Q[static_cast<std::size_t>(i)] += gf;
        if constexpr (std::is_same_v<S, double>) e.potential -= gf * q[i];
      }
    }
  }
};

// Wing strip airloads (eqs. 96-107) on the strip mode data.
struct FeatherStopDynamics::WingAero {
  static constexpr Scope scope = Scope::system;
  template <class S>
  void add(const Context<S>& c, Evaluation<S>& e) const {
    const FeatherStopDynamics& d = c.d;
    const auto& wp = d.model_.wing_pylon;
    if (!(d.model_.flight.density > 0.0) || d.layout_.wing_modes == 0) return;
    if (wp.tail.active()) {  // the horizontal tail on the modes' empennage data
      const TailLoadOf<S> tl = tail_load_of(d.model_, *e.gust_input, e.airspeed, e.time, e.q(), e.qd());
      for (int i = 0; i < d.layout_.wing_modes; ++i) {
        const auto ii = static_cast<std::size_t>(i);
        const S gi = wp.tail.phi_x[ii] * tl.force_x + wp.tail.phi_z[ii] * tl.force_z;
        e.Q[ii] += gi;
        e.aero_power += gi * e.qd()[i];
      }
    }
    for (std::size_t s = 0; s < wp.strips.size(); ++s) {
      const WingStripAirloadOf<S> w =
          wing_strip_airload_of(d.model_, e.airspeed, e.wing_angle_of_attack, s, e.q(), e.qd(), e.gust);
      for (int i = 0; i < d.layout_.wing_modes; ++i) {
        const auto& sd = wp.modes[static_cast<std::size_t>(i)].strips;
        const S gi = sd.phi_x[s] * w.force_x + sd.phi_z[s] * w.force_z + sd.phi_theta[s] * w.pitching_moment;
        e.Q[static_cast<std::size_t>(i)] += gi;
        e.aero_power += gi * e.qd()[i];
      }
    }
  }
};

// Aerodynamic vane on the pylon (eqs. 151-152): its lift on the modes through the vane point's mode data.
struct FeatherStopDynamics::Vane {
  static constexpr Scope scope = Scope::system;
  template <class S>
  void add(const Context<S>& c, Evaluation<S>& e) const {
    const FeatherStopDynamics& d = c.d;
    if (!vane_active(d.model_) || !(d.model_.flight.density > 0.0) || d.layout_.wing_modes == 0) return;
    const auto& vane = d.model_.excitation.vane;
    const VaneLoadOf<S> vl = vane_load_of(d.model_, *e.gust_input, e.conversion_angle, e.airspeed, e.time, e.q(), e.qd(),
                                          e.oscillation);
    for (int j = 0; j < d.layout_.wing_modes; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      const S gf = vane.phi_x[jj] * vl.force[0] + vane.phi_y[jj] * vl.force[1] + vane.phi_z[jj] * vl.force[2];
      e.Q[jj] += gf;
      e.aero_power += gf * e.qd()[j];
    }
  }
};

// Blade modal stiffness and damping (eqs. 47-48), elastic part; flap stops of hinged blades.
struct FeatherStopDynamics::BladeElastic {
  static constexpr Scope scope = Scope::system;
  template <class S>
  void add(const Context<S>& c, Evaluation<S>& e) const {
    const FeatherStopDynamics& d = c.d;
    const int modes = d.modes_;
    if (modes == 0) return;
    const int n = d.layout_.n;
    const S* q = e.q();
    const S* qd = e.qd();
    const BladeModeStiffness& b = e.stiffness != nullptr ? *e.stiffness : d.stiffness_;
    const MatrixXd &K = b.k_blades, &C = b.c_blades;
    for (int i = 0; i < n; ++i) {
      S kq(0.0), cq(0.0);
      for (int j = 0; j < n; ++j) {
        if (K(i, j) != 0.0) kq += K(i, j) * q[j];
        if (C(i, j) != 0.0) cq += C(i, j) * qd[j];
      }
      e.Q[static_cast<std::size_t>(i)] -= kq + cq;
      if constexpr (std::is_same_v<S, double>) e.potential += 0.5 * q[i] * kq;
      e.p_nc -= qd[i] * cq;
    }
    const auto& fs = d.model_.rotor.blade_flap_stops;
    if (!fs.enabled) return;
    const auto& st = d.model_.rotor.stations;
    const auto& bm = d.model_.rotor.blade_modes;
    const std::size_t tip = st.size() - 1;
    const double arm = st[tip].radius - fs.hinge_radius;
    for (int k = 0; k < d.model_.rotor.blade_count; ++k) {
      const MatrixXd& W = d.blade_map_[static_cast<std::size_t>(k)];
      S eta(0.0);
      for (int j = 0; j < modes; ++j) {
        S zeta(0.0);
        for (int l = 0; l < n; ++l)
          if (W(j, l) != 0.0) zeta += W(j, l) * q[l];
        eta += (bm.modes[static_cast<std::size_t>(j)].flap[tip] / arm) * zeta;
      }
      const double ev = value_of(eta);
      S over(0.0);
      if (ev < fs.stops.lower) over = eta - fs.stops.lower;
      else if (ev > fs.stops.upper) over = eta - fs.stops.upper;
      if (value_of(over) == 0.0) continue;
      for (int l = 0; l < n; ++l) {
        S sum(0.0);
        for (int j = 0; j < modes; ++j)
          sum += W(j, l) * (bm.modes[static_cast<std::size_t>(j)].flap[tip] / arm);
        e.Q[static_cast<std::size_t>(l)] -= fs.stops.stiffness * over * sum;
      }
      if constexpr (std::is_same_v<S, double>) e.potential += 0.5 * fs.stops.stiffness * over * over;
    }
  }
};

// Gimbal: hub restraint (eqs. 135-138, potential 1/2 K_a beta_long^2 + 1/2 K_b beta_lat^2), stops
// (eqs. 139-141), damper.
struct FeatherStopDynamics::Gimbal {
  static constexpr Scope scope = Scope::system;
  template <class S>
  void add(const Context<S>& c, Evaluation<S>& e) const {
    const FeatherStopDynamics& d = c.d;
    const CoordinateLayout& L = d.layout_;
    e.spring_torque_psi = S(0.0);
    if (L.a_prime < 0) return;
    const auto& gb = d.model_.rotor.gimbal;
    const int nb = d.model_.rotor.blade_count;
    const S a_p = e.q()[L.a_prime], b_p = e.q()[L.b_prime];
    const S a_pd = e.qd()[L.a_prime], b_pd = e.qd()[L.b_prime];
    const double om = value_of(e.omega);
    const double ka = gb.restraint.k_a(om), kb = gb.restraint.k_b(om);
    const auto tpp = rotor::generic::tip_path_plane_fixed(a_p, b_p, e.psi);
    if constexpr (std::is_same_v<S, double>)
      e.potential += 0.5 * ka * tpp.longitudinal * tpp.longitudinal + 0.5 * kb * tpp.lateral * tpp.lateral;
    e.spring_torque_psi = (ka - kb) * tpp.longitudinal * tpp.lateral;  // -dV/dpsi
    if (e.gimbal_locked) return;
    const auto m = rotor::generic::hub_restraint_moment_rotating(ka, kb, a_p, b_p, e.psi);
    e.Q[static_cast<std::size_t>(L.a_prime)] += -m.y;  // Q_a' = -m_y
    e.Q[static_cast<std::size_t>(L.b_prime)] += m.x;   // Q_b' = m_x
    if (L.psi >= 0) e.Q[static_cast<std::size_t>(L.psi)] += e.spring_torque_psi;
    if (gb.has_stops) {
      const auto s = rotor::generic::flapping_stop_moment(gb.stops, static_cast<std::size_t>(nb), d.cos_k_.data(),
                                                          d.sin_k_.data(), d.precone_, a_p, b_p);
      e.Q[static_cast<std::size_t>(L.a_prime)] += -s.y;  // Q_a' = -m_y = sum cos psi_k M_k (virtual work)
      e.Q[static_cast<std::size_t>(L.b_prime)] += s.x;   // Q_b' = m_x = sum sin psi_k M_k
      if constexpr (std::is_same_v<S, double>)
        for (int k = 0; k < nb; ++k) {
          const double beta = d.precone_ + d.cos_k_[static_cast<std::size_t>(k)] * a_p +
                              d.sin_k_[static_cast<std::size_t>(k)] * b_p;
          double over = 0.0;
          if (beta < gb.stops.lower) over = beta - gb.stops.lower;
          else if (beta > gb.stops.upper) over = beta - gb.stops.upper;
          e.potential += 0.5 * gb.stops.stiffness * over * over;
        }
    }
    if (gb.damping > 0.0) {
      e.Q[static_cast<std::size_t>(L.a_prime)] -= gb.damping * a_pd;
      e.Q[static_cast<std::size_t>(L.b_prime)] -= gb.damping * b_pd;
      e.p_nc -= gb.damping * (a_pd * a_pd + b_pd * b_pd);
    }
  }
};

// Drive train: shaft inertia, engine with governor, brake.
struct FeatherStopDynamics::Drive {
  static constexpr Scope scope = Scope::system;
  template <class S>
  void add(const Context<S>& c, Evaluation<S>& e) const {
    const FeatherStopDynamics& d = c.d;
    const DriveTrain& dt = d.model_.rotor.speed.drive;
    if constexpr (std::is_same_v<S, double>) e.kinetic += 0.5 * dt.shaft_inertia * e.omega * e.omega;
    const int p = d.layout_.psi;
    if (p < 0) return;
    e.Mat(p, p) += dt.shaft_inertia;
    e.drive = engine_torque_of(dt, e.time, e.omega);
    e.Q[static_cast<std::size_t>(p)] += e.drive;
    e.p_nc += e.drive * e.omega;
  }
};

// The subsystems in their order (for_each_subsystem): the excitation (inputs), the blade-station subsystems (run
// per blade and station, in this order: the interference before the blade aero that uses it), then the
// rest. The order fixes the summation order of M and Q.
template <FeatherStopDynamics::Scope scope, class F>
void FeatherStopDynamics::for_each_subsystem(F&& f) {
  using Subsystems = std::tuple<Excitation, BladeInertia, WingInterference, BladeAero, WingModes, WingAero, Vane,
                                BladeElastic, Gimbal, Drive>;
  std::apply([&](const auto&... s) {
    const auto one = [&](const auto& sub) {
      if constexpr (std::decay_t<decltype(sub)>::scope == scope) f(sub);
    };
    (one(s), ...);
  }, Subsystems{});
}

// The blade loop: per blade the shared kinematics, per station the blade-station subsystems, then
// M += L_k' M_u L_k and Q += L_k' f_u over the nonzeros of L_k.
template <class S>
void FeatherStopDynamics::blade_terms(Evaluation<S>& e) const {
  const Rotor& rotor = model_.rotor;
  const auto& st = rotor.stations;
  const int n = layout_.n, nu = local_;
  const bool aero_on = model_.flight.density > 0.0 && rotor.airfoils != nullptr && e.blade_aero;
  // The blade's own coordinates' jets sized for the usual few blade modes, or for the most.
  constexpr int kFew = 8, kMost = kMaxLocalCoordinates - kPsiK;
  BladeKinematics<S>& b = e.blade;
  const Context<S> c{*this, &b};
  for (auto& v : e.S_hub) v = S(0.0);
  for (auto& v : e.H_hub) v = S(0.0);
  for (auto& v : e.f_hub) v = S(0.0);
  for (int k = 0; k < rotor.blade_count; ++k) {
    if (local_ - kPsiK <= kFew) b.template begin_blade<kFew>(*this, k, e);
    else b.template begin_blade<kMost>(*this, k, e);
    S* Mu = e.M_u.data() + static_cast<std::size_t>(k * nu * nu);
    S* fu = e.f_u.data() + static_cast<std::size_t>(k * nu);
    for (int i = 0; i < nu * nu; ++i) Mu[i] = S(0.0);
    for (int i = 0; i < nu; ++i) fu[i] = S(0.0);
    // The blade inertia's sums for the translations' rows: sum m j_c (rotating components) per column,
    // sum f, sum m; and its point rows so far (double evaluations).
    for (auto& v : e.sJ) v = S(0.0);
    for (auto& v : e.f_sum) v = S(0.0);
    e.m_sum = 0.0;
    e.mass_sums = {};
    std::size_t next_point = 0;
    for (std::size_t i = 0; i < st.size(); ++i) {
      b.points_begin = next_point;
      while (next_point < points_.size() && points_[next_point].station == i) ++next_point;
      b.points_end = next_point;
      b.has_strip = aero_on && st[i].width > 0.0;
      if (b.points_begin == b.points_end && !b.has_strip) continue;
      b.begin_station(*this, i, e);
      if (b.has_strip) b.strip = b.point(st[i].ac_offset, b.J_strip.data());
      for_each_subsystem<Scope::blade_station>([&](const auto& sub) { sub.add(c, e); });
    }
    for_each_subsystem<Scope::blade_station>([&](const auto& sub) { sub.end_blade(c, e); });
    // Symmetrize M_u, then M += L_k' M_u L_k and Q += L_k' f_u.
    for (int i = 0; i < nu; ++i)
      for (int j = i + 1; j < nu; ++j) Mu[i * nu + j] = Mu[j * nu + i];
    // Over the nonzeros of L_k (a few per row: the mode data, the multiblade weights), so the products skip
    // its structural zeros. With L_k = [P; B_k] (P the rows < kCommonRows, every blade's) and M_u in blocks
    // H, C (rows < kCommonRows) and D: L_k' M_u L_k = P' (H P + C B_k) + B_k' (C' P + D B_k). Per blade
    // T = rows kCommonRows.. of M_u L_k (by columns: M_u symmetric, so column m is row m and each nonzero
    // adds a contiguous row), C B_k into S_hub and H into H_hub; after the blades S_hub += H_hub P once and
    // M += P' S_hub: the lower triangle only (mirrored at the end).
    constexpr int hc = kCommonRows;
    const int nt = nu - hc;
    const int lock = e.gimbal_locked ? 1 : 0;
    S* __restrict T = e.T.data();  // T(l, j) at T[j * nt + l - hc]
    S* __restrict Sh = e.S_hub.data();  // S_hub(l, j) at Sh[j * hc + l]
    for (int i = 0; i < nt * n; ++i) T[i] = S(0.0);
    for (int l = 0; l < hc; ++l) {
      for (int m = 0; m < hc; ++m) e.H_hub[static_cast<std::size_t>(l * hc + m)] += Mu[l * nu + m];
      e.f_hub[static_cast<std::size_t>(l)] += fu[l];
    }
    for (const auto& [m, j, w] : e.common_nonzeros[lock]) {
      const S* __restrict Mum = Mu + m * nu + hc;
      S* __restrict Tj = T + j * nt;
      for (int l = 0; l < nt; ++l) Tj[l] += Mum[l] * w;
    }
    const auto& own = e.blade_nonzeros[lock][static_cast<std::size_t>(k)];
    for (const auto& [m, j, w] : own) {
      const S* __restrict Mum = Mu + m * nu;
      S* __restrict Tj = T + j * nt;
      S* __restrict Shj = Sh + j * hc;
      for (int l = 0; l < hc; ++l) Shj[l] += Mum[l] * w;
      for (int l = 0; l < nt; ++l) Tj[l] += Mum[hc + l] * w;
    }
    for (const auto& [l, i, a] : own) {
      S* __restrict Mi = e.M.data() + static_cast<std::size_t>(i * n);
      const S* __restrict Tl = T + l - hc;
      for (int j = 0; j <= i; ++j) Mi[j] += a * Tl[j * nt];
      e.Q[static_cast<std::size_t>(i)] += a * fu[l];
    }
    if constexpr (std::is_same_v<S, double>)
      if (e.want_outputs) e.frames.push_back(b.Av);
  }
  // The common rows' part, once: S_hub += H_hub P (H_hub symmetric), M += P' S_hub, Q += P' f_hub.
  constexpr int hc = kCommonRows;
  const int lock = e.gimbal_locked ? 1 : 0;
  for (const auto& [m, j, w] : e.common_nonzeros[lock]) {
    const S* __restrict Hm = e.H_hub.data() + m * hc;
    S* __restrict Shj = e.S_hub.data() + j * hc;
    for (int l = 0; l < hc; ++l) Shj[l] += Hm[l] * w;
  }
  for (const auto& [l, i, a] : e.common_nonzeros[lock]) {
    S* __restrict Mi = e.M.data() + static_cast<std::size_t>(i * n);
    const S* __restrict Sl = e.S_hub.data() + l;
    for (int j = 0; j <= i; ++j) Mi[j] += a * Sl[j * hc];
    e.Q[static_cast<std::size_t>(i)] += a * e.f_hub[static_cast<std::size_t>(l)];
  }
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) e.Mat(i, j) = e.Mat(j, i);
}

// ------------------------------------------------------------------------------------- evaluation

template <class S>
void FeatherStopDynamics::evaluate(double t, const S* x, bool gimbal_locked, Evaluation<S>& e, bool want_outputs,
                                   double collective_rate_override) const {
  const CoordinateLayout& L = layout_;
  const Rotor& rotor = model_.rotor;
  const int n = L.n;
  for (int i = 0; i < L.state_size; ++i) e.x[static_cast<std::size_t>(i)] = x[i];
  if (gimbal_locked && L.a_prime >= 0) {
    e.qd()[L.a_prime] = S(0.0);
    e.qd()[L.b_prime] = S(0.0);
  }
  if (e.rigid_held)
    for (int i = 0; i < L.wing_modes; ++i)
      if (model_.wing_pylon.modes[static_cast<std::size_t>(i)].rigid_body) e.qd()[i] = S(0.0);
  for (auto& v : e.M) v = S(0.0);
  for (auto& v : e.Q) v = S(0.0);
  if constexpr (std::is_same_v<S, double>) {
    e.aero_loads.clear();
    e.aero_blade.clear();
    e.aero_station.clear();
    e.frames.clear();
  }
  e.kinetic = e.potential = e.p_nc = e.aero_power = e.thrust = e.torque = e.drive = S(0.0);
  e.time = t;
  if (L.psi >= 0) {
    e.psi = x[L.psi];
    e.omega = x[n + L.psi];
    e.omega_dot = S(0.0);
  } else if (!std::isnan(e.rotor_speed)) {  // the workspace's constant speed: a constant schedule's motion
    e.psi = S(e.rotor_speed * t);
    e.omega = S(e.rotor_speed);
    e.omega_dot = S(0.0);
  } else {
    const RotorMotion m = rotor_motion(t, Eigen::VectorXd());
    e.psi = S(m.psi);
    e.omega = S(m.omega);
    e.omega_dot = S(m.omega_dot);
  }
  if (!std::isnan(e.fixed_collective)) {
    e.collective = e.fixed_collective;
    e.collective_rate = std::isnan(collective_rate_override) ? 0.0 : collective_rate_override;
  } else {
    e.collective = rotor.controls.collective.value(t);
    if (e.collective_offset != 0.0) e.collective += e.collective_offset;
    e.collective_rate = std::isnan(collective_rate_override) ? rotor.controls.collective.rate(t)
                                                             : collective_rate_override;
  }
  e.inflow = L.inflow >= 0 ? x[L.inflow] : S(0.0);
  // The subsystems in their fixed order (for_each_subsystem), each adding to M and Q - bias (and to the
  // energies and powers) through one signature.
  e.gimbal_locked = gimbal_locked;
  e.want_outputs = want_outputs;
  const Context<S> c{*this, nullptr};
  for_each_subsystem<Scope::inputs>([&](const auto& sub) { sub.add(c, e); });
  blade_terms(e);  // blade inertia, wing interference, blade aero: per blade and station
  for_each_subsystem<Scope::system>([&](const auto& sub) { sub.add(c, e); });
  e.p_nc += e.aero_power;
}

// Solves M q_ddot = Q - bias on the free coordinates and forms x_dot (rates, accelerations, induced
// velocity, work). For duals the factorization is of the value; each direction's derivative is
// M^-1 (dQ - dM q_ddot).
template <class S>
bool FeatherStopDynamics::finish(double t, const S* x, bool gimbal_locked, Evaluation<S>& e, DynamicsWorkspace& ws,
                                 S* x_dot) const {
  const CoordinateLayout& L = layout_;
  const int n = L.n;
  auto& w = *ws.impl;
  const int lock = gimbal_locked ? 1 : 0;
  const int slot = w.free_slot(gimbal_locked);
  const std::vector<int>& free = w.free[slot];
  const auto nf = static_cast<int>(free.size());
  MatrixXd& Mf = w.Mf[slot];
  for (int i = 0; i < nf; ++i)
    for (int j = 0; j < nf; ++j) Mf(i, j) = value_of(e.Mat(free[static_cast<std::size_t>(i)], free[static_cast<std::size_t>(j)]));
  for (auto& v : e.qdd) v = S(0.0);
  if (nf > 0) {
    auto& ldlt = *w.ldlt[slot];
    double* chol = w.chol[slot].data();
    const bool use_chol = mass_cholesky_factor(Mf, chol, nf);
    if (!use_chol) ldlt.compute(Mf);
    VectorXd& b = w.bf[slot];
    VectorXd& sol = w.sol[slot];
    const auto solve = [&] {  // sol = Mf^-1 b
      if (use_chol) {
        sol = b;
        mass_cholesky_solve(chol, nf, sol.data());
      } else {
        sol = ldlt.solve(b);
      }
    };
    for (int i = 0; i < nf; ++i) b(i) = value_of(e.Q[static_cast<std::size_t>(free[static_cast<std::size_t>(i)])]);
    solve();
    for (int i = 0; i < nf; ++i) e.qdd[static_cast<std::size_t>(free[static_cast<std::size_t>(i)])] = S(sol(i));
    if constexpr (!std::is_same_v<S, double>) {
      for (int d = 0; d < kJacobianDirections; ++d) {
        for (int i = 0; i < nf; ++i) {
          const int fi = free[static_cast<std::size_t>(i)];
          double r = e.Q[static_cast<std::size_t>(fi)].d[static_cast<std::size_t>(d)];
          for (int j = 0; j < nf; ++j) {
            const int fj = free[static_cast<std::size_t>(j)];
            r -= e.Mat(fi, fj).d[static_cast<std::size_t>(d)] * e.qdd[static_cast<std::size_t>(fj)].v;
          }
          b(i) = r;
        }
        solve();
        for (int i = 0; i < nf; ++i) e.qdd[static_cast<std::size_t>(free[static_cast<std::size_t>(i)])].d[static_cast<std::size_t>(d)] = sol(i);
      }
    }
  }
  for (int i = 0; i < L.state_size; ++i) x_dot[i] = S(0.0);
  for (int i = 0; i < n; ++i) {
    x_dot[i] = x[n + i];
    x_dot[n + i] = e.qdd[static_cast<std::size_t>(i)];
  }
  if (gimbal_locked && L.a_prime >= 0) {
    x_dot[L.a_prime] = x_dot[L.b_prime] = S(0.0);
    x_dot[n + L.a_prime] = x_dot[n + L.b_prime] = S(0.0);
  }
  if (w.rigid_held)
    for (const int i : w.rigid) x_dot[i] = x_dot[n + i] = S(0.0);
  // Induced velocity (uniform momentum inflow).
  if (L.inflow >= 0) {
    // Free-stream velocity through the disk along -e3 (the direction of the induced flow): (-U E1).(-e3).
    const auto pf = kin::pylon_frame(e.conversion_angle, 0.0);
    double axial = e.airspeed * pf[2];  // e3 . E1 (row-major)
    if (gust_active(*e.gust_input))
      axial -= gust_velocity(*e.gust_input, t, e.airspeed).dot(Vector3d(pf[2], pf[5], pf[8]));  // eq. 142
    x_dot[L.inflow] = induced_velocity_rate_of(model_, e.inflow, e.thrust, axial);
  }

  // Power of the prescribed motions: the generalized constraint force along the prescribed local
  // coordinates (psi_k when the speed is prescribed, the collective) times their rates.
  S prescribed_power(0.0), holding_torque(0.0), collective_force(0.0);
  const int nu = local_;
  for (int k = 0; k < model_.rotor.blade_count; ++k) {
    // u_ddot = L_k q_ddot over the nonzeros of L_k (row by row, coordinates ascending: the dense sums).
    for (int c = 0; c < nu; ++c) e.udd[static_cast<std::size_t>(c)] = S(0.0);
    for (const auto& [c, j, lw] : e.map_nonzeros[lock][static_cast<std::size_t>(k)])
      e.udd[static_cast<std::size_t>(c)] += lw * e.qdd[static_cast<std::size_t>(j)];
    const S* Mu = e.M_u.data() + static_cast<std::size_t>(k * nu * nu);
    const S* fu = e.f_u.data() + static_cast<std::size_t>(k * nu);
    auto r_of = [&](int c) {
      S r = -fu[c];
      for (int j = 0; j < nu; ++j) r += Mu[c * nu + j] * e.udd[static_cast<std::size_t>(j)];
      return r;
    };
    if (L.psi < 0) holding_torque += r_of(kPsiK);
    const S rc = r_of(kCollective);
    collective_force += rc;
    // The swept cyclic is prescribed pitch too: its constraint force is the collective's, per blade.
    if (e.cyclic_active) prescribed_power += rc * e.cyclic_pitch_rate[static_cast<std::size_t>(k)];
  }
  if (L.psi < 0) {
    holding_torque += model_.rotor.speed.drive.shaft_inertia * e.omega_dot - e.spring_torque_psi;
    prescribed_power += holding_torque * e.omega;
  }
  prescribed_power += collective_force * e.collective_rate;
  x_dot[L.work] = e.p_nc + prescribed_power;
  if constexpr (std::is_same_v<S, double>) {
    e.prescribed_power = prescribed_power;  // handed to the outputs
    e.holding_torque = holding_torque;
  }
  bool finite = true;
  for (int i = 0; i < L.state_size; ++i) {
    finite = finite && std::isfinite(value_of(x_dot[i]));
    if constexpr (!std::is_same_v<S, double>)
      for (double d : x_dot[i].d) finite = finite && std::isfinite(d);
  }
  return finite;
}

bool FeatherStopDynamics::rhs(double t, const double* x, bool gimbal_locked, double* x_dot, DynamicsWorkspace& ws,
                              DynamicsOutputs* out) const {
  Evaluation<double>& e = ws.impl->value;
  ws.impl->parameters(e);
  evaluate(t, x, gimbal_locked, e, out != nullptr, std::nan(""));
  bool finite = finish(t, x, gimbal_locked, e, ws, x_dot);
  if (out) {
    fill_outputs(x, e, e.prescribed_power, e.holding_torque, *out);
    finite = finite && out->hub_force.allFinite() && out->hub_moment.allFinite();
  }
  return finite;
}

bool FeatherStopDynamics::rhs(double t, const VectorXd& x, bool gimbal_locked, VectorXd& x_dot,
                              DynamicsOutputs* out) const {
  DynamicsWorkspace ws(*this);
  x_dot.resize(layout_.state_size);
  return rhs(t, x.data(), gimbal_locked, x_dot.data(), ws, out);
}

bool FeatherStopDynamics::jacobian(double t, const double* x, bool gimbal_locked, double* J, DynamicsWorkspace& ws) const {
  const int N = layout_.state_size, work = layout_.work;
  const auto idx = [N](int col, int row) { return static_cast<std::size_t>(col) * static_cast<std::size_t>(N) + static_cast<std::size_t>(row); };
  auto& w = *ws.impl;
  Evaluation<JacobianDual>& e = w.dual;
  ws.impl->parameters(e);
  std::vector<JacobianDual>& xs = e.x_seed;
  // The work state feeds nothing back (only its own rate is written): its column is zero and not seeded.
  for (int i = 0; i < N; ++i) J[idx(work, i)] = 0.0;
  bool finite = true;
  int next = 0;  // the next state to seed
  while (next < N) {
    std::array<int, kJacobianDirections> seeded{};
    int nd = 0;
    for (int i = 0; i < N; ++i) xs[static_cast<std::size_t>(i)] = JacobianDual(x[i]);
    for (; nd < kJacobianDirections && next < N; ++next)
      if (next != work) {
        xs[static_cast<std::size_t>(next)].d[static_cast<std::size_t>(nd)] = 1.0;
        seeded[static_cast<std::size_t>(nd++)] = next;
      }
    if (nd == 0) break;
    evaluate(t, xs.data(), gimbal_locked, e, false, std::nan(""));
    finite = finish(t, xs.data(), gimbal_locked, e, ws, w.x_dot_dual.data()) && finite;
    for (int d = 0; d < nd; ++d)
      for (int i = 0; i < N; ++i)
        J[idx(seeded[static_cast<std::size_t>(d)], i)] = w.x_dot_dual[static_cast<std::size_t>(i)].d[static_cast<std::size_t>(d)];
  }
  return finite;
}

MatrixXd FeatherStopDynamics::jacobian(double t, const VectorXd& x, bool gimbal_locked) const {
  DynamicsWorkspace ws(*this);
  MatrixXd J(layout_.state_size, layout_.state_size);
  (void)jacobian(t, x.data(), gimbal_locked, J.data(), ws);
  return J;
}

void FeatherStopDynamics::state_outputs(double t, const double* xp, DynamicsOutputs& o) const {
  const CoordinateLayout& Lay = layout_;
  if (Lay.psi >= 0) {
    o.azimuth = xp[Lay.psi];
    o.rotor_speed = xp[Lay.n + Lay.psi];
  } else {
    const RotorMotion m = rotor_motion(t, VectorXd());
    o.azimuth = m.psi;
    o.rotor_speed = m.omega;
  }
  o.collective = model_.rotor.controls.collective.value(t);
  blade_outputs(xp, o);
}

void FeatherStopDynamics::state_outputs(double t, const double* xp, DynamicsOutputs& o, const DynamicsWorkspace& ws) const {
  if (layout_.psi >= 0 || std::isnan(ws.impl->rotor_speed)) {
    state_outputs(t, xp, o);
  } else {
    const RotorMotion m = rotor_motion(t, VectorXd(), ws);
    o.azimuth = m.psi;
    o.rotor_speed = m.omega;
    blade_outputs(xp, o);
  }
  o.collective = ws.collective(t);
}

void FeatherStopDynamics::blade_outputs(const double* xp, DynamicsOutputs& o) const {
  const CoordinateLayout& Lay = layout_;
  const int n = Lay.n;
  const Eigen::Map<const VectorXd> q(xp, n);
  const Rotor& rotor = model_.rotor;
  const int nb = rotor.blade_count;
  const double a_p = Lay.a_prime >= 0 ? q(Lay.a_prime) : 0.0, b_p = Lay.b_prime >= 0 ? q(Lay.b_prime) : 0.0;
  const auto& st = rotor.stations;
  const std::size_t tip = st.size() - 1;
  const double span = st[tip].radius - st.front().radius;
  o.blade_flap.assign(static_cast<std::size_t>(nb), 0.0);
  o.blade_lag.assign(static_cast<std::size_t>(nb), 0.0);
  o.blade_pitch_deflection.assign(static_cast<std::size_t>(nb), 0.0);
  for (int k = 0; k < nb; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    double beta = precone_ + cos_k_[kk] * a_p + sin_k_[kk] * b_p;
    double lag = 0.0, tmax = 0.0;
    if (modes_ > 0) {
      const VectorXd zeta = blade_map_[kk] * q;
      double eta_tip = 0.0, xi_tip = 0.0;
      for (int j = 0; j < modes_; ++j) {
        const auto& m = rotor.blade_modes.modes[static_cast<std::size_t>(j)];
        eta_tip += (m.flap[tip] - m.flap.front()) * zeta(j);
        xi_tip += (m.lag[tip] - m.lag.front()) * zeta(j);
      }
      beta += eta_tip / span;
      lag = xi_tip / span;
      for (std::size_t i = 0; i < st.size(); ++i) {
        double tf = 0.0;
        for (int j = 0; j < modes_; ++j) tf += rotor.blade_modes.modes[static_cast<std::size_t>(j)].torsion[i] * zeta(j);
        if (std::abs(tf) > std::abs(tmax)) tmax = tf;
      }
    }
    o.blade_flap[kk] = beta;
    o.blade_lag[kk] = lag;
    o.blade_pitch_deflection[kk] = tmax;
  }
  if (Lay.a_prime >= 0) {
    const auto tpp = rotor::tip_path_plane_fixed(a_p, b_p, o.azimuth);
    o.tpp_longitudinal = tpp.longitudinal;
    o.tpp_lateral = tpp.lateral;
  }
}

void FeatherStopDynamics::fill_outputs(const double* xp, const Evaluation<double>& e, double prescribed_power,
                                       double holding_torque, DynamicsOutputs& o) const {
  const CoordinateLayout& Lay = layout_;
  const int n = Lay.n, nu = local_;
  const Eigen::Map<const VectorXd> q(xp, n);
  const Rotor& rotor = model_.rotor;
  o.azimuth = e.psi;  // the evaluation's motion and collective (the workspace's parameters)
  o.rotor_speed = e.omega;
  o.collective = e.collective;
  blade_outputs(xp, o);
  o.q_ddot = Eigen::Map<const VectorXd>(e.qdd.data(), n);
  const VectorXd& qdd = o.q_ddot;
  o.rotor_acceleration = Lay.psi >= 0 ? qdd(Lay.psi) : e.omega_dot;
  o.kinetic_energy = e.kinetic;
  o.potential_energy = e.potential;
  o.nonconservative_power = e.p_nc;
  o.prescribed_power = prescribed_power;
  o.drive_torque = Lay.psi >= 0 ? e.drive : holding_torque;
  o.thrust = e.thrust;
  o.torque = e.torque;
  o.power = e.torque * e.omega;
  const double a_p = Lay.a_prime >= 0 ? q(Lay.a_prime) : 0.0;
  const auto& st = rotor.stations;
  // Hub loads (TFF, TFM of eqs. 82-88): applied minus inertia of every blade point, about the hub centre,
  // in pylon axes. Blade 1 root loads by force summation in its rotating axes at the innermost station.
  Vector3d F = Vector3d::Zero(), Mh = Vector3d::Zero(), F1 = Vector3d::Zero(), M1 = Vector3d::Zero();
  Vector3d hub_centre = Vector3d::Zero(), root = Vector3d::Zero();
  Eigen::Matrix3d blade1_axes = Eigen::Matrix3d::Identity();
  if (!e.frames.empty()) {
    const auto& A = e.frames.front();
    double ca[3] = {0, 0, 0};
    for (int i = 0; i < Lay.wing_modes; ++i) {
      const auto& d = model_.wing_pylon.modes[static_cast<std::size_t>(i)].ca;
      ca[0] += d.phi_x * q(i);
      ca[1] += d.phi_y * q(i);
      ca[2] += d.phi_z * q(i);
    }
    const Vector3d e3(A[2], A[5], A[8]), e5(A[0], A[3], A[6]), e6(A[1], A[4], A[7]);
    hub_centre = Vector3d(ca[0], ca[1], ca[2]) + rotor.mast_length * e3;
    const double beta1 = precone_ + a_p;
    const Vector3d e7 = std::cos(beta1) * e5 + std::sin(beta1) * e3, e8 = -std::sin(beta1) * e5 + std::cos(beta1) * e3;
    blade1_axes.col(0) = e7;
    blade1_axes.col(1) = e6;
    blade1_axes.col(2) = e8;
    root = hub_centre + st.front().radius * e7;
  }
  std::array<double, kMaxLocalCoordinates> udd{};
  int udd_blade = -1;  // the points come blade by blade: u_ddot = L_k q_ddot once per blade
  std::size_t station = e.points.size() == 0 ? 0 : e.points.front().station + 1;
  double a0[3] = {0, 0, 0}, a1[3] = {0, 0, 0};  // the station's J0 u_ddot + acc0, J1 u_ddot + acc1 (rotating)
  const kin::Mat3<double>* A = nullptr;
  for (std::size_t pi = 0; pi < e.points.size(); ++pi) {
    const auto& p = e.points[pi];
    if (p.blade != udd_blade) {
      udd_blade = p.blade;
      const std::vector<double>& Lk = local_map_rows_[0][static_cast<std::size_t>(p.blade)];
      for (int c = 0; c < nu; ++c) {
        double a = 0.0;
        for (int j = 0; j < n; ++j) a += Lk[static_cast<std::size_t>(c * n + j)] * qdd(j);
        udd[static_cast<std::size_t>(c)] = a;
      }
      A = &e.frames[static_cast<std::size_t>(p.blade)];
    }
    if (p.station != station) {
      station = p.station;
      const auto& so = e.stations_out[station];
      for (int a = 0; a < 3; ++a) {
        double s0 = so.acc0[a], s1 = so.acc1[a];
        for (int cc = kThetaP; cc < nu; ++cc) {
          s0 += so.J0[static_cast<std::size_t>(a * nu + cc)] * udd[static_cast<std::size_t>(cc)];
          s1 += so.J1[static_cast<std::size_t>(a * nu + cc)] * udd[static_cast<std::size_t>(cc)];
        }
        a0[a] = s0;
        a1[a] = s1;
      }
    }
    const double ar[3] = {a0[0] + p.y * a1[0], a0[1] + p.y * a1[1], a0[2] + p.y * a1[2]};
    const auto& Am = *A;
    const Vector3d acc(udd[0] + (Am[0] * ar[0] + Am[1] * ar[1] + Am[2] * ar[2]),
                       udd[1] + (Am[3] * ar[0] + Am[4] * ar[1] + Am[5] * ar[2]),
                       udd[2] + (Am[6] * ar[0] + Am[7] * ar[1] + Am[8] * ar[2]));
    e.point_acc[pi] = acc;
    const Vector3d f = p.force - p.mass * acc;
    F += f;
    Mh += (p.R - hub_centre).cross(f);
    if (p.blade == 0) {
      F1 += f;
      M1 += (p.R - root).cross(f);
    }
  }
  for (std::size_t s = 0; s < e.aero_loads.size(); ++s) {
    const auto& [R, f] = e.aero_loads[s];
    F += f;
    Mh += (R - hub_centre).cross(f);
    if (e.aero_blade[s] == 0) {
      F1 += f;
      M1 += (R - root).cross(f);
    }
  }
  double theta_p = e.conversion_angle, psi_p = 0.0;
  for (int i = 0; i < Lay.wing_modes; ++i) {
    theta_p += model_.wing_pylon.modes[static_cast<std::size_t>(i)].ca.phi_theta * q(i);
    psi_p += model_.wing_pylon.modes[static_cast<std::size_t>(i)].ca.phi_psi * q(i);
  }
  const auto P = kin::pylon_frame(theta_p, psi_p);
  Eigen::Matrix3d Pm;
  Pm << P[0], P[1], P[2], P[3], P[4], P[5], P[6], P[7], P[8];
  o.hub_force = Pm.transpose() * F;
  o.hub_moment = Pm.transpose() * Mh;
  const Vector3d m1 = blade1_axes.transpose() * M1, f1 = blade1_axes.transpose() * F1;
  o.blade1_root = Eigen::Vector4d(-m1(1), -m1(2), m1(0), f1(0));  // flap about -e6, lag about -e8, torsion about e7
  station_loads(q, e, hub_centre, o);
}

// Bending at Rotor::load_station_radius of every blade: the moment of the loads of the points and strips outboard
// of the cut about the cut's point on the feathering axis, in the blade's precone-and-flap axes (blade1_root's).
void FeatherStopDynamics::station_loads(const Eigen::Ref<const VectorXd>& q, const Evaluation<double>& e,
                                        const Vector3d& hub_centre, DynamicsOutputs& o) const {
  const Rotor& rotor = model_.rotor;
  o.station_flap.clear();
  o.station_lag.clear();
  if (rotor.load_station_radius < 0.0 || e.frames.empty()) return;
  const int nb = rotor.blade_count;
  const double a_p = layout_.a_prime >= 0 ? q(layout_.a_prime) : 0.0, b_p = layout_.b_prime >= 0 ? q(layout_.b_prime) : 0.0;
  const double rc = rotor.load_station_radius;
  std::vector<Vector3d> cut(static_cast<std::size_t>(nb)), M(static_cast<std::size_t>(nb), Vector3d::Zero());
  std::vector<Eigen::Matrix3d> axes(static_cast<std::size_t>(nb));
  for (int k = 0; k < nb; ++k) {
    const auto& A = e.frames[static_cast<std::size_t>(k)];
    const Vector3d e3(A[2], A[5], A[8]), e5(A[0], A[3], A[6]), e6(A[1], A[4], A[7]);
    const double pk = 2.0 * kPi * k / nb;  // blade k's place on the hub (the gimbal's weights, eqs. 41-43)
    const double beta = precone_ + a_p * std::cos(pk) + b_p * std::sin(pk);
    const Vector3d e7 = std::cos(beta) * e5 + std::sin(beta) * e3, e8 = -std::sin(beta) * e5 + std::cos(beta) * e3;
    axes[static_cast<std::size_t>(k)].col(0) = e7;
    axes[static_cast<std::size_t>(k)].col(1) = e6;
    axes[static_cast<std::size_t>(k)].col(2) = e8;
    cut[static_cast<std::size_t>(k)] = hub_centre + rc * e7;
  }
  const auto& st = rotor.stations;
  const std::size_t np = points_.size();
  for (std::size_t i = 0; i < e.points.size(); ++i) {
    const auto& p = e.points[i];
    if (!(st[points_[i % np].station].radius > rc)) continue;
    const Vector3d& acc = e.point_acc[i];  // as fill_outputs formed it
    const auto kb = static_cast<std::size_t>(p.blade);
    M[kb] += (p.R - cut[kb]).cross(Vector3d(p.force - p.mass * acc));
  }
  for (std::size_t s = 0; s < e.aero_loads.size(); ++s) {
    if (!(st[e.aero_station[s]].radius > rc)) continue;
    const auto kb = static_cast<std::size_t>(e.aero_blade[s]);
    M[kb] += (e.aero_loads[s].first - cut[kb]).cross(e.aero_loads[s].second);
  }
  for (int k = 0; k < nb; ++k) {
    const Vector3d m = axes[static_cast<std::size_t>(k)].transpose() * M[static_cast<std::size_t>(k)];
    o.station_flap.push_back(-m(1));  // about -e6, as blade1_root
    o.station_lag.push_back(-m(2));   // about -e8
  }
}

VectorXd FeatherStopDynamics::collective_corner(double t, const VectorXd& x, double rate_before, double rate_after,
                                                bool gimbal_locked, DynamicsWorkspace& ws) const {
  const CoordinateLayout& L = layout_;
  Evaluation<double>& e = ws.impl->value;
  ws.impl->parameters(e);
  evaluate(t, x.data(), gimbal_locked, e, false, rate_before);
  VectorXd b = VectorXd::Zero(L.n);  // d p / d theta_c_dot
  const int nu = local_;
  for (int k = 0; k < model_.rotor.blade_count; ++k) {
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Mu(
        e.M_u.data() + static_cast<std::size_t>(k * nu * nu), nu, nu);
    b += local_map(k, gimbal_locked).transpose() * Mu.col(kCollective);
  }
  const auto& free = ws.impl->free[ws.impl->free_slot(gimbal_locked)];
  const auto nf = static_cast<Eigen::Index>(free.size());
  MatrixXd Mf(nf, nf);
  VectorXd bf(nf);
  for (Eigen::Index i = 0; i < nf; ++i) {
    bf(i) = b(free[static_cast<std::size_t>(i)]);
    for (Eigen::Index j = 0; j < nf; ++j) Mf(i, j) = e.Mat(free[static_cast<std::size_t>(i)], free[static_cast<std::size_t>(j)]);
  }
  VectorXd y = x;
  if (nf > 0) {
    const VectorXd dq = -Eigen::LDLT<MatrixXd>(Mf).solve(bf) * (rate_after - rate_before);
    for (Eigen::Index i = 0; i < nf; ++i) y(L.n + free[static_cast<std::size_t>(i)]) += dq(i);
  }
  return y;
}

double FeatherStopDynamics::kinetic_energy(double t, const VectorXd& x, double collective_rate, bool gimbal_locked,
                                           DynamicsWorkspace& ws) const {
  ws.impl->parameters(ws.impl->value);
  evaluate(t, x.data(), gimbal_locked, ws.impl->value, false, collective_rate);
  return ws.impl->value.kinetic;
}

Eigen::MatrixXd FeatherStopDynamics::mass_matrix(double t, const VectorXd& x) const {
  DynamicsWorkspace ws(*this);
  return mass_matrix(t, x, ws);
}

Eigen::MatrixXd FeatherStopDynamics::mass_matrix(double t, const VectorXd& x, DynamicsWorkspace& ws) const {
  Evaluation<double>& e = ws.impl->value;
  ws.impl->parameters(e);
  evaluate(t, x.data(), false, e, false, std::nan(""));
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(e.M.data(), layout_.n,
                                                                                                 layout_.n);
}

Summary FeatherStopDynamics::runaway(const VectorXd& x, double t, double limit) const {
  const CoordinateLayout& L = layout_;
  for (int i = 0; i < L.state_size; ++i)
    if (!std::isfinite(x(i))) {
      const std::string name = i < L.n ? L.names[static_cast<std::size_t>(i)]
                               : i < 2 * L.n ? L.names[static_cast<std::size_t>(i - L.n)] + "_rate"
                                             : (i == L.inflow ? "induced_velocity" : "work");
      return {Status::not_finite, name + " is not finite at t = " + std::to_string(t) + " s", {}};
    }
  VectorXd xd;
  DynamicsOutputs o;
  (void)rhs(t, x, false, xd, &o);
  return runaway(x, o, t, limit);
}

Summary FeatherStopDynamics::runaway(const VectorXd& x, const DynamicsOutputs& o, double t, double limit) const {
  const CoordinateLayout& L = layout_;
  for (int i = 0; i < L.state_size; ++i)
    if (!std::isfinite(x(i))) return runaway(x, t, limit);
  // The message is built only for an angle over the limit (this runs at every sample).
  auto over = [&](double v, const std::string& what) -> Summary {
    return {Status::runaway, what + " = " + std::to_string(v) + " rad exceeds the runaway limit " +
                                 std::to_string(limit) + " rad at t = " + std::to_string(t) + " s", {}};
  };
  for (std::size_t k = 0; k < o.blade_flap.size(); ++k) {
    const double v[3] = {o.blade_flap[k], o.blade_lag[k], o.blade_pitch_deflection[k]};
    static constexpr const char* kWhat[3] = {" flap angle", " lag angle", " elastic pitch"};
    for (int i = 0; i < 3; ++i)
      if (std::abs(v[i]) > limit) return over(v[i], "blade" + std::to_string(k + 1) + kWhat[i]);
  }
  double tp = 0.0, pp = 0.0;
  for (int i = 0; i < L.wing_modes; ++i) {
    tp += model_.wing_pylon.modes[static_cast<std::size_t>(i)].ca.phi_theta * x(i);
    pp += model_.wing_pylon.modes[static_cast<std::size_t>(i)].ca.phi_psi * x(i);
  }
  if (std::abs(tp) > limit) return over(tp, "pylon pitch deflection");
  if (std::abs(pp) > limit) return over(pp, "pylon yaw deflection");
  return {};
}

}  // namespace ff::featherstop
