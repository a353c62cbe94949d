#include "catalogue/catalogue.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "catalogue/build.h"
#include "catalogue/migrations.h"
#include "common/text.h"

namespace dampsel::catalogue {
namespace {

const std::string kManifest = std::string(DAMPSEL_SOURCE_DIR) + "/db/catalogue.json";

Database Shipped() {
  Database db = Database::Open(":memory:");
  BuildFromManifest(db, kManifest);
  return db;
}

TEST(Catalogue, EveryShippedRealCurveImportsWithProvenance) {
  Database db = Shipped();
  const auto dampers = ListDampers(db);
  ASSERT_EQ(dampers.size(), 30u);
  int settings = 0;
  for (const auto& d : dampers) {
    EXPECT_FALSE(d.info.source_repository.empty()) << d.info.model;
    EXPECT_EQ(d.info.source_commit.size(), 40u) << d.info.model;
    EXPECT_FALSE(d.info.licence.empty());
    for (const SettingRow& s : LoadSettings(db, d.id)) {
      ++settings;
      ASSERT_TRUE(s.complete()) << d.info.model << " " << s.label;
      const damper::Curve c = s.ToCurve();  // both branches valid PCHIP curves
      EXPECT_LT(c.At(-0.1).force_N, 0.0);
      EXPECT_GT(c.At(0.1).force_N, 0.0);
    }
  }
  // charts, FED-Alpha tables, the six USC dyno runs, seven Chrono JSON files, 19 rows of Chrono's damping laws
  EXPECT_EQ(settings, 11 + 11 + 2 + 6 + 7 + 19);
  EXPECT_EQ(ListDampers(db, {std::string("Öhlins"), false, {}}).size(), 3u);
  EXPECT_EQ(ListDampers(db, {std::nullopt, true, {}}).size(), 3u);
  EXPECT_EQ(ListDampers(db, {std::nullopt, false, KindsFromText("vehicle_model", "--kind")}).size(), 27u);
  EXPECT_EQ(ListDampers(db, {std::nullopt, false, KindsFromText("measured,digitized", "--kind")}).size(), 3u);
  EXPECT_THROW(KindsFromText("measured,bogus", "--kind"), std::invalid_argument);
  const CheckReport check = CheckDatabase(db);
  EXPECT_TRUE(check.ok()) << check.integrity;
}

// A label that gives more (or fewer) values than the adjusters named for
// labels is refused, and nothing is stored: "1-2-3" for LS, HS was taken as
// LS 1, HS 2, the 3 dropped without a word.
TEST(Catalogue, ALabelWithAnotherNumberOfAdjusterValuesIsRefused) {
  Database db = Database::Open(":memory:");
  ParsedCurveFile f;
  f.path = "chart.csv";
  ParsedSetting s;
  for (double v : {0.05, 0.1, 0.2}) {
    s.compression.speed_mps.push_back(v), s.compression.force_N.push_back(1000.0 * v);
    s.rebound.speed_mps.push_back(v), s.rebound.force_N.push_back(2000.0 * v);
  }
  DamperInfo info;
  info.make = "Acme";
  info.model = "A1";
  info.adjustable = true;
  info.label_adjusters = {"LS", "HS"};
  for (const char* label : {"1-2-3", "1"}) {
    s.label = label;
    f.settings = {s};
    try {
      ImportCurves(db, {&f, "sha", "", info, false});
      ADD_FAILURE() << label << ": imported";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("setting label '" + std::string(label) +
                                           "' must give 2 adjuster values separated by '-' (LS, HS), not "),
                std::string::npos)
          << e.what();
    }
    EXPECT_TRUE(ListDampers(db).empty()) << label;
  }
  s.label = "1-2";
  f.settings = {s};
  ImportCurves(db, {&f, "sha", "", info, false});
  ASSERT_EQ(ListDampers(db).size(), 1u);
}

TEST(Catalogue, OhlinsSettingsCarryTheirAdjusterValues) {
  Database db = Shipped();
  const auto id = FindDamperByName(db, "Öhlins", "TTX25", "c12/r12");
  ASSERT_TRUE(id);
  for (const SettingRow& s : LoadSettings(db, *id)) {
    ASSERT_EQ(s.adjusters.size(), 2u) << s.label;
    EXPECT_EQ(s.label, ToText(s.adjusters.at("LS")) + "-" + ToText(s.adjusters.at("HS")));
  }
}

// The c12/r12 chart was digitized by Guelph twice (0-4.3) and by SirCrocs
// (DSD_12). Measured on the shipped data: the second Guelph digitization
// agrees within 22.4 N (rms 3.6 N); DSD_12 agrees within 31 N (rms <= 10 N)
// on every setting but LS 10 and 15 clicks, where it sits 30–36 N (50–84 %)
// above Guelph's curve. That disagreement is a property of the sources, so
// it is pinned here too: if the data change, this test says so.
TEST(Catalogue, IndependentDigitizationsOfC12R12Agree) {
  Database db = Shipped();
  const auto checks = LoadCrossChecks(db, *FindDamperByName(db, "Öhlins", "TTX25", "c12/r12"));
  ASSERT_EQ(checks.size(), 27u - 2u);  // DSD_11's own 0-4.3 duplicate is on damper 2
  int agreeing = 0;
  for (const auto& c : checks) {
    EXPECT_GE(c.points, 8) << c.source;
    if (c.setting == "10-4.3" || c.setting == "15-4.3") {
      EXPECT_GT(c.rms_diff_N, 20.0) << c.setting << " " << c.branch;
      EXPECT_LT(c.max_diff_N, 40.0) << c.setting << " " << c.branch;
      continue;
    }
    ++agreeing;
    EXPECT_LE(c.max_diff_N, 35.0) << c.setting << " " << c.branch << " " << c.source;
    EXPECT_LE(c.rms_diff_N, 10.0) << c.setting << " " << c.branch << " " << c.source;
  }
  EXPECT_EQ(agreeing, 21);
}

TEST(Catalogue, KnownDefectsAreRepairedByNamedRulesAndLogged) {
  Database db = Shipped();
  std::set<std::string> rules;
  for (const auto& d : ListDampers(db)) {
    for (const auto& r : LoadRepairs(db, d.id)) rules.insert(r.rule);
  }
  // DSD_12_HS (0-0) rebound is a copy of compression: the branch is excluded.
  EXPECT_TRUE(rules.count("exclude-wrong-sign-branch"));
  EXPECT_TRUE(rules.count("drop-wrong-sign"));    // DSD_12_LS (10-4.3) C at −292.9 N, DSD_11 glitches
  EXPECT_TRUE(rules.count("sort"));               // auto-trace interleaving, DSD_12_LS (25-4.3) V-R
  EXPECT_TRUE(rules.count("drop-extrapolated"));  // FEDA ±5 m/s end points
  EXPECT_TRUE(rules.count("drop-nonpositive-speed"));
}

TEST(Catalogue, EveryBranchHasBothParametricFitsStored) {
  Database db = Shipped();
  int fits = 0;
  for (const auto& d : ListDampers(db)) {
    for (const StoredFit& f : LoadFits(db, d.id)) {
      ++fits;
      EXPECT_TRUE(std::isfinite(f.rms_residual_N));
      EXPECT_NE(f.termination, "FAILURE") << f.setting << " " << f.branch << " " << f.model;
    }
  }
  // Every branch, two models each; the HMMWV map shock's two-point branches are too few to fit.
  EXPECT_EQ(fits, 49 * 2 * 2 + 6 * 2 * 2);
}

// Leave-one-out on the real charts, measured on the shipped data (dampsel
// show 1 --validate, show 2 --validate) with the multiplicative model:
// worst rms 23.6 N (c12/r12 2-4.3; 32.4 N with the additive model it
// replaced) and 11.4 N (DSD 11 0-1; 24.9 N before); the bounds sit just
// above them.
TEST(Catalogue, AdjusterInterpolationLeaveOneOutOnRealCharts) {
  Database db = Shipped();
  int dampers = 0;
  for (const auto& row : ListDampers(db, {std::string("Öhlins"), true, {}})) {
    const auto adj = LoadAdjustable(FindDamper(db, row.id)->info, MeasuredSettings(db, row.id));
    if (!adj) continue;  // the dyno runs form no sweeps
    ++dampers;
    const auto rows = damper::LeaveOneOut(adj->settings(), FindDamper(db, row.id)->info.AdjusterSpecs());
    EXPECT_EQ(rows.size(), 8u) << row.info.model;  // HS 1, 2, 3 and LS 2, 4, 6, 10, 15
    for (const auto& r : rows) {
      EXPECT_LT(r.rms_error_N, 25.0) << row.info.model << " " << r.label;
      EXPECT_LT(r.max_error_N, 50.0) << row.info.model << " " << r.label;
    }
  }
  EXPECT_EQ(dampers, 2);
}

// Every adjustable damper of the shipped catalogue, at every realizable
// position (c12/r12 and DSD 11: 26 LS clicks × 44 HS tenths of a turn):
// - each branch pushes at every speed of the common range (no dead zone);
// - the force is monotone in each adjuster wherever its measured sweep is;
// - a position not flagged as an adjuster extrapolation lies inside the
//   envelope of the measured settings, checked here independently of the
//   flag's own grid, at 120 speeds against the measured curves themselves.
TEST(Catalogue, AdjusterModelIsPhysicallyHonestAtEveryRealizablePosition) {
  Database db = Shipped();
  int dampers = 0;
  for (const auto& row : ListDampers(db, {std::nullopt, true, {}})) {
    const DamperInfo info = FindDamper(db, row.id)->info;
    const auto measured = MeasuredSettings(db, row.id);
    const auto adj = LoadAdjustable(info, measured);
    if (!adj) continue;
    ++dampers;
    const auto positions = adj->RealizablePositions();
    EXPECT_GE(positions.size(), 200u) << row.info.model;
    // The speeds every setting measured, per branch.
    double chi = INFINITY, rhi = INFINITY, clo = 0.0, rlo = 0.0;
    for (const auto& m : measured) {
      chi = std::min(chi, m.curve.compression.max_speed_mps());
      rhi = std::min(rhi, m.curve.rebound.max_speed_mps());
      clo = std::max(clo, m.curve.compression.speed_mps().front());
      rlo = std::max(rlo, m.curve.rebound.speed_mps().front());
    }
    int flagged = 0, inside = 0;
    double worst_outside_unflagged = 0.0;
    for (const auto& p : positions) {
      const damper::Curve c = adj->At(p);
      const bool flag = adj->IsAdjusterExtrapolation(p);
      flagged += flag ? 1 : 0;
      for (int b = 0; b < 2; ++b) {
        const double lo = b == 0 ? clo : rlo, hi = b == 0 ? chi : rhi;
        for (int i = 0; i < 120; ++i) {
          const double v = lo * std::pow(hi / lo, i / 119.0);
          const double f = (b == 0 ? c.compression : c.rebound).At(v).force_N;
          ASSERT_GT(f, 0.0) << row.info.model << " " << damper::FormatPosition(p, adj->ranges()) << " at " << v;
          if (flag) continue;
          double fmin = INFINITY, fmax = 0.0;
          for (const auto& m : measured) {
            const double fm = (b == 0 ? m.curve.compression : m.curve.rebound).At(v).force_N;
            fmin = std::min(fmin, fm), fmax = std::max(fmax, fm);
          }
          // Outside by more than the chart's digitization noise (1 N; two
          // digitizations of one chart differ by 3.6 N rms) as a share of F.
          const double ex = std::max(fmin - f, f - fmax) > 1.0 ? std::max(fmin / f - 1.0, f / fmax - 1.0) : 0.0;
          worst_outside_unflagged = std::max(worst_outside_unflagged, ex);
        }
      }
      inside += flag ? 0 : 1;
    }
    // Between the flag's grid speeds the model and the measured curves are
    // PCHIP of different knots, and the dense auto-traced charts wiggle, so
    // the model at a measured setting itself differs from that setting's
    // points between grid speeds (its representation error). An unflagged
    // position may be outside the envelope by no more than that.
    double representation = 0.0;
    for (const auto& m : measured) {
      const damper::Curve c = adj->At(m.position);
      for (int b = 0; b < 2; ++b) {
        const double lo = b == 0 ? clo : rlo, hi = b == 0 ? chi : rhi;
        for (int i = 0; i < 120; ++i) {
          const double v = lo * std::pow(hi / lo, i / 119.0);
          const double f = (b == 0 ? c.compression : c.rebound).At(v).force_N;
          const double fm = (b == 0 ? m.curve.compression : m.curve.rebound).At(v).force_N;
          if (std::abs(f - fm) > 1.0) representation = std::max(representation, std::abs(fm / f - 1.0));
        }
      }
    }
    // Measured at 320 grid speeds from the slowest measured point: 1.82 %
    // (c12/r12), 0 (DSD 11, sparse points); 96 speeds over the common range
    // gave 3.9 %, and 96 over the wider one 7.3 %.
    EXPECT_LT(representation, 0.025) << row.info.model;
    EXPECT_LE(worst_outside_unflagged, representation + 1e-9) << row.info.model;
    EXPECT_GT(flagged, 0) << row.info.model << ": the corners of the cross leave the envelope";
    EXPECT_GT(inside, 200) << row.info.model;
    // Monotone in each adjuster where its sweep is, at every other adjuster's grid value.
    for (std::size_t k = 0; k < adj->ranges().size(); ++k) {
      const damper::AdjusterRange& r = adj->ranges()[k];
      const damper::AdjusterRange& other = adj->ranges()[1 - k];
      for (int b = 0; b < 2; ++b) {
        for (double v : {0.01, 0.05, 0.1, 0.2}) {
          // The measured sweep's direction at this speed, interval by interval.
          std::vector<double> sweep;
          for (double x : r.measured) {
            damper::AdjusterPosition p = adj->base();
            p[r.name] = x;
            sweep.push_back(
                (b == 0 ? adj->MeasuredAt(p)->curve.compression : adj->MeasuredAt(p)->curve.rebound).At(v).force_N);
          }
          for (double o : other.grid) {
            double prev = NAN;
            for (double x : r.grid) {
              damper::AdjusterPosition p{{r.name, x}, {other.name, o}};
              const double f = (b == 0 ? adj->At(p).compression : adj->At(p).rebound).At(v).force_N;
              const std::size_t j = static_cast<std::size_t>(
                  std::upper_bound(r.measured.begin(), r.measured.end(), x - 1e-9) - r.measured.begin());
              if (!std::isnan(prev) && j > 0 && j < r.measured.size()) {
                const double dir = sweep[j] - sweep[j - 1];
                if (dir > 0) {
                  EXPECT_GE(f, prev - 1e-9) << row.info.model << " " << r.name << " " << x << " at " << v;
                } else if (dir < 0) {
                  EXPECT_LE(f, prev + 1e-9) << row.info.model << " " << r.name << " " << x << " at " << v;
                }
              }
              prev = f;
            }
          }
        }
      }
    }
    RecordProperty(row.info.model + "_flagged", flagged);
    RecordProperty(row.info.model + "_worst_outside_unflagged_pct", ToText(100.0 * worst_outside_unflagged, 3));
    std::cout << row.info.model << ": " << positions.size() << " realizable positions, " << flagged
              << " adjuster extrapolations; unflagged positions at most " << 100.0 * worst_outside_unflagged
              << " % outside the measured envelope between grid speeds; representation error " << 100.0 * representation
              << " %\n";
  }
  EXPECT_EQ(dampers, 2);
}

// The only off-sweep measurements the data have: the USC dyno runs, whose
// damper is presumed the c12/r12 of damper 1, at LS 18 and 24 clicks with
// HS = 4.3 − (4.3/5.25)·HSC (compression), 4.3 − (4.3/4.75)·HSR (rebound)
// turns. Both combinations of the sweeps are compared with each run inside
// its own measured speeds: the multiplicative model dampsel uses, and the
// additive one it replaced, F(a, b0) + F(a0, b) − F(a0, b0) clamped at 0.
TEST(Catalogue, OffSweepPredictionAgainstTheDynoRuns) {
  Database db = Shipped();
  const auto chart = FindDamperByName(db, "Öhlins", "TTX25", "c12/r12");
  const auto dyno = FindDamperByName(db, "Öhlins", "TTX25 (USC AME441 dyno)", "c12/r12 (presumed)");
  ASSERT_TRUE(chart && dyno);
  const auto adj = LoadAdjustable(FindDamper(db, *chart)->info, MeasuredSettings(db, *chart));
  ASSERT_TRUE(adj);
  double sum2_mult = 0.0, sum2_add = 0.0, sum2_ref = 0.0;
  int n = 0, zero_add = 0, positions = 0, flagged = 0;
  for (const auto& run : MeasuredSettings(db, *dyno)) {
    for (int b = 0; b < 2; ++b) {
      const double ls = run.position.at(b == 0 ? "LSC" : "LSR");
      const double hs = b == 0 ? 4.3 - 4.3 / 5.25 * run.position.at("HSC") : 4.3 - 4.3 / 4.75 * run.position.at("HSR");
      const damper::Branch& measured = b == 0 ? run.curve.compression : run.curve.rebound;
      auto at = [&](double l, double h) {
        const damper::Curve c = adj->At({{"HS", h}, {"LS", l}});
        return [c, b](double v) { return (b == 0 ? c.compression : c.rebound).At(v).force_N; };
      };
      const auto mult = at(ls, hs), ls_sweep = at(ls, 4.3), hs_sweep = at(0.0, hs), base = at(0.0, 4.3);
      ++positions;
      flagged += adj->IsAdjusterExtrapolation({{"HS", hs}, {"LS", ls}}) ? 1 : 0;
      for (double v : measured.speed_mps()) {
        if (v < 0.02 || v > std::min(measured.max_speed_mps(), 0.254)) continue;  // the dyno's low end is its noisiest
        const double fm = measured.At(v).force_N;
        const double add = std::max(0.0, ls_sweep(v) + hs_sweep(v) - base(v));
        sum2_mult += std::pow(mult(v) - fm, 2);
        sum2_add += std::pow(add - fm, 2);
        sum2_ref += fm * fm;
        ++n;
        zero_add += add == 0.0 ? 1 : 0;
      }
    }
  }
  ASSERT_GT(n, 20);
  const double rms_mult = std::sqrt(sum2_mult / n), rms_add = std::sqrt(sum2_add / n),
               rms_ref = std::sqrt(sum2_ref / n);
  RecordProperty("points", n);
  RecordProperty("rms_multiplicative_N", ToText(rms_mult, 4));
  RecordProperty("rms_additive_N", ToText(rms_add, 4));
  RecordProperty("rms_measured_force_N", ToText(rms_ref, 4));
  std::cout << "off-sweep (USC dyno, " << n << " points, 0.02-0.254 m/s): rms error multiplicative " << rms_mult
            << " N, additive " << rms_add << " N (0 N at " << zero_add << " points), rms measured force " << rms_ref
            << " N\n";
  // Measured: multiplicative 161 N, additive 185 N (0 N, its dead zone, at
  // 94 of 106 points), rms force 185 N. Both are far off: the dyno measures
  // about 3× the force the model predicts there. The model says so: every
  // one of these positions leaves the envelope of the chart's settings (by
  // 28–47 %), so none of them would be recommended.
  EXPECT_LT(rms_mult, rms_add);
  EXPECT_GT(zero_add, n / 2);
  EXPECT_EQ(flagged, positions);
}

// The USC runs, processed: every run is a curve with compression stronger than
// rebound at its peak speed, as on the c12/r12 chart the team compared with.
TEST(Catalogue, DynoRunsBecomeCurvesWithTheirRunRecords) {
  Database db = Shipped();
  const auto id = FindDamperByName(db, "Öhlins", "TTX25 (USC AME441 dyno)", "c12/r12 (presumed)");
  ASSERT_TRUE(id);
  const auto runs = LoadDynoRuns(db, *id);
  ASSERT_EQ(runs.size(), 6u);
  for (const auto& r : runs) {
    EXPECT_NEAR(r.sample_rate_hz, 300.0, 1.0) << r.setting;
    EXPECT_GE(r.cycles, 9) << r.setting;
    ASSERT_TRUE(r.gas_pressure_psi && r.temperature_min_C && r.temperature_max_C);
    // The processed samples are stored for the report's loops (schema 6).
    EXPECT_GT(r.loop_force_N.size(), 10u * 300u / 2u) << r.setting;  // about 10 cycles at 300 Hz, >= half kept
    EXPECT_EQ(r.loop_displacement_m.size(), r.loop_force_N.size());
    EXPECT_EQ(r.loop_velocity_mps.size(), r.loop_force_N.size());
  }
  for (const SettingRow& s : LoadSettings(db, *id)) {
    const damper::Curve c = s.ToCurve();
    const double v = 0.8 * std::min(c.compression.max_speed_mps(), c.rebound.max_speed_mps());
    EXPECT_GT(-c.At(-v).force_N, c.At(v).force_N) << s.label;
    EXPECT_EQ(s.adjusters.size(), 4u);
  }
}

TEST(Catalogue, MigratesAVersionOneDatabaseKeepingItsData) {
  const std::string path = (std::filesystem::temp_directory_path() / "dampsel_migrate_test.sqlite").string();
  std::filesystem::remove(path);
  {
    Database v1 = Database::OpenRaw(path, true);
    v1.Exec(Migrations()[0].sql);
    v1.Exec("PRAGMA user_version = 1");
    v1.Exec("INSERT INTO damper(make, model, valving, adjustable, kind) VALUES ('Acme', 'A1', '', 0, 'user')");
    v1.Exec("INSERT INTO setting(damper_id, label) VALUES (1, 'std')");
    v1.Exec("INSERT INTO curve_point VALUES (1, 'compression', -0.1, -100), (1, 'rebound', 0.1, 150)");
  }
  Database db = Database::Open(path);
  EXPECT_EQ(db.UserVersion(), static_cast<int>(Migrations().size()));
  const auto rows = ListDampers(db);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].points, 2);
  db.Exec(
      "INSERT INTO cross_check(setting_id, import_id, source, branch, points, max_diff_N, max_diff_pct, rms_diff_N) "
      "SELECT 1, NULL, 'x', 'rebound', 1, 0, 0, 0 WHERE 0");  // the version-2 table exists
  EXPECT_TRUE(CheckDatabase(db).ok());
  std::filesystem::remove(path);
}

TEST(Catalogue, RefusesADatabaseFromANewerDampsel) {
  Database db = Database::OpenRaw(":memory:", true);
  db.Exec("PRAGMA user_version = 99");
  EXPECT_THROW(db.Migrate(), std::runtime_error);
}

// A manifest of the wrong shape is named at its JSON pointer ("cannot use
// value() with array" and "type must be string, but is number" were
// nlohmann's own words; a manifest without dampers built an empty
// catalogue), and a failed build leaves neither the catalogue nor a
// half-built file.
TEST(Catalogue, AManifestOfTheWrongShapeIsNamedAtItsPointer) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "dampsel_manifest_test";
  std::filesystem::create_directories(dir);
  const std::string manifest = (dir / "m.json").string(), out = (dir / "c.sqlite").string();
  const std::string head = R"({"format": "dampsel-catalogue-manifest/1", )";
  const std::string damper = R"("make": "A", "model": "B", "kind": "user", "licence": "x", )";
  const std::string file =
      R"({"format": "two-column", "velocity_unit": "m/s", "force_unit": "N", "path": "c.csv", "setting": "s")";
  std::ofstream(dir / "c.csv") << "0.05,100\n0.1,200\n0.2,400\n0.3,600\n0.05,-80\n0.1,-150\n0.2,-300\n0.3,-450\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[]", manifest + ": format must be"},
      {head + "\"dampers\": {}}", manifest + ": 'dampers' must be a non-empty array"},
      {head + "\"dampers\": []}", manifest + ": 'dampers' must be a non-empty array"},
      {head + "\"dampers\": [3]}", manifest + ": /dampers/0: 'files' must be a non-empty array"},
      {head + "\"dampers\": [{" + damper + "\"files\": [1]}]}",
       manifest + ": /dampers/0/files/0: a file entry must be an object"},
      {head + "\"dampers\": [{" + damper + "\"adjustable\": \"yes\", \"files\": [" + file + "}]}]}",
       manifest + ": /dampers/0: 'adjustable' must be true or false"},
      {head + "\"dampers\": [{" + damper + "\"files\": [" + file + ", \"repairs\": [1]}]}]}",
       manifest + ": /dampers/0/files/0: 'repairs' must be an array of rule names"},
      {head + "\"dampers\": [{" + damper + "\"files\": [" + file + ", \"row\": 7}]}]}",
       manifest + ": /dampers/0/files/0: 'row' must be a string"},
      // A value the command line's parser refuses is named at its key (it was "--velocity-unit must be ...").
      {head + "\"dampers\": [{" + damper + "\"files\": [" +
           R"({"format": "two-column", "velocity_unit": "furlong/s", "force_unit": "N", "path": "c.csv"}]}]})",
       manifest + ": /dampers/0/files/0/velocity_unit: 'furlong/s' is not a velocity unit dampsel knows (m/s, "},
      {head + "\"dampers\": [{" + damper + "\"files\": [" + file + ", \"repairs\": [\"tidy\"]}]}]}",
       manifest + ": /dampers/0/files/0/repairs: unknown repair rule 'tidy'"},
  };
  for (const auto& [text, words] : cases) {
    std::ofstream(manifest) << text;
    try {
      BuildCatalogueFile(manifest, out);
      ADD_FAILURE() << "built from " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(words, 0), 0u) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(out)) << text;
    EXPECT_FALSE(std::filesystem::exists(out + ".tmp")) << text;
  }
  std::ofstream(manifest) << head + "\"dampers\": [{" + damper + "\"files\": [" + file + "}]}]}";
  EXPECT_EQ(BuildCatalogueFile(manifest, out).dampers, 1);
  const auto built = std::filesystem::file_size(out);
  std::ofstream(manifest) << head + "\"dampers\": [3]}";  // a failed rebuild keeps the catalogue it would replace
  EXPECT_THROW(BuildCatalogueFile(manifest, out), std::invalid_argument);
  EXPECT_EQ(std::filesystem::file_size(out), built);
  EXPECT_FALSE(std::filesystem::exists(out + ".tmp"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dampsel::catalogue
