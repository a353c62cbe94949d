// The results of `dampsel show`: a damper with its settings, derived figures,
// fits, cross-checks and dyno runs (ShowOutput), and one curve at given
// speeds (CurvePointsOutput: --at, or --setting with --speeds), with their
// text, CSV and JSON (report/output.h).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "catalogue/catalogue.h"
#include "damper/adjustable.h"
#include "report/json.h"
#include "report/output.h"

namespace dampsel::report {

/// ζ at the wheel is given for a corner (the paper's car by default).
struct CornerForZeta {
  double motion_ratio = 1.0, wheel_rate_Npm = 14671.0, sprung_mass_kg = 243.0;
};

struct ShowOutput {
  int64_t id = 0;
  catalogue::DamperInfo info;
  /// The adjusters of the sweep model (range, step, softer direction), when
  /// the settings form one (adjustable, every setting shown).
  std::vector<damper::AdjusterRange> ranges;
  std::vector<catalogue::SettingRow> settings;
  std::string setting_filter;      // --setting: its points are listed
  std::vector<double> speeds_mps;  // --speeds: forces and equivalent damping there
  CornerForZeta corner;
  std::vector<catalogue::StoredCrossCheck> cross_checks;
  std::vector<catalogue::StoredDynoRun> dyno_runs;  // their loops are for the HTML report only
  std::vector<catalogue::StoredFit> fits;
  std::vector<catalogue::RepairLogRow> repairs;
  bool validate = false;                                  // --validate
  std::vector<damper::LeaveOneOutRow> leave_one_out;      // with a sweep model
  std::vector<damper::RepresentationRow> representation;  // with a sweep model: the model at the measured settings
  std::string no_adjuster_model;                          // adjustable without one: why (catalogue::LoadAdjustable)
};

void to_json(Json& j, const ShowOutput& s);
void from_json(const Json& j, ShowOutput& s);
/// Where the damper's data came from: the repository and commit of a shipped
/// one, or the files its settings were imported from (in their order).
std::string SourceOf(const catalogue::DamperInfo& info, const std::vector<catalogue::SettingRow>& settings);
/// 120 columns (long cells shortened, prose wrapped), or whole with text.wide.
void WriteText(const ShowOutput& s, const TextOptions& text, std::ostream& out);
/// setting,branch,velocity_mps,force_N (signed: compression negative).
void WriteCsv(const ShowOutput& s, std::ostream& out);

/// A curve at given speeds: an interpolated adjuster position, or a measured
/// setting.
struct CurvePointsOutput {
  int64_t id = 0;
  std::string damper;
  std::string setting;  // the measured setting's label; empty at an interpolated position
  std::map<std::string, double> position;
  std::string position_text;  // "LS 3 / HS 4.3", at an interpolated position
  bool adjuster_extrapolation = false;
  double envelope_excursion = 0.0;  // log of how far it leaves the measured envelope (interpolated positions)
  struct Point {
    double speed_mps = 0.0, compression_N = 0.0, rebound_N = 0.0;  // magnitudes
    bool compression_extrapolated = false, rebound_extrapolated = false;
  };
  std::vector<Point> points;
};

/// The points of `curve` at `speeds_mps`.
std::vector<CurvePointsOutput::Point> PointsAt(const damper::Curve& curve, const std::vector<double>& speeds_mps);

void to_json(Json& j, const CurvePointsOutput& c);
void from_json(const Json& j, CurvePointsOutput& c);
void WriteText(const CurvePointsOutput& c, const TextOptions& text, std::ostream& out);

}  // namespace dampsel::report
