#include "cli/vehicles.h"

#include <cmath>

#include "cli/vehicle_options.h"
#include "report/json.h"

namespace dampsel::cli {

Command SetupVehicles(CLI::App& parent, VehiclesOptions* o) {
  CLI::App* app =
      parent.add_subcommand("vehicles", "The vehicle presets for --vehicle NAME, with their body and wheel-hop modes");
  app->add_flag("--json", o->json, "JSON output: a list of objects with name");
  return {app, [o](std::ostream& out) { return RunVehicles(*o, out); }};
}

int RunVehicles(const VehiclesOptions& o, std::ostream& out) {
  const std::vector<VehiclePreset> presets = ListVehiclePresets();
  if (o.json) {
    Json list = Json::array();
    for (const VehiclePreset& p : presets) {
      const model::Modes m = model::NaturalModes(p.car);
      Json j = {{"name", p.name}, {"title", p.title}, {"source", p.source}, {"licence", p.licence}, {"file", p.path}};
      for (auto* f = model::QuarterCarFieldsBegin(); f != model::QuarterCarFieldsEnd(); ++f)
        j[f->name] = p.car.*(f->member);
      j["body_frequency_hz"] = m.body.frequency_hz;
      j["body_damping_ratio"] = m.body.damping_ratio;
      j["wheel_hop_frequency_hz"] = m.wheel_hop.frequency_hz;
      j["wheel_hop_damping_ratio"] = m.wheel_hop.damping_ratio;
      j["motion_ratio"] = p.motion_ratio;
      list.push_back(std::move(j));
    }
    out << list.dump() << '\n';
    return kExitOk;
  }
  std::vector<std::vector<std::string>> rows;
  for (const VehiclePreset& p : presets) {
    const model::Modes m = model::NaturalModes(p.car);
    rows.push_back({p.name, ToText(p.car.sprung_mass_kg, 4), ToText(p.car.unsprung_mass_kg, 3),
                    ToText(std::round(p.car.suspension_stiffness_Npm)),
                    ToText(std::round(p.car.suspension_damping_Nspm)), ToText(std::round(p.car.tyre_stiffness_Npm)),
                    ToText(m.body.frequency_hz, 3), ToText(m.body.damping_ratio, 2),
                    ToText(m.wheel_hop.frequency_hz, 3), ToText(m.wheel_hop.damping_ratio, 2),
                    ToText(p.motion_ratio, 3), p.licence});
  }
  out << "Vehicle presets (--vehicle NAME): quarter-car corners at the wheel, with the installed damper\n";
  PrintTable(out,
             {"name", "Ms [kg]", "Mus [kg]", "Ks [N/m]", "Bs [N·s/m]", "Kt [N/m]", "body [Hz]", "ζ body", "hop [Hz]",
              "ζ hop", "MR", "licence"},
             rows);
  out << Wrap(
      "Sources and the reduction to a corner are written in each file (db/vehicles/NAME.toml); --json gives "
      "them in full. Rates are at the wheel; MR is the damper's motion ratio, which a catalogue damper acts "
      "through: rank, ride and emulate take it from the preset unless --motion-ratio is given.");
  return kExitOk;
}

}  // namespace dampsel::cli
