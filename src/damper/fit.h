// Parametric fits of a curve branch with Ceres (magnitudes, SI):
//   bilinear:   F = c_low·v                      for v <= v_knee,
//               F = c_low·v_knee + c_high·(v − v_knee)  above it;
//   digressive: F = c·v / (1 + d·v).
// Least squares on force, with bounds c >= 0, d >= 0 and the knee inside the
// measured range. "Did not converge" is reported in the summary.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace dampsel::damper {

enum class FitModel { kBilinear, kDigressive };
const char* ToString(FitModel m);

/// How a Ceres solve ended (ceres::TerminationType), for the curve fits here
/// and the rig's reference fit (rig/fit.h), the two users of Ceres.
enum class CeresTermination { kConvergence, kNoConvergence, kFailure, kUserSuccess, kUserFailure };
/// Ceres' own names: "CONVERGENCE", "NO_CONVERGENCE", "FAILURE", "USER_SUCCESS", "USER_FAILURE".
const char* ToString(CeresTermination t);
/// The inverse of ToString; throws std::invalid_argument naming the text.
CeresTermination CeresTerminationFromString(const std::string& text);
/// From ceres::TerminationType (passed as its value, so that this header needs no Ceres).
CeresTermination CeresTerminationFromCeres(int ceres_termination_type);
/// As ceres::Solver::Summary::IsSolutionUsable(): the parameters are the solver's last, valid iterate.
bool IsSolutionUsable(CeresTermination t);

struct FitOptions {
  int max_iterations = 200;
  double function_tolerance = 1e-12;
  void Validate() const;  // throws std::invalid_argument
};

struct FitSummary {
  FitModel model = FitModel::kBilinear;
  /// Named parameters with units: c_low_Nspm, c_high_Nspm, v_knee_mps or
  /// c_Nspm, d_spm.
  std::vector<std::pair<std::string, double>> parameters;
  double rms_residual_N = 0.0;
  int iterations = 0;
  CeresTermination termination = CeresTermination::kFailure;
  bool IsSolutionUsable() const { return damper::IsSolutionUsable(termination); }
  /// Force of the fitted model at speed v >= 0.
  double Evaluate(double speed_mps) const;
};

/// Fits one branch (speeds > 0 increasing, forces >= 0; at least 3 points).
/// Throws std::invalid_argument for bad data.
FitSummary FitBranch(const std::vector<double>& speed_mps, const std::vector<double>& force_N, FitModel model,
                     const FitOptions& options = {});

}  // namespace dampsel::damper
