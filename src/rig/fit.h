// The impedance reference fitted to a rig record (issue: rig import, fit,
// match). The reference generalizes the paper's I1 = 1/(s·B̄ + K̄) (eq. 21)
// to a damper curve D̄, as in the emulation (verify/emulation.h):
//
//   K̄·x + D̄(ẋ) = F − F₀   ⇒   ẋ = D̄⁻¹(F − F₀ − K̄·x),
//
// with F the measured total suspension force and F₀ a force offset (a
// preload or load-cell zero). Output error: the reference is simulated from
// the measured force (RK4 at the record's step, F linear between samples,
// x(0) = rel(0)) and compared with the measured deflection, so no noisy
// signal is differentiated. The residual of sample k is
// (x_k − rel_k)/σ_rel. Ceres minimizes it in two stages: least squares, then
// a Huber loss at 1.345 robust σ of the first stage's residuals (MAD), inside
// parameter bounds. Standard errors come from Ceres' covariance of the
// second stage, scaled by the residual variance; they assume white
// residuals, which an output error is not quite, so read them as a lower
// bound.
//
// Models (D̄ at the wheel, v = ẋ, compression v < 0):
//   linear      D̄ = B̄·v                                      (K̄, F₀, B̄)
//   asymmetric  D̄ = B_c·v (v < 0), B_r·v (v > 0)             (K̄, F₀, B_c, B_r)
//   bilinear    per branch c_ls·|v| to the knee v_k, then slope c_hs
//                                                  (K̄, F₀, c_ls, c_hs, v_k per branch)
#pragma once

#include <string>
#include <vector>

#include "damper/fit.h"
#include "rig/record.h"

namespace dampsel::rig {

enum class ReferenceModel { kLinear, kAsymmetric, kBilinear };
const char* ToString(ReferenceModel m);
/// "linear", "asymmetric" or "bilinear"; throws std::invalid_argument.
ReferenceModel ReferenceModelFromString(const std::string& s);

struct ReferenceFitOptions {
  ReferenceModel model = ReferenceModel::kAsymmetric;
  int max_iterations = 100;
  double huber_scale = 1.345;  // in robust σ of the least-squares residuals
  /// A fit whose deflection error r.m.s. exceeds this fraction of the
  /// deflection r.m.s. explains too little of the record to be used (a
  /// record in mm read as m, a dead load cell, a wrong time base: 98–100 %).
  /// Good records fit within a few per cent.
  double max_relative_rms_error = 0.3;
  void Validate() const;
};

struct FittedParameter {
  std::string name;  // stiffness_Npm, force_offset_N, damping_Nspm, compression_damping_Nspm, …
  double value = 0.0;
  double stderr_value = 0.0;  // NaN when the covariance is not available
};

struct ReferenceFit {
  ReferenceModel model = ReferenceModel::kAsymmetric;
  std::vector<FittedParameter> parameters;
  double cost = 0.0;                // Ceres' final cost (½ Σ ρ(r²)), robust stage
  double rms_error_m = 0.0;         // r.m.s. of x − rel
  double relative_rms_error = 0.0;  // the above / r.m.s. of rel
  damper::CeresTermination termination = damper::CeresTermination::kFailure;  // of the robust stage
  /// Ceres converged (CONVERGENCE or USER_SUCCESS).
  bool Converged() const;
  /// The verdict: usable unless Ceres failed or the error is above
  /// options.max_relative_rms_error; unusable_reason says which.
  bool usable = true;
  std::string unusable_reason;
  int iterations = 0;  // both stages
  bool covariance_available = false;
  std::string covariance_note;
  /// The reference's velocity at every sample (from the fitted model), the
  /// range the record covers for matching.
  std::vector<double> reference_velocity_mps;
  std::vector<double> reference_rel_m;  // the reference's deflection x at every sample (what is compared with rel)
  const FittedParameter& parameter(const std::string& name) const;  // throws std::out_of_range
  /// D̄(v) at the wheel for the fitted parameters.
  double DamperForce(double velocity_mps) const;
};

/// Throws std::invalid_argument for a record that cannot be fitted (fewer
/// than 100 samples, no deflection). "Did not converge" is a result:
/// Converged() false, with Ceres' termination type.
ReferenceFit FitReference(const RigRecord& record, const ReferenceFitOptions& options = {});

}  // namespace dampsel::rig
