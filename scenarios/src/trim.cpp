// Periodic free-flight trim (see trim.h and docs/trim_simulation.md).
#include "proprotor/scenarios/trim.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "proprotor/multibody/ode_integrator.h"
#include "proprotor/scenarios/units.h"

namespace proprotor::scenarios {

using multibody::kLeft;
using multibody::kRight;
using multibody::PilotInputs;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity_mps2 = 9.80665;

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Body-fixed X-Y-Z angles (Simbody's Free mobilizer) of R = Rx(a) Ry(b) Rz(c).
Eigen::Vector3d BodyXyzFromRotation(const Eigen::Matrix3d& R) {
  const double b = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
  return {std::atan2(-R(1, 2), R(2, 2)), b, std::atan2(-R(0, 1), R(0, 0))};
}

PilotInputs PilotFromUnknowns(const Vector6d& z, const TrimCondition& c) {
  PilotInputs p;
  p.collective.value = z[0];
  p.longitudinal.value = z[1];
  p.lateral.value = z[2];
  p.pedal.value = z[3];
  p.nacelle_rad.value = c.nacelle_rad;
  p.flap_rad = c.flap_rad;
  return p;
}

/// What one evaluation of r(z) produced.
struct Evaluation {
  bool ok = false;
  std::string message;
  Vector6d residual = Vector6d::Zero();
  double periodicity = 0.0;
  int revolutions = 0;
  long rhs_evaluations = 0;
  Eigen::VectorXd orbit_state;
  std::vector<std::string> state_names;
  std::array<double, 2> thrust_N{}, torque_Nm{}, power_W{}, lambda0{}, download_N{}, tilt_x{}, tilt_y{};
  std::array<Eigen::Vector3d, 2> blade_pitch{};
  double rotor_speed_radps = 0.0;
};

class TrimProblem {
 public:
  TrimProblem(const multibody::VehicleConfig& vehicle, const AircraftOptions& options, const TrimCondition& c,
              const TrimOptions& o)
      : vehicle_(vehicle), options_(options), c_(c), o_(o) {
    weight_N_ = vehicle.aircraft.total.mass_kg * kGravity_mps2;
    const double V = c.speed_mps;
    velocity_E_ = Eigen::Vector3d(V, 0.0, -c.climb_mps);
  }

  Eigen::Matrix3d Attitude(const Vector6d& z) const { return RotationFromEuler321(z[5], z[4], -c_.sideslip_rad); }
  /// The trim assembly at the attitude of z.
  AircraftOptions AssemblyOptions(const Vector6d& z) const {
    AircraftOptions ao = options_;
    TrimPose pose;
    pose.R_EB = Attitude(z);
    pose.height_m = c_.height_m;
    pose.velocity_E_mps = velocity_E_;
    ao.trim_pose = pose;
    return ao;
  }
  const Eigen::Vector3d& velocity_E() const { return velocity_E_; }
  double weight_N() const { return weight_N_; }

  /// r(z), integrating the rotor from `seed` (a trim-assembly state; empty: rest) to periodicity.
  Evaluation Evaluate(const Vector6d& z, const Eigen::VectorXd& seed, int min_revolutions, int max_revolutions,
                      double periodicity_tolerance) const {
    Evaluation e;
    Aircraft aircraft(vehicle_, AssemblyOptions(z));
    const PilotInputs pilot = PilotFromUnknowns(z, c_);
    const int n = aircraft.num_states();
    Eigen::VectorXd x = seed.size() == n ? seed : aircraft.InitialState(c_.nacelle_rad, weight_N_ / 2);
    const double omega = aircraft.ReferenceRotorSpeed(c_.nacelle_rad);
    e.rotor_speed_radps = omega;
    const double period = 2 * kPi / omega;

    // Tolerances per state group: rtol on every state, atol scaled to each group's magnitude.
    const auto& info = aircraft.model().state_info();
    multibody::OdeOptions oo;
    oo.method = multibody::OdeOptions::Method::kBdf;
    oo.relative_tolerance = o_.relative_tolerance;
    oo.linear_solver = multibody::OdeOptions::LinearSolver::kEigenDense;  // 9x faster LU (docs/performance.md)
    oo.absolute_tolerance.resize(n);
    std::vector<int> periodic;           // states that must repeat (all but the azimuths)
    std::vector<double> periodic_scale;  // rates on Ω (per revolution)
    for (int i = 0; i < n; ++i) {
      const std::string& name = info[static_cast<size_t>(i)].name;
      const bool rate = info[static_cast<size_t>(i)].unit == "rad/s";
      const bool azimuth = name.find(".azimuth") != std::string::npos;
      oo.absolute_tolerance[i] = o_.relative_tolerance * 0.01;
      if (!azimuth) {
        periodic.push_back(i);
        periodic_scale.push_back(rate ? omega : 1.0);
      }
      e.state_names.push_back(name);
    }
    oo.max_num_steps = 50000;
    multibody::OdeIntegrator ode(
        n, [&](double t, const Eigen::VectorXd& xs, Eigen::VectorXd& xd) { aircraft.CalcStateDerivative(t, xs, pilot, &xd); },
        oo);
    const int ns = o_.samples_per_revolution;
    // One revolution from x0 (restarted at t = 0: the trim assembly is autonomous); the
    // external loads averaged over it when `loads` is not null.
    auto revolution = [&](const Eigen::VectorXd& x0, Eigen::VectorXd* x1, Vector6d* loads) -> bool {
      ode.Reset(0.0, x0);
      if (loads) loads->setZero();
      for (int k = 1; k <= ns; ++k) {
        const double t = period * k / ns;
        const multibody::OdeStatus st = ode.AdvanceTo(t, x1);
        if (!st.ok()) {
          e.rhs_evaluations += ode.statistics().num_rhs_evaluations;
          e.message = std::string("rotor orbit integration failed (") + multibody::OdeStatus::CodeName(st.code) +
                      ") at t = " + std::to_string(st.t_s) + " s of a revolution: " + st.message;
          return false;
        }
        if (loads) {
          const ExternalLoads l = aircraft.CalcExternalLoads(t, *x1, pilot);
          loads->head<3>() += l.force_E_N / ns;
          loads->tail<3>() += l.moment_ref_E_Nm / ns;
        }
      }
      e.rhs_evaluations += ode.statistics().num_rhs_evaluations;  // counters restart at Reset
      ++e.revolutions;
      return true;
    };
    const int np = static_cast<int>(periodic.size());
    auto defect = [&](const Eigen::VectorXd& x0, const Eigen::VectorXd& x1) {
      Eigen::VectorXd d(np);  // scaled: rad, rad per revolution (rates on Omega), lambda
      for (int j = 0; j < np; ++j) d[j] = (x1[periodic[j]] - x0[periodic[j]]) / periodic_scale[j];
      return d;
    };
    Eigen::VectorXd x1(n);
    Vector6d loads;
    // Transient revolutions first (the well-damped modes die out), then chord-Newton shooting on
    // the periodic states: x <- x + (I - Phi)^-1 (P(x) - x), Phi the monodromy matrix of one
    // revolution (finite differences, computed once per trim and reused: chord method).
    for (int rev = 0; rev < min_revolutions; ++rev) {
      if (!revolution(x, &x1, nullptr)) return e;
      x = x1;
    }
    bool fresh_monodromy = false;
    double last_norm = std::numeric_limits<double>::infinity();
    for (int it = 0;; ++it) {
      if (!revolution(x, &x1, &loads)) return e;
      const Eigen::VectorXd d = defect(x, x1);
      e.periodicity = d.cwiseAbs().maxCoeff();
      e.residual.head<3>() = loads.head<3>() / weight_N_;
      e.residual.tail<3>() = loads.tail<3>() / (weight_N_ * vehicle_.rotor.radius_m);
      if (o_.verbose) std::cerr << "  orbit " << it << ": periodicity " << e.periodicity << ", r = " << e.residual.transpose() << '\n';
      if (e.periodicity < periodicity_tolerance || e.revolutions >= max_revolutions) break;
      if (!monodromy_lu_ || (e.periodicity > 0.7 * last_norm && !fresh_monodromy)) {
        // Phi by forward differences of the periodic states (scaled), one revolution each.
        Eigen::MatrixXd Phi(np, np);
        for (int j = 0; j < np; ++j) {
          Eigen::VectorXd xp = x;
          const double h = 1e-6 * periodic_scale[j];
          xp[periodic[j]] += h;
          Eigen::VectorXd xp1(n);
          if (!revolution(xp, &xp1, nullptr)) return e;
          Phi.col(j) = (defect(xp, xp1) + Eigen::VectorXd::Unit(np, j) * (h / periodic_scale[j]) - d) /
                       (h / periodic_scale[j]);
        }
        // Phi.col(j) above is d(x1)/d(x0_j) in scaled units: defect + perturbation = x1 change.
        monodromy_lu_ = std::make_shared<Eigen::PartialPivLU<Eigen::MatrixXd>>(Eigen::MatrixXd::Identity(np, np) - Phi);
        fresh_monodromy = true;
        if (o_.verbose) std::cerr << "  monodromy: " << np << " columns, revolutions so far " << e.revolutions << '\n';
      } else {
        fresh_monodromy = false;
      }
      last_norm = e.periodicity;
      const Eigen::VectorXd step = monodromy_lu_->solve(d);
      x = x1;  // the azimuth advanced by one revolution; the periodic states get the Newton update
      for (int j = 0; j < np; ++j) x[periodic[j]] = x[periodic[j]] - d[j] * periodic_scale[j] + step[j] * periodic_scale[j];
    }
    if (e.periodicity >= o_.periodicity_tolerance && max_revolutions >= o_.max_revolutions) {
      std::ostringstream m;
      m << "rotor states not periodic after " << e.revolutions << " revolutions (change " << e.periodicity << ")";
      e.message = m.str();
    }
    x = x1;
    e.ok = true;
    e.orbit_state = x;
    return e;
  }

  /// Revolution averages of the rotor outputs along the orbit starting at e.orbit_state.
  void Describe(const Vector6d& z, Evaluation* e) const {
    Aircraft aircraft(vehicle_, AssemblyOptions(z));
    const PilotInputs pilot = PilotFromUnknowns(z, c_);
    const double period = 2 * kPi / e->rotor_speed_radps;
    multibody::OdeOptions oo;
    oo.relative_tolerance = o_.relative_tolerance;
    oo.linear_solver = multibody::OdeOptions::LinearSolver::kEigenDense;
    oo.absolute_tolerance = Eigen::VectorXd::Constant(1, o_.relative_tolerance * 0.01);
    multibody::OdeIntegrator ode(
        aircraft.num_states(),
        [&](double t, const Eigen::VectorXd& xs, Eigen::VectorXd& xd) { aircraft.CalcStateDerivative(t, xs, pilot, &xd); },
        oo);
    ode.Reset(0.0, e->orbit_state);
    const int ns = o_.samples_per_revolution;
    Eigen::VectorXd x = e->orbit_state;
    for (int side : {kRight, kLeft}) {
      const auto i = static_cast<size_t>(side);
      e->thrust_N[i] = e->torque_Nm[i] = e->power_W[i] = e->lambda0[i] = e->download_N[i] = 0;
      e->tilt_x[i] = e->tilt_y[i] = 0;
    }
    for (int k = 0; k < ns; ++k) {
      const double t = period * k / ns;
      if (k > 0 && !ode.AdvanceTo(t, &x).ok()) break;
      const AircraftOutputs out = aircraft.CalcOutputs(t, x, pilot);
      for (int side : {kRight, kLeft}) {
        const auto i = static_cast<size_t>(side);
        e->thrust_N[i] += out.rotor[i].thrust_N / ns;
        e->torque_Nm[i] += out.rotor[i].torque_Nm / ns;
        e->power_W[i] += out.rotor[i].power_W / ns;
        e->lambda0[i] += out.rotor[i].inflow_state[0] / ns;
        e->download_N[i] += out.download_N[i] / ns;
        e->tilt_x[i] += out.disc_tilt_rad[i].x() * 180 / kPi / ns;
        e->tilt_y[i] += out.disc_tilt_rad[i].y() * 180 / kPi / ns;
        e->blade_pitch[i] = out.inputs.swashplate[i].angle_rad;
      }
    }
  }

  /// Starting unknowns from momentum theory (helicopter mode) or a propeller estimate.
  Vector6d InitialGuess() const {
    multibody::FlightControlMixer mixer(vehicle_);
    const multibody::RotorConfig& r = vehicle_.rotor;
    const double area = kPi * r.radius_m * r.radius_m;
    const double rho = 1.225;
    const double sigma = r.num_blades * r.blade.chord_m(0.7) * r.radius_m / area;  // chord at 0.7 R
    const double sin_nu = std::sin(c_.nacelle_rad);
    const double q = 0.5 * rho * c_.speed_mps * c_.speed_mps;
    const double S = vehicle_.wing.area_m2;
    // Wing first (conversion and airplane mode): it carries up to 65 % of the weight at up to
    // C_L 1.2, the pitch attitude set by a lift slope of about 4.4 /rad; the rotors carry the rest
    // (helicopter mode: all of it, the wing's lift there is small and the download acts).
    double lift = 0.0, pitch = 0.0;
    if (c_.nacelle_rad < 1.4 && q > 0 && S > 0) {
      lift = std::min(c_.nacelle_rad < 0.1 ? weight_N_ : 0.65 * weight_N_, 1.2 * q * S);
      pitch = std::clamp(lift / (q * S) / 4.4 - 1.3 * kPi / 180 - vehicle_.wing.incidence_rad, -0.1, 0.25);
    }
    const double thrust = std::max(0.03 * weight_N_, (weight_N_ - lift) / 2);
    const double omega_R_gov = GovernedRotorSpeed(vehicle_, options_.propulsion, c_.nacelle_rad) * r.radius_m;
    const double ct = thrust / (rho * area * omega_R_gov * omega_R_gov);
    const double v_axial = c_.speed_mps * std::cos(c_.nacelle_rad + pitch) + c_.climb_mps * sin_nu;
    const double lambda = v_axial / omega_R_gov + std::sqrt(ct / 2);
    const double theta75 = 6 * ct / (sigma * 5.7) + std::atan(lambda / 0.75) + 0.5 * lambda * (sin_nu > 0.9 ? 1 : 0);
    const double theta0 = theta75 - r.blade.twist_rad(0.75);
    const double c0 = mixer.CollectiveAngle(0.0, c_.nacelle_rad), c1 = mixer.CollectiveAngle(1.0, c_.nacelle_rad);
    Vector6d z = Vector6d::Zero();
    z[0] = std::clamp((theta0 - c0) / (c1 - c0), 0.02, 0.98);
    z[4] = pitch;
    return z;
  }

 private:
  const multibody::VehicleConfig& vehicle_;
  const AircraftOptions& options_;
  /// LU of (I - Phi) for the chord iteration of the periodic orbit, shared by all evaluations.
  mutable std::shared_ptr<const Eigen::PartialPivLU<Eigen::MatrixXd>> monodromy_lu_;

 public:
  std::shared_ptr<const Eigen::PartialPivLU<Eigen::MatrixXd>> monodromy() const { return monodromy_lu_; }
  void set_monodromy(std::shared_ptr<const Eigen::PartialPivLU<Eigen::MatrixXd>> lu) const { monodromy_lu_ = std::move(lu); }
  TrimCondition c_;
  TrimOptions o_;
  double weight_N_ = 0;
  Eigen::Vector3d velocity_E_;
};

void CheckCondition(const TrimCondition& c) {
  auto fail = [](const std::string& m) { throw std::invalid_argument("trim: " + m); };
  if (!std::isfinite(c.speed_mps) || c.speed_mps < 0 || c.speed_mps > 200)
    fail("speed: expected a true airspeed in [0, 200] m/s (0-389 kt), got " + std::to_string(c.speed_mps) + " m/s");
  if (!std::isfinite(c.climb_mps) || std::abs(c.climb_mps) > 30) fail("climb: expected |rate of climb| <= 30 m/s");
  if (!std::isfinite(c.sideslip_rad) || std::abs(c.sideslip_rad) > 0.35) fail("sideslip: expected |beta| <= 20 deg");
  if (!(c.height_m > 0) || !std::isfinite(c.height_m)) fail("height: expected H > 0 m above ground");
  if (!(c.nacelle_rad >= 0 && c.nacelle_rad <= kPi / 2 + 0.1)) fail("nacelle: expected an angle in [0, 95] deg");
}
}  // namespace

Eigen::Matrix3d RotationFromEuler321(double phi, double theta, double psi) {
  return (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TrimResult Trim(const multibody::VehicleConfig& vehicle, const AircraftOptions& options, const TrimCondition& condition,
                const TrimOptions& o, const TrimResult* guess) {
  CheckCondition(condition);
  const auto wall0 = std::chrono::steady_clock::now();
  TrimProblem problem(vehicle, options, condition, o);
  TrimResult result;
  result.condition = condition;

  Vector6d z = problem.InitialGuess();
  Eigen::VectorXd orbit;
  Eigen::Matrix<double, 6, 6> J;
  bool have_jacobian = false;
  bool jacobian_fresh = false;  // computed by differences at the current z (not Broyden/inherited)
  if (guess && guess->orbit_state.size() > 0) {
    z << guess->pilot.collective.value, guess->pilot.longitudinal.value, guess->pilot.lateral.value,
        guess->pilot.pedal.value, guess->pitch_rad, guess->roll_rad;
    orbit = guess->orbit_state;
    problem.set_monodromy(guess->orbit_monodromy_lu);
    J = guess->jacobian;
    have_jacobian = guess->has_jacobian;
  }
  auto log = [&](const std::string& m) {
    if (o.verbose) std::cerr << "trim " << condition.speed_mps << " m/s: " << m << '\n';
  };
  if (o.verbose) std::cerr << "trim: initial z = " << z.transpose() << '\n';
  Evaluation base = problem.Evaluate(z, orbit, orbit.size() ? 0 : o.min_revolutions, o.max_revolutions, o.periodicity_tolerance);
  result.revolutions += base.revolutions;
  result.rhs_evaluations += base.rhs_evaluations;
  const Vector6d steps = (Vector6d() << o.fd_step_pilot, o.fd_step_pilot, o.fd_step_pilot, o.fd_step_pilot,
                          o.fd_step_angle_rad, o.fd_step_angle_rad)
                             .finished();
  int it = 0;
  for (; it <= o.max_iterations; ++it) {
    if (!base.ok) break;
    const double norm = base.residual.cwiseAbs().maxCoeff();  // convergence: max norm
    const double merit = base.residual.norm();                // line search: 2-norm (smooth)
    {
      std::ostringstream m;
      m << "iteration " << it << ": residual " << norm << ", periodicity " << base.periodicity << ", "
        << base.revolutions << " rev, z = " << z.transpose();
      log(m.str());
    }
    if (norm < o.residual_tolerance && base.periodicity < o.periodicity_tolerance) break;
    if (it == o.max_iterations) break;
    if (!have_jacobian) {
      for (int j = 0; j < 6; ++j) {
        Vector6d zj = z;
        zj[j] += steps[j];
        const Evaluation ej = problem.Evaluate(zj, base.orbit_state, 0, o.jacobian_revolutions, o.jacobian_periodicity_tolerance);
        result.revolutions += ej.revolutions;
        result.rhs_evaluations += ej.rhs_evaluations;
        if (!ej.ok) {
          base.ok = false;
          base.message = "Jacobian column " + std::to_string(j) + ": " + ej.message;
          break;
        }
        J.col(j) = (ej.residual - base.residual) / steps[j];
      }
      if (!base.ok) break;
      have_jacobian = true;
      jacobian_fresh = true;
      if (o.verbose) std::cerr << "  Jacobian:\n" << J << '\n';
    }
    // Newton step, or, when it leaves the trust region (10 % of collective travel, 20 % of stick
    // travel, 3 deg of attitude per step), the Levenberg-Marquardt step in the same scaling that
    // just fits in it: the direction turns toward steepest descent instead of being cut short.
    const Vector6d max_step = (Vector6d() << 0.1, 0.2, 0.2, 0.2, 0.05, 0.05).finished();
    Vector6d dz = -J.colPivHouseholderQr().solve(base.residual);
    auto ratio = [&](const Vector6d& d) { return (d.cwiseAbs().array() / max_step.array()).maxCoeff(); };
    if (!(ratio(dz) <= 1.0)) {
      const Eigen::Matrix<double, 6, 6> D2 = max_step.cwiseInverse().cwiseAbs2().asDiagonal();
      const Eigen::Matrix<double, 6, 6> JtJ = J.transpose() * J;
      const Vector6d g = J.transpose() * base.residual;
      double mu = 1e-6 * JtJ.trace() / D2.trace();
      for (int k = 0; k < 60; ++k, mu *= 3.0) {
        dz = -(JtJ + mu * D2).ldlt().solve(g);
        if (ratio(dz) <= 1.0) break;
      }
      if (!(ratio(dz) <= 1.0)) dz /= ratio(dz);
    }
    if (o.verbose) std::cerr << "  step dz = " << dz.transpose() << '\n';
    // Backtracking on the 2-norm of the residual; the Broyden update keeps J current.
    double alpha = 1.0;
    Evaluation trial;
    bool accepted = false;
    for (int ls = 0; ls < 6; ++ls, alpha *= 0.5) {
      Vector6d zt = z + alpha * dz;
      zt[0] = std::clamp(zt[0], 0.0, 1.0);
      for (int j = 1; j < 4; ++j) zt[j] = std::clamp(zt[j], -1.0, 1.0);
      trial = problem.Evaluate(zt, base.orbit_state, 0, o.trial_revolutions, o.periodicity_tolerance);
      result.revolutions += trial.revolutions;
      result.rhs_evaluations += trial.rhs_evaluations;
      if (trial.ok && trial.periodicity < o.periodicity_tolerance &&
          trial.residual.norm() < (1 - 1e-4 * alpha) * merit) {
        const Vector6d s = zt - z;
        const Vector6d y = trial.residual - base.residual;
        J += (y - J * s) * s.transpose() / s.squaredNorm();
        jacobian_fresh = false;
        const double ratio = trial.residual.norm() / merit;
        if (ratio > 0.5) have_jacobian = false;  // slow progress: fresh Jacobian next time
        z = zt;
        base = trial;
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      if (jacobian_fresh) {
        base.ok = false;
        std::ostringstream m;
        m << "line search failed: no step reduces the residual (" << norm << ") even with a fresh Jacobian";
        if (z[0] <= 1e-9 || z[0] >= 1 - 1e-9) m << "; the collective lever is on its " << (z[0] <= 1e-9 ? "bottom" : "top") << " stop";
        base.message = m.str();
        break;
      }
      have_jacobian = false;  // retry with a fresh Jacobian
    }
  }
  result.iterations = it;
  result.jacobian = J;
  result.has_jacobian = have_jacobian;
  result.orbit_monodromy_lu = problem.monodromy();
  result.residual = base.residual.cwiseAbs().maxCoeff();
  result.residual_vector = base.residual;
  result.periodicity = base.periodicity;
  result.converged = base.ok && result.residual < o.residual_tolerance && base.periodicity < o.periodicity_tolerance;
  result.message = result.converged ? "" : (base.message.empty() ? "no convergence in " + std::to_string(it) +
                                                                       " iterations" : base.message);
  result.pilot = PilotFromUnknowns(z, condition);
  result.pitch_rad = z[4];
  result.roll_rad = z[5];
  result.yaw_rad = -condition.sideslip_rad;
  result.velocity_E_mps = problem.velocity_E();
  result.rotor_speed_radps = base.rotor_speed_radps;
  if (base.ok) {
    problem.Describe(z, &base);
    result.orbit_state = base.orbit_state;
    result.orbit_state_names = base.state_names;
  }
  for (int i = 0; i < 2; ++i) {
    result.thrust_N[i] = base.thrust_N[i];
    result.torque_Nm[i] = base.torque_Nm[i];
    result.power_W[i] = base.power_W[i];
    result.lambda0[i] = base.lambda0[i];
    result.download_N[i] = base.download_N[i];
    result.disc_tilt_aft_deg[i] = base.tilt_x[i];
    result.disc_tilt_starboard_deg[i] = base.tilt_y[i];
    result.blade_pitch_rad[i] = base.blade_pitch[i];
  }
  result.total_power_W = result.power_W[0] + result.power_W[1];
  const double eta = vehicle.propulsion.present ? vehicle.propulsion.transmission_efficiency : 1.0;
  result.engine_power_W = result.total_power_W / eta;
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

TrimResult TrimByContinuation(const multibody::VehicleConfig& vehicle, const AircraftOptions& options,
                              const TrimCondition& condition, const TrimOptions& trim_options, const TrimResult* start) {
  const double step_mps = 20 * kKnot, min_step_mps = step_mps / 8;
  // A direct trim is trusted only within 10 kt of its start (or of hover): from the default guess
  // the XV-15 at 20 and 30 kt (kappa_i 1.09, 500 ft) ran 30 iterations into no trim (collective
  // 18 deg, 3,451 hp, residual 6e-2), where the 20-kt step from the hover trim converges in 6.
  const double direct_mps = 10 * kKnot;
  const bool start_usable = start != nullptr && start->converged && start->orbit_state.size() > 0 &&
                            start->condition.nacelle_rad == condition.nacelle_rad &&
                            start->condition.flap_rad == condition.flap_rad &&
                            start->condition.climb_mps == condition.climb_mps &&
                            start->condition.sideslip_rad == condition.sideslip_rad &&
                            start->condition.height_m == condition.height_m;
  const double v0 = start_usable ? start->condition.speed_mps : 0.0;
  if (condition.nacelle_rad < 80 * kPi / 180 || std::abs(condition.speed_mps - v0) <= direct_mps)
    return Trim(vehicle, options, condition, trim_options, start_usable ? start : nullptr);
  TrimResult previous;
  if (start_usable) {
    previous = *start;
  } else {
    TrimCondition hover = condition;
    hover.speed_mps = 0.0;
    previous = Trim(vehicle, options, hover, trim_options);
    if (!previous.converged) {
      previous.message = "continuation stopped at hover: " + previous.message;
      return previous;
    }
  }
  double v = previous.condition.speed_mps;
  const double target = condition.speed_mps;
  const double n = std::ceil(std::abs(target - v) / step_mps);
  double h = (target - v) / n;  // signed step, m/s
  while (v != target) {
    TrimCondition c = condition;
    c.speed_mps = std::abs(target - v) <= std::abs(h) * (1 + 1e-9) ? target : v + h;
    TrimResult r = Trim(vehicle, options, c, trim_options, &previous);
    if (r.converged) {
      v = c.speed_mps;
      if (v == target) return r;
      previous = std::move(r);
    } else if (std::abs(h) > min_step_mps * (1 + 1e-9)) {
      h /= 2;  // nearer the last converged point
    } else {
      std::ostringstream m;
      m << "continuation stopped: converged up to " << v / (1852.0 / 3600.0) << " kt, no trim at "
        << c.speed_mps / (1852.0 / 3600.0) << " kt: " << r.message;
      r.message = m.str();
      return r;
    }
  }
  return previous;
}

Eigen::VectorXd FreeFlightState(const Aircraft& aircraft, const TrimResult& trim) {
  if (aircraft.options().trim_pose) throw std::invalid_argument("FreeFlightState: needs the free-flight assembly");
  if (trim.orbit_state.size() == 0) throw std::invalid_argument("FreeFlightState: the trim has no orbit state");
  const multibody::VehicleModel& model = aircraft.model();
  Eigen::VectorXd x = aircraft.InitialState(trim.condition.nacelle_rad, trim.thrust_N[0]);
  for (size_t i = 0; i < trim.orbit_state_names.size(); ++i) x[model.state_index(trim.orbit_state_names[i])] = trim.orbit_state[static_cast<Eigen::Index>(i)];
  const Eigen::Vector3d xyz = BodyXyzFromRotation(RotationFromEuler321(trim.roll_rad, trim.pitch_rad, trim.yaw_rad));
  const char* q[] = {"euler_x", "euler_y", "euler_z"};
  for (int k = 0; k < 3; ++k) x[model.state_index(std::string("fuselage.") + q[k])] = xyz[k];
  x[model.state_index("fuselage.x_E")] = 0.0;
  x[model.state_index("fuselage.y_E")] = 0.0;
  x[model.state_index("fuselage.z_E")] = -trim.condition.height_m;
  x[model.state_index("fuselage.vx_E")] = trim.velocity_E_mps.x();
  x[model.state_index("fuselage.vy_E")] = trim.velocity_E_mps.y();
  x[model.state_index("fuselage.vz_E")] = trim.velocity_E_mps.z();
  // Engines deliver each rotor's mean torque; the governor integral holds it at zero error.
  const multibody::Propulsion* p = aircraft.propulsion();
  Eigen::VectorXd e = p->SteadyStates(0.0);
  for (int side : {kRight, kLeft}) {
    e[multibody::Propulsion::kTorque + 2 * side] = trim.torque_Nm[static_cast<size_t>(side)];
    e[multibody::Propulsion::kGovernor + 2 * side] = trim.torque_Nm[static_cast<size_t>(side)];
  }
  x.segment(aircraft.propulsion_index(), multibody::Propulsion::kNumStates) = e;
  return x;
}

}  // namespace proprotor::scenarios
