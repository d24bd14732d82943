// Validation against known optima: every problem solved by DSS, DMS and DSMS from a generic guess.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "proprotor/optim/example_problems.h"
#include "proprotor/optim/solver.h"

namespace proprotor::optim {
namespace {

const ShootingMethod kMethods[] = {ShootingMethod::kSingle, ShootingMethod::kMultiple,
                                   ShootingMethod::kSingleMultiple};

SolverOptions quiet(ShootingMethod m) {
  SolverOptions o;
  o.method = m;
  o.derivatives.num_threads = 2;
  o.max_iterations = 300;
  return o;
}

TEST(Validation, BrysonDenham) {
  const double l = 1.0 / 9.0;
  const double reference = 4.0 / (9.0 * l);  // Bryson & Ho 1975, sec. 3.11: J* = 4/(9 l)
  for (ShootingMethod m : kMethods) {
    auto p = examples::bryson_denham(l, 6, 4, 8, 20);
    SolveResult r = solve(p.ocp, *p.flow, quiet(m));
    std::printf("[bryson-denham] %s\n", r.brief_report().c_str());
    ASSERT_TRUE(r.success()) << r.message;
    EXPECT_NEAR(r.objective, reference, 1e-3 * reference) << to_string(m);
    EXPECT_LT(r.constraint_violation, 1e-7);
  }
}

}  // namespace
}  // namespace proprotor::optim

namespace proprotor::optim {
namespace {

TEST(Validation, Brachistochrone) {
  const double reference = examples::brachistochrone_reference_time(2.0, 2.0, 9.81);
  EXPECT_NEAR(reference, 0.82434, 5e-6);  // data/references.md value, re-derived from the cycloid
  for (ShootingMethod m : kMethods) {
    auto p = examples::brachistochrone(4, 4, 25);
    SolveResult r = solve(p.ocp, *p.flow, quiet(m));
    std::printf("[brachistochrone] %s T_f = %.7f (ref %.7f)\n", r.brief_report().c_str(),
                r.final_time, reference);
    ASSERT_TRUE(r.success()) << r.message;
    EXPECT_NEAR(r.objective, reference, 1e-3 * reference) << to_string(m);
    EXPECT_LT(r.constraint_violation, 1e-7);
  }
}

TEST(Validation, Goddard) {
  const double reference = 1.01283;  // COPS 3.0 (Dolan, More, Munson 2004), Goddard rocket h_f
  for (ShootingMethod m : kMethods) {
    // 8 arcs x 4 knots, thrust bounded at 4 samples per arc, 25 RK4 steps per arc. The singular
    // thrust arc makes the limited-memory quasi-Newton iteration slow (hundreds of iterations).
    auto p = examples::goddard(8, 4, 4, 25);
    SolverOptions o = quiet(m);
    o.max_iterations = 1500;
    SolveResult r = solve(p.ocp, *p.flow, o);
    std::printf("[goddard] %s h_f = %.7f (ref %.5f) T_f = %.5f\n", r.brief_report().c_str(),
                -r.objective, reference, r.final_time);
    ASSERT_TRUE(r.success()) << r.message;
    EXPECT_NEAR(-r.objective, reference, 1e-3 * reference) << to_string(m);
    EXPECT_LT(r.constraint_violation, 1e-7);
  }
}

// A continuous spline cannot switch instantly: with knots spaced delta = T/(2N) (3 knots per arc)
// the control needs about one knot interval to swing from -1 to +1, which costs time of order
// delta^2. The test shows the error falls by ~4x per doubling of N and states the bound reached.
TEST(Validation, MinimumTimeDoubleIntegrator) {
  const double x0 = 1.0;
  const double reference = 2.0 * std::sqrt(x0);  // Bryson & Ho sec. 7.2: bang-bang, one switch
  for (ShootingMethod m : kMethods) {
    double previous_error = 0;
    for (int arcs : {2, 4, 8, 16}) {
      auto p = examples::double_integrator_min_time(x0, arcs, 3, 4, 10);
      SolveResult r = solve(p.ocp, *p.flow, quiet(m));
      const double error = r.final_time - reference;
      std::printf("[min-time N=%d] %s T_f - T* = %.3e\n", arcs, r.brief_report().c_str(), error);
      ASSERT_TRUE(r.success()) << r.message;
      EXPECT_LT(r.constraint_violation, 1e-7);
      // Every sample of |u| <= 1 holds, and this spline class is close to bang-bang only near
      // the switch, so T_f stays above T*.
      EXPECT_GT(error, 0.0) << to_string(m) << " N=" << arcs;
      if (previous_error > 0) {
        EXPECT_GT(previous_error / error, 3.5) << to_string(m) << " N=" << arcs;
      }
      previous_error = error;
    }
    // Bound reached with 16 arcs: T_f - T* < 2e-3 s (measured 1.66e-3, i.e. 8.3e-4 relative).
    EXPECT_LT(previous_error, 2e-3) << to_string(m);
  }
}

}  // namespace
}  // namespace proprotor::optim

namespace proprotor::optim {
namespace {

// Free initial state: x'' = u, v(0) = 1, x(1) = 0, v(1) = -1, x(0) free in [-1, 1], no path
// constraint, J = 1/2 int u^2. The transversality condition lambda_x(0) = 0 makes lambda_x = 0,
// so u is constant: u = v(1) - v(0) = -2, J* = 2, and x(1) = x(0) + 1 - 1 gives x(0)* = 0
// (derived here from the Pontryagin conditions). Started from x(0) = 0.5.
TEST(Validation, FreeInitialStateNaturalBoundaryCondition) {
  for (ShootingMethod m : kMethods) {
    auto p = examples::bryson_denham(1.0 / 9.0, 4, 3, 2, 10);
    p.ocp.path_constraints.clear();
    p.ocp.states[0].initial_free = true;
    p.ocp.states[0].initial_value = 0.5;
    p.ocp.states[0].initial_lower = -1.0;
    p.ocp.states[0].initial_upper = 1.0;
    p.ocp.objective_typical = 2.0;
    SolveResult r = solve(p.ocp, *p.flow, quiet(m));
    std::printf("[free x(0)] %s x(0) = %.3e\n", r.brief_report().c_str(), r.initial_state(0));
    ASSERT_TRUE(r.success()) << r.message;
    EXPECT_NEAR(r.objective, 2.0, 1e-3 * 2.0) << to_string(m);
    EXPECT_NEAR(r.initial_state(0), 0.0, 1e-5) << to_string(m);
    EXPECT_NEAR(r.trajectory.controls(0, r.trajectory.time.size() / 2), -2.0, 1e-4);
  }
}

}  // namespace
}  // namespace proprotor::optim

namespace proprotor::optim {
namespace {

// Control rate limit (ControlSpec::rate_limit): x'' = u from rest, u(0) = 0, |du/dt| <= 1,
// |u| <= 10. (a) Minimum time to v(T_f) = 1: since u(t) <= t, v(T) <= T^2/2, so T* = sqrt(2),
// reached by the ramp u = t (derived here; the spline represents it exactly). (b) T_f = 1 fixed,
// maximize v(1): v(1) <= 1/2, again by u = t. (a) has rows linear in the knots and T_f, (b) rows
// with constant bounds.
TEST(Validation, ControlRateLimitGivesTheRamp) {
  for (ShootingMethod m : kMethods) {
    for (bool free_time : {true, false}) {
      auto p = examples::double_integrator_min_time(1.0, 4, 3, 4, 10);
      OptimalControlProblem& o = p.ocp;
      o.controls[0].lower = -10.0;
      o.controls[0].upper = 10.0;
      o.controls[0].rate_limit = 1.0;
      o.path_constraints.clear();
      o.boundary_constraints = {{"u", BoundaryPoint::kInitial, 0.0, 0.0}};
      if (free_time) {
        o.final_time = FinalTimeSpec{true, 2.0, 0.1, 10.0, 1.0};
        o.boundary_constraints.push_back({"v", BoundaryPoint::kFinal, 1.0, 1.0});
      } else {
        o.final_time = FinalTimeSpec{false, 1.0};
        o.final_time_weight = 0.0;
        o.mayer_terms = {{"v", BoundaryPoint::kFinal, -1.0}};
        o.objective_typical = 1.0;
      }
      SolveResult r = solve(p.ocp, *p.flow, quiet(m));
      std::printf("[rate limit, %s T_f] %s\n", free_time ? "free" : "fixed", r.brief_report().c_str());
      ASSERT_TRUE(r.success()) << r.message;
      if (free_time)
        EXPECT_NEAR(r.final_time, std::sqrt(2.0), 1e-5) << to_string(m);
      else
        EXPECT_NEAR(r.objective, -0.5, 1e-5) << to_string(m);
      // The control is the ramp, so its rate is at the limit everywhere.
      const auto& tr = r.trajectory;
      for (Eigen::Index i = 0; i < tr.time.size(); ++i)
        EXPECT_NEAR(tr.controls(0, i), tr.time(i), 1e-4) << to_string(m) << " t = " << tr.time(i);
    }
  }
}

}  // namespace
}  // namespace proprotor::optim
