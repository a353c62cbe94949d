#include "sim/emulation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/text.h"
#include "model/quarter_car.h"

namespace dampsel::sim {

void ActuatorLimits::Validate() const {
  if (!(force_limit_N > 0.0) || !(power_limit_W > 0.0) || !std::isfinite(bandwidth_hz)) {
    throw std::invalid_argument("actuator limits: force and power limits must be > 0, bandwidth finite");
  }
}

void EmulationOptions::Validate() const {
  actuator.Validate();
  if (!(substep_s > 0.0)) throw std::invalid_argument("emulation: substep must be > 0");
}

InverseDamper::InverseDamper(const DamperForce& damper, double mr, double vmax, int n) {
  for (int i = 0; i < n; ++i) {
    const double v = -vmax + 2.0 * vmax * i / (n - 1);
    double f = mr * damper(mr * v);
    if (!f_.empty()) f = std::max(f, f_.back() + 1.0 * (v - v_.back()));  // floor slope 1 N·s/m
    v_.push_back(v);
    f_.push_back(f);
  }
}

double InverseDamper::Velocity(double force) const {
  const std::size_t n = f_.size();
  if (force <= f_.front()) return v_.front() + (force - f_.front()) * (v_[1] - v_[0]) / (f_[1] - f_[0]);
  if (force >= f_.back()) return v_.back() + (force - f_.back()) * (v_[n - 1] - v_[n - 2]) / (f_[n - 1] - f_[n - 2]);
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(f_.begin(), f_.end(), force) - f_.begin()) - 1;
  return v_[i] + (force - f_[i]) * (v_[i + 1] - v_[i]) / (f_[i + 1] - f_[i]);
}

EmulationResult Emulate(const RideVehicle& vehicle, const DamperForce& candidate, const control::StateSpace& controller,
                        const road::RoadSignal& road, const EmulationOptions& o) {
  vehicle.Validate();
  o.Validate();
  controller.CheckShape();
  if (road.size() < 2) throw std::invalid_argument("emulation: the road needs at least two samples");
  const control::StateSpace h = model::PlantModel(vehicle.car);  // ξ form, inputs [z_r, F_c]
  const int nk = controller.states();
  const Eigen::Vector4d b_road = h.b.col(model::kRoad), b_act = h.b.col(model::kActuator);
  const Eigen::Matrix4d a = h.a;
  const Eigen::RowVector4d c_rel = h.c.row(model::kRel), c_fr = h.c.row(model::kPassiveForce), c_acc = h.c.row(model::kSprungAccel);
  const Eigen::RowVector4d c_relv = h.c.row(model::kRelVelocity);
  const double d_fr = h.d(model::kPassiveForce, model::kRoad), d_acc_r = h.d(model::kSprungAccel, model::kRoad);
  const double d_acc_f = h.d(model::kSprungAccel, model::kActuator), d_relv = h.d(model::kRelVelocity, model::kRoad);
  const double kbar = vehicle.car.suspension_stiffness_Npm;
  const InverseDamper inverse(candidate, vehicle.motion_ratio);
  const double tau = o.actuator.bandwidth_hz > 0.0 ? 1.0 / (2.0 * std::numbers::pi * o.actuator.bandwidth_hz) : 0.0;
  const double flim = o.actuator.force_limit_N;

  // State: ξ (4), x_ref (1), controller (nk), actuator force (1).
  const int n = 4 + 1 + nk + 1;
  // Bounded storage: no heap allocation in the RK4 stages.
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 24, 1>;
  if (n > 24) throw std::invalid_argument("emulation: the controller has more than 18 states");
  auto command = [&](const Vec& x) {
    const double e = c_rel.dot(x.head<4>()) - x(4);
    return (controller.c * x.segment(5, nk))(0) - controller.d(0, 0) * e;
  };
  auto deriv = [&](const Vec& x, double zr) {
    Vec dx(n);
    const double fa = x(n - 1), e = c_rel.dot(x.head<4>()) - x(4);
    dx.head<4>() = a * x.head<4>() + b_road * zr + b_act * fa;
    const double ftotal = c_fr.dot(x.head<4>()) + d_fr * zr + fa;
    dx(4) = inverse.Velocity(ftotal - kbar * x(4));
    dx.segment(5, nk) = controller.a * x.segment(5, nk) - controller.b.col(0) * e;
    const double cmd = std::clamp(command(x), -flim, flim);
    dx(n - 1) = tau > 0.0 ? (cmd - fa) / tau : 0.0;
    return dx;
  };
  EmulationResult r;
  const std::size_t samples = road.size();
  const int sub = std::max(1, static_cast<int>(std::lround(road.time_step_s / o.substep_s)));
  const double hs = road.time_step_s / sub;
  Vec x = Vec::Zero(n);
  for (std::size_t k = 0; k < samples; ++k) {
    const double zr = road.z_m[k];
    if (tau <= 0.0) x(n - 1) = std::clamp(command(x), -flim, flim);  // ideal actuator
    const double fa = x(n - 1);
    r.emulated.rel_m.push_back(c_rel.dot(x.head<4>()));
    r.emulated.body_accel_mps2.push_back(c_acc.dot(x.head<4>()) + d_acc_r * zr + d_acc_f * fa);
    r.emulated.actuator_force_N.push_back(fa);
    r.emulated.actuator_power_W.push_back(fa * (c_relv.dot(x.head<4>()) + d_relv * zr));
    if (k + 1 == samples) break;
    const double z1 = road.z_m[k + 1];
    for (int s = 0; s < sub; ++s) {
      const double za = zr + (z1 - zr) * s / sub, zm = zr + (z1 - zr) * (s + 0.5) / sub, zb = zr + (z1 - zr) * (s + 1.0) / sub;
      const Vec k1 = deriv(x, za);
      const Vec k2 = deriv(x + 0.5 * hs * k1, zm);
      const Vec k3 = deriv(x + 0.5 * hs * k2, zm);
      const Vec k4 = deriv(x + hs * k3, zb);
      x += hs / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      if (tau <= 0.0) x(n - 1) = std::clamp(command(x), -flim, flim);
    }
  }
  // The passive car with the candidate installed, on the same road and with
  // the emulation plant's own tyre and stops: the linear tyre of eq. (3) and
  // none, so that the error is the emulation's alone (contact loss and bump
  // stops are the passive ride's business, sim/ride_simulation.h).
  RideVehicle passive = vehicle;
  passive.tyre_lift_off = false;
  passive.bump_stops = false;
  const RideTrace ref = SimulateRide(passive, candidate, road);
  r.reference.rel_m = ref.rel_m;
  r.reference.body_accel_mps2 = ref.body_accel_mps2;
  auto rms_error = [](const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0, s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d += (a[i] - b[i]) * (a[i] - b[i]), s += b[i] * b[i];
    return s > 0 ? 100.0 * std::sqrt(d / s) : 0.0;
  };
  r.accel_error_pct = rms_error(r.emulated.body_accel_mps2, r.reference.body_accel_mps2);
  r.rel_error_pct = rms_error(r.emulated.rel_m, r.reference.rel_m);
  double sum2 = 0.0;
  for (std::size_t i = 0; i < samples; ++i) {
    r.peak_force_N = std::max(r.peak_force_N, std::abs(r.emulated.actuator_force_N[i]));
    r.peak_power_W = std::max(r.peak_power_W, std::abs(r.emulated.actuator_power_W[i]));
    sum2 += r.emulated.actuator_force_N[i] * r.emulated.actuator_force_N[i];
  }
  r.rms_force_N = std::sqrt(sum2 / static_cast<double>(samples));
  if (r.peak_force_N >= flim * (1.0 - 1e-9)) {
    r.emulatable = false;
    r.limit_broken = "actuator force limit " + ToText(flim) + " N";
  } else if (r.peak_power_W > o.actuator.power_limit_W) {
    r.emulatable = false;
    r.limit_broken = "actuator power limit " + ToText(o.actuator.power_limit_W) + " W (peak " + ToText(r.peak_power_W, 4) + " W)";
  }
  return r;
}

}  // namespace dampsel::sim
