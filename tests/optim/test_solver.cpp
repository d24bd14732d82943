// Solver behaviour: statuses instead of exceptions, warm start, pass-through options, results.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "proprotor/optim/example_problems.h"
#include "proprotor/optim/solver.h"
#include "proprotor/optim/transcription.h"

namespace proprotor::optim {
namespace {

// A flow map that fails (or throws) once the final time exceeds a threshold.
class FailingFlowMap final : public FlowMap {
 public:
  FailingFlowMap(const FlowMap& inner, bool throw_instead) : inner_(inner.clone()), throw_(throw_instead) {}
  std::vector<std::string> state_names() const override { return inner_->state_names(); }
  std::vector<std::string> control_names() const override { return inner_->control_names(); }
  std::vector<std::string> output_names() const override { return inner_->output_names(); }
  FlowStatus integrate_arc(const Eigen::VectorXd& x, const ArcControl& u, const ArcRequest& r,
                           ArcSolution* s) override {
    if (throw_) throw std::runtime_error("model exploded");
    (void)x, (void)u, (void)r, (void)s;
    return FlowStatus::failure("table look-up out of range");
  }
  std::unique_ptr<FlowMap> clone() const override {
    return std::make_unique<FailingFlowMap>(*inner_, throw_);
  }

 private:
  std::unique_ptr<FlowMap> inner_;
  bool throw_;
};

TEST(Solver, FlowMapFailureIsAStatusNotAnException) {
  auto p = examples::brachistochrone(2, 3, 10);
  for (bool throws : {false, true}) {
    FailingFlowMap bad(*p.flow, throws);
    SolveResult r;
    ASSERT_NO_THROW(r = solve(p.ocp, bad, SolverOptions{}));
    EXPECT_EQ(r.status, SolveStatus::kIntegratorFailure) << r.message;
    EXPECT_NE(r.message.find(throws ? "model exploded" : "table look-up out of range"),
              std::string::npos)
        << r.message;
    EXPECT_GT(r.flowmap_failures, 0);
  }
}

TEST(Solver, IterationLimitAndPassThroughOptions) {
  auto p = examples::brachistochrone(4, 4, 25);
  SolverOptions o;
  o.ipopt_integer_options["max_iter"] = 3;  // overrides max_iterations
  SolveResult r = solve(p.ocp, *p.flow, o);
  EXPECT_EQ(r.status, SolveStatus::kIterationLimit) << r.message;
  EXPECT_EQ(r.iterations, 3);
  // Unknown pass-through options are rejected before solving, naming the option.
  o.ipopt_string_options["no_such_option"] = "yes";
  try {
    solve(p.ocp, *p.flow, o);
    ADD_FAILURE() << "unknown Ipopt option accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_option"), std::string::npos) << e.what();
  }
}

TEST(Solver, WarmStartFromPreviousSolution) {
  auto p = examples::brachistochrone(4, 4, 25);
  SolverOptions o;
  o.method = ShootingMethod::kMultiple;
  SolveResult cold = solve(p.ocp, *p.flow, o);
  ASSERT_TRUE(cold.success());
  // Primal warm start (any method can use it) plus Ipopt multipliers (same method and NLP).
  o.warm_start_constraint_multipliers = cold.constraint_multipliers;
  o.warm_start_lower_bound_multipliers = cold.lower_bound_multipliers;
  o.warm_start_upper_bound_multipliers = cold.upper_bound_multipliers;
  SolveResult warm = solve(p.ocp, *p.flow, o, guess_from(cold));
  ASSERT_TRUE(warm.success()) << warm.message;
  EXPECT_NEAR(warm.objective, cold.objective, 1e-8);
  EXPECT_LT(warm.iterations, cold.iterations / 2) << cold.iterations;
  // A DMS solution seeds DSS too (primal only).
  SolverOptions s;
  s.method = ShootingMethod::kSingle;
  SolveResult seeded = solve(p.ocp, *p.flow, s, guess_from(cold));
  ASSERT_TRUE(seeded.success());
  EXPECT_NEAR(seeded.objective, cold.objective, 1e-8);
  std::printf("[warm start] cold %d iterations, warm %d, DSS seeded by DMS %d\n", cold.iterations,
              warm.iterations, seeded.iterations);
  // With the dense BFGS the matrix comes back too (n x n, symmetric) and, handed over with the
  // multipliers, the warm solve ends at the same optimum.
  SolverOptions d;
  d.method = ShootingMethod::kMultiple;
  d.hessian = HessianApproximation::kDenseBfgs;
  SolveResult dcold = solve(p.ocp, *p.flow, d);
  ASSERT_TRUE(dcold.success()) << dcold.message;
  ASSERT_EQ(dcold.hessian.rows(), dcold.num_variables);
  ASSERT_EQ(dcold.hessian.cols(), dcold.num_variables);
  EXPECT_LT((dcold.hessian - dcold.hessian.transpose()).norm(), 1e-12 * dcold.hessian.norm());
  EXPECT_EQ(cold.hessian.size(), 0);  // L-BFGS: no matrix
  // carry_warm_start on the same NLP hands over everything as it is (names match one to one).
  EXPECT_EQ(carry_warm_start(dcold, p.ocp, *p.flow, &d),
            "multipliers of " + std::to_string(dcold.num_constraints) + "/" + std::to_string(dcold.num_constraints) +
                " constraints and " + std::to_string(dcold.num_variables) + "/" + std::to_string(dcold.num_variables) +
                " variables, BFGS matrix");
  EXPECT_EQ(d.warm_start_constraint_multipliers, dcold.constraint_multipliers);
  EXPECT_EQ(d.warm_start_lower_bound_multipliers, dcold.lower_bound_multipliers);
  EXPECT_EQ(d.warm_start_upper_bound_multipliers, dcold.upper_bound_multipliers);
  EXPECT_EQ(d.warm_start_hessian, dcold.hessian);
  SolveResult dwarm = solve(p.ocp, *p.flow, d, guess_from(dcold));
  ASSERT_TRUE(dwarm.success()) << dwarm.message;
  EXPECT_NEAR(dwarm.objective, dcold.objective, 1e-8);
  EXPECT_LT(dwarm.iterations, dcold.iterations / 2) << dcold.iterations;
  std::printf("[warm start] dense BFGS: cold %d iterations, warm with multipliers and matrix %d\n",
              dcold.iterations, dwarm.iterations);
  // Nothing is carried to another method or another grid (knot[k], glue[k] would be other times).
  SolverOptions other = d;
  other.method = ShootingMethod::kSingle;
  other.warm_start_hessian.resize(0, 0);
  EXPECT_NE(carry_warm_start(dcold, p.ocp, *p.flow, &other).find("another method"), std::string::npos);
  EXPECT_EQ(other.warm_start_hessian.size(), 0);
  auto finer = examples::brachistochrone(5, 4, 25);
  EXPECT_NE(carry_warm_start(dcold, finer.ocp, *finer.flow, &d).find("grid"), std::string::npos);
  // No name in common: no multipliers at all (all-zero ones would still start Ipopt's full warm
  // start, at mu 1e-6 with the variables pushed to their bounds), so a primal warm start.
  SolveResult renamed = dcold;
  for (auto& name : renamed.variable_names) name += "'";
  for (auto& name : renamed.constraint_names) name += "'";
  SolverOptions none = d;
  EXPECT_EQ(carry_warm_start(renamed, p.ocp, *p.flow, &none), "no constraint or variable in common: neither multipliers nor matrix carried");
  EXPECT_EQ(none.warm_start_constraint_multipliers.size(), 0);
  EXPECT_EQ(none.warm_start_lower_bound_multipliers.size(), 0);
  d.warm_start_hessian = Eigen::MatrixXd::Identity(2, 2);  // not the NLP's size
  EXPECT_THROW(solve(p.ocp, *p.flow, d), std::invalid_argument);
  // An indefinite matrix (e.g. an SR1 result) is rejected before solving, not thrown from inside
  // Ipopt's Hessian callback where its message would be lost.
  d.warm_start_hessian = -dcold.hessian;
  try {
    solve(p.ocp, *p.flow, d);
    ADD_FAILURE() << "an indefinite warm-start matrix was accepted for the BFGS";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
  }
  // Mis-sized multipliers are rejected before solving.
  s.warm_start_constraint_multipliers = cold.constraint_multipliers;
  s.warm_start_lower_bound_multipliers = Eigen::VectorXd::Zero(1);
  s.warm_start_upper_bound_multipliers = Eigen::VectorXd::Zero(1);
  EXPECT_THROW(solve(p.ocp, *p.flow, s), std::invalid_argument);
}

// Path rows are named by arc and sample index, so with another samples_per_arc their multipliers
// are not carried (the same name would be another instant); the other rows still are.
TEST(Solver, WarmStartCarriesPathMultipliersOnlyAtTheSameSamples) {
  auto coarse = examples::bryson_denham(1.0 / 9.0, 3, 3, 2, 10);
  SolverOptions o;
  o.method = ShootingMethod::kMultiple;
  const SolveResult r = solve(coarse.ocp, *coarse.flow, o);
  ASSERT_TRUE(r.success()) << r.message;
  int path_rows = 0;
  for (const auto& n : r.constraint_names) path_rows += n.rfind("path(", 0) == 0;
  ASSERT_GT(path_rows, 0);
  SolverOptions same = o;
  EXPECT_EQ(carry_warm_start(r, coarse.ocp, *coarse.flow, &same).rfind("multipliers of " + std::to_string(r.num_constraints) + "/", 0), 0u);
  EXPECT_EQ(same.warm_start_constraint_multipliers, r.constraint_multipliers);
  auto fine = examples::bryson_denham(1.0 / 9.0, 3, 3, 3, 10);  // 3 path samples per arc
  SolverOptions other = o;
  const std::string said = carry_warm_start(r, fine.ocp, *fine.flow, &other);
  const int m = static_cast<int>(other.warm_start_constraint_multipliers.size());
  EXPECT_EQ(said.rfind("multipliers of " + std::to_string(r.num_constraints - path_rows) + "/" + std::to_string(m), 0), 0u) << said;
  ShootingTranscription tr(fine.ocp, *fine.flow, o.method, TranscriptionOptions{});
  std::map<std::string, double> before;
  for (int i = 0; i < r.num_constraints; ++i) before[r.constraint_names[static_cast<size_t>(i)]] = r.constraint_multipliers(i);
  for (int i = 0; i < m; ++i) {
    const std::string name = tr.constraint_name(i);
    if (name.rfind("path(", 0) == 0)
      EXPECT_EQ(other.warm_start_constraint_multipliers(i), 0.0) << name;
    else
      EXPECT_EQ(other.warm_start_constraint_multipliers(i), before.at(name)) << name;
  }
}

// Bryson-Denham bounds x <= l along the path and x(1) = 0 at the end: the path sample at T_f is
// implied by the terminal row (0 within (-inf, l]) and is not a second row with the same gradient.
// 3 arcs x 2 samples + the start = 7 samples, 6 rows. (Validation.BrysonDenham solves it so, to
// Bryson & Ho's optimum.)
TEST(Solver, PathSampleImpliedByATerminalRowIsNotARow) {
  auto p = examples::bryson_denham(1.0 / 9.0, 3, 3, 2, 10);
  ShootingTranscription tr(p.ocp, *p.flow, ShootingMethod::kMultiple, TranscriptionOptions{});
  std::vector<std::string> path;
  for (int i = 0; i < tr.num_constraints(); ++i)
    if (tr.constraint_name(i).rfind("path(", 0) == 0) path.push_back(tr.constraint_name(i));
  ASSERT_EQ(path.size(), 6u);
  EXPECT_EQ(path.front(), "path(x)@arc0.s0");
  EXPECT_EQ(path.back(), "path(x)@arc2.s0");  // arc2.s1, at T_f, is the terminal row's
  // Not implied: a terminal bound wider than the path's keeps the sample at T_f.
  p.ocp.boundary_constraints[0].upper = 1.0;
  ShootingTranscription wider(p.ocp, *p.flow, ShootingMethod::kMultiple, TranscriptionOptions{});
  EXPECT_EQ(wider.num_constraints(), tr.num_constraints() + 1);
}

// Ipopt's restoration phase asks the Hessian callback for the constraints' curvature alone
// (obj_factor 0, its own multipliers), and the dense quasi-Newton matrices then hand back their
// matrix without taking a pair. This exercises that path (a solve started in the restoration
// phase ends at the optimum of a cold start); it does not show the skipped pairs' benefit: on
// this small problem the solve also converged with them taken (checked by hand, 2026-12-21).
TEST(Solver, QuasiNewtonThroughTheRestorationPhase) {
  auto p = examples::brachistochrone(4, 4, 25);
  for (HessianApproximation h : {HessianApproximation::kDenseBfgs, HessianApproximation::kDenseSr1}) {
    SolverOptions o;
    o.method = ShootingMethod::kMultiple;
    o.hessian = h;
    const SolveResult cold = solve(p.ocp, *p.flow, o);
    ASSERT_TRUE(cold.success()) << cold.message;
    // Started in the restoration phase and kept there until the infeasibility has fallen 1000-fold
    // (Ipopt's default 0.9 leaves it after its first step, before a second Hessian is asked for):
    // 10 restoration iterations over the two runs, 6 of them after the matrix exists (counted by
    // hand with a temporary print, 2026-12-21).
    o.ipopt_string_options["start_with_resto"] = "yes";
    o.ipopt_numeric_options["required_infeasibility_reduction"] = 1e-3;
    const SolveResult resto = solve(p.ocp, *p.flow, o);
    ASSERT_TRUE(resto.success()) << resto.message;
    EXPECT_NEAR(resto.objective, cold.objective, 1e-6);
  }
}

TEST(Solver, ResultCarriesTrajectoriesAndCounts) {
  auto p = examples::brachistochrone(4, 4, 25);
  SolverOptions o;
  o.trajectory_samples_per_arc = 5;
  SolveResult r = solve(p.ocp, *p.flow, o);
  ASSERT_TRUE(r.success());
  const Trajectory& t = r.trajectory;
  ASSERT_EQ(t.time.size(), 4 * 5 + 1);
  EXPECT_EQ(t.states.rows(), 3);
  EXPECT_EQ(t.controls.rows(), 1);
  EXPECT_DOUBLE_EQ(t.time(0), 0.0);
  EXPECT_NEAR(t.time(t.time.size() - 1), r.final_time, 1e-14);
  EXPECT_NEAR(t.states(0, t.time.size() - 1), 2.0, 1e-7);  // reaches (2, 2)
  EXPECT_NEAR(t.states(1, t.time.size() - 1), 2.0, 1e-7);
  // Energy: v^2 = 2 g y along the whole solution (frictionless, from rest).
  for (int j = 0; j < t.time.size(); ++j)
    EXPECT_NEAR(t.states(2, j) * t.states(2, j), 2 * 9.81 * t.states(1, j), 1e-6);
  EXPECT_GT(r.flowmap_evaluations, r.function_evaluations);
  EXPECT_GT(r.jacobian_evaluations, 0);
  EXPECT_GT(r.wall_seconds.total, 0.0);
  EXPECT_EQ(r.num_gluing_constraints, 3 * 3);
  {
    // A longest sample interval (maneuver.csv's sample_interval_s): 5 samples per arc would be
    // T_f / 20 apart; 1/2.9 of that gives ceil(14.5) = 15 per arc, no two samples farther apart.
    SolverOptions dense = o;
    dense.trajectory_sample_interval = r.final_time / 20 / 2.9;
    const SolveResult d = solve(p.ocp, *p.flow, dense);
    ASSERT_TRUE(d.success());
    ASSERT_EQ(d.trajectory.time.size(), 4 * 15 + 1);
    for (int j = 1; j < d.trajectory.time.size(); ++j)
      EXPECT_LE(d.trajectory.time(j) - d.trajectory.time(j - 1), dense.trajectory_sample_interval * (1 + 1e-9));
    dense.trajectory_sample_interval = -1;
    EXPECT_THROW(solve(p.ocp, *p.flow, dense), std::invalid_argument);
  }
  // Stationarity at the returned point: zero at the optimum (Ipopt's tol 1e-8 on the scaled
  // NLP), and far from it after 3 iterations, where it names a variable.
  ASSERT_EQ(r.lagrangian_gradient.size(), r.num_variables);
  EXPECT_LT(r.dual_infeasibility, 1e-6);
  o.max_iterations = 3;
  const std::string log = ::testing::TempDir() + "dual_infeasibility_ipopt.out";
  o.ipopt_string_options["output_file"] = log;
  o.ipopt_integer_options["file_print_level"] = 5;
  const SolveResult early = solve(p.ocp, *p.flow, o);
  ASSERT_EQ(early.status, SolveStatus::kIterationLimit);
  EXPECT_GT(early.dual_infeasibility, 1e-3);
  EXPECT_FALSE(early.worst_dual_variable.empty());
  // It is Ipopt's own inf_du of the last iterate (printed to 3 digits), computed independently.
  std::ifstream in(log);
  std::string line;
  double inf_du = -1;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    int iter;
    double obj, inf_pr;
    if (f >> iter >> obj >> inf_pr >> inf_du && iter == 3) break;
    inf_du = -1;
  }
  ASSERT_GT(inf_du, 0) << "no iteration-3 line in " << log;
  EXPECT_NEAR(early.dual_infeasibility, inf_du, 5e-3 * inf_du);
}

}  // namespace
}  // namespace proprotor::optim

namespace proprotor::optim {
namespace {

// (1/T_f) int_0^{T_f} u_dot^T W u_dot dt for u = a tau = a t / T_f: u_dot = a / T_f, so the
// penalty is W a^2 / T_f^2. With the Bryson-Denham Lagrange term 1/2 int u^2 dt = a^2 T_f / 6
// (integrated exactly by RK4: the integrand is quadratic in t), J = W a^2 / T_f^2 + a^2 T_f / 6.
TEST(Objective, ControlRatePenaltyMatchesClosedForm) {
  const double a = 3.0, W = 2.0;
  for (double T : {1.0, 2.0}) {
    auto p = examples::bryson_denham(1.0 / 9.0, 3, 4, 2, 10);
    p.ocp.final_time.value = T;
    p.ocp.control_rate_weight = Eigen::MatrixXd::Constant(1, 1, W);
    for (ShootingMethod m : {ShootingMethod::kSingle, ShootingMethod::kMultiple}) {
      ShootingTranscription tr(p.ocp, *p.flow, m);
      InitialGuess g;
      g.control = [a](double tau) { return Eigen::VectorXd::Constant(1, a * tau); };
      double J;
      Eigen::VectorXd c;
      ASSERT_TRUE(tr.evaluate(tr.initial_point(g), &J, &c));
      EXPECT_NEAR(J, W * a * a / (T * T) + a * a * T / 6.0, 1e-12) << "T_f = " << T;
    }
  }
}

}  // namespace
}  // namespace proprotor::optim

namespace proprotor::optim {
namespace {

TEST(Solver, InfeasibleAndTimeLimitStatuses) {
  // Contradictory end conditions: x(T_f) = 2 and x(T_f) >= 3.
  auto p = examples::brachistochrone(4, 4, 25);
  p.ocp.boundary_constraints.push_back({"x", BoundaryPoint::kFinal, 3.0, kInfinity});
  SolverOptions io;
  io.max_iterations = 200;
  SolveResult r = solve(p.ocp, *p.flow, io);
  EXPECT_EQ(r.status, SolveStatus::kInfeasible) << to_string(r.status) << ": " << r.message;
  EXPECT_GT(r.constraint_violation, 1e-3);
  // A wall-time limit far below one iteration stops at the first callback.
  auto q = examples::brachistochrone(4, 4, 25);
  SolverOptions o;
  o.max_wall_time_in_seconds = 1e-9;
  r = solve(q.ocp, *q.flow, o);
  EXPECT_EQ(r.status, SolveStatus::kTimeLimit) << to_string(r.status) << ": " << r.message;
}

// A stop request (the CLI's Ctrl-C / SIGTERM flag) ends the solve at the next iteration with the
// status "interrupted" and its point, which warm-starts a solve to the same optimum as a cold one.
TEST(Solver, StopRequestEndsWithTheLastIterate) {
  auto p = examples::brachistochrone(4, 4, 25);
  std::atomic<bool> stop{true};
  SolverOptions o;
  o.stop_requested = &stop;
  const SolveResult r = solve(p.ocp, *p.flow, o);
  EXPECT_EQ(r.status, SolveStatus::kInterrupted) << to_string(r.status) << ": " << r.message;
  EXPECT_STREQ(to_string(r.status), "interrupted");
  EXPECT_EQ(r.iterations, 0);
  ASSERT_EQ(r.constraint_multipliers.size(), r.num_constraints);
  ASSERT_GT(r.trajectory.time.size(), 0);
  stop = false;
  SolverOptions w = o;
  carry_warm_start(r, p.ocp, *p.flow, &w);
  const SolveResult cont = solve(p.ocp, *p.flow, w, guess_from(r));
  ASSERT_TRUE(cont.success()) << cont.brief_report();
  EXPECT_NEAR(cont.objective, examples::brachistochrone_reference_time(2.0, 2.0, 9.81), 1e-3 * cont.objective);
}

}  // namespace
}  // namespace proprotor::optim

namespace proprotor::optim {
namespace {

// Solves on several threads at once (the H-V sweep's parallel chains). Ipopt 3.11's linear solver,
// MUMPS 4, is not thread-safe (coin-or/Ipopt#733: Ipopt guards it only since 3.14): without
// solve()'s lock two simultaneous solves corrupted the heap ("malloc(): corrupted top size", the
// XV-15 lower-branch sweep at parallel_chains 2, 2026-12-24). Many short solves make the
// simultaneous MUMPS calls frequent; each thread must reach the single-threaded optimum.
TEST(Solver, SimultaneousSolvesOnSeveralThreads) {
  const double reference = examples::brachistochrone_reference_time(2.0, 2.0, 9.81);
  constexpr int kThreads = 4, kSolvesPerThread = 6;
  std::vector<std::thread> threads;
  std::vector<std::vector<double>> objectives(kThreads);
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([t, &objectives] {
      for (int i = 0; i < kSolvesPerThread; ++i) {
        auto p = examples::brachistochrone(4, 4, 25);
        SolverOptions o;
        o.method = (i % 2 == 0) ? ShootingMethod::kMultiple : ShootingMethod::kSingleMultiple;
        o.derivatives.num_threads = 1;
        const SolveResult r = solve(p.ocp, *p.flow, o);
        objectives[static_cast<size_t>(t)].push_back(r.success() ? r.objective : -1.0);
      }
    });
  for (auto& th : threads) th.join();
  for (const auto& list : objectives)
    for (double J : list) EXPECT_NEAR(J, reference, 1e-3 * reference);
}

}  // namespace
}  // namespace proprotor::optim
