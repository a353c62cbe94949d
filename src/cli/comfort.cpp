#include "cli/comfort.h"

#include <fstream>
#include <stdexcept>

#include "report/comfort_output.h"
#include "ride/measured.h"

namespace dampsel::cli {

Command SetupComfort(CLI::App& parent, ComfortOptions* o) {
  CLI::App* app = parent.add_subcommand(
      "comfort", "ISO 2631-1 comfort of a measured acceleration record (seat or body accelerometer, rig acc channel)");
  app->add_option("FILE", o->file, "CSV with a header: a time column (t_s) and an acceleration column (acc_mps2)")
      ->required()
      ->check(CLI::ExistingFile);
  app->add_option(
         "--column", o->columns,
         "acc=NAME[:UNIT] (mps2, g, mg, ft/s2) or t=NAME[:UNIT] (s, ms, us); a unit in the name "
         "(az_g, time_ms) is read, any other must be given; a unit given against the name's is taken, and noted")
      ->take_all();
  Finite(app->add_option(
             "--sample-rate", o->sample_rate_hz,
             "Samples per second, for a file without a time column (a t_s or time_s column it has must agree)"),
         Range::kPositive);
  app->add_option("--axis", o->axis, "z (vertical, Wk) or x, y (horizontal, Wd)")
      ->check(CLI::IsMember({"z", "x", "y"}));
  app->add_flag("--allow-partial-band", o->allow_partial_band,
                "Rate a record sampled below 160 Hz, which cannot hold the band up to 80 Hz (marked in the result)");
  app->add_flag("--json", o->json, "JSON output");
  return {app, [o](std::ostream& out) { return RunComfort(*o, out); }};
}

int RunComfort(const ComfortOptions& o, std::ostream& out) {
  ride::AccelerationFileOptions fo;
  for (const std::string& c : o.columns) fo.columns.push_back(ride::RecordColumn::Parse(c));
  fo.sample_rate_hz = o.sample_rate_hz;
  std::ifstream in(o.file, std::ios::binary);
  if (!in) throw std::invalid_argument(o.file + ": cannot open the record");
  const ride::AccelerationRecord record = ride::ParseAccelerationFile(o.file, in, fo);
  ride::MeasuredComfortOptions mo;
  mo.axis = ride::AxisFromString(o.axis);
  mo.allow_partial_band = o.allow_partial_band;
  ride::MeasuredComfort m;
  try {
    m = ride::RateMeasured(record, mo);
  } catch (const std::invalid_argument& e) {  // too short, or sampled too slowly: the file's, so named
    throw std::invalid_argument(o.file + ": " + e.what());
  }
  std::vector<std::string> column_notes;  // how the record was read, first
  for (const ride::RecordColumn& c : fo.columns)
    if (!c.note.empty()) column_notes.push_back(c.note);
  m.notes.insert(m.notes.begin(), column_notes.begin(), column_notes.end());
  report::Write(report::ComfortOutput{o.file, record.acc_column, record.time_column, m}, report::FormatOf(o.json), out);
  return kExitOk;
}

}  // namespace dampsel::cli
