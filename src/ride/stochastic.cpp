#include "ride/stochastic.h"

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include "common/text.h"

namespace dampsel::ride {

void ExactPathOptions::Validate() const {
  if (panels_per_decade < 2) throw std::invalid_argument("exact path: panels_per_decade must be >= 2");
}

ExactRidePath::ExactRidePath(const sim::RideVehicle& vehicle, const road::Iso8608& road, double speed_mps,
                             const ExactPathOptions& options)
    : vehicle_(vehicle), speed_mps_(speed_mps) {
  vehicle.Validate();
  road.Validate();
  options.Validate();
  if (!(speed_mps > 0.0) || !std::isfinite(speed_mps))
    throw std::invalid_argument("speed must be finite and > 0, got " + ToText(speed_mps) + " m/s");
  const double f1 = road.band_low_cycpm * speed_mps, f2 = road.band_high_cycpm * speed_mps;
  const double l1 = std::log(f1), l2 = std::log(f2);
  const int panels = std::max(2, static_cast<int>(std::ceil(options.panels_per_decade * (l2 - l1) / std::log(10.0))));
  // 4-point Gauss–Legendre on [−1, 1].
  const double gx[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  const double h = (l2 - l1) / panels;
  for (int p = 0; p < panels; ++p) {
    for (int i = 0; i < 4; ++i) {
      const double lf = l1 + h * (p + 0.5 + 0.5 * gx[i]), f = std::exp(lf);
      // ∫ g(f) df = ∫ g(e^u) e^u du; G_z(f) = Gd(f/v)/v.
      omega_.push_back(2.0 * std::numbers::pi * f);
      weight_.push_back(0.5 * h * gw[i] * f * road.Psd(f / speed_mps) / speed_mps);
      wk2_.push_back(std::norm(WeightingResponse(Weighting::kWk, f)));
    }
  }
}

RoadResponse PassiveRoadResponse(const model::QuarterCar& car, double c, double w) {
  const double ms = car.sprung_mass_kg, mu = car.unsprung_mass_kg, ks = car.suspension_stiffness_Npm;
  const double kt = car.tyre_stiffness_Npm, bt = car.tyre_damping_Nspm;
  const std::complex<double> jw(0.0, w);
  // (−ω²M + jωB + K)·X = (L + jωN)·[1, 0]ᵀ, eqs. (4)–(8) with Bs = c.
  const std::complex<double> a11 = -w * w * ms + jw * c + ks, a12 = -(jw * c + ks);
  const std::complex<double> a22 = -w * w * mu + jw * (c + bt) + ks + kt, rhs2 = kt + jw * bt;
  const std::complex<double> det = a11 * a22 - a12 * a12;
  // 1/det as conj(det)/|det|²: one real division in place of two complex
  // ones (libgcc's __divdc3 took 14 % of a screening evaluation). det is
  // far from overflow and underflow for any car the vehicle checks admit.
  const std::complex<double> inv_det = std::conj(det) / std::norm(det);
  const std::complex<double> xs = -a12 * rhs2 * inv_det, xu = a11 * rhs2 * inv_det;
  return {xs, xu, xs - xu, (kt + jw * bt) * (1.0 - xu)};
}

Transmissibility PassiveTransmissibility(const sim::RideVehicle& vehicle, double rate, double f_min_hz, double f_max_hz,
                                         int points) {
  vehicle.Validate();
  if (!(rate >= 0.0) || !(f_min_hz > 0.0) || !(f_max_hz > f_min_hz) || points < 2) {
    throw std::invalid_argument("transmissibility: rate >= 0, 0 < f_min < f_max and at least 2 points");
  }
  Transmissibility t;
  const double c = rate * vehicle.motion_ratio * vehicle.motion_ratio;
  for (int i = 0; i < points; ++i) {
    const double f = f_min_hz * std::pow(f_max_hz / f_min_hz, static_cast<double>(i) / (points - 1));
    const double w = 2.0 * std::numbers::pi * f;
    const RoadResponse r = PassiveRoadResponse(vehicle.car, c, w);
    t.frequency_hz.push_back(f);
    t.body_accel_per_road_velocity.push_back(w * std::abs(r.body));  // |(jω)²·xs / (jω)|
    t.tyre_force_per_road_velocity_Nspm.push_back(std::abs(r.tyre_force) / w);
  }
  return t;
}

ExactRidePath::Moments ExactRidePath::Integrate(double c) const {
  Moments m{0, 0, 0, 0};
  for (std::size_t i = 0; i < omega_.size(); ++i) {
    const double w = omega_[i];
    const RoadResponse r = PassiveRoadResponse(vehicle_.car, c, w);
    const double g = weight_[i];
    m.aw2 += g * wk2_[i] * std::norm(w * w * r.body);
    m.rel2 += g * std::norm(r.rel);
    m.relv2 += g * w * w * std::norm(r.rel);
    m.tyre2 += g * std::norm(r.tyre_force);
  }
  return m;
}

RideMetrics ExactRidePath::Evaluate(double rate) const {
  if (!(rate >= 0.0) || !std::isfinite(rate)) throw std::invalid_argument("damper rate must be finite and >= 0");
  const double mr = vehicle_.motion_ratio;
  const Moments m = Integrate(rate * mr * mr);
  RideMetrics r;
  r.comfort.aw_mps2 = std::sqrt(m.aw2);
  r.comfort.comfort_label = ComfortLabel(r.comfort.aw_mps2);
  r.dlc = std::sqrt(m.tyre2) / vehicle_.static_tyre_load_N();
  r.liftoff_probability = GaussianLiftoffProbability(r.dlc);
  r.liftoff_fraction = r.liftoff_probability;
  r.rel_rms_m = std::sqrt(m.rel2);
  r.rel_peak_m = 3.0 * r.rel_rms_m;  // the 3σ packaging rule of targets.md §5
  const double limit = std::min(vehicle_.travel_compression_m, vehicle_.travel_extension_m);
  r.travel_violation_fraction = std::erfc(limit / (r.rel_rms_m * std::sqrt(2.0)));
  return r;
}

RideMetrics ExactRidePath::EvaluateOver(double damper_rate_Nspm, double duration_s) const {
  if (!(duration_s > 0.0)) throw std::invalid_argument("duration must be > 0 s, got " + ToText(duration_s));
  RideMetrics m = Evaluate(damper_rate_Nspm);
  m.comfort.vdv_mps175 = m.comfort.aw_mps2 * std::pow(3.0 * duration_s, 0.25);
  m.comfort.mtvv_mps2 = m.comfort.crest_factor = std::numeric_limits<double>::quiet_NaN();
  return m;
}

double ExactRidePath::DamperVelocityRms(double rate) const {
  const double mr = vehicle_.motion_ratio;
  return mr * std::sqrt(Integrate(rate * mr * mr).relv2);
}

namespace {

struct HermiteRule {
  std::vector<double> x, w;
};

// Gauss–Hermite nodes and weights (physicists') by Golub–Welsch, computed
// once per order.
const HermiteRule& Hermite(int n) {
  static std::mutex mutex;
  static std::map<int, HermiteRule> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(n, n);
  for (int i = 1; i < n; ++i) j(i, i - 1) = j(i - 1, i) = std::sqrt(i / 2.0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(j);
  HermiteRule rule;
  for (int i = 0; i < n; ++i) {
    rule.x.push_back(es.eigenvalues()(i));
    rule.w.push_back(std::sqrt(std::numbers::pi) * std::pow(es.eigenvectors()(0, i), 2));
  }
  return cache.emplace(n, std::move(rule)).first->second;
}

}  // namespace

double EquivalentDampingRate(const sim::DamperForce& damper, double sigma, int n) {
  if (!(sigma > 0.0)) throw std::invalid_argument("equivalent damping: sigma must be > 0");
  if (n < 2) throw std::invalid_argument("equivalent damping: need at least 2 Hermite points");
  const HermiteRule& rule = Hermite(n);
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < rule.x.size(); ++i) {
    const double v = std::sqrt(2.0) * sigma * rule.x[i];
    num += rule.w[i] * damper(v) * v;
    den += rule.w[i] * v * v;
  }
  return num / den;
}

LinearizationSummary Linearize(const ExactRidePath& path, const sim::DamperForce& damper,
                               const LinearizationOptions& o) {
  LinearizationSummary s;
  if (damper.is_linear()) {
    s.damper_rate_Nspm = damper.linear_rate();
    s.damper_velocity_rms_mps = path.DamperVelocityRms(s.damper_rate_Nspm);
    s.converged = true;
    return s;
  }
  double c = EquivalentDampingRate(damper, 0.1, o.hermite_points);
  for (s.iterations = 1; s.iterations <= o.max_iterations; ++s.iterations) {
    const double sigma = path.DamperVelocityRms(c);
    const double next = EquivalentDampingRate(damper, sigma, o.hermite_points);
    const double update = 0.5 * (c + next);  // damped: the map can overshoot for digressive curves
    const bool done = std::abs(update - c) <= o.relative_tolerance * c;
    c = update;
    s.damper_velocity_rms_mps = sigma;
    if (done) {
      s.converged = true;
      break;
    }
  }
  s.damper_rate_Nspm = c;
  return s;
}

}  // namespace dampsel::ride
