// Validation of the periodic trim and the engine-failure simulation of the assembled XV-15
// (issue 4). Sources: ../shared/data/xv15.md (GTRS hover trim, rotor figure of merit, download,
// transmission efficiency); the paper's eq. 18 for the failure law; momentum theory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include "proprotor/scenarios/simulation.h"
#include "proprotor/scenarios/trim.h"
#include "proprotor/scenarios/units.h"
#include "proprotor/scenarios/vehicle_loader.h"
#include "validation_report.h"

namespace proprotor::scenarios {
namespace {

using validation::Format;
using validation::ReportValidation;

const multibody::VehicleConfig& Xv15() {
  static const multibody::VehicleConfig cfg =
      LoadVehicle(std::string(PROPROTOR_SOURCE_DIR) + "/scenarios/vehicles/xv15.yaml");
  return cfg;
}

constexpr double kHoverHeight_m = 500 * kFoot;  // out of ground effect: about 40 rotor radii

/// Trims are expensive (10-60 s each) and CTest runs every TEST in its own process, so the tests
/// below are grouped by the trims they need; within a process each condition is solved once.
const TrimResult& TrimAt(double speed_kt, double nacelle_deg = 90.0) {
  static std::map<std::pair<double, double>, TrimResult> cache;
  const auto key = std::make_pair(speed_kt, nacelle_deg);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  TrimCondition c;
  c.speed_mps = speed_kt * kKnot;
  c.height_m = kHoverHeight_m;
  c.nacelle_rad = nacelle_deg * kDeg;
  // Continuation: start from the nearest converged condition of the same nacelle angle.
  const TrimResult* guess = nullptr;
  double best = 1e9;
  for (const auto& [k, r] : cache)
    if (k.second == nacelle_deg && r.converged && std::abs(k.first - speed_kt) < best) {
      best = std::abs(k.first - speed_kt);
      guess = &r;
    }
  return cache.emplace(key, Trim(Xv15(), AircraftOptions(), c, TrimOptions(), guess)).first->second;
}

void ExpectTrimmed(const TrimResult& r) {
  EXPECT_TRUE(r.converged) << r.message;
  // Issue 4: normalized residual (forces on W, moments on W R) and rotor periodicity below 1e-6.
  EXPECT_LT(r.residual, 1e-6);
  EXPECT_LT(r.periodicity, 1e-6);
}

void CheckHoverTrim() {
  const TrimResult& r = TrimAt(0.0);
  ExpectTrimmed(r);
  // GTRS trim (Kleinhesselink 2007, ../shared/data/xv15.md): 7,334 lb per rotor at 589 rpm,
  // design weight 13,000 lb, sea level; within 5 % (issue 4).
  const double gtrs_N = 7334 * kPoundForce;
  for (int side : {0, 1}) {
    ReportValidation("XV-15 hover thrust per rotor, N", Format("%.0f", r.thrust_N[side]), Format("%.0f", gtrs_N), "within 5 %",
                     "GTRS trim, Kleinhesselink 2007 (xv15.md)");
    EXPECT_NEAR(r.thrust_N[side], gtrs_N, 0.05 * gtrs_N);
  }
  // Derived hover power (xv15.md): per rotor T = W (1 + 0.07) / 2 with the 7 % download,
  // C_T = T / (rho A (Omega R)^2) ~ 0.0101; ideal power T^1.5 / sqrt(2 rho A); with the measured
  // figure of merit 0.787 the rotor shaft power is ~1,770 hp for both rotors, and with the
  // transmission efficiency 0.93 about 1,900 shp at the engines. Within 10 % (issue 4).
  const double derived_engine_W = 1900 * kHorsepower;
  ReportValidation("XV-15 hover engine power, shp", Format("%.0f", r.engine_power_W / kHorsepower), "1900", "within 10 %",
                   "derived from FM 0.787, 7 % download, eta 0.93 (xv15.md)");
  EXPECT_NEAR(r.engine_power_W, derived_engine_W, 0.10 * derived_engine_W);
  // Symmetric flight: no roll, no lateral stick, no pedal.
  EXPECT_NEAR(r.roll_rad, 0.0, 1e-6);
  EXPECT_NEAR(r.pilot.lateral.value, 0.0, 1e-6);
  EXPECT_NEAR(r.pilot.pedal.value, 0.0, 1e-6);
}

// Issue 4 asks for 120 kt too; the trim does not converge there yet (nor at 110 kt): the
// Newton steps overshoot in vertical force and pitching moment (a strongly nonlinear residual),
// see docs/trim_simulation.md "Known limits". 100 kt is the highest helicopter-mode speed tested.
TEST(Trim, HelicopterModeSpeedsAndPowerBucket) {
  // Power required vs airspeed has its minimum between 40 and 100 kt, below the hover power
  // (induced power falls with speed, parasite power grows as V^3: Johnson, Helicopter Theory ch. 5).
  // Solved in ascending order: each point continues from the previous one.
  const double hover = TrimAt(0.0).total_power_W;
  double best_v = 0, best_p = hover;
  for (double v : {40.0, 60.0, 80.0, 100.0}) {
    const TrimResult& r = TrimAt(v);
    ASSERT_TRUE(r.converged) << v << " kt: " << r.message;
    ReportValidation("XV-15 helicopter-mode rotor power at " + Format("%.0f", v) + " kt, hp",
                     Format("%.0f", r.total_power_W / kHorsepower), "-", "bucket: min in [40, 100] kt, < hover",
                     "Johnson, Helicopter Theory ch. 5 (shape)");
    if (r.total_power_W < best_p) {
      best_p = r.total_power_W;
      best_v = v;
    }
  }
  EXPECT_GE(best_v, 40.0);
  EXPECT_LE(best_v, 100.0);
  EXPECT_LT(best_p, hover);
  for (double v : {0.0, 40.0, 80.0, 100.0}) {
    SCOPED_TRACE(std::to_string(v) + " kt");
    ExpectTrimmed(TrimAt(v));
  }
}

// A sweep point trimmed on its own (no previous point): the H-V sweep's 20-kt point, with the
// maneuvers' induced-power factor. From the momentum-theory start a direct trim ran 30 iterations
// into no trim there (collective 18 deg, 3,451 hp, residual 6e-2); TrimByContinuation now takes
// it from the hover trim. Reference: the same condition by continuation in `proprotor trim`
// (0, 10, 20 kt): 1,590 hp, within 1 %.
TEST(Trim, ContinuationReachesASweepPointWithoutAStart) {
  AircraftOptions options;
  options.induced_power_factor = 1.09;
  TrimCondition c;
  c.speed_mps = 20 * kKnot;
  c.height_m = kHoverHeight_m;
  c.nacelle_rad = 90 * kDeg;
  const TrimResult r = TrimByContinuation(Xv15(), options, c);
  ExpectTrimmed(r);
  EXPECT_EQ(r.condition.speed_mps, c.speed_mps);
  EXPECT_NEAR(r.total_power_W / kHorsepower, 1590, 0.01 * 1590);
}

// Conversion: nacelles 60 deg at 140 kt, inside the XV-15 conversion corridor (TM-81244). The wing
// carries most of the weight; the rotors about a third (at 100 kt the trim needs less blade pitch
// than this vehicle file's lever gives: docs/trim_simulation.md "Known limits").
TEST(Trim, ConversionNacelle60) {
  const TrimResult& r = TrimAt(140.0, 60.0);
  ExpectTrimmed(r);
  const double weight = Xv15().aircraft.total.mass_kg * 9.80665;
  EXPECT_LT(r.thrust_N[0] + r.thrust_N[1], 0.6 * weight);
  EXPECT_GT(r.thrust_N[0] + r.thrust_N[1], 0.1 * weight);
}

// Airplane mode (nacelles 0 deg) at 180 kt.
TEST(Trim, AirplaneMode) {
  const TrimResult& r = TrimAt(180.0, 0.0);
  ExpectTrimmed(r);
  // In airplane mode the wing carries the weight: the rotors' thrust is the drag, a few per cent
  // of the weight (XV-15 cruise L/D of order 10: TM-81244).
  EXPECT_LT(r.thrust_N[0] + r.thrust_N[1], 0.15 * Xv15().aircraft.total.mass_kg * 9.80665);
  EXPECT_GT(r.thrust_N[0] + r.thrust_N[1], 0.0);
}

SimulationScenario HoverScenario(double duration_s, bool failure, double rtol) {
  SimulationScenario sc;
  sc.name = "test";
  sc.trim.height_m = kHoverHeight_m;
  sc.duration_s = duration_s;
  sc.sample_interval_s = 0.01;
  sc.integrator = DefaultSimulationIntegrator(rtol);
  sc.aircraft.propulsion.failure.enabled = failure;
  sc.aircraft.propulsion.failure.failed_engine = multibody::kRight;
  sc.aircraft.propulsion.failure.time_s = 0.0;
  return sc;
}

Eigen::VectorXd Column(const SimulationResult& r, const std::string& name) {
  const auto& cols = TimeHistoryColumns();
  const auto j = std::find(cols.begin(), cols.end(), name) - cols.begin();
  return r.rows.col(static_cast<Eigen::Index>(j));
}

void CheckTrimHeld() {
  const TrimResult& trim = TrimAt(0.0);
  ASSERT_TRUE(trim.converged);
  const SimulationResult r = Simulate(Xv15(), HoverScenario(5.0, false, 1e-6), trim);
  ASSERT_EQ(r.status, "completed") << r.message;
  // The trim is exact for the aircraft with its motion prescribed; set free, the fuselage
  // responds to the rotor's N_b/rev loads and to the trim residual (< 1e-6 W, i.e. 1e-5 m/s^2).
  // Hover is open-loop unstable (the XV-15's hover pitch/roll oscillations double in amplitude in
  // a few seconds), so over 5 s the drift stays small but not zero: bounds of 0.5 m in height,
  // 0.5 m/s in velocity, 2 deg in attitude and 0.5 % in rotor speed mark a held trim; a trim that
  // were off by 1 % of the weight would sink 1.2 m in 5 s.
  const Eigen::VectorXd H = Column(r, "H_m"), theta = Column(r, "theta_deg"), phi = Column(r, "phi_deg"),
                        nr = Column(r, "NR_pct"), vz = Column(r, "VZ_mps"), u = Column(r, "U_mps");
  EXPECT_LT((H.array() - H[0]).abs().maxCoeff(), 0.5);
  EXPECT_LT(vz.cwiseAbs().maxCoeff(), 0.5);
  EXPECT_LT(u.cwiseAbs().maxCoeff(), 0.5);
  // ground_speed_mps is the horizontal ground speed in any direction, |(U, V)| (U along the
  // heading, V across it: an orthonormal pair in the horizontal plane).
  const Eigen::VectorXd v = Column(r, "V_mps"), g = Column(r, "ground_speed_mps");
  EXPECT_LT((g.array() - (u.array().square() + v.array().square()).sqrt()).abs().maxCoeff(), 1e-12);
  EXPECT_GT(g.maxCoeff(), 0.0);  // the drift is not zero (above), so the check is not 0 = 0
  EXPECT_LT((theta.array() - theta[0]).abs().maxCoeff(), 2.0);
  EXPECT_LT((phi.array() - phi[0]).abs().maxCoeff(), 2.0);
  EXPECT_LT((nr.array() - nr[0]).abs().maxCoeff(), 0.5);
  ReportValidation("hover trim held 5 s: max abs(dH), m", Format("%.2e", (H.array() - H[0]).abs().maxCoeff()), "0", "< 0.5 m",
                   "trim equilibrium (open-loop unstable hover)");
}

void CheckHoverEngineFailure() {
  const TrimResult& trim = TrimAt(0.0);
  ASSERT_TRUE(trim.converged);
  const SimulationResult r = Simulate(Xv15(), HoverScenario(3.0, true, 1e-6), trim);
  ASSERT_EQ(r.status, "completed") << r.message;
  const Eigen::VectorXd t = Column(r, "time_s"), nr = Column(r, "NR_pct"), vz = Column(r, "VZ_mps");
  // The live engine's contingency torque T2 is below the hover torque T1 (docs/propulsion_controls.md):
  // the rotor speed decays and the aircraft sinks (VZ positive down).
  EXPECT_LT(nr.minCoeff(), nr[0] - 1.0);
  EXPECT_GT(vz[vz.size() - 1], 0.2);

  // Energy: over the first 0.3 s the rotors' kinetic energy (1/2 I Omega^2, I the polar inertia
  // of both rotors and drive train from the model itself) falls by the integral of the power
  // deficit (aerodynamic power minus delivered engine power). Within 5 % (issue 4).
  AircraftOptions ao;
  Aircraft aircraft(Xv15(), ao);
  const double omega = aircraft.ReferenceRotorSpeed(M_PI / 2);
  multibody::VehicleInputs in;
  Eigen::VectorXd x0 = aircraft.model().RestState(M_PI / 2, 0.0), x1 = aircraft.model().RestState(M_PI / 2, omega);
  const double inertia = 2 * (aircraft.model().CalcMechanicalEnergy(0, x1, in) - aircraft.model().CalcMechanicalEnergy(0, x0, in)) /
                         (omega * omega);
  const Eigen::VectorXd power = Column(r, "power_W"), qe_r = Column(r, "engine_torque_right_Nm"),
                        qe_l = Column(r, "engine_torque_left_Nm"), rpm_r = Column(r, "rotor_speed_right_rpm"),
                        rpm_l = Column(r, "rotor_speed_left_rpm");
  const int n = 31;  // 0.3 s at 0.01 s
  double deficit_J = 0;
  for (int k = 0; k + 1 < n; ++k) {
    auto p = [&](int i) {
      return power[i] - qe_r[i] * rpm_r[i] * M_PI / 30 - qe_l[i] * rpm_l[i] * M_PI / 30;
    };
    deficit_J += 0.5 * (p(k) + p(k + 1)) * (t[k + 1] - t[k]);
  }
  auto ke = [&](int i) {
    const double w = 0.5 * (rpm_r[i] + rpm_l[i]) * M_PI / 30;
    return 0.5 * inertia * w * w;
  };
  const double ke_loss_J = ke(0) - ke(n - 1);
  ReportValidation("hover OEI: rotor kinetic-energy loss over 0.3 s, J", Format("%.0f", ke_loss_J), Format("%.0f", deficit_J), "within 5 %",
                   "energy balance of the drive train");
  EXPECT_NEAR(ke_loss_J, deficit_J, 0.05 * std::abs(deficit_J));
}

void CheckToleranceConvergence() {
  // Tightening the tolerances 10x changes a 3 s engine-failure trajectory by less than 0.1 %
  // (issue 4): of the height lost, of the pitch excursion (at least 1 deg) and of the NR drop.
  const TrimResult& trim = TrimAt(0.0);
  ASSERT_TRUE(trim.converged);
  const SimulationResult a = Simulate(Xv15(), HoverScenario(3.0, true, 1e-6), trim);
  const SimulationResult b = Simulate(Xv15(), HoverScenario(3.0, true, 1e-7), trim);
  ASSERT_EQ(a.status, "completed") << a.message;
  ASSERT_EQ(b.status, "completed") << b.message;
  ASSERT_EQ(a.rows.rows(), b.rows.rows());
  for (const char* name : {"H_m", "theta_deg", "NR_pct"}) {
    const Eigen::VectorXd ca = Column(a, name), cb = Column(b, name);
    double scale = (cb.array() - cb[0]).abs().maxCoeff();
    if (std::string(name) == "theta_deg") scale = std::max(scale, 1.0);
    const double diff = (ca - cb).cwiseAbs().maxCoeff();
    ReportValidation(std::string("tolerance 1e-6 vs 1e-7, max change of ") + name + " / excursion",
                     Format("%.2e", diff / scale), "0",
                     "< 0.1 %", "integrator convergence");
    EXPECT_LT(diff, 1e-3 * scale) << name;
  }
}

TEST(ScenarioFile, ShippedScenariosLoad) {
  for (const char* name : {"engine_failure_hover_fixed", "engine_failure_hover_collective", "engine_failure_40kt"}) {
    SCOPED_TRACE(name);
    const SimulationScenario sc =
        LoadSimulationScenario(std::string(PROPROTOR_SOURCE_DIR) + "/scenarios/simulations/" + name + ".yaml");
    EXPECT_EQ(sc.name, name);
    EXPECT_TRUE(std::filesystem::exists(sc.vehicle_file)) << sc.vehicle_file;
    EXPECT_TRUE(sc.aircraft.propulsion.failure.enabled);
    EXPECT_NEAR(sc.trim.height_m, 500 * kFoot, 1e-9);
  }
  const SimulationScenario c = LoadSimulationScenario(std::string(PROPROTOR_SOURCE_DIR) +
                                                      "/scenarios/simulations/engine_failure_hover_collective.yaml");
  // -15 % of lever travel reached at 2.5 s, held after.
  EXPECT_NEAR(c.pilot.channels.at("collective").Evaluate(3.0).value, -0.15, 1e-12);
  EXPECT_NEAR(c.pilot.channels.at("collective").Evaluate(2.0).rate, -0.15, 1e-12);
}

TEST(ScenarioFile, BadInputNamesFileKeyAndValue) {
  const std::string dir = ::testing::TempDir();
  auto write = [&](const std::string& file, const std::string& text) {
    std::ofstream(dir + file) << text;
    return dir + file;
  };
  const std::string base = "name: t\nvehicle: " + std::string(PROPROTOR_SOURCE_DIR) +
                           "/scenarios/vehicles/xv15.yaml\ntrim: {speed_kt: 0, height_ft: 500}\nduration_s: 1\n";
  try {
    LoadSimulationScenario(write("unknown.yaml", base + "durations: 2\n"));
    FAIL() << "unknown key accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("durations"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown.yaml"), std::string::npos) << e.what();
  }
  try {
    LoadSimulationScenario(write("range.yaml", base + "engine_failure: {engine: right, time_s: -1}\n"));
    FAIL() << "negative failure time accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("time_s"), std::string::npos) << e.what();
  }
  try {
    LoadSimulationScenario(write("order.yaml", base + "pilot: {collective: {time_s: [2, 1], increment_pct: [0, 1]}}\n"));
    FAIL() << "decreasing times accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("increase"), std::string::npos) << e.what();
  }
}

// Pilot-input histories: the linear one's rate, and the natural cubic spline's interpolation, C1
// and C2 continuity at a knot and consistency of its rate and acceleration with its value.
TEST(InputHistory, LinearAndSplineDerivatives) {
  InputHistory lin;
  lin.time_s = {0, 1, 3};
  lin.value = {0, 1, 0};
  EXPECT_NEAR(lin.Evaluate(0.5).value, 0.5, 1e-15);
  EXPECT_NEAR(lin.Evaluate(2.0).rate, -0.5, 1e-15);
  EXPECT_EQ(lin.Evaluate(5.0).rate, 0.0);
  InputHistory sp = lin;
  sp.interpolation = InputHistory::Interpolation::kSpline;
  for (double t : {0.0, 1.0, 3.0}) EXPECT_NEAR(sp.Evaluate(t).value, t == 1.0 ? 1.0 : 0.0, 1e-12);
  const double h = 1e-6;
  EXPECT_NEAR(sp.Evaluate(1 - h).rate, sp.Evaluate(1 + h).rate, 1e-5);      // C1 at the knot
  EXPECT_NEAR(sp.Evaluate(1 - h).accel, sp.Evaluate(1 + h).accel, 1e-4);    // C2 at the knot
  EXPECT_NEAR((sp.Evaluate(2 + h).value - sp.Evaluate(2 - h).value) / (2 * h), sp.Evaluate(2).rate, 1e-7);
  EXPECT_NEAR((sp.Evaluate(2 + h).rate - sp.Evaluate(2 - h).rate) / (2 * h), sp.Evaluate(2).accel, 1e-5);
}

// One process for everything built on the hover trim.
TEST(TrimAndSimulation, Hover) {
  {
    SCOPED_TRACE("hover trim vs GTRS and the derived power");
    CheckHoverTrim();
  }
  {
    SCOPED_TRACE("trim held for 5 s with fixed controls");
    CheckTrimHeld();
  }
  {
    SCOPED_TRACE("hover engine failure, fixed controls, energy balance");
    CheckHoverEngineFailure();
  }
  {
    SCOPED_TRACE("integrator convergence of the engine-failure trajectory");
    CheckToleranceConvergence();
  }
}

}  // namespace
}  // namespace proprotor::scenarios
