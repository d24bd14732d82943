// The `proprotor trim` command: trim.json (output contract in trim_command.h).
#include "proprotor/scenarios/trim_command.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "proprotor/scenarios/cli.h"
#include "proprotor/scenarios/units.h"
#include "proprotor/scenarios/vehicle_loader.h"
#include "proprotor/scenarios/version.h"
#include "output_file.h"

namespace proprotor::scenarios {

nlohmann::json TrimPointJson(const multibody::VehicleConfig& vehicle, const multibody::FlightControlMixer& mixer,
                             const TrimResult& r) {
  const double nu = r.condition.nacelle_rad;
  const double theta0_deg = mixer.CollectiveAngle(r.pilot.collective.value, nu) / kDeg;
  auto side_array = [](const std::array<double, 2>& v, double scale = 1.0) {
    return nlohmann::json::array({v[0] * scale, v[1] * scale});
  };
  nlohmann::json blades = nlohmann::json::object();
  for (int side : {0, 1}) {
    const Eigen::Vector3d& b = r.blade_pitch_rad[static_cast<size_t>(side)];
    blades[multibody::SideName(side)] = {{"theta0_deg", b[0] / kDeg},
                                         {"theta75_deg", (b[0] + vehicle.rotor.blade.twist_rad(0.75)) / kDeg},
                                         {"theta1c_deg", b[1] / kDeg},
                                         {"theta1s_deg", b[2] / kDeg}};
  }
  return {{"speed_kt", r.condition.speed_mps / kKnot},
          {"speed_mps", r.condition.speed_mps},
          {"climb_mps", r.condition.climb_mps},
          {"sideslip_deg", r.condition.sideslip_rad / kDeg},
          {"height_m", r.condition.height_m},
          {"nacelle_deg", nu / kDeg},
          {"converged", r.converged},
          {"message", r.message},
          {"residual", r.residual},
          {"residual_components", {r.residual_vector[0], r.residual_vector[1], r.residual_vector[2], r.residual_vector[3],
                                   r.residual_vector[4], r.residual_vector[5]}},
          {"residual_normalization", "force_E / weight (3), moment about the reference point, E / (weight * rotor radius) (3)"},
          {"periodicity", r.periodicity},
          {"iterations", r.iterations},
          {"revolutions", r.revolutions},
          {"power_W", r.total_power_W},
          {"power_shp", r.total_power_W / kHorsepower},
          {"engine_power_W", r.engine_power_W},
          {"engine_power_shp", r.engine_power_W / kHorsepower},
          {"collective_deg", theta0_deg},
          {"collective_75_deg", theta0_deg + vehicle.rotor.blade.twist_rad(0.75) / kDeg},
          {"pitch_deg", r.pitch_rad / kDeg},
          {"roll_deg", r.roll_rad / kDeg},
          {"yaw_deg", r.yaw_rad / kDeg},
          {"pilot",
           {{"collective_pct", 100 * r.pilot.collective.value},
            {"longitudinal_pct", 100 * r.pilot.longitudinal.value},
            {"lateral_pct", 100 * r.pilot.lateral.value},
            {"pedal_pct", 100 * r.pilot.pedal.value}}},
          {"blade_pitch", blades},
          {"rotor_speed_rpm", r.rotor_speed_radps * 30 / M_PI},
          {"thrust_N", side_array(r.thrust_N)},
          {"torque_Nm", side_array(r.torque_Nm)},
          {"rotor_power_W", side_array(r.power_W)},
          {"lambda0", side_array(r.lambda0)},
          {"download_N", side_array(r.download_N)},
          {"disc_tilt_aft_deg", side_array(r.disc_tilt_aft_deg)},
          {"disc_tilt_starboard_deg", side_array(r.disc_tilt_starboard_deg)},
          {"rotor_order", {"right", "left"}},
          {"wall_time_s", r.wall_time_s},
          {"rhs_evaluations", r.rhs_evaluations}};
}

int RunTrimCommand(const std::vector<std::string>& args, std::ostream& out) {
  const CliArguments a = ParseCliArguments(
      args, {"speed-kt", "nacelle-deg", "climb-fpm", "sideslip-deg", "height-ft", "altitude-ft", "induced-power-factor", "verbose", "out"},
      "trim");
  const bool verbose = FlagOption(a, "verbose", false);
  if (a.positional.size() != 1)
    throw std::invalid_argument("trim: expected one vehicle file, got " + std::to_string(a.positional.size()) +
                                " positional arguments");
  if (!a.options.count("speed-kt")) throw std::invalid_argument("trim: --speed-kt LIST is required (knots, e.g. 0,40,80)");
  const std::vector<double> speeds_kt = ParseNumberList(a.options.at("speed-kt"), "--speed-kt (kt)");
  auto number = [&](const char* key, double fallback, const char* what) {
    return a.options.count(key) ? ParseNumber(a.options.at(key), what) : fallback;
  };
  TrimCondition c;
  c.nacelle_rad = number("nacelle-deg", 90.0, "--nacelle-deg (deg)") * kDeg;
  c.climb_mps = number("climb-fpm", 0.0, "--climb-fpm (ft/min)") * kFoot / 60.0;
  c.sideslip_rad = number("sideslip-deg", 0.0, "--sideslip-deg (deg)") * kDeg;
  c.height_m = number("height-ft", 3000.0, "--height-ft (ft above ground)") * kFoot;
  AircraftOptions ao;
  ao.ground_altitude_m = number("altitude-ft", 0.0, "--altitude-ft (ft, ISA pressure altitude of the ground)") * kFoot;
  ao.induced_power_factor = number("induced-power-factor", 1.0, "--induced-power-factor (dimensionless)");
  const multibody::VehicleConfig vehicle = LoadVehicle(a.positional[0]);
  const multibody::FlightControlMixer mixer(vehicle);
  const std::string dir = a.options.count("out") ? a.options.at("out") : std::string("results/trim");
  std::filesystem::create_directories(dir);
  nlohmann::json doc = {{"command", "trim"},
                        {"vehicle", vehicle.name},
                        {"source_file", vehicle.source_file},
                        {"blade_segments", vehicle.rotor.blade.segments},
                        {"ground_altitude_m", ao.ground_altitude_m},
                        {"induced_power_factor", ao.induced_power_factor},
                        {"points", nlohmann::json::array()},
                        {"versions", {{"proprotor_scenarios", version()}}}};
  const std::string path = dir + "/trim.json";
  TrimResult previous;
  bool have_previous = false;
  int failures = 0;
  for (double v_kt : speeds_kt) {
    c.speed_mps = v_kt * kKnot;
    TrimOptions to;
    to.verbose = verbose;
    const TrimResult r = TrimByContinuation(vehicle, ao, c, to, have_previous ? &previous : nullptr);
    if (r.converged) {
      previous = r;
      have_previous = true;
    } else {
      ++failures;
    }
    std::ostringstream line;
    line << std::fixed << std::setprecision(1) << "trim " << v_kt << " kt: " << (r.converged ? "converged" : "FAILED")
         << std::setprecision(2) << ", collective " << TrimPointJson(vehicle, mixer, r)["collective_75_deg"].get<double>()
         << " deg (theta75), pitch " << r.pitch_rad / kDeg << " deg, roll " << r.roll_rad / kDeg << " deg, power "
         << std::setprecision(0) << r.total_power_W / kHorsepower << " hp (rotor shaft), thrust " << r.thrust_N[0] << " / "
         << r.thrust_N[1] << " N" << std::scientific << std::setprecision(1) << ", residual " << r.residual << ", "
         << r.iterations << " iterations" << (r.converged ? "" : " (" + r.message + ")") << '\n';
    out << line.str() << std::flush;
    doc["points"].push_back(TrimPointJson(vehicle, mixer, r));
    WriteTextFile(path, doc.dump(2) + "\n");  // rewritten after each point: a long list loses nothing on failure
  }
  out << "wrote " << path << '\n';
  return failures == 0 ? 0 : 1;
}

}  // namespace proprotor::scenarios
