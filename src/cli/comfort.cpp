#include "cli/comfort.h"

#include <fstream>

#include "report/json.h"
#include "ride/measured.h"

namespace dampsel::cli {

Command SetupComfort(CLI::App& parent, ComfortOptions* o) {
  CLI::App* app = parent.add_subcommand(
      "comfort", "ISO 2631-1 comfort of a measured acceleration record (seat or body accelerometer, rig acc channel)");
  app->add_option("FILE", o->file, "CSV with a header: a time column (t_s) and an acceleration column (acc_mps2)")
      ->required();
  app->add_option("--column", o->columns,
                  "acc=NAME[:UNIT] (mps2, g, mg, ft/s2) or t=NAME[:UNIT] (s, ms, us); a unit in the name "
                  "(az_g, time_ms) is read, any other must be given")
      ->take_all();
  Finite(app->add_option("--sample-rate", o->sample_rate_hz, "Samples per second, for a file without a time column")
             ->check(CLI::PositiveNumber));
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
  const ride::MeasuredComfort m = ride::RateMeasured(record, mo);
  if (o.json) {
    const Json j = {{"file", o.file},
                    {"column", record.acc_column},
                    {"time_column", record.time_column},
                    {"axis", ride::ToString(m.axis)},
                    {"weighting", ride::ToString(m.weighting)},
                    {"multiplying_factor", 1.0},
                    {"samples", m.samples},
                    {"sample_rate_hz", m.sample_rate_hz},
                    {"duration_s", m.duration_s},
                    {"mean_removed_mps2", m.mean_removed_mps2},
                    {"band_complete", m.band_complete},
                    {"weighting_deviation_pct", m.weighting_deviation_pct},
                    {"aw_mps2", m.metrics.aw_mps2},
                    {"vdv_mps175", m.metrics.vdv_mps175},
                    {"mtvv_mps2", m.metrics.mtvv_mps2},
                    {"crest_factor", m.metrics.crest_factor},
                    {"comfort_label", m.metrics.comfort_label},
                    {"notes", m.notes}};
    out << j.dump() << '\n';
    return kExitOk;
  }
  out << "ISO 2631-1 comfort of " << o.file << " (column " << record.acc_column << ", axis " << ride::ToString(m.axis)
      << ", " << ride::ToString(m.weighting) << ", k = 1)\n";
  PrintTable(out, {"quantity", "value"},
             {{"samples", std::to_string(m.samples)},
              {"sample rate [Hz]", ToText(m.sample_rate_hz, 6)},
              {"duration [s]", ToText(m.duration_s, 4)},
              {"mean removed [m/s²]", ToText(m.mean_removed_mps2, 4)},
              {"aw [m/s²]", ToText(m.metrics.aw_mps2, 4)},
              {"comfort (ISO 2631-1 Annex C)", m.metrics.comfort_label},
              {"VDV [m/s^1.75]", ToText(m.metrics.vdv_mps175, 4)},
              {"MTVV [m/s²]", ToText(m.metrics.mtvv_mps2, 4)},
              {"crest factor", ToText(m.metrics.crest_factor, 3)},
              {"band 0.5–80 Hz complete", m.band_complete ? "yes" : "no"}});
  for (const std::string& note : m.notes) out << Wrap("note: " + note, 120, "  ");
  return kExitOk;
}

}  // namespace dampsel::cli
