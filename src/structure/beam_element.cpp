// Space-frame beam element matrices, transformation and the frame assembler with rigid links and joints.
#include "structure/beam_element.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <fmt/format.h>

#include "core/decompositions.hpp"
#include "core/diagnostics.hpp"
#include "model/spanwise_table.hpp"  // gauss_rule

namespace ff::structure {

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

const std::array<std::string, 6>& node_dof_names() {
  static const std::array<std::string, 6> k{"translation X", "translation Y", "translation Z",
                                            "rotation about X", "rotation about Y", "rotation about Z"};
  return k;
}

Matrix12 beam_local_stiffness_part(const BeamStiffness& s, double L, BeamStiffnessPart part) {
  Matrix12 k = Matrix12::Zero();
  const double L2 = L * L;
  const double L3 = L2 * L;
  auto put2 = [&](int a, int b, double c) {
    k(a, a) += c;
    k(b, b) += c;
    k(a, b) -= c;
    k(b, a) -= c;
  };
  switch (part) {
    case BeamStiffnessPart::axial: put2(0, 6, s.ea / L); break;
    case BeamStiffnessPart::torsion: put2(3, 9, s.gj / L); break;
    case BeamStiffnessPart::bending_z: {
      // x-y plane: v (1, 7) and theta_z = v' (5, 11)
      const int d[4] = {1, 5, 7, 11};
      const double c = s.ei_z / L3;
      const double m[4][4] = {{12, 6 * L, -12, 6 * L},
                              {6 * L, 4 * L2, -6 * L, 2 * L2},
                              {-12, -6 * L, 12, -6 * L},
                              {6 * L, 2 * L2, -6 * L, 4 * L2}};
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) k(d[a], d[b]) += c * m[a][b];
      break;
    }
    case BeamStiffnessPart::bending_y: {
      // x-z plane: w (2, 8) and theta_y = -w' (4, 10)
      const int d[4] = {2, 4, 8, 10};
      const double c = s.ei_y / L3;
      const double m[4][4] = {{12, -6 * L, -12, -6 * L},
                              {-6 * L, 4 * L2, 6 * L, 2 * L2},
                              {-12, 6 * L, 12, 6 * L},
                              {-6 * L, 2 * L2, 6 * L, 4 * L2}};
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) k(d[a], d[b]) += c * m[a][b];
      break;
    }
  }
  return k;
}

Matrix12 beam_local_stiffness(const BeamStiffness& s, double length) {
  if (!(length > 0.0)) throw std::invalid_argument(fmt::format("beam element length must be > 0, found {}", length));
  Matrix12 k = Matrix12::Zero();
  for (auto p : {BeamStiffnessPart::axial, BeamStiffnessPart::torsion, BeamStiffnessPart::bending_y,
                 BeamStiffnessPart::bending_z})
    k += beam_local_stiffness_part(s, length, p);
  return k;
}

Eigen::Matrix3d beam_axes(const Eigen::Vector3d& xi, const Eigen::Vector3d& xj, const Eigen::Vector3d& reference) {
  const Eigen::Vector3d d = xj - xi;
  const double L = d.norm();
  const double scale = std::max({xi.norm(), xj.norm(), 1.0});
  if (!(L > 1e-12 * scale))
    throw std::invalid_argument(fmt::format("beam element has zero length (nodes at ({}, {}, {}) coincide)", xi.x(),
                                            xi.y(), xi.z()));
  const Eigen::Vector3d ex = d / L;
  Eigen::Vector3d ey = reference - reference.dot(ex) * ex;
  if (!(ey.norm() > 1e-9 * std::max(reference.norm(), 1e-300)))
    throw std::invalid_argument("beam reference vector is parallel to the element axis");
  ey.normalize();
  const Eigen::Vector3d ez = ex.cross(ey);
  Eigen::Matrix3d r;
  r.row(0) = ex.transpose();
  r.row(1) = ey.transpose();
  r.row(2) = ez.transpose();
  return r;
}

Matrix12 beam_transformation(const Eigen::Matrix3d& axes) {
  Matrix12 t = Matrix12::Zero();
  for (int b = 0; b < 4; ++b) t.block<3, 3>(3 * b, 3 * b) = axes;
  return t;
}

Matrix6 rigid_body_mass(double mass, const Eigen::Vector3d& offset, const Eigen::Matrix3d& inertia_about_cg) {
  // cg velocity = u + theta x r = u - skew(r) theta
  const Eigen::Matrix3d s = skew(offset);
  Matrix6 m;
  m.topLeftCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
  m.topRightCorner<3, 3>() = -mass * s;
  m.bottomLeftCorner<3, 3>() = mass * s;
  m.bottomRightCorner<3, 3>() = inertia_about_cg - mass * s * s;
  return m;
}

SectionMass rigid_section_mass(double m, const Eigen::Vector3d& offset, const Eigen::Matrix3d& j) {
  return rigid_body_mass(m, offset, j);
}

SectionMass strip_section_mass(double m, double y, double i_ea) {
  // KE = 1/2 [ m (u^2 + v^2 + w^2) + 2 m y w theta_x + I_ea theta_x^2 ]: a point y ahead (local +y) rises
  // (local +z) by y theta_x under a torsion theta_x about local x (z = x cross y).
  SectionMass s = SectionMass::Zero();
  s(0, 0) = s(1, 1) = s(2, 2) = m;
  s(2, 3) = s(3, 2) = m * y;
  s(3, 3) = i_ea;
  return s;
}

Eigen::Matrix<double, 6, 12> beam_section_interpolation(double xi, double L) {
  Eigen::Matrix<double, 6, 12> n = Eigen::Matrix<double, 6, 12>::Zero();
  const double x2 = xi * xi;
  const double x3 = x2 * xi;
  // linear
  n(0, 0) = 1 - xi;
  n(0, 6) = xi;
  n(3, 3) = 1 - xi;
  n(3, 9) = xi;
  // Hermite cubics and their derivatives d/dx = (1/L) d/dxi
  const double h1 = 1 - 3 * x2 + 2 * x3, h2 = L * (xi - 2 * x2 + x3), h3 = 3 * x2 - 2 * x3, h4 = L * (x3 - x2);
  const double d1 = (-6 * xi + 6 * x2) / L, d2 = 1 - 4 * xi + 3 * x2, d3 = (6 * xi - 6 * x2) / L,
               d4 = 3 * x2 - 2 * xi;
  // v with theta_z = v'
  n(1, 1) = h1;
  n(1, 5) = h2;
  n(1, 7) = h3;
  n(1, 11) = h4;
  n(5, 1) = d1;
  n(5, 5) = d2;
  n(5, 7) = d3;
  n(5, 11) = d4;
  // w with theta_y = -w'
  n(2, 2) = h1;
  n(2, 4) = -h2;
  n(2, 8) = h3;
  n(2, 10) = -h4;
  n(4, 2) = -d1;
  n(4, 4) = d2;
  n(4, 8) = -d3;
  n(4, 10) = d4;
  return n;
}

Matrix12 beam_local_mass(const SectionMass& section, double L, MassModel model) {
  Matrix12 m = Matrix12::Zero();
  if (model == MassModel::lumped) {
    m.topLeftCorner<6, 6>() = 0.5 * L * section;
    m.bottomRightCorner<6, 6>() = 0.5 * L * section;
    return m;
  }
  // 4-point Gauss-Legendre (model::gauss_rule) mapped to [0, 1]: exact to degree 7 (cubic x cubic = 6).
  const model::GaussRule g = model::gauss_rule(4);
  for (int k = 0; k < g.n; ++k) {
    const auto n = beam_section_interpolation(0.5 * (1.0 + g.x[k]), L);
    m += 0.5 * g.w[k] * L * n.transpose() * section * n;
  }
  return m;
}

// ---------------------------------------------------------------------------------------------------------
// FrameModel

void FrameModel::check_node(int node, const std::string& what) const {
  if (node < 0 || node >= node_count())
    throw std::invalid_argument(fmt::format("{}: node index {} does not exist ({} nodes)", what, node, node_count()));
}

int FrameModel::add_node(const Eigen::Vector3d& position, std::string name) {
  if (!position.allFinite()) throw std::invalid_argument("node '" + name + "': position is not finite");
  nodes_.push_back({position, std::move(name)});
  master_of_.push_back(-1);
  joint_of_.push_back(-1);
  fixed_.push_back({false, false, false, false, false, false});
  return node_count() - 1;
}

int FrameModel::add_beam(int node_i, int node_j, const BeamStiffness& s, const SectionMass& section_mass,
                         const Eigen::Vector3d& reference, MassModel mass_model, std::string name) {
  check_node(node_i, "beam '" + name + "'");
  check_node(node_j, "beam '" + name + "'");
  auto bad = [&](const char* what, double v) {
    throw std::invalid_argument(fmt::format("beam '{}': {} must be > 0, found {}", name, what, v));
  };
  if (!(s.ea > 0)) bad("EA", s.ea);
  if (!(s.gj > 0)) bad("GJ", s.gj);
  if (!(s.ei_y > 0)) bad("EI_y", s.ei_y);
  if (!(s.ei_z > 0)) bad("EI_z", s.ei_z);
  if (!section_mass.allFinite()) throw std::invalid_argument("beam '" + name + "': section mass is not finite");
  Beam b;
  b.node_i = node_i;
  b.node_j = node_j;
  b.stiffness = s;
  b.section_mass = section_mass;
  b.mass_model = mass_model;
  try {
    b.axes = beam_axes(nodes_[node_i].position, nodes_[node_j].position, reference);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("beam '{}' (nodes '{}' to '{}'): {}", name, nodes_[node_i].name,
                                            nodes_[node_j].name, e.what()));
  }
  b.length = (nodes_[node_j].position - nodes_[node_i].position).norm();
  b.name = std::move(name);
  beams_.push_back(std::move(b));
  return static_cast<int>(beams_.size()) - 1;
}

void FrameModel::add_point_mass(int node, double mass, const Eigen::Vector3d& offset, const Eigen::Matrix3d& j) {
  check_node(node, "point mass");
  if (!(mass >= 0) || !offset.allFinite() || !j.allFinite())
    throw std::invalid_argument(fmt::format("point mass at node '{}': mass must be >= 0 and finite, found {}",
                                            nodes_[node].name, mass));
  nodal_masses_.emplace_back(node, rigid_body_mass(mass, offset, j));
}

void FrameModel::add_nodal_mass(int node, const Matrix6& mass) {
  check_node(node, "nodal mass");
  nodal_masses_.emplace_back(node, mass);
}

void FrameModel::add_grounded_spring(int node, int dof, double k) {
  check_node(node, "grounded spring");
  if (dof < 0 || dof > 5) throw std::invalid_argument(fmt::format("grounded spring: DOF {} not in 0..5", dof));
  if (!(k >= 0) || !std::isfinite(k))
    throw std::invalid_argument(fmt::format("grounded spring at node '{}' ({}): stiffness must be >= 0, found {}",
                                            nodes_[node].name, node_dof_names()[dof], k));
  grounded_springs_.emplace_back(node, dof, k);
}

void FrameModel::add_rigid_link(int master, int slave) {
  check_node(master, "rigid link");
  check_node(slave, "rigid link");
  if (master == slave || master_of_[slave] != -1)
    throw std::invalid_argument("rigid link: node '" + nodes_[slave].name + "' is already dependent");
  for (int n = master; n != -1; n = master_of_[n])
    if (n == slave) throw std::invalid_argument("rigid link: cycle through node '" + nodes_[slave].name + "'");
  master_of_[slave] = master;
}

int FrameModel::add_joint(int node_a, int node_b, std::vector<Release> releases, std::string name) {
  check_node(node_a, "joint '" + name + "'");
  check_node(node_b, "joint '" + name + "'");
  const double gap = (nodes_[node_a].position - nodes_[node_b].position).norm();
  if (gap > 1e-9 * std::max(1.0, nodes_[node_a].position.norm()))
    throw std::invalid_argument("joint '" + name + "': nodes do not coincide");
  for (auto& r : releases) {
    if (!(r.axis.norm() > 0)) throw std::invalid_argument("joint '" + name + "': release axis is zero");
    r.axis.normalize();
    if (!(r.stiffness >= 0) || !std::isfinite(r.stiffness))
      throw std::invalid_argument(fmt::format("joint '{}' release '{}': spring must be >= 0 and finite, found {}",
                                              name, r.name, r.stiffness));
  }
  add_rigid_link(node_a, node_b);
  joints_.push_back({node_a, node_b, std::move(releases), std::move(name)});
  joint_of_[node_b] = static_cast<int>(joints_.size()) - 1;
  return static_cast<int>(joints_.size()) - 1;
}

void FrameModel::fix(int node, int dof) {
  check_node(node, "constraint");
  if (dof < 0 || dof > 5) throw std::invalid_argument(fmt::format("constraint: DOF {} not in 0..5", dof));
  fixed_[node][dof] = true;
}

Eigen::MatrixXd FrameModel::physical_stiffness() const {
  const int n = 6 * node_count();
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
  for (const auto& b : beams_) {
    const Matrix12 t = beam_transformation(b.axes);
    const Matrix12 kg = t.transpose() * beam_local_stiffness(b.stiffness, b.length) * t;
    const int idx[2] = {6 * b.node_i, 6 * b.node_j};
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) k.block<6, 6>(idx[r], idx[c]) += kg.block<6, 6>(6 * r, 6 * c);
  }
  for (const auto& [node, dof, kv] : grounded_springs_) k(6 * node + dof, 6 * node + dof) += kv;
  return k;
}

Eigen::MatrixXd FrameModel::physical_mass() const {
  const int n = 6 * node_count();
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  for (const auto& b : beams_) {
    const Matrix12 t = beam_transformation(b.axes);
    const Matrix12 mg = t.transpose() * beam_local_mass(b.section_mass, b.length, b.mass_model) * t;
    const int idx[2] = {6 * b.node_i, 6 * b.node_j};
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) m.block<6, 6>(idx[r], idx[c]) += mg.block<6, 6>(6 * r, 6 * c);
  }
  for (const auto& [node, mm] : nodal_masses_) m.block<6, 6>(6 * node, 6 * node) += mm;
  return m;
}

int FrameModel::release_dof_index(int joint, int release, const std::vector<std::pair<int, int>>& extra_fixed) const {
  int count = 0;
  for (int n = 0; n < node_count(); ++n) {
    if (master_of_[n] != -1) continue;
    for (int d = 0; d < 6; ++d) {
      bool f = fixed_[n][d];
      for (const auto& [en, ed] : extra_fixed) f = f || (en == n && ed == d);
      if (!f) ++count;
    }
  }
  for (int j = 0; j < joint; ++j) count += static_cast<int>(joints_[j].releases.size());
  return count + release;
}

FrameSystem FrameModel::assemble(const std::vector<std::pair<int, int>>& extra_fixed) const {
  FrameSystem sys;
  const int nn = node_count();
  // Columns: free DOFs of independent nodes, then joint releases.
  std::vector<std::array<int, 6>> col(nn);
  int ncol = 0;
  for (int n = 0; n < nn; ++n) {
    col[n].fill(-1);
    if (master_of_[n] != -1) {
      for (int d = 0; d < 6; ++d)
        if (fixed_[n][d])
          throw std::invalid_argument("constraint on node '" + nodes_[n].name +
                                      "', which is dependent (rigid link or joint); constrain its master");
      continue;
    }
    for (int d = 0; d < 6; ++d) {
      bool f = fixed_[n][d];
      for (const auto& [en, ed] : extra_fixed) f = f || (en == n && ed == d);
      if (f) continue;
      col[n][d] = ncol++;
      sys.dof_names.push_back("node '" + nodes_[n].name + "' " + node_dof_names()[d]);
    }
  }
  std::vector<std::vector<int>> release_col(joints_.size());
  for (std::size_t j = 0; j < joints_.size(); ++j)
    for (const auto& r : joints_[j].releases) {
      release_col[j].push_back(ncol++);
      sys.dof_names.push_back("joint '" + joints_[j].name + "' " + r.name);
    }
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(6 * nn, ncol);
  std::vector<int> done(nn, 0);
  std::function<void(int)> build = [&](int n) {
    if (done[n] == 2) return;
    FF_ASSERT(done[n] == 0, "rigid-link cycle");
    done[n] = 1;
    const int m = master_of_[n];
    if (m == -1) {
      for (int d = 0; d < 6; ++d)
        if (col[n][d] >= 0) t(6 * n + d, col[n][d]) = 1.0;
    } else {
      build(m);
      const Eigen::Vector3d r = nodes_[n].position - nodes_[m].position;
      Matrix6 g = Matrix6::Identity();
      g.topRightCorner<3, 3>() = -skew(r);
      t.middleRows(6 * n, 6) = g * t.middleRows(6 * m, 6);
      const int j = joint_of_[n];
      if (j >= 0)
        for (std::size_t k = 0; k < joints_[j].releases.size(); ++k)
          t.block(6 * n + 3, release_col[j][k], 3, 1) += joints_[j].releases[k].axis;
    }
    done[n] = 2;
  };
  for (int n = 0; n < nn; ++n) build(n);
  sys.stiffness = t.transpose() * physical_stiffness() * t;
  sys.mass = t.transpose() * physical_mass() * t;
  for (std::size_t j = 0; j < joints_.size(); ++j)
    for (std::size_t k = 0; k < joints_[j].releases.size(); ++k)
      sys.stiffness(release_col[j][k], release_col[j][k]) += joints_[j].releases[k].stiffness;
  // exact symmetry (round-off of the triple products)
  sys.stiffness = 0.5 * (sys.stiffness + sys.stiffness.transpose()).eval();
  sys.mass = 0.5 * (sys.mass + sys.mass.transpose()).eval();
  sys.transformation = std::move(t);
  return sys;
}

std::vector<std::array<double, 4>> FrameModel::beam_strain_energy(const Eigen::VectorXd& u) const {
  std::vector<std::array<double, 4>> out;
  for (const auto& b : beams_) {
    Eigen::Matrix<double, 12, 1> dg;
    dg.head<6>() = u.segment<6>(6 * b.node_i);
    dg.tail<6>() = u.segment<6>(6 * b.node_j);
    const Eigen::Matrix<double, 12, 1> dl = beam_transformation(b.axes) * dg;
    std::array<double, 4> e{};
    int i = 0;
    for (auto p : {BeamStiffnessPart::axial, BeamStiffnessPart::torsion, BeamStiffnessPart::bending_y,
                   BeamStiffnessPart::bending_z})
      e[i++] = 0.5 * dl.dot(beam_local_stiffness_part(b.stiffness, b.length, p) * dl);
    out.push_back(e);
  }
  return out;
}

namespace {
// Eigen-decomposition of K scaled by its diagonal (so the threshold does not depend on units).
struct ScaledSpectrum {
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
};
ScaledSpectrum scaled_stiffness_spectrum(const FrameSystem& sys, const std::string& context) {
  const Eigen::Index n = sys.stiffness.rows();
  Eigen::VectorXd d(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double kii = sys.stiffness(i, i);
    if (!(kii > 0.0))
      throw SolverError(fmt::format("{}: stiffness matrix is singular: mechanism in {} (no stiffness at all)",
                                    context, sys.dof_names[static_cast<std::size_t>(i)]));
    d(i) = 1.0 / std::sqrt(kii);
  }
  const Eigen::MatrixXd ks = d.asDiagonal() * sys.stiffness * d.asDiagonal();
  const SymmetricEigen es = symmetric_eigen(ks);
  FF_ASSERT(es.ok, "stiffness eigen-decomposition failed");
  return {es.values, d.asDiagonal() * es.vectors};
}
// Zero-energy threshold of the diagonally scaled K (eigenvalues are O(1) for a sound structure; round-off of
// the assembly leaves them at about n * eps * condition).
constexpr double kZeroEnergyTolerance = 1e-11;

[[noreturn]] void throw_mechanism(const FrameSystem& sys, const Eigen::VectorXd& v, const std::string& context) {
  Eigen::Index imax = 0;
  v.cwiseAbs().maxCoeff(&imax);
  throw SolverError(fmt::format(
      "{}: stiffness matrix is singular: mechanism in {} (it moves without strain energy; add a spring or "
      "constraint there)",
      context, sys.dof_names[static_cast<std::size_t>(imax)]));
}
}  // namespace

void check_no_mechanism(const FrameSystem& sys, const std::string& context) {
  if (sys.stiffness.rows() == 0) return;
  const auto sp = scaled_stiffness_spectrum(sys, context);
  if (sp.values(0) < kZeroEnergyTolerance) throw_mechanism(sys, sp.vectors.col(0), context);
}

FrameModes frame_normal_modes(const FrameSystem& sys, int count, int rigid_body_modes) {
  const Eigen::Index n = sys.stiffness.rows();
  FF_ASSERT(n > 0 && count > 0 && rigid_body_modes >= 0, "bad modal request");
  const auto sp = scaled_stiffness_spectrum(sys, "normal modes");
  int zero = 0;
  while (zero < n && sp.values(zero) < kZeroEnergyTolerance) ++zero;
  if (zero > rigid_body_modes) throw_mechanism(sys, sp.vectors.col(zero - 1), "normal modes");
  // Shift so that K + sigma M is positive definite; sigma is a small fraction of the smallest diagonal
  // ratio K_ii / M_ii (an upper bound of the lowest eigenvalue), so elastic modes keep full precision.
  double sigma = 0.0;
  if (rigid_body_modes > 0) {
    double ratio = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < n; ++i)
      if (sys.mass(i, i) > 0.0) ratio = std::min(ratio, sys.stiffness(i, i) / sys.mass(i, i));
    sigma = 1e-3 * ratio;
  }
  const Eigen::MatrixXd ks = sys.stiffness + sigma * sys.mass;
  // M x = mu (K + sigma M) x with mu = 1 / (omega^2 + sigma): K + sigma M is definite, M may be singular.
  const SymmetricEigen ges = generalized_symmetric_eigen(sys.mass, ks);
  if (!ges.ok)
    throw SolverError("normal modes: generalized eigenproblem failed (stiffness not positive definite)");
  const Eigen::VectorXd& mu = ges.values;
  const double mu_max = mu.maxCoeff();
  FF_ASSERT(mu_max > 0.0, "no DOF carries mass");
  int available = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (mu(i) > 1e-13 * mu_max) ++available;
  const int want = std::min(count + rigid_body_modes, available);
  FrameModes out;
  out.omega_squared.resize(want);
  out.shapes.resize(n, want);
  for (int k = 0; k < want; ++k) {
    const Eigen::Index i = n - 1 - k;
    out.omega_squared(k) = 1.0 / mu(i) - sigma;
    Eigen::VectorXd x = ges.vectors.col(i);
    x /= std::sqrt(x.dot(sys.mass * x));
    out.shapes.col(k) = x;
  }
  for (int k = 0; k < std::min(rigid_body_modes, want); ++k) out.omega_squared(k) = 0.0;
  return out;
}

Condensation static_condensation(const Eigen::MatrixXd& k, const std::vector<int>& kept) {
  const int n = static_cast<int>(k.rows());
  std::vector<int> omitted;
  std::vector<bool> is_kept(n, false);
  for (int i : kept) {
    FF_ASSERT(i >= 0 && i < n, "kept DOF out of range");
    is_kept[i] = true;
  }
  for (int i = 0; i < n; ++i)
    if (!is_kept[i]) omitted.push_back(i);
  const int a = static_cast<int>(kept.size());
  const int o = static_cast<int>(omitted.size());
  Eigen::MatrixXd kaa(a, a), kao(a, o), koo(o, o);
  for (int r = 0; r < a; ++r) {
    for (int c = 0; c < a; ++c) kaa(r, c) = k(kept[r], kept[c]);
    for (int c = 0; c < o; ++c) kao(r, c) = k(kept[r], omitted[c]);
  }
  for (int r = 0; r < o; ++r)
    for (int c = 0; c < o; ++c) koo(r, c) = k(omitted[r], omitted[c]);
  Condensation out;
  out.recovery = Eigen::MatrixXd::Zero(n, a);
  for (int r = 0; r < a; ++r) out.recovery(kept[r], r) = 1.0;
  if (o == 0) {
    out.reduced = kaa;
    return out;
  }
  Eigen::LDLT<Eigen::MatrixXd> ldlt(koo);
  if (ldlt.info() != Eigen::Success || ldlt.vectorD().cwiseAbs().minCoeff() <= 1e-14 * koo.diagonal().cwiseAbs().maxCoeff())
    throw SolverError("static condensation: the omitted-DOF stiffness block is singular (a mechanism among the "
                      "condensed DOFs)");
  const Eigen::MatrixXd x = -ldlt.solve(kao.transpose());  // u_o = x u_a
  for (int r = 0; r < o; ++r) out.recovery.row(omitted[r]) = x.row(r);
  out.reduced = kaa + kao * x;
  return out;
}

}  // namespace ff::structure
