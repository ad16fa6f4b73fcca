#include "plant_core.hpp"

#include <algorithm>
#include <cmath>

#include "auv/common/angles.hpp"

namespace auv::plant {

double VehicleTruth::psi() const { return wrap_pi(lateral(kPsi)); }

VehicleSimulator::VehicleSimulator(const VehicleParams& vehicle, const PlantParams& plant)
    : vehicle_(vehicle), plant_(plant), model_(build_lateral_model(vehicle, vehicle.speed_mps)) {
  if (plant.model == PlantModel::kNonlinear) nonlinear_ = build_nps_auv_model(vehicle);
  truth_.x = plant.x0_m;
  truth_.y = plant.y0_m;
  truth_.lateral(kPsi) = plant.psi0_rad;
  truth_.u = vehicle.speed_mps;  // the nonlinear model's equilibrium too: its shaft speed is set for it
  current_x_ = plant.current.speed_mps * std::cos(plant.current.direction_rad);
  current_y_ = plant.current.speed_mps * std::sin(plant.current.direction_rad);
}

StepReport VehicleSimulator::step(double command, double period_s) {
  const double limit = vehicle_.rudder_limit_rad;
  StepReport report;
  report.saturated = std::abs(command) > limit;
  const double target = std::clamp(command, -limit, limit);
  const int n = plant_.inner_steps;
  const double h = period_s / n;
  const double max_move = vehicle_.rudder_rate_limit_radps * h;

  double delta = truth_.rudder;
  for (int i = 0; i < n; ++i) {
    // The actuator slews towards the command, held constant within an inner step.
    delta += std::clamp(target - delta, -max_move, max_move);
    if (nonlinear_) nonlinear_step(delta, h);
    else linear_step(delta, h);
  }
  truth_.rudder = delta;
  truth_.t += period_s;
  report.rate_limited = delta != target;
  return report;
}

void VehicleSimulator::linear_step(double delta, double h) {
  const double U = truth_.u;

  // State for the integrator: lateral (5), then x, y. In an irrotational constant current the
  // hydrodynamics depend on the velocity through the water only; the current adds to the kinematics.
  using Vec7 = Eigen::Matrix<double, 7, 1>;
  auto deriv = [&](const Vec7& s, double delta) {
    Vec7 d;
    const Vector5 lat = s.head<5>();
    d.head<5>() = model_.A * lat + model_.B * delta;
    const double psi = lat(kPsi), v = lat(kV);
    d(5) = U * std::cos(psi) - v * std::sin(psi) + current_x_;
    d(6) = U * std::sin(psi) + v * std::cos(psi) + current_y_;
    return d;
  };

  Vec7 s;
  s << truth_.lateral, truth_.x, truth_.y;
  const Vec7 k1 = deriv(s, delta);
  const Vec7 k2 = deriv(s + 0.5 * h * k1, delta);
  const Vec7 k3 = deriv(s + 0.5 * h * k2, delta);
  const Vec7 k4 = deriv(s + h * k3, delta);
  s += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  truth_.lateral = s.head<5>();
  truth_.x = s(5);
  truth_.y = s(6);
}

void VehicleSimulator::nonlinear_step(double delta, double h) {
  // Velocities through the water, as in the linear plant; the current adds in the kinematics.
  NpsState s;
  s(nps::kU) = truth_.u;
  s(nps::kV) = truth_.lateral(kV);
  s(nps::kP) = truth_.lateral(kP);
  s(nps::kR) = truth_.lateral(kR);
  s(nps::kX) = truth_.x;
  s(nps::kY) = truth_.y;
  s(nps::kPhi) = truth_.lateral(kPhi);
  s(nps::kPsi) = truth_.lateral(kPsi);
  auto deriv = [&](const NpsState& x) { return nps_auv_derivative(*nonlinear_, x, delta, current_x_, current_y_); };
  const NpsState k1 = deriv(s);
  const NpsState k2 = deriv(s + 0.5 * h * k1);
  const NpsState k3 = deriv(s + 0.5 * h * k2);
  const NpsState k4 = deriv(s + h * k3);
  s += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  truth_.u = s(nps::kU);
  truth_.lateral(kV) = s(nps::kV);
  truth_.lateral(kP) = s(nps::kP);
  truth_.lateral(kR) = s(nps::kR);
  truth_.x = s(nps::kX);
  truth_.y = s(nps::kY);
  truth_.lateral(kPhi) = s(nps::kPhi);
  truth_.lateral(kPsi) = s(nps::kPsi);
}

double TargetModel::x(double t) const { return p_.x0_m + p_.speed_mps * std::cos(p_.heading_rad) * t; }
double TargetModel::y(double t) const { return p_.y0_m + p_.speed_mps * std::sin(p_.heading_rad) * t; }

Contact TargetModel::contact(double t, double vx, double vy) {
  Contact c;
  const double tx = x(t), ty = y(t);
  const double range = std::hypot(tx - vx, ty - vy);
  c.valid = p_.enabled && range <= p_.sonar_range_m;
  if (c.valid) {
    last_x_ = tx;
    last_y_ = ty;
  }
  c.x = last_x_;
  c.y = last_y_;
  c.range = std::hypot(c.x - vx, c.y - vy);
  c.bearing = std::atan2(c.y - vy, c.x - vx);
  return c;
}

Measurement MeasurementNoise::measure(const VehicleTruth& t) {
  Measurement m{t.x, t.y, t.psi(), t.lateral(kR)};
  if (!p_.enabled) return m;
  if (p_.position_correlation_s > 0) {
    // First-order Gauss-Markov: e[k+1] = a e[k] + sqrt(1 - a^2) sigma w, stationary from the start.
    const double a = std::exp(-p_.sample_period_s / p_.position_correlation_s);
    const double kick = drift_started_ ? std::sqrt(1 - a * a) : 1.0;
    const double keep = drift_started_ ? a : 0.0;
    drift_x_ = keep * drift_x_ + kick * p_.position_m * rng_.normal();
    drift_y_ = keep * drift_y_ + kick * p_.position_m * rng_.normal();
    drift_started_ = true;
    m.x += drift_x_;
    m.y += drift_y_;
  } else {
    m.x += p_.position_m * rng_.normal();
    m.y += p_.position_m * rng_.normal();
  }
  m.psi = wrap_pi(m.psi + p_.heading_rad * rng_.normal());
  m.r += p_.yaw_rate_radps * rng_.normal();
  return m;
}

RudderFailsafe::RudderFailsafe(double deadline_s, double period_s)
    : hold_ticks_(static_cast<int>(std::floor(deadline_s / period_s + 1e-9))) {}

RudderFailsafe::Decision RudderFailsafe::decide(bool received, double command) {
  Decision d;
  if (received) {
    missing_ = 0;
    last_ = command;
    d.command = command;
    return d;
  }
  ++missing_;
  // The last command, of tick k - missing, is missing * T old when period k starts: it may be held
  // while that age is within the deadline.
  if (missing_ <= hold_ticks_) {
    d.command = last_;
    return d;
  }
  d.command = 0.0;
  d.failsafe = true;
  ++failsafe_ticks_;
  return d;
}

AppliedCommand RudderFailsafe::applied(bool received, std::uint64_t seq, std::uint64_t writer, const Decision& d) {
  AppliedCommand a;
  if (d.failsafe) {
    a.none = true;
  } else if (received) {
    a = {seq, writer, false};
  } else {
    a = last_applied_;  // held: the last command flies one more period
  }
  if (received) last_applied_ = {seq, writer, false};
  return a;
}

}  // namespace auv::plant
