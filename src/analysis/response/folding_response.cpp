// Folding response analysis: response system of the folding structure, load recovery, maneuver, runs and output.
#include "analysis/response/folding_response.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <limits>
#include <memory>
#include <ostream>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/flutter/divergence.hpp"
#include "analysis/flutter/folding_flutter.hpp"
#include "analysis/response/internal_loads.hpp"
#include "core/derived_store.hpp"
#include "core/diagnostics.hpp"
#include "core/eigen_solvers.hpp"
#include "core/interpolation.hpp"
#include "core/thread_pool.hpp"

namespace ff::analysis {

using assembly::FoldingBladeFrame;
using assembly::FoldingStructure;

namespace {

constexpr int kStepsPerPeriod = 40;     // eq. 210's period error (w dt)^2 / 12 = 2 % of a cycle's phase at 40
constexpr int kSettlingPeriods = 5;     // periods of the lowest elastic mode after the gust has passed
constexpr int kMaxSteps = 40000;
// A root counts as unstable when its growth rate exceeds this fraction of the largest root magnitude: rigid-body
// roots (p = 0) and strips-free modes (blades in the stream) have real parts of round-off size.
constexpr double kUnstableFraction = 1e-7;

// Physical nodal displacements (6 per node, global axes) per retained coordinate.
Eigen::MatrixXd physical_map(const FoldingStructure& s) {
  return s.system.transformation * (s.axes_transformation * s.recovery);
}

// A unit rigid translation along z (down) on the retained coordinates (the clamped root excepted).
Eigen::VectorXd rigid_vertical(const FoldingStructure& s) {
  const auto n = static_cast<Eigen::Index>(s.system.dof_names.size());
  Eigen::VectorXd qg = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& nm = s.system.dof_names[static_cast<std::size_t>(i)];
    if (nm.rfind("node '", 0) == 0 && nm.size() >= 13 && nm.compare(nm.size() - 13, 13, "translation Z") == 0) qg(i) = 1.0;
  }
  const Eigen::VectorXd qf = s.axes_transformation.transpose() * qg;  // U3 orthogonal
  Eigen::VectorXd r(static_cast<Eigen::Index>(s.retained.size()));
  for (std::size_t k = 0; k < s.retained.size(); ++k) r(static_cast<Eigen::Index>(k)) = qf(s.retained[k]);
  return r;
}

const FoldingStrip* find_strip(const FoldingStructure& s, const std::string& name) {
  for (const auto& st : s.strips)
    if (st.name == name) return &st;
  return nullptr;
}

// 6 section resultants (axial, shear chord, shear normal, torque, bending normal, bending chord) per retained
// coordinate at one end of a beam: K_e u of the element (local axes: y in the chord plane, z the strip normal).
Eigen::MatrixXd station_rows(const FoldingStructure& s, const Eigen::MatrixXd& pmap, const LoadStation& st) {
  const auto& beams = s.frame.beams();
  const auto it = std::find_if(beams.begin(), beams.end(), [&](const auto& b) { return b.name == st.element; });
  if (it == beams.end()) {
    std::string names;
    for (const auto& b : beams) names += (names.empty() ? "" : ", ") + b.name;
    throw std::invalid_argument(fmt::format("load station '{}': no element '{}' (elements: {})", st.name, st.element, names));
  }
  Eigen::MatrixXd ue(12, pmap.cols());
  ue.topRows(6) = pmap.middleRows(6 * it->node_i, 6);
  ue.bottomRows(6) = pmap.middleRows(6 * it->node_j, 6);
  const Eigen::MatrixXd f = structure::beam_local_stiffness(it->stiffness, it->length) *
                            (structure::beam_transformation(it->axes) * ue);
  Eigen::MatrixXd r = st.end == 0 ? Eigen::MatrixXd(-f.topRows(6)) : Eigen::MatrixXd(f.bottomRows(6));
  if (!is_control(st.quantity)) return r;
  // Control (pitch-link) load: the fold-hinge resultants resolved in the axes of a feathering axis; the moment
  // about it is the moment the feathering spring on that axis carries (k theta when it is flexible).
  int blade = -1;
  for (std::size_t k = 0; k < s.blade_frames.size(); ++k)
    if (st.element == folding_blade_element_name(static_cast<int>(k), 1)) blade = static_cast<int>(k);
  if (blade < 0 || st.end != 0)
    throw std::invalid_argument(fmt::format("load station '{}': quantity {} takes the fold-hinge end (end i) of a "
                                            "blade's first element ('blade k element 1'), found '{}' end {}",
                                            st.name, to_string(st.quantity), st.element, st.end == 0 ? "i" : "j"));
  const FoldingBladeFrame& bf = s.blade_frames[static_cast<std::size_t>(blade)];
  bool inboard = st.quantity == LoadStation::Quantity::control_inboard;
  if (st.quantity == LoadStation::Quantity::control) {
    if (bf.inboard_flexible == bf.outboard_flexible)
      throw std::invalid_argument(fmt::format(
          "load station '{}': quantity control needs exactly one flexible feathering spring (inboard {}, outboard {}); "
          "name the axis with control_inboard or control_outboard", st.name, bf.inboard_flexible ? "flexible" : "rigid",
          bf.outboard_flexible ? "flexible" : "rigid"));
    inboard = bf.inboard_flexible;
  }
  const Eigen::Vector3d x = inboard ? bf.inboard_pitch_axis : bf.outboard_pitch_axis;
  const Eigen::Vector3d z = bf.fold_axis;  // normal to both feathering axes
  Eigen::Matrix3d pitch_axes;
  pitch_axes.row(0) = x.transpose();
  pitch_axes.row(1) = z.cross(x).transpose();
  pitch_axes.row(2) = z.transpose();
  const Eigen::Matrix3d to_pitch = pitch_axes * it->axes.transpose();  // local -> pitch axes
  Eigen::MatrixXd rp(6, r.cols());
  rp.topRows(3) = to_pitch * r.topRows(3);
  rp.bottomRows(3) = to_pitch * r.bottomRows(3);
  return rp;
}

// Blade tip deflections (docs/THEORY.md): per blade, the tip's displacement from the hub's rigid motion,
// d = u_tip - u_hub - theta_hub x (p_tip - p_hub), on the in-plane and out-of-plane axes; rows on the retained
// coordinates, in-plane then out-of-plane per blade.
Eigen::MatrixXd tip_rows(const FoldingStructure& s, const Eigen::MatrixXd& pmap) {
  Eigen::MatrixXd rows(2 * static_cast<Eigen::Index>(s.blade_frames.size()), pmap.cols());
  const auto& nodes = s.frame.nodes();
  for (std::size_t k = 0; k < s.blade_frames.size(); ++k) {
    const FoldingBladeFrame& bf = s.blade_frames[k];
    const Eigen::Vector3d arm = nodes[static_cast<std::size_t>(bf.tip_node)].position - nodes[static_cast<std::size_t>(bf.hub_node)].position;
    const Eigen::MatrixXd d = pmap.middleRows(6 * bf.tip_node, 3) - pmap.middleRows(6 * bf.hub_node, 3) +
                              structure::skew(arm) * pmap.middleRows(6 * bf.hub_node + 3, 3);
    rows.row(2 * static_cast<Eigen::Index>(k)) = bf.in_plane.transpose() * d;
    rows.row(2 * static_cast<Eigen::Index>(k) + 1) = bf.out_of_plane.transpose() * d;
  }
  return rows;
}

// Index of the first tip-deflection channel of the response system: after the 6 components of every station
// and the 3 eqs. 216-221 channels of every report_method station.
Eigen::Index tip_channel_offset(const FoldingGustRequest& q) {
  Eigen::Index n = 6 * static_cast<Eigen::Index>(q.loads.size());
  for (const auto& st : q.loads)
    if (st.report_method) n += 3;
  return n;
}

// Eqs. 216-221 at the inboard node R of a wing element (R = wing station j-1, L = wing station j): rows for
// shear, bending moment (EI delta'') and torque on the retained coordinates.
Eigen::MatrixXd report_rows(const FoldingStructure& s, const LoadStation& st, Eigen::Index n) {
  const auto& beams = s.frame.beams();
  const auto it = std::find_if(beams.begin(), beams.end(), [&](const auto& b) { return b.name == st.element; });
  int j = 0;
  if (it == beams.end() || std::sscanf(st.element.c_str(), "wing element %d", &j) != 1 || j < 2)
    throw std::invalid_argument(fmt::format(
        "load station '{}': the report's method (eqs. 216-221) needs a wing element whose inboard node is a wing "
        "station (wing element 2 ..), found '{}'", st.name, st.element));
  const FoldingStrip* r = find_strip(s, fmt::format("wing station {}", j - 1));
  const FoldingStrip* l = find_strip(s, fmt::format("wing station {}", j));
  if (!r || !l)
    throw std::invalid_argument(fmt::format("load station '{}': element '{}' has no wing station at its outboard end",
                                            st.name, st.element));
  const double h = it->length;
  const double sr = (j - 1) * h, sl = j * h;
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(3, n);
  // linear in (delta_R, xi_R, delta_L, xi_L): evaluate on unit motions
  const std::array<int, 4> idx{r->plunge_index, r->pitch_index, l->plunge_index, l->pitch_index};
  for (int u = 0; u < 4; ++u) {
    NodeDeflection nr{sr, u == 0 ? 1.0 : 0.0, u == 1 ? 1.0 : 0.0};
    NodeDeflection nl{sl, u == 2 ? 1.0 : 0.0, u == 3 ? 1.0 : 0.0};
    const auto sl_loads = report_internal_loads(it->stiffness.ei_y, it->stiffness.gj, nr, nl);
    rows(0, idx[static_cast<std::size_t>(u)]) += sl_loads.shear;
    rows(1, idx[static_cast<std::size_t>(u)]) += sl_loads.bending_moment;
    rows(2, idx[static_cast<std::size_t>(u)]) += sl_loads.torque;
  }
  return rows;
}

// Streamwise angle of attack of a strip under a rigid translation r of the retained coordinates: the pitch term
// (y.c) theta of FoldingStrip::streamwise_motion only (0 for a pure translation); the bending slope of a rigid
// motion is zero.
double rigid_translation_pitch(const FoldingStrip& fs, const Eigen::VectorXd& r) {
  const Eigen::Vector3d chord_axis = fs.normal.cross(fs.span_axis);
  const double stream_chord = fs.kind == StripKind::pylon ? 1.0 : Eigen::Vector3d::UnitY().dot(chord_axis);
  return stream_chord * fs.to_retained.row(1).dot(r);
}

double slope_factor(const FoldingGustRequest& q, double fold) {
  if (q.slope_fold_angles.empty()) return 1.0;
  if (fold <= q.slope_fold_angles.front()) return q.slope_factors.front();
  if (fold >= q.slope_fold_angles.back()) return q.slope_factors.back();
  return interp_linear(q.slope_fold_angles, q.slope_factors, fold);
}

double gust_amplitude(const DiscreteGust& g) {
  if (g.shape != GustShape::time_history) return std::abs(g.amplitude);
  double a = 0.0;
  for (double v : g.velocities) a = std::max(a, std::abs(v));
  return a;
}

// The response system without its airspeed and density (not validated): the modal model, gust data and load rows
// depend on neither.
ResponseSystem response_basis(const FoldingStructure& structure, const FoldingGustRequest& q) {
  const FlutterModel fm = folding_flutter_model(structure, q.structural_damping, q.reference_semichord);
  const Eigen::Index nr = fm.size();
  const Eigen::MatrixXd pmap = physical_map(structure);
  Eigen::MatrixXd loads(0, nr);
  std::vector<ResponseChannel> channels;
  static const char* comp[6] = {"axial", "shear_chord", "shear_normal", "torque", "bending_normal", "bending_chord"};
  for (const auto& st : q.loads) {
    const Eigen::MatrixXd r = station_rows(structure, pmap, st);
    loads.conservativeResize(loads.rows() + 6, nr);
    loads.bottomRows(6) = r;
    for (int c = 0; c < 6; ++c) channels.push_back({st.name + " " + comp[c], c >= 3 ? dim::moment : dim::force});
  }
  for (const auto& st : q.loads) {
    if (!st.report_method) continue;
    const Eigen::MatrixXd r = report_rows(structure, st, nr);
    loads.conservativeResize(loads.rows() + 3, nr);
    loads.bottomRows(3) = r;
    channels.push_back({st.name + " shear (eq. 221 fit)", dim::force});
    channels.push_back({st.name + " bending (eq. 220 fit)", dim::moment});
    channels.push_back({st.name + " torque (eq. 216)", dim::moment});
  }
  {
    const Eigen::MatrixXd r = tip_rows(structure, pmap);
    loads.conservativeResize(loads.rows() + r.rows(), nr);
    loads.bottomRows(r.rows()) = r;
    for (std::size_t k = 0; k < structure.blade_frames.size(); ++k) {
      channels.push_back({folding_blade_name(static_cast<int>(k)) + " tip in_plane", dim::length});
      channels.push_back({folding_blade_name(static_cast<int>(k)) + " tip out_of_plane", dim::length});
    }
  }

  // Optional rigid-body vertical freedom: absolute motion = elastic (clamped) + z r.
  FlutterModelData d;
  const bool rb = q.aircraft.rigid_body_vertical;
  const Eigen::Index na = nr + (rb ? 1 : 0);
  d.mass = Eigen::MatrixXd::Zero(na, na);
  d.stiffness = Eigen::MatrixXd::Zero(na, na);
  d.mass.topLeftCorner(nr, nr) = fm.mass();
  d.stiffness.topLeftCorner(nr, nr) = fm.stiffness();
  Eigen::VectorXd r;
  if (rb) {
    if (!(q.aircraft.weight > 0.0))
      throw std::invalid_argument("rigid-body vertical freedom: the aircraft weight is needed (gust.aircraft.weight)");
    r = rigid_vertical(structure);
    const Eigen::VectorXd mr = fm.mass() * r;
    const double side = q.aircraft.weight / (2.0 * kStandardGravity);
    const double modelled = r.dot(mr);
    if (!(side > modelled))
      throw std::invalid_argument(fmt::format("rigid-body vertical freedom: half the aircraft mass ({:.6g} kg) must exceed "
                                              "the modelled wing-pylon-rotor mass ({:.6g} kg)", side, modelled));
    d.mass.block(0, nr, nr, 1) = mr;
    d.mass.block(nr, 0, 1, nr) = mr.transpose();
    d.mass(nr, nr) = side;  // r^T M r (the modelled side) + the fuselage share = half the aircraft
  }
  d.structural_damping = q.structural_damping;
  d.reference_semichord = fm.reference_semichord();
  d.dof_labels = fm.dof_labels();
  if (rb) d.dof_labels.push_back("fuselage plunge");
  for (const auto& st : fm.strips()) {
    AeroStrip a = st;
    if (rb) {
      // The strips see the rigid translation itself, not st.motion * r: r lives on the retained coordinates of the
      // clamped structure, whose static recovery (eq. 180) bends the root element, and the streamwise angle's
      // bending-slope term would turn that into an incidence sin(L) dh/ds of a rigid motion (a spurious aerodynamic
      // stiffness on the plunge: an unstable aperiodic root). A rigid translation has no pitch and no slope.
      const FoldingStrip* fs = find_strip(structure, st.name);
      FF_ASSERT(fs != nullptr, "flutter strip without a folding strip");
      a.motion.conservativeResize(2, na);
      a.motion(0, nr) = fs->to_retained.row(0).dot(r);
      a.motion(1, nr) = rigid_translation_pitch(*fs, r);
    }
    d.strips.push_back(std::move(a));
  }
  const FlutterModel full(std::move(d));
  const int m = std::min<int>(q.modal_basis > 0 ? q.modal_basis : static_cast<int>(na), static_cast<int>(na));
  FlutterModel modal = full.modal_reduction(m);
  const Eigen::MatrixXd phi = full.in_vacuo_modes().leftCols(m);
  Eigen::MatrixXd la = Eigen::MatrixXd::Zero(loads.rows(), na);
  la.leftCols(nr) = loads;
  std::vector<GustStripData> gust;
  for (const auto& st : modal.strips()) {
    const FoldingStrip* fs = find_strip(structure, st.name);
    FF_ASSERT(fs != nullptr, "flutter strip without a folding strip");
    const Eigen::Vector3d chord_aft = fs->normal.cross(fs->span_axis);
    const Eigen::Vector3d le = fs->position - (1.0 + fs->a) * fs->semichord * chord_aft;
    gust.push_back({fs->gust_width_factor, le.y()});
  }
  return ResponseSystem{std::move(modal), 0.0, 0.0, std::move(gust), la * phi, std::move(channels)};
}

ResponseSystem at_airspeed(ResponseSystem s, const FoldingGustRequest& q, double airspeed) {
  s.speed = airspeed;
  s.density = q.density;
  validate(s);
  return s;
}

// Exact key of what response_basis reads besides the structure.
std::string response_basis_key(const FoldingGustRequest& q) {
  KeyWriter k;
  for (double v : {q.structural_damping, q.reference_semichord, q.aircraft.weight}) k.add(v);
  k.add(q.aircraft.rigid_body_vertical ? 1 : 0);
  k.add(q.modal_basis);
  k.add(static_cast<int>(q.loads.size()));
  for (const auto& st : q.loads) {
    k.add(st.name);
    k.add(st.element);
    k.add(st.end);
    k.add(static_cast<int>(st.quantity));
    k.add(st.report_method ? 1 : 0);
  }
  return k.text();
}

}  // namespace

Eigen::MatrixXd folding_station_rows(const FoldingStructure& structure, const LoadStation& station) {
  return station_rows(structure, physical_map(structure), station);
}

Eigen::MatrixXd folding_tip_rows(const FoldingStructure& structure) { return tip_rows(structure, physical_map(structure)); }

ResponseSystem folding_response_system(const FoldingStructure& structure, const FoldingGustRequest& q, double airspeed) {
  return at_airspeed(response_basis(structure, q), q, airspeed);
}

ManeuverResult folding_maneuver(const FoldingStructure& structure, const FoldingGustRequest& q, double airspeed) {
  ManeuverResult out;
  if (!(q.aircraft.weight > 0.0)) {
    out.note = "no aircraft weight given: maneuver increments not computed";
    return out;
  }
  const FlutterModel fm = folding_flutter_model(structure, 0.0, q.reference_semichord);
  const Eigen::Index n = fm.size();
  const double qd = 0.5 * q.density * airspeed * airspeed;
  const Eigen::MatrixXd kae = fm.stiffness() - qd * fm.steady_aero_matrix();
  Eigen::VectorXd fa = Eigen::VectorXd::Zero(n);
  Eigen::RowVectorXd lx = Eigen::RowVectorXd::Zero(n);
  double la = 0.0;
  for (const auto& st : fm.strips()) {
    const FoldingStrip* fs = find_strip(structure, st.name);
    const double nz = fs->gust_width_factor;
    const Eigen::Matrix2d sm = qd * aero::strip_steady_matrix(st.section);
    // an aircraft angle-of-attack increment is a uniform upwash V d_alpha: the gust angle (gust factor) d_alpha
    fa += st.motion.transpose() * sm.col(1) * nz;
    lx -= nz * sm.row(0) * st.motion;  // upward force: minus (lift down) times its vertical share
    la -= nz * sm(0, 1) * nz;
  }
  const Eigen::VectorXd fn = kStandardGravity * (fm.mass() * rigid_vertical(structure));  // d'Alembert, per unit n
  const DivergenceResult div = solve_divergence(fm, q.density);
  if (div.found && div.velocity <= airspeed) {
    out.note = fmt::format("above the divergence speed ({:.4g} m/s): no static equilibrium, maneuver increments not computed",
                           div.velocity);
    return out;
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(kae);  // K - q A_s is not symmetric
  const Eigen::VectorXd xa = lu.solve(fa), xn = lu.solve(fn);
  const double lift_side = 0.5 * q.aircraft.weight;  // per unit load factor, one side
  out.alpha_per_g = (lift_side - lx.dot(xn)) / (la + lx.dot(xa));
  const Eigen::VectorXd x = xa * out.alpha_per_g + xn;
  const Eigen::MatrixXd pmap = physical_map(structure);
  for (const auto& st : q.loads) {
    const Eigen::VectorXd c = station_rows(structure, pmap, st) * x;
    const double l = station_load(st.quantity, c);
    out.load_per_g.push_back(l);
    const double margin = st.allowable - std::abs(st.steady);
    out.limit_load_factor.push_back(st.allowable > 0.0 && std::abs(l) > 0.0 ? 1.0 + margin / std::abs(l) : 0.0);
  }
  const Eigen::VectorXd tips = tip_rows(structure, pmap) * x;
  out.tip_per_g.assign(tips.data(), tips.data() + tips.size());
  // x is the 1-g state from the unloaded structure (lift W/2 per side against the weight's inertia n g): linear, so
  // the state at load factor n is n x
  for (const double n_at : q.maneuver_load_factors) {
    ManeuverResult::AtLoadFactor a;
    a.load_factor = n_at;
    for (const double t : out.tip_per_g) a.tips.push_back(n_at * t);
    for (const double l : out.load_per_g) a.loads.push_back(n_at * l);
    out.at_load_factors.push_back(std::move(a));
  }
  out.computed = true;
  return out;
}

FoldingGustResult run_folding_gust(const FoldingModel& model, const FoldingGustRequest& q, std::ostream* progress, int jobs) {
  if (q.fold_angles.empty() || q.airspeeds.empty()) throw std::invalid_argument("gust: no fold angles or airspeeds");
  if (q.gusts.empty()) throw std::invalid_argument("gust: no gust to run");
  // Fold angles, then (fold, airspeed) points, are independent: each runs on its own, results kept by index.
  // Through the current derived-model store (a study's cases), each fold angle's structure and its response
  // system without airspeed are shared by the cases (and points) whose inputs are equal: keyed on every input of
  // the structure (assembly::folding_structure_key) and, for the response system, the request's entries it reads.
  const std::size_t nf = q.fold_angles.size(), nv = q.airspeeds.size();
  DerivedStore* const store = current_derived_store();  // this thread's: installed on the workers too
  std::vector<std::shared_ptr<const FoldingStructure>> structures(nf);
  std::vector<std::string> keys(nf);
  parallel_for(nf, jobs, [&](std::size_t i) {
    const ScopedDerivedStore shared(store);
    FoldingModel mf = model;
    mf.blades.lift_curve_slope *= slope_factor(q, q.fold_angles[i]);
    if (store != nullptr) keys[i] = assembly::folding_structure_key(mf, q.fold_angles[i]);
    structures[i] = assembly::shared_folding_structure(mf, q.fold_angles[i]);
  });
  const std::string basis_key = store ? response_basis_key(q) : std::string();
  FoldingGustResult out;
  out.points.resize(nf * nv);
  const auto run_point = [&](std::size_t index) {
    const ScopedDerivedStore shared(store);
    const double fold = q.fold_angles[index / nv];
    const double v = q.airspeeds[index % nv];
    const FoldingStructure& structure = *structures[index / nv];
    {
      FoldingGustPoint p;
      p.fold_angle = fold;
      p.airspeed = v;
      const ResponseSystem sys =
          store == nullptr ? folding_response_system(structure, q, v)
                           : at_airspeed(*shared_derived<ResponseSystem>(
                                             "folding gust response system\n" + keys[index / nv] + basis_key,
                                             [&] { return response_basis(structure, q); }),
                                         q, v);
      for (const auto& c : sys.channels) {
        p.channel_names.push_back(c.name);
        p.channel_dims.push_back(c.dim);
      }
      // coordinate scale: mode j's largest strip plunge per unit q_j
      const Eigen::Index n = sys.model.size();
      p.coordinate_scale = Eigen::VectorXd::Ones(n);
      for (Eigen::Index j = 0; j < n; ++j) {
        double hmax = 0.0;
        for (const auto& st : sys.model.strips()) hmax = std::max(hmax, std::abs(st.motion(0, j)));
        if (hmax > 0.0) p.coordinate_scale(j) = hmax;
        p.coordinate_names.push_back(fmt::format("mode {} ({:.3f} Hz)", j + 1, sys.model.in_vacuo_frequencies()(j) / (2 * kPi)));
      }
      // time grid
      const Eigen::VectorXd& w = sys.model.in_vacuo_frequencies();
      const double wmax = std::min(w.maxCoeff(), q.tf.cutoff_frequency);
      double wmin = std::numeric_limits<double>::infinity();
      for (Eigen::Index j = 0; j < n; ++j)
        if (w(j) > 1e-6 * w.maxCoeff()) wmin = std::min(wmin, w(j));
      double dt = q.time_step > 0.0 ? q.time_step : 2.0 * kPi / (kStepsPerPeriod * wmax);
      double dur = q.duration;
      if (!(dur > 0.0)) {
        double glen = 0.0;
        for (const auto& g : q.gusts) {
          const double d = gust_duration(g, v);
          if (std::isfinite(d)) glen = std::max(glen, d);
        }
        dur = glen + kSettlingPeriods * 2.0 * kPi / wmin;
      }
      int steps = static_cast<int>(std::ceil(dur / dt));
      if (steps > kMaxSteps) {
        p.notes.push_back(fmt::format("time step raised from {:.4g} s to keep {} steps", dt, kMaxSteps));
        steps = kMaxSteps;
        dt = dur / steps;
      }
      p.grid = {dt, steps};
      // The transfer function and the discrete state-space model depend on the gust's strips, not on its shape:
      // built once for all gusts of the point.
      Excitation gust_inputs;
      gust_inputs.has_gust = true;
      TransferFunction tf;
      if (q.transfer_function) tf = build_transfer_function(sys, quasi_steady_input_forces(sys, gust_inputs), q.tf);
      DiscreteStateSpace dss;
      std::vector<std::string> ss_notes;
      if (q.state_space) {
        const auto ssm = build_state_space(sys, gust_inputs, q.ss);
        RealEigenSolve es;
        if (!es.compute(ssm.a, false)) throw SolverError("gust: eigenvalues of the state-space system failed");
        double maxre = -std::numeric_limits<double>::infinity();
        for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) maxre = std::max(maxre, es.eigenvalues()(i).real());
        if (maxre > kUnstableFraction * es.eigenvalues().cwiseAbs().maxCoeff())
          ss_notes.push_back(fmt::format("UNSTABLE state-space system (largest real part {:.4g} 1/s): above flutter or "
                                         "divergence, peaks grow with the duration", maxre));
        dss = discretize(ssm, p.grid.dt);
      }
      for (std::size_t gi = 0; gi < q.gusts.size(); ++gi) {
        Excitation e;
        e.has_gust = true;
        e.gust = q.gusts[gi];
        const double amp = gust_amplitude(e.gust);
        auto add_run = [&](ResponseHistory h, const std::string& method, std::vector<std::string> notes) {
          GustRun run;
          run.gust = q.gust_names[gi];
          run.method = method;
          run.notes = std::move(notes);
          for (std::size_t s = 0; s < q.loads.size(); ++s) {
            const auto& st = q.loads[s];
            LoadPeak pk;
            pk.station = st.name;
            for (Eigen::Index k = 0; k < h.outputs.cols(); ++k) {
              const double l = std::abs(station_load(st.quantity, h.outputs.col(k).segment(6 * static_cast<Eigen::Index>(s), 6)));
              if (l > pk.peak) pk.peak = l, pk.time = h.time[static_cast<std::size_t>(k)];
            }
            pk.per_unit_gust = amp > 0.0 ? pk.peak / amp : 0.0;
            pk.limit_gust = (st.allowable > 0.0 && pk.per_unit_gust > 0.0) ? (st.allowable - std::abs(st.steady)) / pk.per_unit_gust : 0.0;
            run.peaks.push_back(pk);
          }
          const Eigen::Index t0 = tip_channel_offset(q);
          for (Eigen::Index c = t0; c < h.outputs.rows(); ++c) {
            LoadPeak pk;
            pk.station = p.channel_names[static_cast<std::size_t>(c)];
            for (Eigen::Index k = 0; k < h.outputs.cols(); ++k) {
              const double d = std::abs(h.outputs(c, k));
              if (d > pk.peak) pk.peak = d, pk.time = h.time[static_cast<std::size_t>(k)];
            }
            pk.per_unit_gust = amp > 0.0 ? pk.peak / amp : 0.0;
            run.tip_peaks.push_back(pk);
            double& largest = (c - t0) % 2 == 0 ? run.largest_tip_in_plane : run.largest_tip_out_of_plane;
            largest = std::max(largest, pk.peak);
          }
          run.history = std::move(h);
          p.runs.push_back(std::move(run));
        };
        if (q.transfer_function) {
          const auto in = sample_inputs(sys, e, p.grid);
          const Eigen::MatrixXd y = march_transfer_function(tf, in.samples, dt);
          ResponseHistory h;
          h.method = std::string("transfer_function_") + to_string(q.tf.source);
          for (int k = 0; k <= steps; ++k) h.time.push_back(p.grid.time(k));
          h.coordinates = y.topRows(n);
          h.outputs = y.bottomRows(y.rows() - n);
          auto notes = tf.notes;
          double wref = 0.0;
          for (const auto& t : tf.terms) wref = std::max(wref, std::abs(t.pole));
          for (const auto& t : tf.terms)
            if (t.pole.real() > kUnstableFraction * wref)
              notes.push_back(fmt::format("UNSTABLE root '{}' ({:.4g} Hz, damping ratio {:.3g}): above flutter or divergence, "
                                          "peaks grow with the duration", t.name, t.frequency / (2 * kPi), t.damping));
          notes.push_back(fmt::format("{} roots retained, {} above the cutoff, {} (channel, root) pairs cancelled",
                                      tf.terms.size(), tf.dropped_above_cutoff, tf.cancelled_pairs));
          add_run(std::move(h), "transfer_function", std::move(notes));
        }
        if (q.state_space) {
          const auto in = sample_inputs(sys, e, p.grid);
          const Eigen::MatrixXd y = simulate(dss, in.samples);
          ResponseHistory h;
          h.method = "state_space";
          for (int k = 0; k <= steps; ++k) h.time.push_back(p.grid.time(k));
          h.coordinates = y.topRows(n);
          h.outputs = y.bottomRows(y.rows() - n);
          add_run(std::move(h), "state_space", ss_notes);
        }
      }
      if (q.maneuver) p.maneuver = folding_maneuver(structure, q, v);
      out.points[index] = std::move(p);
    }
  };
  const auto report = [&](std::size_t index) {
    if (!progress) return;
    const FoldingGustPoint& p = out.points[index];
    *progress << fmt::format("gust: fold {:5.1f} deg, V {:.1f} m/s:", p.fold_angle / kDegToRad, p.airspeed);
    for (const auto& r : p.runs)
      for (const auto& pk : r.peaks)
        if (pk.limit_gust > 0.0) *progress << fmt::format(" [{} {} {}: limit gust {:.2f} m/s]", r.gust, r.method, pk.station, pk.limit_gust);
    *progress << "\n";
  };
  parallel_for(nf * nv, jobs, run_point, report);
  out.summary.counters.points = static_cast<long>(out.points.size());
  out.notes.push_back(assembly::folding_delta3_note());
  return out;
}

FoldingGustResult run(const FoldingModel& model, const FoldingGustRequest& request, std::ostream* progress, int jobs) {
  return run_folding_gust(model, request, progress, jobs);
}

}  // namespace ff::analysis
