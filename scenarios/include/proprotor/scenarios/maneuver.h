#pragma once
/// @file
/// One-engine-inoperative maneuvers as optimal control problems (paper section 5): a maneuver
/// file (YAML) describes the start (a trim), the engine failure, the free initial height and its
/// objective, the free final time, the controls with their limits and rate weights, the terminal
/// and path constraints on the time-history quantities (the simulation CSV's `<quantity>_<unit>`
/// names, in those units) and the discretization. SolveManeuver builds the
/// optim::OptimalControlProblem on a VehicleFlowMap and solves it by DSS, DMS or DSMS.
///
/// The initial state is the trim's free-flight state (FreeFlightState) with the height free:
/// fuselage.z_E(0) = -H(0) is a decision variable. The trim itself is computed once, at the
/// file's reference height (out of ground effect by default), so H(0) moves the aircraft but not
/// its trimmed rotor state: the ground effect on the initial inflow is neglected (it matters only
/// for H(0) below about one rotor diameter, where the wake is not yet in equilibrium anyway).
#include <Eigen/Dense>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>
#include "proprotor/multibody/vehicle_config.h"
#include "proprotor/optim/solver.h"
#include "proprotor/scenarios/aircraft.h"
#include "proprotor/scenarios/pilot_law.h"
#include "proprotor/scenarios/trim.h"

namespace proprotor::scenarios {

/// One optimizer control: a pilot input in absolute units (collective: fraction of lever
/// travel in [0, 1]; sticks and pedals: fraction of half travel in [-1, 1]; nacelle: rad).
struct ManeuverControl {
  std::string name;          ///< "collective", "longitudinal", "lateral", "pedal" or "nacelle"
  double lower = 0.0;        ///< knot bounds, control units
  double upper = 0.0;
  double rate_weight = 0.0;  ///< diagonal of W in (1/T_f) int u_dot^T W u_dot dt, m per (unit/s)^2
};

/// lower <= q <= upper on a time-history quantity (TimeHistoryColumns() name, its unit).
struct ManeuverBound {
  std::string quantity;
  double lower = -optim::kInfinity;
  double upper = optim::kInfinity;
  int samples_per_arc = 4;  ///< path constraints only
  /// Path constraints only: lower and upper are offsets from the quantity's value at t = 0 (the
  /// trim's, before the failure), e.g. "no faster over the ground than at the failure" on the RTO
  /// lower branch.
  bool from_initial = false;
  /// This bound with from_initial resolved against the quantity's value at t = 0.
  ManeuverBound Resolved(double initial_value) const {
    ManeuverBound b = *this;
    if (from_initial) b.lower += initial_value, b.upper += initial_value, b.from_initial = false;
    return b;
  }
  /// Terminal bounds only: > 0 bounds the mean over this many rotor revolutions (at the trim's
  /// rotor speed) ending at T_f, from kSamplesPerRevolution equally spaced samples per
  /// revolution (optim::BoundaryConstraint::mean_samples): the rigid-body value without the
  /// rotor's N/rev vibration on it (docs/maneuvers.md, "Which states are glued").
  double mean_revolutions = 0.0;
  static constexpr int kSamplesPerRevolution = 8;
};

struct Maneuver {
  std::string name;
  std::string description;
  std::string source_file;
  std::string vehicle_file;  ///< resolved path
  AircraftOptions aircraft;  ///< atmosphere, induced-power factor, engine failure (at t = 0 by default)
  /// Gross mass replacing the vehicle file's total mass, kg (0: the file's). The difference goes
  /// to the fuselage body at the CG; the inertias are the file's (H-V diagrams are drawn at the
  /// maximum gross weight).
  double gross_mass_kg = 0.0;
  TrimCondition trim;        ///< initial flight condition; height_m = the trim's reference height
  /// Objective on H(0): +1 minimize (upper branch, CTO), -1 maximize (RTO lower branch).
  double initial_height_sign = 1.0;
  double initial_height_guess_m = 20.0;
  double initial_height_lower_m = 0.0;
  double initial_height_upper_m = 300.0;
  double final_time_guess_s = 5.0;
  /// `guess.pilot`: how the cold guess flies (a previous solution overrides it). kHold: the trim
  /// controls held; kStabilized: FlyPilotLaw (pilot_law.h), collective on rotor speed, sticks on
  /// attitude (`guess.NR_pct`, `pitch_change_deg`, `flare_s`, `flare_NR_pct`, `flare_pitch_change_deg`),
  /// a nacelle control open-loop at its rate limit (`nacelle_change_deg`).
  enum class GuessPilot { kHold, kStabilized };
  GuessPilot guess_pilot = GuessPilot::kHold;
  PilotLawOptions guess_law;  ///< targets of kStabilized (gains: PilotLawOptions defaults)
  double final_time_lower_s = 1.0;
  double final_time_upper_s = 20.0;
  std::vector<ManeuverControl> controls;
  std::vector<ManeuverBound> terminal;  ///< at T_f
  std::vector<ManeuverBound> path;      ///< along the maneuver
  int arcs = 10;
  int knots_per_arc = 3;
  optim::ShootingMethod method = optim::ShootingMethod::kSingleMultiple;
  /// `discretization.glued_rotor_speed`: false (`shaft`, the default) glues each rotor's shaft
  /// speed, true (`hub`) its hub speed (VehicleFlowMapOptions::hub_speed_states; docs/maneuvers.md
  /// "Which states are glued": the hub speed's smaller linearization errors did not make the
  /// full solves converge faster).
  bool glue_hub_speed = false;
  int max_iterations = 300;
  double tolerance = 1e-6;             ///< Ipopt tol (scaled NLP)
  double constraint_tolerance = 1e-3;  ///< Ipopt constr_viol_tol, in the constraints' units
  double max_wall_time_s = 0.0;        ///< 0 = unlimited
  /// The finite-difference gradients have a noise floor (dual infeasibility ~0.01-0.1 at
  /// rtol 1e-8 / step 1e-5), so `tolerance` is rarely met: the solve also stops, "acceptable",
  /// once for 3 consecutive iterations the constraints hold to constraint_tolerance and the
  /// objective changes by less than this (relative; Ipopt acceptable_obj_change_tol).
  double acceptable_objective_change = 1e-3;
  int threads = 0;                     ///< 0 = hardware concurrency
  /// `sample_interval_s`: the longest time between two rows of maneuver.csv, s (as for
  /// `simulate`; equal spacing within each arc, 10 rows per arc at least).
  double sample_interval_s = 0.01;
  /// `solver.hessian`: limited_memory (Ipopt's L-BFGS), bfgs (dense damped BFGS), sr1 (dense SR1)
  /// or block_bfgs (one damped BFGS block per arc); optim/bfgs.h.
  optim::HessianApproximation hessian = optim::HessianApproximation::kLimitedMemory;
  bool neglect_carried_sensitivities = false;  ///< see optim::TranscriptionOptions
  double relative_tolerance = 1e-8;    ///< CVODE (tight: the Jacobians are finite differences)
  /// > 0: fixed-step RK4 arcs of this step instead of CVODE (VehicleFlowMapOptions::fixed_step_s), s.
  double fixed_step_s = 0.0;
  /// Forward-difference steps, relative to each variable's typical value: controls, T_f and H(0)
  /// (fd_relative_step), and the states at the arc starts (fd_state_relative_step). The CVODE
  /// error at rtol 1e-8 is noise of ~1e-7 relative in an arc's end state: a state step of 1e-5
  /// typical (6e-6 rad/s on a blade lag rate) gave sensitivities with the wrong sign, 1e-3
  /// agrees with central differences to 1 % (docs/maneuvers.md, "Derivatives").
  double fd_relative_step = 1e-4;
  double fd_state_relative_step = 1e-3;
};

/// @throws InputError naming file, key, value and what was expected; unknown keys are errors.
Maneuver LoadManeuver(const std::string& path);

/// What a solve produced: the optimizer's result, the trim it started from and the time history
/// (TimeHistoryColumns(), one row per sample of the dense solution).
struct ManeuverResult {
  TrimResult trim;
  optim::SolveResult solve;
  Eigen::MatrixXd rows;
  /// H(0), m, at the returned point; NaN when there is none (trim or guess failed, or the point
  /// could not be evaluated).
  double initial_height_m = std::numeric_limits<double>::quiet_NaN();
  /// H(0) of the starting guess (the fixed-control flight ending at the terminal height, when
  /// the maneuver prescribes one; else the file's guess); NaN when warm-started.
  double guess_initial_height_m = std::numeric_limits<double>::quiet_NaN();
  double wall_time_s = 0.0;
  /// Max violation of the maneuver's terminal and path bounds in the written time history, in
  /// each quantity's unit (0 when all hold; infinite at a non-finite sample, and when there is
  /// no time history, worst_constraint "no time history"); the solver's own
  /// constraint_violation is scaled.
  double history_violation = std::numeric_limits<double>::infinity();
  std::string worst_constraint = "no time history";  ///< the quantity of history_violation
  /// Per terminal bound with mean_revolutions > 0: its sample times (s, T_f first) and the mean
  /// of the time history at them, the value the bound holds.
  struct TerminalMean {
    std::string quantity;
    std::vector<double> times_s;
    double value = 0.0;
  };
  std::vector<TerminalMean> terminal_means;
  /// The maneuver's path bounds with from_initial resolved (absolute values, the time history's units).
  std::vector<ManeuverBound> path;
  /// BoxBoundsReached at the solution: the free H(0) and T_f bounds it ends on.
  std::vector<std::string> on_bound;
};

/// Which of the problem's own bounds on the free initial height and final time the point (H0_m,
/// Tf_s) lies on, within the constraint tolerance (in m and s): "H0_max", "H0_min", "Tf_max",
/// "Tf_min"; a fixed final time (lower = upper) is never reported. An optimum on one of them is
/// set by the file's box, not by the flight: an RTO lower branch stopped by H0_max or Tf_max
/// lands from at least that height, and a longer T_f would land from higher still (at 20 kt the
/// XV-15 descends steadily on one engine at 2.7 m/s; docs/maneuvers.md).
std::vector<std::string> BoxBoundsReached(const Maneuver& m, double H0_m, double Tf_s);

/// Solves the maneuver from its own trim; `previous` (same discretization) warm-starts it.
/// Progress lines on `log` when not null.
ManeuverResult SolveManeuver(const multibody::VehicleConfig& vehicle, const Maneuver& maneuver,
                             const optim::SolveResult* previous = nullptr, std::ostream* log = nullptr);

/// Moves a previous solution's guess from its own initial state to x0 (a solution at another speed:
/// the neighbouring point of an H-V sweep, or `--guess` with another `--speed-kt`). Left as it was,
/// the guess starts the controls at the old trim (against the rows that hold u(0) at the new one)
/// and keeps the old speed at every multiple-shooting node (a 5.1 m/s defect at each node from
/// hover to 10 kt). Shifted: every knot by the trims' control difference, every node state by the
/// initial states' difference, and the node positions by that velocity difference times the
/// node's time, so each arc starts where the old arc started relative to the new trim. The free
/// initial height is kept. Returns false (guess untouched) when the previous solution starts from
/// x0 itself (the same point continued, or the DNAC re-solve from the helicopter point).
/// `names` are the flow map's state names, `iz` the index of fuselage.z_E, `u0` the trim's controls
/// (the problem's control order), `node_tau` the N+1 arc boundaries in tau.
bool ShiftGuessToTrim(const Eigen::VectorXd& x0, const std::vector<std::string>& names, int iz,
                      const Eigen::VectorXd& u0, const std::vector<double>& node_tau, optim::InitialGuess* guess);

/// Writes summary.json, maneuver.csv (time history), solution.json (knots, nodes, T_f, x(0), for
/// a warm start) and plot_bounds.json into `dir`; returns the paths.
std::vector<std::string> WriteManeuverResult(const std::string& dir, const multibody::VehicleConfig& vehicle,
                                             const Maneuver& maneuver, const ManeuverResult& result);

/// Reads a solution.json written by WriteManeuverResult into a SolveResult usable as `previous`.
/// @throws InputError if the file is missing or malformed, or its parts do not fit each other.
optim::SolveResult ReadManeuverSolution(const std::string& path);

/// `proprotor optimize <maneuver.yaml> [--method dsms|dms|dss] [--speed-kt V] [--out DIR]
/// [--guess solution.json] [--plots 0|1] [--verbose 0|1]` (--verbose 1: Ipopt's iteration log).
int RunOptimizeCommand(const std::vector<std::string>& args, std::ostream& out);

}  // namespace proprotor::scenarios
