// Dense damped BFGS (bfgs.h): the secant condition, Powell's damping, and solves with it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "proprotor/optim/bfgs.h"
#include "proprotor/optim/example_problems.h"
#include "proprotor/optim/solver.h"

namespace proprotor::optim {
namespace {

// Undamped update: B+ s = y exactly (the secant equation, Nocedal & Wright eq. 6.6), B+ stays
// symmetric positive definite, and on a quadratic with Hessian A the pairs s_i, y_i = A s_i of n
// A-conjugate steps reproduce A (the hereditary property of the Broyden class on quadratics,
// which exact line searches provide: N&W sec. 6.4, Dennis & More 1977).
TEST(DampedBfgs, SecantConditionAndQuadraticRecovery) {
  // A = D At D with a well-conditioned At (eigenvalues 2.3-3.6) in the scaled variables
  // d .* z: the identity start (rescaled by y'y/s'y) is then within the damping threshold.
  Eigen::MatrixXd At(3, 3);
  At << 3, 0.5, 0, 0.5, 3, 0.3, 0, 0.3, 2.5;
  const Eigen::VectorXd scale = (Eigen::VectorXd(3) << 1.0, 10.0, 0.1).finished();
  const Eigen::MatrixXd A = scale.asDiagonal() * At * scale.asDiagonal();
  DampedBfgs b(scale);
  // A-conjugate steps: Gram-Schmidt of the unit vectors in the A inner product.
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(3, 3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < i; ++j)
      S.col(i) -= (S.col(j).dot(A * S.col(i)) / S.col(j).dot(A * S.col(j))) * S.col(j);
  for (int i = 0; i < 3; ++i) {
    const Eigen::VectorXd s = S.col(i), y = A * s;
    ASSERT_TRUE(b.Update(s, y));
    const Eigen::MatrixXd H = b.Hessian();
    EXPECT_LT((H * s - y).norm(), 1e-12 * y.norm()) << "secant condition after update " << i;
    EXPECT_LT((H - H.transpose()).norm(), 1e-12 * H.norm());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues().minCoeff(), 0.0);
  }
  EXPECT_LT((b.Hessian() - A).norm(), 1e-10 * A.norm());
  EXPECT_EQ(b.updates(), 3);
  EXPECT_EQ(b.damped_updates(), 0);
}

// Negative curvature along s (s'y < 0, a nonconvex Lagrangian): Powell's damping replaces y by r
// with s'r = 0.2 s'Bs (N&W procedure 18.2), B+ s = r, and B+ stays positive definite; a zero step
// is ignored.
TEST(DampedBfgs, DampingKeepsPositiveDefiniteOnNegativeCurvature) {
  DampedBfgs b(Eigen::VectorXd::Ones(2));
  ASSERT_TRUE(b.Update(Eigen::Vector2d(1, 0), Eigen::Vector2d(2, 0)));  // B = 2 I after this
  const Eigen::Vector2d s(0, 1), y(0, -1);
  ASSERT_TRUE(b.Update(s, y));
  EXPECT_EQ(b.damped_updates(), 1);
  const Eigen::MatrixXd H = b.Hessian();
  EXPECT_NEAR(s.dot(H * s), 0.2 * 2.0, 1e-12);  // B+ s = r, s'r = 0.2 s'B s with s'Bs = 2
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues().minCoeff(), 0.0);
  EXPECT_FALSE(b.Update(Eigen::Vector2d::Zero(), Eigen::Vector2d(1, 1)));
  EXPECT_THROW(DampedBfgs(Eigen::Vector2d(1, 0)), std::invalid_argument);
}

// A warm start from a previous matrix: Hessian() returns it unchanged, the first pair updates it
// without the identity's y'y/s'y rescaling (so B+ s = y still holds), and a mis-sized, non-finite
// or indefinite start is rejected.
TEST(DampedBfgs, WarmStartKeepsTheGivenMatrix) {
  const Eigen::VectorXd scale = (Eigen::VectorXd(2) << 2.0, 0.5).finished();
  Eigen::MatrixXd H0(2, 2);
  H0 << 4.0, 0.3, 0.3, 0.2;
  DampedBfgs b(scale, H0);
  EXPECT_LT((b.Hessian() - H0).norm(), 1e-14 * H0.norm());
  const Eigen::Vector2d s(0.1, -0.2), y(0.5, -0.1);
  ASSERT_TRUE(b.Update(s, y));
  EXPECT_LT((b.Hessian() * s - y).norm(), 1e-12 * y.norm());
  EXPECT_EQ(b.updates(), 1);
  EXPECT_THROW(DampedBfgs(scale, Eigen::MatrixXd::Identity(3, 3)), std::invalid_argument);
  EXPECT_THROW(DampedBfgs(scale, -H0), std::invalid_argument);
  Eigen::MatrixXd bad = H0;
  bad(0, 1) = std::nan("");
  EXPECT_THROW(DampedBfgs(scale, bad), std::invalid_argument);
}

// SR1 on an indefinite quadratic (eigenvalues of both signs, as a Lagrangian's away from a
// minimum): any n linearly independent steps, not conjugate ones, reproduce the Hessian exactly
// (Nocedal & Wright theorem 6.1), each pair satisfies B+ s = y, and the matrix is not forced
// positive definite; a pair with r's = 0 is skipped.
TEST(DenseSr1, RecoversAnIndefiniteQuadraticFromAnyIndependentSteps) {
  Eigen::MatrixXd At(3, 3);
  At << 2.0, 0.7, 0.1, 0.7, -1.5, 0.4, 0.1, 0.4, 0.8;
  const Eigen::VectorXd scale = (Eigen::VectorXd(3) << 1.0, 10.0, 0.1).finished();
  const Eigen::MatrixXd A = scale.asDiagonal() * At * scale.asDiagonal();
  ASSERT_LT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues().minCoeff(), 0.0);
  DenseSr1 b(scale);
  Eigen::MatrixXd S(3, 3);  // independent, not A-conjugate
  S << 1.0, 0.3, -0.2, 0.05, 0.1, 0.08, 0.0, 2.0, 5.0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::VectorXd s = S.col(i), y = A * s;
    ASSERT_TRUE(b.Update(s, y)) << i;
    const Eigen::MatrixXd H = b.Hessian();
    for (int j = 0; j <= i; ++j)  // hereditary: every earlier pair still holds
      EXPECT_LT((H * S.col(j) - A * S.col(j)).norm(), 1e-10 * (A * S.col(j)).norm()) << i << " " << j;
    EXPECT_LT((H - H.transpose()).norm(), 1e-12 * H.norm());
  }
  EXPECT_LT((b.Hessian() - A).norm(), 1e-10 * A.norm());
  EXPECT_EQ(b.updates(), 3);
  // r = y - B s orthogonal to s (B = I, s = e0, y = e0 + e1): r's = 0, the pair is skipped.
  DenseSr1 k(Eigen::VectorXd::Ones(2), Eigen::MatrixXd::Identity(2, 2));
  EXPECT_FALSE(k.Update(Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1)));
  EXPECT_EQ(k.skipped_updates(), 1);
  EXPECT_EQ(k.Hessian(), Eigen::MatrixXd::Identity(2, 2));
  // A damped BFGS given the same steps stays positive definite and so cannot be A.
  DampedBfgs d(scale);
  for (int i = 0; i < 3; ++i) d.Update(S.col(i), A * S.col(i));
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(d.Hessian()).eigenvalues().minCoeff(), 0.0);
  // A warm start may be indefinite; a mis-sized or non-finite one is rejected.
  DenseSr1 w(scale, A);
  EXPECT_LT((w.Hessian() - A).norm(), 1e-12 * A.norm());
  EXPECT_THROW(DenseSr1(scale, Eigen::MatrixXd::Identity(2, 2)), std::invalid_argument);
  Eigen::MatrixXd bad = A;
  bad(0, 1) = std::nan("");
  EXPECT_THROW(DenseSr1(scale, bad), std::invalid_argument);
}

// Block-wise BFGS on a partially separable quadratic f = f_1(z0, z1) + f_2(z1, z2) (the blocks
// overlap in z1, as arcs overlap in T_f): each block takes its own pair per step; with the exact
// element gradient changes y_b = A_b s_b every block satisfies its secant equation, the assembled
// matrix is the sum of the blocks, symmetric positive definite, and after two A_b-conjugate steps
// per block it is the true Hessian A_1 + A_2 (embedded), which one dense BFGS with the same two
// steps cannot be (it would need three). A block with a variable twice is rejected.
TEST(BlockBfgs, PartiallySeparableQuadraticIsRecoveredFromFewerSteps) {
  Eigen::Matrix2d A1, A2;
  A1 << 3.0, 0.4, 0.4, 2.0;
  A2 << 2.5, -0.3, -0.3, 4.0;
  const std::vector<std::vector<int>> blocks = {{0, 1}, {1, 2}};
  const Eigen::Vector3d scale(1.0, 1.0, 1.0);
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  A.block<2, 2>(0, 0) += A1;
  A.block<2, 2>(1, 1) += A2;
  BlockBfgs b(scale, blocks);
  // Two steps whose parts are conjugate for each block: e0 and e2 along the block ends, then a
  // step that is A_b-conjugate to them in both blocks (solved for below).
  const Eigen::Vector3d s1(1.0, 0.0, 1.0);
  // Block 1 sees (1, 0), block 2 sees (0, 1); a step (a, 1, c) is A_1-conjugate to (1, 0) when
  // 3a + 0.4 = 0 and A_2-conjugate to (0, 1) when -0.3 + 4c = 0.
  const Eigen::Vector3d s2(-0.4 / 3.0, 1.0, 0.3 / 4.0);
  DampedBfgs dense(scale);
  for (const Eigen::Vector3d& s : {s1, s2}) {
    const Eigen::Vector2d p1(s(0), s(1)), p2(s(1), s(2));
    ASSERT_EQ(b.Update(s, {A1 * p1, A2 * p2}), 2);
    ASSERT_TRUE(dense.Update(s, A * s));
  }
  const Eigen::MatrixXd H = b.Hessian();
  EXPECT_LT((H - A).norm(), 1e-10 * A.norm());
  EXPECT_LT((H - H.transpose()).norm(), 1e-14);
  EXPECT_GT((dense.Hessian() - A).norm(), 1e-3 * A.norm());  // one dense pair per step is not enough
  EXPECT_THROW(BlockBfgs(scale, {{0, 0}}), std::invalid_argument);
  EXPECT_THROW(BlockBfgs(scale, {{0, 3}}), std::invalid_argument);
  EXPECT_THROW(b.Update(s1, {A1 * Eigen::Vector2d(1, 0)}), std::invalid_argument);
}

// The validation problems of test_validation.cpp solved with the dense BFGS Hessian reach the
// same known optima (Bryson & Ho sec. 3.11; the cycloid), by every method, and so does the dense SR1; so does the block-wise
// BFGS (one block per arc) by DMS and DSMS. It is refused for DSS, where every coupling between
// arcs runs through the carried states and would be outside the blocks.
TEST(DampedBfgs, SolvesTheValidationProblemsByEveryMethod) {
  for (ShootingMethod m : {ShootingMethod::kSingle, ShootingMethod::kMultiple, ShootingMethod::kSingleMultiple}) {
    SolverOptions o;
    o.method = m;
    o.derivatives.num_threads = 2;
    o.max_iterations = 300;
    o.hessian = HessianApproximation::kDenseBfgs;
    const double l = 1.0 / 9.0, bd_reference = 4.0 / (9.0 * l);
    auto bd = examples::bryson_denham(l, 6, 4, 8, 20);
    const SolveResult r = solve(bd.ocp, *bd.flow, o);
    ASSERT_TRUE(r.success()) << r.brief_report();
    EXPECT_NEAR(r.objective, bd_reference, 1e-3 * bd_reference) << to_string(m);
    auto br = examples::brachistochrone(4, 4, 25);
    const double br_reference = examples::brachistochrone_reference_time(2.0, 2.0, 9.81);
    const SolveResult q = solve(br.ocp, *br.flow, o);
    ASSERT_TRUE(q.success()) << q.brief_report();
    EXPECT_NEAR(q.objective, br_reference, 1e-3 * br_reference) << to_string(m);
    o.hessian = HessianApproximation::kDenseSr1;
    const SolveResult bd_sr1 = solve(bd.ocp, *bd.flow, o), br_sr1 = solve(br.ocp, *br.flow, o);
    ASSERT_TRUE(bd_sr1.success()) << bd_sr1.brief_report();
    EXPECT_NEAR(bd_sr1.objective, bd_reference, 1e-3 * bd_reference) << to_string(m);
    ASSERT_TRUE(br_sr1.success()) << br_sr1.brief_report();
    EXPECT_NEAR(br_sr1.objective, br_reference, 1e-3 * br_reference) << to_string(m);
    std::printf("[dense sr1] %s: bryson-denham %d iterations, brachistochrone %d\n", to_string(m), bd_sr1.iterations,
                br_sr1.iterations);
    o.hessian = HessianApproximation::kBlockBfgs;
    if (m == ShootingMethod::kSingle) {  // every coupling runs through the carried states
      EXPECT_THROW(solve(br.ocp, *br.flow, o), std::invalid_argument);
      continue;
    }
    const SolveResult br_block = solve(br.ocp, *br.flow, o), bd_block = solve(bd.ocp, *bd.flow, o);
    ASSERT_TRUE(bd_block.success()) << bd_block.brief_report();
    EXPECT_NEAR(bd_block.objective, bd_reference, 1e-3 * bd_reference) << to_string(m);
    ASSERT_TRUE(br_block.success()) << br_block.brief_report();
    EXPECT_NEAR(br_block.objective, br_reference, 1e-3 * br_reference) << to_string(m);
    o.hessian = HessianApproximation::kLimitedMemory;
    const SolveResult lr = solve(bd.ocp, *bd.flow, o), lq = solve(br.ocp, *br.flow, o);
    std::printf("[dense bfgs] %s: bryson-denham %d iterations (block %d, L-BFGS %d), brachistochrone %d (block %d, "
                "L-BFGS %d)\n",
                to_string(m), r.iterations, bd_block.iterations, lr.iterations, q.iterations, br_block.iterations,
                lq.iterations);
  }
}

}  // namespace
}  // namespace proprotor::optim
