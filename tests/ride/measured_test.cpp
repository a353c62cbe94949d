#include "ride/measured.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "ride/metrics.h"
#include "road/road.h"
#include "sim/ride_simulation.h"

namespace dampsel::ride {
namespace {

// "t_s,NAME" rows of offset + amplitude·sin(2π f t).
std::string SineCsv(const std::string& name, double fs, double seconds, double f, double amplitude, double offset) {
  std::ostringstream s;
  s.precision(17);
  s << "# a test record\nt_s," << name << "\n";
  for (int i = 0; i < static_cast<int>(fs * seconds); ++i) {
    const double t = i / fs;
    s << t << ',' << offset + amplitude * std::sin(2.0 * std::numbers::pi * f * t) << '\n';
  }
  return s.str();
}

AccelerationRecord Parse(const std::string& text, const AccelerationFileOptions& o = {}) {
  std::istringstream in(text);
  return ParseAccelerationFile("r.csv", in, o);
}

void ExpectParseError(const std::string& text, const AccelerationFileOptions& o, const std::string& words) {
  try {
    Parse(text, o);
    ADD_FAILURE() << "accepted; expected: " << words;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(MeasuredComfort, SineIsWeightedByItsAxisAndTheMeanIsRemoved) {
  const AccelerationRecord r = Parse(SineCsv("acc_mps2", 1000.0, 60.0, 4.0, 1.0, 9.80665));
  EXPECT_NEAR(r.sample_rate_hz, 1000.0, 1e-6);
  const MeasuredComfort z = RateMeasured(r);
  EXPECT_EQ(z.weighting, Weighting::kWk);
  EXPECT_NEAR(z.mean_removed_mps2, 9.80665, 1e-3);
  EXPECT_NEAR(z.metrics.aw_mps2 / (std::abs(WeightingResponse(Weighting::kWk, 4.0)) / std::sqrt(2.0)), 1.0, 2e-3);
  EXPECT_NEAR(z.metrics.crest_factor, std::sqrt(2.0), 0.05);  // √2, and the weighting's start-up transient
  EXPECT_LT(z.weighting_deviation_pct, 0.1);
  EXPECT_NE(z.notes.front().find("a mean of 9.80"), std::string::npos) << z.notes.front();
  MeasuredComfortOptions x;
  x.axis = AxisFromString("x");
  const MeasuredComfort h = RateMeasured(r, x);
  EXPECT_EQ(h.weighting, Weighting::kWd);
  EXPECT_NEAR(h.metrics.aw_mps2 / (std::abs(WeightingResponse(Weighting::kWd, 4.0)) / std::sqrt(2.0)), 1.0, 2e-3);
}

// The ride's own evaluation rates only a trace that holds the comfort band.
TEST(MeasuredComfort, TheRideEvaluationRefusesATraceBelowTheComfortBand) {
  const sim::RideVehicle v;
  const sim::DamperForce damper = sim::DamperForce::Linear(1000.0);
  const road::RoadSignal coarse = road::Step(0.01, {20.0, 5.0, 0.01});
  EXPECT_THROW(EvaluateRide(v, sim::SimulateRide(v, damper, coarse)), std::invalid_argument);
  const road::RoadSignal fine = road::Step(0.01, {20.0, 5.0, 0.005});
  EXPECT_GT(EvaluateRide(v, sim::SimulateRide(v, damper, fine)).comfort.aw_mps2, 0.0);
}

// The same acceleration rated as a record and by ride's own evaluation.
TEST(MeasuredComfort, AgreesWithTheRideEvaluationOfTheSameTrace) {
  const sim::RideVehicle v;
  const road::RoadSignal road = road::SynthesizeIso8608(road::Iso8608{}, {20.0, 60.0, 1e-3}, 7);
  const sim::RideTrace t = sim::SimulateRide(v, sim::DamperForce::Linear(1500.0), road);
  const RideMetrics ride = EvaluateRide(v, t);
  AccelerationRecord r;
  r.acc_mps2 = t.body_accel_mps2;
  r.sample_rate_hz = 1000.0;
  const MeasuredComfort m = RateMeasured(r);
  EXPECT_NEAR(m.metrics.aw_mps2 / ride.comfort.aw_mps2, 1.0, 1e-3);
  EXPECT_NEAR(m.metrics.vdv_mps175 / ride.comfort.vdv_mps175, 1.0, 2e-3);
  EXPECT_NEAR(m.metrics.mtvv_mps2 / ride.comfort.mtvv_mps2, 1.0, 2e-3);
  EXPECT_EQ(m.metrics.comfort_label, ride.comfort.comfort_label);
}

TEST(MeasuredComfort, UnitsComeFromTheNameOrTheOptionAndAreNeverGuessed) {
  AccelerationFileOptions az_g;
  az_g.columns = {RecordColumn::Parse("acc=az_g")};  // the unit from the name's suffix
  const AccelerationRecord g = Parse(SineCsv("az_g", 500.0, 4.0, 4.0, 0.1, 0.0), az_g);
  EXPECT_NEAR(*std::max_element(g.acc_mps2.begin(), g.acc_mps2.end()), 0.980665, 1e-3);
  ExpectParseError(SineCsv("az", 500.0, 2.0, 4.0, 1.0, 0.0), {},
                   "r.csv:2: missing column 'acc_mps2' (acceleration; --column acc=NAME:UNIT)");
  // The default channel in another unit is named with the mapping that reads it (it said only "missing").
  ExpectParseError(SineCsv("acc_g", 500.0, 2.0, 4.0, 1.0, 0.0), {},
                   "r.csv:2: missing column 'acc_mps2' (acceleration; --column acc=NAME:UNIT) ('acc_g' is there: "
                   "--column acc=acc_g reads it); the header has: 't_s,acc_g'");
  AccelerationFileOptions az;
  az.columns = {RecordColumn::Parse("acc=az")};
  ExpectParseError(SineCsv("az", 500.0, 2.0, 4.0, 1.0, 0.0), az,
                   "r.csv:2: the unit of column 'az' is not known: give it, as in --column acc=az:UNIT");
  az.columns = {RecordColumn::Parse("acc=az:mg")};
  EXPECT_NEAR(Parse(SineCsv("az", 500.0, 2.0, 5.0, 1000.0, 0.0), az).acc_mps2[25], 9.80665, 1e-6);  // 1000 mg
  // A unit given against the name's is taken, and said: it was taken without a word.
  EXPECT_EQ(RecordColumn::Parse("acc=az_g:mps2").note,
            "column 'az_g' is read in mps2 (--column acc=az_g:mps2), not in the g its name ends in");
  EXPECT_EQ(RecordColumn::Parse("acc=az_g:mps2").scale, 1.0);
  EXPECT_EQ(RecordColumn::Parse("acc=az_g:g").note, "");
  EXPECT_EQ(RecordColumn::Parse("acc=az_mps2:m/s2").note, "");  // the same unit, spelled otherwise
  EXPECT_EQ(RecordColumn::Parse("t=time_ms:s").note,
            "column 'time_ms' is read in s (--column t=time_ms:s), not in the ms its name ends in");
  EXPECT_THROW(RecordColumn::Parse("acc=az:furlong"), std::invalid_argument);
  EXPECT_THROW(RecordColumn::Parse("speed=v"), std::invalid_argument);
}

TEST(MeasuredComfort, GapsJitterAndEmptyCellsAreNamedAtTheirLine) {
  ExpectParseError("t_s,acc_mps2\n0,1\n0.001,2\n0.002,3\n0.005,4\n0.006,5\n", {},
                   "r.csv:5: a gap of 0.003 s after 0.002 s");
  ExpectParseError("t_s,acc_mps2\n0,1\n0.001,2\n0.00205,3\n0.003,4\n", {}, "r.csv:4: sample interval");
  ExpectParseError("t_s,acc_mps2\n0,1\n0.001,\n", {}, "r.csv:3: column 'acc_mps2' is empty: a gap in the record");
  ExpectParseError("t_s,acc_mps2\n0,1\n0,2\n", {}, "r.csv:3: time 0 s does not increase");
  AccelerationFileOptions rate;
  rate.sample_rate_hz = 200.0;
  std::istringstream in("acc_mps2\n1\n2\n3\n");
  EXPECT_EQ(ParseAccelerationFile("r.csv", in, rate).sample_rate_hz, 200.0);
  // A rate given for a file that has its time column all the same must agree
  // with it: --sample-rate 500 on a 1000 Hz record rated it as 500 Hz, and aw
  // came out 11 % low on a ride record.
  const std::string timed = SineCsv("acc_mps2", 1000.0, 2.0, 4.0, 1.0, 0.0);
  rate.sample_rate_hz = 500.0;
  ExpectParseError(timed, rate,
                   "r.csv: --sample-rate 500 Hz contradicts the record's time column 't_s' (1000 Hz): give neither, "
                   "and the times are read");
  rate.sample_rate_hz = 1000.0;
  const AccelerationRecord agreed = Parse(timed, rate);
  EXPECT_NEAR(agreed.sample_rate_hz, 1000.0, 1e-6);
  EXPECT_EQ(agreed.time_column, "t_s");
  ExpectParseError("t_s,acc_mps2\n0,1\n0.001,2\n0.002,3\n0.005,4\n0.006,5\n", rate, "r.csv:5: a gap of 0.003 s");
}

TEST(MeasuredComfort, ARecordThatCannotHoldTheBandIsRefusedUnlessAllowed) {
  const AccelerationRecord slow = Parse(SineCsv("acc_mps2", 100.0, 20.0, 4.0, 1.0, 0.0));
  EXPECT_THROW(RateMeasured(slow), std::invalid_argument);
  MeasuredComfortOptions allow;
  allow.allow_partial_band = true;
  const MeasuredComfort m = RateMeasured(slow, allow);
  EXPECT_FALSE(m.band_complete);
  EXPECT_NE(m.notes.front().find("partial band"), std::string::npos);
  // 250 Hz holds the band, with a weighting that deviates by several per cent near 80 Hz: said.
  const MeasuredComfort mid = RateMeasured(Parse(SineCsv("acc_mps2", 250.0, 20.0, 4.0, 1.0, 0.0)));
  EXPECT_TRUE(mid.band_complete);
  EXPECT_GT(mid.weighting_deviation_pct, 5.0);
  EXPECT_NE(mid.notes.front().find("deviates from ISO 2631-1 Annex A"), std::string::npos);
  EXPECT_THROW(RateMeasured(Parse(SineCsv("acc_mps2", 1000.0, 0.5, 4.0, 1.0, 0.0))), std::invalid_argument);
}

// A constant record (a dead accelerometer) is refused: rated, it read "not
// uncomfortable" with aw 0. A constant offset on a signal is not constant.
TEST(MeasuredComfort, AConstantRecordIsNoSignal) {
  try {
    RateMeasured(Parse(SineCsv("acc_mps2", 500.0, 4.0, 4.0, 0.0, 9.81)));
    FAIL() << "a constant record was rated";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "the acceleration is constant (9.81 m/s² in all 2000 samples): no accelerometer signal to rate");
  }
  EXPECT_GT(RateMeasured(Parse(SineCsv("acc_mps2", 500.0, 4.0, 4.0, 1e-3, 9.81))).metrics.aw_mps2, 0.0);
}

}  // namespace
}  // namespace dampsel::ride
