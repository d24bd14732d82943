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
