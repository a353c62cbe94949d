// Every command's result type: its JSON reads back into the same result
// (to_json → from_json → to_json gives the same text), and report::Write
// sends each format to the one place that writes it.
#include "report/output.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "report/comfort_output.h"
#include "report/db_output.h"
#include "report/design_output.h"
#include "report/emulate_output.h"
#include "report/import_output.h"
#include "report/list_output.h"
#include "report/paper.h"
#include "report/rank_output.h"
#include "report/ride_output.h"
#include "report/rig_output.h"
#include "report/show_output.h"
#include "report/simulate_output.h"

namespace dampsel::report {
namespace {

template <class T>
void ExpectRoundTrip(const T& value) {
  const std::string text = Json(value).dump();
  const T back = Json::parse(text).get<T>();
  EXPECT_EQ(Json(back).dump(), text);
}

RideOutput SampleRide(bool exact) {
  RideOutput r;
  r.damper = "linear 1500 N·s/m";
  r.road = "iso8608:C";
  r.speed_mps = 20.0;
  r.duration_s = 60.0;
  r.motion_ratio = 0.62;
  r.method = exact ? "exact" : "time";
  r.metrics.comfort = {0.71, 1.3, 2.9, 3.4, "fairly uncomfortable"};
  r.metrics.dlc = 0.23;
  r.metrics.liftoff_fraction = 1e-4;
  r.metrics.liftoff_probability = NAN;  // written as null, read back as NaN
  r.metrics.rel_rms_m = 0.012;
  r.metrics.rel_peak_m = 0.041;
  r.metrics.extrapolated_fraction = 0.02;
  if (exact) r.linearization = ride::LinearizationSummary{1234.5, 0.17, 7, true};
  if (!exact) r.csv_path = "ride.csv";
  if (!exact) r.vehicle_caveat = "vehicle x: unsprung_mass_kg is a placeholder in its source";
  return r;
}

TEST(Output, RideRoundTrips) {
  ExpectRoundTrip(SampleRide(true));
  ExpectRoundTrip(SampleRide(false));
  const RideOutput back = Json(SampleRide(true)).get<RideOutput>();
  EXPECT_TRUE(std::isnan(back.metrics.liftoff_probability));
  ASSERT_TRUE(back.linearization);
  EXPECT_EQ(back.linearization->iterations, 7);
  EXPECT_EQ(back.metrics.comfort.comfort_label, "fairly uncomfortable");
}

TEST(Output, ComfortRoundTrips) {
  ComfortOutput c;
  c.file = "seat.csv";
  c.column = "az_g";
  c.time_column = "time_ms";
  c.comfort.axis = ride::Axis::kX;
  c.comfort.weighting = ride::Weighting::kWd;
  c.comfort.metrics = {0.4, 0.9, 1.1, 4.2, "a little uncomfortable"};
  c.comfort.samples = 12000;
  c.comfort.sample_rate_hz = 200.0;
  c.comfort.duration_s = 60.0;
  c.comfort.mean_removed_mps2 = 9.79;
  c.comfort.band_complete = true;
  c.comfort.weighting_deviation_pct = 0.8;
  c.comfort.notes = {"a note"};
  ExpectRoundTrip(c);
}

TEST(Output, VehiclesRoundTripAsAListOfObjectsWithName) {
  VehiclesOutput v;
  model::VehiclePreset p;
  p.name = "test-front";
  p.title = "A test corner";
  p.source = "none";
  p.licence = "BSD-3-Clause";
  p.path = "db/vehicles/test-front.toml";
  p.car.sprung_mass_kg = 400.0;
  p.motion_ratio = 0.7;
  v.presets = {p, p};
  v.presets[1].name = "test-rear";
  ExpectRoundTrip(v);
  const Json j = v;
  ASSERT_TRUE(j.is_array());
  EXPECT_EQ(j.at(1).at("name"), "test-rear");
  EXPECT_GT(j.at(0).at("body_frequency_hz").get<double>(), 0.5);
}

TEST(Output, RankInputsRoundTrip) {
  RankOutput r;
  r.inputs.vehicle.car.sprung_mass_kg = 300.0;
  r.inputs.vehicle.motion_ratio = 0.8;
  r.inputs.vehicle.travel_compression_m = r.inputs.vehicle.travel_extension_m = 0.07;
  r.inputs.scenarios = rank::ParseScenarios("iso8608:B@30*2,bump:0.05@10");
  r.inputs.weights = "comfort=1,road=2";
  r.inputs.top = 4;
  r.inputs.verify = true;
  r.inputs.controller = "two-dof";
  r.inputs.force_limit_N = 2000.0;
  r.inputs.kinds = "measured";
  r.inputs.settings = {{"catalogue SHA-256", "ab12"}};
  r.inputs.vehicle_caveat = "vehicle x: unsprung_mass_kg is a placeholder in its source";
  r.inputs.left_out = {"Half One (31) setting 's': no rebound branch"};
  r.inputs.settings_only = {"Acme Twin (3): settings 'a' and 'b' are at the same position (LS 1)"};
  r.run_id = int64_t{1} << 40;
  ExpectRoundTrip(r);
  r.run_id.reset();
  r.not_stored_reason = "read-only";
  ExpectRoundTrip(r);
  const RankOutput back = Json(r).get<RankOutput>();
  ASSERT_EQ(back.inputs.scenarios.size(), 2u);
  EXPECT_EQ(back.inputs.scenarios[0].weight, 2.0);
  EXPECT_EQ(back.inputs.vehicle.travel_extension_m, 0.07);
  EXPECT_EQ(back.inputs.left_out, r.inputs.left_out);
  EXPECT_EQ(back.inputs.settings_only, r.inputs.settings_only);
}

// The line on a vehicle that breaks a constraint as delivered: absent when
// the installed damper is feasible or the run does not say, else with the
// constraint and the lift-off figure against its limit; kept by the JSON.
TEST(Output, RankSaysWhenTheInstalledDamperBreaksAConstraint) {
  RankOutput r;
  r.inputs.vehicle.car.suspension_damping_Nspm = 3766.0;
  r.inputs.liftoff_max = 1e-3;
  r.inputs.vehicle.travel_compression_m = r.inputs.vehicle.travel_extension_m = 0.08;
  EXPECT_EQ(InstalledVerdict(r.result, r.inputs), "");
  rank::Score installed;
  installed.cost = 1.0;
  r.result.installed = installed;
  EXPECT_EQ(InstalledVerdict(r.result, r.inputs), "");
  installed.feasible = false;
  installed.violated = "lift-off probability above its limit (ISO 8608 D at 10 m/s)";
  installed.scenarios.push_back({1.7, 0.4, 0.01, 0.00882, 3000.0, true, 0.03, false, 0.0, 0.2});
  r.result.installed = installed;
  const std::string line = InstalledVerdict(r.result, r.inputs);
  EXPECT_NE(line.find("installed 3766 N·s/m damper gives lift-off probability above its limit (ISO 8608 D at 10 m/s); "
                      "lift-off probability 0.882 %, limit 0.1 %. No candidate meets"),
            std::string::npos)
      << line;
  EXPECT_EQ(line.find("working space"), std::string::npos) << line;  // within the travel: not a figure to give
  r.inputs.vehicle.travel_compression_m = r.inputs.vehicle.travel_extension_m = 0.025;
  EXPECT_NE(InstalledVerdict(r.result, r.inputs).find("; working space 30 mm, travel 25 mm"), std::string::npos);
  const rank::RankResult back = Json(r.result).get<rank::RankResult>();
  ASSERT_TRUE(back.installed);
  EXPECT_FALSE(back.installed->feasible);
  EXPECT_EQ(back.installed->violated, installed.violated);
}

TEST(Output, EmulateRoundTrips) {
  EmulateOutput e;
  e.damper = "3 Öhlins TTX25 at c12/r12";
  e.road = "iso8608:C";
  e.reference_stiffness_Npm = 20000.0;
  e.speed_mps = 20.0;
  e.duration_s = 200.0;
  e.installed_damping_Nspm = 1500.0;
  e.installed_stiffness_Npm = 20000.0;
  e.sensor_noise = 0.01;
  e.emulation.accel_error_pct = 0.9;
  e.emulation.accel_error_wk_pct = 0.3;
  e.emulation.rel_error_pct = 0.2;
  e.emulation.peak_force_N = 1800.0;
  e.emulation.lead_ratio = 4.0;
  ExpectRoundTrip(e);
  e.emulation.lead_trials = {{8.0, 0.002, 0.7, 0.25, 0.15, 1900.0, 1700.0}, {4.0, 0.0, 0.9, 0.3, 0.2, 1800.0, 1600.0}};
  ExpectRoundTrip(e);
  EXPECT_EQ(Json(e).at("lead_trials").size(), 2u);
  EXPECT_EQ(LeadTrialsText(e.emulation),
            "Lead ratios tried: 4 was kept, the largest whose command the force limit clips in at most 0.1 % of the "
            "samples (--lead-ratio N runs another).");
  EXPECT_EQ(LeadTrialsRows(e.emulation).front(),
            (std::vector<std::string>{"8", "0.2", "0.7", "0.25", "0.15", "1900", "1700"}));
  e.emulation.lead_trials.back().command_saturated_fraction = 0.01;  // no ratio met the rule: the last is kept
  EXPECT_NE(LeadTrialsText(e.emulation).find("4 was kept, the smallest; each ratio's command is clipped"),
            std::string::npos)
      << LeadTrialsText(e.emulation);
  e.emulation.lead_trials.resize(1);  // the first ratio kept: nothing to say
  EXPECT_EQ(LeadTrialsText(e.emulation), "");
  e.vehicle_caveat = "vehicle x: tyre_stiffness_Npm is a placeholder in its source";
  ExpectRoundTrip(e);
  e.emulation.controller = sim::ControllerKind::kPaper;
  e.emulation.emulatable = false;
  e.emulation.limit_broken = "power limit 2000 W";
  e.csv_path = "e.csv";
  ExpectRoundTrip(e);
  EXPECT_FALSE(Json(e).contains("lead_ratio"));  // the paper's controller has no lead
}

FitOutput SampleFit() {
  FitOutput f;
  f.run.id = 3;
  f.run.name = "rig \"A\"";
  f.run.samples = 30000;
  f.run.sample_rate_hz = 1000.0;
  f.fit.model = rig::ReferenceModel::kBilinear;
  f.fit.parameters = {{"stiffness_Npm", 20100.0, 12.0}, {"damping_Nspm", 1490.0, NAN}};
  f.fit.cost = 0.5;
  f.fit.termination = damper::CeresTermination::kConvergence;
  f.fit.iterations = 12;
  f.fit.rms_error_m = 1e-4;
  f.fit.relative_rms_error = 0.01;
  return f;
}

TEST(Output, RigResultsRoundTrip) {
  FitOutput f = SampleFit();
  ExpectRoundTrip(f);
  f.fit_id = 9;
  f.fit.usable = false;
  f.fit.unusable_reason = "the deflection error is 98 % of the deflection";
  ExpectRoundTrip(f);
  const FitOutput back = Json(f).get<FitOutput>();
  ASSERT_EQ(back.fit.parameters.size(), 2u);
  EXPECT_EQ(back.fit.parameters[1].name, "damping_Nspm");
  EXPECT_TRUE(std::isnan(back.fit.parameters[1].stderr_value));
  EXPECT_TRUE(back.fit.Converged());
  // Ceres' own name, read back as itself; "converged" follows from it.
  f.fit.termination = damper::CeresTermination::kNoConvergence;
  ExpectRoundTrip(f);
  EXPECT_EQ(Json(f).at("termination"), "NO_CONVERGENCE");
  EXPECT_EQ(Json(f).at("converged"), false);
  EXPECT_EQ(Json(f).get<FitOutput>().fit.termination, damper::CeresTermination::kNoConvergence);

  MatchOutput m;
  m.fit = SampleFit();
  m.motion_ratio = 0.7;
  m.match.grid = {{-0.5, 0.0, 0.5}, {0.25, 0.5, 0.25}};
  m.match.reference_rms_force_N = 400.0;
  m.match.max_relative_distance = 0.25;
  m.match.matched = true;
  m.match.dampers = 2;
  m.match.settings = 5;
  m.match.candidates.resize(2);
  m.match.candidates[0].damper.value = 4;
  m.match.candidates[0].damper_name = "USC \"x\"";
  m.match.candidates[0].setting = "t1";
  m.match.candidates[1].optimized = true;
  m.left_out = {"Half One (31) setting 's': no rebound branch"};
  m.model_source = MatchModelSource::kStoredFit;
  m.model_fit_id = 3;
  ExpectRoundTrip(m);
  EXPECT_EQ(Json(m).get<MatchOutput>().left_out, m.left_out);
  EXPECT_EQ(Json(m).get<MatchOutput>().model_source, MatchModelSource::kStoredFit);
  EXPECT_EQ(Json(m).get<MatchOutput>().model_fit_id, std::optional<int64_t>(3));
  std::ostringstream text;
  Write(m, Format::kText, text);
  EXPECT_NE(text.str().find("\nNot matched, one branch only: Half One (31) setting 's': no rebound branch (import"),
            std::string::npos)
      << text.str();
  std::ostringstream csv;
  Write(m, Format::kCsv, csv);
  EXPECT_NE(csv.str().find("\n1,4,\"USC \"\"x\"\"\",\"t1\",0,"), std::string::npos) << csv.str();

  ImportRigOutput i{5, "run", "cat.sqlite", 1000, 500.0, 2.0, 3, {"acc_mps2"}, {"column 'a_g' is read in mps2"}};
  ExpectRoundTrip(i);
  i.dry_run = true;
  ExpectRoundTrip(i);
}

TEST(Output, ListSimulateAndRunsRoundTrip) {
  ListOutput l;
  l.dampers.resize(2);
  l.dampers[0].id.value = int64_t{1} << 40;
  l.dampers[0].info.make = "Öhlins";
  l.dampers[0].info.model = "TTX25 \"MkII\"";
  l.dampers[0].info.adjustable = true;
  l.dampers[0].settings = 7;
  l.dampers[1].info.licence = "BSD-3-Clause; see LICENSE";
  l.dampers[1].info.source_path = "rig/run 3.csv";
  ExpectRoundTrip(l);
  // A user's import has no repository: the source is the file it read (the column was empty).
  std::ostringstream text;
  Write(l, Format::kText, text);
  EXPECT_NE(text.str().find(" rig/run 3.csv "), std::string::npos) << text.str();
  std::ostringstream csv;
  Write(l, Format::kCsv, csv);
  EXPECT_NE(csv.str().find(",\"Öhlins\",\"TTX25 \"\"MkII\"\"\","), std::string::npos) << csv.str();

  SimulateOutput s;
  s.controller = "paper";
  s.reference_damping_Nspm = 3000.0;
  s.samples = 20001;
  s.summary = {812.0, 0.01, 0.03, NAN};
  ExpectRoundTrip(s);

  RunsOutput r;
  r.rank_runs.resize(3);
  r.rank_runs[0].id = 1;
  r.rank_runs[0].scenarios = {"iso8608:C@20*2", "bump:0.05@10"};
  r.rank_runs[0].kinds = "measured";
  r.rank_runs[0].candidates = 8;
  r.rank_runs[0].feasible_candidates = 3;
  r.rank_runs[0].best = RunsOutput::RankRun::Best{2, "Öhlins TTX25 MkII", "LS 8 / HS 4.3", 0.93};
  r.rank_runs[1].id = 2;  // no feasible candidate
  r.rank_runs[2].id = 3;
  r.rank_runs[2].unreadable = "stored by dampsel 0.0.9 without a summary";
  r.rig_runs.resize(1);
  r.rig_runs[0].info.name = "sweep";
  r.rig_runs[0].fits = 2;
  ExpectRoundTrip(r);
}

TEST(Output, PaperRoundTrips) {
  PaperOutput p{"paper", {}};
  p.rows.push_back({"peak |F_c|", "N", 812.0, "about 812", 811.7, "step test 1"});
  p.rows.push_back({"closed loop", "", std::nullopt, "stable", 1.0, ""});
  ExpectRoundTrip(p);
  EXPECT_EQ(Json(p).at("rows").at(1).at("paper"), "stable");
}

TEST(Output, DesignRoundTrips) {
  DesignOutput d;
  d.controller = "two-dof";
  d.w1 = "1000/(0.01s + 1)";
  d.w2 = "none";
  d.w3 = "(0.01s + 1)/1";
  d.termination = "success";
  d.sb10hd_order = 4;
  d.feedback.a = Eigen::MatrixXd{{-4374.4, 0.0}, {1.0, -100.0}};
  d.feedback.b = Eigen::MatrixXd{{1.0}, {0.5}};
  d.feedback.c = Eigen::MatrixXd{{2.0, 3.0}};
  d.feedback.d = Eigen::MatrixXd{{0.0}};
  d.zpk.poles = Eigen::VectorXcd{{{-4374.4, 0.0}, {-100.0, 0.0}}};
  d.zpk.zeros = Eigen::VectorXcd{{{-0.6, 7.3}}};
  d.zpk.gain = 2.5e6;
  d.sensitivity_db = {{1.0, -40.0}, {200.0, -20.2}};
  d.margins = sim::LoopMargins{true, INFINITY, NAN, 61.0, 12.0, 1.3, 30.0};
  d.actuator_bandwidth_hz = 50.0;
  ExpectRoundTrip(d);
  const DesignOutput back = Json(d).get<DesignOutput>();
  EXPECT_EQ(back.feedback.a, d.feedback.a);
  EXPECT_EQ(back.zpk.zeros(0), d.zpk.zeros(0));
  d.feedback.a.resize(0, 0);  // a static gain: order 0, B is 0×1, C 1×0
  d.feedback.b.resize(0, 1);
  d.feedback.c.resize(1, 0);
  d.margins.reset();
  ExpectRoundTrip(d);
  EXPECT_EQ(Json(d).get<DesignOutput>().feedback.c.rows(), 1);
}

TEST(Output, ImportRoundTrips) {
  ImportOutput i;
  i.files.resize(3);
  i.files[0].file = "a.csv";
  i.files[0].damper = "Öhlins TTX25";
  i.files[0].settings_added = 2;
  i.files[0].repairs = {{catalogue::RepairRuleFromString("merge-duplicates"), "c12: 2 points"}};
  i.files[0].notes = {"a note"};
  i.files[1].file = "b.csv";
  i.files[1].outcome = catalogue::ImportOutcome::kAlreadyImported;
  i.files[1].import_id = 4;
  i.files[2].file = "run.csv";
  i.files[2].outcome = catalogue::ImportOutcome::kDryRun;
  i.files[2].dyno = DynoImportFigures{"s1", 5, 1000.0, 0.52, 12, 12, true, NAN, false};
  ExpectRoundTrip(i);
  std::ostringstream text;
  Write(i, Format::kText, text);
  EXPECT_NE(text.str().find("b.csv: already imported (same SHA-256, import #4)"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("run.csv: dry run, would add setting 's1'"), std::string::npos) << text.str();
  EXPECT_EQ(text.str().find("gas force"), std::string::npos) << text.str();  // kept: NaN
}

TEST(Output, ShowRoundTrips) {
  ShowOutput s;
  s.id = 1;
  s.info.make = "Öhlins";
  s.info.model = "TTX25";
  s.info.adjustable = true;
  s.info.adjusters = {{"LS", "clicks", "low-speed bleed", 1.0, damper::Softer::kIncreasing},
                      {"HS", "turns", "high-speed preload", std::nullopt, std::nullopt}};
  damper::AdjusterRange ls;
  ls.name = "LS";
  ls.unit = "clicks";
  ls.min = 0.0;
  ls.max = 24.0;
  ls.softer_from_data = true;
  ls.measured = {0.0, 12.0, 24.0};
  s.ranges = {ls};  // HS has no range: what the catalogue says is written instead
  catalogue::SettingRow x;
  x.label = "0-4.3";
  x.adjusters = {{"LS", 0.0}, {"HS", 4.3}};
  x.compression = {{0.05, 0.1, 0.25}, {150.0, 260.0, 480.0}};
  x.rebound = {{0.05, 0.1, 0.25}, {300.0, 520.0, 900.0}};
  s.settings = {x};
  x.label = "one branch";
  x.rebound = {};
  s.settings.push_back(x);
  s.speeds_mps = {0.1, 0.5};
  s.corner.motion_ratio = 0.7;
  s.cross_checks = {{"0-4.3", "other chart", "rebound", 6, 12.0, 3.1, 5.0}};
  catalogue::StoredDynoRun run{"s1", 1000.0, 10.0, 9, 0.12, 100.0, std::nullopt, 41.0, R"({"rig":"A"})", {}, {}, {}};
  s.dyno_runs = {run};
  s.fits = {{"0-4.3", "rebound", "bilinear", R"({"c_low_Nspm":4006.5,"knee_mps":0.08})", 3.2, "CONVERGENCE"}};
  s.repairs = {{"a.csv", "sort", "2 points"}};
  s.validate = true;
  s.leave_one_out = {{"12-4.3", "LS", 12.0, 20.0, 8.0, 4.5}};
  ExpectRoundTrip(s);
  const ShowOutput back = Json(s).get<ShowOutput>();
  ASSERT_EQ(back.settings.size(), 2u);
  EXPECT_EQ(back.settings[0].compression.force_N, s.settings[0].compression.force_N);  // magnitudes again
  EXPECT_FALSE(back.info.adjusters[1].step.has_value());
  EXPECT_FALSE(back.dyno_runs[0].temperature_min_C.has_value());
  std::ostringstream csv, text;
  Write(s, Format::kCsv, csv);
  EXPECT_NE(csv.str().find("\"0-4.3\",compression,-0.25,-480\n"), std::string::npos) << csv.str();
  Write(s, Format::kText, text);
  EXPECT_NE(text.str().find("LS/HS"), std::string::npos) << text.str();  // the names in the header, in order
  // A damper of the user's own: the files its settings came from (it read "source:  @ ").
  EXPECT_NE(text.str().find("  source: not recorded\n"), std::string::npos) << text.str();
  s.settings[0].source_file = "dyno a.csv";
  s.settings[1].source_file = "b.csv";
  s.settings.push_back(s.settings[0]);
  EXPECT_EQ(SourceOf(s.info, s.settings), "imported from dyno a.csv, b.csv");
  EXPECT_EQ(Json(s).get<ShowOutput>().settings[1].source_file, "b.csv");
  s.info.source_repository = "guelph/projects";
  s.info.source_commit = "0d54a7c";
  EXPECT_EQ(SourceOf(s.info, s.settings), "guelph/projects @ 0d54a7c");

  CurvePointsOutput c;
  c.id = 1;
  c.damper = "Öhlins TTX25";
  c.position = {{"LS", 3.0}, {"HS", 4.3}};
  c.position_text = "LS 3 / HS 4.3";
  c.adjuster_extrapolation = true;
  c.envelope_excursion = 0.04;
  c.points = {{0.1, 250.0, 500.0, false, true}};
  ExpectRoundTrip(c);
  c.setting = "0-4.3";
  ExpectRoundTrip(c);
}

TEST(Output, DbResultsRoundTrip) {
  DbCheckOutput check;
  check.db_path = "mine.sqlite";
  check.check = {"ok", {"setting 3: damper 9 missing"}, {"damper id=3, make: byte 2 (0xFF) is not UTF-8"}, 6, 7};
  ExpectRoundTrip(check);
  EXPECT_FALSE(Json(check).at("ok").get<bool>());  // a violation and an old schema
  std::ostringstream text;
  WriteText(check, {}, text);
  EXPECT_NE(text.str().find("foreign_key_check: 1 violation\n  setting 3: damper 9 missing\n"), std::string::npos);
  EXPECT_NE(text.str().find("stored text: 1 value that is not text\n  damper id=3, make: byte 2 (0xFF) is not UTF-8\n"),
            std::string::npos)
      << text.str();
  EXPECT_NE(text.str().find("schema version: 6 (this dampsel: 7): older"), std::string::npos) << text.str();
  EXPECT_EQ(text.str().substr(text.str().size() - 7), "not ok\n");
  catalogue::BuildReport built;
  built.dampers = 11;
  built.points = 6914;
  built.cross_checks.resize(27);
  const DbBuildOutput build("db/catalogue.json", "out.sqlite", built, 141.5);
  ExpectRoundTrip(build);
  EXPECT_EQ(Json(build).at("cross_checked_branches").get<int>(), 27);
  ExpectRoundTrip(DbInitOutput{"mine.sqlite", "shipped.sqlite"});
  DbDeleteOutput plan;
  plan.db_path = "mine.sqlite";
  plan.plan = {"damper 4 (Öhlins TTX25)", {"6 settings", "144 curve points"}};
  ExpectRoundTrip(plan);
  std::ostringstream would;
  WriteText(plan, {}, would);
  EXPECT_EQ(would.str(),
            "Would delete damper 4 (Öhlins TTX25)\n  with 6 settings\n  with 144 curve points\n"
            "Nothing deleted: add --yes to delete.\n");
  plan.deleted = true;
  std::ostringstream done;
  WriteText(plan, {}, done);
  EXPECT_EQ(done.str(), "Deleted damper 4 (Öhlins TTX25)\n  with 6 settings\n  with 144 curve points\n");
}

TEST(Output, WriteSendsEachFormatToItsWriter) {
  const RideOutput r = SampleRide(false);
  std::ostringstream json, text;
  Write(r, Format::kJson, json);
  EXPECT_EQ(Json::parse(json.str()).at("aw_mps2").get<double>(), 0.71);
  Write(r, Format::kText, text);
  EXPECT_NE(text.str().find("Time series written to ride.csv"), std::string::npos) << text.str();
  std::ostringstream csv;
  EXPECT_THROW(Write(r, Format::kCsv, csv), std::invalid_argument);  // a ride is not a table
  RankOutput rank;
  rank.result.candidates.resize(1);
  rank.result.candidates[0].rank = 1;
  rank.result.candidates[0].setting = "c12";
  Write(rank, Format::kCsv, csv);
  EXPECT_EQ(csv.str().substr(0, 5), "rank,");
  EXPECT_NE(csv.str().find("\n1,0,\"c12\","), std::string::npos) << csv.str();
}

}  // namespace
}  // namespace dampsel::report
