#pragma once
/// @file Solve an OptimalControlProblem by DSS, DMS or DSMS with Ipopt (interior point,
/// quasi-Newton Hessian: Ipopt's limited-memory BFGS, a dense or a block-wise damped BFGS). Ipopt stays
/// behind this header.
#include <atomic>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "proprotor/optim/flow_map.h"
#include "proprotor/optim/ocp.h"
#include "proprotor/optim/transcription.h"

namespace proprotor::optim {

/// Hessian of the Lagrangian handed to Ipopt.
enum class HessianApproximation {
  kLimitedMemory,  ///< Ipopt's L-BFGS (limited_memory_max_history pairs)
  kDenseBfgs,      ///< DampedBfgs over all variables, every pair kept (bfgs.h)
  kDenseSr1,       ///< DenseSr1 over all variables, every pair kept (bfgs.h); may be indefinite
  /// BlockBfgs with one block per arc (ShootingTranscription::arc_variables): one pair per arc
  /// per iteration; cross-arc curvature through carried states is left out (DMS: exact block
  /// structure; DSMS: approximate; DSS: refused). No warm-start matrix.
  kBlockBfgs,
};

/// Solver options (Ceres-style: defaults plus validate()).
struct SolverOptions {
  ShootingMethod method = ShootingMethod::kSingleMultiple;
  TranscriptionOptions derivatives;      ///< FD scheme, step, threads
  int max_iterations = 500;              ///< Ipopt max_iter
  double tolerance = 1e-8;               ///< Ipopt tol (scaled NLP)
  double constraint_tolerance = 1e-8;    ///< Ipopt constr_viol_tol (unscaled, max-norm)
  double max_wall_time_in_seconds = 0.0; ///< stop after this time; 0 = no limit
  /// Checked once per iteration: when it reads true the solve stops (status kInterrupted) and
  /// returns its last iterate as after a time limit. Null = never (e.g. a signal handler's flag).
  const std::atomic<bool>* stop_requested = nullptr;
  int print_level = 0;                   ///< Ipopt print_level (0 silent .. 12)
  bool user_scaling = true;              ///< scale by the typical magnitudes (Ipopt user-scaling)
  HessianApproximation hessian = HessianApproximation::kLimitedMemory;
  int limited_memory_max_history = 6;    ///< L-BFGS memory (kLimitedMemory)
  /// Pass-through Ipopt options (applied last, so they override the above).
  std::map<std::string, std::string> ipopt_string_options;
  std::map<std::string, int> ipopt_integer_options;
  std::map<std::string, double> ipopt_numeric_options;
  int trajectory_samples_per_arc = 10;   ///< density of SolveResult::trajectory
  /// > 0: also no more than this time (the problem's unit) between SolveResult::trajectory's
  /// samples: an arc of duration d gets max(trajectory_samples_per_arc, ceil(d / interval)).
  double trajectory_sample_interval = 0.0;
  /// Multipliers for an Ipopt warm start (warm_start_init_point), from a previous SolveResult of
  /// the same method and problem; empty = cold start.
  Eigen::VectorXd warm_start_constraint_multipliers;
  Eigen::VectorXd warm_start_lower_bound_multipliers;
  Eigen::VectorXd warm_start_upper_bound_multipliers;
  /// The guess is a previous solution but there are no multipliers for it (another grid, an old
  /// solution.json): start near the central path of a small barrier parameter instead of Ipopt's
  /// cold 0.1 (mu_init 1e-4, bound multipliers mu_init / slack, bound pushes of 1e-4).
  bool primal_warm_start = false;
  /// Start of the dense BFGS or SR1 (kDenseBfgs, kDenseSr1) instead of the identity: SolveResult::hessian of a
  /// previous solve of the same NLP (n x n, unscaled); empty = identity start.
  Eigen::MatrixXd warm_start_hessian;

  /// Empty string if valid, else what is wrong.
  std::string validate() const;
};

/// Outcome class of a solve. A failed solve is a status, never an exception.
enum class SolveStatus {
  kConverged,          ///< Ipopt Solve_Succeeded
  kAcceptable,         ///< Ipopt Solved_To_Acceptable_Level
  kInfeasible,         ///< locally infeasible (Infeasible_Problem_Detected, restoration failure)
  kIterationLimit,     ///< max_iterations reached
  kTimeLimit,          ///< max_wall_time_in_seconds reached
  kInterrupted,        ///< SolverOptions::stop_requested was set
  kIntegratorFailure,  ///< a flow-map failure stopped the solve
  kSolverFailure,      ///< any other Ipopt failure (message says which)
};
/// Lower-case name of a status, e.g. "converged".
const char* to_string(SolveStatus status);

/// Wall time (s) by phase.
struct PhaseTimes {
  double setup = 0.0;        ///< validation, transcription, initial guess
  double functions = 0.0;    ///< objective/constraint evaluations
  double jacobians = 0.0;    ///< finite-difference Jacobians and chain rule
  double chain_rule = 0.0;   ///< part of `jacobians`: chain rule along arcs and assembly
  double solver = 0.0;       ///< Ipopt's own linear algebra and bookkeeping
  double trajectory = 0.0;   ///< final dense trajectory
  double total = 0.0;
};

/// Result of solve().
struct SolveResult {
  SolveStatus status = SolveStatus::kSolverFailure;
  std::string message;            ///< Ipopt return status and, on failure, the flow-map message
  ShootingMethod method = ShootingMethod::kSingleMultiple;
  double objective = 0.0;         ///< J at the returned point
  double constraint_violation = 0.0; ///< max over constraints and variable bounds, unscaled
  /// Name of the constraint or variable bound of constraint_violation (constraint_name() /
  /// variable_name() of the transcription), empty when nothing is violated.
  std::string worst_constraint;
  int iterations = 0;
  long flowmap_evaluations = 0;   ///< arc integrations
  long function_evaluations = 0;
  long jacobian_evaluations = 0;
  long flowmap_failures = 0;
  int num_variables = 0;
  int num_constraints = 0;
  int num_gluing_constraints = 0;
  int num_jacobian_nonzeros = 0;
  int num_threads = 1;
  PhaseTimes wall_seconds;
  double final_time = 0.0;        ///< T_f (s)
  Eigen::VectorXd initial_state;  ///< x(0), n_x
  Eigen::MatrixXd knot_values;    ///< n_u x num_knots
  Eigen::VectorXd knot_tau;       ///< knot positions in tau
  Eigen::MatrixXd node_states;    ///< n_x x (N+1), see ShootingTranscription::node_states()
  Trajectory trajectory;          ///< dense solution (empty if its integration failed)
  Eigen::VectorXd variables;      ///< NLP z at the returned point
  Eigen::VectorXd constraint_multipliers;
  Eigen::VectorXd lower_bound_multipliers;
  Eigen::VectorXd upper_bound_multipliers;
  /// Stationarity residual at the returned point, grad J + J_g^T lambda - z_L + z_U (unscaled,
  /// per variable); empty when Ipopt stopped at a point whose Jacobian was not evaluated.
  Eigen::VectorXd lagrangian_gradient;
  /// Its largest entry in Ipopt's scaled NLP (times the variable's typical value over the
  /// objective's): Ipopt's printed inf_du (its overall NLP error divides that by s_d >= 1, from
  /// the multipliers' size), and the variable.
  double dual_infeasibility = std::numeric_limits<double>::quiet_NaN();
  std::string worst_dual_variable;
  /// kDenseBfgs, kDenseSr1: the approximation of the Lagrangian Hessian at the end (n x n, unscaled),
  /// for SolverOptions::warm_start_hessian; empty otherwise.
  Eigen::MatrixXd hessian;
  /// ShootingTranscription::variable_name / constraint_name of each NLP variable and constraint
  /// (for carry_warm_start).
  std::vector<std::string> variable_names;
  std::vector<std::string> constraint_names;

  /// True for kConverged or kAcceptable.
  bool success() const {
    return status == SolveStatus::kConverged || status == SolveStatus::kAcceptable;
  }
  /// One-line summary: method, status, J, violation, iterations, evaluations, time.
  std::string brief_report() const;
};

/// Initial guess reproducing a previous solution (knots, node states, T_f, x(0)), usable with any
/// method on the same problem grid.
InitialGuess guess_from(const SolveResult& previous);

/// Hands Ipopt's multipliers and the dense BFGS matrix of @p previous to @p options for a solve
/// of @p problem by options->method, matching NLP variables and constraints by name, so that a
/// related NLP (the same maneuver at another speed, or with an extra control such as the nacelle)
/// continues from the previous solve's duals and curvature. Requires the same method and the same
/// knot and node grid (names such as knot[k] or glue[k] would otherwise mean other times); nothing
/// is carried then. A variable or constraint without a namesake gets zero multipliers and, in the
/// matrix, a diagonal entry equal to the mean scaled curvature of the carried ones.
/// @return what was carried, one line (e.g. "multipliers of 398/401 constraints and 323/334
///         variables, BFGS matrix"), or why nothing was.
std::string carry_warm_start(const SolveResult& previous, const OptimalControlProblem& problem, const FlowMap& flow,
                             SolverOptions* options);

/// Solve the problem. Invalid problems or options are rejected before solving
/// (@throws std::invalid_argument naming the inconsistency); every failure after that is a status.
/// Several threads may solve at once (each with its own flow map): Ipopt's own work runs on one
/// thread at a time (Ipopt 3.11's MUMPS is not thread-safe), the evaluations in parallel.
SolveResult solve(const OptimalControlProblem& problem, const FlowMap& flow,
                  const SolverOptions& options, const InitialGuess& guess = {});

}  // namespace proprotor::optim
