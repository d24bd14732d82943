// Maneuver files (issue 6): the shipped RTO/CTO problems load with the paper's constraints, and
// bad input names the file, the key and what was expected. The optimizations themselves are in
// bench/ (minutes each), not in the test suite.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <regex>
#include <sstream>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "proprotor/multibody/propulsion.h"
#include "proprotor/scenarios/hv.h"
#include "proprotor/scenarios/interrupt.h"
#include "proprotor/scenarios/maneuver.h"
#include "proprotor/scenarios/units.h"
#include "proprotor/scenarios/vehicle_loader.h"
#include "validation_report.h"

namespace proprotor::scenarios {
namespace {

std::string ManeuverPath(const std::string& name) {
  return std::string(PROPROTOR_SOURCE_DIR) + "/scenarios/maneuvers/" + name + ".yaml";
}

const ManeuverBound* Find(const std::vector<ManeuverBound>& bounds, const std::string& q) {
  for (const ManeuverBound& b : bounds)
    if (b.quantity == q) return &b;
  return nullptr;
}

// Paper section 5 (Bottasso, Maisano, Luraghi): RTO terminal conditions H = 3.5 m,
// p = q = r = 0, 0 <= VZ <= 2.5 m/s, -1 <= theta <= 10 deg; CTO p = q = r = 0,
// -10 <= VZ <= -0.5 m/s, -10 <= theta <= 10 deg, NR = nominal, H >= 35 ft along the maneuver.
TEST(ManeuverFile, ShippedManeuversCarryThePapersConstraints) {
  for (const std::string base : {"rto_lower", "rto_upper", "cto"}) {
    for (const std::string suffix : {"", "_dnac"}) {
      const std::string name = base + suffix;
      SCOPED_TRACE(name);
      const Maneuver m = LoadManeuver(ManeuverPath(name));
      EXPECT_EQ(m.name, name);
      EXPECT_TRUE(std::filesystem::exists(m.vehicle_file)) << m.vehicle_file;
      EXPECT_TRUE(m.aircraft.propulsion.failure.enabled);
      EXPECT_EQ(m.aircraft.propulsion.failure.time_s, 0.0);
      EXPECT_EQ(m.initial_height_sign, base == "rto_lower" ? -1.0 : 1.0);
      EXPECT_EQ(m.controls.size(), suffix.empty() ? 4u : 5u);
      EXPECT_EQ(m.controls.back().name, suffix.empty() ? "pedal" : "nacelle");
      for (const char* q : {"p_degps", "q_degps", "r_degps"}) {
        const ManeuverBound* b = Find(m.terminal, q);
        ASSERT_NE(b, nullptr) << q;
        EXPECT_EQ(b->lower, 0.0);
        EXPECT_EQ(b->upper, 0.0);
      }
      // The nose rides the path attitude bound for seconds: 16 samples per arc on the RTO upper's
      // 1-s arcs and the CTO's 1.5-s arcs, and so on every file (file comments).
      if (const ManeuverBound* pt = Find(m.path, "theta_deg")) {
        EXPECT_EQ(pt->samples_per_arc, 16);
      }
      const ManeuverBound* vz = Find(m.terminal, "VZ_mps");
      const ManeuverBound* theta = Find(m.terminal, "theta_deg");
      ASSERT_TRUE(vz && theta);
      if (base == "cto") {
        EXPECT_EQ(vz->lower, -10.0);
        EXPECT_EQ(vz->upper, -0.5);
        EXPECT_EQ(theta->lower, -10.0);
        const ManeuverBound* h = Find(m.path, "H_m");
        ASSERT_NE(h, nullptr);
        EXPECT_NEAR(h->lower, 35 * kFoot, 1e-3);
        EXPECT_EQ(h->samples_per_arc, 8);  // the lowest point fell between 4 samples (file comment)
        EXPECT_NE(Find(m.terminal, "NR_pct"), nullptr);
      } else {
        const ManeuverBound* h = Find(m.terminal, "H_m");
        ASSERT_NE(h, nullptr);
        EXPECT_EQ(h->lower, 3.5);
        EXPECT_EQ(h->upper, 3.5);
        // Never below the touchdown height before T_f (with H >= 0 an optimum flew through it).
        const ManeuverBound* hp = Find(m.path, "H_m");
        ASSERT_NE(hp, nullptr);
        EXPECT_EQ(hp->lower, h->lower);
        EXPECT_EQ(vz->lower, 0.0);
        EXPECT_EQ(vz->upper, 2.5);
        EXPECT_EQ(theta->lower, -1.0);
        EXPECT_EQ(theta->upper, 10.0);
      }
      // The lower branch lands without gaining ground speed in any direction (1 kt above the trim's
      // at most): without it the 10-kt maximization crossed the avoid region to the upper branch's
      // dive, and with U alone bounded the ERICA-like hover point escaped backwards (file comment).
      EXPECT_EQ(Find(m.path, "U_mps"), nullptr);
      const ManeuverBound* u = Find(m.path, "ground_speed_mps");
      if (base == "rto_lower") {
        ASSERT_NE(u, nullptr);
        EXPECT_TRUE(u->from_initial);
        EXPECT_EQ(u->upper, 0.5);
        EXPECT_FALSE(std::isfinite(u->lower));
      } else {
        EXPECT_EQ(u, nullptr);
      }
      EXPECT_NE(Find(m.path, "NR_pct"), nullptr);
      // Every maneuver keeps the attitude within +-10 deg (file comments: the paper's RTO upper
      // "reaches its lower bound" mid-maneuver, its figure 5 draws bounds for the lower branch;
      // +-10 deg is its CTO window; without it the 10-kt RTO lower dived to -30 deg).
      const ManeuverBound* theta_path = Find(m.path, "theta_deg");
      ASSERT_NE(theta_path, nullptr);
      EXPECT_EQ(theta_path->lower, -10.0);
      EXPECT_EQ(theta_path->upper, 10.0);
      // The terminal rates (and the CTO's rotor speed) are means over the last revolution.
      for (const ManeuverBound& b : m.terminal) {
        const bool mean = b.quantity == "p_degps" || b.quantity == "q_degps" || b.quantity == "r_degps" ||
                          b.quantity == "NR_pct";
        EXPECT_EQ(b.mean_revolutions, mean ? 1.0 : 0.0) << b.quantity;
      }
      // Cold guesses: the upper branch and the fly-away from the stabilized pilot law.
      EXPECT_EQ(m.guess_pilot, base == "rto_lower" ? Maneuver::GuessPilot::kHold : Maneuver::GuessPilot::kStabilized);
      EXPECT_EQ(m.method, optim::ShootingMethod::kSingleMultiple);
      EXPECT_EQ(m.aircraft.induced_power_factor, 1.09);  // fitted to the measured hover FM (file comment)
      // The live engine at its takeoff rating: the 825-shp interconnect limit (file comment).
      EXPECT_EQ(m.aircraft.propulsion.one_engine_inoperative_rating, multibody::EngineRating::kTakeoff);
    }
  }
  // The ERICA-like comparison cases: the XV-15 problems on the approximate vehicle, its live
  // engine at the 30-s OEI (contingency) rating (file comment), with DNAC as the XV-15's.
  for (const std::string base : {"rto_lower", "rto_upper", "cto", "rto_lower_dnac", "rto_upper_dnac", "cto_dnac"}) {
    SCOPED_TRACE(base);
    const Maneuver e = LoadManeuver(ManeuverPath("erica_" + base));
    const Maneuver x = LoadManeuver(ManeuverPath(base));
    EXPECT_EQ(e.name, "erica_" + base);
    EXPECT_NE(e.vehicle_file.find("erica.yaml"), std::string::npos);
    ASSERT_EQ(e.controls.size(), x.controls.size());
    for (size_t i = 0; i < e.controls.size(); ++i) {
      EXPECT_EQ(e.controls[i].name, x.controls[i].name);
      EXPECT_EQ(e.controls[i].lower, x.controls[i].lower);
      EXPECT_EQ(e.controls[i].upper, x.controls[i].upper);
      EXPECT_EQ(e.controls[i].rate_weight, x.controls[i].rate_weight);
    }
    EXPECT_EQ(e.aircraft.propulsion.one_engine_inoperative_rating, multibody::EngineRating::kContingency);
    EXPECT_EQ(e.initial_height_sign, x.initial_height_sign);
    EXPECT_EQ(e.fixed_step_s, x.fixed_step_s);  // 4 ms: 2 ms differs by < 1e-3 of each bound's unit (file comment)
    for (const auto& [eb, xb] : {std::pair(&e.terminal, &x.terminal), std::pair(&e.path, &x.path)}) {
      ASSERT_EQ(eb->size(), xb->size());
      for (size_t i = 0; i < eb->size(); ++i) {
        EXPECT_EQ((*eb)[i].quantity, (*xb)[i].quantity);
        EXPECT_EQ((*eb)[i].lower, (*xb)[i].lower);
        EXPECT_EQ((*eb)[i].upper, (*xb)[i].upper);
        EXPECT_EQ((*eb)[i].mean_revolutions, (*xb)[i].mean_revolutions);
        EXPECT_EQ((*eb)[i].samples_per_arc, (*xb)[i].samples_per_arc);
        EXPECT_EQ((*eb)[i].from_initial, (*xb)[i].from_initial);
      }
    }
  }
  // Units are converted once, at the interface: percent of travel and degrees.
  const Maneuver d = LoadManeuver(ManeuverPath("rto_upper_dnac"));
  EXPECT_NEAR(d.controls.back().lower, 60 * kDeg, 1e-12);
  EXPECT_NEAR(d.controls.front().upper, 1.0, 1e-12);
  EXPECT_NEAR(d.controls[1].lower, -1.0, 1e-12);
}

TEST(ManeuverFile, BadInputNamesFileKeyAndValue) {
  const std::string dir = ::testing::TempDir();
  const std::string base = "name: t\nvehicle: " + std::string(PROPROTOR_SOURCE_DIR) +
                           "/scenarios/vehicles/xv15.yaml\ntrim: {speed_kt: 0}\nengine_failure: {engine: right}\n"
                           "initial_height: {objective: maximize, guess_m: 10, lower_m: 3.5, upper_m: 50}\n"
                           "final_time: {guess_s: 5, lower_s: 1, upper_s: 10}\n";
  const std::string controls = "controls: {collective: {lower_pct: 0, upper_pct: 100, rate_weight: 1}}\n";
  auto expect_error = [&](const std::string& file, const std::string& text, const std::string& needle) {
    SCOPED_TRACE(file);
    std::ofstream(dir + file) << text;
    try {
      LoadManeuver(dir + file);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    }
  };
  std::ofstream(dir + "ok.yaml") << base + controls + "gross_weight_lb: 15000\n";
  EXPECT_NEAR(LoadManeuver(dir + "ok.yaml").gross_mass_kg, 15000 * 0.45359237, 1e-6);  // lb -> kg
  std::ofstream(dir + "bfgs.yaml") << base + controls + "solver: {hessian: bfgs}\n";
  EXPECT_EQ(LoadManeuver(dir + "bfgs.yaml").hessian, optim::HessianApproximation::kDenseBfgs);
  EXPECT_EQ(LoadManeuver(dir + "ok.yaml").hessian, optim::HessianApproximation::kLimitedMemory);
  std::ofstream(dir + "block.yaml") << base + controls + "solver: {hessian: block_bfgs}\n";
  EXPECT_EQ(LoadManeuver(dir + "block.yaml").hessian, optim::HessianApproximation::kBlockBfgs);
  std::ofstream(dir + "sr1.yaml") << base + controls + "solver: {hessian: sr1}\n";
  EXPECT_EQ(LoadManeuver(dir + "sr1.yaml").hessian, optim::HessianApproximation::kDenseSr1);
  expect_error("hessian.yaml", base + controls + "solver: {hessian: exact}\n", "hessian");
  // The glued rotor speed: the shaft's by default, the hub's on request
  // (VehicleFlowMapOptions::hub_speed_states).
  EXPECT_FALSE(LoadManeuver(dir + "ok.yaml").glue_hub_speed);
  std::ofstream(dir + "hub.yaml") << base + controls + "discretization: {arcs: 2, knots_per_arc: 2, glued_rotor_speed: hub}\n";
  EXPECT_TRUE(LoadManeuver(dir + "hub.yaml").glue_hub_speed);
  std::ofstream(dir + "shaft.yaml") << base + controls + "discretization: {arcs: 2, knots_per_arc: 2, glued_rotor_speed: shaft}\n";
  EXPECT_FALSE(LoadManeuver(dir + "shaft.yaml").glue_hub_speed);
  std::ofstream(dir + "mean.yaml") << base + controls + "terminal: {q_degps: {value: 0, mean_revolutions: 1.5}}\n";
  EXPECT_EQ(LoadManeuver(dir + "mean.yaml").terminal.at(0).mean_revolutions, 1.5);
  expect_error("mean_path.yaml", base + controls + "path: {q_degps: {lower: -1, upper: 1, mean_revolutions: 1}}\n",
               "mean_revolutions");
  // Relative path bounds (offsets from the value at t = 0) on the path only.
  std::ofstream(dir + "rel.yaml") << base + controls + "path: {U_mps: {upper: 0.5, from_initial: true}}\n";
  EXPECT_TRUE(LoadManeuver(dir + "rel.yaml").path.at(0).from_initial);
  EXPECT_NEAR(LoadManeuver(dir + "rel.yaml").path.at(0).Resolved(5.0).upper, 5.5, 1e-15);
  expect_error("rel_terminal.yaml", base + controls + "terminal: {U_mps: {upper: 0.5, from_initial: true}}\n",
               "from_initial");
  expect_error("rel_value.yaml", base + controls + "path: {U_mps: {upper: 0.5, from_initial: 1.5}}\n", "from_initial");
  expect_error("mean_range.yaml", base + controls + "terminal: {q_degps: {value: 0, mean_revolutions: 9}}\n",
               "mean_revolutions");
  expect_error("glued.yaml", base + controls + "discretization: {arcs: 2, knots_per_arc: 2, glued_rotor_speed: mast}\n",
               "glued_rotor_speed");
  // The cold guess's pilot law: degrees at the interface, the initial rotor speed by default.
  std::ofstream(dir + "law.yaml") << base + controls +
                                         "guess: {pilot: stabilized, pitch_change_deg: -8, flare_s: 3, flare_NR_pct: 86}\n";
  const Maneuver law = LoadManeuver(dir + "law.yaml");
  EXPECT_EQ(law.guess_pilot, Maneuver::GuessPilot::kStabilized);
  EXPECT_NEAR(law.guess_law.pitch_change_rad, -8 * kDeg, 1e-12);
  EXPECT_EQ(law.guess_law.flare_s, 3.0);
  EXPECT_EQ(law.guess_law.flare_rotor_speed_pct, 86.0);
  EXPECT_TRUE(std::isnan(law.guess_law.rotor_speed_target_pct));
  EXPECT_EQ(LoadManeuver(dir + "ok.yaml").guess_pilot, Maneuver::GuessPilot::kHold);
  // A DNAC guess tilts the nacelle control (degrees at the interface); without one it is an error.
  std::ofstream(dir + "law_nacelle.yaml")
      << base + "controls: {collective: {lower_pct: 0, upper_pct: 100, rate_weight: 1}, "
                "nacelle: {lower_deg: 60, upper_deg: 95, rate_weight: 1}}\n"
                "guess: {pilot: stabilized, nacelle_change_deg: -10}\n";
  EXPECT_NEAR(LoadManeuver(dir + "law_nacelle.yaml").guess_law.nacelle_change_rad, -10 * kDeg, 1e-12);
  EXPECT_EQ(law.guess_law.nacelle_change_rad, 0.0);
  expect_error("law_nacelle_none.yaml", base + controls + "guess: {pilot: stabilized, nacelle_change_deg: -10}\n",
               "nacelle_change_deg");
  expect_error("law_choice.yaml", base + controls + "guess: {pilot: autopilot}\n", "pilot");
  expect_error("flare.yaml", base + controls + "guess: {pilot: stabilized, flare_s: 6}\n", "flare_s");  // > T_f guess 5 s
  expect_error("law_key.yaml", base + controls + "guess: {pilot: stabilized, pitch_deg: 3}\n", "pitch_deg");
  expect_error("unknown_key.yaml", base + controls + "arc: 3\n", "arc");
  expect_error("sample_interval.yaml", base + controls + "sample_interval_s: 0\n", "sample_interval_s");
  std::ofstream(dir + "sample_interval.yaml") << base + controls + "sample_interval_s: 0.05\n";
  EXPECT_EQ(LoadManeuver(dir + "sample_interval.yaml").sample_interval_s, 0.05);
  expect_error("unknown_quantity.yaml", base + controls + "terminal: {H_ft: {value: 3}}\n", "H_ft");
  expect_error("unknown_control.yaml", base + "controls: {throttle: {lower_pct: 0, upper_pct: 1, rate_weight: 1}}\n",
               "throttle");
  expect_error("no_controls.yaml", base + "controls: {}\n", "collective");
  expect_error("travel.yaml", base + "controls: {collective: {lower_pct: 0, upper_pct: 120, rate_weight: 1}}\n",
               "upper_pct");
  expect_error("order.yaml", base + controls + "terminal: {VZ_mps: {lower: 3, upper: 1}}\n", "expected upper >= lower (3 mps)");
  expect_error("control_order.yaml", base + "controls: {collective: {lower_pct: 50, upper_pct: 40, rate_weight: 1}}\n",
               "expected upper_pct > lower_pct (50 %)");
  expect_error("empty_bound.yaml", base + controls + "path: {NR_pct: {samples_per_arc: 4}}\n", "lower");
  expect_error("objective.yaml",
               "name: t\nvehicle: x.yaml\ntrim: {speed_kt: 0}\nengine_failure: {engine: right}\n"
               "initial_height: {objective: best, guess_m: 10, lower_m: 3.5, upper_m: 50}\n",
               "objective");
  expect_error("guess.yaml",
               "name: t\nvehicle: x.yaml\ntrim: {speed_kt: 0}\nengine_failure: {engine: right}\n"
               "initial_height: {objective: maximize, guess_m: 100, lower_m: 3.5, upper_m: 50}\n",
               "guess_m");
  expect_error("height_order.yaml",
               "name: t\nvehicle: x.yaml\ntrim: {speed_kt: 0}\nengine_failure: {engine: right}\n"
               "initial_height: {objective: maximize, guess_m: 25, lower_m: 30, upper_m: 20}\n",
               "upper_m");
}

}  // namespace
}  // namespace proprotor::scenarios

namespace proprotor::scenarios {
namespace {

TEST(HvFile, ShippedSweepLoadsAndBadInputIsNamed) {
  // The XV-15's sweep and the ERICA-like one, each on its own vehicle's maneuvers.
  for (const std::string vehicle : {"xv15", "erica"}) {
    SCOPED_TRACE(vehicle);
    const HvSweep s = LoadHvSweep(std::string(PROPROTOR_SOURCE_DIR) + "/scenarios/hv/" + vehicle + ".yaml");
    EXPECT_EQ(s.name, vehicle);
    EXPECT_GE(s.speeds_kt.size(), 8u);  // issue 6: at least 8 speeds
    ASSERT_EQ(s.modes.size(), 2u);
    EXPECT_EQ(s.modes[0].name, "helicopter");
    EXPECT_EQ(s.modes[1].name, "dnac");
    for (const HvMode& m : s.modes)
      for (const std::string& f : {m.rto_lower, m.rto_upper, m.cto}) {
        Maneuver man;
        ASSERT_NO_THROW(man = LoadManeuver(f)) << f;
        EXPECT_EQ(man.vehicle_file.find("erica") != std::string::npos, vehicle == "erica") << f;
      }
  }
  const std::string dir = ::testing::TempDir();
  auto expect_error = [&](const std::string& file, const std::string& text, const std::string& needle) {
    SCOPED_TRACE(file);
    std::ofstream(dir + file) << text;
    try {
      LoadHvSweep(dir + file);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("hv_order.yaml", "name: x\nspeeds_kt: [0, 20, 10]\nmodes: {helicopter: {rto_lower: a.yaml}}\n",
               "expected increasing speeds (after 20 kt)");
  expect_error("hv_missing.yaml", "name: x\nspeeds_kt: [0]\nmodes: {helicopter: {rto_lower: nothere.yaml}}\n",
               "nothere.yaml");
  expect_error("hv_mode.yaml", "name: x\nspeeds_kt: [0]\nmodes: {autogyro: {rto_lower: a.yaml}}\n", "autogyro");
}

}  // namespace
}  // namespace proprotor::scenarios

namespace proprotor::scenarios {
namespace {

/// maneuver.csv as columns by name.
std::map<std::string, std::vector<double>> ReadCsv(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> cols;
  if (!std::getline(f, line)) return cols;
  std::stringstream h(line);
  for (std::string c; std::getline(h, c, ',');) names.push_back(c);
  while (std::getline(f, line)) {
    std::stringstream r(line);
    size_t j = 0;
    for (std::string c; std::getline(r, c, ',') && j < names.size(); ++j) cols[names[j]].push_back(std::stod(c));
  }
  return cols;
}

/// The reduced hover RTO below (collective only, 2 arcs, T_f = 3 s unless final_time_s is given),
/// stopped after max_iterations.
std::string ReducedRtoYaml(int max_iterations, double final_time_s = 3) {
  std::ostringstream y;
  y << "name: reduced_rto\nvehicle: " << PROPROTOR_SOURCE_DIR << "/scenarios/vehicles/xv15.yaml\n"
    << "induced_power_factor: 1.09\ntrim: {speed_kt: 0}\nengine_failure: {engine: right, time_s: 0}\n"
       "initial_height: {objective: maximize, guess_m: 10, lower_m: 3.5, upper_m: 60}\n"
    << "final_time: {guess_s: " << final_time_s << ", lower_s: " << final_time_s << ", upper_s: " << final_time_s
    << "}\n"
       "controls:\n  collective: {lower_pct: 0, upper_pct: 100, rate_weight: 1.0}\n"
       "terminal:\n  H_m: {value: 3.5}\n  VZ_mps: {lower: 0, upper: 2.5}\n"
       "  NR_pct: {lower: 50, upper: 110, mean_revolutions: 1}\n"  // inactive; exercises a terminal mean
       "path:\n  NR_pct: {lower: 85, upper: 104, samples_per_arc: 4}\n"
       "  U_mps: {upper: 0.5, from_initial: true}\n"  // inactive; resolved at each speed (HvSweepRun)
       "discretization: {arcs: 2, knots_per_arc: 2, method: dsms}\n"
       "solver: {max_iterations: "
    << max_iterations << ", tolerance: 1.0e-6, constraint_tolerance: 1.0e-3}\n"
       "integrator: {fixed_step_s: 0.004, fd_relative_step: 1.0e-6, fd_state_relative_step: 1.0e-6}\n";
  return y.str();
}

// The reduced RTO as another branch or mode of an H-V sweep (each needs a file of its own name,
// objective and controls; LoadHvSweep): `upper` minimizes H(0) (name reduced_rto_upper), `dnac`
// adds the nacelle control (suffix _dnac).
std::string ReducedRtoVariant(int max_iterations, double final_time_s, bool upper, bool dnac) {
  std::string y = ReducedRtoYaml(max_iterations, final_time_s);
  const std::string name = std::string("reduced_rto") + (upper ? "_upper" : "") + (dnac ? "_dnac" : "");
  y.replace(y.find("name: reduced_rto"), 17, "name: " + name);
  if (upper) y.replace(y.find("objective: maximize"), 19, "objective: minimize");
  if (dnac) y.replace(y.find("controls:\n"), 10, "controls:\n  nacelle: {lower_deg: 60, upper_deg: 95, rate_weight: 1.0}\n");
  return y;
}

// Writes the four variants into dir: reduced_rto.yaml, reduced_rto_upper.yaml, reduced_rto_dnac.yaml,
// reduced_rto_upper_dnac.yaml (file name = maneuver name).
void WriteReducedRtoVariants(const std::string& dir, int max_iterations, double final_time_s) {
  for (const bool upper : {false, true})
    for (const bool dnac : {false, true})
      std::ofstream(dir + "reduced_rto" + (upper ? "_upper" : "") + (dnac ? "_dnac" : "") + ".yaml")
          << ReducedRtoVariant(max_iterations, final_time_s, upper, dnac);
}

// A maneuver file in the wrong place of hv.yaml would draw a wrong diagram without a word: an
// upper-branch candidate that maximizes H(0), a helicopter-mode file with the nacelle control (or
// a DNAC one without), two places with one maneuver name (their points would share a directory
// and warm-start each other).
TEST(HvFile, AFileInTheWrongBranchOrModeIsNamed) {
  const std::string dir = ::testing::TempDir() + "hv_wrong_files/";
  std::filesystem::create_directories(dir);
  WriteReducedRtoVariants(dir, 1, 1.0);
  auto error = [&](const std::string& modes) {
    std::ofstream(dir + "hv.yaml") << "name: x\nspeeds_kt: [0]\nmodes: {" << modes << "}\n";
    try {
      LoadHvSweep(dir + "hv.yaml");
      return std::string("accepted");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
  };
  auto expect = [&](const std::string& modes, const std::vector<std::string>& needles) {
    const std::string e = error(modes);
    for (const std::string& n : needles) EXPECT_NE(e.find(n), std::string::npos) << modes << ": " << e;
  };
  expect("helicopter: {rto_lower: reduced_rto.yaml, rto_upper: reduced_rto_upper.yaml}, "
         "dnac: {rto_lower: reduced_rto_dnac.yaml, rto_upper: reduced_rto_upper_dnac.yaml}",
         {"accepted"});
  expect("helicopter: {rto_lower: reduced_rto.yaml, rto_upper: reduced_rto.yaml}",
         {"hv.yaml", "modes.helicopter.rto_upper",
          "reduced_rto.yaml maximizes H(0); the upper-branch candidates minimize it (initial_height.objective: minimize)"});
  expect("helicopter: {rto_lower: reduced_rto_upper.yaml}",
         {"modes.helicopter.rto_lower", "reduced_rto_upper.yaml minimizes H(0); the lower branch maximizes it"});
  expect("helicopter: {rto_lower: reduced_rto_dnac.yaml}",
         {"modes.helicopter.rto_lower", "reduced_rto_dnac.yaml has a nacelle control; the helicopter mode's files fly with the "
                                        "nacelles at the trim's angle"});
  expect("dnac: {cto: reduced_rto_upper.yaml}",
         {"modes.dnac.cto", "reduced_rto_upper.yaml has no nacelle control; the dnac mode's files have one (controls.nacelle)"});
  // The same file as both upper-branch candidates: one problem solved twice into one directory.
  expect("helicopter: {rto_upper: reduced_rto_upper.yaml, cto: reduced_rto_upper.yaml}",
         {"modes.helicopter.cto", "has the maneuver name 'reduced_rto_upper' of modes.helicopter.rto_upper's file"});
}

// An optimum on the file's own bound of the free H(0) or T_f is named (summary.json and hv.csv
// "on_bound"): there the box, not the flight, sets H(0). Within the constraint tolerance (1 cm,
// 0.01 s); a fixed final time is not a bound reached.
TEST(ManeuverBoxBounds, TheFreeBoundsASolutionEndsOnAreNamed) {
  Maneuver m;
  m.constraint_tolerance = 0.01;
  m.initial_height_lower_m = 3.5;
  m.initial_height_upper_m = 60;
  m.final_time_lower_s = 1.5;
  m.final_time_upper_s = 15;
  using V = std::vector<std::string>;
  EXPECT_EQ(BoxBoundsReached(m, 16.4, 5.56), V{});
  EXPECT_EQ(BoxBoundsReached(m, 59.995, 8.9), V{"H0_max"});
  EXPECT_EQ(BoxBoundsReached(m, 47.0, 14.995), V{"Tf_max"});
  EXPECT_EQ(BoxBoundsReached(m, 3.5, 1.5), (V{"H0_min", "Tf_min"}));
  EXPECT_EQ(BoxBoundsReached(m, 59.98, 14.98), V{});  // 2 cm and 0.02 s inside
  m.final_time_lower_s = m.final_time_upper_s = 3;      // T_f fixed (the reduced RTO)
  EXPECT_EQ(BoxBoundsReached(m, 10.8, 3), V{});
}

// A previous solution at another speed (the H-V sweep's neighbour) is moved to the new trim:
// knots by the trims' control difference, node states by the initial states' difference, node
// positions by the velocity difference times the node's time (t = tau T_f of the previous
// solution); H(0) stays the previous optimum's. From its own trim it is left untouched.
TEST(ManeuverGuess, ASolutionFromAnotherTrimIsShiftedToIt) {
  const std::vector<std::string> names{"fuselage.x_E",  "fuselage.y_E",  "fuselage.z_E",      "fuselage.vx_E",
                                       "fuselage.vy_E", "fuselage.vz_E", "right.shaft.speed"};
  optim::InitialGuess previous;
  previous.final_time = 4.0;  // s
  previous.initial_state.resize(7);
  previous.initial_state << 0.0, 0.0, -12.0, 0.0, 0.0, 0.0, 62.0;  // hover trim, H(0) 12 m
  previous.knot_values.resize(2, 3);
  previous.knot_values << 0.45, 0.50, 0.40,  // collective: u(0) the hover trim's
      0.10, 0.00, -0.20;                    // longitudinal
  previous.node_states.resize(7, 3);        // 2 arcs
  previous.node_states.col(0) = previous.initial_state;
  previous.node_states.col(1) << 1.0, 0.0, -8.0, 0.5, 0.0, 2.0, 58.0;
  previous.node_states.col(2) << 1.5, 0.0, -3.5, 0.1, 0.0, 1.0, 55.0;
  const std::vector<double> tau{0.0, 0.5, 1.0};
  Eigen::VectorXd x0(7);
  x0 << 0.0, 0.0, -15.0, 5.0, 0.0, 0.0, 62.5;  // 5 m/s trim; its z is the file's guess, not used
  Eigen::VectorXd u0(2);
  u0 << 0.47, 0.25;

  optim::InitialGuess same = previous;
  Eigen::VectorXd own = previous.initial_state;
  own[2] = -15.0;  // only the free height differs: the same trim
  EXPECT_FALSE(ShiftGuessToTrim(own, names, 2, u0, tau, &same));
  EXPECT_EQ(same.knot_values, previous.knot_values);
  EXPECT_EQ(same.node_states, previous.node_states);

  optim::InitialGuess g = previous;
  ASSERT_TRUE(ShiftGuessToTrim(x0, names, 2, u0, tau, &g));
  EXPECT_DOUBLE_EQ(g.initial_state[2], -12.0);  // H(0) kept
  EXPECT_DOUBLE_EQ(g.initial_state[3], 5.0);
  EXPECT_DOUBLE_EQ(g.initial_state[6], 62.5);
  for (Eigen::Index k = 0; k < 3; ++k) {
    EXPECT_NEAR(g.knot_values(0, k), previous.knot_values(0, k) + 0.02, 1e-15);
    EXPECT_NEAR(g.knot_values(1, k), previous.knot_values(1, k) + 0.15, 1e-15);
  }
  for (Eigen::Index i = 0; i < 3; ++i) {
    const double t = tau[static_cast<size_t>(i)] * 4.0;
    EXPECT_DOUBLE_EQ(g.node_states(0, i), previous.node_states(0, i) + 5.0 * t);  // x_E
    EXPECT_DOUBLE_EQ(g.node_states(2, i), previous.node_states(2, i));            // z_E
    EXPECT_DOUBLE_EQ(g.node_states(3, i), previous.node_states(3, i) + 5.0);      // vx_E
    EXPECT_DOUBLE_EQ(g.node_states(6, i), previous.node_states(6, i) + 0.5);      // shaft speed
  }
}

// A reduced rejected take-off, solved in CI (the full rto_lower / rto_upper / cto problems take
// tens of minutes and run in bench/bench_maneuver): XV-15 in hover, the right engine fails at
// t = 0, the collective is the only control (two linear arcs), T_f = 3 s fixed, RK4 arcs at the
// shipped files' 4-ms step; maximize H(0)
// such that the aircraft reaches H = 3.5 m at T_f sinking at no more than 2.5 m/s (paper eq. 19
// and its terminal conditions on H and V_Z), rotor speed within 85-104 %. The constraints are
// checked on the written CSV (not the solver's flag), within the solver's constraint tolerance
// (1e-3 in each quantity's unit). Physics: the best landing starts higher than the fixed-control
// flight that reaches 3.5 m at 3 s (it sinks faster than 2.5 m/s there), and it trades rotor
// speed for the smaller final sink rate (the paper's observation for the RTO lower branch).
TEST(ManeuverSolve, ReducedHoverRejectedTakeOffMeetsItsBoundsInTheCsv) {
  const std::string dir = ::testing::TempDir() + "maneuver_reduced_rto/";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "reduced_rto.yaml") << ReducedRtoYaml(80);
  const Maneuver m = LoadManeuver(dir + "reduced_rto.yaml");
  const ManeuverResult r = SolveManeuver(LoadVehicle(m.vehicle_file), m);
  ASSERT_TRUE(r.solve.success()) << r.solve.brief_report();
  WriteManeuverResult(dir, LoadVehicle(m.vehicle_file), m, r);
  {
    // summary.json names the variable where stationarity fails most (why a solve is not converged).
    std::ifstream sf(dir + "summary.json");
    const nlohmann::json summary = nlohmann::json::parse(sf);
    EXPECT_DOUBLE_EQ(summary.at("dual_infeasibility").get<double>(), r.solve.dual_infeasibility);
    EXPECT_FALSE(summary.at("worst_dual_variable").get<std::string>().empty());
    // The terminal mean's samples: 8 over one revolution at the trim's rotor speed, ending at
    // T_f, each a CSV row; its value is the mean of those rows.
    const std::vector<double> times = summary.at("terminal_means").at("NR_pct").at("times_s");
    ASSERT_EQ(times.size(), 8u);
    const double spacing = 2 * M_PI / r.trim.rotor_speed_radps / 8;
    const auto csv = ReadCsv(dir + "maneuver.csv");
    const std::vector<double>& t = csv.at("time_s");
    double mean = 0;
    for (size_t j = 0; j < times.size(); ++j) {
      EXPECT_NEAR(times[j], 3.0 - spacing * static_cast<double>(j), 1e-9);
      const auto it = std::find_if(t.begin(), t.end(), [&](double v) { return std::abs(v - times[j]) < 1e-6; });
      ASSERT_NE(it, t.end()) << "no CSV row at " << times[j] << " s";
      mean += csv.at("NR_pct")[static_cast<size_t>(it - t.begin())] / 8.0;
    }
    EXPECT_NEAR(summary.at("terminal_means").at("NR_pct").at("value").get<double>(), mean, 1e-6);
  }
  const auto csv = ReadCsv(dir + "maneuver.csv");
  for (const char* c : {"time_s", "H_m", "VZ_mps", "NR_pct", "collective_pct"}) ASSERT_TRUE(csv.count(c)) << c;
  const auto& H = csv.at("H_m");
  const auto& VZ = csv.at("VZ_mps");
  const auto& NR = csv.at("NR_pct");
  const double tol = m.constraint_tolerance;
  EXPECT_NEAR(csv.at("time_s").back(), 3.0, 1e-9);
  // Rows at most sample_interval_s apart (0.01 s by default, as for `simulate`), so that the
  // bounds above are checked between the solver's samples too.
  ASSERT_EQ(m.sample_interval_s, 0.01);
  for (size_t j = 1; j < csv.at("time_s").size(); ++j)
    ASSERT_LE(csv.at("time_s")[j] - csv.at("time_s")[j - 1], m.sample_interval_s + 1e-9) << "row " << j;
  EXPECT_NEAR(H.back(), 3.5, tol);
  EXPECT_GE(VZ.back(), 0.0 - tol);
  EXPECT_LE(VZ.back(), 2.5 + tol);
  for (double nr : NR) {
    EXPECT_GE(nr, 85.0 - tol);
    EXPECT_LE(nr, 104.0 + tol);
  }
  EXPECT_NEAR(H.front(), r.initial_height_m, 1e-6);
  // The controls are continuous through the failure: the collective starts at the trim's.
  EXPECT_NEAR(csv.at("collective_pct").front(), 100.0 * r.trim.pilot.collective.value, 1e-6);
  // Better than holding the trim controls (the guess: that flight reaches 3.5 m at 3 s), by more
  // than the 1e-3 m the constraints allow.
  ASSERT_TRUE(std::isfinite(r.guess_initial_height_m));
  EXPECT_GT(r.initial_height_m, r.guess_initial_height_m + 0.5);
  // Rotor speed spent on the final sink rate: NR ends below where it started.
  EXPECT_LT(NR.back(), NR.front() - 1.0) << "the landing should spend rotor speed";
  // DNAC warm-started from this helicopter-mode solution: the nacelle joins as a control held at
  // the trim's 90 deg, so the starting point is the same flight (same H(0), same bounds met).
  // Zero iterations: only the starting point is evaluated.
  {
    std::ifstream in(dir + "reduced_rto.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string y = text.str();
    y.replace(y.find("max_iterations: 80"), 18, "max_iterations: 0");
    y.replace(y.find("controls:\n"), 10, "controls:\n  nacelle: {lower_deg: 60, upper_deg: 95, rate_weight: 1.0}\n");
    std::ofstream(dir + "reduced_rto_dnac.yaml") << y;
    const Maneuver d = LoadManeuver(dir + "reduced_rto_dnac.yaml");
    ASSERT_EQ(d.controls.size(), 2u);
    const ManeuverResult rd = SolveManeuver(LoadVehicle(d.vehicle_file), d, &r.solve);
    EXPECT_NEAR(rd.initial_height_m, r.initial_height_m, 1e-9);
    ASSERT_EQ(rd.rows.rows(), r.rows.rows());
    // The same flight, nacelle column included, to rounding (the constant nacelle spline is summed
    // from knot weights): 4.9e-8 was the largest absolute difference seen, in columns up to ~1e6.
    const Eigen::ArrayXXd scale = r.rows.cwiseAbs().array().max(1.0);
    EXPECT_LT(((rd.rows - r.rows).cwiseAbs().array() / scale).maxCoeff(), 1e-9);
    EXPECT_LE(rd.history_violation, tol);
  }
  // Continuing from solution.json (what `--guess` and the H-V sweep do): the file carries Ipopt's
  // multipliers (and the dense BFGS matrix, when there is one) at full precision, and the warm
  // solve of the same problem stays at the optimum instead of restarting the barrier.
  {
    const optim::SolveResult back = ReadManeuverSolution(dir + "solution.json");
    EXPECT_EQ(back.method, r.solve.method);
    ASSERT_EQ(back.constraint_multipliers.size(), r.solve.constraint_multipliers.size());
    EXPECT_EQ(back.constraint_multipliers, r.solve.constraint_multipliers);
    EXPECT_EQ(back.lower_bound_multipliers, r.solve.lower_bound_multipliers);
    EXPECT_EQ(back.upper_bound_multipliers, r.solve.upper_bound_multipliers);
    EXPECT_EQ(back.hessian.size(), 0);  // this problem uses Ipopt's L-BFGS
    ManeuverResult with_matrix = r;
    const auto n = static_cast<Eigen::Index>(r.solve.variable_names.size());
    with_matrix.solve.hessian = Eigen::MatrixXd::Identity(n, n) * 0.1 + Eigen::MatrixXd::Constant(n, n, 1.0 / 3.0);
    WriteManeuverResult(dir + "with_matrix/", LoadVehicle(m.vehicle_file), m, with_matrix);
    EXPECT_EQ(ReadManeuverSolution(dir + "with_matrix/solution.json").hessian, with_matrix.solve.hessian);
    // Parts that do not fit each other are named (a warm start would index one by the other).
    auto damaged = [&](const std::string& key, const std::function<void(nlohmann::json&)>& change) {
      std::ifstream f(dir + "with_matrix/solution.json");
      nlohmann::json j = nlohmann::json::parse(f);
      change(j);
      const std::string path = dir + "damaged_" + key + ".json";
      std::ofstream(path) << j.dump();
      try {
        ReadManeuverSolution(path);
        ADD_FAILURE() << key << " accepted";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
      }
    };
    damaged("constraint_multipliers", [](nlohmann::json& j) { j["constraint_multipliers"].erase(0); });
    damaged("upper_bound_multipliers", [](nlohmann::json& j) { j["upper_bound_multipliers"].push_back(0.0); });
    damaged("hessian", [](nlohmann::json& j) { j["hessian"].erase(0); });
    damaged("knot_tau", [](nlohmann::json& j) { j["knot_tau"].erase(0); });
    const ManeuverResult w = SolveManeuver(LoadVehicle(m.vehicle_file), m, &back);
    ASSERT_TRUE(w.solve.success()) << w.solve.brief_report();
    // H(0) moves with H(T_f) one to one, which each solve meets to the 1e-3 m constraint tolerance.
    EXPECT_NEAR(w.initial_height_m, r.initial_height_m, 2 * tol);
    EXPECT_LT(w.solve.iterations, r.solve.iterations / 2) << "cold " << r.solve.iterations;
    std::printf("[reduced RTO] cold %d iterations, H(0) %.4f m; warm from solution.json %d iterations, %.4f m\n",
                r.solve.iterations, r.initial_height_m, w.solve.iterations, w.initial_height_m);
  }
  validation::ReportValidation("reduced hover RTO (collective only, T_f 3 s): max H(0), m",
                               validation::Format("%.2f", r.initial_height_m),
                               validation::Format("%.2f", r.guess_initial_height_m), "> fixed-control start + 0.5 m",
                               "optimality vs the trim-controls flight (BML eq. 19)");
}

// The shipped hover maneuvers solved with DSMS at their default settings (issue 6: "converge
// with DSMS ... and every constraint is satisfied in the written time histories, checked by a
// test that reads the CSV"). Each solve takes 10-40 min on 2 cores, so the solves are not part of
// the test suite: scripts/validate_maneuvers.sh runs `proprotor optimize` on each file into
// $PROPROTOR_MANEUVER_RESULTS/<name>_0kt/ and then this test, which reads summary.json and
// maneuver.csv there. Without that variable the test is skipped. Every terminal bound (last row)
// and path bound (all rows) of the maneuver file is checked in the CSV, within the file's
// constraint tolerance in the quantity's own unit; so are the optimality and consistency checks
// the CSVs allow (the CTO's lowest point on its 35-ft bound, lower < upper branch, DNAC no worse).
TEST(ManeuverValidation, ShippedHoverManeuversMeetEveryBoundInTheirCsv) {
  const char* root = std::getenv("PROPROTOR_MANEUVER_RESULTS");
  if (root == nullptr) GTEST_SKIP() << "set PROPROTOR_MANEUVER_RESULTS (scripts/validate_maneuvers.sh)";
  const char* list = std::getenv("PROPROTOR_MANEUVERS");
  std::vector<std::string> names;
  std::stringstream ss(list ? list : "rto_lower,rto_upper,cto");
  for (std::string n; std::getline(ss, n, ',');) names.push_back(n);
  std::map<std::string, double> H0;  // m, by maneuver
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const Maneuver m = LoadManeuver(ManeuverPath(name));
    const std::string dir = std::string(root) + "/" + name + "_0kt/";
    std::ifstream sf(dir + "summary.json");
    ASSERT_TRUE(sf.good()) << dir << "summary.json";
    const nlohmann::json summary = nlohmann::json::parse(sf);
    EXPECT_EQ(summary.at("method"), "dsms");
    const std::string status = summary.at("status");
    EXPECT_TRUE(status == "converged" || status == "acceptable") << summary.dump(2);
    const auto csv = ReadCsv(dir + "maneuver.csv");
    ASSERT_TRUE(csv.count("time_s")) << dir << "maneuver.csv";
    const double tol = m.constraint_tolerance;
    auto check = [&](const ManeuverBound& b, bool whole) {
      ASSERT_TRUE(csv.count(b.quantity)) << b.quantity;
      const std::vector<double>& v = csv.at(b.quantity);
      for (size_t i = whole ? 0 : v.size() - 1; i < v.size(); ++i) {
        EXPECT_GE(v[i], b.lower - tol) << b.quantity << " at t = " << csv.at("time_s")[i] << " s";
        EXPECT_LE(v[i], b.upper + tol) << b.quantity << " at t = " << csv.at("time_s")[i] << " s";
      }
    };
    for (const ManeuverBound& b : m.path) check(b.Resolved(csv.count(b.quantity) ? csv.at(b.quantity).front() : 0.0), true);
    // A terminal bound with mean_revolutions holds the mean of the CSV rows at the sample times
    // summary.json lists (the CSV has those rows); the others the last row.
    const std::vector<double>& time = csv.at("time_s");
    for (const ManeuverBound& b : m.terminal) {
      if (b.mean_revolutions <= 0) {
        check(b, false);
        continue;
      }
      const std::vector<double> times = summary.at("terminal_means").at(b.quantity).at("times_s");
      ASSERT_EQ(times.size(), static_cast<size_t>(std::lround(ManeuverBound::kSamplesPerRevolution * b.mean_revolutions)));
      double mean = 0;
      for (double t : times) {
        const auto it = std::min_element(time.begin(), time.end(), [t](double a, double c) { return std::abs(a - t) < std::abs(c - t); });
        ASSERT_NEAR(*it, t, 1e-6) << b.quantity << ": no CSV row at the mean's sample time";
        mean += csv.at(b.quantity)[static_cast<size_t>(it - time.begin())] / static_cast<double>(times.size());
      }
      EXPECT_GE(mean, b.lower - tol) << b.quantity << " (mean over the last revolution)";
      EXPECT_LE(mean, b.upper + tol) << b.quantity << " (mean over the last revolution)";
    }
    // The nacelle control within the vehicle's conversion rate: the slope between samples is a
    // mean of the rate, so it cannot exceed the largest rate (the rows sample the spline at its
    // knots and midpoints; 1 % for the spline between them).
    if (std::any_of(m.controls.begin(), m.controls.end(), [](const ManeuverControl& c) { return c.name == "nacelle"; })) {
      const double limit_degps = LoadVehicle(m.vehicle_file).nacelle.actuator_rate_limit_radps / kDeg;
      const std::vector<double>& t = csv.at("time_s");
      const std::vector<double>& nu = csv.at("nacelle_deg");
      for (size_t i = 0; i + 1 < t.size(); ++i) {
        if (t[i + 1] > t[i]) {
          EXPECT_LE(std::abs(nu[i + 1] - nu[i]) / (t[i + 1] - t[i]), 1.01 * limit_degps) << "nacelle rate at t = " << t[i] << " s";
        }
      }
    }
    H0[name] = summary.at("H0_m").get<double>();
    // Optimality the CSV can show: with H(0) minimized and no terminal height (the CTO), moving
    // the whole flight down is feasible until its lowest point reaches the path bound on H (ground
    // effect only helps), so at the optimum that bound is active: the CSV's lowest height (10
    // samples per arc, the constraint 4) is on it, within the constraint tolerance.
    const bool terminal_height = std::any_of(m.terminal.begin(), m.terminal.end(),
                                             [](const ManeuverBound& b) { return b.quantity == "H_m"; });
    for (const ManeuverBound& b : m.path)
      if (b.quantity == "H_m" && m.initial_height_sign > 0 && !terminal_height) {
        const std::vector<double>& h = csv.at("H_m");
        EXPECT_LE(*std::min_element(h.begin(), h.end()), b.lower + tol) << "the lowest point should be on the H bound";
      }
  }
  // Physical consistency at hover (issue 6): lower branch below the upper one; the nacelle as an
  // extra control never makes the upper branch worse (the DNAC solve can hold it at the trim).
  auto have = [&](const char* n) { return H0.count(n) > 0; };
  if (have("rto_lower") && have("rto_upper")) {
    EXPECT_LT(H0["rto_lower"], H0["rto_upper"]);
  }
  for (const char* n : {"rto_upper", "cto"}) {
    if (have(n) && H0.count(std::string(n) + "_dnac")) {  // 1 cm: the files' tolerance on heights
      EXPECT_LE(H0[std::string(n) + "_dnac"], H0[n] + 0.01) << n;
    }
  }
}

}  // namespace
}  // namespace proprotor::scenarios

namespace proprotor::scenarios {
namespace {

// `proprotor hv` bookkeeping on a sweep cheap enough for CI: the reduced RTO of ManeuverSolve.*
// at 0 and 10 kt, stopped after 1 iteration so that each point ends at its iteration limit, and
// flown for 1 s instead of 3 (its arcs are most of the test's cost; feasibility does not matter here).
// Every point is written the moment it finishes (hv.csv row, summary.json, solution.json), and a
// rerun continues each unfinished point from its own solution.json instead of starting it again.
TEST(HvSweepRun, EveryPointIsWrittenAndALimitedPointContinuesOnRerun) {
  const std::string dir = ::testing::TempDir() + "hv_reduced/";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "reduced_rto.yaml") << ReducedRtoYaml(1, 1.0);
  std::ofstream(dir + "hv.yaml") << "name: reduced\nspeeds_kt: [0, 10]\nparallel_chains: 1\n"
                                    "modes: {helicopter: {rto_lower: reduced_rto.yaml}}\n";
  auto run = [&] {
    std::ostringstream out;
    RunHvCommand({dir + "hv.yaml", "--out", dir + "out", "--plots", "0"}, out);
    return out.str();
  };
  auto rows = [&] {
    std::ifstream f(dir + "out/hv.csv");
    std::vector<std::string> r;
    for (std::string line; std::getline(f, line);) r.push_back(line);
    return r;
  };
  const std::string first = run();
  std::vector<std::string> r = rows();
  ASSERT_EQ(r.size(), 3u) << first;
  EXPECT_EQ(r[0], "speed_kt,branch,dnac,status,H0_m,maneuver,Tf_s,iterations,wall_s,on_bound");
  EXPECT_EQ(r[1].rfind("0,lower,0,iteration_limit,", 0), 0u) << r[1];
  EXPECT_EQ(r[2].rfind("10,lower,0,iteration_limit,", 0), 0u) << r[2];
  EXPECT_EQ(r[2].back(), ',') << r[2];  // T_f fixed, H(0) inside its box: on_bound empty
  for (const char* p : {"reduced_rto_0kt", "reduced_rto_10kt"})
    for (const char* f : {"summary.json", "solution.json", "maneuver.csv"})
      EXPECT_TRUE(std::filesystem::exists(dir + "out/points/" + p + "/" + f)) << p << "/" << f;
  EXPECT_NE(first.find("done 2/2, running 0, stopped 2 (a rerun continues them), failed 0"), std::string::npos) << first;
  // A from_initial path bound is resolved at each point's own trim: U(0) = 0 and 10 kt, plus 0.5 m/s.
  for (const auto& [p, speed_kt] : {std::pair("reduced_rto_0kt", 0.0), std::pair("reduced_rto_10kt", 10.0)}) {
    std::ifstream f(dir + "out/points/" + p + "/plot_bounds.json");
    const nlohmann::json bounds = nlohmann::json::parse(f);
    EXPECT_NEAR(bounds.at("U_mps").at("path").at(1).get<double>(), speed_kt * kKnot + 0.5, 1e-6) << p;
    EXPECT_TRUE(bounds.at("U_mps").at("path").at(0).is_null()) << p;
  }
  const std::string second = run();
  EXPECT_NE(second.find("reduced_rto_0kt continues from its iteration_limit point"), std::string::npos) << second;
  EXPECT_NE(second.find("reduced_rto_10kt continues from its iteration_limit point"), std::string::npos) << second;
  r = rows();
  ASSERT_EQ(r.size(), 5u) << second;  // the reruns appended, the first rows kept
  // Ctrl-C / SIGTERM (InterruptFlag): a sweep starts no new point, and `optimize` stops its solve
  // at the next iteration and still writes its outputs, with the status "interrupted".
  InterruptFlag() = true;
  const std::string third = run();
  EXPECT_NE(third.find("hv: interrupted; reduced_rto starts no new point"), std::string::npos) << third;
  EXPECT_EQ(rows().size(), 5u) << third;
  std::ostringstream out;
  EXPECT_EQ(RunOptimizeCommand({dir + "reduced_rto.yaml", "--out", dir + "opt", "--plots", "0"}, out), 1);
  InterruptFlag() = false;
  std::ifstream summary(dir + "opt/summary.json");
  EXPECT_EQ(nlohmann::json::parse(summary).at("status"), "interrupted");
  EXPECT_TRUE(std::filesystem::exists(dir + "opt/solution.json"));
}

// Runs an hv sweep of the reduced RTO as both branches in helicopter mode (and, with `dnac`, in
// the DNAC mode too; ReducedRtoVariant) at 0, 10 and 20 kt (one chain at a time, no plots) over an
// out/hv.csv holding `csv`; returns the hv.csv after it and the sweep's log in *log. The sweep's
// exit code is expected to be `rc` (1: a point stopped by its limit).
std::string SweepReducedRtoOver(const std::string& name, const std::string& csv, std::string* log, bool dnac = false,
                                int rc = 0) {
  const std::string dir = ::testing::TempDir() + name + "/";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir + "out");
  WriteReducedRtoVariants(dir, 1, 1.0);
  std::ofstream(dir + "hv.yaml") << "name: reduced\nspeeds_kt: [0, 10, 20]\nparallel_chains: 1\n"
                                    "modes: {helicopter: {rto_lower: reduced_rto.yaml, rto_upper: reduced_rto_upper.yaml}"
                                 << (dnac ? ", dnac: {rto_lower: reduced_rto_dnac.yaml, rto_upper: reduced_rto_upper_dnac.yaml}" : "")
                                 << "}\n";
  std::ofstream(dir + "out/hv.csv") << csv;
  std::ostringstream out;
  EXPECT_EQ(RunHvCommand({dir + "hv.yaml", "--out", dir + "out", "--plots", "0"}, out), rc) << out.str();
  *log = out.str();
  std::ifstream f(dir + "out/hv.csv");
  std::stringstream written;
  written << f.rdbuf();
  return written.str();
}

// An hv.csv written before the on_bound column is read and rewritten with it, its rows kept; its
// finished points are not solved again. At 10 kt the lower branch (45 m: a height on its file's
// T_f bound, say, which the branch is at or above) is above the upper one, so the branches have
// met and no chain goes on to 20 kt. No point is solved here.
TEST(HvSweepRun, AnOldCsvIsRewrittenAndTheSweepEndsWhereTheBranchesMet) {
  std::string log;
  const std::string written = SweepReducedRtoOver("hv_old_csv",
                                                  "speed_kt,branch,dnac,status,H0_m,maneuver,Tf_s,iterations,wall_s\n"
                                                  "0,lower,0,converged,12,reduced_rto,4,50,100\n"
                                                  "0,upper_rto,0,converged,40,reduced_rto_upper,10,90,200\n"
                                                  "10,lower,0,acceptable,45,reduced_rto,15,70,150\n"
                                                  "10,upper_rto,0,converged,30,reduced_rto_upper,9,80,180\n",
                                                  &log);
  std::stringstream f(written);
  std::vector<std::string> r;
  for (std::string line; std::getline(f, line);) r.push_back(line);
  ASSERT_EQ(r.size(), 7u) << log;  // the 4 rows and the upper branch at 0 and 10 kt
  EXPECT_EQ(r[0], "speed_kt,branch,dnac,status,H0_m,maneuver,Tf_s,iterations,wall_s,on_bound");
  EXPECT_EQ(r[3], "10,lower,0,acceptable,45,reduced_rto,15,70,150,");
  EXPECT_EQ(r[6], "10,upper,0,converged,30,reduced_rto_upper,9,80,180,");
  EXPECT_NE(log.find("helicopter branches met below 20 kt"), std::string::npos) << log;
  EXPECT_EQ(log.find("continues"), std::string::npos) << log;
}

// A lower-branch point on its file's H0_max bound means every height below the box lands at that
// speed (XV-15, 20 kt: one engine sinks steadily at 2.71 m/s, 0.21 m/s above the touchdown bound;
// docs/maneuvers.md "Where the lower branch has no maximum"): there is no avoid region and no
// upper branch there, so neither upper chain solves that speed and no chain goes above it, though
// the upper branch at 10 kt is missing. DNAC can fly the helicopter landing (nacelles held), so
// the DNAC chains, lower included, stop there too. Without the rules the chains would solve their
// 10-kt points (the reduced RTO, one iteration each) and append rows. No point is solved here.
TEST(HvSweepRun, ALowerPointOnItsHeightBoundEndsTheSweepWithoutUpperPoints) {
  const std::string csv =
      "speed_kt,branch,dnac,status,H0_m,maneuver,Tf_s,iterations,wall_s,on_bound\n"
      "0,lower,0,converged,12,reduced_rto,4,50,100,\n"
      "0,upper_rto,0,converged,40,reduced_rto_upper,10,90,200,\n"
      "10,lower,0,acceptable,60,reduced_rto,9,60,150,H0_max\n"
      "0,lower,1,converged,13,reduced_rto_dnac,4,50,100,\n"
      "0,upper_rto,1,converged,30,reduced_rto_upper_dnac,10,90,200,\n";
  std::string log;
  EXPECT_EQ(SweepReducedRtoOver("hv_lower_on_box", csv, &log, true),
            csv + "0,upper,0,converged,40,reduced_rto_upper,10,90,200,\n"
                  "0,upper,1,converged,30,reduced_rto_upper_dnac,10,90,200,\n")
      << log;
  const std::string reason = "hv: the helicopter lower branch at 10 kt ended on its file's H0_max bound (every height below it lands";
  EXPECT_NE(log.find(reason + ": no avoid region); reduced_rto stops"), std::string::npos) << log;
  EXPECT_NE(log.find(reason + ", with DNAC too: no avoid region); reduced_rto_dnac stops"), std::string::npos) << log;
  EXPECT_EQ(log.find("branches met"), std::string::npos) << log;
}

// hv.csv writes speeds to 10 digits: a speed of hv.yaml with more (here 10.00000000004 kt,
// written "10") still finds its rows on a rerun, and no point is solved again.
TEST(HvSweepRun, ARowIsFoundAtASpeedOfMoreDigitsThanTheCsvHolds) {
  const std::string dir = ::testing::TempDir() + "hv_speed_digits/";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir + "out");
  std::ofstream(dir + "reduced_rto.yaml") << ReducedRtoYaml(1, 1.0);
  std::ofstream(dir + "hv.yaml") << "name: reduced\nspeeds_kt: [0, 10.00000000004]\nparallel_chains: 1\n"
                                    "modes: {helicopter: {rto_lower: reduced_rto.yaml}}\n";
  const std::string csv = "speed_kt,branch,dnac,status,H0_m,maneuver,Tf_s,iterations,wall_s,on_bound\n"
                          "0,lower,0,converged,12,reduced_rto,1,5,10,\n"
                          "10,lower,0,converged,14,reduced_rto,1,5,10,\n";
  std::ofstream(dir + "out/hv.csv") << csv;
  std::ostringstream log;
  EXPECT_EQ(RunHvCommand({dir + "hv.yaml", "--out", dir + "out", "--plots", "0"}, log), 0) << log.str();
  std::ifstream f(dir + "out/hv.csv");
  std::stringstream written;
  written << f.rdbuf();
  EXPECT_EQ(written.str(), csv) << log.str();
}

// Every height up to the lower branch lands (its flights), so an upper point is searched above it:
// from its neighbour's flight the XV-15 RTO upper at 10 kt otherwise ended at 3.84 m, a 2-s
// landing under the 16.40-m lower branch (docs/maneuvers.md). Here the hover upper point is solved
// (the reduced RTO, one iteration) with H(0) >= the 20-m lower point, its 10-m guess raised to it;
// at 10 kt the upper point ended on that bound, 0.5 mm above the lower branch (tolerance 1 mm):
// the branches met there, so no chain solves 20 kt.
TEST(HvSweepRun, AnUpperPointIsSearchedAboveTheLowerBranch) {
  const std::string csv =
      "speed_kt,branch,dnac,status,H0_m,maneuver,Tf_s,iterations,wall_s,on_bound\n"
      "0,lower,0,converged,20,reduced_rto,1,5,10,\n"
      "10,lower,0,converged,25,reduced_rto,1,5,10,\n"
      "10,upper_rto,0,converged,25.0005,reduced_rto_upper,1,5,10,H0_min\n";
  std::string log;
  const std::string written = SweepReducedRtoOver("hv_upper_above_lower", csv, &log, false, 1);
  ASSERT_EQ(written.rfind(csv + "10,upper,0,converged,25.0005,reduced_rto_upper,1,5,10,H0_min\n0,upper_rto,0,iteration_limit,", 0), 0u)
      << written << log;
  EXPECT_NE(log.find("hv: reduced_rto_upper_0kt is searched above the helicopter lower branch: H(0) >= 20 m"), std::string::npos) << log;
  const std::string hover = written.substr(written.rfind("0,upper_rto,0,iteration_limit,"));
  EXPECT_GE(std::stod(hover.substr(std::string("0,upper_rto,0,iteration_limit,").size())), 20.0 - 1e-6) << hover;
  EXPECT_NE(log.find("helicopter branches met below 20 kt; reduced_rto stops"), std::string::npos) << log;
  EXPECT_EQ(written.find("\n20,"), std::string::npos) << written;
}

// A row of hv.csv solved with another maneuver than the sweep's file now names (hv.yaml edited
// since) is not taken as done: its point is solved again; a line cut short is named and ignored. A finished point whose solution.json is
// damaged (cut by a full disk, say) costs the next point its warm start, not the chain: the
// 10-kt point is solved from its cold guess (0 iterations: an evaluation) and recorded.
TEST(HvSweepRun, ARowOfAnotherManeuverIsSolvedAgainAndADamagedSolutionOnlyCostsItsWarmStart) {
  const std::string dir = ::testing::TempDir() + "hv_other_maneuver/";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir + "out/points/reduced_rto_0kt");
  std::ofstream(dir + "reduced_rto.yaml") << ReducedRtoYaml(0, 1.0);
  std::ofstream(dir + "hv.yaml") << "name: reduced\nspeeds_kt: [0, 10]\nparallel_chains: 1\n"
                                    "modes: {helicopter: {rto_lower: reduced_rto.yaml}}\n";
  const std::string csv = "speed_kt,branch,dnac,status,H0_m,maneuver,Tf_s,iterations,wall_s,on_bound\n"
                          "0,lower,0,converged,12,reduced_rto,1,5,10,\n"
                          "10,lower,0,converged,30,old_rto,1,5,10,\n"
                          "10,upper_rto,0,conv";  // cut by an interruption: the next row starts a new line
  std::ofstream(dir + "out/hv.csv") << csv;
  std::ofstream(dir + "out/points/reduced_rto_0kt/solution.json") << "{\"final_time_s\": 1, \"initial_st";
  std::ostringstream log;
  EXPECT_EQ(RunHvCommand({dir + "hv.yaml", "--out", dir + "out", "--plots", "0"}, log), 1) << log.str();  // 10 kt stopped
  EXPECT_NE(log.str().find("the lower row at 10 kt is of maneuver 'old_rto', not of this sweep's file: solved again"),
            std::string::npos)
      << log.str();
  EXPECT_NE(log.str().find("hv.csv line 4 is not a row of 10 fields (cut by an interruption?): ignored"), std::string::npos)
      << log.str();
  EXPECT_NE(log.str().find("not a solution.json written by proprotor optimize"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("; not used as a guess"), std::string::npos) << log.str();
  std::ifstream f(dir + "out/hv.csv");
  std::stringstream written;
  written << f.rdbuf();
  EXPECT_EQ(written.str().rfind(csv + "\n10,lower,0,iteration_limit,", 0), 0u) << written.str() << log.str();
  EXPECT_NE(written.str().find(",reduced_rto,", csv.size()), std::string::npos) << written.str();
}

// A DNAC point that fails, or ends worse than the finished helicopter point of the same speed and
// branch, is solved again from the helicopter solution (DNAC can hold the nacelles at the trim's
// angle, so the helicopter flight is feasible for it). The chains run side by side
// (parallel_chains: 2): the helicopter point is the reduced RTO at T_f = 1 s, solved to
// convergence, the DNAC solves evaluate their starting point only (0 iterations), so the DNAC
// chain is done first and must wait for the helicopter point, and the second DNAC solve's H(0) is
// the helicopter solution's.
TEST(HvSweepRun, ADnacPointWorseThanTheHelicopterPointIsSolvedAgainFromIt) {
  const std::string dir = ::testing::TempDir() + "hv_dnac_seed/";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "reduced_rto.yaml") << ReducedRtoYaml(80, 1.0);
  std::ofstream(dir + "reduced_rto_dnac.yaml") << ReducedRtoVariant(0, 1.0, false, true);
  std::ofstream(dir + "hv.yaml") << "name: reduced\nspeeds_kt: [0]\nparallel_chains: 2\nmodes: {helicopter: {rto_lower: "
                                    "reduced_rto.yaml}, dnac: {rto_lower: reduced_rto_dnac.yaml}}\n";
  std::ostringstream log;
  RunHvCommand({dir + "hv.yaml", "--out", dir + "out", "--plots", "0"}, log);
  const std::string out = log.str();
  auto summary = [&](const std::string& point) {
    std::ifstream f(dir + "out/points/" + point + "/summary.json");
    return nlohmann::json::parse(f);
  };
  const nlohmann::json helicopter = summary("reduced_rto_0kt");
  ASSERT_EQ(helicopter.at("status"), "converged") << out;
  // The DNAC chain waits for the helicopter lower point before it starts its own (the box test).
  EXPECT_NE(out.find("reduced_rto_dnac_0kt waits for the helicopter lower-branch point at 0 kt"), std::string::npos) << out;
  EXPECT_NE(out.find("not better than the helicopter mode: solved again from " + dir + "out/points/reduced_rto_0kt/solution.json"),
            std::string::npos)
      << out;
  // Its H(0) in metres to 2 decimals, after a progress line (whose 0-decimal estimate once left
  // the stream printing "1e+01").
  EXPECT_TRUE(std::regex_search(out, std::regex("reduced_rto_dnac_0kt [a-z_]+ H0 [0-9]+\\.[0-9]{2} m, not better")))
      << out;
  EXPECT_NEAR(summary("reduced_rto_dnac_0kt_from_helicopter").at("H0_m").get<double>(), helicopter.at("H0_m").get<double>(),
              1e-9);
  // Neither DNAC solve finished, so the first is kept (its own H(0), the cold guess's).
  const nlohmann::json kept = summary("reduced_rto_dnac_0kt");
  EXPECT_NEAR(kept.at("H0_m").get<double>(), kept.at("guess_H0_m").get<double>(), 1e-9);
  EXPECT_NE(out.find("done 2/2, running 0, stopped 1 (a rerun continues them), failed 0"), std::string::npos) << out;
  // A DNAC point stopped by its limit that is already better than the helicopter point is not
  // solved again: a rerun continues it (the hover CTO DNAC at its time limit: 45.69 m, the
  // helicopter's 69.03 m). Here the helicopter row says 3.5 m, the bottom of the box, under the
  // DNAC start.
  std::filesystem::create_directories(dir + "better/points");
  std::filesystem::copy(dir + "out/points/reduced_rto_0kt", dir + "better/points/reduced_rto_0kt");
  std::ofstream(dir + "better/hv.csv") << "speed_kt,branch,dnac,status,H0_m,maneuver,Tf_s,iterations,wall_s,on_bound\n"
                                          "0,lower,0,converged,3.5,reduced_rto,1,80,10,\n";
  std::ostringstream better;
  RunHvCommand({dir + "hv.yaml", "--out", dir + "better", "--plots", "0"}, better);
  EXPECT_NE(better.str().find("reduced_rto_dnac_0kt iteration_limit H0"), std::string::npos) << better.str();
  EXPECT_EQ(better.str().find("solved again"), std::string::npos) << better.str();
}

}  // namespace
}  // namespace proprotor::scenarios
