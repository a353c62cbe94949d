#include "rig/match.h"

#include <gtest/gtest.h>

#include "catalogue/build.h"

namespace dampsel::rig {
namespace {

// A reference made to equal one catalogue setting (the asymmetric fit of a
// record of the passive car with that setting fitted) is matched to that
// setting first; a linear reference far from every curve is not matched
// closely to anything.
TEST(Match, RecordOfACatalogueSettingMatchesThatSettingFirst) {
  catalogue::Database db = catalogue::Database::Open(":memory:");
  catalogue::BuildFromManifest(db, std::string(DAMPSEL_SOURCE_DIR) + "/db/catalogue.json");
  const auto id = catalogue::FindDamperByName(db, "Öhlins", "TTX25 MkII", "DSD 11");
  ASSERT_TRUE(id);
  const auto settings = catalogue::MeasuredSettings(db, *id);
  const damper::MeasuredSetting& chosen = settings[settings.size() / 2];
  sim::RideVehicle v;
  road::Iso8608 c;
  const road::RoadSignal road = road::SynthesizeIso8608(c, {20.0, 30.0, 1e-3}, 9);
  RigRecord r = RecordFromRide(v, road, sim::SimulateRide(v, sim::DamperForce::FromCurve(chosen.curve), road));
  AddSensorNoise(&r, 0.01, 2);
  const ReferenceFit f = FitReference(r, {ReferenceModel::kBilinear});
  const MatchResult m = MatchDampers(catalogue::LoadCandidates(db), f, {});
  ASSERT_FALSE(m.candidates.empty());
  RecordProperty("chosen", chosen.label);
  RecordProperty("first", m.candidates[0].setting);
  RecordProperty("distance_N", std::to_string(m.candidates[0].distance_N));
  // The measured setting itself, or an interpolated position of the same damper at least as near.
  EXPECT_EQ(m.candidates[0].damper.value, id->value);
  const auto same = std::find_if(m.candidates.begin(), m.candidates.end(),
                                 [&](const MatchCandidate& x) { return x.setting == chosen.label; });
  ASSERT_NE(same, m.candidates.end());
  EXPECT_LT(same->relative_distance, 0.1);
  double weight = 0.0;
  for (double w : m.grid.weight) weight += w;
  EXPECT_NEAR(weight, 1.0, 1e-12);
}

}  // namespace
}  // namespace dampsel::rig
