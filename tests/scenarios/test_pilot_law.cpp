// The stabilizing pilot law of the maneuver guesses (scenarios/pilot_law.h) on a linear model
// with a known answer: rates driven by a coupled control-effectiveness matrix B plus a constant
// disturbance (an engine failure's torque deficit and moments), angles their integrals.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "proprotor/optim/rk4_flow_map.h"
#include "proprotor/scenarios/pilot_law.h"

namespace proprotor::scenarios {
namespace {

// States and outputs: NR (%), phi, theta, psi (deg), p, q, r (deg/s); controls in an order other
// than the law's (collective, lateral, longitudinal, pedal) to exercise the name lookup.
// d/dt [NR p q r] = B (u - u0) + d; d/dt [phi theta psi] = [p q r].
struct LinearAircraft {
  Eigen::Matrix4d B;   // rows NR, p, q, r; columns collective, lateral, longitudinal, pedal
  Eigen::Vector4d d;   // disturbance, %/s and deg/s^2
  Eigen::Vector4d u0;  // in the law's column order
  optim::Rk4FlowMap Map() const {
    const std::vector<std::string> names = {"NR_pct", "phi_deg", "theta_deg", "psi_deg", "p_degps", "q_degps", "r_degps"};
    const LinearAircraft a = *this;
    auto rhs = [a](double, const Eigen::VectorXd& x, const Eigen::VectorXd& u, const Eigen::VectorXd&, Eigen::VectorXd& xd) {
      // flow-map control order: pedal, longitudinal, collective, lateral
      const Eigen::Vector4d v(u[2], u[3], u[1], u[0]);
      const Eigen::Vector4d r = a.B * (v - a.u0) + a.d;
      xd << r[0], x[4], x[5], x[6], r[1], r[2], r[3];
    };
    auto out = [](double, const Eigen::VectorXd& x, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& y) { y = x; };
    return optim::Rk4FlowMap(names, {"pedal", "longitudinal", "collective", "lateral"}, names, rhs, out, 20);
  }
};

TEST(PilotLaw, IdentifiesTheEffectivenessAndHoldsItsTargetsAgainstADisturbance) {
  LinearAircraft a;
  a.B << -90, 0.5, -3, 0.2,  //
      2, 55, 0.1, -2,        //
      3, 0.1, 75, -0.1,      //
      -1, -5, 0.2, 22;
  a.d << -3.0, 0.4, 2.0, -0.5;  // NR falls 3 %/s with the trim controls held
  a.u0 << 0.45, 0.0, 0.03, 0.0;
  optim::Rk4FlowMap flow = a.Map();
  Eigen::VectorXd x0(7);
  x0 << 98, 0, -0.3, 0, 0, 0, 0;
  const Eigen::VectorXd u0 = (Eigen::VectorXd(4) << a.u0[3], a.u0[2], a.u0[0], a.u0[1]).finished();  // pedal, lon, coll, lat
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(4, -1.0), hi = Eigen::VectorXd::Constant(4, 1.0);
  PilotLawOptions o;
  o.pitch_change_rad = -5.0 * M_PI / 180;
  const PilotLawFlight f = FlyPilotLaw(flow, x0, u0, lo, hi, 20.0, o);
  ASSERT_TRUE(f.ok) << f.message;
  // The model is linear and the disturbance cancels in the difference, so the identification
  // (rate change over 0.2 s / (step x 0.2 s)) is exact up to RK4 and rounding.
  EXPECT_LT((f.effectiveness - a.B).cwiseAbs().maxCoeff(), 1e-9 * a.B.cwiseAbs().maxCoeff()) << f.effectiveness;
  // Controls continuous from the start values; samples every 0.05 s.
  EXPECT_EQ(f.time_s.size(), 401);
  EXPECT_TRUE(f.controls.col(0).isApprox(u0, 0.0));
  // After 20 s (closed-loop poles: NR a double pole at -w_N/2 = -0.5 /s; attitude
  // s^3 + 2.4 s^2 + 2.25 s + 0.84, slowest -0.71 +- 0.59i /s; yaw s^2 + 2.4 s + 0.5625, -0.26 /s)
  // the integral terms have removed the disturbance's offsets: NR at the initial 98 %, theta at
  // -0.3 - 5 deg, phi level, r = 0.
  const Eigen::VectorXd y = f.outputs.col(f.outputs.cols() - 1);
  EXPECT_NEAR(y[0], 98.0, 0.01);
  EXPECT_NEAR(y[1], 0.0, 0.01);
  EXPECT_NEAR(y[2], -5.3, 0.01);
  for (int i : {4, 5, 6}) EXPECT_NEAR(y[i], 0.0, 0.01) << i;
  // In steady state the controls cancel the disturbance: B (u - u0) = -d.
  const Eigen::VectorXd u = f.controls.col(f.controls.cols() - 1);
  const Eigen::Vector4d v(u[2], u[3], u[1], u[0]);
  EXPECT_LT((a.B * (v - a.u0) + a.d).cwiseAbs().maxCoeff(), 0.01);
}

// The nacelle of a DNAC guess: open-loop to its start value + nacelle_change_rad at the rate
// limit, held, and back over the flare along the smooth step (the rate limit still applying).
// Here it pitches the aircraft (q' += 40 deg/s^2 per rad of tilt), which the stick cancels.
TEST(PilotLaw, TiltsTheNacelleAtItsRateLimitAndBackOverTheFlare) {
  const std::vector<std::string> names = {"NR_pct", "phi_deg", "theta_deg", "psi_deg", "p_degps", "q_degps", "r_degps"};
  const double n0 = M_PI / 2;
  auto rhs = [n0](double, const Eigen::VectorXd& x, const Eigen::VectorXd& u, const Eigen::VectorXd&, Eigen::VectorXd& xd) {
    // controls: collective, lateral, longitudinal, pedal, nacelle; effectiveness diagonal
    xd << -90 * (u[0] - 0.45), x[4], x[5], x[6], 55 * u[1], 75 * u[2] + 40 * (u[4] - n0), 22 * u[3];
  };
  auto out = [](double, const Eigen::VectorXd& x, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& y) { y = x; };
  optim::Rk4FlowMap flow(names, {"collective", "lateral", "longitudinal", "pedal", "nacelle"}, names, rhs, out, 20);
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(7);
  x0[0] = 98;
  const Eigen::VectorXd u0 = (Eigen::VectorXd(5) << 0.45, 0, 0, 0, n0).finished();
  const Eigen::VectorXd lo = (Eigen::VectorXd(5) << -1, -1, -1, -1, 1.0).finished();
  const Eigen::VectorXd hi = (Eigen::VectorXd(5) << 1, 1, 1, 1, 1.7).finished();
  PilotLawOptions o;
  o.nacelle_change_rad = -20 * M_PI / 180;
  o.nacelle_rate_radps = 7.5 * M_PI / 180;
  o.flare_s = 4;  // the nacelle target returns over 6-9 s (3/4 of the flare); the smooth step's
                  // steepest slope, 1.5 x 20 deg / 3 s = 10 deg/s, is above the rate limit
  const PilotLawFlight f = FlyPilotLaw(flow, x0, u0, lo, hi, 10.0, o);
  ASSERT_TRUE(f.ok) << f.message;
  const double step = o.nacelle_rate_radps * 0.05;  // per 0.05-s update
  const Eigen::RowVectorXd n = f.controls.row(4);
  ASSERT_EQ(n.size(), 201);
  EXPECT_EQ(n[0], n0);
  for (Eigen::Index k = 1; k < n.size(); ++k) EXPECT_LE(std::abs(n[k] - n[k - 1]), step * (1 + 1e-12)) << k;
  // At the rate limit from the start: 20 deg at 7.5 deg/s takes 2.67 s (53.3 updates).
  EXPECT_NEAR(n[53], n0 - 53 * step, 1e-12);
  for (int k = 54; k <= 120; ++k) EXPECT_NEAR(n[k], n0 + o.nacelle_change_rad, 1e-12) << k;  // held to the flare (6 s)
  EXPECT_GT(n[150], n0 + 0.75 * o.nacelle_change_rad);  // on its way back at 7.5 s
  EXPECT_LT(n[150], n0 + 0.25 * o.nacelle_change_rad);
  EXPECT_NEAR(n[200], n0, 1e-12);                       // back at 10 s
  // The pitch loop takes over the nacelle's moment (14 deg/s^2 at 20 deg): by 6 s the stick's
  // moment cancels it to 10 % (the attitude error, 4.3 deg at its peak at 3.5 s, is then 1.7 deg
  // and still decaying: the slowest closed-loop pole is -0.71 /s).
  EXPECT_NEAR(75 * f.controls(2, 120) + 40 * o.nacelle_change_rad, 0.0, 0.1 * 40 * std::abs(o.nacelle_change_rad));
}

TEST(PilotLaw, NamesAMissingNacelleControl) {
  LinearAircraft a;
  a.B = Eigen::Matrix4d::Identity();
  a.d.setZero();
  a.u0.setZero();
  optim::Rk4FlowMap flow = a.Map();
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(4);
  PilotLawOptions o;
  o.nacelle_change_rad = -0.1;
  try {
    FlyPilotLaw(flow, Eigen::VectorXd::Zero(7), z, z, z, 1.0, o);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("control 'nacelle'"), std::string::npos) << e.what();
  }
}

TEST(PilotLaw, NamesAMissingOutput) {
  optim::Rk4FlowMap flow({"x"}, {"collective", "lateral", "longitudinal", "pedal"}, {"NR_pct"},
                         [](double, const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& xd) { xd.setZero(); },
                         [](double, const Eigen::VectorXd& x, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& y) { y = x; }, 1);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(4);
  try {
    FlyPilotLaw(flow, Eigen::VectorXd::Zero(1), z, z, z, 1.0);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("output 'p_degps'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace proprotor::scenarios
