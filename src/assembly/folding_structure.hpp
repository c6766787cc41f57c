// Wing-pylon-three-blade finite-element beam structure of the report's folding flutter analysis DFAL17
// (AFFDL-TR-71-7 II.B.1, Figures 19-23) built from a FoldingModel (data/folding_model.hpp): assembly with
// the fold angle as input, condensation to the retained coordinates (eq. 180), flexibility and dumbbell forms
// (eqs. 181-186), dumbbell mass (eqs. 156-162), strips.
//
// Axes (the report's reference system, eq. 170 ff.): x spanwise outboard (starboard), y aft (free stream),
// z down. The rotor shaft points forward (-y) from the conversion axis; the rotor plane is x-z. Blade k lies
// at azimuth psi_k = 2 pi k / N with radial unit vector e_r = (cos psi, 0, -sin psi) (blade 1 outboard
// along x, blade 2 up and inboard, as the report's element rotations alpha 180, psi +-60 give). Blades fold
// knife-like about e_r x y (the in-rotor-plane axis normal to the blade: the report's z'' axis of the beta
// rotation), so a positive fold swings the blade aft toward the nacelle, in its own chord plane.
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "data/flutter.hpp"  // FoldingStrip, FoldingModes
#include "data/folding_model.hpp"
#include "structure/beam_element.hpp"

namespace ff::assembly {

/// Why the folding analyses (DFAL17 flutter, DFAL18 gust) leave the rotor's delta-3 out (their summary note).
[[nodiscard]] const char* folding_delta3_note();

/// Dumbbell (eq. 161) of a mass station: the 2x2 mass on (delta, xi) and the chordwise/spanwise mass.
struct Dumbbell {
  double mass = 0;     ///< m [kg]
  double unbalance = 0;  ///< S [kg m]: m times the cg distance AFT of the elastic axis (see docs)
  double inertia = 0;  ///< I_e [kg m^2] about the elastic axis
};

/// Geometry of one blade's fold hinge and tip (global axes), for the control-load stations and the tip deflections
/// of the folding response (docs/THEORY.md, Folding response: control loads, blade tip deflections).
struct FoldingBladeFrame {
  Eigen::Vector3d inboard_pitch_axis = Eigen::Vector3d::Zero();   ///< e_r: the hub segment's feathering axis
  Eigen::Vector3d outboard_pitch_axis = Eigen::Vector3d::Zero();  ///< cos f e_r + sin f y: the folded blade's span
  Eigen::Vector3d fold_axis = Eigen::Vector3d::Zero();            ///< the strip normal n (normal to both pitch axes)
  Eigen::Vector3d in_plane = Eigen::Vector3d::Zero();      ///< y x e_r: in the rotor plane, toward the next blade
  Eigen::Vector3d out_of_plane = Eigen::Vector3d::Zero();  ///< sin f e_r - cos f y: normal to the blade in the plane
                                                           ///< of the shaft and the blade; forward (-y) at zero fold
  bool inboard_flexible = false;   ///< the inboard feathering spring is not rigid
  bool outboard_flexible = false;  ///< the outboard feathering spring is not rigid
  int hub_node = -1, tip_node = -1;  ///< frame nodes
};

struct FoldingStructure {
  double fold_angle = 0;
  structure::FrameModel frame;       ///< the assembled frame (global axes)
  structure::FrameSystem system;     ///< its independent DOFs (global axes; frame.assemble())
  int physical_dof_count = 0;        ///< 6 * nodes (186 + 18 for the default layout: see docs)
  /// Full model on the independent DOFs in node axes (normal-section strip axes (s, c, n) at strip nodes,
  /// the role of eqs. 177-179; global axes elsewhere):
  Eigen::MatrixXd full_stiffness;
  Eigen::MatrixXd full_mass;
  std::vector<std::string> full_dof_names;
  Eigen::MatrixXd axes_transformation;  ///< U3: q_global = U3 q_full
  std::vector<int> retained;            ///< indices into the full DOFs
  std::vector<std::string> retained_names;
  Eigen::MatrixXd stiffness;     ///< condensed to the retained coordinates (eq. 180)
  Eigen::MatrixXd mass;          ///< on the retained coordinates (holds all the mass)
  Eigen::MatrixXd recovery;      ///< q_full = recovery * q_retained (static)
  Eigen::MatrixXd flexibility;   ///< SIC (eq. 181), inverse of `stiffness`
  Eigen::MatrixXd dumbbell_transformation;  ///< U: q_retained = U q_dumbbell ((z, theta_x) -> (h1, h2), eq. 160)
  Eigen::MatrixXd dumbbell_flexibility;     ///< eq. 186, U4^T SIC U4 with U4 = U^-T (eq. 183)
  Eigen::MatrixXd dumbbell_stiffness;       ///< U^T K U
  Eigen::MatrixXd dumbbell_mass;            ///< eq. 162 (U^T M U)
  std::vector<std::string> dumbbell_names;
  std::vector<analysis::FoldingStrip> strips;
  std::vector<Dumbbell> wing_dumbbells;                ///< per wing station
  std::vector<std::vector<Dumbbell>> blade_dumbbells;  ///< per blade, per station
  double blade_mass = 0;  ///< [kg] one blade (fold hinge to tip)
  std::vector<FoldingBladeFrame> blade_frames;  ///< per blade
};

/// Exact key (core KeyWriter) of everything build_folding_structure(model, fold_angle) reads: every field of
/// the model and the fold angle. Equal keys give equal structures; a change to any field changes the key.
[[nodiscard]] std::string folding_structure_key(const analysis::FoldingModel& model, double fold_angle);

/// Builds and condenses the folding structure at a fold angle [rad] (0 = blades spread, pi/2 = folded).
/// Throws std::invalid_argument (bad input, zero-length element, unconnected node: names the item) or
/// ff::SolverError (singular stiffness, naming the DOF of the mechanism).
[[nodiscard]] FoldingStructure build_folding_structure(const analysis::FoldingModel& model, double fold_angle);

/// The structure through the current derived-model store (core ScopedDerivedStore: a study's cases, an
/// assembly::DerivedModelCache), key "folding structure" + folding_structure_key: built once per model and fold
/// angle, so a sweep over airspeed or density at one fold angle reuses it; built here when no store is installed.
[[nodiscard]] std::shared_ptr<const FoldingStructure> shared_folding_structure(const analysis::FoldingModel& model,
                                                                               double fold_angle);
/// The store key of shared_folding_structure (also DerivedModelCache::folding_structure's).
[[nodiscard]] std::string folding_structure_store_key(const analysis::FoldingModel& model, double fold_angle);

/// Eq. 180: successive single-coordinate elimination of every coordinate not in `kept` (returned in the
/// order of `kept`). Throws ff::SolverError naming the coordinate whose pivot vanishes.
[[nodiscard]] Eigen::MatrixXd eliminate_coordinates(const Eigen::MatrixXd& k, const std::vector<int>& kept,
                                                    const std::vector<std::string>& names);

/// Eq. 160: (delta, xi) = U1 (h1, h2) for dumbbell length d and h1-to-elastic-axis distance xbar.
[[nodiscard]] Eigen::Matrix2d dumbbell_matrix(double d, double xbar);
/// Eq. 162: dumbbell-coordinate mass U1^T [[m, S], [S, I_e]] U1.
[[nodiscard]] Eigen::Matrix2d dumbbell_mass_matrix(const Dumbbell& db, double d, double xbar);

[[nodiscard]] const char* folding_energy_group_name(analysis::FoldingEnergyGroup g);

/// In-vacuo modes of the condensed model.
[[nodiscard]] analysis::FoldingModes folding_normal_modes(const FoldingStructure& s, int count);
/// Modes versus fold angle (the report's Figures 40-41, Table IV).
[[nodiscard]] std::vector<analysis::FoldingModes> folding_modes_versus_fold(const analysis::FoldingModel& model,
                                                                            const std::vector<double>& fold_angles,
                                                                            int count);

/// Connectivity check used by the builder: every node must reach `root` through beams, rigid links or
/// joints. Throws std::invalid_argument naming the first unconnected node.
void check_frame_connected(int node_count, const std::vector<std::string>& node_names,
                           const std::vector<std::pair<int, int>>& connections, int root);

}  // namespace ff::assembly
