#include "sim/ride_simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/errors.h"
#include "common/text.h"

namespace dampsel::sim {

DamperForce DamperForce::Linear(double c) {
  if (!(c >= 0.0) || !std::isfinite(c))
    throw std::invalid_argument("linear damping must be finite and >= 0, got " + ToText(c));
  DamperForce d;
  d.linear_ = c;
  d.max_slope_ = c;
  return d;
}

DamperForce DamperForce::FromCurve(const damper::Curve& curve, int n) {
  if (n < 3 || n % 2 == 0) throw InternalError("damper table: an odd number of points >= 3");
  DamperForce d;
  d.curve_ = curve;
  d.compression_limit_ = curve.compression.max_speed_mps();
  d.rebound_limit_ = curve.rebound.max_speed_mps();
  d.vmax_ = std::min(d.compression_limit_, d.rebound_limit_);
  d.inv_step_ = static_cast<double>(n - 1) / (2.0 * d.vmax_);
  d.last_index_ = static_cast<double>(n - 1);
  d.table_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) d.table_[static_cast<std::size_t>(i)] = curve.At(-d.vmax_ + i / d.inv_step_).force_N;
  for (std::size_t i = 0; i + 1 < d.table_.size(); ++i)
    d.max_slope_ = std::max(d.max_slope_, std::abs(d.table_[i + 1] - d.table_[i]) * d.inv_step_);
  for (const double v : {-d.compression_limit_, d.rebound_limit_}) {  // the extrapolation, to twice the speed
    d.max_slope_ = std::max(d.max_slope_, std::abs(curve.At(2.0 * v).force_N - curve.At(v).force_N) / std::abs(v));
  }
  return d;
}

double DamperForce::Extrapolate(double v) const { return curve_->At(v).force_N; }

double DamperForce::ExtrapolatedProbability(double sigma_mps) const {
  if (table_.empty() || !(sigma_mps > 0.0)) return 0.0;
  const auto tail = [&](double limit) { return 0.5 * std::erfc(limit / (sigma_mps * std::sqrt(2.0))); };  // Φ(−limit/σ)
  return tail(compression_limit_) + tail(rebound_limit_);
}

void RideVehicle::Validate() const {
  car.Validate();
  auto positive = [](double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string(what) + " must be finite and > 0, got " + ToText(v));
  };
  positive(motion_ratio, "motion_ratio");
  positive(travel_compression_m, "travel_compression_m");
  positive(travel_extension_m, "travel_extension_m");
  positive(bump_stop_rate_Npm, "bump_stop_rate_Npm");
  positive(gravity_mps2, "gravity_mps2");
}

namespace {

struct State {
  double zs, zu, vs, vu;
};

State Step(const State& s, const State& d, double a) {
  return State{s.zs + a * d.zs, s.zu + a * d.zu, s.vs + a * d.vs, s.vu + a * d.vu};
}

}  // namespace

int RideSubsteps(const RideVehicle& veh, const DamperForce& damper, double h) {
  const model::QuarterCar& c = veh.car;
  const double stiffness =
      c.tyre_stiffness_Npm + c.suspension_stiffness_Npm + (veh.bump_stops ? veh.bump_stop_rate_Npm : 0.0);
  const double lambda = veh.motion_ratio * veh.motion_ratio * damper.max_slope_Nspm() *
                            (1.0 / c.sprung_mass_kg + 1.0 / c.unsprung_mass_kg) +
                        c.tyre_damping_Nspm / c.unsprung_mass_kg + std::sqrt(stiffness / c.unsprung_mass_kg);
  const double substeps = StableRk4Substeps(h, lambda);
  if (!(substeps <= kMaxRideSubsteps)) {  // also NaN; and before the cast, which could overflow
    throw std::invalid_argument("ride: too stiff to simulate: the damper's steepest rate, " +
                                ToText(damper.max_slope_Nspm(), 3) + " N·s/m, between the " +
                                ToText(c.sprung_mass_kg, 3) + " kg body and the " + ToText(c.unsprung_mass_kg, 3) +
                                " kg wheel, and the wheel's springs, " + ToText(stiffness, 3) +
                                " N/m (tyre, suspension and bump stops), make the fastest mode " + ToText(lambda, 3) +
                                " 1/s, which needs " + ToText(substeps, 3) + " RK4 substeps per road step of " +
                                ToText(h) + " s (at most " + ToText(kMaxRideSubsteps) + ")");
  }
  return std::max(1, static_cast<int>(substeps));
}

RideTrace SimulateRide(const RideVehicle& veh, const DamperForce& damper, const road::RoadSignal& road) {
  veh.Validate();
  if (road.size() < 2) throw std::invalid_argument("ride: the road needs at least two samples");
  const double ms = veh.car.sprung_mass_kg, mu = veh.car.unsprung_mass_kg, ks = veh.car.suspension_stiffness_Npm;
  const double kt = veh.car.tyre_stiffness_Npm, bt = veh.car.tyre_damping_Nspm, mr = veh.motion_ratio;
  const double fstatic = veh.static_tyre_load_N(), h = road.time_step_s;
  const double comp_limit = -veh.travel_compression_m, ext_limit = veh.travel_extension_m, kbs = veh.bump_stop_rate_Npm;
  const bool stops = veh.bump_stops, lift_off = veh.tyre_lift_off;

  struct Out {
    State d;
    double accel, tyre, rel;
    bool contact;
    bool extrapolated;
  };
  auto deriv = [&](const State& x, double zr, double vr) {
    const double rel = x.zs - x.zu, relv = x.vs - x.vu, dv = mr * relv;
    double fs = ks * rel + mr * damper(dv);
    if (stops) fs += rel < comp_limit ? kbs * (rel - comp_limit) : rel > ext_limit ? kbs * (rel - ext_limit) : 0.0;
    double ft = kt * (zr - x.zu) + bt * (vr - x.vu);
    const bool contact = !lift_off || ft > -fstatic;
    if (!contact) ft = -fstatic;  // the tyre cannot pull: total tyre force 0
    const double as = -fs / ms;
    return Out{{x.vs, x.vu, as, (fs + ft) / mu}, as, ft, rel, contact, damper.IsExtrapolated(dv)};
  };

  RideTrace tr;
  tr.time_step_s = h;
  const std::size_t n = road.size();
  tr.rel_m.resize(n);
  tr.body_accel_mps2.resize(n);
  tr.tyre_force_dyn_N.resize(n);
  tr.in_contact.resize(n);
  State x{0.0, 0.0, 0.0, bt * road.z_m[0] / mu};  // the step onto z_r(0): its tyre-damping impulse
  const int sub = RideSubsteps(veh, damper, h);
  const double hs = h / sub, inv_sub = 1.0 / sub;
  for (std::size_t k = 0; k < n; ++k) {
    const double zr = road.z_m[k], vr = road.zdot_mps[k];
    const Out o = deriv(x, zr, vr);
    tr.rel_m[k] = o.rel;
    tr.body_accel_mps2[k] = o.accel;
    tr.tyre_force_dyn_N[k] = o.tyre;
    tr.in_contact[k] = o.contact ? 1 : 0;
    tr.extrapolated_samples += o.extrapolated ? 1 : 0;
    if (k + 1 == n) break;
    const double zr1 = road.z_m[k + 1], vr1 = road.zdot_mps[k + 1];
    for (int j = 0; j < sub; ++j) {  // the road linear between samples
      const double a = j * inv_sub, b = (j + 1.0) * inv_sub, m = 0.5 * (a + b);
      const double za = zr + a * (zr1 - zr), va = vr + a * (vr1 - vr);
      // One substep keeps the midpoint as it always was, bit for bit.
      const double zm = sub == 1 ? 0.5 * (zr + zr1) : zr + m * (zr1 - zr);
      const double vm = sub == 1 ? 0.5 * (vr + vr1) : vr + m * (vr1 - vr);
      const double zb = j + 1 == sub ? zr1 : zr + b * (zr1 - zr), vb = j + 1 == sub ? vr1 : vr + b * (vr1 - vr);
      const State k1 = j == 0 ? o.d : deriv(x, za, va).d;
      const State k2 = deriv(Step(x, k1, 0.5 * hs), zm, vm).d;
      const State k3 = deriv(Step(x, k2, 0.5 * hs), zm, vm).d;
      const State k4 = deriv(Step(x, k3, hs), zb, vb).d;
      x.zs += hs / 6.0 * (k1.zs + 2 * k2.zs + 2 * k3.zs + k4.zs);
      x.zu += hs / 6.0 * (k1.zu + 2 * k2.zu + 2 * k3.zu + k4.zu);
      x.vs += hs / 6.0 * (k1.vs + 2 * k2.vs + 2 * k3.vs + k4.vs);
      x.vu += hs / 6.0 * (k1.vu + 2 * k2.vu + 2 * k3.vu + k4.vu);
    }
  }
  return tr;
}

}  // namespace dampsel::sim
