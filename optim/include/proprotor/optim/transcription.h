#pragma once
/// @file Shooting transcriptions of an OptimalControlProblem into a nonlinear program (NLP):
/// direct single shooting (DSS, paper eqs. 10-11), direct multiple shooting (DMS, eqs. 12-13) and
/// direct single-multiple shooting (DSMS, eqs. 14-16). Independent of Ipopt.
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "proprotor/optim/flow_map.h"
#include "proprotor/optim/ocp.h"

namespace proprotor::optim {

/// The transcription (selected by option, same problem data).
enum class ShootingMethod {
  kSingle,          ///< DSS: no state is glued; the whole state is carried arc to arc
  kMultiple,        ///< DMS: every state is a variable at tau_1..tau_{N-1} and glued
  kSingleMultiple,  ///< DSMS: slow states are variables and glued, fast states carried
};
/// "dss", "dms" or "dsms".
const char* to_string(ShootingMethod method);

/// Finite-difference scheme for the arc Jacobians. A column whose step up fails is taken one-sided
/// from below (docs/optim.md, "Derivatives").
enum class FiniteDifference { kForward, kCentral };

/// Options of the transcription's derivative computation.
struct TranscriptionOptions {
  FiniteDifference scheme = FiniteDifference::kForward;
  /// Relative step; the step of a variable v is rel * max(|v|, typical) unless the spec sets an
  /// absolute perturbation. 0 = sqrt(eps) ~ 1.5e-8 (forward) or cbrt(eps) ~ 6.1e-6 (central).
  double relative_step = 0.0;
  /// Threads for arc integrations and FD columns (>= 1). Results are bit-identical for any count.
  int num_threads = 1;
  /// Approximate Jacobian for DSS/DSMS: treat the carried (non-glued) start states of arcs
  /// 1..N-1 as constants, i.e. drop the dependence of later arcs on earlier variables through the
  /// carried states. Saves n_carried FD integrations per arc (the cost the paper's DSMS argument
  /// implies) at the price of an inexact Jacobian. Default false: exact chain rule.
  bool neglect_carried_sensitivities = false;
};

/// Initial guess. Anything left empty falls back to the problem's specs: T_f = final_time.value,
/// free x(0) = initial_value, controls = ControlSpec::guess, node states by forward simulation
/// with the guessed controls (for an unstable system, give `state`).
struct InitialGuess {
  double final_time = 0.0;                                ///< (s); 0 = spec value
  std::function<Eigen::VectorXd(double tau)> control;     ///< u(tau), size n_u
  std::function<Eigen::VectorXd(double tau)> state;       ///< x(tau), size n_x, for glued node values
  Eigen::MatrixXd knot_values;   ///< n_u x num_knots, overrides `control` (e.g. a previous solution)
  Eigen::MatrixXd node_states;   ///< n_x x (N+1), overrides `state` (e.g. a previous solution)
  Eigen::VectorXd initial_state; ///< n_x, overrides initial_value for the free components
};

/// Sampled solution trajectory.
struct Trajectory {
  Eigen::VectorXd time;     ///< n_t sample times (s), ascending, arc ends included once
  Eigen::MatrixXd states;   ///< n_x x n_t
  Eigen::MatrixXd controls; ///< n_u x n_t
  Eigen::MatrixXd outputs;  ///< n_y x n_t
};

/// Counters of a transcription (thread-safe).
struct EvaluationCounters {
  long flowmap_evaluations = 0;  ///< arc integrations (nominal + finite-difference)
  long function_evaluations = 0; ///< evaluate() calls that integrated
  long jacobian_evaluations = 0; ///< jacobian() calls that integrated
  long flowmap_failures = 0;     ///< failed arc integrations
  /// of those, finite-difference steps the Jacobian got round by stepping the other way
  long flowmap_failures_recovered = 0;
  double function_seconds = 0.0; ///< wall time in evaluate()
  double jacobian_seconds = 0.0; ///< wall time in jacobian() (includes chain_rule_seconds)
  double chain_rule_seconds = 0.0; ///< part of jacobian_seconds spent in the chain rule along arcs
};

/// The NLP min_z J(z) s.t. g_l <= g(z) <= g_u, z_l <= z <= z_u built from a problem, a flow map
/// and a method.
///
/// Variables z (in this order): T_f (if free); free components of x(0); control knot values
/// (knot-major, n_u per knot, N (n_k - 1) + 1 knots, arc boundary knots shared); node values of
/// the glued states at tau_1..tau_{N-1} (DMS: all states, DSMS: slow states, DSS: none).
/// Constraints g (in this order): gluing x_{i,c} - x^_{i,c} = 0 for each glued c and
/// i = 1..N-1; finite state bounds at tau_1..tau_N on integrated (non-variable) values; boundary
/// constraints; path constraints (by constraint, then arc, then sample).
///
/// Derivatives: each arc k is a function o_k = F_k(x_start^k, U^k, T_f) of its start state, its
/// knots and T_f; its Jacobian G_k is taken by finite differences (one or two arc integrations
/// per column, all arcs' columns in parallel). The total derivative follows by the chain rule
/// along the arcs, D o_k = G_k,x S_k + G_k,U E_k + G_k,T e_T, where the start-state sensitivity S_k
/// has unit rows for glued components and, for carried components, the rows of D x^_k of the
/// previous arc. For DSS and DSMS this propagates the dependence of later arcs on all earlier
/// variables through the carried states (see docs/optim.md for cost).
///
/// An object is used by one caller at a time (it owns caches and the flow-map clones); it runs
/// its own worker threads inside evaluate() and jacobian().
class ShootingTranscription {
 public:
  /// @param problem validated against flow (validate_problem is called; throws std::invalid_argument)
  /// @param flow prototype flow map, cloned num_threads times
  /// @param method DSS, DMS or DSMS
  /// @param options derivative options (@throws std::invalid_argument if num_threads < 1 or relative_step < 0)
  ShootingTranscription(const OptimalControlProblem& problem, const FlowMap& flow,
                        ShootingMethod method, const TranscriptionOptions& options = {});
  ~ShootingTranscription();
  ShootingTranscription(const ShootingTranscription&) = delete;
  ShootingTranscription& operator=(const ShootingTranscription&) = delete;

  /// Number of NLP variables.
  int num_variables() const;
  /// Number of NLP constraints.
  int num_constraints() const;
  /// Number of gluing constraints (N - 1) n_glued.
  int num_gluing_constraints() const;
  /// Number of structurally nonzero Jacobian entries.
  int num_jacobian_nonzeros() const;
  /// Row and column index of each structural nonzero (values of jacobian() follow this order).
  const std::vector<int>& jacobian_rows() const;
  const std::vector<int>& jacobian_cols() const;
  /// Human-readable name of variable j, e.g. "knot[3].theta" or "node[2].x".
  std::string variable_name(int j) const;
  /// Human-readable name of constraint i, e.g. "glue[2].x", "final(x)" or "path(x)@arc1.s2"
  /// (unique: a repeated one gets "#2", "#3").
  std::string constraint_name(int i) const;

  /// Bounds on z (size num_variables()), +-inf where absent.
  void variable_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const;
  /// Bounds on g (size num_constraints()).
  void constraint_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const;
  /// Typical magnitudes of variables and constraints (for scaling; > 0).
  Eigen::VectorXd variable_typical() const;
  Eigen::VectorXd constraint_typical() const;
  /// Typical objective magnitude.
  double objective_typical() const;

  /// Starting point z from a guess, clipped to the variable bounds. Without a state guess the
  /// glued node values come from a forward simulation (counted in counters()); after a flow-map
  /// failure in it the last good state is held for the remaining nodes.
  /// @throws std::invalid_argument on mis-sized guess members.
  Eigen::VectorXd initial_point(const InitialGuess& guess) const;

  /// J(z) and g(z). @return false (with message()) if a flow-map call failed.
  /// @throws std::invalid_argument if z has the wrong size.
  bool evaluate(const Eigen::VectorXd& z, double* objective, Eigen::VectorXd* constraints);
  /// Gradient of J (size num_variables()) and Jacobian values of g in the structure order;
  /// optionally J's gradient split by arc (num_variables() x N: column k is the gradient of the
  /// terms arc k evaluates, its rate penalty included; a linear T_f weight is in no column).
  /// @return false (with message()) if a flow-map call failed.
  bool jacobian(const Eigen::VectorXd& z, Eigen::VectorXd* objective_gradient,
                Eigen::VectorXd* jacobian_values, Eigen::MatrixXd* objective_gradient_by_arc = nullptr);

  /// The Lagrangian by arc, for a block-wise quasi-Newton Hessian (HessianApproximation::
  /// kBlockBfgs): arc k's part is its share of J plus the constraints that read its outputs or
  /// controls (constraint_arc(), -1 for none), and its own variables (arc_variables(), sorted)
  /// are T_f, its knots and its start state's variables. Arcs overlap in T_f and their boundary
  /// knots. What a later arc's rows owe to earlier variables through carried states (DSS, DSMS)
  /// is outside every block.
  std::vector<std::vector<int>> arc_variables() const;
  std::vector<int> constraint_arc() const;
  /// Reason of the last failure.
  const std::string& message() const;

  /// Trajectory at z: each arc is integrated from its start state as in the transcription
  /// (glued components from the node variables), samples_per_arc + 1 points per arc (more where
  /// max_interval > 0 asks for it: ceil(arc duration / max_interval)), and on the last arc also
  /// the sample times of the terminal means (BoundaryConstraint::mean_samples).
  /// @return false with message() on a flow-map failure.
  bool trajectory(const Eigen::VectorXd& z, int samples_per_arc, Trajectory* trajectory, double max_interval = 0.0);
  /// State at each arc boundary as seen by the transcription: column i < N is the start state of
  /// arc i, column N the integrated end state. n_x x (N+1). Valid after evaluate(z).
  Eigen::MatrixXd node_states() const;
  /// Knot values in z, n_u x num_knots.
  Eigen::MatrixXd knot_values(const Eigen::VectorXd& z) const;
  /// Knot times tau (dimensionless), size num_knots.
  Eigen::VectorXd knot_tau() const;
  /// T_f in z (s).
  double final_time(const Eigen::VectorXd& z) const;

  /// Counters since construction.
  EvaluationCounters counters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace proprotor::optim
