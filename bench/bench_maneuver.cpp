// Benchmark of the maneuver optimization (issue 6): one maneuver (default the hover RTO lower
// branch, scenarios/maneuvers/rto_lower.yaml) solved by DSS, DMS and DSMS with the same arcs,
// knots, tolerances and starting guess; prints, per method, the status, H(0), T_f, Ipopt
// iterations, flow-map (arc) integrations, wall time and the worst bound violation in the
// written time history, and the machine's load. Results go to docs/performance.md.
// `dsms-neglect` is DSMS with the carried rotor states' sensitivities dropped from the chain rule
// (solver.neglect_carried_sensitivities, the paper's cheaper, inexact Jacobian).
//
//   bench_maneuver [--maneuver FILE] [--methods dss,dms,dsms,dsms-neglect] [--segments M]
//                  [--threads N] [--max-iterations K] [--max-wall-s S] [--verbose 1]
//                  [--out results/bench_maneuver.json]
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "proprotor/scenarios/maneuver.h"
#include "proprotor/scenarios/units.h"
#include "proprotor/scenarios/vehicle_loader.h"

namespace {
std::string Load() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " / " + b + " / " + c;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace proprotor::scenarios;
  std::string file = std::string(PROPROTOR_SOURCE_DIR) + "/scenarios/maneuvers/rto_lower.yaml";
  std::string methods = "dss,dms,dsms", out = "results/bench_maneuver.json";
  int segments = 0, threads = 0, max_iterations = -1;
  double max_wall_s = -1.0;
  bool verbose = false;  // Ipopt's iteration log on stderr
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--maneuver") file = v;
    else if (k == "--methods") methods = v;
    else if (k == "--segments") segments = std::atoi(v.c_str());
    else if (k == "--threads") threads = std::atoi(v.c_str());
    else if (k == "--max-iterations") max_iterations = std::atoi(v.c_str());
    else if (k == "--max-wall-s") max_wall_s = std::atof(v.c_str());
    else if (k == "--verbose") verbose = v != "0";
    else if (k == "--out") out = v;
    else {
      std::cerr << "bench_maneuver: unknown option " << k << '\n';
      return 2;
    }
  }
  Maneuver m = LoadManeuver(file);
  proprotor::multibody::VehicleConfig vehicle = LoadVehicle(m.vehicle_file);
  if (segments > 0) vehicle.rotor.blade.segments = segments;
  if (threads > 0) m.threads = threads;
  if (max_iterations >= 0) m.max_iterations = max_iterations;
  if (max_wall_s >= 0.0) m.max_wall_time_s = max_wall_s;
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  std::printf("bench_maneuver: %s, %s, M = %d, %d arcs x %d knots, nproc %ld, host %s, load %s\n", m.name.c_str(),
              m.vehicle_file.c_str(), vehicle.rotor.blade.segments, m.arcs, m.knots_per_arc, sysconf(_SC_NPROCESSORS_ONLN),
              host, Load().c_str());
  std::printf("| method | status | H0, m | Tf, s | iterations | flow-map evals | wall, s | history violation | load after |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  std::ostringstream json;
  json << "{\"maneuver\": \"" << m.name << "\", \"segments\": " << vehicle.rotor.blade.segments << ", \"runs\": [";
  std::stringstream ss(methods);
  std::string name;
  bool first = true;
  while (std::getline(ss, name, ',')) {
    if (name != "dss" && name != "dms" && name != "dsms" && name != "dsms-neglect") {
      std::cerr << "bench_maneuver: unknown method " << name << " (expected dss, dms, dsms or dsms-neglect)\n";
      return 2;
    }
    m.method = name == "dss" ? proprotor::optim::ShootingMethod::kSingle
               : name == "dms" ? proprotor::optim::ShootingMethod::kMultiple
                               : proprotor::optim::ShootingMethod::kSingleMultiple;
    m.neglect_carried_sensitivities = name == "dsms-neglect";
    const ManeuverResult r = SolveManeuver(vehicle, m, nullptr, verbose ? &std::cerr : nullptr);
    std::printf("| %s | %s | %.3f | %.3f | %d | %ld | %.1f | %.2g %s | %s |\n", name.c_str(),
                proprotor::optim::to_string(r.solve.status), r.initial_height_m, r.solve.final_time, r.solve.iterations,
                r.solve.flowmap_evaluations, r.wall_time_s, r.history_violation, r.worst_constraint.c_str(), Load().c_str());
    std::fflush(stdout);
    json << (first ? "" : ", ") << "{\"method\": \"" << name << "\", \"status\": \""
         << proprotor::optim::to_string(r.solve.status) << "\", \"H0_m\": " << r.initial_height_m
         << ", \"Tf_s\": " << r.solve.final_time << ", \"iterations\": " << r.solve.iterations
         << ", \"flowmap_evals\": " << r.solve.flowmap_evaluations << ", \"wall_s\": " << r.wall_time_s << "}";
    first = false;
  }
  json << "]}\n";
  std::ofstream(out) << json.str();
  return 0;
}
