#include "verify/emulation.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>

#include "common/errors.h"
#include "common/numeric.h"
#include "common/text.h"
#include "model/quarter_car.h"
#include "ride/iso2631.h"

namespace dampsel::verify {

void ActuatorLimits::Validate() const {
  if (!(force_limit_N > 0.0))
    throw std::invalid_argument("actuator: the force limit must be > 0 N, got " + ToText(force_limit_N));
  if (!(power_limit_W > 0.0))
    throw std::invalid_argument("actuator: the power limit must be > 0 W, got " + ToText(power_limit_W));
  if (!(std::isfinite(bandwidth_hz) && bandwidth_hz >= 0.0)) {
    throw std::invalid_argument("actuator: the bandwidth must be finite and >= 0 Hz (0: ideal), got " +
                                ToText(bandwidth_hz));
  }
}

double ActuatorLimits::time_constant_s() const {
  return bandwidth_hz > 0.0 ? 1.0 / (2.0 * std::numbers::pi * bandwidth_hz) : 0.0;
}

void EmulationOptions::Validate() const {
  actuator.Validate();
  if (!(substep_s > 0.0)) throw std::invalid_argument("emulation: substep must be > 0");
  if (!(std::isfinite(sensor_noise_fraction) && sensor_noise_fraction >= 0.0 && sensor_noise_fraction <= 1.0)) {
    throw std::invalid_argument("emulation: sensor noise must be a fraction in [0, 1], got " +
                                ToText(sensor_noise_fraction));
  }
  if (!std::isnan(reference_stiffness_Npm) &&
      !(std::isfinite(reference_stiffness_Npm) && reference_stiffness_Npm > 0.0)) {
    throw std::invalid_argument("emulation: the reference stiffness must be > 0 N/m, got " +
                                ToText(reference_stiffness_Npm));
  }
}

double EmulationOptions::reference_stiffness(const model::QuarterCar& car) const {
  return std::isnan(reference_stiffness_Npm) ? car.suspension_stiffness_Npm : reference_stiffness_Npm;
}

InverseDamper::InverseDamper(const sim::DamperForce& damper, double mr, double vmax, int n) {
  std::vector<double> v, f;
  for (int i = 0; i < n; ++i) {
    const double vi = -vmax + 2.0 * vmax * i / (n - 1);
    double fi = mr * damper(mr * vi);
    if (!f.empty()) fi = std::max(fi, f.back() + 1.0 * (vi - v.back()));  // floor slope 1 N·s/m
    v.push_back(vi);
    f.push_back(fi);
  }
  for (int i = 0; i + 1 < n; ++i) {
    const double lo = i == 0 ? -INFINITY : f[i], hi = i + 2 == n ? INFINITY : f[i + 1];
    segment_.push_back({f[i], v[i], (v[i + 1] - v[i]) / (f[i + 1] - f[i]), lo, hi});
    max_velocity_per_force_ = std::max(max_velocity_per_force_, segment_.back().slope);
  }
  // Beyond the last point the last segment goes on; Velocity() finds it
  // because no later segment starts below the force.
  // Buckets uniform in force (four per segment), each holding the index of
  // the segment its lower edge falls in: Velocity() then steps at most once
  // or twice, not log n.
  f0_ = f.front();
  const int buckets = 4 * n;
  bucket_scale_ = static_cast<double>(buckets) / (f.back() - f.front());
  last_bucket_ = buckets - 1;
  std::int32_t i = 0;
  for (int b = 0; b < buckets; ++b) {
    const double edge = f0_ + b / bucket_scale_;
    while (static_cast<std::size_t>(i) + 1 < segment_.size() && segment_[static_cast<std::size_t>(i) + 1].f <= edge)
      ++i;
    bucket_.push_back(i);
  }
}

std::size_t InverseDamper::Find(double force_N) const {
  const double b = (force_N - f0_) * bucket_scale_;
  if (!(b > 0.0)) return 0;  // below the table, or NaN
  std::size_t s =
      static_cast<std::size_t>(bucket_[b < last_bucket_ ? static_cast<std::int64_t>(b) : bucket_.size() - 1]);
  while (s + 1 < segment_.size() && segment_[s + 1].f <= force_N) ++s;
  return s;
}

namespace {

double RmsErrorPct(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0, s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += (a[i] - b[i]) * (a[i] - b[i]), s += b[i] * b[i];
  return s > 0 ? 100.0 * std::sqrt(d / s) : 0.0;
}

// The largest |pole| of g [1/s]; 0 for no states.
double SpectralRadius(const lti::StateSpace& g) {
  const Eigen::VectorXcd p = lti::Poles(g);
  return p.size() == 0 ? 0.0 : p.cwiseAbs().maxCoeff();
}

struct LoopMode {
  double rate_per_s;
  std::string block;
};

// RK4 substeps per road step: the step `substep_s`, or finer where the
// fastest of the loop's blocks needs it (sim::StableRk4Substeps). Beyond
// kMaxEmulationSubsteps, an input error that names the block (a block
// faster than the substep makes the loop diverge to NaN, which was reported
// as a result).
int Substeps(double time_step_s, double substep_s, std::initializer_list<LoopMode> modes) {
  const LoopMode fastest = *std::max_element(
      modes.begin(), modes.end(), [](const LoopMode& a, const LoopMode& b) { return a.rate_per_s < b.rate_per_s; });
  const double needed = sim::StableRk4Substeps(time_step_s, fastest.rate_per_s);
  if (!(needed <= kMaxEmulationSubsteps)) {  // also NaN; and before the cast, which could overflow
    throw std::invalid_argument("emulation: too fast to simulate: " + fastest.block + ", at " +
                                ToText(fastest.rate_per_s, 3) + " 1/s, needs " + ToText(needed) +
                                " RK4 substeps per road step of " + ToText(time_step_s) + " s (at most " +
                                ToText(kMaxEmulationSubsteps) +
                                "); an actuator that fast is ideal for the emulation (bandwidth 0), and a lead "
                                "ratio can be fixed lower");
  }
  return std::max({1, static_cast<int>(std::lround(time_step_s / substep_s)), static_cast<int>(needed)});
}

struct Run {
  EmulationTrace trace;
  std::vector<double> passive_force_N;  // f_r as measured (noise-free part)
  double peak_command_N = 0.0;
  std::size_t saturated_samples = 0;  // command beyond the force limit
};

// The loop's state in one vector, so that the integrator's combinations are
// single vector expressions: plant ξ (4), controller x_k (NK states;
// Eigen::Dynamic for an unusual order), reference x_ref, lead w, actuator
// force F_a.
template <int NK>
using LoopState = Eigen::Matrix<double, NK == Eigen::Dynamic ? Eigen::Dynamic : 7 + NK, 1>;
constexpr int kStateK = 4;  // then the reference at kStateK + NK, the lead and the actuator after it

// One emulation with sensor noise of the given standard deviations.
template <int NK>
Run Simulate(const sim::RideVehicle& vehicle, const sim::DamperForce& candidate, const EmulationController& controller,
             const road::RoadSignal& road, const EmulationOptions& o, double noise_rel_m, double noise_fr_N) {
  using State = LoopState<NK>;
  const lti::StateSpace h = model::PlantModel(vehicle.car);  // ξ form, inputs [z_r, F_c]
  const int nk = controller.feedback.states();
  // The reference's, the lead's and the actuator's index (compile-time constants for a fixed order).
  const int nx = 7 + nk, iref = kStateK + (NK == Eigen::Dynamic ? nk : NK), iw = iref + 1, ia = iw + 1;
  const Eigen::Matrix<double, NK, NK> ka = controller.feedback.a;
  const Eigen::Matrix<double, NK, 1> kb = controller.feedback.b.col(0);
  const Eigen::Matrix<double, 1, NK> kc = controller.feedback.c.row(0);
  const double kd = controller.feedback.d(0, 0);
  const Eigen::Vector4d b_road = h.b.col(model::kRoad), b_act = h.b.col(model::kActuator);
  const Eigen::Matrix4d a = h.a;
  const Eigen::RowVector4d c_rel = h.c.row(model::kRel), c_fr = h.c.row(model::kPassiveForce);
  const Eigen::RowVector4d c_acc = h.c.row(model::kSprungAccel), c_relv = h.c.row(model::kRelVelocity);
  const double d_fr = h.d(model::kPassiveForce, model::kRoad), d_acc_r = h.d(model::kSprungAccel, model::kRoad);
  const double d_acc_f = h.d(model::kSprungAccel, model::kActuator), d_relv = h.d(model::kRelVelocity, model::kRoad);
  const double kbar = o.reference_stiffness(vehicle.car), mr = vehicle.motion_ratio;
  const InverseDamper inverse(candidate, mr);
  const double tau = o.actuator.time_constant_s(), flim = o.actuator.force_limit_N;
  const double inv_tau = tau > 0.0 ? 1.0 / tau : 0.0;

  const bool two_dof = controller.kind == sim::ControllerKind::kTwoDof;
  const sim::FeedforwardSettings& ff = controller.feedforward;
  const double bs = ff.damping_Nspm(vehicle.car), ks = ff.stiffness_Npm(vehicle.car);
  if (two_dof && !(bs > 0.0)) {
    throw std::invalid_argument("two-dof controller: the installed damping must be > 0 to estimate the velocity");
  }
  const double tau_lead = ff.lead_time_constant_s(tau);
  const double big_n = ff.lead_ratio;
  const bool lead = two_dof && tau_lead > 0.0 && big_n > 1.0;
  const double lead_pole = lead ? big_n / tau_lead : 0.0, inv_tau_lead = lead ? 1.0 / tau_lead : 0.0;
  const double lead_memory = big_n - 1.0;  // the weight of F̂ in the command
  const double inv_bs = two_dof ? 1.0 / bs : 0.0, lead_gain = big_n * mr;
  const int sub = Substeps(
      road.time_step_s, o.substep_s,
      {{inv_tau, "the actuator lag"},
       {lead_pole, "the lead over the actuator lag (N = " + ToText(big_n) + ")"},
       {SpectralRadius(controller.feedback), "the feedback F(s)"},
       {SpectralRadius(h), "the test vehicle"},
       {kbar * inverse.max_velocity_per_force(), "the reference K̄·x + D̄(ẋ) on the candidate's flattest segment"}});

  // The lambdas take the loop's constants by value, so that the hot path
  // reads each at an offset from its closure rather than through a pointer
  // to this frame (3 % fewer instructions under callgrind; no wall-time gain
  // resolved on the noisy benchmark machine); only the noise, which changes
  // per sample, and the two curves are references.
  //
  // The measured rel and f_r, and from them the feedforward's velocity: the
  // installed damper's law inverted, v̂ = (f_r − Ks·rel)/Bs, taken to the
  // damper (·MR) and to the candidate's table coordinate
  // (DamperForce::AtCoordinate) in one dot product, since it heads the
  // loop's critical path. n_vd carries its noise and the coordinate's offset.
  struct Measured {
    double rel, fr, v_damper;
  };
  const double vd_scale = mr * inv_bs * candidate.coordinate_scale();
  const double vd_offset = candidate.coordinate_offset() * candidate.coordinate_scale();
  const Eigen::RowVector4d c_vd = (c_fr - ks * c_rel) * vd_scale;
  const double d_vd = d_fr * vd_scale;
  double n_rel = 0.0, n_fr = 0.0, n_vd = vd_offset;  // the sensor noise of the current road sample
  auto measure = [=, &n_rel, &n_fr, &n_vd](const State& x, double zr) {
    const auto p = x.template head<4>();
    return Measured{c_rel.dot(p) + n_rel, c_fr.dot(p) + d_fr * zr + n_fr, c_vd.dot(p) + d_vd * zr + n_vd};
  };
  // The command before the force limit, and its feedback part.
  //
  // The lead L(s) = (τs + 1)/(τs/N + 1) runs in its tracking form: its state
  // F̂ is the actuator's response to the feedforward as the controller models
  // it, F̂' = (F_ff part of the delivered command − F̂)/τ, and the command is
  // F̂ + N·(F_ff − F̂) + feedback. While the command is inside the force
  // limit this is L(s) exactly (F̂' = N·(F_ff − F̂)/τ). When the limit clips
  // it, F̂ follows what the actuator was given rather than what was asked
  // for, so the lead keeps pushing until the actuator has caught up instead
  // of unwinding as if it had (anti-windup by back-calculation). On the USC
  // t1_2_2_24_24 run (ISO D, 10 m/s, 10 s) it takes the error at N = 16 from
  // 2.44 to 2.18 %, and at N = 64 from 2.66 to 1.60 %: a larger N no longer
  // follows worse (test AClippedLeadCatchesUpInsteadOfUnwinding).
  struct Command {
    double value, feedback;
  };
  auto command = [=, &candidate](const State& x, const Measured& m) {
    const double e = m.rel - x[iref];
    const double feedback = kc.dot(x.template segment<NK>(kStateK, nk)) - kd * e;
    Command c{feedback, feedback};
    if (two_dof) {
      // Summed so that the curve's force D̄(v̂), the last to arrive, is one
      // multiply and one add from the command.
      const double d_bar = candidate.AtCoordinate(m.v_damper), rest = kbar * m.rel - m.fr;
      c.value =
          lead ? lead_gain * d_bar + (c.value + big_n * rest - lead_memory * x[iw]) : mr * d_bar + (rest + c.value);
    }
    return c;
  };
  std::size_t segment = 0;  // InverseDamper::Velocity's hint
  auto deriv = [=, &inverse, &segment](const State& x, double zr) {
    const Measured m = measure(x, zr);
    const Command c = command(x, m);
    const double e = m.rel - x[iref];
    State d(nx);
    d.template head<4>() = a * x.template head<4>() + b_road * zr + b_act * x[ia];
    d.template segment<NK>(kStateK, nk) = ka * x.template segment<NK>(kStateK, nk) - kb * e;
    // x_ref and the lead written as one packet: the RK4 combinations read
    // the vector in packets, which two separate scalar stores cannot forward
    // (about 2 % of the loop's time, benchmarks/README.md).
    const double delivered = std::clamp(c.value, -flim, flim);
    d.template segment<2>(iref) = Eigen::Vector2d(inverse.Velocity(m.fr + x[ia] - kbar * x[iref], segment),
                                                  lead ? (delivered - c.feedback - x[iw]) * inv_tau_lead : 0.0);
    d[ia] = (delivered - x[ia]) * inv_tau;
    return d;
  };
  std::mt19937_64 rng(o.noise_seed);
  std::normal_distribution<double> gauss;
  const bool noisy = noise_rel_m > 0.0 || noise_fr_N > 0.0;
  Run r;
  const std::size_t samples = road.size();
  for (auto* v : {&r.trace.rel_m, &r.trace.body_accel_mps2, &r.trace.actuator_force_N, &r.trace.actuator_power_W,
                  &r.passive_force_N})
    v->reserve(samples);
  const double hs = road.time_step_s / sub;
  State x = State::Zero(nx);
  for (std::size_t s = 0; s < samples; ++s) {
    const double zr = road.z_m[s];
    if (noisy) {
      n_rel = noise_rel_m * gauss(rng);
      n_fr = noise_fr_N * gauss(rng);
      n_vd = (n_fr - ks * n_rel) * vd_scale + vd_offset;
    }
    const Command c0 = command(x, measure(x, zr));
    r.peak_command_N = std::max(r.peak_command_N, std::abs(c0.value));
    r.saturated_samples += std::abs(c0.value) > flim ? 1 : 0;
    if (tau <= 0.0) x[ia] = std::clamp(c0.value, -flim, flim);  // ideal actuator
    const auto p = x.template head<4>();
    r.trace.rel_m.push_back(c_rel.dot(p));
    r.trace.body_accel_mps2.push_back(c_acc.dot(p) + d_acc_r * zr + d_acc_f * x[ia]);
    r.trace.actuator_force_N.push_back(x[ia]);
    r.trace.actuator_power_W.push_back(x[ia] * (c_relv.dot(p) + d_relv * zr));
    r.passive_force_N.push_back(c_fr.dot(p) + d_fr * zr);
    if (s + 1 == samples) break;
    const double z1 = road.z_m[s + 1];
    for (int j = 0; j < sub; ++j) {
      const double za = zr + (z1 - zr) * j / sub, zm = zr + (z1 - zr) * (j + 0.5) / sub;
      const double zb = zr + (z1 - zr) * (j + 1.0) / sub;
      const State k1 = deriv(x, za);
      const State k2 = deriv(x + (0.5 * hs) * k1, zm);
      const State k3 = deriv(x + (0.5 * hs) * k2, zm);
      const State k4 = deriv(x + hs * k3, zb);
      x += (hs / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      if (tau <= 0.0) x[ia] = std::clamp(command(x, measure(x, zb)).value, -flim, flim);
    }
  }
  return r;
}

// Simulate<NK> for the controller's order: fixed sizes for the usual orders.
Run SimulateAnyOrder(const sim::RideVehicle& vehicle, const sim::DamperForce& candidate,
                     const EmulationController& controller, const road::RoadSignal& road, const EmulationOptions& o,
                     double noise_rel_m, double noise_fr_N) {
  switch (controller.feedback.states()) {
    case 1:
      return Simulate<1>(vehicle, candidate, controller, road, o, noise_rel_m, noise_fr_N);
    case 2:
      return Simulate<2>(vehicle, candidate, controller, road, o, noise_rel_m, noise_fr_N);
    case 3:
      return Simulate<3>(vehicle, candidate, controller, road, o, noise_rel_m, noise_fr_N);
    case 4:
      return Simulate<4>(vehicle, candidate, controller, road, o, noise_rel_m, noise_fr_N);
    default:
      return Simulate<Eigen::Dynamic>(vehicle, candidate, controller, road, o, noise_rel_m, noise_fr_N);
  }
}

}  // namespace

EmulationResult Emulate(const sim::RideVehicle& vehicle, const sim::DamperForce& candidate,
                        const EmulationController& controller, const road::RoadSignal& road,
                        const EmulationOptions& o) {
  vehicle.Validate();
  o.Validate();
  controller.feedforward.Validate();
  controller.feedback.CheckShape();
  if (controller.feedback.inputs() != 1 || controller.feedback.outputs() != 1) {
    throw InternalError("emulation: the feedback controller must be SISO");
  }
  if (road.size() < 2) throw std::invalid_argument("emulation: the road needs at least two samples");
  ride::RequireComfortBand(road.time_step_s);  // the errors are also rated Wk-weighted
  // The lead needs an actuator lag to compensate; without one there is no N to choose.
  const double tau_lead = controller.feedforward.lead_time_constant_s(o.actuator.time_constant_s());
  const bool choose_lead = controller.kind == sim::ControllerKind::kTwoDof && tau_lead > 0.0;
  if (choose_lead && controller.lead_ratios.empty()) throw InternalError("emulation: no lead ratio to try");
  // The passive car with the candidate installed, on the same road and with
  // the emulation plant's own tyre and stops: the linear tyre of eq. (3) and
  // none, so that the error is the emulation's alone (contact loss and bump
  // stops are the passive ride's business, sim/ride_simulation.h).
  sim::RideVehicle passive = vehicle;
  passive.tyre_lift_off = false;
  passive.bump_stops = false;
  passive.car.suspension_stiffness_Npm = o.reference_stiffness(vehicle.car);
  sim::RideTrace ref = sim::SimulateRide(passive, candidate, road);  // moved into the result at the end
  const ride::WeightingFilter wk(ride::Weighting::kWk, 1.0 / road.time_step_s);
  const std::vector<double> ref_accel_wk = wk.Apply(ref.body_accel_mps2);
  auto score = [&](const Run& run, double lead_ratio) {
    LeadTrial t;
    t.lead_ratio = lead_ratio;
    t.command_saturated_fraction = static_cast<double>(run.saturated_samples) / static_cast<double>(road.size());
    t.accel_error_pct = RmsErrorPct(run.trace.body_accel_mps2, ref.body_accel_mps2);
    t.accel_error_wk_pct = RmsErrorPct(wk.Apply(run.trace.body_accel_mps2), ref_accel_wk);
    t.rel_error_pct = RmsErrorPct(run.trace.rel_m, ref.rel_m);
    for (std::size_t i = 0; i < run.trace.actuator_force_N.size(); ++i) {
      t.peak_force_N = std::max(t.peak_force_N, std::abs(run.trace.actuator_force_N[i]));
      t.peak_power_W = std::max(t.peak_power_W, std::abs(run.trace.actuator_power_W[i]));
    }
    return t;
  };

  EmulationController c = controller;
  if (!choose_lead) c.feedforward.lead_ratio = 1.0;
  EmulationResult r;
  Run run;
  LeadTrial kept;
  // With an error bound, the run of least error is kept when none meets it.
  const bool bounded = std::isfinite(controller.max_error_pct);
  const auto error = [](const LeadTrial& t) {
    return t.stable() ? std::max(t.accel_error_pct, t.rel_error_pct) : static_cast<double>(INFINITY);
  };
  Run best_run;
  LeadTrial best;
  for (std::size_t i = 0; i < (choose_lead ? controller.lead_ratios.size() : 1); ++i) {
    if (choose_lead) c.feedforward.lead_ratio = controller.lead_ratios[i];
    c.feedforward.Validate();
    run = SimulateAnyOrder(vehicle, candidate, c, road, o, 0.0, 0.0);
    if (o.sensor_noise_fraction > 0.0) {
      run = SimulateAnyOrder(vehicle, candidate, c, road, o, o.sensor_noise_fraction * Rms(run.trace.rel_m),
                             o.sensor_noise_fraction * Rms(run.passive_force_N));
    }
    kept = score(run, c.feedforward.lead_ratio);
    if (choose_lead) r.lead_trials.push_back(kept);
    if (EmulationController::ClippingAllowed(kept.command_saturated_fraction) && kept.stable() &&
        (!bounded || error(kept) <= controller.max_error_pct))
      break;
    if (bounded && (i == 0 || error(kept) < error(best))) best = kept, best_run = run;
  }
  if (bounded && choose_lead && !(error(kept) <= controller.max_error_pct) && error(best) < error(kept)) {
    kept = best;
    run = std::move(best_run);
  }
  r.lead_ratio = kept.lead_ratio;
  r.controller = controller.kind;
  r.time_step_s = road.time_step_s;
  r.emulated = std::move(run.trace);
  r.peak_command_N = run.peak_command_N;
  r.command_saturated_fraction = kept.command_saturated_fraction;
  r.reference.rel_m = std::move(ref.rel_m);
  r.reference.body_accel_mps2 = std::move(ref.body_accel_mps2);
  r.accel_error_pct = kept.accel_error_pct;
  r.accel_error_wk_pct = kept.accel_error_wk_pct;
  r.rel_error_pct = kept.rel_error_pct;
  r.peak_force_N = kept.peak_force_N;
  r.peak_power_W = kept.peak_power_W;
  r.rms_force_N = Rms(r.emulated.actuator_force_N);
  const double flim = o.actuator.force_limit_N;
  if (!kept.stable()) {
    r.emulatable = false;
    r.diverged = true;
    r.limit_broken = "the loop diverged (error " + ToText(kept.accel_error_pct, 3) + " %)";
  } else if (r.peak_force_N >= flim * (1.0 - 1e-9)) {
    r.emulatable = false;
    r.limit_broken = "actuator force limit " + ToText(flim) + " N";
  } else if (r.peak_power_W > o.actuator.power_limit_W) {
    r.emulatable = false;
    r.limit_broken =
        "actuator power limit " + ToText(o.actuator.power_limit_W) + " W (peak " + ToText(r.peak_power_W, 4) + " W)";
  }
  return r;
}

}  // namespace dampsel::verify
