// The comfort of a measured acceleration record (ISO 2631-1:1997): a seat or
// body accelerometer log, or a rig record's acc channel, read from CSV and
// rated with the weighting of its axis (Wk vertical, Wd horizontal), the
// multiplying factor k = 1 (comfort, §8.2.2). The record is checked for what
// the standard needs: a uniform sample rate that carries the 0.5–80 Hz band,
// no gaps, and enough length for the running r.m.s. (τ = 1 s).
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "ride/iso2631.h"

namespace dampsel::ride {

/// One `--column acc=NAME[:UNIT]` or `--column t=NAME[:UNIT]`.
struct RecordColumn {
  std::string role;    // "acc" or "t"
  std::string source;  // the header name
  double scale = 0.0;  // to SI; 0 until a unit is known (from :UNIT or the name's suffix)
  std::string note;    // when :UNIT is not the unit the name's suffix says: that it is read in :UNIT
  /// Throws std::invalid_argument naming the option, the rule and the units.
  static RecordColumn Parse(const std::string& text);
};

struct AccelerationFileOptions {
  std::vector<RecordColumn> columns;  // default: acc_mps2 and t_s
  /// > 0: samples at this rate, for a file without a t_s or time_s column
  /// (a file with one is read by its times, which must agree with the rate).
  double sample_rate_hz = 0.0;
  double jitter_tolerance = 0.01;  // of the median interval
  void Validate() const;
};

struct AccelerationRecord {
  std::vector<double> acc_mps2;
  double sample_rate_hz = 0.0;
  std::string acc_column, time_column;  // time_column empty for a rate given without one
};

/// CSV with a header; `#` comments and empty lines skipped. Throws
/// std::invalid_argument "FILE:LINE: …" for a missing column, an unknown
/// unit, a cell that is not a finite number (an empty cell is a gap), time
/// that does not increase, an interval off the median (a gap or jitter), and
/// a sample rate given that the file's own time column contradicts.
AccelerationRecord ParseAccelerationFile(const std::string& path, std::istream& in,
                                         const AccelerationFileOptions& options);

enum class Axis { kZ, kX, kY };
Axis AxisFromString(const std::string& text);  // "z" | "x" | "y"; throws std::invalid_argument
const char* ToString(Axis a);
Weighting WeightingOf(Axis a);  // Wk for z, Wd for x and y

struct MeasuredComfortOptions {
  Axis axis = Axis::kZ;
  /// Below 2·80 Hz the record cannot hold the top of the weighted band;
  /// rating it anyway needs this consent, and the result says so.
  bool allow_partial_band = false;
  double min_duration_s = kMtvvWindow_s;  // the running r.m.s. of MTVV needs τ = 1 s
  double note_duration_s = 60.0;          // shorter records get a note on statistical precision
};

struct MeasuredComfort {
  Axis axis = Axis::kZ;
  Weighting weighting = Weighting::kWk;
  WeightedMetrics metrics;  // aw, VDV, MTVV, crest factor, label: the keys ride uses
  std::size_t samples = 0;
  double sample_rate_hz = 0.0, duration_s = 0.0;
  double mean_removed_mps2 = 0.0;        // the record's mean (gravity, sensor offset), removed before weighting
  bool band_complete = true;             // the record holds the whole 0.5–80 Hz band
  double weighting_deviation_pct = 0.0;  // of the discrete weighting from Annex A, worst up to 80 Hz (or Nyquist)
  std::vector<std::string> notes;        // what the reader should know (ISO 2631-1 §6.2–6.3)
};

/// Throws std::invalid_argument for a record too short or too slowly
/// sampled (unless allowed) to rate.
MeasuredComfort RateMeasured(const AccelerationRecord& record, const MeasuredComfortOptions& options = {});

}  // namespace dampsel::ride
