#include "rig/fit.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "common/numeric.h"
#include "common/text.h"

namespace dampsel::rig {

const char* ToString(ReferenceModel m) {
  switch (m) {
    case ReferenceModel::kLinear:
      return "linear";
    case ReferenceModel::kAsymmetric:
      return "asymmetric";
    case ReferenceModel::kBilinear:
      return "bilinear";
  }
  return "?";
}

ReferenceModel ReferenceModelFromString(const std::string& s) {
  for (auto m : {ReferenceModel::kLinear, ReferenceModel::kAsymmetric, ReferenceModel::kBilinear})
    if (s == ToString(m)) return m;
  throw std::invalid_argument("--model: '" + s + "' is not linear, asymmetric or bilinear");
}

void ReferenceFitOptions::Validate() const {
  if (max_iterations < 1) throw std::invalid_argument("fit: max_iterations must be >= 1");
  if (!(huber_scale > 0.0)) throw std::invalid_argument("fit: huber_scale must be > 0");
  if (!(max_relative_rms_error > 0.0)) throw std::invalid_argument("fit: max_relative_rms_error must be > 0");
}

bool ReferenceFit::Converged() const {
  return termination == damper::CeresTermination::kConvergence || termination == damper::CeresTermination::kUserSuccess;
}

const FittedParameter& ReferenceFit::parameter(const std::string& name) const {
  for (const auto& p : parameters)
    if (p.name == name) return p;
  throw std::out_of_range("fit has no parameter '" + name + "'");
}

namespace {

// Parameter layout θ = [K̄, F₀, damping…]; names and bounds per model.
struct Layout {
  std::vector<std::string> names;
  std::vector<double> lower, upper;
};

Layout LayoutOf(ReferenceModel m) {
  const double kMaxRate = 1e6, kMinRate = 1.0;
  Layout l{{"stiffness_Npm", "force_offset_N"}, {0.0, -1e6}, {1e8, 1e6}};
  auto rate = [&](const char* name) {
    l.names.push_back(name), l.lower.push_back(kMinRate), l.upper.push_back(kMaxRate);
  };
  auto knee = [&](const char* name) { l.names.push_back(name), l.lower.push_back(1e-3), l.upper.push_back(10.0); };
  switch (m) {
    case ReferenceModel::kLinear:
      rate("damping_Nspm");
      break;
    case ReferenceModel::kAsymmetric:
      rate("compression_damping_Nspm"), rate("rebound_damping_Nspm");
      break;
    case ReferenceModel::kBilinear:
      rate("compression_low_speed_damping_Nspm"), rate("compression_high_speed_damping_Nspm"),
          knee("compression_knee_mps");
      rate("rebound_low_speed_damping_Nspm"), rate("rebound_high_speed_damping_Nspm"), knee("rebound_knee_mps");
      break;
  }
  return l;
}

// |v| of a bilinear branch for a force magnitude g >= 0.
template <typename T>
T BilinearInverse(const T& g, const T& c_ls, const T& c_hs, const T& knee) {
  const T f_knee = c_ls * knee;
  return g <= f_knee ? g / c_ls : knee + (g - f_knee) / c_hs;
}

// D̄⁻¹(g; θ) for the model: velocity with D̄(v) = g.
template <typename T>
T InverseDamper(ReferenceModel m, const T* p, const T& g) {
  switch (m) {
    case ReferenceModel::kLinear:
      return g / p[2];
    case ReferenceModel::kAsymmetric:
      return g < T(0.0) ? g / p[2] : g / p[3];
    case ReferenceModel::kBilinear:
      return g < T(0.0) ? -BilinearInverse(T(-g), p[2], p[3], p[4]) : BilinearInverse(g, p[5], p[6], p[7]);
  }
  return g;
}

template <typename T>
T DamperForceOf(ReferenceModel m, const T* p, const T& v) {
  auto branch = [](const T& s, const T& c_ls, const T& c_hs, const T& knee) {
    return s <= knee ? c_ls * s : c_ls * knee + c_hs * (s - knee);
  };
  switch (m) {
    case ReferenceModel::kLinear:
      return p[2] * v;
    case ReferenceModel::kAsymmetric:
      return v < T(0.0) ? p[2] * v : p[3] * v;
    case ReferenceModel::kBilinear:
      return v < T(0.0) ? -branch(T(-v), p[2], p[3], p[4]) : branch(v, p[5], p[6], p[7]);
  }
  return v;
}

inline double Scalar(double v) { return v; }
template <int N>
double Scalar(const ceres::Jet<double, N>& v) {
  return v.a;
}

// The reference simulated from the measured force: x at every sample, and
// ẋ. T is double or a Jet (then x carries ∂x/∂θ).
template <typename T>
void SimulateReference(ReferenceModel m, const T* p, const RigRecord& r, std::vector<T>* x,
                       std::vector<double>* velocity) {
  const std::size_t n = r.size();
  x->resize(n);
  if (velocity) velocity->resize(n);
  T state = T(r.rel_m[0]);
  auto rate = [&](const T& xs, double force) { return InverseDamper(m, p, T(force) - p[1] - p[0] * xs); };
  (*x)[0] = state;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double h = r.t_s[k + 1] - r.t_s[k];
    const double f0 = r.force_N[k], f1 = r.force_N[k + 1], fm = 0.5 * (f0 + f1);
    const T k1 = rate(state, f0);
    if (velocity) (*velocity)[k] = Scalar(k1);
    const T k2 = rate(state + T(0.5 * h) * k1, fm);
    const T k3 = rate(state + T(0.5 * h) * k2, fm);
    const T k4 = rate(state + T(h) * k3, f1);
    state = state + T(h / 6.0) * (k1 + T(2.0) * k2 + T(2.0) * k3 + k4);
    (*x)[k + 1] = state;
  }
  if (velocity) (*velocity)[n - 1] = Scalar(rate(state, r.force_N[n - 1]));
}

// The trajectory and its sensitivities for the current θ, computed once per
// θ and shared by the per-sample residual blocks (so that the robust loss
// applies to each sample).
template <int N>
class Trajectory {
 public:
  Trajectory(ReferenceModel m, const RigRecord& r, double scale) : model_(m), record_(r), inv_scale_(1.0 / scale) {}
  // Residual of sample k and its gradient row (may be null).
  void Residual(const double* theta, std::size_t k, double* residual, double* jacobian) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!valid_ || !std::equal(theta, theta + N, theta_.begin())) Update(theta);
    const auto& j = x_[k];
    *residual = (j.a - record_.rel_m[k]) * inv_scale_;
    if (jacobian)
      for (int i = 0; i < N; ++i) jacobian[i] = j.v[i] * inv_scale_;
  }

 private:
  void Update(const double* theta) {
    std::copy(theta, theta + N, theta_.begin());
    std::array<ceres::Jet<double, N>, N> p;
    for (int i = 0; i < N; ++i) p[i] = ceres::Jet<double, N>(theta[i], i);
    SimulateReference(model_, p.data(), record_, &x_, nullptr);
    valid_ = true;
  }
  ReferenceModel model_;
  const RigRecord& record_;
  double inv_scale_;
  std::mutex mutex_;
  bool valid_ = false;
  std::array<double, N> theta_{};
  std::vector<ceres::Jet<double, N>> x_;
};

template <int N>
class SampleResidual final : public ceres::SizedCostFunction<1, N> {
 public:
  SampleResidual(Trajectory<N>* t, std::size_t k) : trajectory_(t), k_(k) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    trajectory_->Residual(parameters[0], k_, residuals, jacobians ? jacobians[0] : nullptr);
    return std::isfinite(residuals[0]);
  }

 private:
  Trajectory<N>* trajectory_;
  std::size_t k_;
};

// K̄, B̄, F₀ of the linear reference from the integral form
// ∫F = K̄·∫rel + B̄·(rel − rel₀) + F₀·t (trapezoids; nothing differentiated):
// the starting point of every model.
std::array<double, 3> IntegralLeastSquares(const RigRecord& r) {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  double int_f = 0.0, int_x = 0.0;
  for (std::size_t k = 1; k < r.size(); ++k) {
    const double h = r.t_s[k] - r.t_s[k - 1];
    int_f += 0.5 * h * (r.force_N[k] + r.force_N[k - 1]);
    int_x += 0.5 * h * (r.rel_m[k] + r.rel_m[k - 1]);
    const Eigen::Vector3d a(int_x, r.rel_m[k] - r.rel_m[0], r.t_s[k] - r.t_s[0]);
    ata += a * a.transpose();
    atb += a * int_f;
  }
  const Eigen::Vector3d s = ata.ldlt().solve(atb);
  return {s[0], s[1], s[2]};
}

template <int N>
ReferenceFit Solve(ReferenceModel model, const RigRecord& r, const ReferenceFitOptions& options) {
  const Layout layout = LayoutOf(model);
  double mean = 0.0;
  for (double x : r.rel_m) mean += x;
  mean /= static_cast<double>(r.size());
  const double scale = Rms(r.rel_m, mean);
  if (!(scale > 0.0)) throw std::invalid_argument("fit: the record's deflection rel_m is constant; nothing to fit");

  // Start: the integral least squares, clamped into the bounds.
  const auto [k0, b0_raw, f0] = IntegralLeastSquares(r);
  const double b0 = b0_raw > 10.0 ? b0_raw : 1000.0;
  std::vector<double> start = {k0 > 0.0 ? k0 : 1e4, f0};
  if (model == ReferenceModel::kLinear) start.push_back(b0);
  if (model == ReferenceModel::kAsymmetric) start.insert(start.end(), {b0, b0});
  if (model == ReferenceModel::kBilinear) {
    // Knees at the r.m.s. velocity of the linear reference; LS steeper than HS.
    const std::vector<double> lin = {start[0], start[1], b0};
    std::vector<double> x, v;
    SimulateReference(ReferenceModel::kLinear, lin.data(), r, &x, &v);
    const double v_rms = std::max(Rms(v), 1e-3);
    for (int branch = 0; branch < 2; ++branch) start.insert(start.end(), {1.5 * b0, 0.5 * b0, v_rms});
  }
  std::array<double, N> theta{};
  std::copy_n(start.begin(), N, theta.begin());
  for (int i = 0; i < N; ++i) theta[i] = std::clamp(theta[i], layout.lower[i], layout.upper[i]);

  Trajectory<N> trajectory(model, r, scale);
  ReferenceFit fit;
  fit.model = model;
  ceres::Solver::Summary summary;
  auto solve = [&](ceres::LossFunction* (*make_loss)(double), double loss_scale, ceres::Problem* problem) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      problem->AddResidualBlock(new SampleResidual<N>(&trajectory, k), make_loss ? make_loss(loss_scale) : nullptr,
                                theta.data());
    }
    for (int i = 0; i < N; ++i) {
      problem->SetParameterLowerBound(theta.data(), i, layout.lower[i]);
      problem->SetParameterUpperBound(theta.data(), i, layout.upper[i]);
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
    so.max_num_iterations = options.max_iterations;
    so.logging_type = ceres::SILENT;
    so.num_threads = 1;  // the residual blocks share one trajectory
    ceres::Solve(so, problem, &summary);
    fit.iterations += static_cast<int>(summary.iterations.size());
  };
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  po.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  {
    ceres::Problem least_squares(po);
    solve(nullptr, 0.0, &least_squares);
  }
  // Robust σ of the first stage's residuals (MAD), then Huber.
  std::vector<double> res(r.size());
  for (std::size_t k = 0; k < r.size(); ++k) trajectory.Residual(theta.data(), k, &res[k], nullptr);
  std::vector<double> abs_res(res.size());
  std::transform(res.begin(), res.end(), abs_res.begin(), [](double v) { return std::abs(v); });
  std::nth_element(abs_res.begin(), abs_res.begin() + static_cast<std::ptrdiff_t>(abs_res.size() / 2), abs_res.end());
  const double sigma = std::max(1.4826 * abs_res[abs_res.size() / 2], 1e-12);
  ceres::Problem robust(po);
  solve([](double a) -> ceres::LossFunction* { return new ceres::HuberLoss(a); }, options.huber_scale* sigma, &robust);

  fit.cost = summary.final_cost;
  fit.termination = damper::CeresTerminationFromCeres(summary.termination_type);
  double sum2 = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    double e = 0.0;
    trajectory.Residual(theta.data(), k, &e, nullptr);
    sum2 += e * e;
  }
  fit.relative_rms_error = std::sqrt(sum2 / static_cast<double>(r.size()));
  fit.rms_error_m = fit.relative_rms_error * scale;
  if (summary.termination_type == ceres::FAILURE) {
    fit.usable = false;
    fit.unusable_reason = "Ceres failed: " + summary.message;
  } else if (!(fit.relative_rms_error <= options.max_relative_rms_error)) {
    fit.usable = false;
    fit.unusable_reason = "the reference does not fit the record: its deflection error is " +
                          ToText(100.0 * fit.relative_rms_error, 3) + " % of the deflection r.m.s. (limit " +
                          ToText(100.0 * options.max_relative_rms_error, 3) +
                          " %); check the record's units, its force channel and its time base";
  }

  // Covariance of θ, scaled by the residual variance of the robust stage.
  std::array<double, static_cast<std::size_t>(N) * N> cov{};
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = -1;  // report, rather than fail, near-singular directions
  co.min_reciprocal_condition_number = 1e-14;
  ceres::Covariance covariance(co);
  std::vector<std::pair<const double*, const double*>> blocks = {{theta.data(), theta.data()}};
  fit.covariance_available =
      covariance.Compute(blocks, &robust) && covariance.GetCovarianceBlock(theta.data(), theta.data(), cov.data());
  const double dof = std::max(1.0, static_cast<double>(r.size()) - N);
  const double s2 = 2.0 * summary.final_cost / dof;
  for (int i = 0; i < N; ++i) {
    const double var = cov[static_cast<std::size_t>(i) * N + static_cast<std::size_t>(i)] * s2;
    fit.parameters.push_back({layout.names[static_cast<std::size_t>(i)], theta[i],
                              fit.covariance_available && var >= 0.0 ? std::sqrt(var) : NAN});
  }
  if (!fit.covariance_available)
    fit.covariance_note = "Ceres could not compute the covariance (rank-deficient Jacobian)";
  for (int i = 0; i < N; ++i) {
    if (theta[i] <= layout.lower[i] || theta[i] >= layout.upper[i]) {
      fit.covariance_note +=
          (fit.covariance_note.empty() ? "" : "; ") + layout.names[static_cast<std::size_t>(i)] + " is at its bound";
    }
  }
  SimulateReference(model, theta.data(), r, &fit.reference_rel_m, &fit.reference_velocity_mps);
  return fit;
}

}  // namespace

double ReferenceFit::DamperForce(double velocity_mps) const {
  std::vector<double> p;
  p.reserve(parameters.size());
  for (const auto& x : parameters) p.push_back(x.value);
  return DamperForceOf(model, p.data(), velocity_mps);
}

namespace {

ReferenceFit SolveModel(const RigRecord& record, const ReferenceFitOptions& options) {
  switch (options.model) {
    case ReferenceModel::kLinear:
      return Solve<3>(options.model, record, options);
    case ReferenceModel::kAsymmetric:
      return Solve<4>(options.model, record, options);
    case ReferenceModel::kBilinear:
      return Solve<8>(options.model, record, options);
  }
  throw std::invalid_argument("fit: unknown model");
}

}  // namespace

ReferenceFit FitReference(const RigRecord& record, const ReferenceFitOptions& options) {
  options.Validate();
  if (record.size() < 100)
    throw std::invalid_argument("fit: the record has " + std::to_string(record.size()) +
                                " samples, at least 100 needed");
  ReferenceFit fit = SolveModel(record, options);
  if (fit.usable) return fit;
  // A load cell or deflection sensor wired the other way round is the
  // commonest reason a record does not fit: if the force negated fits, say
  // so and how to import it (negating rel instead is the same model up to
  // the branches' names).
  RigRecord negated = record;
  for (double& f : negated.force_N) f = -f;
  const ReferenceFit flipped = SolveModel(negated, options);
  if (flipped.usable) {
    fit.unusable_reason += "; with its force negated the record fits (deflection error " +
                           ToText(100.0 * flipped.relative_rms_error, 3) +
                           " %): the force's sign, or the deflection's, is the opposite of schemas/rig-records.md's "
                           "(force_N positive in tension, rel_m = z_s − z_us); import it again with --column "
                           "force_N=-SOURCE (or rel_m=-SOURCE), after dampsel db delete rig-run of this one";
  }
  return fit;
}

}  // namespace dampsel::rig
