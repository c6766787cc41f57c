// Mode tracking and crossings of the flutter solvers (their results: data/flutter.hpp).
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "analysis/flutter/flutter_model.hpp"
#include "data/flutter.hpp"  // FlutterPoint, TrackedMode, FlutterCrossing, FlutterResult

namespace ff::analysis {

/// Modal assurance criterion |a^H b|^2 / (|a|^2 |b|^2).
[[nodiscard]] double mac(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b);

/// Assigns new roots to tracked ones by greatest MAC first; returns for each previous root the index of
/// its new root (a permutation; greedy on the MAC matrix).
[[nodiscard]] std::vector<int> track_by_mac(const std::vector<Eigen::VectorXcd>& previous,
                                            const std::vector<Eigen::VectorXcd>& current);
/// The same for shapes stored as columns (the MAC matrix from one product).
[[nodiscard]] std::vector<int> track_by_mac(const Eigen::MatrixXcd& previous, const Eigen::MatrixXcd& current);

/// Name of a shape q of `model`: with mode_names, the in-vacuo mode of largest |Phi^T M q| (Phi
/// mass-normalised); else the dof label of largest |q_i|; else "mode <fallback_index + 1>".
[[nodiscard]] std::string dominant_content(const FlutterModel& model, const Eigen::VectorXcd& q,
                                           const std::vector<std::string>& mode_names, int fallback_index);

/// Makes repeated names unique ("torsion", "torsion (2)").
void make_names_unique(std::vector<TrackedMode>& modes);

/// Fills result.crossings and result.flutter from the tracked curves (linear interpolation in g between
/// consecutive valid points).
void find_crossings(FlutterResult& result);

}  // namespace ff::analysis
