// The result of `dampsel design` (the H2 impedance controller F(s), and with
// --controller two-dof the margins of the two-dof loop), with its text and
// JSON (report/output.h).
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "lti/state_space.h"
#include "report/json.h"
#include "report/output.h"
#include "sim/closed_loop.h"

namespace dampsel::report {

struct DesignOutput {
  std::string controller;  // paper | two-dof
  double reference_damping_Nspm = 0.0, reference_stiffness_Npm = 0.0;
  std::string w1, w2, w3;  // the weights as rational functions of s, or "none"
  int design_plant_order = 0;
  std::string termination;  // control::ToString(H2Termination)
  int sb10hd_order = 0;     // before exactly cancelling modes are removed
  lti::StateSpace feedback;
  lti::ZeroPoleGain zpk;
  double dc_gain = 0.0, closed_loop_h2_norm = 0.0;
  std::vector<std::pair<double, double>> sensitivity_db;  // ω [rad/s], 20·log10|S(jω)|
  std::optional<sim::LoopMargins> margins;                // two-dof
  double actuator_bandwidth_hz = 0.0;                     // of the margins
  double feedback_gain = 1.0;                             // of the margins: F(s) scaled by it
};

void to_json(Json& j, const DesignOutput& d);
void from_json(const Json& j, DesignOutput& d);
void WriteText(const DesignOutput& d, const TextOptions& text, std::ostream& out);

}  // namespace dampsel::report
