#include "proprotor/optim/bfgs.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace proprotor::optim {

DenseQuasiNewton::DenseQuasiNewton(Eigen::VectorXd scale, const char* who) : d_(std::move(scale)) {
  if (!(d_.size() > 0 && d_.allFinite() && d_.minCoeff() > 0))
    throw std::invalid_argument(std::string(who) + ": scale must be non-empty, finite and > 0");
  b_ = Eigen::MatrixXd::Identity(d_.size(), d_.size());
}

DenseQuasiNewton::DenseQuasiNewton(Eigen::VectorXd scale, const Eigen::MatrixXd& hessian, const char* who)
    : DenseQuasiNewton(std::move(scale), who) {
  if (hessian.rows() != d_.size() || hessian.cols() != d_.size() || !hessian.allFinite())
    throw std::invalid_argument(std::string(who) + ": the start Hessian must be finite and " +
                                std::to_string(d_.size()) + " x " + std::to_string(d_.size()));
  const Eigen::VectorXd inv = d_.cwiseInverse();
  b_ = inv.asDiagonal() * hessian * inv.asDiagonal();
  b_ = 0.5 * (b_ + b_.transpose());
  started_ = true;
}

bool DenseQuasiNewton::ScaledPair(const Eigen::VectorXd& s_unscaled, const Eigen::VectorXd& y_unscaled,
                                  Eigen::VectorXd* s, Eigen::VectorXd* y, const char* who) {
  if (s_unscaled.size() != d_.size() || y_unscaled.size() != d_.size())
    throw std::invalid_argument(std::string(who) + "::Update: s and y must have the size of the scale vector");
  if (!s_unscaled.allFinite() || !y_unscaled.allFinite()) return false;
  // Scaled variables z~ = d .* z: s~ = d .* s, and the gradient transforms as y~ = y ./ d.
  *s = d_.cwiseProduct(s_unscaled);
  *y = y_unscaled.cwiseQuotient(d_);
  if (!(s->squaredNorm() > 0)) return false;
  if (!started_) {
    started_ = true;
    if (const double sy = s->dot(*y); sy > 0) b_ *= y->squaredNorm() / sy;
  }
  return true;
}

Eigen::MatrixXd DenseQuasiNewton::Hessian() const { return d_.asDiagonal() * b_ * d_.asDiagonal(); }

DampedBfgs::DampedBfgs(Eigen::VectorXd scale) : DenseQuasiNewton(std::move(scale), "DampedBfgs") {}

DampedBfgs::DampedBfgs(Eigen::VectorXd scale, const Eigen::MatrixXd& hessian)
    : DenseQuasiNewton(std::move(scale), hessian, "DampedBfgs") {
  if (Eigen::LLT<Eigen::MatrixXd>(b_).info() != Eigen::Success)
    throw std::invalid_argument("DampedBfgs: the start Hessian is not positive definite");
}

bool DampedBfgs::Update(const Eigen::VectorXd& s_unscaled, const Eigen::VectorXd& y_unscaled) {
  Eigen::VectorXd s, y;
  if (!ScaledPair(s_unscaled, y_unscaled, &s, &y, "DampedBfgs")) return false;
  const double sy = s.dot(y);
  const Eigen::VectorXd bs = b_ * s;
  const double sbs = s.dot(bs);
  if (!(sbs > 0)) return false;
  // Powell's damping: replace y by r = theta y + (1 - theta) B s so that s'r >= 0.2 s'B s.
  if (sy < 0.2 * sbs) {
    const double theta = 0.8 * sbs / (sbs - sy);
    y = theta * y + (1.0 - theta) * bs;
    ++damped_;
  }
  const double sr = s.dot(y);
  b_.noalias() -= (bs * bs.transpose()) / sbs;
  b_.noalias() += (y * y.transpose()) / sr;
  b_ = 0.5 * (b_ + b_.transpose());  // keep it exactly symmetric against round-off
  ++updates_;
  return true;
}

DenseSr1::DenseSr1(Eigen::VectorXd scale) : DenseQuasiNewton(std::move(scale), "DenseSr1") {}

DenseSr1::DenseSr1(Eigen::VectorXd scale, const Eigen::MatrixXd& hessian)
    : DenseQuasiNewton(std::move(scale), hessian, "DenseSr1") {}

bool DenseSr1::Update(const Eigen::VectorXd& s_unscaled, const Eigen::VectorXd& y_unscaled) {
  Eigen::VectorXd s, y;
  if (!ScaledPair(s_unscaled, y_unscaled, &s, &y, "DenseSr1")) return false;
  const Eigen::VectorXd r = y - b_ * s;
  const double rs = r.dot(s);
  if (r.norm() == 0 || !(std::abs(rs) >= 1e-8 * s.norm() * r.norm())) {
    ++skipped_;
    return false;
  }
  b_.noalias() += (r * r.transpose()) / rs;
  b_ = 0.5 * (b_ + b_.transpose());
  ++updates_;
  return true;
}

namespace {
Eigen::VectorXd Gather(const Eigen::VectorXd& v, const std::vector<int>& at) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(at.size()));
  for (size_t i = 0; i < at.size(); ++i) out(static_cast<Eigen::Index>(i)) = v(at[i]);
  return out;
}
}  // namespace

BlockBfgs::BlockBfgs(const Eigen::VectorXd& scale, std::vector<std::vector<int>> blocks)
    : n_(scale.size()), blocks_(std::move(blocks)) {
  for (size_t b = 0; b < blocks_.size(); ++b) {
    std::vector<bool> seen(static_cast<size_t>(n_), false);
    if (blocks_[b].empty()) throw std::invalid_argument("BlockBfgs: block " + std::to_string(b) + " is empty");
    for (int v : blocks_[b]) {
      if (v < 0 || v >= n_ || seen[static_cast<size_t>(v)])
        throw std::invalid_argument("BlockBfgs: block " + std::to_string(b) + " has variable " + std::to_string(v) +
                                    " out of range [0, " + std::to_string(n_) + ") or twice");
      seen[static_cast<size_t>(v)] = true;
    }
    parts_.emplace_back(Gather(scale, blocks_[b]));
  }
}

int BlockBfgs::Update(const Eigen::VectorXd& s, const std::vector<Eigen::VectorXd>& y) {
  if (s.size() != n_ || y.size() != blocks_.size())
    throw std::invalid_argument("BlockBfgs::Update: s must have the variables' size and y one entry per block");
  int taken = 0;
  for (size_t b = 0; b < blocks_.size(); ++b) {
    if (y[b].size() != static_cast<Eigen::Index>(blocks_[b].size()))
      throw std::invalid_argument("BlockBfgs::Update: y[" + std::to_string(b) + "] must have its block's size");
    taken += parts_[b].Update(Gather(s, blocks_[b]), y[b]) ? 1 : 0;
  }
  return taken;
}

Eigen::MatrixXd BlockBfgs::Hessian() const {
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n_, n_);
  for (size_t b = 0; b < blocks_.size(); ++b) {
    const Eigen::MatrixXd hb = parts_[b].Hessian();
    const std::vector<int>& at = blocks_[b];
    for (size_t i = 0; i < at.size(); ++i)
      for (size_t j = 0; j < at.size(); ++j)
        h(at[i], at[j]) += hb(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  }
  return h;
}

}  // namespace proprotor::optim
