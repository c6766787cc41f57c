// Myklestad transfer-matrix modal solver for a rotating, pretwisted blade (flap, lag, torsion coupled).
#include "structure/myklestad.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "core/diagnostics.hpp"

namespace ff::structure {
namespace {

using Mat10 = Eigen::Matrix<double, 10, 10>;
using Mat10x5 = Eigen::Matrix<double, 10, 5>;
using Mat5 = Eigen::Matrix<double, 5, 5>;
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Vec10 = Eigen::Matrix<double, 10, 1>;

// State at a cut, per bending plane: deflection, slope, bending moment M = EI w'' and transverse force
// Q = M' - T w' (the continuous equations are Q' = p, M' = Q + T w'); then pitch phi and torque GJ phi'.
enum StateIndex : int { kW = 0, kSlopeW, kMomentW, kShearW, kV, kSlopeV, kMomentV, kShearV, kPhi, kTorque };
// Tip conditions (free end): these five state components vanish.
constexpr int kTipRows[5] = {kMomentW, kShearW, kMomentV, kShearV, kTorque};
// The bending states a massless field changes: its transverse forces pass unchanged (Q' = 0, so the shear rows of
// the field transfer are unit rows, exactly: every term of its series has zeros there).
constexpr int kFieldBendRows[6] = {kW, kSlopeW, kMomentW, kV, kSlopeV, kMomentV};
using FieldBend = Eigen::Matrix<double, 6, 8>;

struct Station {
  double radius = 0;         // [m]
  double mass = 0;           // lumped m [kg]
  double inertia = 0;        // lumped I_f [kg m^2]
  double static_moment = 0;  // lumped m y_bar [kg m]
  double cos_theta = 1, sin_theta = 0;  // of the principal-axis angle, collective + twist
};

// Transfer matrix of a massless field of constant properties and tension: exp(A L) of the field
// equations w' = slope, slope' = C M (bending compliance about the rotated principal axes),
// M' = Q + T slope, Q' = 0, phi' = torque / GJ, torque' = 0. Exact for the lumped model.
Mat10 field_transfer(const BladeSection& s, double theta, double tension, double length) {
  Mat10 e = Mat10::Identity();
  if (length <= 0) return e;
  const double c = std::cos(theta);
  const double sn = std::sin(theta);
  const double ei_ww = s.ei_flap * c * c + s.ei_lag * sn * sn;
  const double ei_vv = s.ei_flap * sn * sn + s.ei_lag * c * c;
  const double ei_vw = (s.ei_lag - s.ei_flap) * sn * c;
  // ei_ww ei_vv - ei_vw^2 = EI_flap EI_lag exactly; the product is used, as the difference cancels
  // catastrophically for very unequal stiffnesses (an EI ratio of 1e79 left 0 or a negative determinant).
  const double det = s.ei_flap * s.ei_lag;
  const double c_ww = ei_vv / det;
  const double c_vv = ei_ww / det;
  const double c_vw = -ei_vw / det;
  Mat10 a = Mat10::Zero();
  a(kW, kSlopeW) = 1.0;
  a(kSlopeW, kMomentW) = c_ww;
  a(kSlopeW, kMomentV) = c_vw;
  a(kMomentW, kShearW) = 1.0;
  a(kMomentW, kSlopeW) = tension;
  a(kV, kSlopeV) = 1.0;
  a(kSlopeV, kMomentW) = c_vw;
  a(kSlopeV, kMomentV) = c_vv;
  a(kMomentV, kShearV) = 1.0;
  a(kMomentV, kSlopeV) = tension;
  a(kPhi, kTorque) = 1.0 / s.gj;
  // Scaling and squaring: the series parameter is T L^2 / EI (dimensionless), kept below 0.01.
  double g = std::abs(tension) * length * length * std::max(c_ww, c_vv);
  // An infinite or NaN parameter (rotor speed 1e300, EI 1e-300, an EI ratio near 1e79) would never leave the
  // halving loop below (inf * 0.25 = inf): stop with the input named instead.
  if (!std::isfinite(g) || !std::isfinite(length) || !a.allFinite())
    throw std::invalid_argument(fmt::format(
        "blade segment: tension {} N, length {} m, EI_flap {} N m^2, EI_lag {} N m^2 and GJ {} N m^2 give a non-finite "
        "transfer matrix (T L^2 / EI = {}): an input is infinite or far outside a physical range",
        tension, length, s.ei_flap, s.ei_lag, s.gj, g));
  int squarings = 0;
  while (g > 0.01) {
    g *= 0.25;
    ++squarings;
  }
  a *= length / std::ldexp(1.0, squarings);
  Mat10 term = Mat10::Identity();
  // Coefficient-based products (lazyProduct): at this size Eigen's blocked GEMM spends more in packing than it saves.
  for (int k = 1; k <= 18; ++k) {
    const Mat10 next = term.lazyProduct(a) / static_cast<double>(k);
    term = next;
    e += term;
  }
  for (int k = 0; k < squarings; ++k) {
    const Mat10 square = e.lazyProduct(e);
    e = square;
  }
  return e;
}

// The lumped blade: stations, the fields before them, the root unknowns and the scaling of the
// frequency determinant.
class LumpedBlade {
 public:
  LumpedBlade(const BladeStructure& blade, const BladeOperatingPoint& op, int segments) {
    const auto& table = blade.table;
    const double r0 = blade.root.radius;
    const double tip = table.tip_radius;
    length_ = tip - r0;
    const double dr = length_ / segments;
    rotor_speed_sq_ = op.rotor_speed * op.rotor_speed;
    sin2_precone_ = std::sin(op.precone) * std::sin(op.precone);
    cos2_precone_ = 1.0 - sin2_precone_;
    const double cos2_precone = cos2_precone_;

    // Masses at the segment centres, each carrying its own segment (the midpoint rule; (see docs/THEORY.md, Myklestad)).
    for (int i = 0; i < segments; ++i) {
      const double a = r0 + i * dr;
      const double b = (i + 1 == segments) ? tip : r0 + (i + 1) * dr;
      Station st;
      st.radius = 0.5 * (a + b);
      st.mass = table.mass_between(a, b);
      st.inertia = table.integrate(a, b, [](const BladeSection& s) { return s.torsional_inertia; });
      st.static_moment = table.integrate(a, b, [](const BladeSection& s) { return s.mass_per_length * s.cg_offset; });
      const double theta = op.collective + table.at(st.radius).twist;
      st.cos_theta = std::cos(theta);
      st.sin_theta = std::sin(theta);
      stations_.push_back(st);
    }
    // Field k runs from station k-1 (the root for k = 0) to station k; its tension is the centrifugal
    // force of the lumped masses outboard of it, T = Omega^2 cos^2(a_0) sum m_j r_j.
    double tension = 0.0;
    std::vector<double> tensions(stations_.size());
    for (std::size_t k = stations_.size(); k-- > 0;) {
      tension += rotor_speed_sq_ * cos2_precone * stations_[k].mass * stations_[k].radius;
      tensions[k] = tension;
    }
    // A field that crosses table stations is the product of sub-fields between them, each with its own
    // properties: a step in stiffness inside a field would otherwise be sampled at one point, and the
    // frequencies would converge only to first order in the segment length.
    for (std::size_t k = 0; k < stations_.size(); ++k) {
      const double from = (k == 0) ? r0 : stations_[k - 1].radius;
      const double to = stations_[k].radius;
      std::vector<double> cuts{from};
      for (double r : table.radius)
        if (r > from && r < to) cuts.push_back(r);
      cuts.push_back(to);
      Mat10 field = Mat10::Identity();
      for (std::size_t j = 0; j + 1 < cuts.size(); ++j) {
        const BladeSection s = table.at(0.5 * (cuts[j] + cuts[j + 1]));
        const Mat10 next = field_transfer(s, op.collective + s.twist, tensions[k], cuts[j + 1] - cuts[j]).lazyProduct(field);
        field = next;
      }
      if (field.row(kShearW) != Mat10::Identity().row(kShearW) || field.row(kShearV) != Mat10::Identity().row(kShearV))
        throw std::logic_error("Myklestad: a field transfer changed a transverse force");
      FieldBend bend;
      for (int i = 0; i < 6; ++i) bend.row(i) = field.block<1, 8>(kFieldBendRows[i], 0);
      field_bend_.push_back(bend);
      field_twist_.push_back(field.bottomRightCorner<2, 2>());
    }

    // Root unknowns, scaled so that the determinant is dimensionless and of order one.
    const BladeSection root = table.at(r0);
    const double ei_ref = std::sqrt(root.ei_flap * root.ei_lag);
    const double gj_ref = root.gj;
    const double moment_scale = ei_ref / length_;
    const double force_scale = ei_ref / (length_ * length_);
    const double torque_scale = gj_ref / length_;
    root_ = Mat10x5::Zero();
    auto bending = [&](RootBending kind, double spring, int w, int col) {
      (void)w;
      if (kind == RootBending::cantilevered) {
        root_(w + 2, col) = moment_scale;  // unknown root moment
      } else {
        root_(w + 1, col) = 1.0;     // unknown root slope ...
        root_(w + 2, col) = spring;  // ... with M = k slope
      }
      root_(w + 3, col + 1) = force_scale;  // unknown root transverse force
    };
    bending(blade.root.flap, blade.root.flap_spring, kW, 0);
    bending(blade.root.lag, blade.root.lag_spring, kV, 2);
    if (std::isinf(blade.root.pitch_spring)) {
      root_(kTorque, 4) = torque_scale;  // clamped: phi = 0, torque unknown
    } else {
      root_(kPhi, 4) = 1.0;  // GJ phi' = K_theta phi
      root_(kTorque, 4) = blade.root.pitch_spring;
    }
    row_scale_ << 1.0 / moment_scale, 1.0 / force_scale, 1.0 / moment_scale, 1.0 / force_scale, 1.0 / torque_scale;
  }

  [[nodiscard]] const std::vector<Station>& stations() const { return stations_; }
  [[nodiscard]] double length() const { return length_; }

  /// Scaled tip-load matrix B(lambda), lambda = omega^2 (negative for a divergent mode): tip loads =
  /// B * root unknowns. history (optional) receives the state matrix at each station, before its
  /// lumped loads are applied.
  Mat5 boundary(double lambda, std::vector<Mat10x5>* history = nullptr) const {
    const double w2 = lambda;
    const double o2 = rotor_speed_sq_;
    Mat10x5 u = root_;
    if (history) history->clear();
    for (std::size_t k = 0; k < stations_.size(); ++k) {
      // Bending (states 0-7) and torsion (8-9) do not couple inside a massless field.
      // Column by column as sums of the field's columns: unrolled and vectorised, where Eigen's product of these
      // sizes runs a generic loop.
      const FieldBend& fb = field_bend_[k];
      Eigen::Matrix<double, 6, 5> bend;
      for (int j = 0; j < 5; ++j) {
        Eigen::Matrix<double, 6, 1> acc = fb.col(0) * u(0, j);
        for (int i = 1; i < 8; ++i) acc += fb.col(i) * u(i, j);
        bend.col(j) = acc;
      }
      const Eigen::Matrix<double, 2, 5> twist = field_twist_[k].lazyProduct(u.bottomRows<2>());
      for (int i = 0; i < 6; ++i) u.row(kFieldBendRows[i]) = bend.row(i);
      u.bottomRows<2>() = twist;
      if (history) history->push_back(u);
      const Station& st = stations_[k];
      const double c = st.cos_theta;
      const double sn = st.sin_theta;
      const double cos2t = c * c - sn * sn;
      for (int j = 0; j < 5; ++j) {
        const double w = u(kW, j);
        const double v = u(kV, j);
        const double phi = u(kPhi, j);
        const double slope_w = u(kSlopeW, j);
        const double slope_v = u(kSlopeV, j);
        // Lumped inertial and centrifugal loads (energies of the blade structural model (docs/THEORY.md)):
        u(kShearW, j) += (w2 + o2 * sin2_precone_) * st.mass * w + w2 * st.static_moment * c * phi;
        // In-plane softening with the cos^2 a_0 of the tension (see the blade structural model in docs/THEORY.md: the steady
        // flap load's prestress); the cg coupling keeps the full Omega^2.
        u(kShearV, j) += (w2 + o2 * cos2_precone_) * st.mass * v - (w2 + o2) * st.static_moment * sn * phi;
        u(kTorque, j) -= (w2 - o2 * cos2t) * st.inertia * phi + w2 * st.static_moment * c * w -
                         (w2 + o2) * st.static_moment * sn * v;
        // Radial centrifugal force Omega^2 m r at the offset cg of the section turned by the slopes,
        // energy Omega^2 m y_bar r phi (cos w' - sin v') lumped at the station: concentrated moments
        // proportional to phi in both bending planes and a torque proportional to the slopes.
        const double offset_tension = o2 * st.static_moment * st.radius;
        u(kMomentW, j) += offset_tension * c * phi;
        u(kMomentV, j) -= offset_tension * sn * phi;
        u(kTorque, j) += offset_tension * (c * slope_w - sn * slope_v);
      }
    }
    Mat5 b;
    for (int i = 0; i < 5; ++i) b.row(i) = row_scale_(i) * u.row(kTipRows[i]);
    return b;
  }

  /// The root state of the unknowns u.
  [[nodiscard]] Vec10 root_state(const Vec5& u) const { return root_ * u; }

 private:
  std::vector<Station> stations_;
  std::vector<FieldBend> field_bend_;               // the changed bending rows of each field's transfer
  std::vector<Eigen::Matrix2d> field_twist_;       // its torsion block
  Mat10x5 root_;
  Vec5 row_scale_;
  double length_ = 0;
  double rotor_speed_sq_ = 0;
  double sin2_precone_ = 0;
  double cos2_precone_ = 1;
};

// Frequency function of lambda = omega^2: det B / product of column norms. A polynomial in lambda over
// a positive smooth factor, so it has no poles and does not overflow; its zeros are the eigenvalues.
double frequency_function(const LumpedBlade& model, double lambda) {
  const Mat5 b = model.boundary(lambda);
  double scale = 1.0;
  for (int j = 0; j < 5; ++j) {
    const double n = b.col(j).norm();
    if (n > 0) scale *= n;
  }
  return b.partialPivLu().determinant() / scale;
}

// Brent's root finder on a bracket [a, b] with f(a) f(b) <= 0.
template <class F>
double brent(F f, double a, double b, double fa, double fb, double rel_tol) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  double c = a;
  double fc = fa;
  double d = b - a;
  double e = d;
  for (int iter = 0; iter < 200; ++iter) {
    if ((fb > 0) == (fc > 0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = 2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) + 0.5 * rel_tol * std::abs(b);
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0.0) return b;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      // Inverse quadratic interpolation, or secant when only two points are distinct.
      double p;
      double q;
      const double s = fb / fa;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double qa = fa / fc;
        const double r = fb / fc;
        p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0)
        q = -q;
      else
        p = -p;
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += (std::abs(d) > tol) ? d : (m > 0 ? tol : -tol);
    fb = f(b);
  }
  throw SolverError("Myklestad: Brent iteration on the frequency determinant did not converge");
}

struct Root {
  double frequency = 0;  // signed: -sqrt(-omega^2) for a divergent mode
  int multiplicity = 1;
};

// omega^2 of a signed frequency.
double eigenvalue_of(double frequency) { return frequency >= 0 ? frequency * frequency : -frequency * frequency; }

BladeMode make_mode(const LumpedBlade& model, double omega, const Vec5& u, double tip_radius) {
  std::vector<Mat10x5> history;
  (void)model.boundary(eigenvalue_of(omega), &history);
  BladeMode mode;
  mode.frequency = omega;
  const auto& st = model.stations();
  double largest = 0.0;
  double sign = 1.0;
  double ke_flap = 0.0;
  double ke_lag = 0.0;
  double ke_pitch = 0.0;
  for (std::size_t k = 0; k < st.size(); ++k) {
    const Vec10 y = history[k] * u;
    mode.flap.push_back(y(kW));
    mode.lag.push_back(y(kV));
    mode.pitch.push_back(y(kPhi));
    for (double x : {y(kW), y(kV), y(kPhi) * tip_radius})
      if (std::abs(x) > largest) {
        largest = std::abs(x);
        sign = x > 0 ? 1.0 : -1.0;
      }
    ke_flap += st[k].mass * y(kW) * y(kW);
    ke_lag += st[k].mass * y(kV) * y(kV);
    ke_pitch += st[k].inertia * y(kPhi) * y(kPhi);
  }
  if (largest > 0) {
    const double f = sign / largest;
    for (auto* shape : {&mode.flap, &mode.lag, &mode.pitch})
      for (double& x : *shape) x *= f;
  }
  if (ke_flap >= ke_lag && ke_flap >= ke_pitch)
    mode.dominant = "flap";
  else if (ke_lag >= ke_pitch)
    mode.dominant = "lag";
  else
    mode.dominant = "pitch";
  return mode;
}

void check_inputs(const BladeStructure& blade, const BladeOperatingPoint& op, const BladeModalOptions& options) {
  validate(blade);
  if (options.mode_count < 1)
    throw std::invalid_argument(fmt::format("Myklestad: mode_count must be >= 1 (found {})", options.mode_count));
  if (options.segments < 2)
    throw std::invalid_argument(fmt::format("Myklestad: segments must be >= 2 (found {})", options.segments));
  if (!(options.max_frequency >= 0) || !std::isfinite(options.max_frequency))
    throw std::invalid_argument(
        fmt::format("Myklestad: max_frequency must be finite and >= 0 (found {})", options.max_frequency));
  if (!(op.rotor_speed >= 0) || !std::isfinite(op.rotor_speed))
    throw std::invalid_argument(fmt::format("Myklestad: rotor speed must be finite and >= 0 (found {} rad/s)",
                                            op.rotor_speed));
  if (!std::isfinite(op.collective) || !std::isfinite(op.precone))
    throw std::invalid_argument("Myklestad: collective and precone must be finite");
}

}  // namespace

BladeModes solve_myklestad(const BladeStructure& blade, const BladeOperatingPoint& op,
                           const BladeModalOptions& options) {
  check_inputs(blade, op, options);
  const LumpedBlade model(blade, op, options.segments);
  // Scanned in |omega|: f for omega^2 >= 0, g for omega^2 = -sigma^2 < 0 (divergence).
  const auto f = [&model](double omega) { return frequency_function(model, omega * omega); };
  const auto g = [&model](double sigma) { return frequency_function(model, -sigma * sigma); };
  const auto wanted = static_cast<std::size_t>(options.mode_count);

  // Frequency scales of the blade, for the start and the end of the scan.
  const BladeSection root = blade.table.at(blade.root.radius);
  const double len = model.length();
  const double bending_ref =
      std::sqrt(std::min(root.ei_flap, root.ei_lag) / (root.mass_per_length * len * len * len * len));
  double low_ref = bending_ref;
  double high_ref = bending_ref;
  if (root.torsional_inertia > 0) {
    const double torsion_ref = std::sqrt(root.gj / (root.torsional_inertia * len * len));
    low_ref = std::min(low_ref, torsion_ref);
    high_ref = std::max(high_ref, torsion_ref);
  }
  if (op.rotor_speed > 0) {
    low_ref = std::min(low_ref, op.rotor_speed);
    high_ref = std::max(high_ref, op.rotor_speed);
  }
  const double omega_lo = 1e-3 * low_ref;
  const double omega_hi = options.max_frequency > 0 ? options.max_frequency : 1e3 * high_ref;
  constexpr double kScanRatio = 1.015;  // geometric scan step: resolves roots more than 1.5 % apart
  constexpr double kLowScanRatio = 1.1;  // below 0.1 of the lowest scale (only rigid-like modes live there)
  const double omega_fine = 0.1 * low_ref;
  constexpr double kRootTol = 1e-12;    // relative tolerance of the refined frequencies
  constexpr double kNullTol = 1e-9;     // singular-value ratio taken as an exact zero-frequency mode

  std::vector<Root> roots;
  std::size_t found = 0;
  auto add = [&](double omega, int multiplicity) {
    roots.push_back({omega, multiplicity});
    found += static_cast<std::size_t>(multiplicity);
  };

  // Zero-frequency (rigid-body) modes: the determinant vanishes identically at omega = 0. Each needs a root
  // freedom without a restoring spring (a pin without spring, no control spring), so their number is at most the
  // count of such freedoms. The cap matters when rotating: the tension fields grow like exp(sqrt(T / EI) L), so
  // B(0)'s nonzero singular values fall below kNullTol of the largest on a soft blade (8e-11 on the hingeless
  // D270A blade at 298 rpm) and would be taken as rigid modes of a cantilevered root.
  const int free_root_freedoms = (blade.root.flap == RootBending::pinned && blade.root.flap_spring == 0.0 ? 1 : 0) +
                                 (blade.root.lag == RootBending::pinned && blade.root.lag_spring == 0.0 ? 1 : 0) +
                                 (blade.root.pitch_spring == 0.0 ? 1 : 0);
  if (free_root_freedoms > 0) {
    const Eigen::JacobiSVD<Mat5> svd(model.boundary(0.0));
    const auto& sv = svd.singularValues();
    int nullity = 0;
    for (int i = 0; i < 5; ++i)
      if (sv(i) <= kNullTol * sv(0)) ++nullity;
    nullity = std::min(nullity, free_root_freedoms);
    if (nullity > 0) add(0.0, nullity);
  }
  const bool zero_is_root = !roots.empty();
  const double f0 = f(0.0);
  // Divergent modes, omega^2 = -sigma^2: only the centrifugal terms can make the stiffness indefinite,
  // and their destabilising parts (in-plane and precone softening, propeller moment at |cos 2 theta| <= 1,
  // cg couplings with I_f > m y_bar^2) are of order Omega^2 per unit kinetic energy, so sigma is
  // scanned up to kDivergenceScanLimit Omega (a faster divergence would be missed), by sign changes
  // only, with the steps of the positive scan.
  constexpr double kDivergenceScanLimit = 3.0;
  if (op.rotor_speed > 0) {
    const double sigma_hi = kDivergenceScanLimit * op.rotor_speed;
    double a = omega_lo;
    double ga = g(a);
    if (!zero_is_root && (f0 > 0) != (ga > 0)) add(-brent(g, 0.0, a, f0, ga, kRootTol), 1);
    while (a < sigma_hi) {
      const double b = std::min(sigma_hi, a * (a < omega_fine ? kLowScanRatio : kScanRatio));
      const double gb = g(b);
      if ((ga > 0) != (gb > 0)) add(-brent(g, a, b, ga, gb, kRootTol), 1);
      a = b;
      ga = gb;
    }
  }
  double a = omega_lo;
  double fa = f(a);
  if (!zero_is_root && (f0 > 0) != (fa > 0)) add(brent(f, 0.0, a, f0, fa, kRootTol), 1);
  double prev_omega = 0.0;
  double prev_f = 0.0;
  bool have_prev = false;
  while (found < wanted) {
    const double b = a * (a < omega_fine ? kLowScanRatio : kScanRatio);
    if (b > omega_hi)
      throw SolverError(fmt::format(
          "Myklestad: found {} of {} modes below {:.6g} rad/s; raise max_frequency or lower mode_count", found,
          wanted, omega_hi));
    const double fb = f(b);
    if ((fa > 0) != (fb > 0)) {
      add(brent(f, a, b, fa, fb, kRootTol), 1);
      have_prev = false;
    } else if (have_prev && std::abs(fa) < std::abs(prev_f) && std::abs(fa) < std::abs(fb)) {
      // |f| dips without a sign change: look for a close pair (or a double root) by golden section.
      constexpr double kGolden = 0.6180339887498949;
      double lo = prev_omega;
      double hi = b;
      double x1 = hi - kGolden * (hi - lo);
      double x2 = lo + kGolden * (hi - lo);
      double f1 = f(x1);
      double f2 = f(x2);
      for (int it = 0; it < 60 && (hi - lo) > 1e-13 * hi; ++it) {
        if (std::abs(f1) < std::abs(f2)) {
          hi = x2;
          x2 = x1;
          f2 = f1;
          x1 = hi - kGolden * (hi - lo);
          f1 = f(x1);
        } else {
          lo = x1;
          x1 = x2;
          f1 = f2;
          x2 = lo + kGolden * (hi - lo);
          f2 = f(x2);
        }
      }
      const double xm = std::abs(f1) < std::abs(f2) ? x1 : x2;
      const double fm = f(xm);
      if ((fm > 0) != (fa > 0)) {
        add(brent(f, prev_omega, xm, prev_f, fm, kRootTol), 1);
        add(brent(f, xm, b, fm, fb, kRootTol), 1);
      } else if (std::abs(fm) < 1e-10 * std::max(std::abs(prev_f), std::abs(fb))) {
        add(xm, 2);  // a double root (e.g. equal flap and lag stiffness)
      }
      have_prev = false;
    } else {
      have_prev = true;
    }
    prev_omega = a;
    prev_f = fa;
    a = b;
    fa = fb;
  }

  BladeModes result;
  result.solver = "myklestad";
  for (const auto& st : model.stations()) {
    result.station_radius.push_back(st.radius);
    result.station_mass.push_back(st.mass);
    result.station_inertia.push_back(st.inertia);
  }
  std::sort(roots.begin(), roots.end(), [](const Root& x, const Root& y) { return x.frequency < y.frequency; });
  for (const auto& root_found : roots) {
    const Eigen::JacobiSVD<Mat5> svd(model.boundary(eigenvalue_of(root_found.frequency)), Eigen::ComputeFullV);
    for (int k = 0; k < root_found.multiplicity && result.modes.size() < wanted; ++k) {
      const Vec5 u = svd.matrixV().col(4 - k);
      result.modes.push_back(make_mode(model, root_found.frequency, u, blade.table.tip_radius));
    }
  }
  return result;
}

}  // namespace ff::structure
