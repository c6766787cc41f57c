// Validation of the flutter model and assembly of its aerodynamic matrices from strips.
#include "analysis/flutter/flutter_model.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/decompositions.hpp"
#include "core/diagnostics.hpp"
#include "core/units.hpp"

namespace ff::analysis {
namespace {

// Relative asymmetry accepted in M and K: round-off of an assembled or condensed matrix, far below any
// physical asymmetry.
constexpr double kSymmetryTol = 1e-9;
// Eigenvalues of K above -this * max eigenvalue count as zero (rigid-body modes of a free structure).
constexpr double kSemidefiniteTol = 1e-9;

std::string dims(const Eigen::MatrixXd& m) { return fmt::format("{} x {}", m.rows(), m.cols()); }

void issue(Diagnostics& d, std::string key, std::string expected, std::string found) {
  d.add({"", 0, "flutter_model." + std::move(key), std::move(expected), std::move(found)});
}

double asymmetry(const Eigen::MatrixXd& m) {
  const double scale = m.cwiseAbs().maxCoeff();
  return scale > 0.0 ? (m - m.transpose()).cwiseAbs().maxCoeff() / scale : 0.0;
}

}  // namespace

FlutterModel::FlutterModel(FlutterModelData data) : data_(std::move(data)) {
  Diagnostics d;
  const Eigen::Index n = data_.mass.rows();
  if (n == 0 || data_.mass.cols() != n) issue(d, "mass", "a non-empty square matrix", dims(data_.mass));
  if (data_.stiffness.rows() != n || data_.stiffness.cols() != n)
    issue(d, "stiffness", fmt::format("{} x {} (the size of the mass matrix)", n, n), dims(data_.stiffness));
  d.throw_if_any();
  if (!data_.mass.allFinite()) issue(d, "mass", "finite entries", "NaN or infinity");
  if (!data_.stiffness.allFinite()) issue(d, "stiffness", "finite entries", "NaN or infinity");
  d.throw_if_any();
  if (const double s = asymmetry(data_.mass); s > kSymmetryTol)
    issue(d, "mass", "a symmetric matrix", fmt::format("relative asymmetry {:.3g}", s));
  else if (Eigen::LLT<Eigen::MatrixXd>(data_.mass).info() != Eigen::Success)
    issue(d, "mass", "a positive definite matrix", "a matrix without a Cholesky factor");
  if (const double s = asymmetry(data_.stiffness); s > kSymmetryTol)
    issue(d, "stiffness", "a symmetric matrix", fmt::format("relative asymmetry {:.3g}", s));
  if (!(data_.structural_damping >= 0.0) || !std::isfinite(data_.structural_damping))
    issue(d, "structural_damping", "a finite value >= 0", fmt::format("{}", data_.structural_damping));
  if (data_.modal_damping.size() > static_cast<std::size_t>(n))
    issue(d, "modal_damping", fmt::format("at most {} values (one per mode)", n),
          fmt::format("{} values", data_.modal_damping.size()));
  for (std::size_t j = 0; j < data_.modal_damping.size(); ++j)
    if (!(data_.modal_damping[j] >= 0.0) || !std::isfinite(data_.modal_damping[j]))
      issue(d, fmt::format("modal_damping[{}]", j), "a finite value >= 0", fmt::format("{}", data_.modal_damping[j]));
  if (!(data_.reference_semichord > 0.0) || !std::isfinite(data_.reference_semichord))
    issue(d, "reference_semichord", "a length > 0", fmt::format("{}", data_.reference_semichord));
  if (!data_.dof_labels.empty() && data_.dof_labels.size() != static_cast<std::size_t>(n))
    issue(d, "dof_labels", fmt::format("{} labels (one per coordinate) or none", n),
          fmt::format("{} labels", data_.dof_labels.size()));
  for (std::size_t i = 0; i < data_.strips.size(); ++i) {
    const auto& s = data_.strips[i];
    const std::string key = fmt::format("strips[{}]", i);
    if (!(s.section.semichord > 0.0) || !std::isfinite(s.section.semichord))
      issue(d, key + ".semichord", "a length > 0", fmt::format("{}", s.section.semichord));
    if (!(s.section.width > 0.0) || !std::isfinite(s.section.width))
      issue(d, key + ".width", "a length > 0", fmt::format("{}", s.section.width));
    if (!(std::abs(s.section.sweep) < 0.5 * kPi))
      issue(d, key + ".sweep", "|sweep| < 90 deg", fmt::format("{} deg", s.section.sweep / kDegToRad));
    if (!(s.section.lift_curve_slope > 0.0) || !std::isfinite(s.section.lift_curve_slope))
      issue(d, key + ".lift_curve_slope", "a slope > 0 per rad", fmt::format("{}", s.section.lift_curve_slope));
    if (!std::isfinite(s.section.elastic_axis))
      issue(d, key + ".elastic_axis", "a finite position in semichords", fmt::format("{}", s.section.elastic_axis));
    if (s.motion.rows() != 2 || s.motion.cols() != n)
      issue(d, key + ".motion", fmt::format("2 x {} (plunge and pitch per coordinate)", n), dims(s.motion));
    else if (!s.motion.allFinite())
      issue(d, key + ".motion", "finite entries", "NaN or infinity");
  }
  d.throw_if_any();

  const SymmetricEigen ev = generalized_symmetric_eigen(data_.stiffness, data_.mass);
  if (!ev.ok) throw SolverError("flutter model: in-vacuo eigenproblem K x = w^2 M x failed");
  const Eigen::VectorXd& w2 = ev.values;
  const double w2max = std::max(w2.cwiseAbs().maxCoeff(), 1e-300);
  if (w2.minCoeff() < -kSemidefiniteTol * w2max)
    issue(d, "stiffness", "a positive semidefinite matrix",
          fmt::format("in-vacuo eigenvalue omega^2 = {:.6g} (rad/s)^2", w2.minCoeff()));
  d.throw_if_any();
  omega_ = w2.cwiseMax(0.0).cwiseSqrt();
  phi_ = ev.vectors;

  Eigen::MatrixXd damping = data_.structural_damping * data_.stiffness;
  if (!data_.modal_damping.empty()) {
    const auto m = static_cast<Eigen::Index>(data_.modal_damping.size());
    Eigen::VectorXd gw2(m);
    for (Eigen::Index j = 0; j < m; ++j) gw2(j) = data_.modal_damping[j] * w2(j) * (w2(j) > 0.0 ? 1.0 : 0.0);
    const Eigen::MatrixXd mp = data_.mass * phi_.leftCols(m);
    damping += mp * gw2.asDiagonal() * mp.transpose();
  }
  complex_stiffness_ = data_.stiffness.cast<std::complex<double>>();
  complex_stiffness_.imag() = damping;
  stacked_motion_.resize(2 * static_cast<Eigen::Index>(data_.strips.size()), n);
  for (std::size_t i = 0; i < data_.strips.size(); ++i)
    stacked_motion_.middleRows(2 * static_cast<Eigen::Index>(i), 2) = data_.strips[i].motion;
}

namespace {
// sum_i T_i^T R_i T_i with R_i = scale(i) R(k_i) strip i's 2 x 2 matrix: G = [.. T_i^T R_i ..] (n x 2S, cheap), then
// G T in one real product (a complex n x 2S matrix is a real 2n x 2S one with Re and Im rows interleaved; T is real).
template <class StripMatrix>
Eigen::MatrixXcd congruence_sum(const Eigen::MatrixXd& stacked, Eigen::Index n, const StripMatrix& strip_matrix) {
  const Eigen::Index s2 = stacked.rows();
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(n, n);
  if (s2 == 0) return a;
  Eigen::MatrixXcd g(n, s2);
  for (Eigen::Index c = 0; c < s2; c += 2) {
    const Eigen::Matrix2cd r = strip_matrix(static_cast<std::size_t>(c / 2));
    g.middleCols(c, 2).noalias() = stacked.middleRows(c, 2).transpose().cast<std::complex<double>>() * r;
  }
  Eigen::Map<Eigen::MatrixXd> ar(reinterpret_cast<double*>(a.data()), 2 * n, n);
  const Eigen::Map<const Eigen::MatrixXd> gr(reinterpret_cast<const double*>(g.data()), 2 * n, s2);
  ar.noalias() = gr * stacked;
  return a;
}
}  // namespace

Eigen::MatrixXcd FlutterModel::aero_matrix(double k, double density) const {
  if (!(k > 0.0)) throw std::invalid_argument(fmt::format("aero_matrix: reduced frequency must be > 0, found {}", k));
  return congruence_sum(stacked_motion_, size(), [&](std::size_t i) {
    const auto& s = data_.strips[i];
    const double ki = k * s.section.semichord / data_.reference_semichord;
    const double f = density * (s.section.semichord / ki) * (s.section.semichord / ki);
    return Eigen::Matrix2cd(f * aero::strip_force_matrix(s.section, ki));
  });
}

Eigen::MatrixXcd FlutterModel::aero_matrix_v2(double k, double density) const {
  if (!(k >= 0.0)) throw std::invalid_argument(fmt::format("aero_matrix_v2: reduced frequency must be >= 0, found {}", k));
  return congruence_sum(stacked_motion_, size(), [&](std::size_t i) {
    const auto& s = data_.strips[i];
    const double ki = k * s.section.semichord / data_.reference_semichord;
    return Eigen::Matrix2cd(density * aero::strip_force_matrix(s.section, ki));
  });
}

Eigen::MatrixXd FlutterModel::steady_aero_matrix() const {
  const Eigen::Index n = size();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (const auto& s : data_.strips) a.noalias() += s.motion.transpose() * (aero::strip_steady_matrix(s.section) * s.motion);
  return a;
}

FlutterModel FlutterModel::modal_reduction(int m, const std::vector<std::string>& mode_names) const {
  const Eigen::Index n = size();
  if (m < 1 || m > n)
    throw std::invalid_argument(fmt::format("modal_reduction: mode count must be 1..{}, found {}", n, m));
  const Eigen::MatrixXd p = phi_.leftCols(m);
  FlutterModelData r;
  r.mass = p.transpose() * data_.mass * p;
  r.mass = 0.5 * (r.mass + r.mass.transpose()).eval();
  r.stiffness = p.transpose() * data_.stiffness * p;
  r.stiffness = 0.5 * (r.stiffness + r.stiffness.transpose()).eval();
  r.structural_damping = data_.structural_damping;
  for (std::size_t j = 0; j < data_.modal_damping.size() && j < static_cast<std::size_t>(m); ++j)
    r.modal_damping.push_back(data_.modal_damping[j]);
  r.reference_semichord = data_.reference_semichord;
  for (const auto& s : data_.strips) r.strips.push_back({s.section, s.motion * p, s.name});
  for (int j = 0; j < m; ++j)
    r.dof_labels.push_back(static_cast<std::size_t>(j) < mode_names.size() ? mode_names[j] : fmt::format("mode {}", j + 1));
  return FlutterModel(std::move(r));
}

Eigen::Index FlutterModel::rigid_mode_count() const {
  const double highest = omega_.size() > 0 ? omega_.maxCoeff() : 0.0;
  Eigen::Index count = 0;
  for (Eigen::Index j = 0; j < omega_.size(); ++j)
    if (omega_(j) <= kRigidFrequencyFraction * highest) ++count;
  return count;
}

}  // namespace ff::analysis
