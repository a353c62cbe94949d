#include "damper/fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "damper/curve.h"

namespace dampsel::damper {
namespace {

// Residuals written once, templated for autodiff.
struct BilinearResidual {
  double v, f;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    const T& c_low = p[0];
    const T& c_high = p[1];
    const T& knee = p[2];
    const T model = T(v) <= knee ? c_low * T(v) : c_low * knee + c_high * (T(v) - knee);
    r[0] = model - T(f);
    return true;
  }
};

struct DigressiveResidual {
  double v, f;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    r[0] = p[0] * T(v) / (T(1.0) + p[1] * T(v)) - T(f);
    return true;
  }
};

}  // namespace

const char* ToString(CeresTermination t) {
  switch (t) {
    case CeresTermination::kConvergence:
      return "CONVERGENCE";
    case CeresTermination::kNoConvergence:
      return "NO_CONVERGENCE";
    case CeresTermination::kFailure:
      return "FAILURE";
    case CeresTermination::kUserSuccess:
      return "USER_SUCCESS";
    case CeresTermination::kUserFailure:
      return "USER_FAILURE";
  }
  return "?";
}

CeresTermination CeresTerminationFromString(const std::string& text) {
  for (CeresTermination t :
       {CeresTermination::kConvergence, CeresTermination::kNoConvergence, CeresTermination::kFailure,
        CeresTermination::kUserSuccess, CeresTermination::kUserFailure}) {
    if (text == ToString(t)) return t;
  }
  throw std::invalid_argument("Ceres termination: '" + text + "' is none of Ceres' termination types");
}

CeresTermination CeresTerminationFromCeres(int ceres_termination_type) {
  switch (static_cast<ceres::TerminationType>(ceres_termination_type)) {
    case ceres::CONVERGENCE:
      return CeresTermination::kConvergence;
    case ceres::NO_CONVERGENCE:
      return CeresTermination::kNoConvergence;
    case ceres::USER_SUCCESS:
      return CeresTermination::kUserSuccess;
    case ceres::USER_FAILURE:
      return CeresTermination::kUserFailure;
    case ceres::FAILURE:
      break;
  }
  return CeresTermination::kFailure;
}

bool IsSolutionUsable(CeresTermination t) {
  return t == CeresTermination::kConvergence || t == CeresTermination::kNoConvergence ||
         t == CeresTermination::kUserSuccess;
}

const char* ToString(FitModel m) { return m == FitModel::kBilinear ? "bilinear" : "digressive"; }

void FitOptions::Validate() const {
  if (max_iterations < 1) throw std::invalid_argument("FitOptions.max_iterations must be >= 1");
  if (!(function_tolerance > 0.0)) throw std::invalid_argument("FitOptions.function_tolerance must be > 0");
}

double FitSummary::Evaluate(double v) const {
  if (model == FitModel::kBilinear) {
    const double c_low = parameters[0].second, c_high = parameters[1].second, knee = parameters[2].second;
    return v <= knee ? c_low * v : c_low * knee + c_high * (v - knee);
  }
  return parameters[0].second * v / (1.0 + parameters[1].second * v);
}

FitSummary FitBranch(const std::vector<double>& v, const std::vector<double>& f, FitModel model,
                     const FitOptions& options) {
  options.Validate();
  if (v.size() != f.size() || v.size() < 3) throw std::invalid_argument("fit: need at least 3 points");
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!(v[i] > 0.0) || !(f[i] >= 0.0) || !std::isfinite(v[i]) || !std::isfinite(f[i])) {
      throw std::invalid_argument("fit: speeds must be > 0 and forces >= 0");
    }
  }
  ceres::Problem problem;
  double p[3] = {0.0, 0.0, 0.0};
  const std::size_t n = v.size();
  if (model == FitModel::kBilinear) {
    // Start from the best split at a measured speed (inside the range).
    const KneeSplit split = BestKneeSplit(v, f);
    p[0] = split.c_low_Nspm;
    p[1] = split.c_high_Nspm;
    p[2] = v[split.knee_index];
    for (std::size_t i = 0; i < n; ++i) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<BilinearResidual, 1, 3>(new BilinearResidual{v[i], f[i]}), nullptr, p);
    }
    problem.SetParameterLowerBound(p, 0, 0.0);
    problem.SetParameterLowerBound(p, 1, 0.0);
    problem.SetParameterLowerBound(p, 2, v.front());
    problem.SetParameterUpperBound(p, 2, v.back());
  } else {
    p[0] = f[0] / v[0];
    p[1] = std::max(0.0, (p[0] * v.back() / std::max(f.back(), 1e-9) - 1.0) / v.back());
    for (std::size_t i = 0; i < n; ++i) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<DigressiveResidual, 1, 2>(new DigressiveResidual{v[i], f[i]}), nullptr, p);
    }
    problem.SetParameterLowerBound(p, 0, 0.0);
    problem.SetParameterLowerBound(p, 1, 0.0);
  }
  ceres::Solver::Options so;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = options.function_tolerance;
  so.linear_solver_type = ceres::DENSE_QR;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary cs;
  ceres::Solve(so, &problem, &cs);

  FitSummary s;
  s.model = model;
  if (model == FitModel::kBilinear) {
    s.parameters = {{"c_low_Nspm", p[0]}, {"c_high_Nspm", p[1]}, {"v_knee_mps", p[2]}};
  } else {
    s.parameters = {{"c_Nspm", p[0]}, {"d_spm", p[1]}};
  }
  s.iterations = static_cast<int>(cs.iterations.size());
  s.termination = CeresTerminationFromCeres(cs.termination_type);
  double sse = 0.0;
  for (std::size_t i = 0; i < n; ++i) sse += std::pow(s.Evaluate(v[i]) - f[i], 2);
  s.rms_residual_N = std::sqrt(sse / static_cast<double>(n));
  return s;
}

}  // namespace dampsel::damper
