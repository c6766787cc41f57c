// Folding flutter and divergence analysis (DFAL17): structure per fold angle, k-method, p-k, divergence, output.
#include "analysis/flutter/folding_flutter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <ostream>

#include <fmt/format.h>

#include "analysis/flutter/k_method.hpp"
#include "analysis/flutter/pk_method.hpp"
#include "core/derived_store.hpp"
#include "core/thread_pool.hpp"

namespace ff::analysis {

FlutterModel folding_flutter_model(const assembly::FoldingStructure& s, double structural_damping,
                                   double reference_semichord) {
  return folding_flutter_model(s, structural_damping, reference_semichord, FoldingAeroOptions{});
}

namespace {

// What the flutter model reads of a folding structure: the condensed mass and stiffness, their names, the strips.
struct CondensedRef {
  const Eigen::MatrixXd& mass;
  const Eigen::MatrixXd& stiffness;
  const std::vector<std::string>& names;
  const std::vector<FoldingStrip>& strips;
};
struct Condensed {
  Eigen::MatrixXd mass, stiffness;
  std::vector<std::string> names;
  std::vector<FoldingStrip> strips;
  [[nodiscard]] CondensedRef ref() const { return {mass, stiffness, names, strips}; }
};

FlutterModel flutter_model_of(const CondensedRef& s, double structural_damping, double reference_semichord,
                              const FoldingAeroOptions& options) {
  FlutterModelData d;
  d.mass = s.mass;
  d.stiffness = s.stiffness;
  d.structural_damping = structural_damping;
  d.dof_labels = s.names;
  double b_ref = reference_semichord;
  for (const auto& strip : s.strips) {
    // A strip lying along the stream (a blade folded 90 deg, knife-like into the nacelle) has cos(sweep) = 0:
    // strip theory gives it no airload, so it is left out.
    if (std::abs(std::cos(strip.sweep)) < 1e-9) continue;
    AeroStrip a;
    a.name = strip.name;
    // The report's strips "lie parallel to the freestream" (II.B.1.b): streamwise semichord b / cos(Lambda)
    // and width dY cos(Lambda), so that eq. 166 with its pi cos(Lambda) gives the normal-section lift
    // 2 pi rho (V cos Lambda)^2 b dY alpha_n with alpha_n = alpha_s / cos(Lambda), and k = omega b / (V cos Lambda).
    a.section.semichord = strip.streamwise_semichord;
    a.section.width = strip.streamwise_width;
    a.section.sweep = strip.sweep;
    a.section.elastic_axis = strip.a;
    a.section.lift_curve_slope = strip.lift_curve_slope;
    a.motion = strip.streamwise_motion;
    if (!options.bending_slope_term && strip.kind != StripKind::pylon)
      a.motion.row(1) = std::cos(strip.sweep) * strip.to_retained.row(1);  // twist term only
    d.strips.push_back(std::move(a));
    if (b_ref <= 0.0 && strip.kind == StripKind::wing) b_ref = strip.streamwise_semichord;  // wing root strip
  }
  d.reference_semichord = b_ref;
  return FlutterModel(std::move(d));
}

// What a fold angle's solutions start from that depends on the structure alone (not on density, airspeeds,
// damping or the reference semichord): its in-vacuo modes and its condensed form (the full structure is not
// kept: a study's store holds this per case of a structural sweep).
struct FoldBasis {
  FoldingModes in_vacuo;
  Condensed condensed;
};

FoldBasis fold_basis(const FoldingModel& model, double fold, int mode_count) {
  auto s = assembly::build_folding_structure(model, fold);
  auto modes = assembly::folding_normal_modes(s, mode_count);
  return {std::move(modes), {std::move(s.mass), std::move(s.stiffness), std::move(s.retained_names), std::move(s.strips)}};
}

// The basis through the current derived-model store (a study's cases share it: the structure is built once per
// model and fold angle), keyed on every input of the structure (assembly::folding_structure_key) and the mode
// count; computed here when no store is installed.
std::shared_ptr<const FoldBasis> shared_fold_basis(const FoldingModel& model, double fold, int mode_count) {
  if (current_derived_store() == nullptr) return std::make_shared<const FoldBasis>(fold_basis(model, fold, mode_count));
  KeyWriter k;
  k.add(mode_count);
  return shared_derived<FoldBasis>("folding structure modes\n" + assembly::folding_structure_key(model, fold) + k.text(),
                                   [&] { return fold_basis(model, fold, mode_count); });
}

}  // namespace

FlutterModel folding_flutter_model(const assembly::FoldingStructure& s, double structural_damping,
                                   double reference_semichord, const FoldingAeroOptions& options) {
  return flutter_model_of({s.mass, s.stiffness, s.retained_names, s.strips}, structural_damping, reference_semichord,
                          options);
}

FoldingFlutterResult run_folding_flutter(const FoldingModel& model, const FoldingFlutterRequest& q,
                                         std::ostream* progress, int jobs) {
  // Fold angles are independent: up to `jobs` of them at once, the remaining threads shared by each one's
  // k-method eigen-solutions and p-k roots. Results by index, progress lines in fold order.
  const std::size_t nf = q.fold_angles.size();
  jobs = std::max(jobs, 1);
  const int inner = nf >= static_cast<std::size_t>(jobs) ? 1 : std::max(1, jobs / static_cast<int>(std::max<std::size_t>(nf, 1)));
  FoldingFlutterResult out;
  out.points.resize(nf);
  DerivedStore* const store = current_derived_store();  // this thread's: installed on the workers too
  const auto run_fold = [&](std::size_t index) {
    const ScopedDerivedStore shared(store);
    const double fold = q.fold_angles[index];
    FoldingFlutterPoint p;
    p.fold_angle = fold;
    const auto basis = shared_fold_basis(model, fold, q.in_vacuo_modes);
    p.in_vacuo = basis->in_vacuo;
    p.strips = basis->condensed.strips;
    const auto fm = flutter_model_of(basis->condensed.ref(), q.structural_damping, q.reference_semichord,
                                     FoldingAeroOptions{q.bending_slope_term});
    p.reference_semichord = fm.reference_semichord();
    p.coordinates = q.modal_basis > 0 ? q.modal_basis : static_cast<int>(fm.size());
    // Name flutter roots by the in-vacuo mode they contain most; the condensed model's in-vacuo modes are
    // those of assembly::folding_normal_modes (same K and M), ascending.
    for (const auto& m : p.in_vacuo.modes) p.mode_names.push_back(m.name);
    if (q.k_method) {
      KMethodOptions ko;
      ko.reduced_frequencies = q.reduced_frequencies;
      ko.density = q.density;
      ko.modal_basis = q.modal_basis;
      ko.mode_names = p.mode_names;
      ko.jobs = inner;
      p.k = solve_k_method(fm, ko);
    }
    if (q.pk_method) {
      PkOptions po;
      po.velocities = q.airspeeds;
      po.density = q.density;
      po.modal_basis = q.modal_basis;
      po.mode_count = q.in_vacuo_modes;
      po.mode_names = p.mode_names;
      po.jobs = inner;
      p.pk = solve_pk_method(fm, po);
    }
    p.divergence = solve_divergence(fm, q.density);
    out.points[index] = std::move(p);
  };
  const auto report = [&](std::size_t index) {
    const FoldingFlutterPoint& p = out.points[index];
    const double fold = p.fold_angle;
    if (progress) {
      const auto speed = [](const FlutterResult& r) {
        return r.flutter >= 0 ? fmt::format("{:.1f} m/s", r.crossings[static_cast<std::size_t>(r.flutter)].velocity)
                              : std::string("none");
      };
      *progress << fmt::format("flutter: fold {:5.1f} deg: k-method flutter {}, p-k flutter {}, divergence {}\n",
                               fold / kDegToRad, q.k_method ? speed(p.k) : "-", q.pk_method ? speed(p.pk) : "-",
                               p.divergence.found ? fmt::format("{:.1f} m/s", p.divergence.velocity) : "none");
    }
  };
  parallel_for(nf, jobs, run_fold, report);
  // the summary absorbs the points in fold order, whatever the thread count
  for (const auto& p : out.points) {
    if (q.k_method) absorb(out.summary, p.k.summary);
    if (q.pk_method) absorb(out.summary, p.pk.summary);
    absorb(out.summary, p.divergence.summary);
    ++out.summary.counters.points;
  }
  out.notes.push_back(assembly::folding_delta3_note());
  return out;
}

FoldingFlutterResult run(const FoldingModel& model, const FoldingFlutterRequest& request, std::ostream* progress, int jobs) {
  return run_folding_flutter(model, request, progress, jobs);
}

}  // namespace ff::analysis
