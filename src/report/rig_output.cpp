#include "report/rig_output.h"

#include <cmath>
#include <sstream>

#include "common/text.h"
#include "report/rank_output.h"
#include "report/table.h"

namespace dampsel {
namespace rig {

void to_json(Json& j, const ReferenceFit& f) {
  j = {{"model", ToString(f.model)}};
  for (const auto& p : f.parameters) {
    j[p.name] = p.value;
    j[p.name + "_stderr"] = p.stderr_value;
  }
  j["cost"] = f.cost;
  j["termination"] = damper::ToString(f.termination);
  j["converged"] = f.Converged();
  j["usable"] = f.usable;
  if (!f.usable) j["unusable_reason"] = f.unusable_reason;
  j["iterations"] = f.iterations;
  j["rms_error_m"] = f.rms_error_m;
  j["relative_rms_error"] = f.relative_rms_error;
  j["covariance_available"] = f.covariance_available;
  if (!f.covariance_note.empty()) j["covariance_note"] = f.covariance_note;
}

void from_json(const Json& j, ReferenceFit& f) {
  f.model = ReferenceModelFromString(j.at("model").get<std::string>());
  f.parameters.clear();
  for (const auto& [key, value] : j.items()) {  // in written order: every name with a name_stderr
    if (j.contains(key + "_stderr"))
      f.parameters.push_back({key, report::Num(j, key.c_str()), report::Num(j, (key + "_stderr").c_str())});
  }
  f.cost = report::Num(j, "cost");
  f.termination = damper::CeresTerminationFromString(j.at("termination").get<std::string>());
  f.usable = j.at("usable").get<bool>();
  f.unusable_reason = report::Get(j, "unusable_reason", std::string());
  f.iterations = j.at("iterations").get<int>();
  f.rms_error_m = report::Num(j, "rms_error_m");
  f.relative_rms_error = report::Num(j, "relative_rms_error");
  f.covariance_available = j.at("covariance_available").get<bool>();
  f.covariance_note = report::Get(j, "covariance_note", std::string());
}

void to_json(Json& j, const MatchCandidate& c) {
  j = {{"damper_id", c.damper.value},
       {"damper", c.damper_name},
       {"setting", c.setting},
       {"optimized", c.optimized},
       {"distance_N", c.distance_N},
       {"relative_distance", c.relative_distance},
       {"max_difference_N", c.max_difference_N},
       {"extrapolated_fraction", c.extrapolated_fraction}};
}

void from_json(const Json& j, MatchCandidate& c) {
  c.damper.value = j.at("damper_id").get<int64_t>();
  c.damper_name = j.at("damper").get<std::string>();
  c.setting = j.at("setting").get<std::string>();
  c.optimized = j.at("optimized").get<bool>();
  c.distance_N = report::Num(j, "distance_N");
  c.relative_distance = report::Num(j, "relative_distance");
  c.max_difference_N = report::Num(j, "max_difference_N");
  c.extrapolated_fraction = report::Num(j, "extrapolated_fraction");
}

}  // namespace rig

namespace report {
namespace {

std::string Number(double x, int precision = 5) { return std::isfinite(x) ? ToText(x, precision) : std::string("n/a"); }

const char* kFormulation =
    "output error: K̄·x + D̄(ẋ) = F − F₀ simulated from the measured force (RK4), compared with the measured deflection; "
    "Ceres, Huber loss, bounded parameters; stderr from Ceres' covariance";

}  // namespace

void to_json(Json& j, const ImportRigOutput& r) {
  j = {{"outcome", r.dry_run ? "dry_run" : "imported"},
       {"run_id", r.run_id},
       {"name", r.name},
       {"samples", r.samples},
       {"sample_rate_hz", r.sample_rate_hz},
       {"duration_s", r.duration_s},
       {"metadata_keys", r.metadata_keys},
       {"extra_channels", r.extra_channels},
       {"notes", r.notes},
       {"db", r.db_path}};
}

void from_json(const Json& j, ImportRigOutput& r) {
  r.dry_run = j.at("outcome").get<std::string>() == "dry_run";
  r.run_id = j.at("run_id").get<int64_t>();
  r.name = j.at("name").get<std::string>();
  r.samples = j.at("samples").get<int64_t>();
  r.sample_rate_hz = Num(j, "sample_rate_hz");
  r.duration_s = Num(j, "duration_s");
  r.metadata_keys = j.at("metadata_keys").get<int>();
  r.extra_channels = j.at("extra_channels").get<std::vector<std::string>>();
  r.notes = j.at("notes").get<std::vector<std::string>>();
  r.db_path = j.at("db").get<std::string>();
}

void WriteText(const ImportRigOutput& r, const TextOptions&, std::ostream& out) {
  out << (r.dry_run ? "Dry run, nothing written: would import rig run " : "Imported rig run ") << r.run_id << " '"
      << r.name << "': " << r.samples << " samples at " << ToText(r.sample_rate_hz, 6) << " Hz ("
      << ToText(r.duration_s, 6) << " s), " << r.metadata_keys << " metadata keys, " << r.extra_channels.size()
      << " extra channels, into " << r.db_path << '\n';
  for (const std::string& note : r.notes) out << Wrap("note: " + note, 120, "  ");
  if (!r.dry_run) out << "Next: dampsel fit " << r.run_id << " --db " << r.db_path << '\n';
}

void to_json(Json& j, const FitOutput& f) {
  j = {{"run_id", f.run.id}, {"run", f.run.name}};
  j.update(Json(f.fit));
  j["samples"] = f.run.samples;
  j["sample_rate_hz"] = f.run.sample_rate_hz;
  if (f.fit_id) j["fit_id"] = *f.fit_id;
}

void from_json(const Json& j, FitOutput& f) {
  f.run.id = j.at("run_id").get<int64_t>();
  f.run.name = j.at("run").get<std::string>();
  f.fit = j.get<rig::ReferenceFit>();
  f.run.samples = j.at("samples").get<int64_t>();
  f.run.sample_rate_hz = Num(j, "sample_rate_hz");
  f.fit_id.reset();
  if (j.contains("fit_id")) f.fit_id = j.at("fit_id").get<int64_t>();
}

void WriteText(const FitOutput& o, const TextOptions&, std::ostream& out) {
  const rig::ReferenceFit& f = o.fit;
  const std::string model = rig::ToString(f.model);
  out << "Rig run " << o.run.id << " '" << o.run.name << "' (" << o.run.samples << " samples at "
      << ToText(o.run.sample_rate_hz, 6) << " Hz), " << model << " reference\n"
      << kFormulation << "\n\n";
  std::vector<std::vector<std::string>> rows;
  rows.reserve(f.parameters.size());
  for (const auto& p : f.parameters) rows.push_back({p.name, Number(p.value, 6), Number(p.stderr_value, 3)});
  PrintTable(out, {"parameter", "value", "stderr"}, rows);
  out << "\ndeflection error r.m.s. " << Number(1e3 * f.rms_error_m, 4) << " mm ("
      << Number(100.0 * f.relative_rms_error, 3) << " % of the deflection r.m.s.); cost " << Number(f.cost, 6) << "; "
      << f.iterations << " iterations; Ceres: " << damper::ToString(f.termination)
      << (f.Converged() ? "" : " (did not converge)") << '\n';
  if (!f.covariance_note.empty()) out << "note: " << f.covariance_note << '\n';
  const std::string stored = o.fit_id ? "Stored as fit " + std::to_string(*o.fit_id) : std::string("Not stored");
  if (!f.usable) {
    out << "NOT USABLE: " << f.unusable_reason << ".\n" << stored << " with that verdict.\n";
    return;
  }
  if (!o.html_path.empty()) out << "HTML report: " << o.html_path << '\n';
  out << stored << ". Next: dampsel match " << o.run.id << " --model " << model << " --db " << o.db_path << '\n';
}

std::string MatchDistanceMeasure(const rig::MatchResult& m) {
  const double lo = m.grid.velocity_mps.empty() ? NAN : m.grid.velocity_mps.front();
  const double hi = m.grid.velocity_mps.empty() ? NAN : m.grid.velocity_mps.back();
  return "r.m.s. over the record's velocity distribution (" + ToText(lo, 3) + " to " + ToText(hi, 3) +
         " m/s at the wheel, 0.5–99.5 %) of MR·F_d(MR·v) − D̄(v), in N";
}

const char* ToString(MatchModelSource source) {
  switch (source) {
    case MatchModelSource::kOption:
      return "option";
    case MatchModelSource::kStoredFit:
      return "stored_fit";
    case MatchModelSource::kDefault:
      return "default";
  }
  return "?";
}

std::string MatchModelBasis(const MatchOutput& o) {
  switch (o.model_source) {
    case MatchModelSource::kOption:
      return "";
    case MatchModelSource::kStoredFit:
      return "that of fit " + std::to_string(o.model_fit_id.value_or(0)) +
             ", the run's latest usable fit (--model takes another)";
    case MatchModelSource::kDefault:
      return "asymmetric, the default: the run has no usable fit (dampsel fit stores one; --model takes another)";
  }
  return "";
}

void to_json(Json& j, const MatchOutput& o) {
  const rig::MatchResult& m = o.match;
  j = {{"model_source", ToString(o.model_source)},
       {"model_fit_id", o.model_fit_id ? Json(*o.model_fit_id) : Json(nullptr)},
       {"fit", o.fit},
       {"distance_measure", MatchDistanceMeasure(m)},
       {"velocity_min_mps", m.grid.velocity_mps.empty() ? NAN : m.grid.velocity_mps.front()},
       {"velocity_max_mps", m.grid.velocity_mps.empty() ? NAN : m.grid.velocity_mps.back()},
       {"reference_rms_force_N", m.reference_rms_force_N},
       {"motion_ratio", o.motion_ratio},
       {"matched", m.matched},
       {"max_relative_distance", m.max_relative_distance},
       {"dampers", m.dampers},
       {"settings", m.settings},
       {"velocity_grid_mps", m.grid.velocity_mps},
       {"velocity_weights", m.grid.weight},
       {"candidates", Json::array()}};
  if (!o.left_out.empty()) j["left_out"] = o.left_out;
  int rank = 0;
  for (const auto& c : m.candidates) {
    Json x = {{"rank", ++rank}};
    x.update(Json(c));
    j["candidates"].push_back(std::move(x));
  }
}

void from_json(const Json& j, MatchOutput& o) {
  rig::MatchResult& m = o.match;
  const std::string source = Get(j, "model_source", std::string("option"));
  for (MatchModelSource s : {MatchModelSource::kOption, MatchModelSource::kStoredFit, MatchModelSource::kDefault}) {
    if (source == ToString(s)) o.model_source = s;
  }
  if (j.contains("model_fit_id") && !j.at("model_fit_id").is_null())
    o.model_fit_id = j.at("model_fit_id").get<int64_t>();
  o.fit = j.at("fit").get<FitOutput>();
  m.reference_rms_force_N = Num(j, "reference_rms_force_N");
  o.motion_ratio = Num(j, "motion_ratio");
  m.matched = j.at("matched").get<bool>();
  m.max_relative_distance = Num(j, "max_relative_distance");
  m.dampers = j.at("dampers").get<int>();
  m.settings = j.at("settings").get<int>();
  m.grid.velocity_mps = j.at("velocity_grid_mps").get<std::vector<double>>();
  m.grid.weight = j.at("velocity_weights").get<std::vector<double>>();
  m.candidates = j.at("candidates").get<std::vector<rig::MatchCandidate>>();
  o.left_out = Get(j, "left_out", std::vector<std::string>());
}

void WriteText(const MatchOutput& o, const TextOptions&, std::ostream& out) {
  const rig::ReferenceFit& f = o.fit.fit;
  const rig::MatchResult& m = o.match;
  out << "Rig run " << o.fit.run.id << " '" << o.fit.run.name << "': " << rig::ToString(f.model) << " reference (";
  for (std::size_t i = 0; i < f.parameters.size(); ++i)
    out << (i ? ", " : "") << f.parameters[i].name << " " << Number(f.parameters[i].value, 5);
  out << ")\n";
  if (const std::string basis = MatchModelBasis(o); !basis.empty()) out << "model: " << basis << '\n';
  out << "distance: " << MatchDistanceMeasure(m) << "; the reference's r.m.s. force there is "
      << Number(m.reference_rms_force_N, 4) << " N\n"
      << m.dampers << " dampers, " << m.settings
      << " measured settings, adjustable ones also at their nearest position (NLopt BOBYQA)\n";
  if (!o.left_out.empty()) out << Wrap(OneBranchLine("matched", o.left_out));
  out << '\n';
  std::vector<std::vector<std::string>> rows;
  int rank = 0;
  for (const auto& c : m.candidates) {
    rows.push_back({std::to_string(++rank), std::to_string(c.damper.value) + " " + c.damper_name,
                    c.setting + (c.optimized ? " (opt)" : ""), Number(c.distance_N, 4),
                    Number(100.0 * c.relative_distance, 3), Number(c.max_difference_N, 4),
                    Number(100.0 * c.extrapolated_fraction, 3)});
  }
  PrintTable(out, {"rank", "damper", "setting", "distance [N]", "relative [%]", "max diff [N]", "extrapolated [%]"},
             rows);
  if (!m.matched && !m.candidates.empty()) {
    out << "\nNo catalogue damper matches: even the nearest is "
        << Number(100.0 * m.candidates.front().relative_distance, 3)
        << " % of the reference's r.m.s. force away (a match is within " << Number(100.0 * m.max_relative_distance, 3)
        << " %).\n";
  }
}

void WriteCsv(const MatchOutput& o, std::ostream& out) {
  out << "rank,damper_id,damper,setting,optimized,distance_N,relative_distance,max_difference_N,extrapolated_"
         "fraction\n";
  int rank = 0;
  for (const auto& c : o.match.candidates) {
    out << ++rank << ',' << c.damper.value << ',' << CsvField(c.damper_name) << ',' << CsvField(c.setting) << ','
        << (c.optimized ? 1 : 0) << ',' << FormatNumber(c.distance_N) << ',' << FormatNumber(c.relative_distance) << ','
        << FormatNumber(c.max_difference_N) << ',' << FormatNumber(c.extrapolated_fraction) << '\n';
  }
}

namespace {

// A scenario as the user gives it to --scenarios (the weight only when not 1).
std::string ScenarioItem(const rank::Scenario& s) {
  std::ostringstream item;
  if (s.kind == rank::Scenario::Kind::kBump) {
    item << "bump:" << ToText(s.bump_height_m);
  } else {
    item << "iso8608:" << s.road.road_class;
  }
  item << '@' << ToText(s.speed_mps);
  if (s.weight != 1.0) item << '*' << ToText(s.weight);
  return item.str();
}

}  // namespace

RunsOutput::RankRun SummarizeRankRun(const catalogue::StoredRankRun& run) {
  RunsOutput::RankRun r;
  r.id = run.id;
  r.created_at = run.created_at;
  r.dampsel_version = run.dampsel_version;
  RankOutput stored;
  try {
    stored = FromStoredRun(run);
  } catch (const std::runtime_error&) {
    r.unreadable = "stored by dampsel " + run.dampsel_version + " without a summary";
    return r;
  }
  for (const rank::Scenario& s : stored.inputs.scenarios) r.scenarios.push_back(ScenarioItem(s));
  r.kinds = stored.inputs.kinds;
  r.candidates = static_cast<int>(stored.result.candidates.size());
  r.feasible_candidates = stored.result.feasible_candidates();
  if (const rank::Candidate* best = stored.result.best_feasible())
    r.best = RunsOutput::RankRun::Best{best->damper.value, best->damper_name, best->setting, best->score.cost};
  return r;
}

void to_json(Json& j, const RunsOutput& r) {
  j = {{"rank_runs", Json::array()}, {"rig_runs", Json::array()}};
  for (const auto& x : r.rank_runs) {
    Json run = {{"id", x.id}, {"created_at", x.created_at}, {"dampsel_version", x.dampsel_version}};
    if (!x.unreadable.empty()) {
      run["unreadable"] = x.unreadable;
    } else {
      run["scenarios"] = x.scenarios;
      run["kinds"] = x.kinds;
      run["candidates"] = x.candidates;
      run["feasible_candidates"] = x.feasible_candidates;
      run["best"] = nullptr;
      if (x.best) {
        run["best"] = {{"damper_id", x.best->damper_id},
                       {"damper", x.best->damper},
                       {"setting", x.best->setting},
                       {"cost", x.best->cost}};
      }
    }
    j["rank_runs"].push_back(std::move(run));
  }
  for (const auto& x : r.rig_runs) {
    j["rig_runs"].push_back({{"id", x.info.id},
                             {"name", x.info.name},
                             {"imported_at", x.info.imported_at},
                             {"samples", x.info.samples},
                             {"sample_rate_hz", x.info.sample_rate_hz},
                             {"fits", x.fits},
                             {"source", x.info.source_path}});
  }
}

void from_json(const Json& j, RunsOutput& r) {
  r.rank_runs.clear();
  r.rig_runs.clear();
  for (const Json& x : j.at("rank_runs")) {
    RunsOutput::RankRun run;
    run.id = x.at("id").get<int64_t>();
    run.created_at = x.at("created_at").get<std::string>();
    run.dampsel_version = x.at("dampsel_version").get<std::string>();
    run.unreadable = Get<std::string>(x, "unreadable", "");
    if (run.unreadable.empty()) {
      run.scenarios = x.at("scenarios").get<std::vector<std::string>>();
      run.kinds = x.at("kinds").get<std::string>();
      run.candidates = x.at("candidates").get<int>();
      run.feasible_candidates = x.at("feasible_candidates").get<int>();
      if (const Json& b = x.at("best"); !b.is_null()) {
        run.best = RunsOutput::RankRun::Best{b.at("damper_id").get<int64_t>(), b.at("damper").get<std::string>(),
                                             b.at("setting").get<std::string>(), Num(b, "cost")};
      }
    }
    r.rank_runs.push_back(std::move(run));
  }
  for (const Json& x : j.at("rig_runs")) {
    RunsOutput::RigRun run;
    run.info.id = x.at("id").get<int64_t>();
    run.info.name = x.at("name").get<std::string>();
    run.info.imported_at = x.at("imported_at").get<std::string>();
    run.info.samples = x.at("samples").get<int64_t>();
    run.info.sample_rate_hz = Num(x, "sample_rate_hz");
    run.fits = x.at("fits").get<int>();
    run.info.source_path = x.at("source").get<std::string>();
    r.rig_runs.push_back(std::move(run));
  }
}

void WriteText(const RunsOutput& r, const TextOptions& text, std::ostream& out) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& x : r.rank_runs) {
    if (!x.unreadable.empty()) {
      rows.push_back({std::to_string(x.id), x.created_at, x.unreadable, "", "", "", ""});
      continue;
    }
    std::string scenarios;  // "C@20" for "iso8608:C@20"
    for (const std::string& s : x.scenarios)
      scenarios += (scenarios.empty() ? "" : " ") + (s.rfind("iso8608:", 0) == 0 ? s.substr(8) : s);
    rows.push_back(
        {std::to_string(x.id), x.created_at, scenarios, x.kinds.empty() ? "all" : x.kinds,
         std::to_string(x.feasible_candidates) + " of " + std::to_string(x.candidates),
         x.best ? std::to_string(x.best->damper_id) + " " + x.best->damper + " at " + x.best->setting : "none",
         x.best ? ToText(x.best->cost, 4) : ""});
  }
  const std::vector<std::string> rank_header{"run",      "created (UTC)", "scenarios", "kinds",
                                             "feasible", "best feasible", "cost"};
  if (!text.wide) FitColumn(rank_header, &rows, 5);  // the best candidate's name, in the middle
  out << Wrap(
      "Rank runs (scenarios: ISO 8608 class@m/s, bump:m@m/s, *weight; cost: 1 = as delivered; dampsel runs "
      "--show ID prints one again, dampsel report ID draws it)");
  PrintTable(out, rank_header, rows);
  std::vector<std::vector<std::string>> rigs;
  for (const auto& x : r.rig_runs) {
    rigs.push_back({std::to_string(x.info.id), x.info.name, x.info.imported_at, std::to_string(x.info.samples),
                    ToText(x.info.sample_rate_hz, 6), std::to_string(x.fits), x.info.source_path});
  }
  const std::vector<std::string> header{"run", "name", "imported (UTC)", "samples", "rate [Hz]", "fits", "source"};
  if (!text.wide) FitColumn(header, &rigs, 6);  // the source path, in the middle
  out << "\nRig runs (dampsel import rig; fit and match them by id or name)\n";
  PrintTable(out, header, rigs);
}

}  // namespace report
}  // namespace dampsel
