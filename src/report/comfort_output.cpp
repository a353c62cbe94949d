#include "report/comfort_output.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/text.h"
#include "report/ride_output.h"  // the comfort keys that ride uses
#include "report/table.h"

namespace dampsel::report {

void to_json(Json& j, const ComfortOutput& c) {
  const ride::MeasuredComfort& m = c.comfort;
  j = {{"file", c.file},
       {"column", c.column},
       {"time_column", c.time_column},
       {"axis", ride::ToString(m.axis)},
       {"weighting", ride::ToString(m.weighting)},
       {"multiplying_factor", 1.0},
       {"samples", m.samples},
       {"sample_rate_hz", m.sample_rate_hz},
       {"duration_s", m.duration_s},
       {"mean_removed_mps2", m.mean_removed_mps2},
       {"band_complete", m.band_complete},
       {"weighting_deviation_pct", m.weighting_deviation_pct}};
  j.update(Json(m.metrics));
  j["notes"] = m.notes;
}

void from_json(const Json& j, ComfortOutput& c) {
  ride::MeasuredComfort& m = c.comfort;
  c.file = j.at("file").get<std::string>();
  c.column = j.at("column").get<std::string>();
  c.time_column = j.at("time_column").get<std::string>();
  m.axis = ride::AxisFromString(j.at("axis").get<std::string>());
  const std::string w = j.at("weighting").get<std::string>();
  if (w != "Wk" && w != "Wd") throw std::invalid_argument("comfort JSON: weighting must be Wk or Wd, got " + w);
  m.weighting = w == "Wk" ? ride::Weighting::kWk : ride::Weighting::kWd;
  m.samples = j.at("samples").get<std::size_t>();
  m.sample_rate_hz = Num(j, "sample_rate_hz");
  m.duration_s = Num(j, "duration_s");
  m.mean_removed_mps2 = Num(j, "mean_removed_mps2");
  m.band_complete = j.at("band_complete").get<bool>();
  m.weighting_deviation_pct = Num(j, "weighting_deviation_pct");
  m.metrics = j.get<ride::WeightedMetrics>();
  m.notes = Get(j, "notes", std::vector<std::string>{});
}

void WriteText(const ComfortOutput& c, const TextOptions&, std::ostream& out) {
  const ride::MeasuredComfort& m = c.comfort;
  out << "ISO 2631-1 comfort of " << c.file << " (column " << c.column << ", axis " << ride::ToString(m.axis) << ", "
      << ride::ToString(m.weighting) << ", k = 1)\n";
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
}

void to_json(Json& j, const VehiclesOutput& v) {
  j = Json::array();
  for (const model::VehiclePreset& p : v.presets) {
    const model::Modes m = model::NaturalModes(p.car);
    Json e = {{"name", p.name}, {"title", p.title}, {"source", p.source}, {"licence", p.licence}, {"file", p.path}};
    for (auto* f = model::QuarterCarFieldsBegin(); f != model::QuarterCarFieldsEnd(); ++f)
      e[f->name] = p.car.*(f->member);
    e["body_frequency_hz"] = m.body.frequency_hz;
    e["body_damping_ratio"] = m.body.damping_ratio;
    e["wheel_hop_frequency_hz"] = m.wheel_hop.frequency_hz;
    e["wheel_hop_damping_ratio"] = m.wheel_hop.damping_ratio;
    e["motion_ratio"] = p.motion_ratio;
    e["placeholders"] = p.placeholders;
    e["outside_ranges"] = model::OutsideVehicleRanges(p.car);
    e["notes"] = p.notes;
    j.push_back(std::move(e));
  }
}

// The modes and outside_ranges are derived from the car, so they are not read back.
void from_json(const Json& j, VehiclesOutput& v) {
  v.presets.clear();
  for (const Json& e : j) {
    model::VehiclePreset p;
    p.name = e.at("name").get<std::string>();
    p.title = e.at("title").get<std::string>();
    p.source = e.at("source").get<std::string>();
    p.licence = e.at("licence").get<std::string>();
    p.path = e.at("file").get<std::string>();
    for (auto* f = model::QuarterCarFieldsBegin(); f != model::QuarterCarFieldsEnd(); ++f)
      p.car.*(f->member) = e.at(f->name).get<double>();
    p.motion_ratio = e.at("motion_ratio").get<double>();
    p.placeholders = Get(e, "placeholders", std::vector<std::string>{});
    p.notes = Get(e, "notes", std::string());
    v.presets.push_back(std::move(p));
  }
}

namespace {

bool IsPlaceholder(const model::VehiclePreset& p, const std::string& field) {
  return std::find(p.placeholders.begin(), p.placeholders.end(), field) != p.placeholders.end();
}

// One preset in full: its record, every parameter, the modes, and its file's own words.
void WritePresetInFull(const model::VehiclePreset& p, std::ostream& out) {
  // A user's file may have no [preset] table: its fields are said to be missing, not left blank.
  const auto given = [](const std::string& v, const char* key) {
    return v.empty() ? "not given ([preset] " + std::string(key) + ")" : v;
  };
  out << p.name << (p.title.empty() ? "" : ": " + p.title) << "\n  source: " << given(p.source, "source")
      << "\n  licence: " << given(p.licence, "licence") << "\n  file: " << p.path << "\n\n";
  std::vector<std::vector<std::string>> rows;
  for (auto* f = model::QuarterCarFieldsBegin(); f != model::QuarterCarFieldsEnd(); ++f) {
    rows.push_back({f->name, ToText(p.car.*(f->member)), f->description,
                    IsPlaceholder(p, f->name) ? "placeholder in the source, not vehicle data" : ""});
  }
  rows.push_back({"motion_ratio", ToText(p.motion_ratio), "damper travel per wheel travel (MR)", ""});
  const model::Modes m = model::NaturalModes(p.car);
  rows.push_back(
      {"body mode", ToText(m.body.frequency_hz, 3) + " Hz", "damping ratio " + ToText(m.body.damping_ratio, 2), ""});
  rows.push_back({"wheel-hop mode", ToText(m.wheel_hop.frequency_hz, 3) + " Hz",
                  "damping ratio " + ToText(m.wheel_hop.damping_ratio, 2), ""});
  PrintTable(out, {"parameter", "value", "what it is", "caveat"}, rows);
  for (const std::string& range : model::OutsideVehicleRanges(p.car)) out << Wrap("caveat: " + range + ".", 120, "  ");
  if (!p.notes.empty()) out << "\nFrom " << p.path << ":\n" << p.notes;
}

}  // namespace

void WriteText(const VehiclesOutput& v, const TextOptions&, std::ostream& out) {
  if (v.in_full) {
    for (std::size_t i = 0; i < v.presets.size(); ++i) {
      if (i > 0) out << '\n';
      WritePresetInFull(v.presets[i], out);
    }
    return;
  }
  std::vector<std::vector<std::string>> rows;
  bool any_placeholder = false;
  for (const model::VehiclePreset& p : v.presets) {
    const model::Modes m = model::NaturalModes(p.car);
    // A value the source gives as a placeholder is marked; the footnote says the modes inherit it.
    auto cell = [&](const char* field, const std::string& text) {
      const bool flagged = IsPlaceholder(p, field);
      any_placeholder = any_placeholder || flagged;
      return flagged ? text + "*" : text;
    };
    rows.push_back({p.name, cell("sprung_mass_kg", ToText(p.car.sprung_mass_kg, 4)),
                    cell("unsprung_mass_kg", ToText(p.car.unsprung_mass_kg, 3)),
                    cell("suspension_stiffness_Npm", ToText(std::round(p.car.suspension_stiffness_Npm))),
                    cell("suspension_damping_Nspm", ToText(std::round(p.car.suspension_damping_Nspm))),
                    cell("tyre_stiffness_Npm", ToText(std::round(p.car.tyre_stiffness_Npm))),
                    ToText(m.body.frequency_hz, 3), ToText(m.body.damping_ratio, 2),
                    ToText(m.wheel_hop.frequency_hz, 3), ToText(m.wheel_hop.damping_ratio, 2),
                    ToText(p.motion_ratio, 3), p.licence});
  }
  out << "Vehicle presets (--vehicle NAME): quarter-car corners at the wheel, with the installed damper\n";
  PrintTable(out,
             {"name", "Ms\n[kg]", "Mus\n[kg]", "Ks\n[N/m]", "Bs\n[N·s/m]", "Kt\n[N/m]", "body\n[Hz]", "ζ\nbody",
              "hop\n[Hz]", "ζ\nhop", "MR", "licence"},
             rows);
  out << Wrap(
      "Sources and the reduction to a corner are written in each file (db/vehicles/NAME.toml): dampsel "
      "vehicles NAME gives them with every parameter, and --json as notes. Rates are at the wheel; MR is the damper's "
      "motion ratio, which a catalogue damper acts "
      "through: rank, ride and emulate take it from the preset unless --motion-ratio is given.");
  if (any_placeholder) {
    out << Wrap(
        "*: a placeholder in the source, not vehicle data (the file says why; the modes computed from it are as "
        "uncertain). rank, ride and emulate on such a preset say so; give measured values with the flags.");
  }
}

}  // namespace dampsel::report
