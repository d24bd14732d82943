#include "proprotor/scenarios/pilot_law.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "proprotor/optim/control_spline.h"

namespace proprotor::scenarios {

namespace {

int IndexOf(const std::vector<std::string>& names, const std::string& name, const char* what) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::invalid_argument(std::string("FlyPilotLaw: the flow map has no ") + what + " '" + name + "'");
  return static_cast<int>(it - names.begin());
}

// Integrates [t0, t1] with the control linear from ua to ub; on success *x is the end state, *y
// the outputs there and *y_start (if not null) the outputs at t0.
optim::FlowStatus Segment(optim::FlowMap& flow, double t0, double t1, const Eigen::VectorXd& ua, const Eigen::VectorXd& ub,
                          Eigen::VectorXd* x, Eigen::VectorXd* y, Eigen::VectorXd* y_start = nullptr) {
  Eigen::MatrixXd knots(ua.size(), 2);
  knots.col(0) = ua;
  knots.col(1) = ub;
  optim::ArcRequest rq;
  rq.t_start = t0;
  rq.t_end = t1;
  rq.sample_times = {t0, t1};
  optim::ArcSolution sol;
  const optim::FlowStatus st = flow.integrate_arc(*x, optim::ArcControl(t0, t1, knots), rq, &sol);
  if (st.ok) {
    *x = sol.x_end;
    *y = sol.sampled_outputs.col(1);
    if (y_start != nullptr) *y_start = sol.sampled_outputs.col(0);
  }
  return st;
}

}  // namespace

PilotLawFlight FlyPilotLaw(optim::FlowMap& flow, const Eigen::VectorXd& x0, const Eigen::VectorXd& u0,
                           const Eigen::VectorXd& u_lower, const Eigen::VectorXd& u_upper, double t_end_s,
                           const PilotLawOptions& o) {
  const std::vector<std::string> controls = flow.control_names();
  const std::vector<std::string> outputs = flow.output_names();
  const Eigen::Index nu = static_cast<Eigen::Index>(controls.size());
  if (u0.size() != nu || u_lower.size() != nu || u_upper.size() != nu)
    throw std::invalid_argument("FlyPilotLaw: u0 and the limits need one value per flow-map control");
  // Channel j drives regulated quantity j: collective -> NR, lateral -> p, longitudinal -> q, pedal -> r.
  const std::array<int, 4> ch = {IndexOf(controls, "collective", "control"), IndexOf(controls, "lateral", "control"),
                                 IndexOf(controls, "longitudinal", "control"), IndexOf(controls, "pedal", "control")};
  const std::array<int, 4> rate = {IndexOf(outputs, "NR_pct", "output"), IndexOf(outputs, "p_degps", "output"),
                                   IndexOf(outputs, "q_degps", "output"), IndexOf(outputs, "r_degps", "output")};
  const int i_phi = IndexOf(outputs, "phi_deg", "output");
  const int i_theta = IndexOf(outputs, "theta_deg", "output");
  const int i_nacelle = o.nacelle_change_rad != 0 ? IndexOf(controls, "nacelle", "control") : -1;

  PilotLawFlight f;
  // 1. Identification.
  const double T = o.identification_time_s;
  Eigen::VectorXd xb = x0, yb, y;  // y: outputs at t = 0
  optim::FlowStatus st = Segment(flow, 0.0, T, u0, u0, &xb, &yb, &y);
  if (!st.ok) {
    f.message = "identification flight with the starting controls failed: " + st.message;
    return f;
  }
  Eigen::Matrix4d B;
  for (int j = 0; j < 4; ++j) {
    Eigen::VectorXd u = u0;
    u[ch[j]] += o.identification_step;
    Eigen::VectorXd xj = x0, yj;
    st = Segment(flow, 0.0, T, u, u, &xj, &yj);
    if (!st.ok) {
      f.message = "identification flight of " + controls[static_cast<size_t>(ch[j])] + " failed: " + st.message;
      return f;
    }
    for (int i = 0; i < 4; ++i) B(i, j) = (yj[rate[i]] - yb[rate[i]]) / (o.identification_step * T);
  }
  f.effectiveness = B;
  const Eigen::FullPivLU<Eigen::Matrix4d> lu(B);
  if (!lu.isInvertible() || lu.rcond() < 1e-6) {
    std::ostringstream s;
    s << "control effectiveness not invertible (rcond " << lu.rcond() << "): B =\n" << B;
    f.message = s.str();
    return f;
  }

  // 2. Flight.
  const int n = std::max(1, static_cast<int>(std::ceil(t_end_s / o.update_interval_s - 1e-9)));
  const double dt = t_end_s / n;
  f.time_s.resize(n + 1);
  f.controls.resize(nu, n + 1);
  f.states.resize(x0.size(), n + 1);
  Eigen::VectorXd x = x0, u = u0;
  f.outputs.resize(y.size(), n + 1);
  constexpr double kDegPerRad = 180.0 / M_PI;
  const double nr0 = std::isnan(o.rotor_speed_target_pct) ? y[rate[0]] : o.rotor_speed_target_pct;
  const double nr1 = std::isnan(o.flare_rotor_speed_pct) ? nr0 : o.flare_rotor_speed_pct;
  const double th0 = y[i_theta] + o.pitch_change_rad * kDegPerRad;
  const double th1 = y[i_theta] + o.flare_pitch_change_rad * kDegPerRad;
  const double wN = o.rotor_speed_bandwidth_radps, wa = o.attitude_frequency_radps, z = o.attitude_damping;
  Eigen::Vector4d integral = Eigen::Vector4d::Zero();  // int e dt of NR (% s), phi, theta (deg s), int r dt (deg)
  for (int k = 0;; ++k) {
    const double t = k * dt;
    f.time_s[k] = t;
    f.controls.col(k) = u;
    f.states.col(k) = x;
    f.outputs.col(k) = y;
    if (k == n) break;
    // Smooth step over the first 3/4 of the flare (target rates 0 at both ends), then held: the
    // attitude loop lags its target by about 2 zeta / w_a = 1 s.
    const double sf = o.flare_s > 0 ? std::clamp((t - (t_end_s - o.flare_s)) / (0.75 * o.flare_s), 0.0, 1.0) : 0.0;
    const double w = sf * sf * (3 - 2 * sf);
    const Eigen::Vector4d e(y[rate[0]] - ((1 - w) * nr0 + w * nr1), y[i_phi], y[i_theta] - ((1 - w) * th0 + w * th1),
                            y[rate[3]]);
    integral += e * dt;
    Eigen::Vector4d a;
    a[0] = -wN * e[0] - 0.25 * wN * wN * integral[0];
    a[1] = -wa * wa * e[1] - 2 * z * wa * y[rate[1]] - 0.25 * wa * wa * wa * integral[1];
    a[2] = -wa * wa * e[2] - 2 * z * wa * y[rate[2]] - 0.25 * wa * wa * wa * integral[2];
    a[3] = -2 * z * wa * e[3] - 0.25 * wa * wa * integral[3];
    const Eigen::Vector4d du = lu.solve(a);
    Eigen::VectorXd un = u0;
    for (int j = 0; j < 4; ++j) un[ch[j]] += du[j];
    if (i_nacelle >= 0) {
      const double step = o.nacelle_rate_radps * dt;
      un[i_nacelle] = std::clamp(u0[i_nacelle] + (1 - w) * o.nacelle_change_rad, u[i_nacelle] - step, u[i_nacelle] + step);
    }
    un = un.cwiseMax(u_lower).cwiseMin(u_upper);
    st = Segment(flow, t, t + dt, u, un, &x, &y);
    if (!st.ok) {
      std::ostringstream s;
      s << "the pilot-law flight stopped at t = " << t << " s: " << st.message;
      f.message = s.str();
      f.time_s.conservativeResize(k + 1);
      f.controls.conservativeResize(Eigen::NoChange, k + 1);
      f.states.conservativeResize(Eigen::NoChange, k + 1);
      f.outputs.conservativeResize(Eigen::NoChange, k + 1);
      return f;
    }
    u = un;
  }
  f.ok = true;
  return f;
}

}  // namespace proprotor::scenarios
