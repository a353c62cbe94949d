// H2-optimal output-feedback synthesis (SLICOT SB10HD) and the SISO
// mixed-sensitivity problem built on it.
#pragma once

#include <optional>
#include <string>

#include "control/rational.h"
#include "lti/state_space.h"

namespace dampsel::control {

enum class H2Termination {
  kSuccess,
  kNotStabilizable,     // (A, B2) is not stabilizable
  kNotDetectable,       // (C2, A) is not detectable
  kD11NotZero,          // the w → z feedthrough D11 is not zero
  kD12RankDeficient,    // D12 does not have full column rank
  kD21RankDeficient,    // D21 does not have full row rank
  kRiccatiFailed,       // SB10HD could not solve the X- or Y-Riccati equation
  kClosedLoopUnstable,  // the returned controller does not stabilize P
};
const char* ToString(H2Termination t);

struct H2Options {
  /// Rank tolerance for the structural checks and SB10HD (<= 0: sqrt(eps)).
  double rank_tolerance = 1e-9;
  /// Remove uncontrollable and unobservable controller modes (TB01PD).
  bool reduce_controller = true;
  /// Throws std::invalid_argument naming a bad field.
  void Validate() const;
};

/// A generalized plant P = [A B1 B2; C1 D11 D12; C2 D21 D22] with the last
/// ncon inputs the controls and the last nmeas outputs the measurements.
struct GeneralizedPlant {
  lti::StateSpace p;
  int ncon = 1;
  int nmeas = 1;
};

struct H2Summary {
  H2Termination termination = H2Termination::kSuccess;
  std::string message;
  /// The controller u = K·y (SB10HD's order, then reduced if asked).
  lti::StateSpace controller;
  int full_order = 0;                // controller order returned by SB10HD
  double closed_loop_h2_norm = 0.0;  // ‖F_l(P, K)‖₂
  double rcond[4] = {0, 0, 0, 0};    // SB10HD's condition estimates
  bool IsSolutionUsable() const { return termination == H2Termination::kSuccess; }
};

/// Checks the H2 assumptions up front, naming the first that fails, then
/// calls SB10HD. Never throws for a violated assumption: it is reported.
H2Summary SynthesizeH2(const GeneralizedPlant& plant, const H2Options& options = {});

/// Mixed-sensitivity weights: W1 on S (strictly proper), W2 on K·S (optional,
/// proper), W3 on T (may be improper as long as W3·G is proper).
struct MixedSensitivityWeights {
  Rational w1;
  std::optional<Rational> w2;
  std::optional<Rational> w3;
};
/// A weight as `design` takes it and reports it: its ToString(), or "none".
std::string WeightText(const std::optional<Rational>& weight);

/// The augmented plant: z1 = W1·(w − G·u), z2 = W2·u, z3 = W3·G·u,
/// y = w − G·u, so that with u = K·y the closed loop w → z is
/// [W1·S; W2·K·S; W3·T], S = 1/(1 + G·K), T = G·K·S.
/// Throws std::invalid_argument for a weight of the wrong kind.
GeneralizedPlant AugmentMixedSensitivity(const lti::StateSpace& g, const MixedSensitivityWeights& weights);

/// Mixed-sensitivity H2 design for a SISO plant G.
H2Summary MixedSensitivityH2(const lti::StateSpace& g, const MixedSensitivityWeights& weights,
                             const H2Options& options = {});

}  // namespace dampsel::control
