// Quarter-car rig records (schemas/rig-records.md): the CSV reader with its
// rules, and the writer dampsel's own simulators use to produce records.
//
// Sign convention (model/quarter_car.h): rel = z_s − z_us, compression means
// rel is decreasing; force_N = f_r + F_c is positive in tension, so for the
// passive car force_N = K·rel + D(ṙel) (negative in compression) and
// Ms·acc = −force_N.
#pragma once

#include <cstdint>
#include <istream>
#include <map>
#include <string>
#include <vector>

#include "road/road.h"
#include "sim/ride_simulation.h"

namespace dampsel::rig {

/// The five channels every record has, in this order.
inline const std::vector<std::string>& RequiredChannels() {
  static const std::vector<std::string> names = {"t_s", "zr_m", "rel_m", "force_N", "acc_mps2"};
  return names;
}

struct RigRecord {
  std::map<std::string, std::string> metadata;  // "# key=value" lines
  std::vector<double> t_s, zr_m, rel_m, force_N, acc_mps2;
  std::map<std::string, std::vector<double>> extra;  // other columns, by header name
  double sample_rate_hz = 0.0;                       // 1 / median interval
  std::size_t size() const { return t_s.size(); }
  double duration_s() const { return t_s.empty() ? 0.0 : t_s.back() - t_s.front(); }
  /// The required channel by name; throws std::out_of_range.
  const std::vector<double>& channel(const std::string& name) const;
  std::vector<double>& channel(const std::string& name);
};

/// One `--column CANONICAL=[-]SOURCE[:UNIT]`.
struct ColumnMapping {
  std::string canonical, source;
  double scale = 1.0;  // to SI, negative when negated
  std::string note;    // when :UNIT is not the unit the source's name ends in: that it is read in :UNIT
  /// Throws std::invalid_argument naming the mapping and the rule.
  static ColumnMapping Parse(const std::string& text);
};

struct RigReadOptions {
  std::vector<ColumnMapping> columns;
  double jitter_tolerance = 0.01;  // of the median interval
  std::size_t min_samples = 100;
  // Plausibility (schemas/rig-records.md): a quarter-car record.
  double min_sample_rate_hz = 100.0, max_sample_rate_hz = 100e3;
  double max_deflection_m = 0.5, max_road_m = 1.0;
  void Validate() const;
};

/// Reads and checks a record. Throws std::invalid_argument "FILE:LINE: …"
/// for every broken rule of schemas/rig-records.md.
RigRecord ReadRigRecord(const std::string& path, const RigReadOptions& options = {});
/// The same for text already open; `path` names it in messages.
RigRecord ParseRigRecord(const std::string& path, std::istream& in, const RigReadOptions& options = {});

/// Writes the documented format (metadata as comments, the five channels,
/// then the extra ones), 17 significant digits; the file as WriteOutputFile
/// writes it.
void WriteRigRecord(const std::string& path, const RigRecord& record);
void WriteRigRecord(std::ostream& out, const RigRecord& record);

/// The record a rig would take of the passive car's ride: road, deflection,
/// body acceleration and the suspension force −Ms·z̈s (exact for the
/// passive car: Ms·z̈s = −(Ks·rel + MR·F_d(MR·ṙel) + bump stops)).
RigRecord RecordFromRide(const sim::RideVehicle& vehicle, const road::RoadSignal& road, const sim::RideTrace& trace);

/// Adds Gaussian sensor noise (seeded) of `fraction` × each channel's r.m.s.
/// to zr_m, rel_m, force_N and acc_mps2.
void AddSensorNoise(RigRecord* record, double fraction, uint64_t seed);

}  // namespace dampsel::rig
