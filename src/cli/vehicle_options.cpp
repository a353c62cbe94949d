#include "cli/vehicle_options.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "cli/common.h"

namespace dampsel::cli {
namespace {

std::string FlagName(const char* field) {
  std::string s = field;
  for (char& c : s) c = c == '_' ? '-' : c;
  return "--" + s;
}

const model::QuarterCarField* FieldNamed(const std::string& name) {
  for (auto* f = model::QuarterCarFieldsBegin(); f != model::QuarterCarFieldsEnd(); ++f)
    if (name == f->name) return f;
  return nullptr;
}

std::string FieldNames() {
  std::string names;
  for (auto* f = model::QuarterCarFieldsBegin(); f != model::QuarterCarFieldsEnd(); ++f)
    names += (names.empty() ? "" : ", ") + std::string(f->name);
  return names;
}

}  // namespace

void AddVehicleOptions(CLI::App* app, VehicleOptions* options) {
  app->add_option("--vehicle", options->file,
                  "Vehicle preset (dampsel vehicles lists them) or file (TOML, keys as the flags below with '_'; see "
                  "schemas/vehicle.md)")
      ->group("Vehicle");
  options->given.clear();
  for (auto* f = model::QuarterCarFieldsBegin(); f != model::QuarterCarFieldsEnd(); ++f) {
    CLI::Option* opt =
        app->add_option(FlagName(f->name), options->flags.*(f->member), f->description)->group("Vehicle");
    options->given.push_back(Finite(opt));
  }
}

namespace {

// One pass over a vehicle file: the [vehicle] keys onto `car`, and the
// [preset] strings into `preset` when given.
model::QuarterCar ReadVehicle(const std::string& path, model::QuarterCar car, VehiclePreset* preset) {
  ForEachConfigKey(
      path, "vehicle file", {"vehicle", "preset"}, {"vehicle"},
      [&](const CLI::ConfigItem& item, const std::string& where) {
        if (!item.parents.empty() && item.parents[0] == "preset") {
          if (preset == nullptr) return;
          auto unquote = [](std::string v) {
            return v.size() >= 2 && v.front() == '"' && v.back() == '"' ? v.substr(1, v.size() - 2) : v;
          };
          if (item.name == "placeholders") {
            preset->placeholders.clear();
            for (const std::string& input : item.inputs) {
              const std::string name = unquote(input);
              if (FieldNamed(name) == nullptr)
                throw std::invalid_argument(where + ": placeholders: '" + name + "' is not a vehicle key (" +
                                            FieldNames() + ")");
              preset->placeholders.push_back(name);
            }
            return;
          }
          if (item.inputs.size() != 1) return;
          const std::string v = unquote(item.inputs[0]);
          if (item.name == "title") preset->title = v;
          if (item.name == "source") preset->source = v;
          if (item.name == "licence") preset->licence = v;
          if (item.name == "motion_ratio") {
            const auto mr = ParseDouble(v);
            if (!mr || !(*mr > 0.0))
              throw std::invalid_argument(where + ": motion_ratio = '" + v + "' must be a number > 0");
            preset->motion_ratio = *mr;
          }
          return;
        }
        const model::QuarterCarField* field = FieldNamed(item.name);
        if (field == nullptr) {
          const bool preset_key = item.name == "title" || item.name == "source" || item.name == "licence" ||
                                  item.name == "motion_ratio" || item.name == "placeholders";
          throw std::invalid_argument(where + ": unknown key '" + item.name + "'" +
                                      (preset_key ? " here: it goes in the [preset] table (schemas/vehicle.md)" : ""));
        }
        if (item.inputs.size() != 1) {
          throw std::invalid_argument(where + ": " + item.name + " must be one number; the file gives a list of " +
                                      std::to_string(item.inputs.size()));
        }
        const auto v = ParseDouble(item.inputs[0]);
        if (!v)
          throw std::invalid_argument(where + ": " + item.name + " = '" + item.inputs[0] + "' is not a finite number");
        car.*(field->member) = *v;
        try {
          car.Validate();
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(where + ": " + e.what());
        }
      });
  return car;
}

// The comment lines a file opens with, each without its "#" and one space.
std::string LeadingComment(const std::string& path) {
  std::ifstream in(path);
  std::string notes, line;
  for (bool first = true; std::getline(in, line); first = false) {
    if (first && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a byte-order mark
    if (line.rfind('#', 0) != 0) break;
    const std::size_t from = line.rfind("# ", 0) == 0 ? 2 : 1;
    notes += line.substr(from) + '\n';
  }
  return notes;
}

// A vehicle file with its [preset] table (the car on the defaults).
VehiclePreset ReadPreset(const std::string& path) {
  VehiclePreset p;
  p.path = path;
  p.car = ReadVehicle(path, model::QuarterCar{}, &p);  // checks the file first (UTF-8 text, TOML)
  p.notes = LeadingComment(path);
  return p;
}

// Whether the flag of the i-th QuarterCar field was given.
bool FlagGiven(const VehicleOptions& o, std::size_t i) { return i < o.given.size() && o.given[i]->count() > 0; }

// The preset files, sorted by name.
std::vector<std::filesystem::path> PresetFiles() {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path dir = DAMPSEL_VEHICLES_DIR;
  if (!std::filesystem::is_directory(dir)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) { return a.stem() < b.stem(); });
  return files;
}

}  // namespace

model::QuarterCar ReadVehicleFile(const std::string& path, const model::QuarterCar& car) {
  return ReadVehicle(path, car, nullptr);
}

std::vector<VehiclePreset> ListVehiclePresets() {
  std::vector<VehiclePreset> out;
  for (const std::filesystem::path& file : PresetFiles()) {
    VehiclePreset p = ReadPreset(file.string());
    p.name = file.stem().string();
    out.push_back(std::move(p));
  }
  return out;
}

VehiclePreset DescribeVehicleFile(const std::string& path) {
  VehiclePreset p = ReadPreset(path);
  p.name = path;
  return p;
}

std::string PresetNames() {
  std::string names;
  for (const std::filesystem::path& file : PresetFiles()) names += (names.empty() ? "" : ", ") + file.stem().string();
  return names;
}

std::string VehicleFileOf(const std::string& file_or_preset) {
  if (std::filesystem::is_regular_file(file_or_preset)) return file_or_preset;
  for (const std::filesystem::path& file : PresetFiles())
    if (file.stem() == file_or_preset) return file.string();
  throw std::invalid_argument("--vehicle: '" + file_or_preset + "' is neither a file nor a preset (presets: " +
                              PresetNames() + "; dampsel vehicles describes them)");
}

void RequireInstalledDamper(const model::QuarterCar& car, const std::string& why) {
  if (car.suspension_damping_Nspm > 0.0) return;
  throw std::invalid_argument("suspension_damping_Nspm (Bs, --suspension-damping-Nspm) is " +
                              ToText(car.suspension_damping_Nspm) + " N·s/m: " + why +
                              "; give the damping the vehicle has installed");
}

std::string VehicleCaveat(const VehicleOptions& o, const model::QuarterCar& car) {
  std::string caveat;
  for (const std::string& range : model::OutsideVehicleRanges(car))
    caveat += (caveat.empty() ? "vehicle: " : "; ") + range;
  if (!caveat.empty()) caveat += ".";
  if (o.file.empty()) return caveat;
  const std::string path = VehicleFileOf(o.file);
  std::vector<std::string> left;  // the placeholders no flag replaced
  for (const std::string& name : ReadPreset(path).placeholders) {
    const auto i = static_cast<std::size_t>(FieldNamed(name) - model::QuarterCarFieldsBegin());
    if (!FlagGiven(o, i)) left.push_back(name);
  }
  if (left.empty()) return caveat;
  std::string list, flags;
  for (std::size_t i = 0; i < left.size(); ++i) {
    const char* sep = i == 0 ? "" : i + 1 == left.size() ? " and " : ", ";
    list += sep + left[i];
    flags += sep + FlagName(left[i].c_str());
  }
  const bool one = left.size() == 1;
  return "vehicle " + o.file + ": " + list + (one ? " is a placeholder" : " are placeholders") +
         " in its source, not vehicle data (" + path + " says why), so the figures that depend on " +
         (one ? "it" : "them") + " are indicative only; give " + (one ? "a measured value" : "measured values") +
         " with " + flags + "." + (caveat.empty() ? "" : " " + caveat);
}

void AddMotionRatioOption(CLI::App* app, VehicleOptions* vehicle, double* value) {
  vehicle->motion_ratio_flag =
      Finite(app->add_option("--motion-ratio", *value,
                             "Damper travel per wheel travel (default: the vehicle preset's, else 1)"),
             Range::kPositive);
}

double ResolveMotionRatio(const VehicleOptions& o, double flag_value) {
  if (o.motion_ratio_flag != nullptr && o.motion_ratio_flag->count() > 0) return flag_value;
  if (o.file.empty()) return 1.0;
  return ReadPreset(VehicleFileOf(o.file)).motion_ratio;
}

model::QuarterCar ResolveVehicle(const VehicleOptions& options) {
  model::QuarterCar car;
  if (!options.file.empty()) car = ReadVehicleFile(VehicleFileOf(options.file), car);
  std::size_t i = 0;
  for (auto* f = model::QuarterCarFieldsBegin(); f != model::QuarterCarFieldsEnd(); ++f, ++i) {
    if (!FlagGiven(options, i)) continue;
    car.*(f->member) = options.flags.*(f->member);
    try {
      car.Validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(FlagName(f->name) + ": " + e.what());
    }
  }
  car.Validate();
  return car;
}

void AddActuatorOptions(CLI::App* app, verify::ActuatorLimits* actuator) {
  Finite(app->add_option("--force-limit", actuator->force_limit_N, "Actuator force limit [N]"), Range::kPositive)
      ->capture_default_str();
  Finite(app->add_option("--power-limit", actuator->power_limit_W, "Actuator power limit [W]"), Range::kPositive)
      ->capture_default_str();
  Finite(
      app->add_option("--actuator-bandwidth", actuator->bandwidth_hz, "Actuator first-order bandwidth [Hz] (0: ideal)"),
      Range::kNonNegative)
      ->capture_default_str();
}

std::string DescribeActuator(const verify::ActuatorLimits& a) {
  return ToText(a.force_limit_N) + " N, " + ToText(a.power_limit_W) + " W, " + ToText(a.bandwidth_hz) + " Hz";
}

}  // namespace dampsel::cli
