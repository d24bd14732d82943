#include "proprotor/optim/solver.h"

#include "proprotor/optim/bfgs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

namespace proprotor::optim {

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::kConverged: return "converged";
    case SolveStatus::kAcceptable: return "acceptable";
    case SolveStatus::kInfeasible: return "infeasible";
    case SolveStatus::kIterationLimit: return "iteration_limit";
    case SolveStatus::kTimeLimit: return "time_limit";
    case SolveStatus::kInterrupted: return "interrupted";
    case SolveStatus::kIntegratorFailure: return "integrator_failure";
    case SolveStatus::kSolverFailure: return "solver_failure";
  }
  return "?";
}

std::string SolverOptions::validate() const {
  if (derivatives.num_threads < 1) return "derivatives.num_threads must be >= 1";
  if (!(std::isfinite(derivatives.relative_step) && derivatives.relative_step >= 0))
    return "derivatives.relative_step must be finite and >= 0";
  if (max_iterations < 0) return "max_iterations must be >= 0";
  if (!(tolerance > 0)) return "tolerance must be > 0";
  if (!(constraint_tolerance > 0)) return "constraint_tolerance must be > 0";
  if (!(max_wall_time_in_seconds >= 0)) return "max_wall_time_in_seconds must be >= 0";
  if (print_level < 0 || print_level > 12) return "print_level must be in [0, 12]";
  if (limited_memory_max_history < 1) return "limited_memory_max_history must be >= 1";
  if (trajectory_samples_per_arc < 1) return "trajectory_samples_per_arc must be >= 1";
  if (!(std::isfinite(trajectory_sample_interval) && trajectory_sample_interval >= 0))
    return "trajectory_sample_interval must be finite and >= 0";
  if (hessian == HessianApproximation::kBlockBfgs && method == ShootingMethod::kSingle)
    return "the block-wise BFGS (hessian kBlockBfgs) needs DMS or DSMS: for DSS every coupling between arcs runs "
           "through the carried states, outside its blocks";
  return {};
}

std::string SolveResult::brief_report() const {
  std::ostringstream s;
  s << to_string(method) << ": " << to_string(status) << ", J = " << objective
    << ", violation = " << constraint_violation;
  if (!worst_constraint.empty()) s << " (" << worst_constraint << ")";
  s << ", iterations = " << iterations
    << ", flow-map evaluations = " << flowmap_evaluations << ", Jacobians = "
    << jacobian_evaluations << ", wall = " << wall_seconds.total << " s";
  if (!success()) s << " (" << message << ")";
  return s.str();
}

InitialGuess guess_from(const SolveResult& previous) {
  InitialGuess g;
  g.final_time = previous.final_time;
  g.knot_values = previous.knot_values;
  g.node_states = previous.node_states;
  g.initial_state = previous.initial_state;
  return g;
}

namespace {

// Largest bound violation of v in [lo, hi] (0 when all hold) and its index (-1 then).
std::pair<int, double> WorstViolation(const Eigen::VectorXd& v, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  std::pair<int, double> worst{-1, 0.0};
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (const double e = std::max(lo(i) - v(i), v(i) - hi(i)); e > worst.second) worst = {static_cast<int>(i), e};
  return worst;
}


using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

using Ipopt::Index;
using Ipopt::Number;

// Ipopt 3.11 with MUMPS 4 (Debian's build) is not thread-safe: MUMPS keeps Fortran module state, and
// two solves on two threads (the H-V sweep's parallel chains) corrupted the heap (coin-or/Ipopt#733;
// Ipopt guards MUMPS itself only since 3.14). So a solve holds this lock while Ipopt runs, and its
// callbacks release it while they evaluate the transcription: Ipopt's own work (the KKT
// factorizations, a few ms per iteration) is serialized, the flow-map integrations run in parallel.
std::mutex& IpoptMutex() {
  static std::mutex m;
  return m;
}

// Releases a held lock for its lifetime (a callback's own work) and takes it back.
class Unlocked {
 public:
  explicit Unlocked(std::unique_lock<std::mutex>* lock) : lock_(lock) { lock_->unlock(); }
  ~Unlocked() { lock_->lock(); }
  Unlocked(const Unlocked&) = delete;
  Unlocked& operator=(const Unlocked&) = delete;

 private:
  std::unique_lock<std::mutex>* lock_;
};

// TNLP over a ShootingTranscription. Flow-map failures are returned to Ipopt as evaluation
// errors (it then shortens the step); exceptions never cross into Ipopt.
class ShootingNlp : public Ipopt::TNLP {
 public:
  // ipopt_lock: the held IpoptMutex() lock, released while the transcription is evaluated.
  ShootingNlp(ShootingTranscription* tr, Eigen::VectorXd z0, const SolverOptions& options,
              std::unique_lock<std::mutex>* ipopt_lock)
      : tr_(tr), z0_(std::move(z0)), options_(options), start_(Clock::now()), ipopt_lock_(ipopt_lock) {
    tr_->variable_bounds(&xl_, &xu_);
    tr_->constraint_bounds(&gl_, &gu_);
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = tr_->num_variables();
    m = tr_->num_constraints();
    nnz_jac_g = tr_->num_jacobian_nonzeros();
    nnz_h_lag = quasi_newton() ? n * (n + 1) / 2 : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = std::isfinite(xl_(i)) ? xl_(i) : -1e19;
      x_u[i] = std::isfinite(xu_(i)) ? xu_(i) : 1e19;
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = std::isfinite(gl_(i)) ? gl_(i) : -1e19;
      g_u[i] = std::isfinite(gu_(i)) ? gu_(i) : 1e19;
    }
    return true;
  }

  bool get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index n,
                              Number* x_scaling, bool& use_g_scaling, Index m,
                              Number* g_scaling) override {
    obj_scaling = 1.0 / tr_->objective_typical();
    use_x_scaling = true;
    use_g_scaling = true;
    const Eigen::VectorXd xt = tr_->variable_typical(), gt = tr_->constraint_typical();
    for (Index i = 0; i < n; ++i) x_scaling[i] = 1.0 / xt(i);
    for (Index i = 0; i < m; ++i) g_scaling[i] = 1.0 / gt(i);
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index m, bool init_lambda, Number* lambda) override {
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = z0_(i);
    if (init_z) {
      if (options_.warm_start_lower_bound_multipliers.size() != n ||
          options_.warm_start_upper_bound_multipliers.size() != n)
        return false;
      for (Index i = 0; i < n; ++i) {
        z_L[i] = options_.warm_start_lower_bound_multipliers(i);
        z_U[i] = options_.warm_start_upper_bound_multipliers(i);
      }
    }
    if (init_lambda) {
      if (options_.warm_start_constraint_multipliers.size() != m) return false;
      for (Index i = 0; i < m; ++i) lambda[i] = options_.warm_start_constraint_multipliers(i);
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj_value) override {
    double J;
    if (!guarded([&] { return tr_->evaluate(map(x, n), &J, nullptr); })) return false;
    obj_value = J;
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    if (!ensure_jacobian(x, n)) return false;
    for (Index i = 0; i < n; ++i) grad_f[i] = grad_(i);
    return true;
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    if (!guarded([&] { return tr_->evaluate(map(x, n), nullptr, &g_); })) return false;
    for (Index i = 0; i < m; ++i) g[i] = g_(i);
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nele_jac, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      const auto& r = tr_->jacobian_rows();
      const auto& c = tr_->jacobian_cols();
      for (Index i = 0; i < nele_jac; ++i) {
        iRow[i] = r[i];
        jCol[i] = c[i];
      }
      return true;
    }
    if (!ensure_jacobian(x, n)) return false;
    for (Index i = 0; i < nele_jac; ++i) values[i] = jac_(i);
    return true;
  }

  // Dense BFGS / SR1 or block-wise BFGS Hessian (SolverOptions::hessian = kDenseBfgs, kDenseSr1,
  // kBlockBfgs), lower
  // triangle row by row. Each new point adds the pair s = z - z_prev, y = grad L(z) - grad L(z_prev)
  // with the multipliers of this call at both points (Nocedal & Wright eq. 18.13); kBlockBfgs
  // splits y by arc (ShootingTranscription::arc_variables, constraint_arc). Ipopt has evaluated
  // the Jacobian at z before it asks for the Hessian there, so this costs no flow-map integration.
  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index m, const Number* lambda, bool,
              Index nele_hess, Index* iRow, Index* jCol, Number* values) override {
    if (!quasi_newton()) return false;
    if (values == nullptr) {
      Index k = 0;
      for (Index i = 0; i < n; ++i)
        for (Index j = 0; j <= i; ++j, ++k) {
          iRow[k] = i;
          jCol[k] = j;
        }
      return k == nele_hess;
    }
    if (!ensure_jacobian(x, n)) return false;
    try {
      return quasi_newton_hessian(n, obj_factor, m, lambda, values);
    } catch (const std::exception& e) {  // Ipopt's callbacks must not throw
      last_failure_ = std::string("exception in the quasi-Newton Hessian: ") + e.what();
      return false;
    }
  }

  bool quasi_newton_hessian(Index n, Number obj_factor, Index m, const Number* lambda, Number* values) {
    const Eigen::Map<const Eigen::VectorXd> lam(lambda, m);
    const auto& r = tr_->jacobian_rows();
    const auto& c = tr_->jacobian_cols();
    if (!bfgs_ && !block_bfgs_) {
      const Eigen::VectorXd scale = tr_->variable_typical().cwiseInverse();
      if (block()) {
        block_bfgs_ = std::make_unique<BlockBfgs>(scale, tr_->arc_variables());
        row_arc_ = tr_->constraint_arc();
        local_.assign(block_bfgs_->blocks().size(), std::vector<int>(static_cast<size_t>(n), -1));
        for (size_t b = 0; b < local_.size(); ++b)
          for (size_t i = 0; i < block_bfgs_->blocks()[b].size(); ++i)
            local_[b][static_cast<size_t>(block_bfgs_->blocks()[b][i])] = static_cast<int>(i);
      } else {
        const bool warm = options_.warm_start_hessian.size() > 0;
        if (options_.hessian == HessianApproximation::kDenseSr1)
          bfgs_ = warm ? std::make_unique<DenseSr1>(scale, options_.warm_start_hessian) : std::make_unique<DenseSr1>(scale);
        else
          bfgs_ = warm ? std::make_unique<DampedBfgs>(scale, options_.warm_start_hessian)
                       : std::make_unique<DampedBfgs>(scale);
      }
    } else if (obj_factor == 0) {
      // Ipopt's restoration phase asks for the constraints' curvature alone, with its own
      // multipliers: not a pair of this Lagrangian. The matrix is handed back unchanged and the
      // stored point kept, so the first pair after the restoration spans it.
      return copy_hessian(n, values);
    } else if (jac_z_ != bfgs_z_ && block()) {
      const auto& blocks = block_bfgs_->blocks();
      std::vector<Eigen::VectorXd> y(blocks.size());
      for (size_t b = 0; b < blocks.size(); ++b) {
        y[b].resize(static_cast<Eigen::Index>(blocks[b].size()));
        for (size_t i = 0; i < blocks[b].size(); ++i)
          y[b](static_cast<Eigen::Index>(i)) =
              obj_factor * (grad_arc_(blocks[b][i], static_cast<Eigen::Index>(b)) -
                            bfgs_grad_arc_(blocks[b][i], static_cast<Eigen::Index>(b)));
      }
      for (size_t e = 0; e < r.size(); ++e) {
        const int b = row_arc_[static_cast<size_t>(r[e])];
        if (b < 0) continue;
        if (const int i = local_[static_cast<size_t>(b)][static_cast<size_t>(c[e])]; i >= 0)
          y[static_cast<size_t>(b)](i) +=
              (jac_(static_cast<Eigen::Index>(e)) - bfgs_jac_(static_cast<Eigen::Index>(e))) * lam(r[e]);
      }
      block_bfgs_->Update(jac_z_ - bfgs_z_, y);
    } else if (jac_z_ != bfgs_z_) {
      bfgs_->Update(jac_z_ - bfgs_z_, LagrangianGradient(obj_factor, grad_, jac_, lam) -
                                          LagrangianGradient(obj_factor, bfgs_grad_, bfgs_jac_, lam));
    }
    bfgs_z_ = jac_z_;
    bfgs_grad_ = grad_;
    bfgs_grad_arc_ = grad_arc_;
    bfgs_jac_ = jac_;
    return copy_hessian(n, values);
  }

  bool copy_hessian(Index n, Number* values) const {
    const Eigen::MatrixXd h = block() ? block_bfgs_->Hessian() : bfgs_->Hessian();
    Index k = 0;
    for (Index i = 0; i < n; ++i)
      for (Index j = 0; j <= i; ++j) values[k++] = h(i, j);
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    // With Ipopt's iteration output on, name the worst-violated constraint at the last point
    // evaluated (the accepted trial point; Ipopt 3.11 does not hand out the current iterate).
    if (options_.print_level > 0 && g_.size() > 0)
      if (const auto [at, worst] = WorstViolation(g_, gl_, gu_); at >= 0)
        std::printf("      worst constraint: %s %.3g (unscaled)\n", tr_->constraint_name(at).c_str(), worst);
    if (options_.max_wall_time_in_seconds > 0 &&
        seconds_since(start_) > options_.max_wall_time_in_seconds) {
      time_limit_hit_ = true;
      return false;
    }
    if (options_.stop_requested != nullptr && options_.stop_requested->load()) {
      interrupted_ = true;
      return false;
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda,
                         Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x_final_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    zl_final_ = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    zu_final_ = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    lambda_final_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    finalized_ = true;
    // Stationarity residual at the returned point, from the Jacobian Ipopt had evaluated there
    // (for the last iterate's output line; a stop at a trial point leaves it empty).
    if (jac_valid_ && jac_z_ == x_final_) {
      lagrangian_gradient_ = LagrangianGradient(1.0, grad_, jac_, lambda_final_) - zl_final_ + zu_final_;
    }
  }

  int iterations_ = 0;
  bool time_limit_hit_ = false;
  bool interrupted_ = false;
  bool finalized_ = false;
  bool last_eval_failed_ = false;
  std::string last_failure_;
  Eigen::VectorXd x_final_, zl_final_, zu_final_, lambda_final_, lagrangian_gradient_;
  Eigen::MatrixXd hessian() const { return bfgs_ ? bfgs_->Hessian() : Eigen::MatrixXd(); }

 private:
  // Our own quasi-Newton matrix handed to Ipopt as its exact Hessian (not Ipopt's L-BFGS).
  bool quasi_newton() const { return options_.hessian != HessianApproximation::kLimitedMemory; }
  bool block() const { return options_.hessian == HessianApproximation::kBlockBfgs; }
  // obj_factor grad J + J_g^T lambda, the Jacobian values in the transcription's structure order.
  Eigen::VectorXd LagrangianGradient(double obj_factor, const Eigen::VectorXd& grad, const Eigen::VectorXd& jac,
                                     const Eigen::Ref<const Eigen::VectorXd>& lambda) const {
    const auto& r = tr_->jacobian_rows();
    const auto& c = tr_->jacobian_cols();
    Eigen::VectorXd gl = obj_factor * grad;
    for (size_t e = 0; e < r.size(); ++e) gl(c[e]) += jac(static_cast<Eigen::Index>(e)) * lambda(r[e]);
    return gl;
  }
  Eigen::VectorXd map(const Number* x, Index n) const {
    return Eigen::Map<const Eigen::VectorXd>(x, n);
  }
  template <class F>
  bool guarded(F&& f) {
    const Unlocked unlocked(ipopt_lock_);
    bool ok = false;
    try {
      ok = f();
      if (!ok) last_failure_ = tr_->message();
    } catch (const std::exception& e) {
      last_failure_ = std::string("exception during evaluation: ") + e.what();
      ok = false;
    }
    last_eval_failed_ = !ok;
    return ok;
  }
  bool ensure_jacobian(const Number* x, Index n) {
    Eigen::VectorXd z = map(x, n);
    if (jac_valid_ && z == jac_z_) return true;
    jac_valid_ = false;
    if (!guarded([&] { return tr_->jacobian(z, &grad_, &jac_, block() ? &grad_arc_ : nullptr); })) return false;
    jac_z_ = z;
    jac_valid_ = true;
    return true;
  }

  ShootingTranscription* tr_;
  Eigen::VectorXd z0_;
  const SolverOptions& options_;
  Clock::time_point start_;
  std::unique_lock<std::mutex>* ipopt_lock_;
  Eigen::VectorXd xl_, xu_, gl_, gu_, g_, grad_, jac_, jac_z_;
  std::unique_ptr<DenseQuasiNewton> bfgs_;          // kDenseBfgs, kDenseSr1 only, made at the first eval_h
  std::unique_ptr<BlockBfgs> block_bfgs_;           // kBlockBfgs only, made at the first eval_h
  std::vector<int> row_arc_;                        // kBlockBfgs: constraint_arc()
  std::vector<std::vector<int>> local_;             // kBlockBfgs: per block, variable -> position or -1
  Eigen::MatrixXd grad_arc_, bfgs_grad_arc_;        // kBlockBfgs: objective gradient by arc
  Eigen::VectorXd bfgs_z_, bfgs_grad_, bfgs_jac_;  // the point of the last BFGS pair
  bool jac_valid_ = false;
};

}  // namespace

std::string carry_warm_start(const SolveResult& previous, const OptimalControlProblem& problem, const FlowMap& flow,
                             SolverOptions* options) {
  if (previous.method != options->method) return "nothing carried: the previous solve used another method";
  if (previous.constraint_multipliers.size() == 0 || previous.variable_names.empty())
    return "nothing carried: the previous solve has no multipliers or names";
  TranscriptionOptions one = options->derivatives;
  one.num_threads = 1;  // only names, sizes and scales are needed
  const ShootingTranscription tr(problem, flow, options->method, one);
  const int n = tr.num_variables(), m = tr.num_constraints();
  const Eigen::VectorXd tau = tr.knot_tau();
  if (previous.knot_tau.size() != tau.size() || (previous.knot_tau - tau).cwiseAbs().maxCoeff() > 1e-12 ||
      previous.node_states.cols() != problem.num_arcs + 1)
    return "nothing carried: the previous solve has another knot or node grid";
  auto index = [](const std::vector<std::string>& names) {
    std::map<std::string, int> at;
    for (size_t i = 0; i < names.size(); ++i) at[names[i]] = static_cast<int>(i);
    return at;
  };
  const std::map<std::string, int> pv = index(previous.variable_names), pc = index(previous.constraint_names);
  std::vector<int> from_v(static_cast<size_t>(n), -1);
  int nv = 0, nc = 0;
  options->warm_start_constraint_multipliers = Eigen::VectorXd::Zero(m);
  options->warm_start_lower_bound_multipliers = Eigen::VectorXd::Zero(n);
  options->warm_start_upper_bound_multipliers = Eigen::VectorXd::Zero(n);
  // A path row is named by its arc and sample index ("path(q)@arc3.s1"), not by its time: with
  // another samples_per_arc the same name is another instant, so path rows are carried only where
  // their arc has as many samples of the quantity as before.
  std::vector<std::string> names(static_cast<size_t>(m));
  for (int i = 0; i < m; ++i) names[static_cast<size_t>(i)] = tr.constraint_name(i);
  auto path_arc = [](const std::string& name) {
    return name.rfind("path(", 0) == 0 ? name.substr(0, name.rfind(".s")) : std::string();
  };
  auto samples = [&](const std::vector<std::string>& list) {
    std::map<std::string, int> count;  // "path(q)@arc3" -> rows
    for (const auto& s : list)
      if (const std::string key = path_arc(s); !key.empty()) ++count[key];
    return count;
  };
  const std::map<std::string, int> path_now = samples(names), path_before = samples(previous.constraint_names);
  for (int i = 0; i < m; ++i) {
    const std::string& name = names[static_cast<size_t>(i)];
    const auto it = pc.find(name);
    if (it == pc.end()) continue;
    // (The previous solve has this row, so it has the key too.)
    if (const std::string key = path_arc(name); !key.empty() && path_before.at(key) != path_now.at(key)) continue;
    options->warm_start_constraint_multipliers(i) = previous.constraint_multipliers(it->second), ++nc;
  }
  for (int j = 0; j < n; ++j)
    if (const auto it = pv.find(tr.variable_name(j)); it != pv.end()) {
      from_v[static_cast<size_t>(j)] = it->second;
      options->warm_start_lower_bound_multipliers(j) = previous.lower_bound_multipliers(it->second);
      options->warm_start_upper_bound_multipliers(j) = previous.upper_bound_multipliers(it->second);
      ++nv;
    }
  std::ostringstream say;
  if (nc + nv == 0) {  // nothing in common: all-zero multipliers would still make a full warm start
    options->warm_start_constraint_multipliers.resize(0);
    options->warm_start_lower_bound_multipliers.resize(0);
    options->warm_start_upper_bound_multipliers.resize(0);
    say << "no constraint or variable in common: neither multipliers nor matrix carried";
    return say.str();
  }
  say << "multipliers of " << nc << "/" << m << " constraints and " << nv << "/" << n << " variables";
  const bool dense = options->hessian == HessianApproximation::kDenseBfgs || options->hessian == HessianApproximation::kDenseSr1;
  if (dense && previous.hessian.rows() == static_cast<Eigen::Index>(previous.variable_names.size())) {
    // Carried entries as they are; a new variable gets the mean carried diagonal in the scaled
    // variables (1/typical), i.e. a curvature of the same size as its neighbours'.
    const Eigen::VectorXd typ = tr.variable_typical();
    double mean = 0;
    for (int j = 0; j < n; ++j)
      if (const int a = from_v[static_cast<size_t>(j)]; a >= 0) mean += previous.hessian(a, a) * typ(j) * typ(j) / nv;
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, n);
    for (int j = 0; j < n; ++j) {
      const int a = from_v[static_cast<size_t>(j)];
      if (a < 0) {
        h(j, j) = mean / (typ(j) * typ(j));
        continue;
      }
      for (int k = 0; k < n; ++k)
        if (const int b = from_v[static_cast<size_t>(k)]; b >= 0) h(j, k) = previous.hessian(a, b);
    }
    // An SR1 matrix may be indefinite: the damped BFGS cannot start from it.
    if (options->hessian == HessianApproximation::kDenseSr1 || Eigen::LLT<Eigen::MatrixXd>(h).info() == Eigen::Success) {
      options->warm_start_hessian = h;
      say << (options->hessian == HessianApproximation::kDenseSr1 ? ", SR1 matrix" : ", BFGS matrix");
    } else {
      say << ", not its matrix (not positive definite, so no BFGS start)";
    }
  }
  return say.str();
}

SolveResult solve(const OptimalControlProblem& problem, const FlowMap& flow,
                  const SolverOptions& options, const InitialGuess& guess) {
  const auto t_start = Clock::now();
  const std::string bad = options.validate();
  if (!bad.empty()) throw std::invalid_argument("SolverOptions: " + bad);
  ShootingTranscription tr(problem, flow, options.method, options.derivatives);
  SolveResult result;
  result.method = options.method;
  result.num_variables = tr.num_variables();
  result.num_constraints = tr.num_constraints();
  result.num_gluing_constraints = tr.num_gluing_constraints();
  result.num_jacobian_nonzeros = tr.num_jacobian_nonzeros();
  result.num_threads = options.derivatives.num_threads;
  Eigen::VectorXd z0 = tr.initial_point(guess);
  const bool warm = options.warm_start_constraint_multipliers.size() > 0;
  if (warm && (options.warm_start_constraint_multipliers.size() != tr.num_constraints() ||
               options.warm_start_lower_bound_multipliers.size() != tr.num_variables() ||
               options.warm_start_upper_bound_multipliers.size() != tr.num_variables()))
    throw std::invalid_argument(
        "SolverOptions: warm-start multipliers do not match the NLP (" +
        std::to_string(tr.num_constraints()) + " constraints, " +
        std::to_string(tr.num_variables()) + " variables); reuse them only with the same method "
        "and problem");
  const Eigen::Index nv = tr.num_variables();
  if (options.warm_start_hessian.size() > 0 &&
      ((options.hessian != HessianApproximation::kDenseBfgs && options.hessian != HessianApproximation::kDenseSr1) ||
       options.warm_start_hessian.rows() != nv ||
       options.warm_start_hessian.cols() != nv))
    throw std::invalid_argument("SolverOptions: a warm-start Hessian needs the dense BFGS or SR1 and " + std::to_string(nv) +
                                " x " + std::to_string(nv) + " (the NLP's variables)");
  if (options.warm_start_hessian.size() > 0 && options.hessian == HessianApproximation::kDenseBfgs) {
    try {  // here, not in Ipopt's Hessian callback: e.g. an SR1 matrix handed to the BFGS
      DampedBfgs(tr.variable_typical().cwiseInverse(), options.warm_start_hessian);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("SolverOptions: warm-start Hessian: ") + e.what());
    }
  }
  result.wall_seconds.setup = seconds_since(t_start);

  std::unique_lock<std::mutex> ipopt_lock(IpoptMutex());  // released by the callbacks; see IpoptMutex
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto opt = app->Options();
  opt->SetStringValue("sb", "yes");
  opt->SetIntegerValue("print_level", options.print_level);
  opt->SetStringValue("hessian_approximation",
                      options.hessian == HessianApproximation::kLimitedMemory ? "limited-memory" : "exact");
  // Ipopt picks the adaptive barrier update by default for its own quasi-Newton Hessian only; the
  // dense BFGS is one too. With the monotone update the hover RTO kept mu at 10^-2.5 from
  // iteration 9 to 63 (the barrier problem was never solved to 10 mu), so the complementarity
  // stayed at 3e-2 and no point could be accepted (docs/maneuvers.md).
  if (options.hessian != HessianApproximation::kLimitedMemory) opt->SetStringValue("mu_strategy", "adaptive");
  opt->SetIntegerValue("limited_memory_max_history", options.limited_memory_max_history);
  opt->SetIntegerValue("max_iter", options.max_iterations);
  opt->SetNumericValue("tol", options.tolerance);
  opt->SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  opt->SetStringValue("nlp_scaling_method", options.user_scaling ? "user-scaling" : "none");
  if (warm) {
    // Start at the previous point and multipliers, nearly as they are, and with a barrier
    // parameter of their size: with Ipopt's cold start (mu_init 0.1, unit bound multipliers) the
    // first iterations push the iterates back into the interior (continuing the hover RTO upper
    // from its time-limit point so climbed from 43.1 to 44.9 m). The cold runs ended with mu at its
    // 1e-11 floor; 1e-6 starts well below the cold 0.1 and the adaptive update follows the
    // complementarity of the warm multipliers from there.
    opt->SetStringValue("warm_start_init_point", "yes");
    opt->SetNumericValue("warm_start_bound_push", 1e-9);
    opt->SetNumericValue("warm_start_bound_frac", 1e-9);
    opt->SetNumericValue("warm_start_slack_bound_push", 1e-9);
    opt->SetNumericValue("warm_start_slack_bound_frac", 1e-9);
    opt->SetNumericValue("warm_start_mult_bound_push", 1e-9);
    opt->SetNumericValue("mu_init", 1e-6);
  } else if (options.primal_warm_start) {
    // Ipopt's "mu-based" bound multipliers (mu_init / slack) for a start near the optimum.
    opt->SetNumericValue("mu_init", 1e-4);
    opt->SetStringValue("bound_mult_init_method", "mu-based");
    for (const char* o : {"bound_push", "bound_frac", "slack_bound_push", "slack_bound_frac"}) opt->SetNumericValue(o, 1e-4);
  }
  // Unknown or out-of-range pass-through options are user errors: reject them before solving.
  for (const auto& kv : options.ipopt_string_options)
    if (!opt->SetStringValue(kv.first, kv.second))
      throw std::invalid_argument("SolverOptions: Ipopt rejected string option '" + kv.first +
                                  "' = '" + kv.second + "'");
  for (const auto& kv : options.ipopt_integer_options)
    if (!opt->SetIntegerValue(kv.first, kv.second))
      throw std::invalid_argument("SolverOptions: Ipopt rejected integer option '" + kv.first +
                                  "' = " + std::to_string(kv.second));
  for (const auto& kv : options.ipopt_numeric_options)
    if (!opt->SetNumericValue(kv.first, kv.second))
      throw std::invalid_argument("SolverOptions: Ipopt rejected numeric option '" + kv.first +
                                  "' = " + std::to_string(kv.second));

  Ipopt::ApplicationReturnStatus st = app->Initialize();
  Ipopt::SmartPtr<ShootingNlp> nlp = new ShootingNlp(&tr, z0, options, &ipopt_lock);
  const auto t_ipopt = Clock::now();
  if (st == Ipopt::Solve_Succeeded) {
    try {
      st = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
    } catch (const std::exception& e) {
      st = Ipopt::NonIpopt_Exception_Thrown;
      result.message = e.what();
    }
  } else {
    result.message = "Ipopt initialization failed (invalid option?)";
  }
  const double ipopt_seconds = seconds_since(t_ipopt);
  app = nullptr;  // Ipopt's and MUMPS's clean-up, still under the lock
  ipopt_lock.unlock();

  const EvaluationCounters cnt = tr.counters();
  result.iterations = nlp->iterations_;
  std::ostringstream msg;
  msg << "Ipopt status " << static_cast<int>(st);
  switch (st) {
    case Ipopt::Solve_Succeeded: result.status = SolveStatus::kConverged; break;
    case Ipopt::Solved_To_Acceptable_Level: result.status = SolveStatus::kAcceptable; break;
    case Ipopt::Infeasible_Problem_Detected:
    case Ipopt::Restoration_Failed: result.status = SolveStatus::kInfeasible; break;
    case Ipopt::Maximum_Iterations_Exceeded: result.status = SolveStatus::kIterationLimit; break;
    case Ipopt::Maximum_CpuTime_Exceeded: result.status = SolveStatus::kTimeLimit; break;
    case Ipopt::User_Requested_Stop:
      result.status = nlp->time_limit_hit_ ? SolveStatus::kTimeLimit
                      : nlp->interrupted_  ? SolveStatus::kInterrupted
                                           : SolveStatus::kSolverFailure;
      break;
    default: result.status = SolveStatus::kSolverFailure; break;
  }
  // A flow-map failure that ended the solve (failed evaluation at the last point, or an error
  // status after failures the Jacobian did not get round) is an integrator failure.
  if (!result.success() && cnt.flowmap_failures > cnt.flowmap_failures_recovered &&
      (nlp->last_eval_failed_ || result.status == SolveStatus::kSolverFailure ||
       result.status == SolveStatus::kInfeasible))
    result.status = SolveStatus::kIntegratorFailure;
  if (!nlp->last_failure_.empty()) msg << "; last flow-map failure: " << nlp->last_failure_;
  if (!result.message.empty()) msg << "; " << result.message;
  result.message = msg.str();

  Eigen::VectorXd z = nlp->finalized_ ? nlp->x_final_ : z0;
  result.variables = z;
  if (nlp->finalized_) {
    result.constraint_multipliers = nlp->lambda_final_;
    result.lower_bound_multipliers = nlp->zl_final_;
    result.upper_bound_multipliers = nlp->zu_final_;
    result.lagrangian_gradient = nlp->lagrangian_gradient_;
  }
  if (result.lagrangian_gradient.size() > 0) {
    // Ipopt's dual infeasibility per variable: the scaled problem's Lagrangian gradient.
    const Eigen::VectorXd scaled =
        result.lagrangian_gradient.cwiseProduct(tr.variable_typical()).cwiseAbs() / tr.objective_typical();
    Eigen::Index j = 0;
    result.dual_infeasibility = scaled.maxCoeff(&j);
    result.worst_dual_variable = tr.variable_name(static_cast<int>(j));
  }
  result.hessian = nlp->hessian();
  for (int j = 0; j < tr.num_variables(); ++j) result.variable_names.push_back(tr.variable_name(j));
  for (int i = 0; i < tr.num_constraints(); ++i) result.constraint_names.push_back(tr.constraint_name(i));
  result.final_time = tr.final_time(z);
  result.knot_values = tr.knot_values(z);
  result.knot_tau = tr.knot_tau();
  // Re-evaluate at the returned point for an honest objective and violation.
  const auto t_traj = Clock::now();
  double J = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd g;
  bool ok = false;
  std::string why;  // of a failed re-evaluation or time history, for the result's message
  try {
    ok = tr.evaluate(z, &J, &g);
    if (!ok) why = tr.message();
  } catch (const std::exception& e) {
    why = e.what();
  }
  if (ok) {
    result.objective = J;
    Eigen::VectorXd gl, gu, xl, xu;
    tr.constraint_bounds(&gl, &gu);
    tr.variable_bounds(&xl, &xu);
    const auto [gi, g_viol] = WorstViolation(g, gl, gu);
    const auto [zi, z_viol] = WorstViolation(z, xl, xu);
    result.constraint_violation = std::max(g_viol, z_viol);
    if (z_viol > g_viol) result.worst_constraint = tr.variable_name(zi);
    else if (gi >= 0) result.worst_constraint = tr.constraint_name(gi);
    result.node_states = tr.node_states();
    result.initial_state = result.node_states.col(0);
    try {
      if (!tr.trajectory(z, options.trajectory_samples_per_arc, &result.trajectory,
                         options.trajectory_sample_interval))
        why = tr.message();
    } catch (const std::exception& e) {
      why = e.what();
    }
    if (!why.empty()) {
      result.trajectory = Trajectory{};
      result.message += "; no time history at the returned point: " + why;
    }
  } else {
    result.objective = std::numeric_limits<double>::quiet_NaN();
    result.constraint_violation = std::numeric_limits<double>::infinity();
    if (result.success()) result.status = SolveStatus::kIntegratorFailure;
    result.message += "; the returned point could not be evaluated: " + why;
  }
  result.wall_seconds.trajectory = seconds_since(t_traj);
  const EvaluationCounters end = tr.counters();
  result.flowmap_evaluations = end.flowmap_evaluations;
  result.function_evaluations = cnt.function_evaluations;
  result.jacobian_evaluations = cnt.jacobian_evaluations;
  result.flowmap_failures = cnt.flowmap_failures;
  result.wall_seconds.functions = cnt.function_seconds;
  result.wall_seconds.jacobians = cnt.jacobian_seconds;
  result.wall_seconds.chain_rule = cnt.chain_rule_seconds;
  result.wall_seconds.solver =
      std::max(0.0, ipopt_seconds - cnt.function_seconds - cnt.jacobian_seconds);
  result.wall_seconds.total = seconds_since(t_start);
  return result;
}

}  // namespace proprotor::optim
