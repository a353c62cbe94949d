#include "report/import_output.h"

#include <cmath>

#include "common/text.h"
#include "report/table.h"

namespace dampsel::report {
namespace {

catalogue::ImportOutcome OutcomeFrom(const std::string& text) {
  for (const auto o : {catalogue::ImportOutcome::kImported, catalogue::ImportOutcome::kAlreadyImported,
                       catalogue::ImportOutcome::kDryRun}) {
    if (text == catalogue::ToString(o)) return o;
  }
  throw std::invalid_argument("import JSON: unknown outcome '" + text + "'");
}

void WriteFile(const ImportedFile& f, std::ostream& out) {
  if (f.outcome == catalogue::ImportOutcome::kAlreadyImported) {
    out << f.file << ": already imported (same SHA-256, import #" << f.import_id << "); nothing changed\n";
    return;
  }
  const bool dry = f.outcome == catalogue::ImportOutcome::kDryRun;
  if (f.dyno) {
    const DynoImportFigures& d = *f.dyno;
    out << f.file << ": " << (dry ? "dry run, would add" : "added") << " setting '" << d.setting << "' to damper "
        << f.damper_id << ": " << Counted(d.cycles, "cycle") << " at " << ToText(d.sample_rate_hz, 4) << " Hz, peak "
        << ToText(d.peak_speed_mps, 3) << " m/s, " << d.compression_points << "+" << d.rebound_points
        << " binned points, " << Counted(f.fits_added, "parametric fit")
        << (d.force_reversed ? "; load-cell sign reversed (dissipation)" : "")
        << (std::isnan(d.gas_force_removed_N) ? "" : "; gas force " + ToText(d.gas_force_removed_N, 3) + " N removed")
        << (d.gas_force_pulls ? " (it pulls: check the displacement axis)" : "") << '\n';
    for (const std::string& n : f.notes) out << "  " << Wrap("note: " + n, 118, "    ");
    return;
  }
  out << f.file << ": " << (dry ? "dry run, would add " : "added ") << Counted(f.settings_added, "setting") << ", "
      << Counted(f.branches_added, "branch", "branches") << ", " << Counted(f.points_added, "point") << " to damper "
      << f.damper_id << " (" << f.damper << ")";
  if (f.fits_added > 0) out << "; " << Counted(f.fits_added, "parametric fit") << " (Ceres)";
  if (!f.repairs.empty()) out << "; " << Counted(static_cast<long long>(f.repairs.size()), "repair") << " applied";
  if (f.cross_checks > 0) out << "; " << Counted(f.cross_checks, "branch", "branches") << " cross-checked";
  out << '\n';
  for (const auto& r : f.repairs) out << "  repair " << catalogue::ToString(r.rule) << ": " << r.detail << '\n';
  for (const std::string& n : f.notes) out << "  " << Wrap("note: " + n, 118, "    ");
}

}  // namespace

ImportedFile ImportedFileOf(const std::string& file, const catalogue::ImportSummary& s, const std::string& damper) {
  ImportedFile f;
  f.file = file;
  f.outcome = s.outcome;
  f.import_id = s.import_id;
  f.damper_id = s.damper.value;
  f.damper = damper;
  f.settings_added = s.settings_added;
  f.branches_added = s.branches_added;
  f.points_added = s.points_added;
  f.fits_added = s.fits_added;
  f.cross_checks = static_cast<int>(s.cross_checks.size());
  return f;
}

void to_json(Json& j, const ImportOutput& i) {
  j = {{"files", Json::array()}};
  for (const ImportedFile& f : i.files) {
    Json x = {{"file", f.file},
              {"outcome", catalogue::ToString(f.outcome)},
              {"import_id", f.import_id},
              {"damper_id", f.damper_id},
              {"damper", f.damper},
              {"settings_added", f.settings_added},
              {"branches_added", f.branches_added},
              {"points_added", f.points_added},
              {"fits_added", f.fits_added},
              {"repairs_applied", f.repairs.size()},
              {"repairs", Json::array()},
              {"notes", f.notes},
              {"cross_checks", f.cross_checks}};
    for (const auto& r : f.repairs)
      x["repairs"].push_back({{"rule", catalogue::ToString(r.rule)}, {"detail", r.detail}});
    if (f.dyno) {
      const DynoImportFigures& d = *f.dyno;
      x["dyno"] = {{"setting", d.setting},
                   {"cycles", d.cycles},
                   {"sample_rate_hz", d.sample_rate_hz},
                   {"peak_speed_mps", d.peak_speed_mps},
                   {"compression_points", d.compression_points},
                   {"rebound_points", d.rebound_points},
                   {"force_reversed", d.force_reversed},
                   {"gas_force_removed_N", d.gas_force_removed_N},
                   {"gas_force_pulls", d.gas_force_pulls}};
    }
    j["files"].push_back(std::move(x));
  }
}

void from_json(const Json& j, ImportOutput& i) {
  i.files.clear();
  for (const Json& x : j.at("files")) {
    ImportedFile f;
    f.file = x.at("file").get<std::string>();
    f.outcome = OutcomeFrom(x.at("outcome").get<std::string>());
    f.import_id = x.at("import_id").get<int64_t>();
    f.damper_id = x.at("damper_id").get<int64_t>();
    f.damper = x.at("damper").get<std::string>();
    f.settings_added = x.at("settings_added").get<int>();
    f.branches_added = x.at("branches_added").get<int>();
    f.points_added = x.at("points_added").get<int>();
    f.fits_added = x.at("fits_added").get<int>();
    for (const Json& r : x.at("repairs"))
      f.repairs.push_back(
          {catalogue::RepairRuleFromString(r.at("rule").get<std::string>()), r.at("detail").get<std::string>()});
    f.notes = x.at("notes").get<std::vector<std::string>>();
    f.cross_checks = x.at("cross_checks").get<int>();
    if (x.contains("dyno")) {
      const Json& d = x.at("dyno");
      f.dyno = DynoImportFigures{d.at("setting").get<std::string>(),
                                 d.at("cycles").get<int>(),
                                 Num(d, "sample_rate_hz"),
                                 Num(d, "peak_speed_mps"),
                                 d.at("compression_points").get<int>(),
                                 d.at("rebound_points").get<int>(),
                                 d.at("force_reversed").get<bool>(),
                                 Num(d, "gas_force_removed_N"),
                                 d.at("gas_force_pulls").get<bool>()};
    }
    i.files.push_back(std::move(f));
  }
}

void WriteText(const ImportOutput& i, const TextOptions&, std::ostream& out) {
  for (const ImportedFile& f : i.files) WriteFile(f, out);
}

}  // namespace dampsel::report
