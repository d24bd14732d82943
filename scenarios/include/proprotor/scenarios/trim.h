#pragma once
/// @file
/// Periodic free-flight trim of the assembled tiltrotor in steady rectilinear flight
/// (docs/trim_simulation.md has the method and its validation).
///
/// Unknowns z = (collective, longitudinal stick, lateral stick, pedal, pitch θ, roll φ): the
/// pilot inputs of multibody::PilotInputs (normalized by travel) and the 3-2-1 Euler attitude.
/// Heading ψ = -β, so the flight path is along x_E for a sideslip β.
///
/// Method (rotor trim with the aircraft motion prescribed, as CAMRAD II and FLIGHTLAB do it):
/// steady rectilinear flight is an inertial frame, so for given z the fuselage is welded at the
/// attitude in that frame, the air blows past it at -V, and the rotors turn at the governed speed
/// (Aircraft's trim assembly). The rotor states (gimbal, blade flap/lag, inflow) are integrated
/// revolution by revolution (CVODE BDF) from the previous orbit until they repeat: the periodic
/// orbit. Over the last revolution the external loads of the whole aircraft (all aerodynamic
/// elements and gravity) are averaged; the momentum and angular momentum are periodic, so the
/// free aircraft is in trim exactly when these averages vanish:
///   r(z) = [ F̄_E / W ,  M̄_ref,E / (W R) ]  (6 components; W the weight, R the rotor radius).
/// A damped Newton iteration with a forward-difference Jacobian solves r(z) = 0 from a
/// momentum-theory estimate (or the previous point's solution: continuation in airspeed).
/// The engines then deliver each rotor's mean torque, with the governor at zero speed error.

#include <Eigen/Dense>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "proprotor/multibody/flight_controls.h"
#include "proprotor/scenarios/aircraft.h"

namespace proprotor::scenarios {

/// One flight condition (SI).
struct TrimCondition {
  double speed_mps = 0.0;        ///< true airspeed along the horizontal flight path, m/s (>= 0)
  double climb_mps = 0.0;        ///< rate of climb, m/s (up positive)
  double sideslip_rad = 0.0;     ///< β: air from starboard positive
  double height_m = 1000.0;      ///< H of the airframe reference point above ground, m (> 0)
  double nacelle_rad = 1.5707963267948966;  ///< 90°: helicopter mode
  double flap_rad = 0.0;         ///< flaperon (flap) setting, trailing edge down positive
};

/// Numerical settings of the trim.
struct TrimOptions {
  double residual_tolerance = 1e-7;     ///< max |r_i| (normalized) for convergence
  double periodicity_tolerance = 1e-7;  ///< max rotor-state change over one revolution (rad, rad/rev, λ)
  int max_iterations = 30;              ///< Newton iterations
  int max_revolutions = 300;            ///< per periodic-orbit solve
  /// A Jacobian column's orbit, from the base orbit: chord-Newton revolutions until its
  /// periodicity is below this (1 % of the effect of a finite-difference step on the orbit) or
  /// at most jacobian_revolutions; what is left only makes the Jacobian approximate.
  double jacobian_periodicity_tolerance = 2e-6;
  int jacobian_revolutions = 12;
  /// Revolutions allowed to a Newton trial's orbit; a trial whose rotor does not become periodic
  /// in them (e.g. a stalled, limit-cycling rotor) is rejected and the step halved.
  int trial_revolutions = 40;
  int min_revolutions = 8;              ///< transient revolutions before shooting, from a rest state
  int samples_per_revolution = 24;      ///< for the revolution averages
  double relative_tolerance = 1e-8;     ///< CVODE, per step
  /// Finite-difference steps of the Jacobian: pilot inputs (fraction of travel) and angles (rad).
  double fd_step_pilot = 2e-4;
  double fd_step_angle_rad = 2e-4;
  bool verbose = false;                 ///< progress on stderr
};

/// The trimmed state and what a rotorcraft engineer asks of it (SI; angles in rad).
struct TrimResult {
  TrimCondition condition;
  bool converged = false;
  std::string message;            ///< why not, when not converged
  int iterations = 0;             ///< Newton iterations
  int revolutions = 0;            ///< all revolutions integrated
  double residual = 0.0;          ///< max |r_i|, normalized
  Eigen::Matrix<double, 6, 1> residual_vector = Eigen::Matrix<double, 6, 1>::Zero();
  double periodicity = 0.0;       ///< rotor-state change over the last revolution
  multibody::PilotInputs pilot;   ///< trimmed pilot inputs (nacelle, flap as in the condition)
  double pitch_rad = 0.0, roll_rad = 0.0, yaw_rad = 0.0;  ///< 3-2-1 Euler attitude
  Eigen::Vector3d velocity_E_mps = Eigen::Vector3d::Zero();
  double rotor_speed_radps = 0.0;
  /// Revolution averages per rotor [kRight], [kLeft].
  std::array<double, 2> thrust_N{}, torque_Nm{}, power_W{}, lambda0{}, download_N{};
  /// Mean disc tilt relative to the shaft, non-rotating (AircraftOutputs::disc_tilt_rad), deg.
  std::array<double, 2> disc_tilt_aft_deg{}, disc_tilt_starboard_deg{};
  std::array<Eigen::Vector3d, 2> blade_pitch_rad{};  ///< θ0, θ1c, θ1s at the swashplate
  double total_power_W = 0.0;     ///< Σ rotor shaft power
  double engine_power_W = 0.0;    ///< total_power_W / transmission efficiency
  /// The trim assembly's state at the end of the last revolution (for seeding).
  Eigen::VectorXd orbit_state;
  /// For continuation: the residual Jacobian dr/dz and the factorized (I - monodromy) of the
  /// rotor orbit, reused as the next point's starting approximations.
  Eigen::Matrix<double, 6, 6> jacobian = Eigen::Matrix<double, 6, 6>::Zero();
  bool has_jacobian = false;
  std::shared_ptr<const Eigen::PartialPivLU<Eigen::MatrixXd>> orbit_monodromy_lu;
  std::vector<std::string> orbit_state_names;
  double wall_time_s = 0.0;
  long rhs_evaluations = 0;
};

/// Solves one trim; `guess` (a previous point) gives the starting z and the rotor orbit.
/// Failures are results (converged = false with the reason).
/// @throws std::invalid_argument on an out-of-range condition (naming the field and unit).
TrimResult Trim(const multibody::VehicleConfig& vehicle, const AircraftOptions& options, const TrimCondition& condition,
                const TrimOptions& trim_options = TrimOptions(), const TrimResult* guess = nullptr);

/// Trim by continuation in airspeed. In helicopter mode (nacelles above 80 deg) the condition
/// is reached in steps of at most 20 kt, each point starting from the previous one: from `start`
/// when it is a converged trim at the same nacelle angle, flap, climb, sideslip and height, else
/// from hover. A failed step is retried at half length (down to 2.5 kt). Otherwise (conversion,
/// airplane mode, or within 10 kt of the start) Trim() directly, from `start` if given.
/// Returns the last point: the requested condition, or the point where continuation stopped
/// (not converged, with the speed it stopped at in the message).
TrimResult TrimByContinuation(const multibody::VehicleConfig& vehicle, const AircraftOptions& options,
                              const TrimCondition& condition, const TrimOptions& trim_options = TrimOptions(),
                              const TrimResult* start = nullptr);

/// A free-flight state of `aircraft` (free assembly) in the trimmed flight: fuselage at the trim
/// attitude, height and velocity, rotor states from the trim orbit, rotor speeds at the governed
/// speed, engines delivering the mean rotor torques with the governor at zero error.
Eigen::VectorXd FreeFlightState(const Aircraft& aircraft, const TrimResult& trim);

/// R_EB of the 3-2-1 Euler angles (ψ about z, then θ about y, then φ about x).
Eigen::Matrix3d RotationFromEuler321(double phi_rad, double theta_rad, double psi_rad);

}  // namespace proprotor::scenarios
