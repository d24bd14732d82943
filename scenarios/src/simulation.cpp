// Free-flight simulation from a trim (see simulation.h).
#include "proprotor/scenarios/simulation.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "proprotor/scenarios/cli.h"
#include "proprotor/scenarios/fan_plot.h"
#include "proprotor/scenarios/trim_command.h"
#include "proprotor/scenarios/units.h"
#include "proprotor/scenarios/vehicle_loader.h"
#include "proprotor/scenarios/version.h"
#include "output_file.h"
#include "scenario_file.h"
#include "yaml_checked.h"

namespace proprotor::scenarios {

using multibody::kLeft;
using multibody::kRight;
using multibody::PilotInputs;

// ---------------------------------------------------------------------------------------------
// Input histories

void InputHistory::Validate(const std::string& what) const {
  if (time_s.empty() || time_s.size() != value.size())
    throw std::invalid_argument(what + ": expected as many times as values (at least one), got " +
                                std::to_string(time_s.size()) + " and " + std::to_string(value.size()));
  for (size_t i = 1; i < time_s.size(); ++i)
    if (!(time_s[i] > time_s[i - 1])) throw std::invalid_argument(what + ": times must increase strictly (s)");
  for (double v : value)
    if (!std::isfinite(v)) throw std::invalid_argument(what + ": values must be finite");
}

multibody::ControlSignal InputHistory::Evaluate(double t) const {
  multibody::ControlSignal s;
  const size_t n = time_s.size();
  if (n == 0) return s;
  if (n == 1 || t <= time_s.front()) {
    s.value = value.front();
    return s;
  }
  if (t >= time_s.back()) {
    s.value = value.back();
    return s;
  }
  const size_t i = static_cast<size_t>(std::upper_bound(time_s.begin(), time_s.end(), t) - time_s.begin()) - 1;
  const double h = time_s[i + 1] - time_s[i];
  const double a = (time_s[i + 1] - t) / h, b = (t - time_s[i]) / h;
  if (interpolation == Interpolation::kLinear || n == 2) {
    s.value = a * value[i] + b * value[i + 1];
    s.rate = (value[i + 1] - value[i]) / h;
    return s;
  }
  if (second_derivative_.size() != n) {
    // Natural cubic spline: tridiagonal system for the second derivatives M_i (M_0 = M_n-1 = 0).
    std::vector<double> M(n, 0.0), c(n, 0.0), d(n, 0.0);
    for (size_t k = 1; k + 1 < n; ++k) {
      const double h0 = time_s[k] - time_s[k - 1], h1 = time_s[k + 1] - time_s[k];
      const double rhs = 6 * ((value[k + 1] - value[k]) / h1 - (value[k] - value[k - 1]) / h0);
      const double diag = 2 * (h0 + h1) - h0 * c[k - 1];
      c[k] = h1 / diag;
      d[k] = (rhs - h0 * d[k - 1]) / diag;
    }
    for (size_t k = n - 2; k >= 1; --k) {
      M[k] = d[k] - c[k] * M[k + 1];
      if (k == 1) break;
    }
    second_derivative_ = M;
  }
  const std::vector<double>& M = second_derivative_;
  s.value = a * value[i] + b * value[i + 1] + ((a * a * a - a) * M[i] + (b * b * b - b) * M[i + 1]) * h * h / 6;
  s.rate = (value[i + 1] - value[i]) / h + ((1 - 3 * a * a) * M[i] + (3 * b * b - 1) * M[i + 1]) * h / 6;
  s.accel = a * M[i] + b * M[i + 1];
  return s;
}

PilotInputs PilotSchedule::At(const PilotInputs& trim, double t) const {
  PilotInputs p = trim;
  auto add = [&](const char* key, multibody::ControlSignal* target) {
    auto it = channels.find(key);
    if (it == channels.end()) return;
    const multibody::ControlSignal d = it->second.Evaluate(t);
    target->value += d.value;
    target->rate += d.rate;
    target->accel += d.accel;
  };
  add("collective", &p.collective);
  add("longitudinal", &p.longitudinal);
  add("lateral", &p.lateral);
  add("pedal", &p.pedal);
  add("nacelle", &p.nacelle_rad);
  // The travel stops: a saturated input holds (zero rate).
  auto clamp = [](multibody::ControlSignal* s, double lo, double hi) {
    if (s->value < lo || s->value > hi) *s = {std::clamp(s->value, lo, hi), 0.0, 0.0};
  };
  clamp(&p.collective, 0.0, 1.0);
  clamp(&p.longitudinal, -1.0, 1.0);
  clamp(&p.lateral, -1.0, 1.0);
  clamp(&p.pedal, -1.0, 1.0);
  return p;
}

std::vector<double> PilotSchedule::Breakpoints() const {
  std::vector<double> b;
  for (const auto& [name, h] : channels)
    if (h.interpolation == InputHistory::Interpolation::kLinear || h.time_s.size() == 2) b.insert(b.end(), h.time_s.begin(), h.time_s.end());
    else if (!h.time_s.empty()) {  // a spline's ends: its rate starts and stops there
      b.push_back(h.time_s.front());
      b.push_back(h.time_s.back());
    }
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

multibody::OdeOptions DefaultSimulationIntegrator(double rtol) {
  multibody::OdeOptions o;
  o.method = multibody::OdeOptions::Method::kBdf;
  o.relative_tolerance = rtol;
  o.max_num_steps = 200000;
  // Newton matrix: Eigen's blocked LU, and the Jacobian and its LU kept for longer than CVODE's
  // defaults (msbj 51, msbp 20, dgmax 0.3). The vehicle's Newton iterations converge with a stale
  // Jacobian, so most difference-quotient Jacobians (num_states RHS calls each) and LU setups were
  // wasted; the error test is unchanged (docs/performance.md, "Simulation (issue 4)").
  o.linear_solver = multibody::OdeOptions::LinearSolver::kEigenDense;
  o.jacobian_eval_frequency = 1000;  // steps between Jacobian evaluations (msbj)
  o.lsetup_frequency = 100;          // steps between LU setups (msbp)
  o.delta_gamma_max_lsetup = 0.5;    // relative change of gamma = h beta_0 forcing a new LU (dgmax)
  return o;
}

// ---------------------------------------------------------------------------------------------
// Time-history columns

const std::vector<std::string>& TimeHistoryColumns() {
  static const std::vector<std::string> columns = {
      "time_s", "H_m", "x_m", "y_m", "U_mps", "V_mps", "VZ_mps", "u_mps", "v_mps", "w_mps", "phi_deg", "theta_deg",
      "psi_deg", "p_degps", "q_degps", "r_degps", "NR_pct", "rotor_speed_right_rpm", "rotor_speed_left_rpm",
      "collective_pct", "longitudinal_pct", "lateral_pct", "pedal_pct", "nacelle_deg", "theta0_right_deg",
      "theta1c_right_deg", "theta1s_right_deg", "theta0_left_deg", "theta1c_left_deg", "theta1s_left_deg",
      "thrust_right_N", "thrust_left_N", "torque_right_Nm", "torque_left_Nm", "torque_Nm", "power_right_W",
      "power_left_W", "power_W", "engine_torque_right_Nm", "engine_torque_left_Nm", "available_torque_Nm",
      "engine_power_W", "inflow_right_mps", "inflow_left_mps", "download_right_N", "download_left_N",
      "disc_tilt_aft_right_deg", "disc_tilt_starboard_right_deg", "disc_tilt_aft_left_deg", "disc_tilt_starboard_left_deg",
      "ground_speed_mps"};
  return columns;
}

std::vector<double> TimeHistoryRow(double t, const AircraftOutputs& o, const PilotInputs& pilot) {
  const multibody::VehicleOutputs& v = o.vehicle;
  const double psi = v.euler321_rad[2];
  const Eigen::Vector3d heading(std::cos(psi), std::sin(psi), 0.0);
  const Eigen::Vector3d lateral(-std::sin(psi), std::cos(psi), 0.0);
  const double rpm = 30.0 / M_PI;
  std::vector<double> r = {t,
                           v.H_m,
                           o.position_E_m.x(),
                           o.position_E_m.y(),
                           v.v_E_mps.dot(heading),
                           v.v_E_mps.dot(lateral),
                           v.v_E_mps.z(),
                           v.v_B_mps.x(),
                           v.v_B_mps.y(),
                           v.v_B_mps.z(),
                           v.euler321_rad[0] / kDeg,
                           v.euler321_rad[1] / kDeg,
                           v.euler321_rad[2] / kDeg,
                           v.w_B_radps[0] / kDeg,
                           v.w_B_radps[1] / kDeg,
                           v.w_B_radps[2] / kDeg,
                           o.propulsion.nr_percent,
                           v.rotor_speed_radps[0] * rpm,
                           v.rotor_speed_radps[1] * rpm,
                           100 * pilot.collective.value,
                           100 * pilot.longitudinal.value,
                           100 * pilot.lateral.value,
                           100 * pilot.pedal.value,
                           v.nacelle_rad[0] / kDeg};
  for (int side : {kRight, kLeft})
    for (int k = 0; k < 3; ++k) r.push_back(o.inputs.swashplate[static_cast<size_t>(side)].angle_rad[k] / kDeg);
  r.push_back(o.rotor[0].thrust_N);
  r.push_back(o.rotor[1].thrust_N);
  r.push_back(o.rotor[0].torque_Nm);
  r.push_back(o.rotor[1].torque_Nm);
  r.push_back(o.total_rotor_torque_Nm);
  r.push_back(o.rotor[0].power_W);
  r.push_back(o.rotor[1].power_W);
  r.push_back(o.total_rotor_power_W);
  r.push_back(o.propulsion.torque_Nm[0]);
  r.push_back(o.propulsion.torque_Nm[1]);
  r.push_back(o.propulsion.total_available_torque_Nm);
  r.push_back(o.propulsion.total_engine_power_W);
  for (int side : {kRight, kLeft})
    r.push_back(o.rotor[static_cast<size_t>(side)].disc_inflow[0] * o.rotor[static_cast<size_t>(side)].reference_tip_speed_mps);
  r.push_back(o.download_N[0]);
  r.push_back(o.download_N[1]);
  for (int side : {kRight, kLeft}) {
    r.push_back(o.disc_tilt_rad[static_cast<size_t>(side)].x() / kDeg);
    r.push_back(o.disc_tilt_rad[static_cast<size_t>(side)].y() / kDeg);
  }
  r.push_back(std::hypot(v.v_E_mps.x(), v.v_E_mps.y()));  // horizontal ground speed, either direction
  return r;
}

// ---------------------------------------------------------------------------------------------
// Simulation

Eigen::VectorXd StateGroupAbsoluteTolerances(const Aircraft& aircraft, double rtol) {
  const auto& info = aircraft.model().state_info();
  const double omega = aircraft.config().rotor.nominal_speed_radps;
  Eigen::VectorXd atol(static_cast<Eigen::Index>(info.size()));
  for (size_t i = 0; i < info.size(); ++i) {
    const std::string& name = info[i].name;
    const std::string& unit = info[i].unit;
    double scale = 0.01;  // rad: blade and gimbal angles, attitude
    if (unit == "m") scale = 1.0;
    else if (unit == "m/s") scale = 1.0;
    else if (unit == "rad/s") scale = name.find(".shaft.speed") != std::string::npos ? omega
                                      : name.rfind("fuselage.", 0) == 0          ? 0.1
                                                                                 : 0.01 * omega;
    else if (unit == "N m" || unit == "N*m" || name.find(".engine.") != std::string::npos) scale = 1e4;
    else if (name.find(".inflow.") != std::string::npos) scale = 0.05;
    else if (name.find(".azimuth") != std::string::npos) scale = 1.0;
    atol[static_cast<Eigen::Index>(i)] = rtol * scale;
  }
  return atol;
}

SimulationResult Simulate(const multibody::VehicleConfig& vehicle, const SimulationScenario& sc, const TrimResult& trim) {
  const auto wall0 = std::chrono::steady_clock::now();
  SimulationResult res;
  if (!trim.converged) {
    res.status = "failed";
    res.message = "the trim did not converge: " + trim.message;
    return res;
  }
  AircraftOptions ao = sc.aircraft;
  ao.trim_pose.reset();
  if (ao.propulsion.failure.enabled && !(ao.propulsion.failure.torque_required_Nm > 0))
    ao.propulsion.failure.torque_required_Nm = trim.torque_Nm[0] + trim.torque_Nm[1];
  Aircraft aircraft(vehicle, ao);
  const multibody::VehicleModel& model = aircraft.model();
  res.state_names.clear();
  for (const auto& s : model.state_info()) res.state_names.push_back(s.name);
  Eigen::VectorXd x = FreeFlightState(aircraft, trim);

  multibody::OdeOptions oo = sc.integrator;
  if (oo.absolute_tolerance.size() == 1) oo.absolute_tolerance = StateGroupAbsoluteTolerances(aircraft, oo.relative_tolerance);
  const PilotInputs trim_pilot = trim.pilot;
  multibody::OdeIntegrator ode(
      aircraft.num_states(),
      [&](double t, const Eigen::VectorXd& xs, Eigen::VectorXd& xd) {
        aircraft.CalcStateDerivative(t, xs, sc.pilot.At(trim_pilot, t), &xd);
      },
      oo);
  // Events: touchdown, rotor speed out of its range, attitude out of range.
  const int iz = model.state_index("fuselage.z_E");
  const std::array<int, 2> ispeed = {model.state_index("right.shaft.speed"), model.state_index("left.shaft.speed")};
  const std::array<int, 3> ieul = {model.state_index("fuselage.euler_x"), model.state_index("fuselage.euler_y"),
                                   model.state_index("fuselage.euler_z")};
  const double omega_nominal = vehicle.rotor.nominal_speed_radps;
  std::vector<multibody::OdeEvent> events = {{"touchdown", multibody::OdeEvent::Direction::kFalling, sc.limits.stop_at_touchdown},
                                             {"rotor_speed_low", multibody::OdeEvent::Direction::kFalling, true},
                                             {"rotor_speed_high", multibody::OdeEvent::Direction::kRising, true},
                                             {"attitude_limit", multibody::OdeEvent::Direction::kRising, true}};
  ode.SetEvents(events, [&](double, const Eigen::VectorXd& xs, Eigen::VectorXd& g) {
    const double nr = 0.5 * (std::abs(xs[ispeed[0]]) + std::abs(xs[ispeed[1]])) / omega_nominal;
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(xs[ieul[0]], Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(xs[ieul[1]], Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(xs[ieul[2]], Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
    const double theta = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
    const double phi = std::atan2(R(2, 1), R(2, 2));
    g[0] = -xs[iz];
    g[1] = nr - sc.limits.min_rotor_speed_fraction;
    g[2] = nr - sc.limits.max_rotor_speed_fraction;
    g[3] = std::max(std::abs(theta), std::abs(phi)) - sc.limits.max_attitude_rad;
  });

  // Segments between the instants where an input's rate or the available torque jumps.
  std::vector<double> cuts = sc.pilot.Breakpoints();
  if (ao.propulsion.failure.enabled) cuts.push_back(ao.propulsion.failure.time_s);
  cuts.push_back(sc.duration_s);
  std::sort(cuts.begin(), cuts.end());
  std::vector<std::vector<double>> rows;
  auto add_row = [&](double t, const Eigen::VectorXd& xs) {
    const PilotInputs p = sc.pilot.At(trim_pilot, t);
    AircraftOutputs out = aircraft.CalcOutputs(t, xs, p);
    rows.push_back(TimeHistoryRow(t, out, p));
  };
  double t = 0.0;
  add_row(t, x);
  long k_sample = 1;
  for (double cut : cuts) {
    if (cut <= t + 1e-12) continue;
    std::vector<double> samples;
    for (; k_sample * sc.sample_interval_s < cut - 1e-9; ++k_sample) samples.push_back(k_sample * sc.sample_interval_s);
    samples.push_back(cut);
    const bool cut_on_grid = std::abs(cut / sc.sample_interval_s - std::round(cut / sc.sample_interval_s)) < 1e-6;
    const multibody::OdeResult r = ode.Integrate(t, x, samples);
    for (size_t j = 0; j < r.sample_times_s.size(); ++j) {
      const bool is_cut = j + 1 == samples.size();
      if (is_cut && !cut_on_grid && cut < sc.duration_s) continue;  // a segment end between two rows
      add_row(r.sample_times_s[j], r.samples.col(static_cast<Eigen::Index>(j)));
    }
    const multibody::OdeStatistics& st = r.statistics;
    res.statistics.num_steps += st.num_steps;
    res.statistics.num_rhs_evaluations += st.num_rhs_evaluations;
    res.statistics.num_rhs_evaluations_for_jacobian += st.num_rhs_evaluations_for_jacobian;
    res.statistics.num_jacobian_evaluations += st.num_jacobian_evaluations;
    res.statistics.num_error_test_failures += st.num_error_test_failures;
    res.statistics.num_nonlinear_convergence_failures += st.num_nonlinear_convergence_failures;
    t = r.status.t_s;
    x = r.status.last_good_state;
    if (r.status.code == multibody::OdeStatus::kEvent) {
      res.status = "event";
      res.event = events[static_cast<size_t>(r.status.event_index)].name;
      add_row(t, x);
      break;
    }
    if (!r.status.ok()) {
      res.status = "failed";
      std::ostringstream m;
      m << multibody::OdeStatus::CodeName(r.status.code) << " at t = " << t << " s: " << r.status.message;
      res.message = m.str();
      break;
    }
    if (cut_on_grid) ++k_sample;
  }
  res.t_end_s = t;
  res.final_state = x;
  res.rows.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(TimeHistoryColumns().size()));
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < rows[i].size(); ++j) res.rows(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
  res.rhs_evaluations = res.statistics.num_rhs_evaluations;
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  res.realtime_factor = res.wall_time_s > 0 ? res.t_end_s / res.wall_time_s : 0.0;
  return res;
}

// ---------------------------------------------------------------------------------------------
// Scenario files

SimulationScenario LoadSimulationScenario(const std::string& path) {
  using yaml::Bounds;
  using yaml::MapReader;
  using yaml::YamlDocument;
  const YamlDocument doc = YamlDocument::FromFile(path);
  const MapReader root = doc.Root();
  SimulationScenario sc;
  sc.source_file = path;
  sc.name = root.String("name");
  if (root.Has("description")) (void)root.String("description");
  const std::string vehicle = root.String("vehicle");
  sc.vehicle_file = ResolveRelativeTo(path, vehicle);
  ReadAtmosphere(root, &sc.aircraft);
  {
    const MapReader t = root.Map("trim");
    sc.trim.speed_mps = t.Number("speed_kt", Bounds::Closed(0, 350), "kt") * kKnot;
    sc.trim.climb_mps = t.NumberOr("climb_fpm", 0.0, Bounds::Closed(-5000, 5000), "ft/min") * kFoot / 60;
    sc.trim.height_m = t.Number("height_ft", Bounds::Positive(), "ft") * kFoot;
    sc.trim.nacelle_rad = t.NumberOr("nacelle_deg", 90.0, Bounds::Closed(0, 95), "deg") * kDeg;
    sc.trim.sideslip_rad = t.NumberOr("sideslip_deg", 0.0, Bounds::Closed(-20, 20), "deg") * kDeg;
    t.Finish();
  }
  sc.duration_s = root.Number("duration_s", Bounds::OpenClosed(0, 600), "s");
  sc.sample_interval_s = root.NumberOr("sample_interval_s", 0.01, Bounds::OpenClosed(0, 1), "s");
  if (root.Has("engine_failure")) {
    const MapReader f = root.Map("engine_failure");
    ReadEngineFailure(f, -1.0, &sc.aircraft.propulsion.failure);  // time_s required
    f.Finish();
  }
  if (root.Has("pilot")) {
    const MapReader p = root.Map("pilot");
    // Increments from trim: percent of travel (sticks, pedals: of the half travel), deg for the nacelle.
    const std::vector<std::pair<std::string, std::string>> channels = {
        {"collective", "pct"}, {"longitudinal", "pct"}, {"lateral", "pct"}, {"pedal", "pct"}, {"nacelle", "deg"}};
    for (const auto& [name, unit] : channels) {
      if (!p.Has(name)) continue;
      const MapReader c = p.Map(name);
      InputHistory h;
      h.interpolation = c.Has("interpolation") && c.Choice("interpolation", {"linear", "spline"}) == "spline"
                            ? InputHistory::Interpolation::kSpline
                            : InputHistory::Interpolation::kLinear;
      h.time_s = c.NumberList("time_s", Bounds::NonNegative(), "s");
      const std::string key = unit == "pct" ? "increment_pct" : "increment_deg";
      h.value = c.NumberList(key, unit == "pct" ? Bounds::Closed(-200, 200) : Bounds::Closed(-95, 95), unit == "pct" ? "%" : "deg");
      for (double& v : h.value) v *= unit == "pct" ? 0.01 : kDeg;
      try {
        h.Validate(c.path());
      } catch (const std::invalid_argument& e) {
        c.Fail("time_s", e.what());
      }
      c.Finish();
      sc.pilot.channels[name] = h;
    }
    p.Finish();
  }
  if (root.Has("limits")) {
    const MapReader l = root.Map("limits");
    if (l.Has("stop_at_touchdown")) sc.limits.stop_at_touchdown = l.Bool("stop_at_touchdown");
    sc.limits.min_rotor_speed_fraction = l.NumberOr("min_NR_pct", 50.0, Bounds::Closed(0, 100), "%") / 100;
    sc.limits.max_rotor_speed_fraction = l.NumberOr("max_NR_pct", 130.0, Bounds::Closed(100, 200), "%") / 100;
    sc.limits.max_attitude_rad = l.NumberOr("max_attitude_deg", 80.0, Bounds::OpenClosed(0, 90), "deg") * kDeg;
    l.Finish();
  }
  sc.integrator = DefaultSimulationIntegrator(1e-6);
  if (root.Has("integrator")) {
    const MapReader i = root.Map("integrator");
    sc.integrator = DefaultSimulationIntegrator(i.NumberOr("relative_tolerance", 1e-6, Bounds::Closed(1e-12, 1e-2), ""));
    if (i.Has("method") && i.Choice("method", {"bdf", "adams"}) == "adams")
      sc.integrator.method = multibody::OdeOptions::Method::kAdams;
    sc.integrator.max_step_s = i.NumberOr("max_step_s", 0.0, Bounds::NonNegative(), "s");
    i.Finish();
  }
  root.Finish();
  return sc;
}

// ---------------------------------------------------------------------------------------------
// Output

std::vector<std::string> WriteSimulationResult(const std::string& dir, const multibody::VehicleConfig& vehicle,
                                               const SimulationScenario& sc, const TrimResult& trim,
                                               const SimulationResult& r) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> written;
  const std::string csv_path = dir + "/simulation.csv";
  WriteTextFile(csv_path, TimeHistoryCsv(r.rows));
  written.push_back(csv_path);
  const multibody::FlightControlMixer mixer(vehicle);
  nlohmann::json trim_doc = {{"command", "simulate"}, {"vehicle", vehicle.name}, {"points", {TrimPointJson(vehicle, mixer, trim)}}};
  WriteTextFile(dir + "/trim.json", trim_doc.dump(2) + "\n");
  written.push_back(dir + "/trim.json");
  auto column = [&](const std::string& name) {
    const auto& cols = TimeHistoryColumns();
    const auto j = static_cast<Eigen::Index>(std::find(cols.begin(), cols.end(), name) - cols.begin());
    return r.rows.col(j);
  };
  nlohmann::json summary = {
      {"command", "simulate"},
      {"scenario", sc.name},
      {"scenario_file", sc.source_file},
      {"vehicle", vehicle.name},
      {"vehicle_file", sc.vehicle_file},
      {"status", r.status},
      {"event", r.event},
      {"message", r.message},
      {"t_end_s", r.t_end_s},
      {"duration_s", sc.duration_s},
      {"engine_failure",
       sc.aircraft.propulsion.failure.enabled
           ? nlohmann::json{{"engine", multibody::SideName(sc.aircraft.propulsion.failure.failed_engine)},
                            {"time_s", sc.aircraft.propulsion.failure.time_s},
                            {"law", multibody::FailureLawName(sc.aircraft.propulsion.failure.law)}}
           : nlohmann::json(nullptr)},
      {"trim", {{"converged", trim.converged}, {"residual", trim.residual}, {"power_W", trim.total_power_W}}},
      {"rows", r.rows.rows()}};
  if (r.rows.rows() > 0) {
    summary["final"] = {{"H_m", column("H_m")(r.rows.rows() - 1)},
                        {"VZ_mps", column("VZ_mps")(r.rows.rows() - 1)},
                        {"U_mps", column("U_mps")(r.rows.rows() - 1)},
                        {"theta_deg", column("theta_deg")(r.rows.rows() - 1)},
                        {"phi_deg", column("phi_deg")(r.rows.rows() - 1)},
                        {"NR_pct", column("NR_pct")(r.rows.rows() - 1)}};
    summary["extremes"] = {{"H_min_m", column("H_m").minCoeff()},
                           {"VZ_max_mps", column("VZ_mps").maxCoeff()},
                           {"NR_min_pct", column("NR_pct").minCoeff()},
                           {"NR_max_pct", column("NR_pct").maxCoeff()}};
  }
  summary["solver"] = {{"method", sc.integrator.method == multibody::OdeOptions::Method::kBdf ? "CVODE BDF" : "CVODE Adams"},
                       {"relative_tolerance", sc.integrator.relative_tolerance},
                       {"steps", r.statistics.num_steps},
                       {"rhs_evaluations", r.statistics.num_rhs_evaluations},
                       {"jacobian_evaluations", r.statistics.num_jacobian_evaluations},
                       {"wall_time_s", r.wall_time_s},
                       {"realtime_factor", r.realtime_factor}};
  summary["versions"] = {{"proprotor_scenarios", version()}};
  WriteTextFile(dir + "/summary.json", summary.dump(2) + "\n");
  written.push_back(dir + "/summary.json");
  return written;
}

int RunSimulateCommand(const std::vector<std::string>& args, std::ostream& out) {
  const CliArguments a = ParseCliArguments(args, {"out", "plots"}, "simulate");
  const bool plots = FlagOption(a, "plots", true);  // checked before the run, not after it
  if (a.positional.size() != 1)
    throw std::invalid_argument("simulate: expected one scenario file, got " + std::to_string(a.positional.size()) +
                                " positional arguments");
  const SimulationScenario sc = LoadSimulationScenario(a.positional[0]);
  const multibody::VehicleConfig vehicle = LoadVehicle(sc.vehicle_file);
  const std::string dir = a.options.count("out") ? a.options.at("out") : "results/" + sc.name;
  out << "simulate " << sc.name << ": trimming " << sc.trim.speed_mps / kKnot << " kt at " << sc.trim.height_m / kFoot
      << " ft\n"
      << std::flush;
  const TrimResult trim = TrimByContinuation(vehicle, sc.aircraft, sc.trim);
  out << "trim: " << (trim.converged ? "converged" : "FAILED (" + trim.message + ")") << ", residual " << trim.residual
      << ", power " << trim.total_power_W / kHorsepower << " hp\n"
      << std::flush;
  const SimulationResult r = Simulate(vehicle, sc, trim);
  out << "simulation: " << r.status << (r.event.empty() ? "" : " (" + r.event + ")") << " at t = " << r.t_end_s << " s"
      << (r.message.empty() ? "" : ": " + r.message) << "; " << r.statistics.num_steps << " steps, " << r.rhs_evaluations
      << " RHS evaluations, " << r.wall_time_s << " s wall (" << r.realtime_factor << "x real time)\n";
  for (const auto& p : WriteSimulationResult(dir, vehicle, sc, trim, r)) out << "wrote " << p << '\n';
  if (plots && r.rows.rows() > 1) {
    nlohmann::json bounds = {{"events", nlohmann::json::array()}};
    if (sc.aircraft.propulsion.failure.enabled)
      bounds["events"].push_back({{"time_s", sc.aircraft.propulsion.failure.time_s}, {"label", "engine failure"}});
    WriteTextFile(dir + "/plot_bounds.json", bounds.dump(2) + "\n");
    if (RunPlotScript("plot_simulation.py", {dir + "/simulation.csv", dir, "--title", sc.name, "--bounds",
                                             dir + "/plot_bounds.json"}) != 0)
      out << "warning: plotting failed (scripts/plot_simulation.py needs python3-matplotlib); the CSV is complete\n";
  }
  return r.status == "failed" || !trim.converged ? 1 : 0;
}

}  // namespace proprotor::scenarios
