// Jacobians of every transcription against a central-difference reference of the whole NLP
// (re-integrating all arcs: a separate code path from the per-arc FD + chain rule).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "proprotor/optim/example_problems.h"
#include "proprotor/optim/rk4_flow_map.h"
#include "proprotor/optim/transcription.h"

namespace proprotor::optim {
namespace {

const ShootingMethod kMethods[] = {ShootingMethod::kSingle, ShootingMethod::kMultiple,
                                   ShootingMethod::kSingleMultiple};

// A point away from the guess (so no bound or symmetry makes derivatives trivially zero).
Eigen::VectorXd test_point(ShootingTranscription& tr) {
  Eigen::VectorXd z = tr.initial_point({});
  Eigen::VectorXd typ = tr.variable_typical();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-0.1, 0.1);
  for (int j = 0; j < z.size(); ++j) z(j) += d(rng) * typ(j);
  return z;
}

struct Reference {
  Eigen::MatrixXd jacobian;  // dense m x n
  Eigen::VectorXd gradient;
};

// Central differences of the complete NLP functions, step 1e-5 * typical: truncation error
// ~ h^2 |g'''| / 6 ~ 1e-11 and round-off ~ eps |g| / h ~ 1e-11 for O(1) functions.
Reference central_reference(ShootingTranscription& tr, const Eigen::VectorXd& z) {
  const int n = tr.num_variables(), m = tr.num_constraints();
  Reference ref{Eigen::MatrixXd(m, n), Eigen::VectorXd(n)};
  const Eigen::VectorXd typ = tr.variable_typical();
  for (int j = 0; j < n; ++j) {
    const double h = 1e-5 * typ(j);
    Eigen::VectorXd zp = z, zm = z, gp, gm;
    zp(j) += h;
    zm(j) -= h;
    double jp, jm;
    EXPECT_TRUE(tr.evaluate(zp, &jp, &gp)) << tr.message();
    EXPECT_TRUE(tr.evaluate(zm, &jm, &gm)) << tr.message();
    ref.jacobian.col(j) = (gp - gm) / (zp(j) - zm(j));
    ref.gradient(j) = (jp - jm) / (zp(j) - zm(j));
  }
  return ref;
}

Eigen::MatrixXd dense(const ShootingTranscription& tr, const Eigen::VectorXd& values) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(tr.num_constraints(), tr.num_variables());
  for (int k = 0; k < tr.num_jacobian_nonzeros(); ++k)
    d(tr.jacobian_rows()[k], tr.jacobian_cols()[k]) += values(k);
  return d;
}

void check_against_reference(ShootingMethod method, FiniteDifference scheme, double tolerance,
                             int arcs = 4, int knots = 3, std::vector<double> grid = {},
                             bool terminal_means = false) {
  auto p = examples::coupled_test_problem(arcs, knots);
  p.ocp.arc_boundaries = grid;
  if (terminal_means) {  // a mean over the last 0.1 of tau of a fast state and of an output
    p.ocp.boundary_constraints.push_back({"a", BoundaryPoint::kFinal, -1.0, 1.0, 0.0, 8, 0.1});
    p.ocp.boundary_constraints.push_back({"load", BoundaryPoint::kFinal, -1.0, 1.0, 0.0, 5, 0.07});
  }
  TranscriptionOptions opt;
  opt.scheme = scheme;
  opt.num_threads = 2;
  ShootingTranscription tr(p.ocp, *p.flow, method, opt);
  const Eigen::VectorXd z = test_point(tr);
  Eigen::VectorXd grad, values;
  ASSERT_TRUE(tr.jacobian(z, &grad, &values)) << tr.message();
  const Eigen::MatrixXd J = dense(tr, values);
  const Reference ref = central_reference(tr, z);
  // Structure: the reference has no nonzero outside the declared sparsity. Outside it the
  // perturbed and unperturbed integrations are identical, so the difference is exactly 0.
  Eigen::MatrixXi in_structure = Eigen::MatrixXi::Zero(J.rows(), J.cols());
  for (int k = 0; k < tr.num_jacobian_nonzeros(); ++k)
    in_structure(tr.jacobian_rows()[k], tr.jacobian_cols()[k]) = 1;
  double worst = 0;
  for (int i = 0; i < J.rows(); ++i) {
    const double row_scale = 1.0 + ref.jacobian.row(i).cwiseAbs().maxCoeff();
    for (int j = 0; j < J.cols(); ++j) {
      if (!in_structure(i, j)) {
        EXPECT_EQ(ref.jacobian(i, j), 0.0)
            << to_string(method) << ": " << tr.constraint_name(i) << " depends on "
            << tr.variable_name(j) << " outside the declared structure";
      }
      const double err = std::abs(J(i, j) - ref.jacobian(i, j)) / row_scale;
      worst = std::max(worst, err);
      EXPECT_LT(err, tolerance) << to_string(method) << ": d " << tr.constraint_name(i) << " / d "
                                << tr.variable_name(j) << " = " << J(i, j) << " vs reference "
                                << ref.jacobian(i, j);
    }
  }
  const double gscale = 1.0 + ref.gradient.cwiseAbs().maxCoeff();
  const double gerr = (grad - ref.gradient).cwiseAbs().maxCoeff() / gscale;
  EXPECT_LT(gerr, tolerance) << to_string(method) << " objective gradient";
  std::printf("[jacobian %s %s] n = %d, m = %d, nnz = %d, max rel. error %.2e (gradient %.2e)\n",
              to_string(method), scheme == FiniteDifference::kForward ? "forward" : "central",
              tr.num_variables(), tr.num_constraints(), tr.num_jacobian_nonzeros(), worst, gerr);
}

// Forward differences with h = sqrt(eps) max(|v|, typical): error ~ h |f''| / 2 + eps |f| / h,
// about 1e-8 for O(1) curvature; 1e-6 leaves room for curvature up to ~100 (the fast oscillator
// with omega = 12 rad/s has second derivatives of that order).
TEST(Jacobian, ForwardDifferencesMatchCentralReference) {
  for (ShootingMethod m : kMethods) check_against_reference(m, FiniteDifference::kForward, 1e-6);
}

// Central differences, h = cbrt(eps) max(|v|, typical): error ~ h^2 |f'''| / 6 ~ 1e-11 |f'''|.
TEST(Jacobian, CentralDifferencesMatchCentralReference) {
  for (ShootingMethod m : kMethods) check_against_reference(m, FiniteDifference::kCentral, 1e-8);
}

// Grid variants: non-uniform arcs, a single arc (all methods are then single shooting), and
// 2-knot (piecewise-linear) controls.
TEST(Jacobian, GridVariants) {
  for (ShootingMethod m : kMethods) {
    check_against_reference(m, FiniteDifference::kForward, 1e-6, 4, 3, {0.0, 0.1, 0.5, 0.6, 1.0});
    check_against_reference(m, FiniteDifference::kForward, 1e-6, 1, 5);
    check_against_reference(m, FiniteDifference::kForward, 1e-6, 5, 2);
  }
}

// Terminal means (BoundaryConstraint::mean_samples) are rows of several samples of the last arc.
TEST(Jacobian, TerminalMeans) {
  for (ShootingMethod m : kMethods) check_against_reference(m, FiniteDifference::kForward, 1e-6, 4, 3, {}, true);
}

// Known answer of a terminal mean: y' = u + A w cos(w t), y(0) = 0, u = c constant, T_f = 1, so
// y(t) = c t + A sin(w t). Eight samples over one period w_tau = 2 pi / w ending at T_f cancel the
// sine exactly: mean = c (1 - w_tau 7/16), while the point value y(1) keeps A sin(w).
TEST(TerminalMean, CancelsAnOscillationOverOnePeriod) {
  const double A = 0.3, w = 61.0, c = 0.7;  // sin(61) = -0.97: the point value is well off the mean
  OptimalControlProblem o;
  o.states = {StateSpec{"y", -kInfinity, kInfinity, TimeScale::kSlow, 0.0}};
  o.controls = {ControlSpec{"u", -2.0, 2.0, c, 1.0}};
  o.final_time = FinalTimeSpec{false, 1.0};
  o.num_arcs = 2;
  o.knots_per_arc = 2;
  const double window = 2 * M_PI / w;
  o.boundary_constraints = {{"y", BoundaryPoint::kFinal, -10.0, 10.0, 0.0, 8, window},
                            {"y", BoundaryPoint::kFinal, -10.0, 10.0}};
  Rk4FlowMap flow({"y"}, {"u"}, {},
                  [=](double t, const Eigen::VectorXd&, const Eigen::VectorXd& u, const Eigen::VectorXd&,
                      Eigen::VectorXd& dx) { dx(0) = u(0) + A * w * std::cos(w * t); },
                  nullptr, 2000);
  for (ShootingMethod m : kMethods) {
    ShootingTranscription tr(o, flow, m, TranscriptionOptions{});
    const Eigen::VectorXd z = tr.initial_point({});  // every knot at the guess c
    Eigen::VectorXd g;
    double J;
    ASSERT_TRUE(tr.evaluate(z, &J, &g)) << tr.message();
    int mean_row = -1, point_row = -1;  // names are made unique: the second is "final(y)#2"
    for (int i = 0; i < tr.num_constraints(); ++i) {
      if (tr.constraint_name(i) == "final(y)") mean_row = i;
      if (tr.constraint_name(i) == "final(y)#2") point_row = i;
    }
    ASSERT_GE(mean_row, 0);
    ASSERT_GE(point_row, 0);
    // RK4 at h = 2.5e-4 s: error ~ (w h)^4 A / 120 per unit time, ~1e-9.
    EXPECT_NEAR(g(mean_row), c * (1 - window * 7.0 / 16.0), 1e-8) << to_string(m);
    EXPECT_NEAR(g(point_row), c + A * std::sin(w), 1e-8) << to_string(m);
    EXPECT_GT(std::abs(A * std::sin(w)), 0.1);  // the point value does see the oscillation
  }
}

TEST(Jacobian, BitIdenticalForAnyThreadCount) {
  for (ShootingMethod m : kMethods) {
    Eigen::VectorXd first_values, first_grad;
    for (int threads : {1, 2, 3, 5}) {
      auto p = examples::coupled_test_problem(5, 3);
      TranscriptionOptions opt;
      opt.num_threads = threads;
      ShootingTranscription tr(p.ocp, *p.flow, m, opt);
      const Eigen::VectorXd z = test_point(tr);
      Eigen::VectorXd grad, values;
      ASSERT_TRUE(tr.jacobian(z, &grad, &values));
      if (threads == 1) {
        first_values = values;
        first_grad = grad;
      } else {
        EXPECT_TRUE((values.array() == first_values.array()).all())
            << to_string(m) << " with " << threads << " threads";
        EXPECT_TRUE((grad.array() == first_grad.array()).all())
            << to_string(m) << " with " << threads << " threads";
      }
    }
  }
}

TEST(Jacobian, StructureReflectsCoupling) {
  const int arcs = 6;
  auto p = examples::coupled_test_problem(arcs, 3);
  ShootingTranscription dss(p.ocp, *p.flow, ShootingMethod::kSingle);
  ShootingTranscription dms(p.ocp, *p.flow, ShootingMethod::kMultiple);
  ShootingTranscription dsms(p.ocp, *p.flow, ShootingMethod::kSingleMultiple);
  const int nx = 4, n_slow = 2;
  EXPECT_EQ(dss.num_gluing_constraints(), 0);
  EXPECT_EQ(dms.num_gluing_constraints(), (arcs - 1) * nx);
  EXPECT_EQ(dsms.num_gluing_constraints(), (arcs - 1) * n_slow);
  EXPECT_EQ(dms.num_variables() - dss.num_variables(), (arcs - 1) * nx);
  EXPECT_EQ(dsms.num_variables() - dss.num_variables(), (arcs - 1) * n_slow);
  // DMS rows touch only their own arc's variables: the density of its Jacobian falls with the
  // number of arcs, unlike DSS, whose last-arc rows depend on every control knot.
  const double density_dms = double(dms.num_jacobian_nonzeros()) /
                             (double(dms.num_constraints()) * dms.num_variables());
  const double density_dss = double(dss.num_jacobian_nonzeros()) /
                             (double(dss.num_constraints()) * dss.num_variables());
  std::printf("[structure] nnz dss %d, dms %d, dsms %d; density dss %.3f dms %.3f\n",
              dss.num_jacobian_nonzeros(), dms.num_jacobian_nonzeros(),
              dsms.num_jacobian_nonzeros(), density_dss, density_dms);
  EXPECT_LT(density_dms, 0.5 * density_dss);
}

}  // namespace
}  // namespace proprotor::optim

namespace proprotor::optim {
namespace {

// Neglecting carried-state sensitivities changes nothing for DMS (nothing is carried past arc 0)
// and, for DSMS, drops exactly the entries that come through the fast states: entries of the
// first arc and of the gluing rows' own-arc dependence on its local knots stay identical.
TEST(Jacobian, NeglectedCarriedSensitivities) {
  auto p = examples::coupled_test_problem(4, 3);
  TranscriptionOptions exact_opt, approx_opt;
  approx_opt.neglect_carried_sensitivities = true;
  {
    ShootingTranscription exact(p.ocp, *p.flow, ShootingMethod::kMultiple, exact_opt);
    ShootingTranscription approx(p.ocp, *p.flow, ShootingMethod::kMultiple, approx_opt);
    const Eigen::VectorXd z = test_point(exact);
    Eigen::VectorXd g1, v1, g2, v2;
    ASSERT_TRUE(exact.jacobian(z, &g1, &v1));
    ASSERT_TRUE(approx.jacobian(z, &g2, &v2));
    EXPECT_TRUE((v1.array() == v2.array()).all());
  }
  ShootingTranscription exact(p.ocp, *p.flow, ShootingMethod::kSingleMultiple, exact_opt);
  ShootingTranscription approx(p.ocp, *p.flow, ShootingMethod::kSingleMultiple, approx_opt);
  const Eigen::VectorXd z = test_point(exact);
  Eigen::VectorXd g1, v1, g2, v2;
  ASSERT_TRUE(exact.jacobian(z, &g1, &v1));
  ASSERT_TRUE(approx.jacobian(z, &g2, &v2));
  int differing = 0;
  for (int k = 0; k < v1.size(); ++k) {
    const std::string row = exact.constraint_name(exact.jacobian_rows()[k]);
    if (row.rfind("glue[1].", 0) == 0) {
      EXPECT_EQ(v1(k), v2(k)) << row;  // arc 0: nothing carried
    }
    if (v1(k) != v2(k)) ++differing;
  }
  EXPECT_GT(differing, 0);
  EXPECT_LT(approx.counters().flowmap_evaluations, exact.counters().flowmap_evaluations);
}

}  // namespace
}  // namespace proprotor::optim

namespace proprotor::optim {
namespace {

// The Lagrangian by arc (for the block-wise BFGS): the objective gradient's arc shares add up to
// the gradient (its linear T_f weight aside), every variable belongs to some arc, and for DMS,
// whose arcs read only their own variables, each arc's share and each of its rows' Jacobian
// entries stay within arc_variables() (and, for a gluing row, its own node variable).
TEST(Jacobian, LagrangianBlocksByArc) {
  const int arcs = 4;
  auto p = examples::coupled_test_problem(arcs, 3);
  for (ShootingMethod method : kMethods) {
    ShootingTranscription tr(p.ocp, *p.flow, method);
    const Eigen::VectorXd z = test_point(tr);
    Eigen::VectorXd g, v;
    Eigen::MatrixXd by_arc;
    ASSERT_TRUE(tr.jacobian(z, &g, &v, &by_arc));
    ASSERT_EQ(by_arc.rows(), tr.num_variables());
    ASSERT_EQ(by_arc.cols(), arcs);
    Eigen::VectorXd linear = Eigen::VectorXd::Zero(tr.num_variables());
    for (int j = 0; j < tr.num_variables(); ++j)
      if (tr.variable_name(j) == "final_time") linear(j) = p.ocp.final_time_weight;
    EXPECT_LT((by_arc.rowwise().sum() + linear - g).norm(), 1e-12 * g.norm()) << to_string(method);
    const std::vector<std::vector<int>> own = tr.arc_variables();
    ASSERT_EQ(static_cast<int>(own.size()), arcs);
    std::vector<int> covered(static_cast<size_t>(tr.num_variables()), 0);
    for (const auto& a : own)
      for (int j : a) ++covered[static_cast<size_t>(j)];
    for (int j = 0; j < tr.num_variables(); ++j) EXPECT_GT(covered[static_cast<size_t>(j)], 0) << tr.variable_name(j);
    const std::vector<int> row_arc = tr.constraint_arc();
    ASSERT_EQ(static_cast<int>(row_arc.size()), tr.num_constraints());
    for (int a : row_arc) EXPECT_TRUE(a >= -1 && a < arcs);
    if (method != ShootingMethod::kMultiple) continue;
    auto is_own = [&](int k, int j) { return std::binary_search(own[k].begin(), own[k].end(), j); };
    for (int k = 0; k < arcs; ++k)
      for (int j = 0; j < tr.num_variables(); ++j)
        if (by_arc(j, k) != 0.0) {
          EXPECT_TRUE(is_own(k, j)) << "arc " << k << ", " << tr.variable_name(j);
        }
    for (Eigen::Index e = 0; e < v.size(); ++e) {
      const int r = tr.jacobian_rows()[static_cast<size_t>(e)], j = tr.jacobian_cols()[static_cast<size_t>(e)];
      const int k = row_arc[static_cast<size_t>(r)];
      const std::string row = tr.constraint_name(r);
      if (k < 0 || v(e) == 0.0) continue;
      // A gluing row glue[i] reads its own node variable node[i] (linearly), outside arc i-1's block.
      auto bracket = [](const std::string& name) { return name.substr(name.find('['), name.find(']') - name.find('[') + 1); };
      const std::string var = tr.variable_name(j);
      const bool own_node = row.rfind("glue[", 0) == 0 && var.rfind("node[", 0) == 0 && bracket(row) == bracket(var);
      EXPECT_TRUE(is_own(k, j) || own_node) << row << " reads " << tr.variable_name(j);
    }
  }
}

}  // namespace
}  // namespace proprotor::optim

namespace proprotor::optim {
namespace {

// A flow map that fails on arcs longer or shorter than limits, as a vehicle model fails past a
// table's edge or blows up: at a point just below the upper limit every step up in T_f fails.
class FailsOutsideDurations final : public FlowMap {
 public:
  FailsOutsideDurations(const FlowMap& inner, double min_duration_s, double max_duration_s)
      : inner_(inner.clone()), min_duration_s_(min_duration_s), max_duration_s_(max_duration_s) {}
  std::vector<std::string> state_names() const override { return inner_->state_names(); }
  std::vector<std::string> control_names() const override { return inner_->control_names(); }
  std::vector<std::string> output_names() const override { return inner_->output_names(); }
  FlowStatus integrate_arc(const Eigen::VectorXd& x, const ArcControl& u, const ArcRequest& r,
                           ArcSolution* s) override {
    const double d = r.t_end - r.t_start;
    if (d > max_duration_s_) return FlowStatus::failure("arc too long");
    if (d < min_duration_s_) return FlowStatus::failure("arc too short");
    return inner_->integrate_arc(x, u, r, s);
  }
  std::unique_ptr<FlowMap> clone() const override {
    return std::make_unique<FailsOutsideDurations>(*inner_, min_duration_s_, max_duration_s_);
  }

 private:
  std::unique_ptr<FlowMap> inner_;
  double min_duration_s_, max_duration_s_;
};

// Where the step up fails, the difference is taken from below. Against the central reference of the
// model that does not fail: with forward differences the backward one has the forward one's error
// (h |f''| / 2, h = sqrt(eps) T_f; 1e-6 as in ForwardDifferencesMatchCentralReference); with
// central differences the one side left gives a one-sided difference with the central step
// (h = cbrt(eps) T_f = 1.2e-5 s here), whose error h |f''| / 2 is 1e-3 for the curvature
// (|f''| <= ~130) that 1e-6 allows the forward step. Only the T_f column may differ from the
// Jacobian of the model that does not fail. Where both sides fail the evaluation fails with both
// reasons.
TEST(Jacobian, StepsTheOtherWayWhereTheFlowMapFailsAbove) {
  const int arcs = 4;  // uniform grid: every arc lasts T_f / 4
  auto p = examples::coupled_test_problem(arcs, 3);
  for (FiniteDifference scheme : {FiniteDifference::kForward, FiniteDifference::kCentral}) {
    const double tolerance = scheme == FiniteDifference::kForward ? 1e-6 : 1e-3;
    for (ShootingMethod method : kMethods) {
      TranscriptionOptions opt;
      opt.scheme = scheme;
      opt.num_threads = 2;
      ShootingTranscription good(p.ocp, *p.flow, method, opt);
      const Eigen::VectorXd z = test_point(good);
      int it = -1;
      for (int j = 0; j < good.num_variables(); ++j)
        if (good.variable_name(j) == "final_time") it = j;
      ASSERT_GE(it, 0);
      const double arc_s = z(it) / arcs;
      FailsOutsideDurations edge(*p.flow, 0.0, arc_s * (1 + 1e-12));
      ShootingTranscription bad(p.ocp, edge, method, opt);
      Eigen::VectorXd g1, v1, g2, v2;
      ASSERT_TRUE(good.jacobian(z, &g1, &v1)) << good.message();
      ASSERT_TRUE(bad.jacobian(z, &g2, &v2)) << to_string(method) << ": " << bad.message();
      EXPECT_GT(bad.counters().flowmap_failures, 0);
      EXPECT_EQ(bad.counters().flowmap_failures_recovered, bad.counters().flowmap_failures);
      const Reference ref = central_reference(good, z);
      const Eigen::MatrixXd J1 = dense(good, v1), J2 = dense(bad, v2);
      double worst = 0;
      for (int i = 0; i < J1.rows(); ++i) {
        const double err = std::abs(J2(i, it) - ref.jacobian(i, it)) /
                           (1.0 + ref.jacobian.row(i).cwiseAbs().maxCoeff());
        worst = std::max(worst, err);
        EXPECT_LT(err, tolerance) << to_string(method) << ": d " << good.constraint_name(i)
                                  << " / d final_time";
        for (int j = 0; j < J1.cols(); ++j) {
          if (j == it) continue;
          EXPECT_EQ(J2(i, j), J1(i, j)) << good.constraint_name(i) << ", " << good.variable_name(j);
        }
      }
      EXPECT_LT(std::abs(g2(it) - ref.gradient(it)) / (1.0 + ref.gradient.cwiseAbs().maxCoeff()),
                tolerance);
      std::printf("[one-sided T_f %s %s] max rel. error %.2e\n", to_string(method),
                  scheme == FiniteDifference::kForward ? "forward" : "central", worst);
      // Both sides fail: a flow map that integrates only arcs of the point's own length.
      FailsOutsideDurations tight(*p.flow, arc_s * (1 - 1e-12), arc_s * (1 + 1e-12));
      ShootingTranscription none(p.ocp, tight, method, opt);
      EXPECT_FALSE(none.jacobian(z, &g2, &v2));
      EXPECT_NE(none.message().find("arc too long; stepped the other way: arc 0: arc too short"),
                std::string::npos)
          << none.message();
    }
  }
}

}  // namespace
}  // namespace proprotor::optim
