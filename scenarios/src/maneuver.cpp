// One-engine-inoperative maneuvers as optimal control problems (see maneuver.h).
#include "proprotor/scenarios/maneuver.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "proprotor/multibody/flight_controls.h"
#include "proprotor/multibody/propulsion.h"
#include "proprotor/scenarios/cli.h"
#include "proprotor/scenarios/fan_plot.h"
#include "proprotor/scenarios/input_error.h"
#include "proprotor/scenarios/interrupt.h"
#include "proprotor/scenarios/pilot_law.h"
#include "proprotor/scenarios/simulation.h"
#include "proprotor/scenarios/trim_command.h"
#include "proprotor/scenarios/units.h"
#include "proprotor/scenarios/vehicle_flow_map.h"
#include "proprotor/scenarios/vehicle_loader.h"
#include "proprotor/scenarios/version.h"
#include "output_file.h"
#include "scenario_file.h"
#include "yaml_checked.h"

namespace proprotor::scenarios {

namespace {

constexpr double kGravity_mps2 = 9.80665;

/// Pilot channels an optimizer control can drive, with the unit the maneuver file uses and its
/// factor to the control unit (fraction of travel, rad).
struct ChannelUnit {
  const char* name;
  const char* unit;
  double factor;
  double lower, upper;  // admissible range in the file's unit
};
constexpr ChannelUnit kChannels[] = {{"collective", "pct", 0.01, 0, 100},
                                     {"longitudinal", "pct", 0.01, -100, 100},
                                     {"lateral", "pct", 0.01, -100, 100},
                                     {"pedal", "pct", 0.01, -100, 100},
                                     {"nacelle", "deg", kDeg, 0, 95}};

std::vector<ManeuverBound> ReadBounds(const yaml::MapReader& m, bool path) {
  using yaml::Bounds;
  std::vector<ManeuverBound> out;
  for (const std::string& q : TimeHistoryColumns()) {
    if (q == "time_s" || !m.Has(q)) continue;
    const yaml::MapReader b = m.Map(q);
    ManeuverBound mb;
    mb.quantity = q;
    const std::string unit = q.substr(q.rfind('_') + 1);
    if (b.Has("value")) {
      mb.lower = mb.upper = b.Number("value", Bounds::Any(), unit);
    } else {
      mb.lower = b.NumberOr("lower", -optim::kInfinity, Bounds::Any(), unit);
      mb.upper = b.NumberOr("upper", optim::kInfinity, Bounds::Any(), unit);
      if (!(b.Has("lower") || b.Has("upper"))) b.FailHere("expected 'value', or 'lower' and/or 'upper' (" + unit + ")");
      if (mb.lower > mb.upper)
        b.Fail("upper", "expected upper >= lower (" + yaml::FormatNumber(mb.lower) + " " + unit + ")");
    }
    if (path && b.Has("from_initial")) mb.from_initial = b.Bool("from_initial");
    if (path && b.Has("samples_per_arc"))
      mb.samples_per_arc = static_cast<int>(b.Integer("samples_per_arc", Bounds::Closed(1, 100), ""));
    if (!path && b.Has("mean_revolutions")) mb.mean_revolutions = b.Number("mean_revolutions", Bounds::Closed(0, 4), "rev");
    b.Finish();
    out.push_back(mb);
  }
  m.Finish();
  return out;
}

/// The row of `times` nearest to t (the trajectory has the terminal means' sample times).
Eigen::Index NearestRow(const Eigen::VectorXd& times, double t) {
  Eigen::Index best = 0;
  (times.array() - t).abs().minCoeff(&best);
  return best;
}

/// A rotor's shaft or hub speed state (VehicleFlowMapOptions::hub_speed_states).
bool IsRotorSpeed(const std::string& name) {
  return name.find(".shaft.speed") != std::string::npos || name.find(".hub.speed") != std::string::npos;
}

int StateIndex(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::logic_error("maneuver: the vehicle has no state '" + name + "'");
  return static_cast<int>(it - names.begin());
}

optim::ShootingMethod MethodFromName(const std::string& name) {
  if (name == "dss") return optim::ShootingMethod::kSingle;
  if (name == "dms") return optim::ShootingMethod::kMultiple;
  if (name == "dsms") return optim::ShootingMethod::kSingleMultiple;
  throw std::invalid_argument("--method: expected dsms, dms or dss, got '" + name + "'");
}

int ColumnIndex(const std::string& name) {
  const auto& cols = TimeHistoryColumns();
  return static_cast<int>(std::find(cols.begin(), cols.end(), name) - cols.begin());
}

}  // namespace

Maneuver LoadManeuver(const std::string& path) {
  using yaml::Bounds;
  using yaml::MapReader;
  const yaml::YamlDocument doc = yaml::YamlDocument::FromFile(path);
  const MapReader root = doc.Root();
  Maneuver m;
  m.source_file = path;
  m.name = root.String("name");
  if (root.Has("description")) m.description = root.String("description");
  const std::string vehicle = root.String("vehicle");
  m.vehicle_file = ResolveRelativeTo(path, vehicle);
  ReadAtmosphere(root, &m.aircraft);
  m.sample_interval_s = root.NumberOr("sample_interval_s", m.sample_interval_s, Bounds::OpenClosed(0, 1), "s");
  if (root.Has("gross_weight_lb"))
    m.gross_mass_kg = root.Number("gross_weight_lb", Bounds::Closed(100, 200000), "lb") * kPoundForce / kGravity_mps2;
  {
    const MapReader t = root.Map("trim");
    m.trim.speed_mps = t.Number("speed_kt", Bounds::Closed(0, 350), "kt") * kKnot;
    m.trim.climb_mps = t.NumberOr("climb_fpm", 0.0, Bounds::Closed(-5000, 5000), "ft/min") * kFoot / 60;
    m.trim.nacelle_rad = t.NumberOr("nacelle_deg", 90.0, Bounds::Closed(0, 95), "deg") * kDeg;
    m.trim.height_m = t.NumberOr("reference_height_ft", 500.0, Bounds::Positive(), "ft") * kFoot;
    t.Finish();
  }
  {
    const MapReader f = root.Map("engine_failure");
    ReadEngineFailure(f, 0.0, &m.aircraft.propulsion.failure);  // time_s defaults to 0
    if (f.Has("live_engine_rating")) {
      const std::string r = f.Choice("live_engine_rating", {"contingency", "takeoff", "military", "max_continuous"});
      for (multibody::EngineRating e : {multibody::EngineRating::kContingency, multibody::EngineRating::kTakeoff,
                                        multibody::EngineRating::kMilitary, multibody::EngineRating::kMaxContinuous})
        if (r == multibody::EngineRatingName(e)) m.aircraft.propulsion.one_engine_inoperative_rating = e;
    }
    f.Finish();
  }
  {
    const MapReader h = root.Map("initial_height");
    m.initial_height_sign = h.Choice("objective", {"maximize", "minimize"}) == "maximize" ? -1.0 : 1.0;
    m.initial_height_lower_m = h.Number("lower_m", Bounds::NonNegative(), "m");
    m.initial_height_upper_m = h.Number("upper_m", Bounds::Closed(m.initial_height_lower_m, 1e5), "m");
    m.initial_height_guess_m = h.Number("guess_m", Bounds::Closed(m.initial_height_lower_m, m.initial_height_upper_m), "m");
    h.Finish();
  }
  {
    const MapReader t = root.Map("final_time");
    m.final_time_lower_s = t.Number("lower_s", Bounds::Positive(), "s");
    m.final_time_upper_s = t.Number("upper_s", Bounds::Closed(m.final_time_lower_s, 600), "s");
    m.final_time_guess_s = t.Number("guess_s", Bounds::Closed(m.final_time_lower_s, m.final_time_upper_s), "s");
    t.Finish();
  }
  {
    const MapReader c = root.Map("controls");
    for (const ChannelUnit& ch : kChannels) {
      if (!c.Has(ch.name)) continue;
      const MapReader k = c.Map(ch.name);
      const std::string u = ch.unit;
      ManeuverControl mc;
      mc.name = ch.name;
      mc.lower = k.Number("lower_" + u, Bounds::Closed(ch.lower, ch.upper), u == "pct" ? "%" : u) * ch.factor;
      mc.upper = k.Number("upper_" + u, Bounds::Closed(ch.lower, ch.upper), u == "pct" ? "%" : u) * ch.factor;
      if (mc.upper <= mc.lower)
        k.Fail("upper_" + u, "expected upper_" + u + " > lower_" + u + " (" + yaml::FormatNumber(mc.lower / ch.factor) + " " +
                                 (u == "pct" ? "%" : u) + ")");
      mc.rate_weight = k.Number("rate_weight", Bounds::NonNegative(), "m per (unit/s)^2");
      k.Finish();
      m.controls.push_back(mc);
    }
    c.Finish();  // unknown channels first: they say more than "none given"
    if (m.controls.empty()) c.FailHere("expected at least one of collective, longitudinal, lateral, pedal, nacelle");
  }
  if (root.Has("guess")) {
    const MapReader g = root.Map("guess");
    m.guess_pilot = g.Choice("pilot", {"hold", "stabilized"}) == "stabilized" ? Maneuver::GuessPilot::kStabilized
                                                                             : Maneuver::GuessPilot::kHold;
    PilotLawOptions& l = m.guess_law;
    l.rotor_speed_target_pct = g.NumberOr("NR_pct", NAN, Bounds::Closed(50, 130), "%");
    l.pitch_change_rad = g.NumberOr("pitch_change_deg", 0.0, Bounds::Closed(-30, 30), "deg") * kDeg;
    l.flare_s = g.NumberOr("flare_s", 0.0, Bounds::Closed(0, m.final_time_guess_s), "s");
    l.flare_rotor_speed_pct = g.NumberOr("flare_NR_pct", NAN, Bounds::Closed(50, 130), "%");
    l.flare_pitch_change_rad = g.NumberOr("flare_pitch_change_deg", 0.0, Bounds::Closed(-30, 30), "deg") * kDeg;
    l.nacelle_change_rad = g.NumberOr("nacelle_change_deg", 0.0, Bounds::Closed(-90, 90), "deg") * kDeg;
    if (l.nacelle_change_rad != 0 &&
        std::none_of(m.controls.begin(), m.controls.end(), [](const ManeuverControl& mc) { return mc.name == "nacelle"; }))
      g.Fail("nacelle_change_deg", "expected 0 without a controls.nacelle entry (the guess can only tilt a nacelle control)");
    g.Finish();
  }
  if (root.Has("terminal")) m.terminal = ReadBounds(root.Map("terminal"), false);
  if (root.Has("path")) m.path = ReadBounds(root.Map("path"), true);
  if (root.Has("discretization")) {
    const MapReader d = root.Map("discretization");
    m.arcs = static_cast<int>(d.Integer("arcs", Bounds::Closed(1, 200), ""));
    m.knots_per_arc = static_cast<int>(d.Integer("knots_per_arc", Bounds::Closed(2, 20), ""));
    if (d.Has("method")) m.method = MethodFromName(d.Choice("method", {"dsms", "dms", "dss"}));
    if (d.Has("glued_rotor_speed")) m.glue_hub_speed = d.Choice("glued_rotor_speed", {"hub", "shaft"}) == "hub";
    d.Finish();
  }
  if (root.Has("solver")) {
    const MapReader s = root.Map("solver");
    if (s.Has("max_iterations")) m.max_iterations = static_cast<int>(s.Integer("max_iterations", Bounds::Closed(0, 100000), ""));
    m.tolerance = s.NumberOr("tolerance", m.tolerance, Bounds::Open(0, 1), "");
    m.constraint_tolerance = s.NumberOr("constraint_tolerance", m.constraint_tolerance, Bounds::Open(0, 1), "");
    m.max_wall_time_s = s.NumberOr("max_wall_time_s", 0.0, Bounds::NonNegative(), "s");
    m.acceptable_objective_change =
        s.NumberOr("acceptable_objective_change", m.acceptable_objective_change, Bounds::Open(0, 1), "");
    m.threads = static_cast<int>(s.Has("threads") ? s.Integer("threads", Bounds::Closed(0, 256), "") : 0);
    if (s.Has("hessian")) {
      const std::string h = s.Choice("hessian", {"limited_memory", "bfgs", "sr1", "block_bfgs"});
      m.hessian = h == "bfgs"         ? optim::HessianApproximation::kDenseBfgs
                  : h == "sr1"        ? optim::HessianApproximation::kDenseSr1
                  : h == "block_bfgs" ? optim::HessianApproximation::kBlockBfgs
                                      : optim::HessianApproximation::kLimitedMemory;
    }
    if (s.Has("neglect_carried_sensitivities")) m.neglect_carried_sensitivities = s.Bool("neglect_carried_sensitivities");
    s.Finish();
  }
  if (root.Has("integrator")) {
    const MapReader i = root.Map("integrator");
    m.relative_tolerance = i.NumberOr("relative_tolerance", m.relative_tolerance, Bounds::Closed(1e-12, 1e-3), "");
    m.fixed_step_s = i.NumberOr("fixed_step_s", m.fixed_step_s, Bounds::Closed(0, 0.05), "s");
    m.fd_relative_step = i.NumberOr("fd_relative_step", m.fd_relative_step, Bounds::Open(0, 0.1), "");
    m.fd_state_relative_step = i.NumberOr("fd_state_relative_step", m.fd_state_relative_step, Bounds::Open(0, 0.1), "");
    i.Finish();
  }
  root.Finish();
  return m;
}

// ---------------------------------------------------------------------------------------------
// Problem and solve

namespace {

optim::TimeScale ToOptim(multibody::TimeScale s) {
  return s == multibody::TimeScale::kSlow ? optim::TimeScale::kSlow : optim::TimeScale::kFast;
}

/// Typical magnitude of a bounded quantity for the constraint scaling, by its unit: forces and
/// power in their large units, everything else (m, m/s, deg, deg/s, %) as is.
double TypicalOf(const std::string& quantity) {
  const std::string unit = quantity.substr(quantity.rfind('_') + 1);
  if (unit == "N" || unit == "Nm") return 1e4;
  if (unit == "W") return 1e5;
  return 1.0;
}

}  // namespace

bool ShiftGuessToTrim(const Eigen::VectorXd& x0, const std::vector<std::string>& names, int iz,
                      const Eigen::VectorXd& u0, const std::vector<double>& node_tau, optim::InitialGuess* g) {
  if (g->initial_state.size() != x0.size()) return false;
  Eigen::VectorXd dx = x0 - g->initial_state;
  dx[iz] = 0.0;  // H(0) is free: the previous optimum's is the guess
  if ((dx.array().abs() <= 1e-9 * (1.0 + x0.array().abs())).all()) return false;
  g->initial_state += dx;
  if (g->knot_values.cols() > 0 && g->knot_values.rows() == u0.size())
    g->knot_values.colwise() += u0 - g->knot_values.col(0);
  if (g->node_states.rows() == x0.size() && g->node_states.cols() == static_cast<Eigen::Index>(node_tau.size())) {
    const std::array<std::pair<const char*, const char*>, 3> axes{
        {{"fuselage.x_E", "fuselage.vx_E"}, {"fuselage.y_E", "fuselage.vy_E"}, {"fuselage.z_E", "fuselage.vz_E"}}};
    for (Eigen::Index i = 0; i < g->node_states.cols(); ++i) {
      g->node_states.col(i) += dx;
      const double t = node_tau[static_cast<size_t>(i)] * g->final_time;  // s, the previous T_f
      for (const auto& [position, velocity] : axes)
        g->node_states(StateIndex(names, position), i) += dx[StateIndex(names, velocity)] * t;
    }
  }
  return true;
}

ManeuverResult SolveManeuver(const multibody::VehicleConfig& file_vehicle, const Maneuver& m,
                             const optim::SolveResult* previous, std::ostream* log) {
  const auto wall0 = std::chrono::steady_clock::now();
  multibody::VehicleConfig vehicle = file_vehicle;
  if (m.gross_mass_kg > 0) vehicle.aircraft.total.mass_kg = m.gross_mass_kg;
  ManeuverResult res;
  res.path = m.path;  // from_initial resolved once the trim is known
  auto say = [&](const std::string& s) {
    if (log) *log << s << '\n' << std::flush;
  };
  // 1. The trim (no failure in the trim assembly; its torque is the failure law's T1).
  AircraftOptions trim_options = m.aircraft;
  trim_options.propulsion.failure.enabled = false;
  res.trim = TrimByContinuation(vehicle, trim_options, m.trim);
  if (!res.trim.converged) {
    res.solve.status = optim::SolveStatus::kSolverFailure;
    res.solve.message = "the trim did not converge: " + res.trim.message;
    return res;
  }
  {
    std::ostringstream s;
    s << "trim " << m.trim.speed_mps / kKnot << " kt: converged, power " << res.trim.total_power_W / kHorsepower
      << " hp, pitch " << res.trim.pitch_rad / kDeg << " deg (" << res.trim.wall_time_s << " s)";
    say(s.str());
  }
  // 2. The flow map of the free aircraft with the engine failure.
  AircraftOptions ao = m.aircraft;
  ao.trim_pose.reset();
  if (!(ao.propulsion.failure.torque_required_Nm > 0))
    ao.propulsion.failure.torque_required_Nm = res.trim.torque_Nm[0] + res.trim.torque_Nm[1];
  VehicleFlowMapOptions fo;
  fo.controls.clear();
  for (const ManeuverControl& c : m.controls) fo.controls.push_back(c.name);
  fo.control_mode = VehicleFlowMapOptions::ControlMode::kAbsolute;
  fo.integrator = DefaultSimulationIntegrator(m.relative_tolerance);
  fo.fixed_step_s = m.fixed_step_s;
  fo.hub_speed_states = m.glue_hub_speed;
  VehicleFlowMap flow(vehicle, ao, res.trim.pilot, fo);
  const Aircraft& aircraft = flow.aircraft();
  const std::vector<std::string> names = flow.state_names();
  const Eigen::VectorXd x_trim = FreeFlightState(aircraft, res.trim);  // model coordinates
  Eigen::VectorXd x0 = x_trim;
  flow.ToFlowState(x0);
  const int iz = StateIndex(names, "fuselage.z_E");
  // Path bounds relative to the value at t = 0: the outputs of the trim state and controls.
  if (std::any_of(m.path.begin(), m.path.end(), [](const ManeuverBound& b) { return b.from_initial; })) {
    const Eigen::VectorXd y0 = flow.CalcOutputs(0.0, x_trim, res.trim.pilot);
    const std::vector<std::string> outputs = flow.output_names();
    for (ManeuverBound& b : res.path) {
      const auto j = std::find(outputs.begin(), outputs.end(), b.quantity);
      if (j == outputs.end()) throw std::logic_error("maneuver: no output " + b.quantity);
      b = b.Resolved(y0[j - outputs.begin()]);
    }
  }

  // 3. The optimal control problem.
  optim::OptimalControlProblem p;
  const Eigen::VectorXd typical = StateGroupAbsoluteTolerances(aircraft, 1.0);
  const auto& info = aircraft.model().state_info();
  for (size_t i = 0; i < names.size(); ++i) {
    optim::StateSpec s;
    s.name = names[i];
    s.time_scale = ToOptim(info[i].time_scale);
    // Engine torque and governor integral: carried by single shooting in DSMS, not glued. Their
    // values are stiff functions of the rotor speed (governor gain 4,500 N m/rad on the XV-15),
    // so glued rows in N m could not reach the constraint tolerance (docs/maneuvers.md).
    if (s.name.find(".engine.") != std::string::npos) s.time_scale = optim::TimeScale::kFast;
    s.initial_value = x0[static_cast<Eigen::Index>(i)];
    s.typical = typical[static_cast<Eigen::Index>(i)];
    // The glued (slow) states are NLP variables: their typical magnitude is the NLP scaling
    // (Ipopt user-scaling, 1/typical), so it must be the size of their change in a maneuver
    // (Betts, "Practical Methods for Optimal Control", 2nd ed., sec. 1.16), not the integrator's
    // absolute-tolerance scale used for the fast states (0.01 rad on the attitude, the full
    // rotor speed on the shaft): with those the scaled attitude moved ~17 and the scaled rotor
    // speed ~0.15 in the hover RTO, and the quasi-Newton iterations wandered (docs/maneuvers.md).
    if (s.time_scale == optim::TimeScale::kSlow) {
      if (info[i].unit == "rad") s.typical = 0.1;                                 // attitude, nacelle angle
      else if (s.name == "fuselage.x_E" || s.name == "fuselage.y_E") s.typical = 10.0;  // m
      else if (IsRotorSpeed(s.name))                                              // 5 % of the trim speed
        s.typical = 0.05 * std::max(std::abs(x0[static_cast<Eigen::Index>(i)]), 1.0);
    }
    s.perturbation = m.fd_state_relative_step * s.typical;
    // Bounds at the arc boundaries on the slow rigid-body states: the model's valid envelope,
    // and a box that keeps the multiple-shooting node variables from running away.
    const double x = s.initial_value;
    auto box = [&](double lo, double hi) {
      s.lower = lo;
      s.upper = hi;
    };
    if (s.name == "fuselage.euler_x" || s.name == "fuselage.euler_y") box(-1.2, 1.2);  // rad (69 deg)
    else if (s.name == "fuselage.wx_E" || s.name == "fuselage.wy_E" || s.name == "fuselage.wz_E") box(-2.0, 2.0);  // rad/s
    else if (s.name == "fuselage.vx_E" || s.name == "fuselage.vy_E" || s.name == "fuselage.vz_E") box(-120.0, 120.0);  // m/s
    else if (IsRotorSpeed(s.name))  // 50-130 % of the trim speed, either sense
      box(std::min(0.5 * x, 1.3 * x), std::max(0.5 * x, 1.3 * x));
    p.states.push_back(s);
  }
  optim::StateSpec& z = p.states[static_cast<size_t>(iz)];
  z.lower = -(m.initial_height_upper_m + 100.0);  // m: below ground the flow map fails anyway
  z.upper = 0.0;
  z.initial_free = true;
  z.initial_lower = -m.initial_height_upper_m;
  z.initial_upper = -m.initial_height_lower_m;
  z.initial_value = -m.initial_height_guess_m;
  z.typical = 10.0;
  z.perturbation = m.fd_state_relative_step * z.typical;
  const multibody::PilotInputs& tp = res.trim.pilot;
  for (const ManeuverControl& c : m.controls) {
    optim::ControlSpec cs;
    cs.name = c.name;
    cs.lower = c.lower;
    cs.upper = c.upper;
    cs.guess = c.name == "collective"     ? tp.collective.value
               : c.name == "longitudinal" ? tp.longitudinal.value
               : c.name == "lateral"      ? tp.lateral.value
               : c.name == "pedal"        ? tp.pedal.value
                                          : tp.nacelle_rad.value;
    if (cs.guess < c.lower || cs.guess > c.upper) {
      const ChannelUnit& ch = *std::find_if(std::begin(kChannels), std::end(kChannels),
                                            [&](const ChannelUnit& k) { return c.name == k.name; });
      std::ostringstream s;
      s << "the trim needs " << c.name << " = " << cs.guess / ch.factor << " " << ch.unit
        << ", outside the file's controls." << c.name << " limits [" << c.lower / ch.factor << ", "
        << c.upper / ch.factor << "] " << ch.unit;
      res.solve.status = optim::SolveStatus::kSolverFailure;
      res.solve.message = s.str();
      return res;
    }
    cs.typical = c.name == "nacelle" ? 1.0 : 0.5;
    // The nacelle control is the nacelle angle itself (PilotInputs::nacelle_prescribed, the
    // paper's DNAC control), so the conversion actuator's rate limit (the vehicle's
    // conversion_rate_degps, 7.5 deg/s on the XV-15) is a constraint on the control: without it
    // the DNAC optimum swung the nacelles by 5-7 deg within each 1-s arc at up to 24 deg/s.
    if (c.name == "nacelle") cs.rate_limit = vehicle.nacelle.actuator_rate_limit_radps;
    p.controls.push_back(cs);
    // The controls are continuous through the failure: at t = 0 they are the trim's. Without this
    // row the first knot is free and the optimum steps the collective at the failure instant
    // (up from the 45.7 % trim to 48.2 % in the cold hover RTO lower), which no pilot or actuator can do.
    p.boundary_constraints.push_back({c.name, optim::BoundaryPoint::kInitial, cs.guess, cs.guess, cs.typical});
  }
  p.final_time.free = true;
  p.final_time.value = m.final_time_guess_s;
  p.final_time.lower = m.final_time_lower_s;
  p.final_time.upper = m.final_time_upper_s;
  p.num_arcs = m.arcs;
  p.knots_per_arc = m.knots_per_arc;
  p.control_rate_weight = Eigen::MatrixXd::Zero(p.num_controls(), p.num_controls());
  for (int j = 0; j < p.num_controls(); ++j) p.control_rate_weight(j, j) = m.controls[static_cast<size_t>(j)].rate_weight;
  p.mayer_terms.push_back({"H_m", optim::BoundaryPoint::kInitial, m.initial_height_sign});
  // Terminal means: the window in tau from the T_f guess (it scales with T_f, by 1-2 % between
  // guess and optimum in the shipped files), the revolution at the trim's rotor speed.
  const size_t first_terminal = p.boundary_constraints.size();
  for (const ManeuverBound& b : m.terminal) {
    optim::BoundaryConstraint bc{b.quantity, optim::BoundaryPoint::kFinal, b.lower, b.upper, TypicalOf(b.quantity)};
    if (b.mean_revolutions > 0) {
      bc.mean_samples = std::max(2, static_cast<int>(std::lround(ManeuverBound::kSamplesPerRevolution * b.mean_revolutions)));
      bc.mean_window_tau = b.mean_revolutions * 2 * M_PI / res.trim.rotor_speed_radps / m.final_time_guess_s;
      if (!(bc.mean_window_tau <= 1.0 / m.arcs)) {
        std::ostringstream why;
        why << "the mean over " << b.mean_revolutions << " rev (" << bc.mean_window_tau * m.final_time_guess_s
            << " s at the trim's rotor speed) is longer than the last arc (" << m.final_time_guess_s / m.arcs
            << " s at the T_f guess): expected fewer revolutions or arcs";
        throw InputError(m.source_file, "terminal." + b.quantity + ".mean_revolutions", 0, 0, why.str());
      }
    }
    p.boundary_constraints.push_back(bc);
  }
  for (const ManeuverBound& b : res.path)
    p.path_constraints.push_back({b.quantity, b.lower, b.upper, b.samples_per_arc, TypicalOf(b.quantity)});
  p.objective_typical = 10.0;

  // 4. The guess: a previous solution, or a flight from the trim (the trim controls held, or the
  // stabilizing pilot law) with H(0) set so that it ends at the terminal height (when the
  // maneuver prescribes one), else its lowest point is at the path constraint's lowest height (the
  // CTO's 35 ft); without either, the file's H(0) guess.
  optim::InitialGuess guess;
  bool other_trim = false;  // the previous solution is of another initial state
  if (previous != nullptr) {
    guess = optim::guess_from(*previous);
    // A helicopter-mode solution warm-starts the DNAC variant with the nacelle held at its trim
    // value: that flight is feasible for DNAC too, so DNAC starts from the helicopter optimum.
    const Eigen::Index nu = p.num_controls();
    if (guess.knot_values.rows() == nu - 1 && p.controls.back().name == "nacelle") {
      guess.knot_values.conservativeResize(nu, Eigen::NoChange);
      guess.knot_values.row(nu - 1).setConstant(p.controls.back().guess);
      say("guess: the previous solution has no nacelle control; nacelle held at the trim's");
    }
    Eigen::VectorXd u0(nu);
    for (Eigen::Index j = 0; j < nu; ++j) u0[j] = p.controls[static_cast<size_t>(j)].guess;
    other_trim = ShiftGuessToTrim(x0, names, iz, u0, p.arc_grid(), &guess);
    if (other_trim) {
      std::ostringstream s;
      s << "guess: the previous solution starts from another trim (forward speed "
        << previous->initial_state[StateIndex(names, "fuselage.vx_E")] << " m/s, here " << x0[StateIndex(names, "fuselage.vx_E")]
        << " m/s): controls and node states shifted by the trims' difference";
      say(s.str());
    }
  } else {
    guess.final_time = m.final_time_guess_s;
    Eigen::VectorXd x = x0;
    x[iz] = -m.initial_height_guess_m;
    const ManeuverBound* it = nullptr;  // the height bound the guessed flight aims at
    bool terminal_height = false;
    for (const ManeuverBound& b : m.terminal)
      if (b.quantity == "H_m") it = &b, terminal_height = true;
    for (const ManeuverBound& b : res.path)
      if (it == nullptr && b.quantity == "H_m" && std::isfinite(b.lower)) it = &b;
    const double target = it == nullptr                                     ? 0.0
                          : std::isfinite(it->lower) && std::isfinite(it->upper) ? 0.5 * (it->lower + it->upper)
                          : std::isfinite(it->lower)                           ? it->lower
                                                                               : it->upper;
    std::string how = "trim controls held";
    if (m.guess_pilot == Maneuver::GuessPilot::kStabilized) {
      // Flown from the top of the H(0) range (out of ground effect, clear of the ground), then
      // shifted down: the flight does not depend on height out of ground effect.
      const Eigen::Index nu = p.num_controls();
      Eigen::VectorXd u0(nu), lo(nu), hi(nu);
      for (Eigen::Index j = 0; j < nu; ++j) {
        const optim::ControlSpec& c = p.controls[static_cast<size_t>(j)];
        u0[j] = c.guess, lo[j] = c.lower, hi[j] = c.upper;
      }
      x[iz] = -m.initial_height_upper_m;
      PilotLawOptions law = m.guess_law;
      law.nacelle_rate_radps = vehicle.nacelle.actuator_rate_limit_radps;  // the rate bound of the nacelle control
      const auto fl = std::make_shared<PilotLawFlight>(FlyPilotLaw(flow, x, u0, lo, hi, m.final_time_guess_s, law));
      if (!fl->ok) {
        res.solve.status = optim::SolveStatus::kSolverFailure;
        res.solve.message = "guess: " + fl->message;
        return res;
      }
      const Eigen::RowVectorXd zE = fl->states.row(iz);  // m, down positive, along the guess flight
      const double shift = it == nullptr ? -m.initial_height_guess_m - x[iz]
                                         : -target - (terminal_height ? zE[zE.size() - 1] : zE.maxCoeff());
      x[iz] = std::clamp(x[iz] + shift, -m.initial_height_upper_m, -m.initial_height_lower_m);
      fl->states.row(iz).array() += x[iz] - zE[0];
      const double Tf = m.final_time_guess_s;
      auto at = [fl, Tf](const Eigen::MatrixXd& v, double tau) -> Eigen::VectorXd {
        const Eigen::VectorXd& t = fl->time_s;
        const double s = std::clamp(tau * Tf, t[0], t[t.size() - 1]);
        Eigen::Index k = std::upper_bound(t.data(), t.data() + t.size(), s) - t.data() - 1;
        k = std::clamp<Eigen::Index>(k, 0, t.size() - 2);
        const double w = (s - t[k]) / (t[k + 1] - t[k]);
        return (1 - w) * v.col(k) + w * v.col(k + 1);
      };
      guess.control = [fl, at](double tau) { return at(fl->controls, tau); };
      guess.state = [fl, at](double tau) { return at(fl->states, tau); };
      std::ostringstream s;
      s << "stabilized pilot law (effectiveness per unit control, rows NR %/s, p q r deg/s^2, columns "
           "collective lateral longitudinal pedal: "
        << fl->effectiveness.format(Eigen::IOFormat(3, 0, " ", "; ")) << ")";
      how = s.str();
    } else if (it != nullptr) {
      Eigen::MatrixXd knots(p.num_controls(), 2);
      for (int j = 0; j < p.num_controls(); ++j) knots.row(j).setConstant(p.controls[static_cast<size_t>(j)].guess);
      const optim::ArcControl hold(0.0, m.final_time_guess_s, knots);
      optim::ArcRequest rq;
      rq.t_start = 0.0;
      rq.t_end = m.final_time_guess_s;
      optim::ArcSolution sol;
      optim::FlowStatus st = flow.integrate_arc(x, hold, rq, &sol);
      if (!st.ok && m.initial_height_upper_m > m.initial_height_guess_m) {
        // From the guessed height the fixed-control flight may reach the ground before T_f (the
        // hover RTO upper branch: from 40 m it is at the ground after 9.15 s of the 10): measure
        // the height lost from the top of the H(0) range instead.
        say("guess: the fixed-control flight from H(0) = " + std::to_string(m.initial_height_guess_m) +
            " m failed (" + st.message + "); measuring it from H(0) = " + std::to_string(m.initial_height_upper_m) + " m");
        x[iz] = -m.initial_height_upper_m;
        st = flow.integrate_arc(x, hold, rq, &sol);
      }
      if (st.ok) {
        const double drop = sol.x_end[iz] - x[iz];  // > 0: the aircraft sank
        x[iz] = std::clamp(-(target + drop), -m.initial_height_upper_m, -m.initial_height_lower_m);
      } else {
        x[iz] = -m.initial_height_guess_m;
        say("guess: the fixed-control flight failed (" + st.message + "); H(0) guess kept");
      }
    }
    guess.initial_state = x;
    res.guess_initial_height_m = -x[iz];
    std::ostringstream s;
    s << "guess: " << how << ", H(0) = " << -x[iz] << " m, T_f = " << m.final_time_guess_s << " s";
    say(s.str());
  }

  // 5. Solve.
  optim::SolverOptions so;
  so.method = m.method;
  so.derivatives.scheme = optim::FiniteDifference::kForward;
  so.derivatives.relative_step = m.fd_relative_step;
  so.derivatives.num_threads = m.threads > 0 ? m.threads : std::max(1u, std::thread::hardware_concurrency());
  so.derivatives.neglect_carried_sensitivities = m.neglect_carried_sensitivities;
  so.max_iterations = m.max_iterations;
  so.tolerance = m.tolerance;
  so.constraint_tolerance = m.constraint_tolerance;
  so.max_wall_time_in_seconds = m.max_wall_time_s;
  so.trajectory_sample_interval = m.sample_interval_s;
  so.stop_requested = &InterruptFlag();  // Ctrl-C / SIGTERM when the CLI installed its handler
  so.hessian = m.hessian;
  // Stop at the gradients' noise floor: feasible and the objective no longer moving.
  so.ipopt_numeric_options["acceptable_tol"] = 1.0;
  so.ipopt_numeric_options["acceptable_dual_inf_tol"] = 1e10;
  so.ipopt_numeric_options["acceptable_constr_viol_tol"] = m.constraint_tolerance;
  so.ipopt_numeric_options["acceptable_obj_change_tol"] = m.acceptable_objective_change;
  so.ipopt_integer_options["acceptable_iter"] = 3;
  so.print_level = log != nullptr ? 5 : 0;
  // A previous solution on the same grid also hands over Ipopt's multipliers and the BFGS matrix,
  // matched by name (so also to the DNAC variant, whose nacelle rows start from zero).
  // From another trim they are not carried: Ipopt's warm start with them begins at mu 1e-6 with
  // the variables pushed 1e-9 from their bounds, a start for the same problem near its optimum,
  // not for a neighbour whose active bounds differ (docs/maneuvers.md, the 10-kt sweep points).
  if (previous != nullptr && !other_trim) {
    say("guess: previous solution; " + optim::carry_warm_start(*previous, p, flow, &so));
    so.primal_warm_start = so.warm_start_constraint_multipliers.size() == 0;
  } else if (previous != nullptr) {
    say("guess: previous solution of another trim; its multipliers and BFGS matrix not carried");
    so.primal_warm_start = true;
  }
  {
    std::ostringstream s;
    s << "optimize " << m.name << ": " << optim::to_string(m.method) << ", " << m.arcs << " arcs x " << m.knots_per_arc
      << " knots, " << p.num_states() << " states, " << p.num_controls() << " controls, " << so.derivatives.num_threads
      << " threads";
    say(s.str());
  }
  res.solve = optim::solve(p, flow, so, guess);
  // NaN, not a height, when the returned point could not be evaluated (the message says why).
  res.initial_height_m = res.solve.initial_state.size() > iz ? -res.solve.initial_state[iz] : NAN;

  // 6. The time history and the constraints checked on it.
  const optim::Trajectory& tr = res.solve.trajectory;
  if (tr.time.size() > 0) {
    const int ny = static_cast<int>(flow.output_names().size());
    res.rows.resize(tr.time.size(), ny + 1);
    res.rows.col(0) = tr.time;
    res.rows.rightCols(ny) = tr.outputs.transpose();
    res.history_violation = 0.0;  // until a sample says otherwise
    res.worst_constraint.clear();
    auto check = [&](const ManeuverBound& b, Eigen::Index from) {
      const int j = ColumnIndex(b.quantity);
      for (Eigen::Index i = from; i < res.rows.rows(); ++i) {
        const double v = res.rows(i, j);
        const double e = std::isfinite(v) ? std::max(b.lower - v, v - b.upper) : INFINITY;  // NaN passes no bound
        if (e > res.history_violation) {
          res.history_violation = e;
          res.worst_constraint = b.quantity;
        }
      }
    };
    for (const ManeuverBound& b : res.path) check(b, 0);
    for (size_t i = 0; i < m.terminal.size(); ++i) {
      const ManeuverBound& b = m.terminal[i];
      const std::vector<double> taus = optim::terminal_mean_taus(p.boundary_constraints[first_terminal + i]);
      if (taus.empty()) {
        check(b, res.rows.rows() - 1);
        continue;
      }
      ManeuverResult::TerminalMean tm;
      tm.quantity = b.quantity;
      const int j = ColumnIndex(b.quantity);
      for (double tau : taus) {
        const double t = tau * res.solve.final_time;
        tm.times_s.push_back(t);
        const Eigen::Index r = NearestRow(res.rows.col(0), t);
        tm.value += res.rows(r, j) / static_cast<double>(taus.size());
      }
      const double e = std::isfinite(tm.value) ? std::max(b.lower - tm.value, tm.value - b.upper) : INFINITY;
      if (e > res.history_violation) {
        res.history_violation = e;
        res.worst_constraint = b.quantity + " (mean)";
      }
      res.terminal_means.push_back(tm);
    }
  }  // else nothing to check, which is not a clean history: the defaults say so
  res.on_bound = BoxBoundsReached(m, res.initial_height_m, res.solve.final_time);
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

std::vector<std::string> BoxBoundsReached(const Maneuver& m, double H0_m, double Tf_s) {
  const double tol = m.constraint_tolerance;
  std::vector<std::string> on;
  if (H0_m >= m.initial_height_upper_m - tol) on.push_back("H0_max");
  if (H0_m <= m.initial_height_lower_m + tol) on.push_back("H0_min");
  if (m.final_time_upper_s > m.final_time_lower_s) {
    if (Tf_s >= m.final_time_upper_s - tol) on.push_back("Tf_max");
    if (Tf_s <= m.final_time_lower_s + tol) on.push_back("Tf_min");
  }
  return on;
}

// ---------------------------------------------------------------------------------------------
// Output

namespace {

/// {quantity: {"times_s": [...], "value": mean}} of the terminal means (empty object if none).
nlohmann::json TerminalMeansJson(const ManeuverResult& r) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& tm : r.terminal_means) out[tm.quantity] = {{"times_s", tm.times_s}, {"value", tm.value}};
  return out;
}

nlohmann::json MatrixJson(const Eigen::MatrixXd& a) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    std::vector<double> r(static_cast<size_t>(a.cols()));
    for (Eigen::Index j = 0; j < a.cols(); ++j) r[static_cast<size_t>(j)] = a(i, j);
    rows.push_back(r);
  }
  return rows;
}

Eigen::MatrixXd MatrixFromJson(const nlohmann::json& j) {
  const size_t n = j.size(), c = n ? j[0].size() : 0;
  Eigen::MatrixXd a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(c));
  for (size_t r = 0; r < n; ++r) {
    if (j[r].size() != c) throw std::invalid_argument("ragged matrix");
    for (size_t k = 0; k < c; ++k) a(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k)) = j[r][k].get<double>();
  }
  return a;
}

}  // namespace

std::vector<std::string> WriteManeuverResult(const std::string& dir, const multibody::VehicleConfig& vehicle,
                                             const Maneuver& m, const ManeuverResult& r) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> written;
  const optim::SolveResult& s = r.solve;
  // A result without a time history or knots (a failed trim) leaves an earlier solve's files in
  // a reused directory as they are: they may be what a user continues from (summary.json, always
  // written, says which solve it describes).
  auto write_if = [&](const std::string& name, bool have, const auto& text) {
    if (!have) return;
    WriteTextFile(dir + "/" + name, text());
    written.push_back(dir + "/" + name);
  };
  write_if("maneuver.csv", r.rows.rows() > 0, [&] { return TimeHistoryCsv(r.rows); });
  nlohmann::json summary = {
      {"command", "optimize"},
      {"maneuver", m.name},
      {"description", m.description},
      {"maneuver_file", m.source_file},
      {"vehicle", vehicle.name},
      {"vehicle_file", m.vehicle_file},
      {"blade_segments", vehicle.rotor.blade.segments},
      {"gross_mass_kg", m.gross_mass_kg > 0 ? m.gross_mass_kg : vehicle.aircraft.total.mass_kg},
      {"speed_kt", m.trim.speed_mps / kKnot},
      {"live_engine_rating", multibody::EngineRatingName(m.aircraft.propulsion.one_engine_inoperative_rating)},
      {"nacelle_deg", m.trim.nacelle_rad / kDeg},
      {"dnac", std::any_of(m.controls.begin(), m.controls.end(), [](const ManeuverControl& c) { return c.name == "nacelle"; })},
      {"method", optim::to_string(s.method)},
      {"status", r.trim.converged ? optim::to_string(s.status) : "trim_failed"},
      {"message", s.message},
      {"H0_m", r.initial_height_m},
      {"guess_H0_m", std::isfinite(r.guess_initial_height_m) ? nlohmann::json(r.guess_initial_height_m) : nlohmann::json(nullptr)},
      {"Tf_s", s.final_time},
      {"objective", s.objective},
      {"constraint_violation", s.constraint_violation},
      {"solver_worst_constraint", s.worst_constraint},
      {"dual_infeasibility", std::isfinite(s.dual_infeasibility) ? nlohmann::json(s.dual_infeasibility) : nlohmann::json(nullptr)},
      {"worst_dual_variable", s.worst_dual_variable},
      {"history_violation", r.history_violation},
      {"terminal_means", TerminalMeansJson(r)},
      {"worst_constraint", r.worst_constraint},
      {"on_bound", r.on_bound},
      {"iterations", s.iterations},
      {"flowmap_evals", s.flowmap_evaluations},
      {"flowmap_failures", s.flowmap_failures},
      {"threads", s.num_threads},
      {"wall_s", r.wall_time_s},
      {"solver_wall_s", s.wall_seconds.total},
      {"arcs", m.arcs},
      {"knots_per_arc", m.knots_per_arc},
      {"trim", {{"converged", r.trim.converged}, {"residual", r.trim.residual}, {"power_W", r.trim.total_power_W},
                {"pitch_deg", r.trim.pitch_rad / kDeg}}},
      {"versions", {{"proprotor_scenarios", version()}}}};
  WriteTextFile(dir + "/summary.json", summary.dump(2) + "\n");
  written.push_back(dir + "/summary.json");
  write_if("solution.json", s.knot_values.size() > 0, [&] {
    nlohmann::json sol = {{"maneuver", m.name},
                          {"method", optim::to_string(s.method)},
                          {"final_time_s", s.final_time},
                          {"initial_state", std::vector<double>(s.initial_state.data(), s.initial_state.data() + s.initial_state.size())},
                          {"knot_values", MatrixJson(s.knot_values)},
                          {"node_states", MatrixJson(s.node_states)}};
    // Ipopt's multipliers and the dense BFGS matrix, so that a --guess run of the same problem
    // continues the solve instead of restarting the barrier and the Hessian.
    auto vec = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
    if (s.constraint_multipliers.size() > 0) {
      sol["constraint_multipliers"] = vec(s.constraint_multipliers);
      sol["lower_bound_multipliers"] = vec(s.lower_bound_multipliers);
      sol["upper_bound_multipliers"] = vec(s.upper_bound_multipliers);
    }
    if (s.hessian.size() > 0) sol["hessian"] = MatrixJson(s.hessian);
    sol["knot_tau"] = vec(s.knot_tau);
    sol["variable_names"] = s.variable_names;
    sol["constraint_names"] = s.constraint_names;
    return sol.dump() + "\n";
  });
  // Bounds for the plots (scripts/plot_simulation.py --bounds).
  nlohmann::json bounds = {{"events", {{{"time_s", m.aircraft.propulsion.failure.time_s}, {"label", "engine failure"}}}}};
  auto pair = [](double lo, double hi) {
    return nlohmann::json::array({std::isfinite(lo) ? nlohmann::json(lo) : nlohmann::json(nullptr),
                                  std::isfinite(hi) ? nlohmann::json(hi) : nlohmann::json(nullptr)});
  };
  for (const ManeuverBound& b : r.path) bounds[b.quantity]["path"] = pair(b.lower, b.upper);
  for (const ManeuverBound& b : m.terminal) bounds[b.quantity]["terminal"] = pair(b.lower, b.upper);
  WriteTextFile(dir + "/plot_bounds.json", bounds.dump(2) + "\n");
  written.push_back(dir + "/plot_bounds.json");
  return written;
}

optim::SolveResult ReadManeuverSolution(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(path, "", 0, 0, "cannot read the solution file");
  optim::SolveResult s;
  try {
    const nlohmann::json j = nlohmann::json::parse(f);
    s.final_time = j.at("final_time_s").get<double>();
    const std::vector<double> x0 = j.at("initial_state").get<std::vector<double>>();
    s.initial_state = Eigen::Map<const Eigen::VectorXd>(x0.data(), static_cast<Eigen::Index>(x0.size()));
    s.knot_values = MatrixFromJson(j.at("knot_values"));
    s.node_states = MatrixFromJson(j.at("node_states"));
    if (j.contains("method")) s.method = MethodFromName(j.at("method").get<std::string>());
    auto vec = [&](const char* key) {
      const std::vector<double> v = j.at(key).get<std::vector<double>>();
      return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
    };
    if (j.contains("constraint_multipliers")) {
      s.constraint_multipliers = vec("constraint_multipliers");
      s.lower_bound_multipliers = vec("lower_bound_multipliers");
      s.upper_bound_multipliers = vec("upper_bound_multipliers");
    }
    if (j.contains("hessian")) s.hessian = MatrixFromJson(j.at("hessian"));
    if (j.contains("knot_tau")) s.knot_tau = vec("knot_tau");
    if (j.contains("variable_names")) {
      s.variable_names = j.at("variable_names").get<std::vector<std::string>>();
      s.constraint_names = j.at("constraint_names").get<std::vector<std::string>>();
    }
  } catch (const std::exception& e) {
    throw InputError(path, "", 0, 0, std::string("not a solution.json written by proprotor optimize (") + e.what() + ")");
  }
  // The parts must fit each other (a warm start indexes one by the other).
  auto expect = [&](const char* key, Eigen::Index got, Eigen::Index want, const char* what) {
    if (got != want)
      throw InputError(path, key, 0, 0,
                       "has " + std::to_string(got) + " entries, expected " + std::to_string(want) + " (" + what + ")");
  };
  const auto nv = static_cast<Eigen::Index>(s.variable_names.size()), nc = static_cast<Eigen::Index>(s.constraint_names.size());
  if (s.knot_tau.size() > 0) expect("knot_tau", s.knot_tau.size(), s.knot_values.cols(), "one per knot_values column");
  if (s.node_states.size() > 0) expect("node_states", s.node_states.rows(), s.initial_state.size(), "rows: one per initial_state entry");
  if (s.constraint_multipliers.size() > 0) {
    if (nv == 0) throw InputError(path, "variable_names", 0, 0, "missing: the multipliers cannot be matched without the names");
    expect("constraint_multipliers", s.constraint_multipliers.size(), nc, "one per constraint_names entry");
    expect("lower_bound_multipliers", s.lower_bound_multipliers.size(), nv, "one per variable_names entry");
    expect("upper_bound_multipliers", s.upper_bound_multipliers.size(), nv, "one per variable_names entry");
  }
  if (s.hessian.size() > 0) {
    expect("hessian", s.hessian.cols(), s.hessian.rows(), "columns: a square matrix");
    if (nv > 0) expect("hessian", s.hessian.rows(), nv, "rows: one per variable_names entry");
  }
  return s;
}

int RunOptimizeCommand(const std::vector<std::string>& args, std::ostream& out) {
  const CliArguments a = ParseCliArguments(args, {"method", "speed-kt", "out", "guess", "plots", "verbose"}, "optimize");
  const bool plots = FlagOption(a, "plots", true);  // checked before the run, not after it
  if (a.positional.size() != 1)
    throw std::invalid_argument("optimize: expected one maneuver file, got " + std::to_string(a.positional.size()) +
                                " positional arguments");
  Maneuver m = LoadManeuver(a.positional[0]);
  if (a.options.count("method")) m.method = MethodFromName(a.options.at("method"));
  if (a.options.count("speed-kt")) {
    const double v = ParseNumber(a.options.at("speed-kt"), "--speed-kt (kt)");
    if (v < 0 || v > 350)
      throw std::invalid_argument("--speed-kt: expected an airspeed in [0, 350] kt, got " + a.options.at("speed-kt"));
    m.trim.speed_mps = v * kKnot;
  }
  const multibody::VehicleConfig vehicle = LoadVehicle(m.vehicle_file);
  std::ostringstream speed;
  speed << std::lround(m.trim.speed_mps / kKnot);
  const std::string dir = a.options.count("out") ? a.options.at("out") : "results/" + m.name + "_" + speed.str() + "kt";
  optim::SolveResult previous;
  const bool warm = a.options.count("guess") > 0;
  if (warm) previous = ReadManeuverSolution(a.options.at("guess"));
  const bool verbose = FlagOption(a, "verbose", false);
  InstallInterruptHandler();
  const ManeuverResult r = SolveManeuver(vehicle, m, warm ? &previous : nullptr, verbose ? &out : nullptr);
  out << "optimize " << m.name << " at " << m.trim.speed_mps / kKnot << " kt: " << r.solve.brief_report() << '\n'
      << "H0 = " << r.initial_height_m << " m, Tf = " << r.solve.final_time << " s, worst bound violation in the time "
      << "history " << r.history_violation << (r.worst_constraint.empty() ? "" : " (" + r.worst_constraint + ")")
      << ", " << r.wall_time_s << " s";
  if (std::isfinite(r.solve.dual_infeasibility))
    out << ", dual infeasibility " << r.solve.dual_infeasibility << " (scaled, " << r.solve.worst_dual_variable << ")";
  out << '\n';
  for (const std::string& b : r.on_bound)
    out << "on the file's " << b << " bound: this H0 is the box's, not the maneuver's (a wider bound may move it)\n";
  for (const auto& p : WriteManeuverResult(dir, vehicle, m, r)) out << "wrote " << p << '\n';
  if (plots && r.rows.rows() > 1) {
    if (RunPlotScript("plot_simulation.py", {dir + "/maneuver.csv", dir, "--title", m.name, "--bounds",
                                             dir + "/plot_bounds.json", "--prefix", "maneuver"}) != 0)
      out << "warning: plotting failed (scripts/plot_simulation.py needs python3-matplotlib); the CSV is complete\n";
  }
  return r.solve.success() ? 0 : 1;
}

}  // namespace proprotor::scenarios
