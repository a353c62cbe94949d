#include "catalogue/catalogue.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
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
  ASSERT_EQ(dampers.size(), 4u);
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
  EXPECT_EQ(settings, 11 + 11 + 2 + 6);  // charts, FED-Alpha tables, the six USC dyno runs
  EXPECT_EQ(ListDampers(db, {std::string("Öhlins"), false}).size(), 3u);
  EXPECT_EQ(ListDampers(db, {std::nullopt, true}).size(), 3u);
  const CheckReport check = CheckDatabase(db);
  EXPECT_TRUE(check.ok()) << check.integrity;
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
  EXPECT_TRUE(rules.count("drop-wrong-sign"));      // DSD_12_LS (10-4.3) C at −292.9 N, DSD_11 glitches
  EXPECT_TRUE(rules.count("sort"));                 // auto-trace interleaving, DSD_12_LS (25-4.3) V-R
  EXPECT_TRUE(rules.count("drop-extrapolated"));    // FEDA ±5 m/s end points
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
  EXPECT_EQ(fits, 30 * 2 * 2);
}

// Leave-one-out on the real charts, measured on the shipped data (dampsel
// show 1, 2): worst rms 32.4 N (c12/r12 2-4.3, the steepest LS step) and
// 24.9 N (DSD 11 2-4.3); the bounds below sit just above them.
TEST(Catalogue, AdjusterInterpolationLeaveOneOutOnRealCharts) {
  Database db = Shipped();
  for (const char* model : {"TTX25", "TTX25 MkII"}) {
    const auto d = ListDampers(db, {std::string("Öhlins"), true});
    for (const auto& row : d) {
      if (row.info.model != model) continue;
      const auto rows = damper::LeaveOneOut(MeasuredSettings(db, row.id));
      EXPECT_EQ(rows.size(), 8u) << model;  // HS 1, 2, 3 and LS 2, 4, 6, 10, 15
      for (const auto& r : rows) {
        EXPECT_LT(r.rms_error_N, 35.0) << model << " " << r.label;
        EXPECT_LT(r.max_error_N, 60.0) << model << " " << r.label;
      }
      // Along the LS sweep more clicks open the valve: less force at 0.1 m/s.
      const damper::AdjustableDamper adj(MeasuredSettings(db, row.id));
      double prev = INFINITY;
      for (double ls = 0.0; ls <= 25.0; ls += 0.5) {
        const double f = adj.At({{"HS", 4.3}, {"LS", ls}}).At(0.1).force_N;
        EXPECT_LE(f, prev + 1e-9) << model << " LS " << ls;
        prev = f;
      }
    }
  }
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
  db.Exec("INSERT INTO cross_check(setting_id, import_id, source, branch, points, max_diff_N, max_diff_pct, rms_diff_N) "
          "SELECT 1, NULL, 'x', 'rebound', 1, 0, 0, 0 WHERE 0");  // the version-2 table exists
  EXPECT_TRUE(CheckDatabase(db).ok());
  std::filesystem::remove(path);
}

TEST(Catalogue, RefusesADatabaseFromANewerDampsel) {
  Database db = Database::OpenRaw(":memory:", true);
  db.Exec("PRAGMA user_version = 99");
  EXPECT_THROW(db.Migrate(), std::runtime_error);
}

}  // namespace
}  // namespace dampsel::catalogue
