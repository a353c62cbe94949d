#include "rig/record.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rig/store.h"

namespace dampsel::rig {
namespace {

RigRecord Sample() {
  RigRecord r;
  for (int k = 0; k < 200; ++k) {
    const double t = 0.002 * k;
    r.t_s.push_back(t), r.zr_m.push_back(0.01 * std::sin(t)), r.rel_m.push_back(1e-3 * std::cos(3 * t) / 3.0);
    r.force_N.push_back(std::sqrt(2.0) * k), r.acc_mps2.push_back(-1.0 / (k + 1.0));
  }
  r.extra["temp_C"].assign(200, 41.5);
  r.metadata["sample_rate_hz"] = "500";
  r.metadata["setting"] = "LS 12";
  return r;
}

// Written and read back: every sample bit for bit (17 digits), metadata and
// extra columns kept; through the catalogue too.
TEST(RigRecord, RoundTripThroughTheFileAndTheCatalogue) {
  const std::string path = (std::filesystem::temp_directory_path() / "dampsel_rig_roundtrip.csv").string();
  const RigRecord a = Sample();
  WriteRigRecord(path, a);
  const RigRecord b = ReadRigRecord(path);
  EXPECT_NEAR(b.sample_rate_hz, 500.0, 1e-9);
  EXPECT_EQ(b.metadata.at("setting"), "LS 12");
  for (const std::string& c : RequiredChannels()) EXPECT_EQ(a.channel(c), b.channel(c)) << c;
  EXPECT_EQ(a.extra, b.extra);
  catalogue::Database db = catalogue::Database::Open(":memory:");
  const int64_t id = rig::ImportRigRun(db, b, "run", path, "abc");
  const auto info = rig::FindRigRun(db, "run");
  ASSERT_TRUE(info);
  EXPECT_EQ(info->id, id);
  const RigRecord c = rig::LoadRigRecord(db, *info);
  for (const std::string& ch : RequiredChannels()) EXPECT_EQ(a.channel(ch), c.channel(ch)) << ch;
  EXPECT_EQ(a.extra, c.extra);
  EXPECT_EQ(c.metadata, b.metadata);
  std::filesystem::remove(path);
}

// A run is found by its id when the text is all digits, so a name of
// digits would be unreachable (or would find another run): it is refused at
// import. A catalogue from before keeps such names: one is found by name
// when no run has the id, and refused as ambiguous when another one has it.
TEST(RigStore, DigitsAreAnIdAndANameOfDigitsIsRefused) {
  catalogue::Database db = catalogue::Database::Open(":memory:");
  RigRecord r = Sample();
  r.sample_rate_hz = 500.0;
  EXPECT_THROW(ImportRigRun(db, r, "2", "a.csv", "sha-a"), std::invalid_argument);
  const int64_t one = ImportRigRun(db, r, "first", "a.csv", "sha-a");
  const int64_t two = ImportRigRun(db, r, "second", "b.csv", "sha-b");
  EXPECT_EQ(FindRigRun(db, std::to_string(two))->name, "second");
  EXPECT_EQ(FindRigRun(db, "0" + std::to_string(two))->id, two);
  EXPECT_FALSE(FindRigRun(db, "99999999999999999999"));  // beyond any id: no run, not std::out_of_range
  db.Exec("UPDATE rig_run SET name = '77' WHERE id = " + std::to_string(one));  // as an earlier dampsel stored it
  EXPECT_EQ(FindRigRun(db, "77")->id, one);
  db.Exec("UPDATE rig_run SET name = '" + std::to_string(two) + "' WHERE id = " + std::to_string(one));
  try {
    FindRigRun(db, std::to_string(two));
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is the id of run " + std::to_string(two) +
                                         " ('second') and the name of run " + std::to_string(one)),
              std::string::npos)
        << e.what();
  }
}

TEST(RigRecord, ColumnMappingParsesUnitsAndSign) {
  const ColumnMapping m = ColumnMapping::Parse("rel_m=-stroke:mm");
  EXPECT_EQ(m.canonical, "rel_m");
  EXPECT_EQ(m.source, "stroke");
  EXPECT_DOUBLE_EQ(m.scale, -1e-3);
  EXPECT_DOUBLE_EQ(ColumnMapping::Parse("acc_mps2=a:g").scale, 9.80665);
  EXPECT_DOUBLE_EQ(ColumnMapping::Parse("force_N=load:lbf").scale, 4.4482216152605);
  // Without :UNIT, a unit the name ends in is read: az_g was taken in m/s², 9.8 times too small, without a word.
  EXPECT_DOUBLE_EQ(ColumnMapping::Parse("acc_mps2=az_g").scale, 9.80665);
  EXPECT_DOUBLE_EQ(ColumnMapping::Parse("rel_m=-stroke_mm").scale, -1e-3);
  EXPECT_DOUBLE_EQ(ColumnMapping::Parse("force_N=load_kN").scale, 1e3);
  EXPECT_DOUBLE_EQ(ColumnMapping::Parse("t_s=time_ms").scale, 1e-3);
  // Every unit of its quantity (common/units.h): load_daN and az_mg were read in N and m/s², unknown to this reader.
  EXPECT_DOUBLE_EQ(ColumnMapping::Parse("force_N=load_daN").scale, 10.0);
  EXPECT_DOUBLE_EQ(ColumnMapping::Parse("acc_mps2=az_mg").scale, 9.80665e-3);
  // A unit in brackets, as spreadsheets write it: "Force (kN)" was read in newtons, 1000 times too small.
  EXPECT_DOUBLE_EQ(ColumnMapping::Parse("force_N=Force (kN)").scale, 1e3);
  EXPECT_DOUBLE_EQ(ColumnMapping::Parse("acc_mps2=az [g]").scale, 9.80665);
  EXPECT_DOUBLE_EQ(ColumnMapping::Parse("rel_m=stroke (rear)").scale, 1.0);  // not a unit: the canonical's own
  EXPECT_DOUBLE_EQ(ColumnMapping::Parse("rel_m=stroke_rear").scale, 1.0);    // not a unit: the canonical's own
  EXPECT_EQ(ColumnMapping::Parse("acc_mps2=az_g").note, "");
  // A unit given against the name's is the user's word, taken and said.
  const ColumnMapping against = ColumnMapping::Parse("rel_m=-stroke_mm:in");
  EXPECT_DOUBLE_EQ(against.scale, -0.0254);
  EXPECT_EQ(against.note,
            "column 'stroke_mm' is read in in (--column rel_m=-stroke_mm:in), not in the mm its name ends in");
  EXPECT_EQ(ColumnMapping::Parse("rel_m=stroke_mm:mm").note, "");
  // A name in another quantity's unit holds that quantity: a velocity taken as an acceleration was imported.
  try {
    ColumnMapping::Parse("acc_mps2=body_speed_mps");
    ADD_FAILURE() << "a velocity column mapped to acc_mps2 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "--column 'acc_mps2=body_speed_mps': column 'body_speed_mps' is named in mps, a unit of velocity, not "
              "of acceleration (acc_mps2); map a column that holds it, or give its unit with :UNIT if the name "
              "misleads");
  }
  EXPECT_THROW(ColumnMapping::Parse("rel_m=load_kN"), std::invalid_argument);
  EXPECT_DOUBLE_EQ(ColumnMapping::Parse("acc_mps2=body_speed_mps:mps2").scale, 1.0);  // the user's word
  EXPECT_THROW(ColumnMapping::Parse("rel_m=stroke:"), std::invalid_argument);         // an empty unit is not none
  EXPECT_THROW(ColumnMapping::Parse("rel_m"), std::invalid_argument);
  EXPECT_THROW(ColumnMapping::Parse("t_s=time:h"), std::invalid_argument);
  RigReadOptions twice;
  twice.columns = {ColumnMapping::Parse("rel_m=a"), ColumnMapping::Parse("rel_m=b")};
  EXPECT_THROW(twice.Validate(), std::invalid_argument);
}

// The generated record obeys the convention: force = −Ms·acc for the
// passive car, and the noise is seeded.
TEST(RigRecord, GeneratedRecordsFollowTheSignConvention) {
  sim::RideVehicle v;
  const road::RoadSignal road = road::Bump(0.05, 1.0, {10.0, 2.0, 1e-3});
  RigRecord r = RecordFromRide(v, road, sim::SimulateRide(v, sim::DamperForce::Linear(1000.0), road));
  for (std::size_t k = 0; k < r.size(); ++k) EXPECT_DOUBLE_EQ(r.force_N[k], -v.car.sprung_mass_kg * r.acc_mps2[k]);
  // On the bump the wheel rises first: rel decreases (compression), the
  // force is compressive (< 0) and pushes the body up (acc > 0).
  const auto lowest = static_cast<std::size_t>(std::min_element(r.rel_m.begin(), r.rel_m.end()) - r.rel_m.begin());
  EXPECT_LT(r.rel_m[lowest], 0.0);
  EXPECT_LT(r.force_N[lowest], 0.0);
  EXPECT_GT(r.acc_mps2[lowest], 0.0);
  RigRecord a = r, b = r;
  AddSensorNoise(&a, 0.01, 3);
  AddSensorNoise(&b, 0.01, 3);
  EXPECT_EQ(a.rel_m, b.rel_m);
  EXPECT_NE(a.rel_m, r.rel_m);
}

}  // namespace
}  // namespace dampsel::rig

namespace dampsel::rig {
namespace {

// Records in the wrong units or with a dead channel are refused, named, with
// the likely cause (issue: a record in mm read as m, an all-zero force, a
// 1 GHz or a 10 Hz time base were imported and then "fitted").
TEST(RigRecord, ImplausibleRecordsAreRefusedWithTheLikelyCause) {
  const std::string path = (std::filesystem::temp_directory_path() / "dampsel_rig_implausible.csv").string();
  const auto refused = [&](RigRecord r, const std::string& words) {
    r.metadata.erase("sample_rate_hz");
    WriteRigRecord(path, r);
    try {
      ReadRigRecord(path);
      ADD_FAILURE() << "accepted; expected: " << words;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  RigRecord mm = Sample();
  for (double& x : mm.rel_m) x *= 1000.0 * 1000.0;  // 0.33 mm read as 333 m
  refused(mm, "rel_m reaches");
  RigRecord road = Sample();
  for (double& x : road.zr_m) x *= 1000.0;
  refused(road, "zr_m reaches");
  RigRecord dead = Sample();
  dead.force_N.assign(dead.size(), 0.0);
  refused(dead, "force_N is constant");
  RigRecord slow = Sample();
  for (double& t : slow.t_s) t *= 50.0;  // 10 Hz
  refused(slow, "needs at least 100 Hz");
  RigRecord fast = Sample();
  for (double& t : fast.t_s) t *= 2e-6;  // 1 GHz
  refused(fast, "is the time column in seconds");
  WriteRigRecord(path, Sample());
  EXPECT_NO_THROW(ReadRigRecord(path));
  // A spreadsheet's byte-order mark before the first line is not part of it.
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  std::ofstream(path) << "\xEF\xBB\xBF" << text.str();
  EXPECT_EQ(ReadRigRecord(path).size(), Sample().size());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace dampsel::rig
