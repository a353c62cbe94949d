#include "report/db_output.h"

#include <utility>

#include "common/text.h"
#include "report/table.h"

namespace dampsel::report {

void to_json(Json& j, const DbCheckOutput& c) {
  j = {{"db", c.db_path},
       {"integrity", c.check.integrity},
       {"foreign_key_violations", c.check.foreign_key_violations},
       {"text_violations", c.check.text_violations},
       {"schema_version", c.check.schema_version},
       {"latest_schema_version", c.check.latest_schema_version},
       {"ok", c.check.ok()}};
}

void from_json(const Json& j, DbCheckOutput& c) {
  c.db_path = j.at("db").get<std::string>();
  c.check.integrity = j.at("integrity").get<std::string>();
  c.check.foreign_key_violations = j.at("foreign_key_violations").get<std::vector<std::string>>();
  c.check.text_violations = j.at("text_violations").get<std::vector<std::string>>();
  c.check.schema_version = j.at("schema_version").get<int>();
  c.check.latest_schema_version = j.at("latest_schema_version").get<int>();
}

void WriteText(const DbCheckOutput& c, const TextOptions&, std::ostream& out) {
  const catalogue::CheckReport& r = c.check;
  out << "integrity_check: " << r.integrity << "\nforeign_key_check: "
      << (r.foreign_key_violations.empty()
              ? "ok"
              : Counted(static_cast<long long>(r.foreign_key_violations.size()), "violation"))
      << '\n';
  for (const auto& v : r.foreign_key_violations) out << "  " << v << '\n';
  out << "stored text: "
      << (r.text_violations.empty() ? "ok"
                                    : Counted(static_cast<long long>(r.text_violations.size()), "value") +
                                          (r.text_violations.size() == 1 ? " that is not text" : " that are not text"))
      << '\n';
  for (const auto& v : r.text_violations) out << "  " << v << '\n';
  if (!r.text_violations.empty()) {
    out << "  (stored by a dampsel before 2026-12-17, which did not check names: delete the row with\n"
           "  dampsel db delete KIND ID --db FILE --yes, and import it again)\n";
  }
  out << "schema version: " << r.schema_version << " (this dampsel: " << r.latest_schema_version << ")";
  if (r.schema_version > r.latest_schema_version)
    out << ": newer than this dampsel; use the dampsel that wrote it, or a newer one";
  if (r.schema_version < r.latest_schema_version)
    out << ": older; any query of a writable catalogue migrates it (dampsel list --db FILE)";
  out << '\n' << (r.ok() ? "ok" : "not ok") << '\n';
}

DbBuildOutput::DbBuildOutput(std::string manifest, std::string out, const catalogue::BuildReport& r, double ms)
    : manifest_path(std::move(manifest)),
      out_path(std::move(out)),
      dampers(r.dampers),
      settings(r.settings),
      points(r.points),
      files(r.files),
      repairs(r.repairs),
      fits(r.fits),
      cross_checked_branches(static_cast<int>(r.cross_checks.size())),
      elapsed_ms(ms) {}

void to_json(Json& j, const DbBuildOutput& b) {
  j = {{"manifest", b.manifest_path}, {"out", b.out_path},  {"dampers", b.dampers},
       {"settings", b.settings},      {"points", b.points}, {"files", b.files},
       {"repairs", b.repairs},        {"fits", b.fits},     {"cross_checked_branches", b.cross_checked_branches},
       {"elapsed_ms", b.elapsed_ms}};
}

void from_json(const Json& j, DbBuildOutput& b) {
  b.manifest_path = j.at("manifest").get<std::string>();
  b.out_path = j.at("out").get<std::string>();
  b.dampers = j.at("dampers").get<int>();
  b.settings = j.at("settings").get<int>();
  b.points = j.at("points").get<int>();
  b.files = j.at("files").get<int>();
  b.repairs = j.at("repairs").get<int>();
  b.fits = j.at("fits").get<int>();
  b.cross_checked_branches = j.at("cross_checked_branches").get<int>();
  b.elapsed_ms = Num(j, "elapsed_ms");
}

void WriteText(const DbBuildOutput& b, const TextOptions&, std::ostream& out) {
  out << b.out_path << ": " << Counted(b.dampers, "damper") << ", " << Counted(b.settings, "setting") << ", "
      << Counted(b.points, "point") << " from " << Counted(b.files, "file") << "; " << Counted(b.repairs, "repair")
      << " logged; " << Counted(b.fits, "parametric fit") << "; "
      << Counted(b.cross_checked_branches, "cross-checked branch", "cross-checked branches") << " ("
      << ToText(b.elapsed_ms, 3) << " ms)\n";
}

void to_json(Json& j, const DbInitOutput& i) { j = {{"db", i.db_path}, {"from", i.from_path}}; }

void from_json(const Json& j, DbInitOutput& i) {
  i.db_path = j.at("db").get<std::string>();
  i.from_path = j.at("from").get<std::string>();
}

void WriteText(const DbInitOutput& i, const TextOptions&, std::ostream& out) {
  out << "created " << i.db_path << " from " << i.from_path << '\n';
}

void to_json(Json& j, const DbDeleteOutput& d) {
  j = {{"db", d.db_path}, {"deleted", d.deleted}, {"what", d.plan.what}, {"dependants", d.plan.dependants}};
}

void from_json(const Json& j, DbDeleteOutput& d) {
  d.db_path = j.at("db").get<std::string>();
  d.deleted = j.at("deleted").get<bool>();
  d.plan.what = j.at("what").get<std::string>();
  d.plan.dependants = j.at("dependants").get<std::vector<std::string>>();
}

void WriteText(const DbDeleteOutput& d, const TextOptions&, std::ostream& out) {
  out << Wrap((d.deleted ? "Deleted " : "Would delete ") + d.plan.what);
  for (const auto& x : d.plan.dependants) out << "  " << Wrap("with " + x, 118, "    ");
  if (!d.deleted) out << "Nothing deleted: add --yes to delete.\n";
}

}  // namespace dampsel::report
