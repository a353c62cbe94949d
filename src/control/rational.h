// SISO rational functions W(s) = num(s)/den(s), used for the mixed-sensitivity
// weights. A weight may be improper (deg num > deg den, like the paper's
// W3 = 0.01s + 1); it is then split into a proper part and a polynomial part
// and only ever realized together with a plant that makes the product proper.
#pragma once

#include <string>
#include <vector>

#include "lti/state_space.h"

namespace dampsel::control {

/// Coefficients are in descending powers of s: {0.01, 1} is 0.01s + 1.
struct Rational {
  std::vector<double> num;
  std::vector<double> den{1.0};

  /// Degrees after dropping leading zeros.
  int NumeratorDegree() const;
  int DenominatorDegree() const;
  bool IsProper() const { return NumeratorDegree() <= DenominatorDegree(); }
  bool IsStrictlyProper() const { return NumeratorDegree() < DenominatorDegree(); }
  /// Throws std::invalid_argument (naming `what`) for an empty or all-zero
  /// denominator or non-finite coefficients.
  void Validate(const std::string& what) const;
  std::string ToString() const;
};

/// Controllable-canonical realization. Throws std::invalid_argument if improper.
lti::StateSpace Realize(const Rational& w);

/// W·G as one proper system that shares G's states (G SISO).
/// For an improper W = P(s)·… the polynomial part Σ qₖ·sᵏ is applied to G
/// through its Markov parameters: sᵏ·G = (A, B, C·Aᵏ, C·Aᵏ⁻¹·B) when
/// D = C·B = … = C·Aᵏ⁻²·B = 0. Throws std::invalid_argument (naming `what`)
/// when W·G is improper.
lti::StateSpace WeightTimesPlant(const Rational& w, const lti::StateSpace& g, const std::string& what);

}  // namespace dampsel::control
