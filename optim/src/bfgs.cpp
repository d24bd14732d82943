#include "proprotor/optim/bfgs.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace proprotor::optim {

DampedBfgs::DampedBfgs(Eigen::VectorXd scale) : d_(std::move(scale)) {
  if (!(d_.size() > 0 && d_.allFinite() && d_.minCoeff() > 0))
    throw std::invalid_argument("DampedBfgs: scale must be non-empty, finite and > 0");
  b_ = Eigen::MatrixXd::Identity(d_.size(), d_.size());
}

DampedBfgs::DampedBfgs(Eigen::VectorXd scale, const Eigen::MatrixXd& hessian) : DampedBfgs(std::move(scale)) {
  if (hessian.rows() != d_.size() || hessian.cols() != d_.size() || !hessian.allFinite())
    throw std::invalid_argument("DampedBfgs: the start Hessian must be finite and " + std::to_string(d_.size()) +
                                " x " + std::to_string(d_.size()));
  const Eigen::VectorXd inv = d_.cwiseInverse();
  b_ = inv.asDiagonal() * hessian * inv.asDiagonal();
  b_ = 0.5 * (b_ + b_.transpose());
  if (Eigen::LLT<Eigen::MatrixXd>(b_).info() != Eigen::Success)
    throw std::invalid_argument("DampedBfgs: the start Hessian is not positive definite");
  warm_ = true;
}

bool DampedBfgs::Update(const Eigen::VectorXd& s_unscaled, const Eigen::VectorXd& y_unscaled) {
  if (s_unscaled.size() != d_.size() || y_unscaled.size() != d_.size())
    throw std::invalid_argument("DampedBfgs::Update: s and y must have the size of the scale vector");
  if (!s_unscaled.allFinite() || !y_unscaled.allFinite()) return false;
  // Scaled variables z~ = d .* z: s~ = d .* s, and the gradient transforms as y~ = y ./ d.
  const Eigen::VectorXd s = d_.cwiseProduct(s_unscaled);
  Eigen::VectorXd y = y_unscaled.cwiseQuotient(d_);
  const double ss = s.squaredNorm();
  if (!(ss > 0)) return false;
  const double sy = s.dot(y);
  if (updates_ == 0 && !warm_ && sy > 0) b_ *= y.squaredNorm() / sy;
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

Eigen::MatrixXd DampedBfgs::Hessian() const { return d_.asDiagonal() * b_ * d_.asDiagonal(); }

}  // namespace proprotor::optim
