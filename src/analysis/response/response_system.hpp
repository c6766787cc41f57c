// Linear aeroelastic response problem of DFAL18 (eq. 193): a flutter model at one flight condition, its gust
// data, output channels and forcing sampled on a time grid; shared by the transfer-function and state-space methods.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "analysis/flutter/flutter_model.hpp"
#include "analysis/response/gust.hpp"
#include "core/units.hpp"
#include "data/gust.hpp"  // TimeGrid, ResponseHistory

namespace ff::analysis {

/// How a vertical gust reaches one strip of the model.
struct GustStripData {
  /// Share of an upward gust normal to the strip (the strip normal's z component with sign reversed
  /// into "up": 1 for the wing and blade 1, 1/2 for blades 2 and 3: the report's 1/2 Delta Y, eq. 214).
  double gust_factor = 1.0;
  /// Streamwise position of the strip's leading edge [m], aft positive; the gust front reaches the
  /// most forward leading edge at t = 0 and a strip x later after (x - x_min) / V.
  double leading_edge_x = 0.0;
};

/// An output channel y_c = C_c q.
struct ResponseChannel {
  std::string name;
  Dim dim = dim::none;
};

/// The response problem in the flutter model's coordinates q (usually in-vacuo modal coordinates).
struct ResponseSystem {
  FlutterModel model;
  double speed = 0.0;    ///< V [m/s], > 0
  double density = 0.0;  ///< rho [kg/m^3], > 0
  /// One entry per model strip, or empty when the system takes no gust.
  std::vector<GustStripData> gust;
  /// n_out x n output matrix (loads, deflections); may have no rows.
  Eigen::MatrixXd outputs;
  std::vector<ResponseChannel> channels;
};

/// Throws std::invalid_argument naming the problem (speed, density, gust size, output size).
void validate(const ResponseSystem& s);

/// Scalar time function of a generalized-force input.
struct TimeFunction {
  enum class Kind { step, one_minus_cosine, table };
  Kind kind = Kind::step;
  double amplitude = 1.0;  ///< step value, or 1-cosine peak
  double duration = 0.0;   ///< 1-cosine: A/2 (1 - cos(2 pi t / T)) for 0 <= t <= T [s]
  std::vector<double> times, values;  ///< table: linear between samples, 0 before, held after
  [[nodiscard]] double operator()(double t) const;
};

/// A generalized force F(t) = shape * f(t) on the coordinates q.
struct ForceInput {
  Eigen::VectorXd shape;
  TimeFunction time_function;
};

/// What drives the response: a vertical gust (needs ResponseSystem::gust) and/or generalized forces.
struct Excitation {
  bool has_gust = false;
  DiscreteGust gust;
  std::vector<ForceInput> forces;
};

/// Inputs of both methods: one per gust strip (the gust velocity w_g [m/s] reaching that strip, positive
/// up) when the excitation has a gust, then one per force input (its time function).
struct SampledInputs {
  Eigen::MatrixXd samples;  ///< n_in x (steps + 1)
  int gust_inputs = 0;      ///< the first gust_inputs rows are strip gust velocities
};
[[nodiscard]] SampledInputs sample_inputs(const ResponseSystem& s, const Excitation& e, const TimeGrid& g);

/// Quasi-steady generalized force per unit input (n x n_in): for a gust strip eq. 214's lift
/// rho V a b dY cos(sweep) (gust factor) per unit w_g, at the quarter chord (the steady strip matrix's alpha
/// column times q / V); for a force input its shape.
[[nodiscard]] Eigen::MatrixXd quasi_steady_input_forces(const ResponseSystem& s, const Excitation& e);

}  // namespace ff::analysis
