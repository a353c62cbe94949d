// The reproduction of every number the seed paper reports, computed afresh
// by dampsel (model → H2 design → closed-loop step tests).
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "control/impedance.h"
#include "model/quarter_car.h"
#include "report/json.h"
#include "report/output.h"
#include "sim/closed_loop.h"

namespace dampsel::report {

struct PaperRow {
  std::string item;
  std::string unit;
  std::optional<double> paper_value;  // empty when the paper gives no number
  std::string paper_text;             // how the paper states it
  double dampsel_value = 0.0;
  std::string note;
};

struct PaperReproduction {
  control::ImpedanceDesign design;  // nominal design, as in the paper
  std::vector<PaperRow> rows;
};

/// The three time-domain tests of section 5 of the paper.
struct PaperStepTest {
  const char* name;
  double damping_scale;
  double stiffness_scale;
  double paper_peak_fc_N;  // "reaches about …"
};
const std::vector<PaperStepTest>& PaperStepTests();

/// Runs the design and the three step tests on `car` (the paper's by default).
/// The step tests use options (10 mm, 2 s, dt = 1e-4 s by default).
/// The step tests run through `loop` (default: the paper's loop).
PaperReproduction ReproducePaper(const model::QuarterCar& car = {}, const sim::StepOptions& options = {},
                                 const sim::LoopOptions& loop = {});

/// The result of `dampsel paper`: the rows, and the controller the step
/// tests ran through.
struct PaperOutput {
  std::string controller;  // paper | two-dof
  std::vector<PaperRow> rows;
};

/// {"controller", "rows": [{item, unit, paper (its number, else its words),
/// paper_text, dampsel, difference, note}]}
void to_json(Json& j, const PaperOutput& p);
void from_json(const Json& j, PaperOutput& p);
void WriteText(const PaperOutput& p, const TextOptions& text, std::ostream& out);

}  // namespace dampsel::report
