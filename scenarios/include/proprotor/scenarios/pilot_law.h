#pragma once
/// @file A simple stabilizing pilot, flown on a FlowMap to build maneuver initial guesses (issue 6:
/// "initial guesses are built automatically, e.g. from a simulation with a simple pilot law").
///
/// The pilot holds the rotor speed with the collective, the pitch and roll attitudes with the
/// longitudinal and lateral sticks and the heading with the pedal; a nacelle control, if
/// any, is moved open-loop to its start value plus nacelle_change_rad at no more than
/// nacelle_rate_radps and back over the flare (along the same smooth step). It is a sampled
/// linear law on an identified control-effectiveness matrix, no model knowledge beyond the flow
/// map:
///  1. Identification: from x0, the flight with the starting controls u0 held and the flights
///     with one channel stepped by `identification_step` (fraction of travel) are integrated over
///     identification_time_s; B(i, j) = (change of regulated rate i) / (step j x time) is the
///     rate of change per unit control, i = rotor speed (NR_pct), roll, pitch, yaw rate
///     (p, q, r in deg/s) -- so B is in %/s and deg/s^2 per unit control.
///  2. Flight: every update_interval_s the wanted accelerations (e = value - target, I = int e dt)
///       a_NR = -w_N e_NR - (w_N^2 / 4) I_NR                                      (%/s)
///       a_p  = -w_a^2 e_phi - 2 zeta w_a p - (w_a^3 / 4) I_phi                   (deg/s^2)
///       a_q  = -w_a^2 e_theta - 2 zeta w_a q - (w_a^3 / 4) I_theta
///       a_r  = -2 zeta w_a r - (w_a^2 / 4) int r dt
///     give u = clamp(u0 + B^-1 a) at the end of the interval; the control is linear in between
///     (continuous, u(0) = u0), as a pilot moves the controls. The targets: roll level, the
///     pitch at its start value plus pitch_change_rad, the rotor speed at rotor_speed_target_pct;
///     over the first 3/4 of the last flare_s seconds both go to the flare targets along a
///     smooth step (3 s^2 - 2 s^3), then hold (a landing flare: rotor speed spent through the
///     collective to cut the sink rate, the nose raised).
/// Only for guesses: the law ignores the maneuver's constraints, and its flight need not be
/// feasible.
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "proprotor/optim/flow_map.h"

namespace proprotor::scenarios {

/// Targets and gains of FlyPilotLaw.
struct PilotLawOptions {
  double rotor_speed_target_pct = NAN;   ///< NR held by the collective, % of the reference speed; NaN: the initial NR
  double pitch_change_rad = 0.0;         ///< pitch attitude target minus the initial pitch, rad (< 0 nose down)
  double flare_s = 0.0;                  ///< length of the final flare, s (0: none)
  double flare_rotor_speed_pct = NAN;    ///< NR target at the end of the flare, %; NaN: no change
  double flare_pitch_change_rad = 0.0;   ///< pitch target at the end of the flare minus the initial pitch, rad
  double nacelle_change_rad = 0.0;       ///< nacelle target minus the initial nacelle angle, rad (< 0 forward); needs a "nacelle" control if != 0
  double nacelle_rate_radps = INFINITY;  ///< the most the nacelle control moves per second, rad/s
  double update_interval_s = 0.05;        ///< s between control updates
  double identification_time_s = 0.2;     ///< s of each identification flight
  double identification_step = 0.02;      ///< control step of the identification, control units
  double rotor_speed_bandwidth_radps = 1.0;  ///< w_N, rad/s
  double attitude_frequency_radps = 1.5;     ///< w_a, rad/s
  double attitude_damping = 0.8;             ///< zeta
};

/// The flown pilot law, sampled at every control update (t = 0 included).
struct PilotLawFlight {
  bool ok = false;
  std::string message;       ///< why it stopped early (flight reached so far kept), empty when ok
  Eigen::VectorXd time_s;    ///< n_t sample times, s
  Eigen::MatrixXd controls;  ///< n_u x n_t, control units
  Eigen::MatrixXd states;    ///< n_x x n_t
  Eigen::MatrixXd outputs;   ///< n_y x n_t (FlowMap::output_names())
  Eigen::MatrixXd effectiveness;  ///< B, 4 x 4 (rows NR, p, q, r; columns collective, lateral, longitudinal, pedal)
};

/// Flies the pilot law from (x0, u0) at t = 0 to t_end_s.
/// The flow map needs the controls collective, longitudinal, lateral and pedal (any order, others
/// held) and the outputs NR_pct, phi_deg, theta_deg, p_degps, q_degps, r_degps.
/// @param u_lower, u_upper control limits (control units), size n_u
/// @throws std::invalid_argument if a needed control or output is missing (the "nacelle" control
///         only when nacelle_change_rad != 0) or sizes disagree.
PilotLawFlight FlyPilotLaw(optim::FlowMap& flow, const Eigen::VectorXd& x0, const Eigen::VectorXd& u0,
                           const Eigen::VectorXd& u_lower, const Eigen::VectorXd& u_upper, double t_end_s,
                           const PilotLawOptions& options = PilotLawOptions());

}  // namespace proprotor::scenarios
