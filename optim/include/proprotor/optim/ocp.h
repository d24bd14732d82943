#pragma once
/// @file Plain-data description of a maneuver optimal control problem (paper eq. 6), kept apart
/// from the solver. Time is scaled, t = tau T_f with tau in [0, 1]; the shooting arcs and the
/// control knots are fixed in tau, so a free final time stretches them.
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace proprotor::optim {

class FlowMap;

/// Time-scale class of a state, read by the hybrid single-multiple shooting method (paper
/// section 4): slow states are glued at every arc boundary, fast states are carried from arc to
/// arc by single shooting.
enum class TimeScale { kSlow, kFast };

/// Infinity used for absent bounds.
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// One state component.
struct StateSpec {
  std::string name;                     ///< unique name, must match the FlowMap's state_names()
  double lower = -kInfinity;            ///< bound enforced at every arc boundary tau_1..tau_N
  double upper = kInfinity;             ///< (state units); use a PathConstraint for in-arc samples
  TimeScale time_scale = TimeScale::kSlow;  ///< slow: glued in DSMS; fast: single-shot in DSMS
  double initial_value = 0.0;           ///< x(0) when fixed; the guess when free (state units)
  bool initial_free = false;            ///< true: x(0) is a decision variable in [initial_lower, initial_upper]
  double initial_lower = -kInfinity;    ///< bounds on a free x(0)
  double initial_upper = kInfinity;
  double typical = 1.0;                 ///< typical magnitude (> 0): scaling and FD step size
  double perturbation = 0.0;            ///< absolute FD step (state units); 0 = relative to typical
};

/// One control channel. The control is a cubic spline per arc through knots_per_arc knots
/// (see ArcControl), continuous across arcs; bounds apply to the knot values.
struct ControlSpec {
  std::string name;           ///< unique name, must match the FlowMap's control_names()
  double lower = -kInfinity;  ///< knot-value bounds (control units); use a PathConstraint on the
  double upper = kInfinity;   ///< control's name to bound the spline between knots
  double guess = 0.0;         ///< constant initial guess (control units)
  double typical = 1.0;       ///< typical magnitude (> 0): scaling and FD step size
  double perturbation = 0.0;  ///< absolute FD step (control units); 0 = relative to typical
  /// Bound on |du/dt| (control units / s), e.g. an actuator's rate limit; infinity = none. Imposed
  /// on each arc's spline at its knots and knot-interval midpoints, from both sides of an arc
  /// boundary (the spline is only C0 there), as the rows |du/dtau| <= rate_limit T_f, linear in
  /// the knots and T_f.
  double rate_limit = kInfinity;
};

/// Final time T_f (s).
struct FinalTimeSpec {
  bool free = false;            ///< true: T_f is a decision variable in [lower, upper]
  double value = 1.0;           ///< fixed T_f, or the initial guess when free (s), > 0
  double lower = 0.0;           ///< bounds when free (s); lower > 0 is required when free
  double upper = kInfinity;
  double typical = 0.0;         ///< scaling / FD magnitude (s); 0 = value
};

/// Where a boundary quantity is taken.
enum class BoundaryPoint { kInitial, kFinal };

/// lower <= q(point) <= upper on a named quantity q (a state, a control or a FlowMap output);
/// lower == upper makes it an equality.
struct BoundaryConstraint {
  std::string quantity;
  BoundaryPoint point = BoundaryPoint::kFinal;
  double lower = -kInfinity;
  double upper = kInfinity;
  double typical = 0.0;  ///< row scaling magnitude; 0 = the state's/control's typical, or 1
  /// > 1 (final point, a state or output): the row is the mean of the quantity over
  /// mean_samples equally spaced samples ending at T_f, tau_j = 1 - mean_window_tau j /
  /// mean_samples, j = 0 .. mean_samples - 1. Over one period of an oscillation, K such samples
  /// cancel its harmonics 1 .. K-1 exactly: a terminal rate is then the rigid-body rate, not the
  /// rotor's N/rev vibration on it, whose phase at T_f would otherwise make the row a rapidly
  /// oscillating function of everything that moves the rotor azimuth (docs/maneuvers.md).
  int mean_samples = 1;
  double mean_window_tau = 0.0;  ///< window length in tau, in (0, the last arc's length]
};

/// The sample times (tau) of a terminal mean, T_f first: 1 - mean_window_tau j / mean_samples,
/// j = 0 .. mean_samples - 1; empty for a point constraint (mean_samples <= 1).
std::vector<double> terminal_mean_taus(const BoundaryConstraint& c);

/// lower <= q(t) <= upper on a named quantity at samples_per_arc points per arc, equally spaced
/// in time: tau_k + j (tau_{k+1} - tau_k)/samples_per_arc, j = 1..samples_per_arc (j = 0 too on
/// the first arc), so every arc end is sampled once. A sample at t = 0 or T_f that a point
/// BoundaryConstraint on the same quantity holds within these bounds is implied by it and is not
/// a row (two rows with one gradient would make the Jacobian rank-deficient).
struct PathConstraint {
  std::string quantity;
  double lower = -kInfinity;
  double upper = kInfinity;
  int samples_per_arc = 4;
  double typical = 0.0;  ///< row scaling magnitude; 0 = the state's/control's typical, or 1
};

/// Mayer term weight * q(point) on a named quantity (state, control or output).
struct MayerTerm {
  std::string quantity;
  BoundaryPoint point = BoundaryPoint::kFinal;
  double weight = 1.0;
};

/// Lagrange term weight * int_0^{T_f} y(t) dt on a named FlowMap output (the FlowMap integrates
/// it as a quadrature; outputs may depend on u and du/dt).
struct LagrangeTerm {
  std::string output;
  double weight = 1.0;
};

/// The maneuver optimal control problem
///   min  J = w_T T_f + sum Mayer + sum Lagrange + (1/T_f) int_0^{T_f} u_dot^T W u_dot dt
///   s.t. x' = f(t, x, u, u_dot) (the FlowMap), x(0) fixed or free in bounds, T_f fixed or free,
///        state bounds at arc boundaries, boundary constraints at 0 and T_f, path constraints.
/// The control-rate term is the paper's eq. (19) penalty; with t = tau T_f it equals
/// (1/T_f^2) int_0^1 u_tau^T W u_tau dtau and is evaluated exactly (Gauss quadrature on the spline).
struct OptimalControlProblem {
  std::vector<StateSpec> states;
  std::vector<ControlSpec> controls;
  FinalTimeSpec final_time;
  int num_arcs = 10;                   ///< shooting arcs N >= 1 (uniform in tau unless arc_boundaries)
  std::vector<double> arc_boundaries;  ///< optional, N+1 strictly increasing values from 0 to 1
  int knots_per_arc = 4;               ///< spline knots per arc (>= 2; shared at arc boundaries)
  Eigen::MatrixXd control_rate_weight; ///< W, n_u x n_u symmetric positive semidefinite; empty = 0
  double final_time_weight = 0.0;      ///< w_T (1/s): 1 for minimum time
  std::vector<MayerTerm> mayer_terms;
  std::vector<LagrangeTerm> lagrange_terms;
  std::vector<BoundaryConstraint> boundary_constraints;
  std::vector<PathConstraint> path_constraints;
  double objective_typical = 1.0;      ///< typical |J| (> 0), for objective scaling

  /// Number of states n_x.
  int num_states() const { return static_cast<int>(states.size()); }
  /// Number of controls n_u.
  int num_controls() const { return static_cast<int>(controls.size()); }
  /// Arc boundaries tau_0 = 0 < ... < tau_N = 1 (uniform when arc_boundaries is empty).
  std::vector<double> arc_grid() const;
  /// Index of the named state, or -1.
  int state_index(const std::string& name) const;
  /// Index of the named control, or -1.
  int control_index(const std::string& name) const;
};

/// Checks the problem alone: sizes, unique names, bounds with lower <= upper, finite values where
/// required, guesses inside bounds, W symmetric PSD, a valid arc grid.
/// @throws std::invalid_argument whose message names the offending item.
void validate_problem(const OptimalControlProblem& problem);

/// validate_problem() plus cross-checks against the flow map: state and control names and order
/// equal the FlowMap's, every named quantity in constraints and costs exists, Lagrange terms name
/// outputs.
/// @throws std::invalid_argument whose message names the offending item.
void validate_problem(const OptimalControlProblem& problem, const FlowMap& flow);

}  // namespace proprotor::optim
