// The results of `import rig`, `fit` and `match`, with their text and JSON
// (report/output.h). A fit's JSON is also what the catalogue stores with the
// rig run.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "catalogue/catalogue.h"
#include "report/json.h"
#include "report/output.h"
#include "rig/fit.h"
#include "rig/match.h"
#include "rig/store.h"

namespace dampsel::rig {

/// The model, each parameter with its standard error (name, name_stderr),
/// Ceres' outcome and the verdict. The per-sample series are not written.
void to_json(Json& j, const ReferenceFit& f);
void from_json(const Json& j, ReferenceFit& f);
void to_json(Json& j, const MatchCandidate& c);
void from_json(const Json& j, MatchCandidate& c);

}  // namespace dampsel::rig

namespace dampsel::report {

struct ImportRigOutput {
  int64_t run_id = 0;
  std::string name, db_path;
  int64_t samples = 0;
  double sample_rate_hz = 0.0, duration_s = 0.0;
  int metadata_keys = 0;
  std::vector<std::string> extra_channels;
  std::vector<std::string> notes;  // how the record was read, where its names alone would say otherwise
  bool dry_run = false;            // checked, nothing written: run_id is the id it would get
};

void to_json(Json& j, const ImportRigOutput& r);
void from_json(const Json& j, ImportRigOutput& r);
void WriteText(const ImportRigOutput& r, const TextOptions& text, std::ostream& out);

/// A fit with the run it belongs to.
struct FitOutput {
  rig::RigRunInfo run;  // id, name, samples, sample rate
  rig::ReferenceFit fit;
  std::optional<int64_t> fit_id;  // once stored
  std::string db_path, html_path;
};

/// run_id, run, the fit's keys, samples (what is stored), then fit_id.
void to_json(Json& j, const FitOutput& f);
void from_json(const Json& j, FitOutput& f);
void WriteText(const FitOutput& f, const TextOptions& text, std::ostream& out);

/// Where match took its reference model from.
enum class MatchModelSource {
  kOption,     // --model
  kStoredFit,  // the run's latest usable fit (model_fit_id)
  kDefault,    // asymmetric: the run has no usable fit
};
const char* ToString(MatchModelSource source);  // "option" | "stored_fit" | "default"

struct MatchOutput {
  MatchModelSource model_source = MatchModelSource::kOption;
  std::optional<int64_t> model_fit_id;  // kStoredFit
  FitOutput fit;                        // not stored by match
  rig::MatchResult match;
  double motion_ratio = 1.0;
  std::vector<std::string> left_out;  // catalogue::OneBranchSettings: not matched
};

void to_json(Json& j, const MatchOutput& m);
void from_json(const Json& j, MatchOutput& m);
void WriteText(const MatchOutput& m, const TextOptions& text, std::ostream& out);
/// A row per candidate, nearest first.
void WriteCsv(const MatchOutput& m, std::ostream& out);

/// Where the reference model came from, when --model did not give it
/// ("that of fit 3, the run's latest usable fit …"); empty for --model.
std::string MatchModelBasis(const MatchOutput& m);

/// "r.m.s. over the record's velocity distribution (…) of MR·F_d(MR·v) − D̄(v), in N".
std::string MatchDistanceMeasure(const rig::MatchResult& m);

}  // namespace dampsel::report

namespace dampsel::report {

/// `dampsel runs`: the stored rank runs and rig runs of a catalogue.
struct RunsOutput {
  struct RankRun {
    int64_t id = 0;
    std::string created_at, dampsel_version;
    // What the run ranked and found, from what it stored (SummarizeRankRun).
    std::vector<std::string> scenarios;  // as --scenarios items: "iso8608:C@20", "bump:0.05@10*2"
    std::string kinds;                   // --kind; empty: every kind
    int candidates = 0, feasible_candidates = 0;
    struct Best {
      int64_t damper_id = 0;
      std::string damper, setting;
      double cost = 0.0;
    };
    std::optional<Best> best;  // the best feasible candidate
    std::string unreadable;    // why the stored run gives no summary (stored by an older dampsel)
  };
  struct RigRun {
    rig::RigRunInfo info;
    int fits = 0;
  };
  std::vector<RankRun> rank_runs;
  std::vector<RigRun> rig_runs;
};

/// A stored rank run's line of the list: its scenarios, kinds and best
/// feasible candidate; `unreadable` says why not when the run was stored
/// without what the report needs.
RunsOutput::RankRun SummarizeRankRun(const catalogue::StoredRankRun& run);

void to_json(Json& j, const RunsOutput& r);
void from_json(const Json& j, RunsOutput& r);
void WriteText(const RunsOutput& r, const TextOptions& text, std::ostream& out);

}  // namespace dampsel::report
