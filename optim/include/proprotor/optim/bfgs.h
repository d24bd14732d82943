#pragma once
/// @file Dense quasi-Newton approximations of a Lagrangian Hessian, kept in scaled variables:
/// damped BFGS and SR1.
///
/// Used by solve() when SolverOptions::hessian is kDenseBfgs or kDenseSr1: the matrix is handed to Ipopt as
/// its "exact" Hessian. Unlike Ipopt's limited-memory BFGS, which rebuilds its matrix every
/// iteration from the last few (s, y) pairs on top of a fresh multiple of the identity, this one
/// accumulates every pair (Nocedal & Wright, "Numerical Optimization", 2nd ed., sec. 6.1), and
/// Powell's damping (N&W procedure 18.2) keeps it positive definite when s'y is small or negative,
/// as in dense SQP codes (NPSOL's quasi-Newton Lagrangian Hessian).
#include <vector>

#include <Eigen/Dense>

namespace proprotor::optim {

/// A dense Hessian approximation updated from (step, gradient change) pairs, kept as the matrix B
/// of the scaled variables d .* z (Ipopt's user scaling, where an identity start is meaningful).
class DenseQuasiNewton {
 public:
  virtual ~DenseQuasiNewton() = default;
  /// Records the step s = z_new - z_old and the change y of the Lagrangian gradient between the
  /// two points (same multipliers), both unscaled. The first pair with s != 0 first rescales an
  /// identity start by y'y / s'y (N&W eq. 6.20) when s'y > 0. @return false if the pair was ignored.
  virtual bool Update(const Eigen::VectorXd& s, const Eigen::VectorXd& y) = 0;
  /// The approximation of the unscaled Hessian, D B D with D = diag(scale).
  Eigen::MatrixXd Hessian() const;

 protected:
  /// Identity start. @throws std::invalid_argument (prefixed by @p who) unless every scale is
  /// finite and > 0.
  DenseQuasiNewton(Eigen::VectorXd scale, const char* who);
  /// Start from an unscaled @p hessian as returned by Hessian() (a warm start: no identity
  /// rescaling). @throws std::invalid_argument if it is mis-sized or not finite.
  DenseQuasiNewton(Eigen::VectorXd scale, const Eigen::MatrixXd& hessian, const char* who);
  /// The pair in the scaled variables, s~ = d .* s and y~ = y ./ d, with the first pair's identity
  /// rescaling applied to B. @return false for a non-finite pair or s = 0.
  /// @throws std::invalid_argument if s or y is mis-sized.
  bool ScaledPair(const Eigen::VectorXd& s, const Eigen::VectorXd& y, Eigen::VectorXd* s_scaled,
                  Eigen::VectorXd* y_scaled, const char* who);

  Eigen::VectorXd d_;
  Eigen::MatrixXd b_;  // scaled-variable matrix

 private:
  bool started_ = false;  // the identity start rescaled (or a warm start given)
};

class DampedBfgs : public DenseQuasiNewton {
 public:
  /// @param scale d > 0 per variable.
  explicit DampedBfgs(Eigen::VectorXd scale);

  /// Starts from a previous approximation instead of the identity (a warm start): @p hessian is
  /// an unscaled Hessian as returned by Hessian(), symmetric positive definite, of the size of
  /// @p scale. The first pair then updates it without the identity rescaling.
  /// @throws std::invalid_argument if it is mis-sized, not finite or not positive definite.
  DampedBfgs(Eigen::VectorXd scale, const Eigen::MatrixXd& hessian);

  /// Steps with s = 0 are ignored.
  bool Update(const Eigen::VectorXd& s, const Eigen::VectorXd& y) override;

  /// Number of pairs taken, and how many of them were damped.
  int updates() const { return updates_; }
  int damped_updates() const { return damped_; }

 private:
  int updates_ = 0;
  int damped_ = 0;
};

/// Dense symmetric rank-one (SR1) update, B+ = B + r r' / (r's) with r = y - B s (Nocedal &
/// Wright sec. 6.2), skipped when |r's| < 1e-8 |s| |r| (N&W eq. 6.26). Unlike BFGS it does not
/// keep B positive definite, so it can follow the indefinite Lagrangian Hessian of a nonconvex
/// problem, and it corrects curvature that is too large as readily as curvature that is too small
/// (a damped BFGS lowers an overestimate only slowly: N&W sec. 6.1 "self-correcting properties");
/// Ipopt's inertia correction deals with the indefinite matrix. On a quadratic, n linearly
/// independent steps reproduce the Hessian whatever the steps (N&W theorem 6.1).
class DenseSr1 : public DenseQuasiNewton {
 public:
  /// @param scale d > 0 per variable, as DampedBfgs.
  explicit DenseSr1(Eigen::VectorXd scale);
  /// Starts from a previous approximation (unscaled, symmetric, finite; need not be definite).
  /// @throws std::invalid_argument if it is mis-sized or not finite.
  DenseSr1(Eigen::VectorXd scale, const Eigen::MatrixXd& hessian);

  bool Update(const Eigen::VectorXd& s, const Eigen::VectorXd& y) override;

  /// Number of pairs taken, and how many were skipped for a small denominator.
  int updates() const { return updates_; }
  int skipped_updates() const { return skipped_; }

 private:
  int updates_ = 0;
  int skipped_ = 0;
};

/// Block-wise damped BFGS: the Hessian approximated as a sum of dense blocks on (possibly
/// overlapping) subsets of the variables, H = sum_b P_b' B_b P_b, each B_b a DampedBfgs with its
/// own start scaling, updated every iteration with its own part of the step and of the gradient
/// change. For a Lagrangian that is a sum of parts each depending on a few variables (the arcs of
/// multiple shooting) every iteration then gives one pair per block instead of one pair in all,
/// the "high-rank" block updates of multiple-shooting SQP (Bock & Plitt 1984, IFAC World Congress;
/// partitioned quasi-Newton: Griewank & Toint 1982, Numer. Math. 39).
class BlockBfgs {
 public:
  /// @param scale d > 0 per variable (as DampedBfgs); @param blocks variable indices of each
  ///        block, each non-empty, in range and without repeats.
  /// @throws std::invalid_argument otherwise.
  BlockBfgs(const Eigen::VectorXd& scale, std::vector<std::vector<int>> blocks);

  /// @param s the step (unscaled, all variables); @param y per block, the change of that block's
  ///        part of the gradient over its own variables (size blocks[b].size()).
  /// @return how many blocks took their pair (DampedBfgs::Update).
  int Update(const Eigen::VectorXd& s, const std::vector<Eigen::VectorXd>& y);

  /// The assembled approximation (unscaled, n x n).
  Eigen::MatrixXd Hessian() const;

  const std::vector<std::vector<int>>& blocks() const { return blocks_; }

 private:
  Eigen::Index n_;
  std::vector<std::vector<int>> blocks_;
  std::vector<DampedBfgs> parts_;
};

}  // namespace proprotor::optim
