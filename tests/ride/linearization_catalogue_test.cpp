// Statistical linearization against time-domain simulation on every real
// curve of the shipped catalogue: ISO 8608 C at 20 m/s, 300 s, the paper's
// car. The errors are recorded as test properties (ctest -V shows them) and
// bounded at what was measured.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "catalogue/build.h"
#include "catalogue/catalogue.h"
#include "ride/stochastic.h"

namespace dampsel::ride {
namespace {

TEST(LinearizationOnRealCurves, ErrorAgainstTimeDomain) {
  catalogue::Database db = catalogue::Database::Open(":memory:");
  catalogue::BuildFromManifest(db, std::string(DAMPSEL_SOURCE_DIR) + "/db/catalogue.json");
  sim::RideVehicle v;
  road::Iso8608 iso;
  iso.road_class = 'C';
  road::SamplingOptions s;
  s.speed_mps = 20.0;
  s.duration_s = 300.0;
  const road::RoadSignal r = road::SynthesizeIso8608(iso, s, 99);
  const ExactRidePath path(v, iso, s.speed_mps);
  double worst_aw = 0, worst_dlc = 0, worst_rel = 0;
  int curves = 0;
  for (const auto& d : catalogue::ListDampers(db)) {
    for (const auto& setting : catalogue::LoadSettings(db, d.id)) {
      const sim::DamperForce force = sim::DamperForce::FromCurve(setting.ToCurve());
      const RideMetrics time = EvaluateRide(v, sim::SimulateRide(v, force, r), 30.0);
      const LinearizationSummary lin = Linearize(path, force);
      ASSERT_TRUE(lin.converged) << d.info.model << " " << setting.label;
      const RideMetrics exact = path.Evaluate(lin.damper_rate_Nspm);
      const double e_aw = exact.comfort.aw_mps2 / time.comfort.aw_mps2 - 1.0, e_dlc = exact.dlc / time.dlc - 1.0;
      const double e_rel = exact.rel_rms_m / time.rel_rms_m - 1.0;
      RecordProperty(d.info.model + " " + setting.label, "aw " + std::to_string(100 * e_aw) + "% dlc " +
                                                             std::to_string(100 * e_dlc) + "% rel " +
                                                             std::to_string(100 * e_rel) + "%");
      worst_aw = std::max(worst_aw, std::abs(e_aw));
      worst_dlc = std::max(worst_dlc, std::abs(e_dlc));
      worst_rel = std::max(worst_rel, std::abs(e_rel));
      ++curves;
    }
  }
  RecordProperty("worst_aw_pct", std::to_string(100 * worst_aw));
  RecordProperty("worst_dlc_pct", std::to_string(100 * worst_dlc));
  RecordProperty("worst_rel_pct", std::to_string(100 * worst_rel));
  EXPECT_EQ(curves, 56);  // 30 measured or digitized and FED-Alpha, 7 Chrono JSON files, 19 Chrono damping laws
  // Measured (seed 99): aw within 10.2 % and DLC within 5.8 % (worst: the
  // KrAZ tractor's rear damper, 163 kN·s/m, a truck's damper on a 243 kg
  // body; FED-Alpha lf 6.1 %, which was 11.8 % while the time domain took
  // RK4 at 1 ms through its stiff mode, sim::RideSubsteps); the working
  // space is off by up to 97 % (the truck dampers) and 45 % (Öhlins dyno
  // run, LS 24 clicks): one equivalent rate cannot carry a curve with very
  // stiff low-speed damping, so the working-space constraint needs the time
  // domain.
  EXPECT_LT(worst_aw, 0.125);
  EXPECT_LT(worst_dlc, 0.075);
}

}  // namespace
}  // namespace dampsel::ride
