#include "proprotor/optim/transcription.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <thread>

namespace proprotor::optim {

const char* to_string(ShootingMethod method) {
  switch (method) {
    case ShootingMethod::kSingle: return "dss";
    case ShootingMethod::kMultiple: return "dms";
    case ShootingMethod::kSingleMultiple: return "dsms";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Runs job(i, worker) for i in [0, n_jobs) on up to n_threads threads. Each job's result must
// depend only on i (results are written to per-job slots), which makes the outcome independent
// of the thread count and of scheduling.
template <class Job>
void parallel_for(int n_jobs, int n_threads, const Job& job) {
  const int nt = std::min(n_threads, n_jobs);
  if (nt <= 1) {
    for (int i = 0; i < n_jobs; ++i) job(i, 0);
    return;
  }
  std::atomic<int> next{0};
  auto worker = [&](int w) {
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= n_jobs) break;
      job(i, w);
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(nt - 1);
  for (int w = 1; w < nt; ++w) threads.emplace_back(worker, w);
  worker(0);
  for (auto& t : threads) t.join();
}

enum class QuantityKind { kState, kControl, kOutput };
struct Quantity {
  QuantityKind kind;
  int index;
};

// One entry of an arc output vector beyond x_end: a state or output at a sample.
struct ArcItem {
  int sample;
  bool is_output;
  int index;
};

struct ArcPlan {
  double tau0 = 0, tau1 = 0;
  int first_knot = 0;
  std::vector<double> sample_tau;
  std::vector<ArcItem> items;
  std::vector<int> quad_outputs;
  std::vector<double> quad_weights;
  std::vector<int> deps;  // sorted global variable indices the arc outputs depend on
  // Positions into deps.
  std::vector<int> prev_dep_pos;   // deps of arc k-1 -> position here
  std::vector<int> start_dep_pos;  // per state: position of its own variable (node / x0), or -1
  std::vector<int> knot_dep_pos;   // n_k * n_u, (j * n_u + m)
  int time_dep_pos = -1;
  int num_outputs() const { return static_cast<int>(items.size() + quad_outputs.size()); }
};

struct Row {
  int arc = -1, o_index = -1;
  double arc_coef = 0;
  int var = -1;
  double var_coef = 0;
  int control_arc = -1, control_comp = -1;
  double control_coef = 0;
  Eigen::VectorXd control_w;  // basis weights over the arc's knots
  double lower = -kInfinity, upper = kInfinity, typical = 1;
  std::string name;
  std::vector<int> cols;  // sorted structural columns
  int offset = 0;         // into the value array
  std::vector<int> o_mean;  // non-empty: the arc term is the mean of these o entries (not o_index)
  std::vector<int> arc_pos;
  int var_pos = -1;
  std::vector<int> control_pos;
};

struct ObjectiveTerm {
  int arc = -1, o_index = -1;
  int control_arc = -1, control_comp = -1;
  Eigen::VectorXd control_w;
  double weight = 0;
};

struct ArcWork {
  Eigen::VectorXd x_start;
  Eigen::VectorXd o;  // nominal outputs: [x_end; items; quadratures]
  Eigen::MatrixXd G;  // n_o x n_p local Jacobian
  Eigen::MatrixXd D;  // n_o x |deps| total derivative
};

}  // namespace

struct ShootingTranscription::Impl {
  OptimalControlProblem problem;
  ShootingMethod method;
  TranscriptionOptions options;
  std::vector<std::unique_ptr<FlowMap>> flows;  // one per thread
  std::vector<std::string> output_names;
  int nx = 0, nu = 0, ny = 0, nk = 0, N = 0, num_knots = 0;
  std::vector<double> tau;
  std::vector<bool> glued;
  std::vector<int> glued_pos;  // per state, index among glued or -1
  int n_glued = 0;
  bool any_carried = false;
  // Variable layout.
  int nz = 0, idx_time = -1, knot_offset = 0, node_offset = 0;
  std::vector<int> idx_x0;  // per state, var index or -1
  std::vector<ArcPlan> arcs;
  std::vector<Row> rows;
  int num_gluing = 0;
  std::vector<ObjectiveTerm> objective_terms;
  std::vector<int> jac_rows, jac_cols;
  int nnz = 0;
  Eigen::MatrixXd rate_weight;  // W (n_u x n_u), zero if absent
  bool has_rate = false;
  // Workspace and caches.
  std::vector<ArcWork> work;
  Eigen::VectorXd eval_z;
  bool eval_valid = false;
  double eval_objective = 0;
  Eigen::VectorXd eval_g;
  std::string message;
  std::atomic<long> n_flow{0}, n_fail{0}, n_recovered{0}, n_func{0}, n_jac{0};
  double t_func = 0, t_jac = 0, t_chain = 0;

  int knot_var(int knot, int m) const { return knot_offset + knot * nu + m; }
  int node_var(int i, int c) const { return node_offset + (i - 1) * n_glued + glued_pos[c]; }

  Quantity resolve(const std::string& name) const {
    int i = problem.state_index(name);
    if (i >= 0) return {QuantityKind::kState, i};
    i = problem.control_index(name);
    if (i >= 0) return {QuantityKind::kControl, i};
    for (int j = 0; j < ny; ++j)
      if (output_names[j] == name) return {QuantityKind::kOutput, j};
    throw std::invalid_argument("ShootingTranscription: unknown quantity '" + name + "'");
  }

  /// A row's arc term from a column of arc outputs (values, or one column of their Jacobian).
  static double arc_term(const Row& r, const Eigen::Ref<const Eigen::VectorXd>& o) {
    if (r.o_mean.empty()) return o(r.o_index);
    double sum = 0;
    for (int i : r.o_mean) sum += o(i);
    return sum / static_cast<double>(r.o_mean.size());
  }

  int find_sample(int k, double t) const {
    const auto& s = arcs[k].sample_tau;
    for (size_t j = 0; j < s.size(); ++j)
      if (std::abs(s[j] - t) <= 1e-13) return static_cast<int>(j);
    throw std::logic_error("ShootingTranscription: internal error, sample not planned");
  }

  int arc_item(int k, int sample, bool is_output, int index) {
    auto& items = arcs[k].items;
    for (size_t j = 0; j < items.size(); ++j)
      if (items[j].sample == sample && items[j].is_output == is_output && items[j].index == index)
        return nx + static_cast<int>(j);
    items.push_back({sample, is_output, index});
    return nx + static_cast<int>(items.size()) - 1;
  }

  // The o-index for a state/output at arc k, time tau (state at the arc end: x_end).
  int quantity_index(int k, const Quantity& q, double t) {
    if (q.kind == QuantityKind::kState && std::abs(t - arcs[k].tau1) <= 1e-13) return q.index;
    return arc_item(k, find_sample(k, t), q.kind == QuantityKind::kOutput, q.index);
  }

  /// Basis of the spline in tau on arc k (independent of T_f): u = U w, du/dtau = U w_tau.
  Eigen::VectorXd control_weights(int k, double t, Eigen::VectorXd* w_tau = nullptr) const {
    Eigen::MatrixXd dummy = Eigen::MatrixXd::Zero(1, nk);
    ArcControl c(arcs[k].tau0, arcs[k].tau1, dummy);
    Eigen::VectorXd w(nk), wd(nk);
    c.basis(t, w, wd);
    if (w_tau) *w_tau = wd;
    return w;
  }

  static std::vector<double> path_taus(double t0, double t1, int n, bool include_start) {
    std::vector<double> out;
    for (int j = include_start ? 0 : 1; j <= n; ++j)
      out.push_back(j == n ? t1 : t0 + j * (t1 - t0) / n);
    return out;
  }

  double state_typical(int c) const { return problem.states[c].typical; }
  double time_typical() const {
    return problem.final_time.typical > 0 ? problem.final_time.typical : problem.final_time.value;
  }

  void build();
  void unpack(const Eigen::VectorXd& z, double* T, Eigen::VectorXd* x0) const;
  Eigen::MatrixXd arc_knots(const Eigen::VectorXd& z, int k) const {
    Eigen::MatrixXd U(nu, nk);
    for (int j = 0; j < nk; ++j)
      for (int m = 0; m < nu; ++m) U(m, j) = z(knot_var(arcs[k].first_knot + j, m));
    return U;
  }
  FlowStatus integrate(int worker, int k, const Eigen::VectorXd& x_start, const Eigen::MatrixXd& U,
                       double T, Eigen::VectorXd* o, const std::vector<double>* extra_samples = nullptr,
                       ArcSolution* raw = nullptr);
  void compose_start(const Eigen::VectorXd& z, int k, const Eigen::VectorXd& x0,
                     Eigen::VectorXd* x_start) const;
  bool nominal(const Eigen::VectorXd& z);
  // grad_by_arc (optional, nz x N): column k gets arc k's share of grad.
  double rate_penalty(const Eigen::VectorXd& z, Eigen::VectorXd* grad, Eigen::MatrixXd* grad_by_arc = nullptr) const;
  double step_for(double v, double typical, double absolute) const {
    if (absolute > 0) return absolute;
    double rel = options.relative_step;
    if (rel <= 0)
      rel = options.scheme == FiniteDifference::kForward
                ? std::sqrt(std::numeric_limits<double>::epsilon())
                : std::cbrt(std::numeric_limits<double>::epsilon());
    return rel * std::max(std::abs(v), typical);
  }
};

void ShootingTranscription::Impl::build() {
  nx = problem.num_states();
  nu = problem.num_controls();
  ny = static_cast<int>(output_names.size());
  nk = problem.knots_per_arc;
  tau = problem.arc_grid();
  N = static_cast<int>(tau.size()) - 1;
  num_knots = N * (nk - 1) + 1;
  glued.assign(nx, false);
  glued_pos.assign(nx, -1);
  n_glued = 0;
  for (int c = 0; c < nx; ++c) {
    bool g = method == ShootingMethod::kMultiple ||
             (method == ShootingMethod::kSingleMultiple &&
              problem.states[c].time_scale == TimeScale::kSlow);
    glued[c] = g;
    if (g) glued_pos[c] = n_glued++;
  }
  any_carried = n_glued < nx;
  // Variables.
  nz = 0;
  if (problem.final_time.free) idx_time = nz++;
  idx_x0.assign(nx, -1);
  for (int c = 0; c < nx; ++c)
    if (problem.states[c].initial_free) idx_x0[c] = nz++;
  knot_offset = nz;
  nz += num_knots * nu;
  node_offset = nz;
  nz += (N - 1) * n_glued;
  // Arcs and their samples.
  arcs.assign(N, ArcPlan{});
  for (int k = 0; k < N; ++k) {
    ArcPlan& a = arcs[k];
    a.tau0 = tau[k];
    a.tau1 = tau[k + 1];
    a.first_knot = k * (nk - 1);
    std::vector<double> s;
    if (k == 0) s.push_back(a.tau0);
    if (k == N - 1) {
      s.push_back(a.tau1);
      for (const auto& bc : problem.boundary_constraints)
        for (double t : terminal_mean_taus(bc)) s.push_back(t);
    }
    for (const auto& pc : problem.path_constraints)
      for (double t : path_taus(a.tau0, a.tau1, pc.samples_per_arc, k == 0)) s.push_back(t);
    std::sort(s.begin(), s.end());
    for (double t : s)
      if (a.sample_tau.empty() || t - a.sample_tau.back() > 1e-13) a.sample_tau.push_back(t);
  }
  // Dependencies.
  for (int k = 0; k < N; ++k) {
    ArcPlan& a = arcs[k];
    std::vector<int> d;
    if (idx_time >= 0) d.push_back(idx_time);
    for (int j = 0; j < nk; ++j)
      for (int m = 0; m < nu; ++m) d.push_back(knot_var(a.first_knot + j, m));
    if (k == 0) {
      for (int c = 0; c < nx; ++c)
        if (idx_x0[c] >= 0) d.push_back(idx_x0[c]);
    } else {
      for (int c = 0; c < nx; ++c)
        if (glued[c]) d.push_back(node_var(k, c));
      if (any_carried) d.insert(d.end(), arcs[k - 1].deps.begin(), arcs[k - 1].deps.end());
    }
    std::sort(d.begin(), d.end());
    d.erase(std::unique(d.begin(), d.end()), d.end());
    a.deps = d;
    auto pos = [&](int var) {
      auto it = std::lower_bound(a.deps.begin(), a.deps.end(), var);
      return static_cast<int>(it - a.deps.begin());
    };
    if (k > 0 && any_carried)
      for (int v : arcs[k - 1].deps) a.prev_dep_pos.push_back(pos(v));
    a.start_dep_pos.assign(nx, -1);
    for (int c = 0; c < nx; ++c) {
      if (k == 0 && idx_x0[c] >= 0) a.start_dep_pos[c] = pos(idx_x0[c]);
      if (k > 0 && glued[c]) a.start_dep_pos[c] = pos(node_var(k, c));
    }
    a.knot_dep_pos.resize(nk * nu);
    for (int j = 0; j < nk; ++j)
      for (int m = 0; m < nu; ++m) a.knot_dep_pos[j * nu + m] = pos(knot_var(a.first_knot + j, m));
    a.time_dep_pos = idx_time >= 0 ? pos(idx_time) : -1;
  }
  // Rows.
  rows.clear();
  for (int i = 1; i < N; ++i)
    for (int c = 0; c < nx; ++c)
      if (glued[c]) {
        Row r;
        r.var = node_var(i, c);
        r.var_coef = 1.0;
        r.arc = i - 1;
        r.o_index = c;
        r.arc_coef = -1.0;
        r.lower = r.upper = 0.0;
        r.typical = state_typical(c);
        r.name = "glue[" + std::to_string(i) + "]." + problem.states[c].name;
        rows.push_back(std::move(r));
      }
  num_gluing = static_cast<int>(rows.size());
  for (int i = 1; i <= N; ++i)
    for (int c = 0; c < nx; ++c) {
      const StateSpec& s = problem.states[c];
      if (!(std::isfinite(s.lower) || std::isfinite(s.upper))) continue;
      if (i < N && glued[c]) continue;  // a variable: bounded directly
      Row r;
      r.arc = i - 1;
      r.o_index = c;
      r.arc_coef = 1.0;
      r.lower = s.lower;
      r.upper = s.upper;
      r.typical = s.typical;
      r.name = "state_bound[" + std::to_string(i) + "]." + s.name;
      rows.push_back(std::move(r));
    }
  auto quantity_row = [&](const std::string& name, int k, double t, Row* r) {
    Quantity q = resolve(name);
    if (q.kind == QuantityKind::kControl) {
      r->control_arc = k;
      r->control_comp = q.index;
      r->control_coef = 1.0;
      r->control_w = control_weights(k, t);
      return problem.controls[q.index].typical;
    }
    r->arc = k;
    r->arc_coef = 1.0;
    r->o_index = quantity_index(k, q, t);
    return q.kind == QuantityKind::kState ? problem.states[q.index].typical : 1.0;
  };
  for (size_t b = 0; b < problem.boundary_constraints.size(); ++b) {
    const auto& bc = problem.boundary_constraints[b];
    const bool initial = bc.point == BoundaryPoint::kInitial;
    Row r;
    double typ = quantity_row(bc.quantity, initial ? 0 : N - 1, initial ? 0.0 : 1.0, &r);
    for (double t : terminal_mean_taus(bc)) r.o_mean.push_back(quantity_index(N - 1, resolve(bc.quantity), t));
    r.lower = bc.lower;
    r.upper = bc.upper;
    r.typical = bc.typical > 0 ? bc.typical : typ;
    r.name = std::string(initial ? "initial(" : "final(") + bc.quantity + ")";
    rows.push_back(std::move(r));
  }
  // A path sample at t = 0 or T_f is implied by a boundary row on the same quantity there whose
  // bounds lie within the path's (the RTO files bound H and theta at T_f both ways): as a second
  // row with the same gradient it would make the constraint Jacobian rank-deficient and split
  // one multiplier between two rows. It is not a row; the other samples keep their names.
  auto implied = [&](const PathConstraint& pc, double t) {
    for (const auto& bc : problem.boundary_constraints) {
      const double at = bc.point == BoundaryPoint::kInitial ? 0.0 : 1.0;
      if (bc.quantity == pc.quantity && terminal_mean_taus(bc).empty() && std::abs(t - at) <= 1e-13 &&
          bc.lower >= pc.lower && bc.upper <= pc.upper)
        return true;
    }
    return false;
  };
  for (size_t p = 0; p < problem.path_constraints.size(); ++p) {
    const auto& pc = problem.path_constraints[p];
    for (int k = 0; k < N; ++k) {
      auto ts = path_taus(arcs[k].tau0, arcs[k].tau1, pc.samples_per_arc, k == 0);
      for (size_t j = 0; j < ts.size(); ++j) {
        if (implied(pc, ts[j])) continue;
        Row r;
        double typ = quantity_row(pc.quantity, k, ts[j], &r);
        r.lower = pc.lower;
        r.upper = pc.upper;
        r.typical = pc.typical > 0 ? pc.typical : typ;
        r.name = "path(" + pc.quantity + ")@arc" + std::to_string(k) + ".s" + std::to_string(j);
        rows.push_back(std::move(r));
      }
    }
  }
  // Control rate limits: du/dt = (du/dtau) / T_f, so |U w'(tau)| <= r T_f is two linear rows,
  // U w' - r T_f <= 0 and U w' + r T_f >= 0 (one row with constant bounds when T_f is fixed).
  // Sampled at the knots and knot-interval midpoints of every arc, its own ends included: the
  // spline is C0 across arcs, so the rate on either side of a shared knot differs.
  for (int c = 0; c < nu; ++c) {
    const double r_lim = problem.controls[c].rate_limit;
    if (!std::isfinite(r_lim)) continue;
    for (int k = 0; k < N; ++k) {
      const auto ts = path_taus(arcs[k].tau0, arcs[k].tau1, 2 * (nk - 1), true);
      for (size_t j = 0; j < ts.size(); ++j) {
        Eigen::VectorXd wd;
        control_weights(k, ts[j], &wd);
        const std::string name =
            "rate(" + problem.controls[c].name + ")@arc" + std::to_string(k) + ".s" + std::to_string(j);
        for (int side : {-1, 1}) {
          if (idx_time < 0 && side > 0) break;
          Row r;
          r.control_arc = k;
          r.control_comp = c;
          r.control_coef = 1.0;
          r.control_w = wd;
          r.typical = r_lim * time_typical();
          if (idx_time >= 0) {
            r.var = idx_time;
            r.var_coef = side * r_lim;  // -r T_f for the upper row, +r T_f for the lower one
            (side < 0 ? r.upper : r.lower) = 0.0;
            r.name = name + (side < 0 ? ".upper" : ".lower");
          } else {
            r.lower = -r_lim * problem.final_time.value;
            r.upper = r_lim * problem.final_time.value;
            r.name = name;
          }
          rows.push_back(std::move(r));
        }
      }
    }
  }
  // Names without list positions, so that they stay the same when a constraint is added (the
  // nacelle's initial row of a DNAC variant; carry_warm_start matches by name); a quantity bounded
  // twice at the same point gets "#2", "#3".
  {
    std::map<std::string, int> seen;
    for (Row& r : rows)
      if (const int n = ++seen[r.name]; n > 1) r.name += "#" + std::to_string(n);
  }
  // Objective terms.
  objective_terms.clear();
  for (const auto& mt : problem.mayer_terms) {
    const bool initial = mt.point == BoundaryPoint::kInitial;
    const int k = initial ? 0 : N - 1;
    const double t = initial ? 0.0 : 1.0;
    Quantity q = resolve(mt.quantity);
    ObjectiveTerm term;
    term.weight = mt.weight;
    if (q.kind == QuantityKind::kControl) {
      term.control_arc = k;
      term.control_comp = q.index;
      term.control_w = control_weights(k, t);
    } else {
      term.arc = k;
      term.o_index = quantity_index(k, q, t);
    }
    objective_terms.push_back(std::move(term));
  }
  for (auto& a : arcs) {
    for (const auto& lt : problem.lagrange_terms) {
      Quantity q = resolve(lt.output);
      auto it = std::find(a.quad_outputs.begin(), a.quad_outputs.end(), q.index);
      if (it == a.quad_outputs.end()) {
        a.quad_outputs.push_back(q.index);
        a.quad_weights.push_back(lt.weight);
      } else {
        a.quad_weights[it - a.quad_outputs.begin()] += lt.weight;
      }
    }
  }
  // Jacobian structure.
  nnz = 0;
  jac_rows.clear();
  jac_cols.clear();
  for (size_t ri = 0; ri < rows.size(); ++ri) {
    Row& r = rows[ri];
    std::vector<int> cols;
    if (r.arc >= 0) cols = arcs[r.arc].deps;
    if (r.var >= 0) cols.push_back(r.var);
    if (r.control_arc >= 0)
      for (int j = 0; j < nk; ++j)
        cols.push_back(knot_var(arcs[r.control_arc].first_knot + j, r.control_comp));
    std::sort(cols.begin(), cols.end());
    cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
    r.cols = cols;
    r.offset = nnz;
    auto pos = [&](int var) {
      return r.offset +
             static_cast<int>(std::lower_bound(r.cols.begin(), r.cols.end(), var) - r.cols.begin());
    };
    if (r.arc >= 0)
      for (int v : arcs[r.arc].deps) r.arc_pos.push_back(pos(v));
    if (r.var >= 0) r.var_pos = pos(r.var);
    if (r.control_arc >= 0)
      for (int j = 0; j < nk; ++j)
        r.control_pos.push_back(pos(knot_var(arcs[r.control_arc].first_knot + j, r.control_comp)));
    for (int c : r.cols) {
      jac_rows.push_back(static_cast<int>(ri));
      jac_cols.push_back(c);
    }
    nnz += static_cast<int>(r.cols.size());
  }
  rate_weight = problem.control_rate_weight.size() > 0 ? problem.control_rate_weight
                                                        : Eigen::MatrixXd::Zero(nu, nu);
  has_rate = nu > 0 && rate_weight.cwiseAbs().maxCoeff() > 0;
  work.assign(N, ArcWork{});
}

void ShootingTranscription::Impl::unpack(const Eigen::VectorXd& z, double* T,
                                         Eigen::VectorXd* x0) const {
  *T = idx_time >= 0 ? z(idx_time) : problem.final_time.value;
  x0->resize(nx);
  for (int c = 0; c < nx; ++c)
    (*x0)(c) = idx_x0[c] >= 0 ? z(idx_x0[c]) : problem.states[c].initial_value;
}

FlowStatus ShootingTranscription::Impl::integrate(int worker, int k, const Eigen::VectorXd& x_start,
                                                  const Eigen::MatrixXd& U, double T,
                                                  Eigen::VectorXd* o,
                                                  const std::vector<double>* extra_samples,
                                                  ArcSolution* raw) {
  const ArcPlan& a = arcs[k];
  ++n_flow;
  if (!(T > 0) || !std::isfinite(T)) {
    ++n_fail;
    return FlowStatus::failure("final time " + std::to_string(T) + " is not positive");
  }
  ArcRequest req;
  req.t_start = a.tau0 * T;
  req.t_end = a.tau1 * T;
  const auto& taus = extra_samples ? *extra_samples : a.sample_tau;
  req.sample_times.resize(taus.size());
  for (size_t j = 0; j < taus.size(); ++j)
    req.sample_times[j] = std::min(std::max(taus[j] * T, req.t_start), req.t_end);
  if (!extra_samples) req.quadrature_outputs = a.quad_outputs;
  ArcSolution local;
  ArcSolution& sol = raw ? *raw : local;
  FlowStatus st;
  try {
    ArcControl control(req.t_start, req.t_end, U);
    st = flows[worker]->integrate_arc(x_start, control, req, &sol);
  } catch (const std::exception& e) {
    st = FlowStatus::failure(std::string("flow map threw: ") + e.what());
  }
  if (st.ok) {
    const int ns = static_cast<int>(req.sample_times.size());
    if (sol.x_end.size() != nx || sol.sampled_states.rows() != nx ||
        sol.sampled_states.cols() != ns || sol.sampled_outputs.rows() != ny ||
        sol.sampled_outputs.cols() != ns ||
        sol.quadratures.size() != static_cast<int>(req.quadrature_outputs.size()))
      st = FlowStatus::failure("flow map returned mis-sized arc solution");
    else if (!sol.x_end.allFinite())
      st = FlowStatus::failure("flow map returned a non-finite end state");
  }
  if (!st.ok) {
    ++n_fail;
    st.message = "arc " + std::to_string(k) + ": " + st.message;
    return st;
  }
  if (o && !extra_samples) {
    o->resize(nx + a.num_outputs());
    o->head(nx) = sol.x_end;
    for (size_t j = 0; j < a.items.size(); ++j) {
      const ArcItem& it = a.items[j];
      (*o)(nx + j) = it.is_output ? sol.sampled_outputs(it.index, it.sample)
                                  : sol.sampled_states(it.index, it.sample);
    }
    o->tail(a.quad_outputs.size()) = sol.quadratures;
    if (!o->allFinite()) {
      ++n_fail;
      return FlowStatus::failure("arc " + std::to_string(k) + ": non-finite sampled output");
    }
  }
  return st;
}

void ShootingTranscription::Impl::compose_start(const Eigen::VectorXd& z, int k,
                                                const Eigen::VectorXd& x0,
                                                Eigen::VectorXd* x_start) const {
  if (k == 0) {
    *x_start = x0;
    return;
  }
  x_start->resize(nx);
  for (int c = 0; c < nx; ++c)
    (*x_start)(c) = glued[c] ? z(node_var(k, c)) : work[k - 1].o(c);
}

bool ShootingTranscription::Impl::nominal(const Eigen::VectorXd& z) {
  double T;
  Eigen::VectorXd x0;
  unpack(z, &T, &x0);
  std::vector<FlowStatus> status(N);
  if (!any_carried) {
    for (int k = 0; k < N; ++k) compose_start(z, k, x0, &work[k].x_start);
    parallel_for(N, options.num_threads, [&](int k, int w) {
      status[k] = integrate(w, k, work[k].x_start, arc_knots(z, k), T, &work[k].o);
    });
  } else {
    for (int k = 0; k < N; ++k) {
      compose_start(z, k, x0, &work[k].x_start);
      status[k] = integrate(0, k, work[k].x_start, arc_knots(z, k), T, &work[k].o);
      if (!status[k].ok) break;
    }
  }
  for (int k = 0; k < N; ++k)
    if (!status[k].ok) {
      message = status[k].message.empty() ? "flow map failed" : status[k].message;
      return false;
    }
  return true;
}

double ShootingTranscription::Impl::rate_penalty(const Eigen::VectorXd& z, Eigen::VectorXd* grad,
                                                 Eigen::MatrixXd* grad_by_arc) const {
  if (!has_rate) return 0.0;
  double T, R = 0.0;
  Eigen::VectorXd x0;
  unpack(z, &T, &x0);
  // 3-point Gauss-Legendre on [0, 1]: exact for the quartic integrand of each knot interval.
  const double gx[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
  const double gw[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  Eigen::VectorXd w(nk), wd(nk);
  for (int k = 0; k < N; ++k) {
    Eigen::MatrixXd U = arc_knots(z, k);
    ArcControl c(arcs[k].tau0, arcs[k].tau1, U);
    const double h = (arcs[k].tau1 - arcs[k].tau0) / (nk - 1);
    Eigen::MatrixXd gU = Eigen::MatrixXd::Zero(nu, nk);
    double Rk = 0.0;
    for (int i = 0; i < nk - 1; ++i)
      for (int q = 0; q < 3; ++q) {
        const double t = arcs[k].tau0 + (i + gx[q]) * h;
        c.basis(t, w, wd);
        Eigen::VectorXd ut = U * wd;  // du/dtau
        Eigen::VectorXd Wu = rate_weight * ut;
        Rk += gw[q] * h * ut.dot(Wu);
        if (grad || grad_by_arc) gU += (2.0 * gw[q] * h) * Wu * wd.transpose();
      }
    R += Rk;
    for (int j = 0; j < nk; ++j)
      for (int m = 0; m < nu; ++m) {
        const int v = knot_var(arcs[k].first_knot + j, m);
        if (grad) (*grad)(v) += gU(m, j) / (T * T);
        if (grad_by_arc) (*grad_by_arc)(v, k) += gU(m, j) / (T * T);
      }
    if (grad_by_arc && idx_time >= 0) (*grad_by_arc)(idx_time, k) += -2.0 * Rk / (T * T * T);
  }
  const double value = R / (T * T);
  if (grad && idx_time >= 0) (*grad)(idx_time) += -2.0 * value / T;
  return value;
}

ShootingTranscription::ShootingTranscription(const OptimalControlProblem& problem,
                                             const FlowMap& flow, ShootingMethod method,
                                             const TranscriptionOptions& options)
    : impl_(std::make_unique<Impl>()) {
  validate_problem(problem, flow);
  if (options.num_threads < 1)
    throw std::invalid_argument("ShootingTranscription: num_threads must be >= 1, got " +
                                std::to_string(options.num_threads));
  if (!(std::isfinite(options.relative_step) && options.relative_step >= 0))
    throw std::invalid_argument("ShootingTranscription: relative_step must be finite and >= 0");
  impl_->problem = problem;
  impl_->method = method;
  impl_->options = options;
  impl_->output_names = flow.output_names();
  for (int t = 0; t < options.num_threads; ++t) impl_->flows.push_back(flow.clone());
  impl_->build();
}

ShootingTranscription::~ShootingTranscription() = default;

int ShootingTranscription::num_variables() const { return impl_->nz; }
int ShootingTranscription::num_constraints() const { return static_cast<int>(impl_->rows.size()); }
int ShootingTranscription::num_gluing_constraints() const { return impl_->num_gluing; }
int ShootingTranscription::num_jacobian_nonzeros() const { return impl_->nnz; }
const std::vector<int>& ShootingTranscription::jacobian_rows() const { return impl_->jac_rows; }
const std::vector<int>& ShootingTranscription::jacobian_cols() const { return impl_->jac_cols; }
const std::string& ShootingTranscription::message() const { return impl_->message; }

std::string ShootingTranscription::variable_name(int j) const {
  const Impl& m = *impl_;
  if (j < 0 || j >= m.nz) throw std::out_of_range("variable_name: index out of range");
  if (j == m.idx_time) return "final_time";
  for (int c = 0; c < m.nx; ++c)
    if (m.idx_x0[c] == j) return "initial." + m.problem.states[c].name;
  if (j < m.node_offset) {
    const int r = j - m.knot_offset;
    return "knot[" + std::to_string(r / m.nu) + "]." + m.problem.controls[r % m.nu].name;
  }
  const int r = j - m.node_offset;
  const int i = r / m.n_glued + 1, g = r % m.n_glued;
  for (int c = 0; c < m.nx; ++c)
    if (m.glued_pos[c] == g) return "node[" + std::to_string(i) + "]." + m.problem.states[c].name;
  return "?";
}

std::string ShootingTranscription::constraint_name(int i) const {
  if (i < 0 || i >= num_constraints()) throw std::out_of_range("constraint_name: index out of range");
  return impl_->rows[i].name;
}

void ShootingTranscription::variable_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  const Impl& m = *impl_;
  lower->setConstant(m.nz, -kInfinity);
  upper->setConstant(m.nz, kInfinity);
  if (m.idx_time >= 0) {
    (*lower)(m.idx_time) = m.problem.final_time.lower;
    (*upper)(m.idx_time) = m.problem.final_time.upper;
  }
  for (int c = 0; c < m.nx; ++c)
    if (m.idx_x0[c] >= 0) {
      const StateSpec& s = m.problem.states[c];
      (*lower)(m.idx_x0[c]) = std::max(s.initial_lower, s.lower);
      (*upper)(m.idx_x0[c]) = std::min(s.initial_upper, s.upper);
    }
  for (int g = 0; g < m.num_knots; ++g)
    for (int u = 0; u < m.nu; ++u) {
      (*lower)(m.knot_var(g, u)) = m.problem.controls[u].lower;
      (*upper)(m.knot_var(g, u)) = m.problem.controls[u].upper;
    }
  for (int i = 1; i < m.N; ++i)
    for (int c = 0; c < m.nx; ++c)
      if (m.glued[c]) {
        (*lower)(m.node_var(i, c)) = m.problem.states[c].lower;
        (*upper)(m.node_var(i, c)) = m.problem.states[c].upper;
      }
}

void ShootingTranscription::constraint_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  const int m = num_constraints();
  lower->resize(m);
  upper->resize(m);
  for (int i = 0; i < m; ++i) {
    (*lower)(i) = impl_->rows[i].lower;
    (*upper)(i) = impl_->rows[i].upper;
  }
}

Eigen::VectorXd ShootingTranscription::variable_typical() const {
  const Impl& m = *impl_;
  Eigen::VectorXd t(m.nz);
  if (m.idx_time >= 0) t(m.idx_time) = m.time_typical();
  for (int c = 0; c < m.nx; ++c)
    if (m.idx_x0[c] >= 0) t(m.idx_x0[c]) = m.problem.states[c].typical;
  for (int g = 0; g < m.num_knots; ++g)
    for (int u = 0; u < m.nu; ++u) t(m.knot_var(g, u)) = m.problem.controls[u].typical;
  for (int i = 1; i < m.N; ++i)
    for (int c = 0; c < m.nx; ++c)
      if (m.glued[c]) t(m.node_var(i, c)) = m.problem.states[c].typical;
  return t;
}

Eigen::VectorXd ShootingTranscription::constraint_typical() const {
  Eigen::VectorXd t(num_constraints());
  for (int i = 0; i < num_constraints(); ++i) t(i) = impl_->rows[i].typical;
  return t;
}

double ShootingTranscription::objective_typical() const { return impl_->problem.objective_typical; }

Eigen::VectorXd ShootingTranscription::initial_point(const InitialGuess& guess) const {
  Impl& m = *impl_;
  Eigen::VectorXd z = Eigen::VectorXd::Zero(m.nz);
  const double T = guess.final_time > 0 ? guess.final_time : m.problem.final_time.value;
  if (m.idx_time >= 0) z(m.idx_time) = T;
  if (guess.initial_state.size() != 0 && guess.initial_state.size() != m.nx)
    throw std::invalid_argument("initial_point: initial_state has size " +
                                std::to_string(guess.initial_state.size()) + ", expected n_x = " +
                                std::to_string(m.nx));
  Eigen::VectorXd x0(m.nx);
  for (int c = 0; c < m.nx; ++c) {
    x0(c) = m.problem.states[c].initial_value;
    if (m.idx_x0[c] >= 0 && guess.initial_state.size() == m.nx) x0(c) = guess.initial_state(c);
    if (m.idx_x0[c] >= 0) z(m.idx_x0[c]) = x0(c);
  }
  // Knots.
  if (guess.knot_values.size() != 0 &&
      (guess.knot_values.rows() != m.nu || guess.knot_values.cols() != m.num_knots))
    throw std::invalid_argument("initial_point: knot_values is " +
                                std::to_string(guess.knot_values.rows()) + "x" +
                                std::to_string(guess.knot_values.cols()) + ", expected n_u x " +
                                "num_knots = " + std::to_string(m.nu) + "x" +
                                std::to_string(m.num_knots));
  Eigen::VectorXd ktau = knot_tau();
  for (int g = 0; g < m.num_knots; ++g) {
    Eigen::VectorXd u(m.nu);
    if (guess.knot_values.size() != 0) {
      u = guess.knot_values.col(g);
    } else if (guess.control) {
      u = guess.control(ktau(g));
      if (u.size() != m.nu)
        throw std::invalid_argument("initial_point: control guess returned size " +
                                    std::to_string(u.size()) + ", expected n_u = " +
                                    std::to_string(m.nu));
    } else {
      for (int j = 0; j < m.nu; ++j) u(j) = m.problem.controls[j].guess;
    }
    for (int j = 0; j < m.nu; ++j) z(m.knot_var(g, j)) = u(j);
  }
  // Node states.
  if (guess.node_states.size() != 0 &&
      (guess.node_states.rows() != m.nx || guess.node_states.cols() != m.N + 1))
    throw std::invalid_argument("initial_point: node_states must be n_x x (N+1) = " +
                                std::to_string(m.nx) + "x" + std::to_string(m.N + 1));
  if (m.n_glued > 0 && m.N > 1) {
    Eigen::MatrixXd nodes(m.nx, m.N + 1);
    if (guess.node_states.size() != 0) {
      nodes = guess.node_states;
    } else if (guess.state) {
      for (int i = 0; i <= m.N; ++i) {
        Eigen::VectorXd x = guess.state(m.tau[i]);
        if (x.size() != m.nx)
          throw std::invalid_argument("initial_point: state guess returned size " +
                                      std::to_string(x.size()) + ", expected n_x = " +
                                      std::to_string(m.nx));
        nodes.col(i) = x;
      }
    } else {
      // Forward simulation with the guessed controls; after a failure, hold the last state.
      Eigen::VectorXd x = x0, o;
      nodes.col(0) = x;
      bool ok = true;
      for (int k = 0; k < m.N; ++k) {
        if (ok) {
          ok = m.integrate(0, k, x, m.arc_knots(z, k), T, &o).ok;
          if (ok) x = o.head(m.nx);
        }
        nodes.col(k + 1) = x;
      }
    }
    for (int i = 1; i < m.N; ++i)
      for (int c = 0; c < m.nx; ++c)
        if (m.glued[c]) z(m.node_var(i, c)) = nodes(c, i);
  }
  Eigen::VectorXd lo, hi;
  variable_bounds(&lo, &hi);
  return z.cwiseMax(lo).cwiseMin(hi);
}

bool ShootingTranscription::evaluate(const Eigen::VectorXd& z, double* objective,
                                     Eigen::VectorXd* constraints) {
  Impl& m = *impl_;
  if (z.size() != m.nz)
    throw std::invalid_argument("ShootingTranscription::evaluate: z has size " +
                                std::to_string(z.size()) + ", expected " + std::to_string(m.nz));
  if (!(m.eval_valid && m.eval_z.size() == z.size() && m.eval_z == z)) {
    const auto t0 = Clock::now();
    m.eval_valid = false;
    ++m.n_func;
    bool ok = z.allFinite() && m.nominal(z);
    if (!z.allFinite()) m.message = "non-finite NLP variables";
    if (ok) {
      double T;
      Eigen::VectorXd x0;
      m.unpack(z, &T, &x0);
      double J = m.problem.final_time_weight * T;
      for (const auto& t : m.objective_terms) {
        if (t.arc >= 0) J += t.weight * m.work[t.arc].o(t.o_index);
        else J += t.weight * (m.arc_knots(z, t.control_arc).row(t.control_comp) * t.control_w)(0);
      }
      for (int k = 0; k < m.N; ++k) {
        const auto& a = m.arcs[k];
        const int q0 = m.nx + static_cast<int>(a.items.size());
        for (size_t q = 0; q < a.quad_outputs.size(); ++q)
          J += a.quad_weights[q] * m.work[k].o(q0 + q);
      }
      J += m.rate_penalty(z, nullptr);
      m.eval_g.resize(m.rows.size());
      for (size_t i = 0; i < m.rows.size(); ++i) {
        const Row& r = m.rows[i];
        double v = 0;
        if (r.arc >= 0) v += r.arc_coef * m.arc_term(r, m.work[r.arc].o);
        if (r.var >= 0) v += r.var_coef * z(r.var);
        if (r.control_arc >= 0)
          v += r.control_coef *
               (m.arc_knots(z, r.control_arc).row(r.control_comp) * r.control_w)(0);
        m.eval_g(i) = v;
      }
      m.eval_objective = J;
      m.eval_z = z;
      m.eval_valid = true;
    }
    m.t_func += seconds_since(t0);
    if (!ok) return false;
  }
  if (objective) *objective = m.eval_objective;
  if (constraints) *constraints = m.eval_g;
  return true;
}

bool ShootingTranscription::jacobian(const Eigen::VectorXd& z, Eigen::VectorXd* objective_gradient,
                                     Eigen::VectorXd* jacobian_values, Eigen::MatrixXd* objective_gradient_by_arc) {
  Impl& m = *impl_;
  if (!evaluate(z, nullptr, nullptr)) return false;
  const auto t0 = Clock::now();
  ++m.n_jac;
  double T;
  Eigen::VectorXd x0;
  m.unpack(z, &T, &x0);
  const int np = m.nx + m.nk * m.nu + 1;
  // Jobs: (arc, local column).
  struct Job {
    int arc, col;
  };
  std::vector<Job> jobs;
  for (int k = 0; k < m.N; ++k) {
    ArcWork& w = m.work[k];
    w.G.setZero(m.nx + m.arcs[k].num_outputs(), np);
    for (int c = 0; c < m.nx; ++c) {
      const bool carried = k > 0 && !m.glued[c];
      if (carried && m.options.neglect_carried_sensitivities) continue;
      if (k > 0 || m.idx_x0[c] >= 0) jobs.push_back({k, c});
    }
    for (int p = 0; p < m.nk * m.nu; ++p) jobs.push_back({k, m.nx + p});
    if (m.idx_time >= 0) jobs.push_back({k, np - 1});
  }
  const bool central = m.options.scheme == FiniteDifference::kCentral;
  std::vector<FlowStatus> status(jobs.size());
  parallel_for(static_cast<int>(jobs.size()), m.options.num_threads, [&](int i, int worker) {
    const int k = jobs[i].arc, p = jobs[i].col;
    ArcWork& w = m.work[k];
    Eigen::VectorXd xs = w.x_start;
    Eigen::MatrixXd U = m.arc_knots(z, k);
    double Tp = T;
    double* v;
    double h;
    if (p < m.nx) {
      v = &xs(p);
      h = m.step_for(*v, m.problem.states[p].typical, m.problem.states[p].perturbation);
    } else if (p < np - 1) {
      const int j = (p - m.nx) / m.nu, c = (p - m.nx) % m.nu;
      v = &U(c, j);
      h = m.step_for(*v, m.problem.controls[c].typical, m.problem.controls[c].perturbation);
    } else {
      v = &Tp;
      h = m.step_for(T, m.time_typical(), 0.0);
    }
    const double v0 = *v;
    const double h_plus = (v0 + h) - v0, h_minus = v0 - (v0 - h);  // exactly representable steps
    Eigen::VectorXd o_plus, o_minus;
    *v = v0 + h_plus;
    const FlowStatus plus = m.integrate(worker, k, xs, U, Tp, &o_plus);
    if (plus.ok && !central) {
      w.G.col(p) = (o_plus - w.o) / h_plus;
      return;
    }
    // The other side: the central difference's second point, or the way round a flow map that
    // fails just above the point (a table edge, a blow-up): a one-sided difference from below,
    // of the same order as the forward one.
    *v = v0 - h_minus;
    const FlowStatus minus = m.integrate(worker, k, xs, U, Tp, &o_minus);
    if (plus.ok && minus.ok) {
      w.G.col(p) = (o_plus - o_minus) / (h_plus + h_minus);
    } else if (plus.ok || minus.ok) {
      w.G.col(p) = plus.ok ? (o_plus - w.o) / h_plus : (w.o - o_minus) / h_minus;
      ++m.n_recovered;
    } else {
      status[i] = FlowStatus::failure(plus.message + "; stepped the other way: " + minus.message);
    }
  });
  for (const auto& s : status)
    if (!s.ok) {
      m.message = s.message;
      m.t_jac += seconds_since(t0);
      return false;
    }
  // Chain rule along the arcs.
  const auto t_chain0 = Clock::now();
  for (int k = 0; k < m.N; ++k) {
    const ArcPlan& a = m.arcs[k];
    ArcWork& w = m.work[k];
    const int nd = static_cast<int>(a.deps.size());
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(m.nx, nd);
    for (int c = 0; c < m.nx; ++c) {
      if (a.start_dep_pos[c] >= 0) {
        S(c, a.start_dep_pos[c]) = 1.0;
      } else if (k > 0 && !m.glued[c] && !m.options.neglect_carried_sensitivities) {
        const Eigen::MatrixXd& Dp = m.work[k - 1].D;
        for (size_t j = 0; j < a.prev_dep_pos.size(); ++j) S(c, a.prev_dep_pos[j]) = Dp(c, j);
      }
    }
    w.D.noalias() = w.G.leftCols(m.nx) * S;
    for (int p = 0; p < m.nk * m.nu; ++p) w.D.col(a.knot_dep_pos[p]) += w.G.col(m.nx + p);
    if (a.time_dep_pos >= 0) w.D.col(a.time_dep_pos) += w.G.col(np - 1);
  }
  if (jacobian_values) {
    jacobian_values->setZero(m.nnz);
    for (const Row& r : m.rows) {
      if (r.arc >= 0) {
        const Eigen::MatrixXd& D = m.work[r.arc].D;
        for (size_t j = 0; j < r.arc_pos.size(); ++j)
          (*jacobian_values)(r.arc_pos[j]) += r.arc_coef * m.arc_term(r, D.col(static_cast<Eigen::Index>(j)));
      }
      if (r.var >= 0) (*jacobian_values)(r.var_pos) += r.var_coef;
      for (size_t j = 0; j < r.control_pos.size(); ++j)
        (*jacobian_values)(r.control_pos[j]) += r.control_coef * r.control_w(j);
    }
  }
  if (objective_gradient || objective_gradient_by_arc) {
    Eigen::VectorXd gr = Eigen::VectorXd::Zero(m.nz);
    Eigen::MatrixXd by_arc;
    if (objective_gradient_by_arc) by_arc.setZero(m.nz, m.N);
    if (m.idx_time >= 0) gr(m.idx_time) += m.problem.final_time_weight;  // linear: in no arc's share
    auto add = [&](int k, int var, double value) {
      gr(var) += value;
      if (objective_gradient_by_arc) by_arc(var, k) += value;
    };
    auto add_arc_row = [&](int k, int o_index, double weight) {
      const auto& deps = m.arcs[k].deps;
      const Eigen::MatrixXd& D = m.work[k].D;
      for (size_t j = 0; j < deps.size(); ++j) add(k, deps[j], weight * D(o_index, j));
    };
    for (const auto& t : m.objective_terms) {
      if (t.arc >= 0) {
        add_arc_row(t.arc, t.o_index, t.weight);
      } else {
        for (int j = 0; j < m.nk; ++j)
          add(t.control_arc, m.knot_var(m.arcs[t.control_arc].first_knot + j, t.control_comp),
              t.weight * t.control_w(j));
      }
    }
    for (int k = 0; k < m.N; ++k) {
      const auto& a = m.arcs[k];
      const int q0 = m.nx + static_cast<int>(a.items.size());
      for (size_t q = 0; q < a.quad_outputs.size(); ++q)
        add_arc_row(k, q0 + static_cast<int>(q), a.quad_weights[q]);
    }
    m.rate_penalty(z, &gr, objective_gradient_by_arc ? &by_arc : nullptr);
    if (objective_gradient) *objective_gradient = gr;
    if (objective_gradient_by_arc) *objective_gradient_by_arc = std::move(by_arc);
  }
  m.t_chain += seconds_since(t_chain0);
  m.t_jac += seconds_since(t0);
  return true;
}

bool ShootingTranscription::trajectory(const Eigen::VectorXd& z, int samples_per_arc,
                                       Trajectory* out, double max_interval) {
  Impl& m = *impl_;
  if (samples_per_arc < 1)
    throw std::invalid_argument("trajectory: samples_per_arc must be >= 1");
  if (!(std::isfinite(max_interval) && max_interval >= 0))
    throw std::invalid_argument("trajectory: max_interval must be finite and >= 0");
  if (!evaluate(z, nullptr, nullptr)) return false;
  double T;
  Eigen::VectorXd x0;
  m.unpack(z, &T, &x0);
  // Equally spaced samples, and on the last arc also the samples of the terminal means (so the
  // history shows what those rows constrain).
  std::vector<std::vector<double>> arc_taus(static_cast<size_t>(m.N));
  int nt = 0;
  for (int k = 0; k < m.N; ++k) {
    std::vector<double>& taus = arc_taus[static_cast<size_t>(k)];
    int n = samples_per_arc;
    if (max_interval > 0)
      n = std::max(n, static_cast<int>(std::ceil((m.arcs[k].tau1 - m.arcs[k].tau0) * T / max_interval * (1.0 - 1e-12))));
    taus = Impl::path_taus(m.arcs[k].tau0, m.arcs[k].tau1, n, k == 0);
    if (k == m.N - 1)
      for (const auto& bc : m.problem.boundary_constraints)
        for (double t : terminal_mean_taus(bc)) taus.push_back(t);
    std::sort(taus.begin(), taus.end());
    taus.erase(std::unique(taus.begin(), taus.end(), [](double a, double b) { return std::abs(a - b) <= 1e-13; }),
               taus.end());
    nt += static_cast<int>(taus.size());
  }
  out->time.resize(nt);
  out->states.resize(m.nx, nt);
  out->controls.resize(m.nu, nt);
  out->outputs.resize(m.ny, nt);
  int col = 0;
  for (int k = 0; k < m.N; ++k) {
    const auto& a = m.arcs[k];
    const std::vector<double>& taus = arc_taus[static_cast<size_t>(k)];
    ArcSolution sol;
    Eigen::MatrixXd U = m.arc_knots(z, k);
    FlowStatus st = m.integrate(0, k, m.work[k].x_start, U, T, nullptr, &taus, &sol);
    if (!st.ok) {
      m.message = st.message;
      return false;
    }
    ArcControl ctau(a.tau0, a.tau1, U);
    for (size_t j = 0; j < taus.size(); ++j, ++col) {
      out->time(col) = taus[j] * T;
      out->states.col(col) = sol.sampled_states.col(j);
      out->outputs.col(col) = sol.sampled_outputs.col(j);
      out->controls.col(col) = ctau.value(taus[j]);
    }
  }
  return true;
}

Eigen::MatrixXd ShootingTranscription::node_states() const {
  const Impl& m = *impl_;
  Eigen::MatrixXd nodes(m.nx, m.N + 1);
  for (int k = 0; k < m.N; ++k) nodes.col(k) = m.work[k].x_start;
  nodes.col(m.N) = m.work[m.N - 1].o.head(m.nx);
  return nodes;
}

Eigen::MatrixXd ShootingTranscription::knot_values(const Eigen::VectorXd& z) const {
  const Impl& m = *impl_;
  if (z.size() != m.nz)
    throw std::invalid_argument("ShootingTranscription::knot_values: z has size " +
                                std::to_string(z.size()) + ", expected " + std::to_string(m.nz));
  Eigen::MatrixXd U(m.nu, m.num_knots);
  for (int g = 0; g < m.num_knots; ++g)
    for (int u = 0; u < m.nu; ++u) U(u, g) = z(m.knot_var(g, u));
  return U;
}

std::vector<std::vector<int>> ShootingTranscription::arc_variables() const {
  const Impl& m = *impl_;
  std::vector<std::vector<int>> out(static_cast<size_t>(m.N));
  for (int k = 0; k < m.N; ++k) {
    std::vector<int>& v = out[static_cast<size_t>(k)];
    if (m.idx_time >= 0) v.push_back(m.idx_time);
    for (int j = 0; j < m.nk; ++j)
      for (int u = 0; u < m.nu; ++u) v.push_back(m.knot_var(m.arcs[k].first_knot + j, u));
    for (int c = 0; c < m.nx; ++c) {
      if (k == 0 && m.idx_x0[c] >= 0) v.push_back(m.idx_x0[c]);
      if (k > 0 && m.glued[c]) v.push_back(m.node_var(k, c));
    }
    std::sort(v.begin(), v.end());
  }
  return out;
}

std::vector<int> ShootingTranscription::constraint_arc() const {
  std::vector<int> out;
  for (const Row& r : impl_->rows) out.push_back(r.arc >= 0 ? r.arc : r.control_arc);
  return out;
}

Eigen::VectorXd ShootingTranscription::knot_tau() const {
  const Impl& m = *impl_;
  Eigen::VectorXd t(m.num_knots);
  for (int k = 0; k < m.N; ++k)
    for (int j = 0; j < m.nk; ++j)
      t(k * (m.nk - 1) + j) =
          j == m.nk - 1 ? m.tau[k + 1] : m.tau[k] + j * (m.tau[k + 1] - m.tau[k]) / (m.nk - 1);
  return t;
}

double ShootingTranscription::final_time(const Eigen::VectorXd& z) const {
  if (z.size() != impl_->nz)
    throw std::invalid_argument("ShootingTranscription::final_time: z has size " +
                                std::to_string(z.size()) + ", expected " +
                                std::to_string(impl_->nz));
  return impl_->idx_time >= 0 ? z(impl_->idx_time) : impl_->problem.final_time.value;
}

EvaluationCounters ShootingTranscription::counters() const {
  EvaluationCounters c;
  c.flowmap_evaluations = impl_->n_flow;
  c.flowmap_failures = impl_->n_fail;
  c.flowmap_failures_recovered = impl_->n_recovered;
  c.function_evaluations = impl_->n_func;
  c.jacobian_evaluations = impl_->n_jac;
  c.function_seconds = impl_->t_func;
  c.jacobian_seconds = impl_->t_jac;
  c.chain_rule_seconds = impl_->t_chain;
  return c;
}

}  // namespace proprotor::optim
