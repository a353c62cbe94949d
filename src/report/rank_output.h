// The result of `dampsel rank`: the ranking with the inputs that produced it,
// and its text, CSV and JSON (report/output.h). The inputs are what a stored
// rank run keeps beside its results (catalogue rank_runs.inputs), enough to
// repeat the run and to draw its report again (`dampsel report RUN_ID`).
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "catalogue/catalogue.h"
#include "rank/rank.h"
#include "report/json.h"
#include "report/output.h"
#include "report/rank_json.h"
#include "sim/ride_simulation.h"

namespace dampsel::report {

struct RankRunInputs {
  sim::RideVehicle vehicle;  // the car, the motion ratio and the travel (both ways the same)
  std::vector<rank::Scenario> scenarios;
  std::string weights;  // --weights, as given
  int top = 10, pareto = 0;
  double liftoff_max = 0.0, max_extrapolation = 0.0;
  bool allow_adjuster_extrapolation = false;
  bool verify = false;
  std::string controller;
  double force_limit_N = 0.0, power_limit_W = 0.0, actuator_bandwidth_hz = 0.0;
  std::string job, kinds, catalogue;
  std::string vehicle_caveat;  // cli::VehicleCaveat: the vehicle's placeholder values, if any
  /// The catalogue's settings with one branch only, not ranked: "NAME (ID)
  /// setting 'S': no rebound branch".
  std::vector<std::string> left_out;
  /// The adjustable dampers ranked at their measured settings only, with no
  /// position between them (catalogue::WithoutAdjusterModel): "NAME (ID): why".
  std::vector<std::string> settings_only;
  /// name → value rows for the report: weights, limits, the catalogue's
  /// SHA-256, the dampsel version.
  std::vector<std::pair<std::string, std::string>> settings;
};

void to_json(Json& j, const RankRunInputs& in);
/// Throws Json::exception when a key the report needs is missing.
void from_json(const Json& j, RankRunInputs& in);

struct RankOutput {
  RankRunInputs inputs;
  rank::RankResult result;
  std::optional<int64_t> run_id;  // where it was stored
  std::string not_stored_reason;  // why not, when run_id is empty
  std::string html_path;          // the report also written, if any
};

/// A stored rank run read back (catalogue rank_runs): its inputs, results
/// and id. Throws std::runtime_error naming the run when it was stored
/// without what the report needs (by an older dampsel).
RankOutput FromStoredRun(const catalogue::StoredRankRun& run);

/// The ranking's JSON (report/rank_json.h), with "inputs" and "run_id".
void to_json(Json& j, const RankOutput& r);
void from_json(const Json& j, RankOutput& r);
/// The line on a vehicle whose installed damper breaks a constraint itself
/// (rank::RankResult::installed); empty when it meets them all, or when the
/// run does not say. Text and HTML report give it.
std::string InstalledVerdict(const rank::RankResult& r, const RankRunInputs& in);
/// The line on RankRunInputs::settings_only; text and HTML report give it when there are any.
std::string SettingsOnlyLine(const RankRunInputs& in);
/// The decision (rank::Decision) and its ties, the first lines of text and report.
std::vector<std::string> DecisionParagraphs(const rank::RankResult& r, const RankRunInputs& in);
/// The line over the target curve's table, and the supplier's tolerance and band below it.
std::string SpecParagraph(const rank::TargetSpec& spec, const rank::IdealDamperResult& ideal);
std::string ToleranceParagraph(const rank::TargetSpec& spec);
/// --verify: the target on the test vehicle and the actuator requirement.
std::vector<std::string> VerificationParagraphs(const rank::RankResult& r);
/// rank --spec FILE: the target curve as a specification for a supplier.
/// CSV: a row per speed (speed_mps, compression_N, compression_min_N,
/// compression_max_N, rebound_N, rebound_min_N, rebound_max_N) under `#`
/// lines naming the target, its cost, the band and the tolerance. JSON: a
/// dampsel-curves/1 file holding the target curve as a damper of kind
/// `target` (so `import curves` takes it, and `export` makes Chrono JSON or
/// Adams .dpr of it), with the specification under "spec" (the keys of JSON
/// ideal.spec). Throws std::invalid_argument when the run has no target.
void WriteTargetSpecCsv(const rank::RankResult& r, const RankRunInputs& in, std::ostream& out);
void WriteTargetSpecJson(const rank::RankResult& r, const RankRunInputs& in, std::ostream& out);
/// 120 columns, or every column whole with text.wide.
void WriteText(const RankOutput& r, const TextOptions& text, std::ostream& out);
/// A row per candidate: rank, damper id, setting, cost, aw, DLC, r.m.s. working space, feasible.
void WriteCsv(const RankOutput& r, std::ostream& out);

}  // namespace dampsel::report
