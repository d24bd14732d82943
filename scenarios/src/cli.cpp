#include "proprotor/scenarios/cli.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "proprotor/multibody/vehicle_model.h"
#include "proprotor/scenarios/bench_shooting.h"
#include "proprotor/scenarios/fan_plot.h"
#include "proprotor/scenarios/input_error.h"
#include "proprotor/scenarios/rotor_driver.h"
#include "proprotor/scenarios/hv.h"
#include "proprotor/scenarios/maneuver.h"
#include "proprotor/scenarios/simulation.h"
#include "proprotor/scenarios/trim_command.h"
#include "proprotor/scenarios/vehicle_loader.h"
#include "proprotor/scenarios/version.h"

namespace proprotor::scenarios {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

const char* kUsage =
    "usage: proprotor <command> [arguments]\n"
    "commands:\n"
    "  bench shooting [--starts N] [--threads T] [--out DIR]\n"
    "        DSS / DMS / DSMS from N perturbed starts on the two-time-scale problem: bench_shooting.json\n"
    "  info  <vehicle.yaml> [--nacelle-deg A] [--out DIR]\n"
    "        mass, CG, inertias, bodies, degrees of freedom and the slow/fast state partition\n"
    "  modes <vehicle.yaml> --rpm LIST [--out DIR]\n"
    "        blade natural frequencies (fan plot) at each rotor speed of LIST (rpm, comma-separated)\n"
    "  rotor <vehicle.yaml> --rotor right|left --rpm R --collective-deg C [--cyclic-deg C1C,C1S]\n"
    "        [--climb-mps Vc] [--edgewise-mps Vx] [--height-m H] [--altitude-m A]\n"
    "        [--induced-power-factor K] [--airfoils DIR] [--out DIR]\n"
    "        one rotor on a fixed hub (theta75 collective, deg) run to periodic steady state: rotor.json\n"
    "  trim  <vehicle.yaml> --speed-kt LIST [--nacelle-deg A] [--climb-fpm C] [--sideslip-deg B]\n"
    "        [--height-ft H] [--altitude-ft A] [--induced-power-factor K] [--out DIR] [--verbose 0|1]\n"
    "        periodic free-flight trim at each airspeed of LIST (kt), by continuation: trim.json\n"
    "  simulate <scenario.yaml> [--out DIR] [--plots 0|1]\n"
    "        trim, then fly the scenario (pilot inputs, engine failure): simulation.csv, summary.json, PNGs\n"
    "  optimize <maneuver.yaml> [--method dsms|dms|dss] [--speed-kt V] [--out DIR] [--guess solution.json]\n"
    "           [--plots 0|1] [--verbose 0|1]\n"
    "        one-engine-inoperative maneuver as an optimal control problem (max/min H(0)): summary.json,\n"
    "        maneuver.csv, solution.json (for --guess), PNGs; Ctrl-C stops after the iteration, keeping it\n"
    "  hv <hv.yaml> [--out DIR] [--plots 0|1]\n"
    "        Height-Velocity sweep over the file's speeds, resumable (a rerun skips finished points): hv.csv, hv.png\n";


std::string Fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

int RunInfo(const std::vector<std::string>& args, std::ostream& out) {
  const CliArguments a = ParseCliArguments(args, {"nacelle-deg", "out"}, "info");
  if (a.positional.size() != 1) throw std::invalid_argument("info: expected one vehicle file, got " + std::to_string(a.positional.size()) + " positional arguments");
  const multibody::VehicleConfig cfg = LoadVehicle(a.positional[0]);
  const double nacelle_deg = a.options.count("nacelle-deg") ? ParseNumber(a.options.at("nacelle-deg"), "--nacelle-deg (deg)") : 90.0;
  multibody::VehicleModel model(cfg);
  const multibody::VehicleSummary s = model.Summarize(nacelle_deg * kDegToRad);
  out << "vehicle: " << cfg.name << " (" << cfg.source_file << ")\n"
      << "mass: " << Fixed(s.total_mass_kg, 1) << " kg (fuselage body " << Fixed(s.fuselage_mass_kg, 1)
      << " kg after subtracting the modelled nacelles, rotors and drive train)\n"
      << "nacelle angle: " << Fixed(nacelle_deg, 1) << " deg\n"
      << "CG in body axes B (x fwd, y right, z down) from the reference point: [" << Fixed(s.cg_B_m.x(), 3) << ", "
      << Fixed(s.cg_B_m.y(), 3) << ", " << Fixed(s.cg_B_m.z(), 3) << "] m\n"
      << "inertia about the CG, body axes: Ixx " << Fixed(s.inertia_cg_B_kgm2(0, 0), 0) << ", Iyy "
      << Fixed(s.inertia_cg_B_kgm2(1, 1), 0) << ", Izz " << Fixed(s.inertia_cg_B_kgm2(2, 2), 0) << ", Ixz "
      << Fixed(-s.inertia_cg_B_kgm2(0, 2), 0) << " kg m^2 (Ixz as the product of inertia, sum m x z)\n"
      << "bodies: " << s.num_bodies << "; mobilities: " << s.num_mobilities << " (" << s.num_degrees_of_freedom
      << " independent degrees of freedom; nacelle tilts prescribed, blade pitch kinematically coupled)\n"
      << "blade segments: " << cfg.rotor.blade.segments << " per blade, " << cfg.rotor.num_blades << " blades per rotor\n"
      << "states: " << s.num_states << " (" << s.num_slow_states << " slow, " << s.num_fast_states << " fast)\n";
  nlohmann::json states = nlohmann::json::array();
  for (const char* label : {"slow", "fast"}) {
    const auto scale = std::string(label) == "slow" ? multibody::TimeScale::kSlow : multibody::TimeScale::kFast;
    out << label << " states:";
    for (int i : model.StateIndices(scale)) {
      const auto& st = model.state_info()[static_cast<size_t>(i)];
      out << "\n  [" << i << "] " << st.name << " (" << st.unit << ")";
      states.push_back({{"index", i}, {"name", st.name}, {"unit", st.unit}, {"time_scale", label}});
    }
    out << '\n';
  }
  if (a.options.count("out")) {
    const std::string dir = a.options.at("out");
    std::filesystem::create_directories(dir);
    nlohmann::json doc = {{"vehicle", cfg.name},
                          {"source_file", cfg.source_file},
                          {"nacelle_deg", nacelle_deg},
                          {"mass_kg", s.total_mass_kg},
                          {"cg_B_m", {s.cg_B_m.x(), s.cg_B_m.y(), s.cg_B_m.z()}},
                          {"inertia_cg_B_kgm2", {{s.inertia_cg_B_kgm2(0, 0), s.inertia_cg_B_kgm2(0, 1), s.inertia_cg_B_kgm2(0, 2)},
                                                 {s.inertia_cg_B_kgm2(1, 0), s.inertia_cg_B_kgm2(1, 1), s.inertia_cg_B_kgm2(1, 2)},
                                                 {s.inertia_cg_B_kgm2(2, 0), s.inertia_cg_B_kgm2(2, 1), s.inertia_cg_B_kgm2(2, 2)}}},
                          {"num_bodies", s.num_bodies},
                          {"num_mobilities", s.num_mobilities},
                          {"num_degrees_of_freedom", s.num_degrees_of_freedom},
                          {"num_states", s.num_states},
                          {"states", states},
                          {"versions", {{"proprotor_scenarios", version()}}}};
    std::ofstream f(dir + "/vehicle_summary.json");
    if (!f) throw std::runtime_error("info: cannot write " + dir + "/vehicle_summary.json");
    f << doc.dump(2) << '\n';
    out << "wrote " << dir << "/vehicle_summary.json\n";
  }
  return 0;
}

int RunModes(const std::vector<std::string>& args, std::ostream& out) {
  const CliArguments a = ParseCliArguments(args, {"rpm", "out"}, "modes");
  if (a.positional.size() != 1) throw std::invalid_argument("modes: expected one vehicle file, got " + std::to_string(a.positional.size()) + " positional arguments");
  if (!a.options.count("rpm")) throw std::invalid_argument("modes: --rpm LIST is required (rotor speeds in rpm, e.g. --rpm 0,300,589)");
  const std::vector<double> rpm = ParseNumberList(a.options.at("rpm"), "--rpm (rpm)");
  const multibody::VehicleConfig cfg = LoadVehicle(a.positional[0]);
  const std::vector<multibody::BladeModes> results = ComputeFanPlot(cfg, rpm);
  out << "blade natural frequencies (rotating frame, in vacuum), " << cfg.rotor.blade.segments << " segment(s) per blade\n";
  for (size_t i = 0; i < results.size(); ++i) {
    out << Fixed(rpm[i], 1) << " rpm:";
    for (const auto& m : results[i].modes) {
      if (m.frequency_hz > 10.0 * std::max(rpm[i] / 60.0, 1.0) && m.label != "flap1" && m.label != "lag1") continue;
      out << "  " << m.label << " " << Fixed(m.frequency_hz, 2) << " Hz";
      if (std::isfinite(m.per_rev)) out << " (" << Fixed(m.per_rev, 3) << "/rev)";
    }
    out << '\n';
  }
  const std::string dir = a.options.count("out") ? a.options.at("out") : std::string("results/modes");
  for (const auto& path : WriteFanPlot(dir, cfg, rpm, results)) out << "wrote " << path << '\n';
  return 0;
}

}  // namespace

bool FlagOption(const CliArguments& a, const std::string& name, bool fallback) {
  const auto it = a.options.find(name);
  if (it == a.options.end()) return fallback;
  if (it->second != "0" && it->second != "1")
    throw std::invalid_argument("--" + name + ": expected 0 or 1, got '" + it->second + "'");
  return it->second == "1";
}

double ParseNumber(const std::string& text, const std::string& what) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(v))
    throw std::invalid_argument(what + ": expected a number, got '" + text + "'");
  return v;
}

CliArguments ParseCliArguments(const std::vector<std::string>& args, const std::vector<std::string>& allowed,
                               const std::string& command) {
  CliArguments out;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) {
      out.positional.push_back(a);
      continue;
    }
    std::string key = a.substr(2), value;
    const size_t eq = key.find('=');
    if (eq != std::string::npos) {
      value = key.substr(eq + 1);
      key = key.substr(0, eq);
    } else {
      if (i + 1 >= args.size()) throw std::invalid_argument(command + ": option --" + key + " needs a value");
      value = args[++i];
    }
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& k : allowed) list += (list.empty() ? "--" : ", --") + k;
      throw std::invalid_argument(command + ": unknown option --" + key + " (accepted: " + list + ")");
    }
    if (out.options.count(key)) throw std::invalid_argument(command + ": option --" + key + " given twice");
    out.options[key] = value;
  }
  return out;
}

std::vector<double> ParseNumberList(const std::string& text, const std::string& what) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(ParseNumber(item, what));
  if (out.empty()) throw std::invalid_argument(what + ": expected a comma-separated list of numbers, got '" + text + "'");
  return out;
}

int RunCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    (args.empty() ? err : out) << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  try {
    if (command == "bench") return RunBenchCommand(rest, out);
    if (command == "info") return RunInfo(rest, out);
    if (command == "modes") return RunModes(rest, out);
    if (command == "rotor") return RunRotorCommand(rest, out);
    if (command == "trim") return RunTrimCommand(rest, out);
    if (command == "simulate") return RunSimulateCommand(rest, out);
    if (command == "optimize") return RunOptimizeCommand(rest, out);
    if (command == "hv") return RunHvCommand(rest, out);
    err << "proprotor: unknown command '" << command << "'\n" << kUsage;
    return 2;
  } catch (const InputError& e) {
    err << "proprotor " << command << ": " << e.what() << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "proprotor " << command << ": " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    err << "proprotor " << command << ": failed: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace proprotor::scenarios
