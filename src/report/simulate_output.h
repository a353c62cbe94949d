// The result of `dampsel simulate` (the emulation loop's road-step response
// against the equivalent passive car), with its text and JSON
// (report/output.h), and the time series it writes with --csv.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>

#include "report/json.h"
#include "report/output.h"
#include "sim/closed_loop.h"

namespace dampsel::report {

struct SimulateOutput {
  std::string controller;  // paper | two-dof
  double reference_damping_Nspm = 0.0, reference_stiffness_Npm = 0.0;
  double installed_damping_Nspm = 0.0, installed_stiffness_Npm = 0.0;
  sim::StepOptions step;
  std::size_t samples = 0;
  sim::StepSummary summary;
  std::string csv_path;
};

void to_json(Json& j, const SimulateOutput& s);
void from_json(const Json& j, SimulateOutput& s);
void WriteText(const SimulateOutput& s, const TextOptions& text, std::ostream& out);

inline constexpr const char* kSimulateCsvHeader = "t_s,zr_m,rel_m,acc_mps2,fc_N,rel_ref_m,acc_ref_mps2";
void WriteStepResponseCsv(const sim::StepResponse& r, std::ostream& out);

}  // namespace dampsel::report
