#include "catalogue/build.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "catalogue/dyno_file.h"
#include "common/text.h"
#include "common/units.h"
#include "damper/fit.h"

namespace dampsel::catalogue {
namespace {

using nlohmann::json;

std::string Str(const json& j, const char* key, const std::string& where, bool required = true) {
  if (!j.contains(key)) {
    if (required) throw std::invalid_argument(where + ": '" + key + "' is required");
    return "";
  }
  if (!j[key].is_string()) throw std::invalid_argument(where + ": '" + key + "' must be a string");
  return j[key].get<std::string>();
}

// A JSON value of the wrong type at `where`, without the library's prefix
// ("[json.exception.type_error.302] type must be string, but is number").
std::invalid_argument TypeError(const std::string& where, const json::exception& e) {
  std::string what = e.what();
  if (const auto close = what.find("] "); what.rfind("[json.exception.", 0) == 0 && close != std::string::npos)
    what = what.substr(close + 2);
  return std::invalid_argument(where + ": " + what);
}

DamperInfo DamperFromManifest(const json& d, const std::string& where) {
  DamperInfo info;
  info.make = Str(d, "make", where);
  info.model = Str(d, "model", where);
  info.valving = Str(d, "valving", where, false);
  if (d.contains("adjustable") && !d["adjustable"].is_boolean())
    throw std::invalid_argument(where + ": 'adjustable' must be true or false");
  info.adjustable = d.value("adjustable", false);
  info.kind = Str(d, "kind", where);
  info.source_repository = Str(d, "source_repository", where, false);
  info.source_commit = Str(d, "source_commit", where, false);
  info.licence = Str(d, "licence", where);
  info.notes = Str(d, "notes", where, false);
  if (d.contains("adjusters")) {
    try {
      info.adjusters = ParseAdjusterArray(d["adjusters"], "adjusters");
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + ": " + e.what());
    }
  }
  for (const auto& n : d.value("label_adjusters", json::array())) {
    if (!n.is_string()) throw std::invalid_argument(where + ": 'label_adjusters' must be an array of names");
    info.label_adjusters.push_back(n.get<std::string>());
  }
  info.Validate();
  return info;
}

void ImportDynoEntry(Database& db, const std::filesystem::path& base, const json& f, const std::string& where,
                     DamperInfo info, BuildReport& report) {
  const std::string rel = Str(f, "path", where);
  info.source_path = Str(f, "source_path", where, false);
  std::map<std::string, double> adjusters;
  // Bind the objects first: items() of a temporary would dangle in the loop.
  const json adjusters_json = f.value("adjusters", json::object()), metadata_json = f.value("metadata", json::object());
  for (const auto& [k, v] : adjusters_json.items()) {
    if (!v.is_number()) throw std::invalid_argument(where + ": adjuster '" + k + "' must be a number");
    adjusters[k] = v.get<double>();
  }
  std::optional<double> psi;
  if (f.contains("gas_pressure_psi")) {
    if (!f["gas_pressure_psi"].is_number())
      throw std::invalid_argument(where + ": 'gas_pressure_psi' must be a number");
    psi = f["gas_pressure_psi"].get<double>();
  }
  damper::DynoOptions po;
  po.cutoff_hz = f.value("cutoff_hz", po.cutoff_hz);
  DynoImportRequest r =
      PrepareDynoImport((base / rel).string(), {}, po, info, Str(f, "setting", where), adjusters, psi);
  r.path = rel;
  for (const auto& [k, v] : metadata_json.items()) r.metadata[k] = v;
  const ImportSummary s = ImportDyno(db, r);  // fits each new branch
  report.fits += s.fits_added;
  report.settings += s.settings_added;
  report.points += s.points_added;
  ++report.files;
}

// One file of a damper's entry: a dyno run, or a curve file in its format.
void ImportEntry(Database& db, const std::filesystem::path& base, const json& f, const std::string& where,
                 const DamperInfo& info, BuildReport& report) {
  if (Str(f, "format", where) == "dyno") {
    ImportDynoEntry(db, base, f, where, info, report);
    return;
  }
  // A value read by the command line's own parser, its error located at the key.
  auto value_of = [&where](const std::string& key, const std::string& value, auto parse) {
    return ParsedAt(where + "/" + key, value, parse);
  };
  CurveFileOptions o;
  o.format = value_of("format", Str(f, "format", where), CurveFormatFromString);
  o.velocity_to_mps = value_of("velocity_unit", Str(f, "velocity_unit", where), VelocityUnitToMps);
  o.force_to_N = value_of("force_unit", Str(f, "force_unit", where), ForceUnitToN);
  o.setting = Str(f, "setting", where, false);
  o.row = Str(f, "row", where, false);
  o.positive_velocity_is_extension = Str(f, "positive_velocity", where, false) != "compression";
  std::string repairs;
  for (const auto& r : f.value("repairs", json::array())) {
    if (!r.is_string()) throw std::invalid_argument(where + ": 'repairs' must be an array of rule names");
    o.repairs.insert(value_of("repairs", r.get<std::string>(), RepairRuleFromString));
    if (!repairs.empty()) repairs += ',';
    repairs += r.get<std::string>();
  }
  // Paths are stored relative to db/ so that the catalogue does not
  // depend on where the repository was checked out.
  const std::string rel = Str(f, "path", where);
  ParsedCurveFile parsed = ReadCurveFile((base / rel).string(), o);
  parsed.path = rel;
  DamperInfo file_info = info;
  file_info.source_path = Str(f, "source_path", where, false);
  std::ostringstream options;
  options << "format=" << Str(f, "format", where)
          << " velocity_unit=" << CanonicalUnit(Quantity::kVelocity, Str(f, "velocity_unit", where)).value_or("")
          << " force_unit=" << CanonicalUnit(Quantity::kForce, Str(f, "force_unit", where)).value_or("")
          << " repairs=" << repairs;
  if (!o.row.empty()) options << " row=" << o.row;
  ImportRequest req{&parsed, ImportHash((base / rel).string(), o.row), options.str(), file_info, true};
  const ImportSummary s = ImportCurves(db, req);  // fits each new branch
  report.fits += s.fits_added;
  report.settings += s.settings_added;
  report.points += s.points_added;
  report.repairs += static_cast<int>(parsed.repairs.size());
  report.cross_checks.insert(report.cross_checks.end(), s.cross_checks.begin(), s.cross_checks.end());
  ++report.files;
}

}  // namespace

BuildReport BuildFromManifest(Database& db, const std::string& manifest_path) {
  std::ifstream in(manifest_path);
  if (!in) throw std::invalid_argument(manifest_path + ": cannot open the manifest");
  json m;
  try {
    m = json::parse(in);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number that overflows
    throw std::invalid_argument(manifest_path + ": not valid JSON: " + e.what());
  }
  if (!m.is_object() || !m.contains("format") || m["format"] != "dampsel-catalogue-manifest/1") {
    throw std::invalid_argument(manifest_path + ": format must be \"dampsel-catalogue-manifest/1\"");
  }
  // Each level's shape first, so that a wrong one is named at its JSON pointer.
  const auto require_array = [](const json& parent, const char* key, const std::string& where) -> const json& {
    if (!parent.is_object() || !parent.contains(key) || !parent[key].is_array() || parent[key].empty())
      throw std::invalid_argument(where + ": '" + key + "' must be a non-empty array");
    return parent[key];
  };
  const json& dampers = require_array(m, "dampers", manifest_path);
  const std::filesystem::path base = std::filesystem::path(manifest_path).parent_path();
  BuildReport report;
  for (std::size_t i = 0; i < dampers.size(); ++i) {
    const json& d = dampers[i];
    const std::string where = manifest_path + ": /dampers/" + std::to_string(i);
    const json& files = require_array(d, "files", where);
    DamperInfo info;
    try {
      info = DamperFromManifest(d, where);
    } catch (const json::exception& e) {
      throw TypeError(where, e);
    }
    for (std::size_t k = 0; k < files.size(); ++k) {
      const json& f = files[k];
      const std::string fwhere = where + "/files/" + std::to_string(k);
      if (!f.is_object()) throw std::invalid_argument(fwhere + ": a file entry must be an object");
      try {
        ImportEntry(db, base, f, fwhere, info, report);
      } catch (const json::exception& e) {
        throw TypeError(fwhere, e);
      }
    }
    ++report.dampers;
  }
  return report;
}

BuildReport BuildCatalogueFile(const std::string& manifest_path, const std::string& out_path) {
  const std::string tmp = out_path + ".tmp";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(tmp + suffix);
  BuildReport r;
  try {
    Database db = Database::Open(tmp);
    r = BuildFromManifest(db, manifest_path);
    db.Exec("PRAGMA wal_checkpoint(TRUNCATE)");
    db.Exec("PRAGMA journal_mode = DELETE");
  } catch (...) {  // the half-built file goes; the catalogue at out_path is untouched
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(tmp + suffix);
    throw;
  }
  for (const char* suffix : {"-wal", "-shm"}) std::filesystem::remove(out_path + suffix);
  std::filesystem::rename(tmp, out_path);
  return r;
}

}  // namespace dampsel::catalogue
