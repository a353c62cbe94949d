#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cli/common.h"
#include "cli/vehicle_options.h"
#include "control/rational.h"

namespace dampsel::cli {

/// `dampsel design`: the H2 impedance controller for a reference.
struct DesignOptions {
  VehicleOptions vehicle;
  double damping_scale = 1.0;
  double stiffness_scale = 1.0;
  std::vector<double> sensitivity_at_rad_s{1, 10, 50, 100, 200, 500, 1000};
  /// Weights as "NUM/DEN", comma-separated coefficients in descending powers
  /// of s; the defaults are the paper's eqs. (27)–(28). "none" drops W2/W3.
  std::string w1 = "1000/0.01,1";
  std::string w2 = "none";
  std::string w3 = "0.01,1/1";
  bool json = false;
  /// two-dof: also the margins of the two-dof loop on the reference, with
  /// the actuator (a first-order lag; 0: ideal).
  std::string controller = "paper";
  double actuator_bandwidth_hz = NAN;  // NaN: 50 Hz
  double feedback_gain = NAN;          // two-dof: the paper's feedback scaled by it (NaN: 1), as emulate takes it
};

Command SetupDesign(CLI::App& parent, DesignOptions* options);
int RunDesign(const DesignOptions& options, std::ostream& out);

/// A weight "NUM/DEN" (comma-separated coefficients, descending powers of
/// s) or "none"; throws std::invalid_argument naming `what` and the rule.
std::optional<control::Rational> ParseWeight(const std::string& text, const std::string& what);

}  // namespace dampsel::cli
