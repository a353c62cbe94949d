#include "catalogue/catalogue.h"

#include <openssl/evp.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "catalogue/migrations.h"
#include "common/text.h"

namespace dampsel::catalogue {

// SOURCE_DATE_EPOCH (reproducible-builds.org) pins the time for the shipped
// catalogue, so that the same inputs give the same file.
std::string NowUtc() {
  std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"))
    t = static_cast<std::time_t>(std::strtoll(epoch, nullptr, 10));
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

namespace {

constexpr const char* kKinds[] = {
    "digitized_chart", "dyno_measurement", "vehicle_model_table", "manufacturer_qc", "user", "target"};

std::map<std::string, double> AdjustersFromLabel(const DamperInfo& d, const ParsedSetting& s) {
  std::map<std::string, double> out = s.adjusters;
  if (d.label_adjusters.empty() || !out.empty()) return out;
  std::stringstream ss(s.label);
  std::vector<std::string> parts;
  for (std::string part; std::getline(ss, part, '-');) parts.push_back(part);
  // One value per named adjuster, no more: "1-2-3" for LS, HS was taken as LS 1, HS 2 without a word.
  if (parts.size() != d.label_adjusters.size()) {
    std::string names;
    for (const std::string& n : d.label_adjusters) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument("setting label '" + s.label + "' must give " +
                                std::to_string(d.label_adjusters.size()) + " adjuster values separated by '-' (" +
                                names + "), not " + std::to_string(parts.size()));
  }
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::optional<double> v = ParseDouble(parts[i]);  // std::stod took " 3", "nan" and "inf"
    if (!v)
      throw std::invalid_argument("setting label '" + s.label + "': '" + parts[i] + "' is not a value of adjuster " +
                                  d.label_adjusters[i]);
    out[d.label_adjusters[i]] = *v;
  }
  return out;
}

int64_t InsertImportRecord(Database& db, const std::string& path, const std::string& sha256, const std::string& format,
                           const std::string& options, const std::vector<RepairNote>& repairs) {
  db.Prepare(
        "INSERT INTO import_record(file_name, sha256, imported_at, importer_version, format, options) "
        "VALUES (?, ?, ?, ?, ?, ?)")
      .Bind(1, path)
      .Bind(2, sha256)
      .Bind(3, NowUtc())
      .Bind(4, kImporterVersion)
      .Bind(5, format)
      .Bind(6, options)
      .Run();
  const int64_t id = db.LastInsertRowId();
  Statement log = db.Prepare("INSERT INTO repair_log(import_id, seq, rule, detail) VALUES (?, ?, ?, ?)");
  int seq = 0;
  for (const RepairNote& n : repairs) log.Bind(1, id).Bind(2, seq++).Bind(3, ToString(n.rule)).Bind(4, n.detail).Run();
  return id;
}

int64_t InsertImportRecord(Database& db, const ImportRequest& r) {
  return InsertImportRecord(db, r.parsed->path, r.sha256, ToString(r.parsed->format), r.options_text,
                            r.parsed->repairs);
}

// Stores a branch given as magnitudes with the sign convention of the schema.
void InsertBranch(Statement& add_point, int64_t setting, damper::BranchKind kind, const std::vector<double>& speed,
                  const std::vector<double>& force) {
  const double sign = kind == damper::BranchKind::kCompression ? -1.0 : 1.0;
  for (std::size_t i = 0; i < speed.size(); ++i) {
    add_point.Bind(1, setting).Bind(2, damper::ToString(kind)).Bind(3, sign * speed[i]).Bind(4, sign * force[i]).Run();
  }
}

// The parametric fits of a branch just stored (bilinear and digressive, by
// Ceres), as the shipped catalogue has them; a branch of fewer than three
// points is not fitted. Returns the fits stored.
int FitBranchOnImport(Database& db, int64_t setting, damper::BranchKind kind, const std::vector<double>& speed,
                      const std::vector<double>& force) {
  if (speed.size() < 3) return 0;
  int n = 0;
  for (const auto model : {damper::FitModel::kBilinear, damper::FitModel::kDigressive}) {
    StoreFit(db, SettingId{setting}, kind, damper::FitBranch(speed, force, model));
    ++n;
  }
  return n;
}

std::optional<int64_t> ImportWithHash(Database& db, const std::string& sha) {
  Statement s = db.Prepare("SELECT id FROM import_record WHERE sha256 = ?");
  s.Bind(1, sha);
  if (s.Step()) return s.ColumnInt(0);
  return std::nullopt;
}

// The same bytes again (import `id`): nothing to do when this import asks
// for what that one did, its options and its settings ("Acme X / s1"); when
// it asks for something else (another damper or label, another unit), the
// earlier one would silently stand, so it is refused, naming both.
void RequireAsImportedBefore(Database& db, int64_t id, const std::string& path, const std::string& options,
                             const DamperInfo& damper, const std::vector<std::string>& labels) {
  auto setting = [](const DamperInfo& d, const std::string& label) { return d.DisplayName() + " / " + label; };
  std::set<std::string> settings;
  for (const std::string& label : labels) settings.insert(setting(damper, label));
  Statement o = db.Prepare("SELECT options FROM import_record WHERE id = ?");
  o.Bind(1, id);
  const std::string before_options = o.Step() ? o.ColumnText(0) : std::string();
  Statement q = db.Prepare(
      "SELECT s.id, d.make, d.model, d.valving, s.label FROM setting_import i JOIN setting s ON s.id = i.setting_id "
      "JOIN damper d ON d.id = s.damper_id WHERE i.import_id = ?");
  q.Bind(1, id);
  std::set<std::string> before;
  std::string ids;  // of the settings it became
  while (q.Step()) {
    DamperInfo d;
    d.make = q.ColumnText(1), d.model = q.ColumnText(2), d.valving = q.ColumnText(3);
    before.insert(setting(d, q.ColumnText(4)));
    ids += (ids.empty() ? "" : ", ") + std::to_string(q.ColumnInt(0));
  }
  if (before_options == options && (before.empty() || before == settings)) return;
  auto list = [](const std::set<std::string>& items) {
    std::string text;
    for (const std::string& i : items) text += (text.empty() ? "" : ", ") + i;
    return text;
  };
  throw std::invalid_argument(path + ": these bytes were imported before (import #" + std::to_string(id) + ": " +
                              list(before) + "; " + before_options + "), and this import asks for " + list(settings) +
                              "; " + options + ". Nothing was written; to import them this way, first delete " +
                              (ids.empty() ? "what the earlier import became" : "setting " + ids) +
                              " (dampsel db delete setting ID)");
}

DamperId EnsureDamper(Database& db, const DamperInfo& d) {
  if (auto id = FindDamperByName(db, d.make, d.model, d.valving)) return *id;
  db.Prepare(
        "INSERT INTO damper(make, model, valving, adjustable, stroke_m, kind, source_repository, source_commit, "
        "source_path, licence, notes) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .Bind(1, d.make)
      .Bind(2, d.model)
      .Bind(3, d.valving)
      .Bind(4, d.adjustable ? 1 : 0)
      .Bind(5, d.stroke_m)
      .Bind(6, d.kind)
      .Bind(7, d.source_repository)
      .Bind(8, d.source_commit)
      .Bind(9, d.source_path)
      .Bind(10, d.licence)
      .Bind(11, d.notes)
      .Run();
  const DamperId id{db.LastInsertRowId()};
  Statement a = db.Prepare(
      "INSERT INTO adjuster(damper_id, name, unit, meaning, step, softer, ordinal) VALUES (?, ?, ?, ?, ?, ?, ?)");
  int ordinal = 0;
  for (const AdjusterInfo& x : d.adjusters) {
    a.Bind(1, id.value).Bind(2, x.name).Bind(3, x.unit).Bind(4, x.meaning).Bind(5, x.step);
    if (x.softer) {
      a.Bind(6, std::string(damper::ToString(*x.softer)));
    } else {
      a.BindNull(6);
    }
    a.Bind(7, static_cast<int64_t>(ordinal++)).Run();
  }
  return id;
}

ParsedBranch LoadBranch(Database& db, SettingId s, damper::BranchKind kind) {
  // Compression velocities are negative: descending order is rising speed.
  Statement q = db.Prepare(kind == damper::BranchKind::kCompression
                               ? "SELECT -velocity_mps, -force_N FROM curve_point WHERE setting_id = ? AND branch = "
                                 "'compression' ORDER BY velocity_mps DESC"
                               : "SELECT velocity_mps, force_N FROM curve_point WHERE setting_id = ? AND branch = "
                                 "'rebound' ORDER BY velocity_mps");
  q.Bind(1, s.value);
  ParsedBranch b;
  while (q.Step()) {
    b.speed_mps.push_back(q.ColumnDouble(0));
    b.force_N.push_back(q.ColumnDouble(1));
  }
  return b;
}

std::string AdjusterNames(const DamperInfo& d) {
  std::string names;
  for (const AdjusterInfo& a : d.adjusters) names += (names.empty() ? "" : ", ") + a.name;
  return names.empty() ? "none" : names;
}

}  // namespace

void DamperInfo::Validate() const {
  if (make.empty()) throw std::invalid_argument("damper make is required (--make)");
  if (model.empty()) throw std::invalid_argument("damper model is required (--model)");
  RequireName("damper make", make);
  RequireName("damper model", model);
  RequireName("damper valving", valving);
  if (std::none_of(std::begin(kKinds), std::end(kKinds), [&](const char* k) { return kind == k; })) {
    throw std::invalid_argument("damper kind '" + kind +
                                "' is not one of digitized_chart, dyno_measurement, "
                                "vehicle_model_table, manufacturer_qc, user, target");
  }
  if (stroke_m && !(*stroke_m > 0 && std::isfinite(*stroke_m))) throw std::invalid_argument("stroke_m must be > 0");
  for (const AdjusterInfo& a : adjusters) {
    RequireName("adjuster name", a.name);
    RequireName("the unit of adjuster " + a.name, a.unit);
    RequireName("the meaning of adjuster " + a.name, a.meaning);
  }
  if (!adjustable && !adjusters.empty())
    throw std::invalid_argument("damper " + DisplayName() + " declares adjusters (" + AdjusterNames(*this) +
                                ") but is not adjustable");
}

std::string Sha256OfFile(const std::string& path, const std::string& suffix) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open the file");
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("OpenSSL SHA-256 init failed");
  std::array<char, 1 << 16> buf{};
  while (in) {
    in.read(buf.data(), buf.size());
    if (in.gcount() > 0 && EVP_DigestUpdate(ctx.get(), buf.data(), static_cast<std::size_t>(in.gcount())) != 1) {
      throw std::runtime_error("OpenSSL SHA-256 update failed");
    }
  }
  if (!suffix.empty() && EVP_DigestUpdate(ctx.get(), suffix.data(), suffix.size()) != 1)
    throw std::runtime_error("OpenSSL SHA-256 update failed");
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (EVP_DigestFinal_ex(ctx.get(), md, &len) != 1) throw std::runtime_error("OpenSSL SHA-256 final failed");
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < len; ++i) {
    out += hex[md[i] >> 4];
    out += hex[md[i] & 0xF];
  }
  return out;
}

std::string ImportHash(const std::string& path, const std::string& row) {
  return Sha256OfFile(path, row.empty() ? std::string() : "\nrow=" + row);
}

const char* ToString(ImportOutcome o) {
  switch (o) {
    case ImportOutcome::kImported:
      return "imported";
    case ImportOutcome::kAlreadyImported:
      return "already_imported";
    case ImportOutcome::kDryRun:
      return "dry_run";
  }
  return "?";
}

namespace {

CrossCheckRow Compare(const std::string& label, damper::BranchKind kind, const ParsedBranch& other,
                      const damper::Branch& stored) {
  CrossCheckRow row{label, damper::ToString(kind)};
  double sum2 = 0.0;
  const double fmax = *std::max_element(stored.force_N().begin(), stored.force_N().end());
  for (std::size_t i = 0; i < other.speed_mps.size(); ++i) {
    const double v = other.speed_mps[i];
    if (v < stored.speed_mps().front() || v > stored.max_speed_mps()) continue;
    const double fr = stored.At(v).force_N, d = std::abs(other.force_N[i] - fr);
    ++row.points;
    sum2 += d * d;
    row.max_diff_N = std::max(row.max_diff_N, d);
    // Relative differences only where the force is at least 10 % of the
    // branch maximum: near zero a digitizer's pixel is a large percentage.
    if (fr >= 0.1 * fmax) row.max_diff_pct = std::max(row.max_diff_pct, 100.0 * d / fr);
  }
  if (row.points > 0) row.rms_diff_N = std::sqrt(sum2 / row.points);
  return row;
}

// DamperInfo::Validate, its message prefixed with the file being imported.
void ValidateDamperOf(const std::string& path, const DamperInfo& damper) {
  try {
    damper.Validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

// A file that declares its damper's adjusters (dampsel-curves/1) must agree
// with the damper it lands in, and name only those in its settings: the
// declaration would otherwise be dropped without a word.
void RequireDeclaredAdjusters(Database& db, DamperId damper, const ImportRequest& r) {
  if (r.damper.adjusters.empty()) return;
  const DamperInfo stored = FindDamper(db, damper)->info;
  if (stored.adjusters != r.damper.adjusters) {
    throw std::invalid_argument(r.parsed->path + ": damper " + stored.DisplayName() +
                                " is already in the catalogue with other adjusters (" + AdjusterNames(stored) +
                                ") than the file declares (" + AdjusterNames(r.damper) +
                                "); import it under another model, or delete the stored one first (dampsel db "
                                "delete damper " +
                                std::to_string(damper.value) + ")");
  }
  for (const ParsedSetting& s : r.parsed->settings) {
    for (const auto& set : AdjustersFromLabel(r.damper, s)) {
      const std::string& name = set.first;  // (a structured binding cannot be captured before clang 16)
      if (std::none_of(r.damper.adjusters.begin(), r.damper.adjusters.end(),
                       [&](const AdjusterInfo& a) { return a.name == name; })) {
        throw std::invalid_argument(r.parsed->path + ": setting '" + s.label + "' sets adjuster '" + name +
                                    "', which the file's damper does not declare (it declares " +
                                    AdjusterNames(r.damper) + ")");
      }
    }
  }
}

}  // namespace

ImportSummary ImportCurves(Database& db, const ImportRequest& r, bool dry_run) {
  ValidateDamperOf(r.parsed->path, r.damper);
  ImportSummary sum;
  Transaction t(db);
  if (auto existing = ImportWithHash(db, r.sha256)) {
    std::vector<std::string> labels;
    for (const ParsedSetting& s : r.parsed->settings) labels.push_back(s.label);
    RequireAsImportedBefore(db, *existing, r.parsed->path, r.options_text, r.damper, labels);
    sum.outcome = ImportOutcome::kAlreadyImported;
    sum.import_id = *existing;
    return sum;  // rolled back: nothing was written
  }
  sum.import_id = InsertImportRecord(db, r);
  sum.damper = EnsureDamper(db, r.damper);
  RequireDeclaredAdjusters(db, sum.damper, r);
  Statement find = db.Prepare("SELECT id FROM setting WHERE damper_id = ? AND label = ?");
  Statement add_setting = db.Prepare("INSERT INTO setting(damper_id, label, import_id) VALUES (?, ?, ?)");
  Statement add_adj = db.Prepare("INSERT INTO setting_adjuster(setting_id, name, value) VALUES (?, ?, ?)");
  Statement add_point =
      db.Prepare("INSERT INTO curve_point(setting_id, branch, velocity_mps, force_N) VALUES (?, ?, ?, ?)");
  Statement add_check = db.Prepare(
      "INSERT INTO cross_check(setting_id, import_id, source, branch, points, max_diff_N, "
      "max_diff_pct, rms_diff_N) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
  Statement link = db.Prepare("INSERT OR IGNORE INTO setting_import(setting_id, import_id) VALUES (?, ?)");
  for (const ParsedSetting& s : r.parsed->settings) {
    find.Bind(1, sum.damper.value).Bind(2, s.label);
    int64_t sid = 0;
    const bool found = find.Step();
    if (found) sid = find.ColumnInt(0);
    find.Reset();
    if (!found) {
      RequireName(r.parsed->path + ": a setting label", s.label);
      add_setting.Bind(1, sum.damper.value).Bind(2, s.label).Bind(3, sum.import_id).Run();
      sid = db.LastInsertRowId();
      for (const auto& [name, value] : AdjustersFromLabel(r.damper, s)) {
        RequireName(r.parsed->path + ": an adjuster name of setting '" + s.label + "'", name);
        add_adj.Bind(1, sid).Bind(2, name).Bind(3, value).Run();
      }
      ++sum.settings_added;
    }
    for (const auto kind : {damper::BranchKind::kCompression, damper::BranchKind::kRebound}) {
      const ParsedBranch& b = kind == damper::BranchKind::kCompression ? s.compression : s.rebound;
      if (b.empty()) continue;
      const ParsedBranch stored = LoadBranch(db, SettingId{sid}, kind);
      if (!stored.empty()) {
        if (!r.cross_check_duplicates) {
          throw std::invalid_argument(r.parsed->path + ": setting '" + s.label + "' of " + r.damper.make + " " +
                                      r.damper.model + " already has a " + damper::ToString(kind) + " branch");
        }
        const CrossCheckRow row = Compare(s.label, kind, b, damper::Branch(stored.speed_mps, stored.force_N));
        if (row.points == 0) continue;
        add_check.Bind(1, sid)
            .Bind(2, sum.import_id)
            .Bind(3, r.parsed->path + " (" + s.label + ")")
            .Bind(4, row.branch)
            .Bind(5, row.points)
            .Bind(6, row.max_diff_N)
            .Bind(7, row.max_diff_pct)
            .Bind(8, row.rms_diff_N)
            .Run();
        sum.cross_checks.push_back(row);
        link.Bind(1, sid).Bind(2, sum.import_id).Run();
        continue;
      }
      link.Bind(1, sid).Bind(2, sum.import_id).Run();
      InsertBranch(add_point, sid, kind, b.speed_mps, b.force_N);
      sum.fits_added += FitBranchOnImport(db, sid, kind, b.speed_mps, b.force_N);
      sum.points_added += static_cast<int>(b.speed_mps.size());
      ++sum.branches_added;
    }
  }
  if (dry_run) {
    sum.outcome = ImportOutcome::kDryRun;
    return sum;  // the transaction rolls back
  }
  t.Commit();
  return sum;
}

ImportSummary ImportDyno(Database& db, const DynoImportRequest& r, bool dry_run) {
  ValidateDamperOf(r.path, r.damper);
  if (r.setting.empty()) throw std::invalid_argument(r.path + ": the run needs a setting label (--setting)");
  RequireName(r.path + ": the setting label", r.setting);
  const damper::DynoResult& d = r.result;
  if (d.binned_compression.size() < 2 || d.binned_rebound.size() < 2) {
    throw std::invalid_argument(r.path + ": the run gives fewer than two speed bins in a branch");
  }
  ImportSummary sum;
  Transaction t(db);
  if (auto existing = ImportWithHash(db, r.sha256)) {
    RequireAsImportedBefore(db, *existing, r.path, r.options_text, r.damper, {r.setting});
    sum.outcome = ImportOutcome::kAlreadyImported;
    sum.import_id = *existing;
    return sum;
  }
  sum.import_id = InsertImportRecord(db, r.path, r.sha256, "dyno", r.options_text, {});
  sum.damper = EnsureDamper(db, r.damper);
  if (Statement q = db.Prepare("SELECT 1 FROM setting WHERE damper_id = ? AND label = ?");
      q.Bind(1, sum.damper.value).Bind(2, r.setting).Step()) {
    throw std::invalid_argument(r.path + ": damper " + r.damper.make + " " + r.damper.model +
                                " already has a setting '" + r.setting + "'");
  }
  db.Prepare("INSERT INTO setting(damper_id, label, import_id) VALUES (?, ?, ?)")
      .Bind(1, sum.damper.value)
      .Bind(2, r.setting)
      .Bind(3, sum.import_id)
      .Run();
  const int64_t sid = db.LastInsertRowId();
  db.Prepare("INSERT INTO setting_import(setting_id, import_id) VALUES (?, ?)")
      .Bind(1, sid)
      .Bind(2, sum.import_id)
      .Run();
  Statement add_adj = db.Prepare("INSERT INTO setting_adjuster(setting_id, name, value) VALUES (?, ?, ?)");
  for (const auto& [name, value] : r.adjusters) {
    RequireName(r.path + ": an adjuster name", name);
    add_adj.Bind(1, sid).Bind(2, name).Bind(3, value).Run();
  }
  Statement add_point =
      db.Prepare("INSERT INTO curve_point(setting_id, branch, velocity_mps, force_N) VALUES (?, ?, ?, ?)");
  for (const auto kind : {damper::BranchKind::kCompression, damper::BranchKind::kRebound}) {
    const auto& pts = kind == damper::BranchKind::kCompression ? d.binned_compression : d.binned_rebound;
    std::vector<double> v, f;
    for (const auto& p : pts) v.push_back(p.speed_mps), f.push_back(p.force_N);
    InsertBranch(add_point, sid, kind, v, f);
    sum.fits_added += FitBranchOnImport(db, sid, kind, v, f);
    sum.points_added += static_cast<int>(v.size());
    ++sum.branches_added;
  }
  nlohmann::json meta = r.metadata;
  meta["force_reversed"] = d.force_reversed;
  meta["gas_force_pulls"] = d.gas_force_pulls;
  meta["gas_force_removed_N"] = d.gas_force_N;
  meta["half_cycles_trimmed"] = d.half_cycles_trimmed;
  for (const auto& [key, pts] :
       {std::pair{"peak_compression", &d.peak_compression}, std::pair{"peak_rebound", &d.peak_rebound}}) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& p : *pts) a.push_back({p.speed_mps, p.force_N});
    meta[key] = a;
  }
  db.Prepare(
        "INSERT INTO dyno_run(setting_id, import_id, sample_rate_hz, duration_s, cycles, peak_speed_mps, "
        "gas_pressure_psi, "
        "temperature_min_C, temperature_max_C, metadata, loop_displacement_m, loop_velocity_mps, loop_force_N) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .Bind(1, sid)
      .Bind(2, sum.import_id)
      .Bind(3, d.sample_rate_hz)
      .Bind(4, d.duration_s)
      .Bind(5, d.half_cycles_used / 2)
      .Bind(6, d.peak_speed_mps)
      .Bind(7, r.gas_pressure_psi)
      .Bind(8, d.has_temperature ? std::optional<double>(d.temperature_min_C) : std::nullopt)
      .Bind(9, d.has_temperature ? std::optional<double>(d.temperature_max_C) : std::nullopt)
      .Bind(10, meta.dump())
      .BindDoubles(11, d.loop_displacement_m)
      .BindDoubles(12, d.loop_velocity_mps)
      .BindDoubles(13, d.loop_force_N)
      .Run();
  sum.settings_added = 1;
  if (dry_run) {
    sum.outcome = ImportOutcome::kDryRun;
    return sum;
  }
  t.Commit();
  return sum;
}

std::vector<StoredDynoRun> LoadDynoRuns(Database& db, DamperId damper) {
  Statement q = db.Prepare(
      "SELECT s.label, r.sample_rate_hz, r.duration_s, r.cycles, r.peak_speed_mps, r.gas_pressure_psi, "
      "r.temperature_min_C, r.temperature_max_C, r.metadata, r.loop_displacement_m, r.loop_velocity_mps, "
      "r.loop_force_N FROM dyno_run r JOIN setting s ON s.id = r.setting_id "
      "WHERE s.damper_id = ? ORDER BY r.id");
  q.Bind(1, damper.value);
  std::vector<StoredDynoRun> out;
  while (q.Step()) {
    StoredDynoRun r{q.ColumnText(0),   q.ColumnDouble(1),  q.ColumnDouble(2),   static_cast<int>(q.ColumnInt(3)),
                    q.ColumnDouble(4), std::nullopt,       std::nullopt,        std::nullopt,
                    q.ColumnText(8),   q.ColumnDoubles(9), q.ColumnDoubles(10), q.ColumnDoubles(11)};
    if (!q.ColumnIsNull(5)) r.gas_pressure_psi = q.ColumnDouble(5);
    if (!q.ColumnIsNull(6)) r.temperature_min_C = q.ColumnDouble(6);
    if (!q.ColumnIsNull(7)) r.temperature_max_C = q.ColumnDouble(7);
    out.push_back(std::move(r));
  }
  return out;
}

namespace {

constexpr const char* kDamperColumns =
    "d.id, d.make, d.model, d.valving, d.adjustable, d.stroke_m, d.kind, d.source_repository, d.source_commit, "
    "d.source_path, d.licence, d.notes, "
    "(SELECT count(*) FROM setting s WHERE s.damper_id = d.id), "
    "(SELECT count(*) FROM curve_point p JOIN setting s ON s.id = p.setting_id WHERE s.damper_id = d.id)";

DamperRow ReadDamper(Statement& q) {
  DamperRow r;
  r.id.value = q.ColumnInt(0);
  r.info.make = q.ColumnText(1);
  r.info.model = q.ColumnText(2);
  r.info.valving = q.ColumnText(3);
  r.info.adjustable = q.ColumnInt(4) != 0;
  if (!q.ColumnIsNull(5)) r.info.stroke_m = q.ColumnDouble(5);
  r.info.kind = q.ColumnText(6);
  r.info.source_repository = q.ColumnText(7);
  r.info.source_commit = q.ColumnText(8);
  r.info.source_path = q.ColumnText(9);
  r.info.licence = q.ColumnText(10);
  r.info.notes = q.ColumnText(11);
  r.settings = static_cast<int>(q.ColumnInt(12));
  r.points = static_cast<int>(q.ColumnInt(13));
  return r;
}

}  // namespace

std::set<std::string> KindsFromText(const std::string& text, const std::string& option) {
  static const std::map<std::string, std::string> kAliases = {{"measured", "dyno_measurement"},
                                                              {"dyno_measurement", "dyno_measurement"},
                                                              {"digitized", "digitized_chart"},
                                                              {"digitized_chart", "digitized_chart"},
                                                              {"vehicle_model", "vehicle_model_table"},
                                                              {"vehicle_model_table", "vehicle_model_table"},
                                                              {"manufacturer", "manufacturer_qc"},
                                                              {"manufacturer_qc", "manufacturer_qc"},
                                                              {"user", "user"},
                                                              {"target", "target"}};
  std::set<std::string> kinds;
  for (const std::string& name : SplitCsv(text)) {
    const auto it = kAliases.find(name);
    if (it == kAliases.end())
      throw std::invalid_argument(option + ": '" + name +
                                  "' is not a kind (measured, digitized, vehicle_model, manufacturer, user, target)");
    kinds.insert(it->second);
  }
  if (kinds.empty()) throw std::invalid_argument(option + ": no kind given");
  return kinds;
}

std::string ShortKind(const std::string& kind) {
  if (kind == "dyno_measurement") return "measured";
  if (kind == "digitized_chart") return "digitized";
  if (kind == "vehicle_model_table") return "vehicle_model";
  if (kind == "manufacturer_qc") return "manufacturer";
  return kind;
}

std::vector<DamperRow> ListDampers(Database& db, const ListFilter& f) {
  std::string sql = std::string("SELECT ") + kDamperColumns + " FROM damper d WHERE 1";
  if (f.adjustable_only) sql += " AND d.adjustable = 1";
  sql += " ORDER BY d.id";
  Statement q = db.Prepare(sql);
  // The make as a person types it: case and diacritics do not matter.
  const std::string make = f.make ? FoldForMatching(*f.make) : "";
  std::vector<DamperRow> out;
  while (q.Step()) {
    DamperRow r = ReadDamper(q);
    if ((!f.make || FoldForMatching(r.info.make) == make) && (f.kinds.empty() || f.kinds.count(r.info.kind) > 0))
      out.push_back(std::move(r));
  }
  return out;
}

std::optional<DamperRow> FindDamper(Database& db, DamperId id) {
  Statement q = db.Prepare(std::string("SELECT ") + kDamperColumns + " FROM damper d WHERE d.id = ?");
  q.Bind(1, id.value);
  if (!q.Step()) return std::nullopt;
  DamperRow r = ReadDamper(q);
  Statement a =
      db.Prepare("SELECT name, unit, meaning, step, softer FROM adjuster WHERE damper_id = ? ORDER BY ordinal, name");
  a.Bind(1, id.value);
  while (a.Step()) {
    AdjusterInfo x{a.ColumnText(0), a.ColumnText(1), a.ColumnText(2), std::nullopt, std::nullopt};
    if (!a.ColumnIsNull(3)) x.step = a.ColumnDouble(3);
    if (!a.ColumnIsNull(4)) x.softer = damper::SofterFromString(a.ColumnText(4));
    r.info.adjusters.push_back(std::move(x));
  }
  return r;
}

std::optional<DamperId> FindDamperByName(Database& db, const std::string& make, const std::string& model,
                                         const std::string& valving) {
  Statement q = db.Prepare("SELECT id FROM damper WHERE make = ? AND model = ? AND valving = ?");
  q.Bind(1, make).Bind(2, model).Bind(3, valving);
  if (q.Step()) return DamperId{q.ColumnInt(0)};
  return std::nullopt;
}

damper::Curve SettingRow::ToCurve() const {
  if (!complete())
    throw std::invalid_argument("setting '" + label + "' lacks a " + (compression.empty() ? "compression" : "rebound") +
                                " branch");
  return {damper::Branch(compression.speed_mps, compression.force_N),
          damper::Branch(rebound.speed_mps, rebound.force_N)};
}

std::vector<SettingRow> LoadSettings(Database& db, DamperId damper) {
  Statement q = db.Prepare(
      "SELECT s.id, s.label, coalesce(i.file_name, '') FROM setting s "
      "LEFT JOIN import_record i ON i.id = s.import_id WHERE s.damper_id = ? ORDER BY s.id");
  q.Bind(1, damper.value);
  std::vector<SettingRow> out;
  while (q.Step()) out.push_back({SettingId{q.ColumnInt(0)}, q.ColumnText(1), {}, {}, {}, q.ColumnText(2)});
  std::map<int64_t, SettingRow*> by_id;
  for (SettingRow& s : out) by_id[s.id.value] = &s;
  Statement a = db.Prepare(
      "SELECT a.setting_id, a.name, a.value FROM setting_adjuster a JOIN setting s ON s.id = a.setting_id "
      "WHERE s.damper_id = ?");
  a.Bind(1, damper.value);
  while (a.Step()) by_id.at(a.ColumnInt(0))->adjusters[a.ColumnText(1)] = a.ColumnDouble(2);
  // All points in one pass over the primary key (setting, branch, velocity).
  // IN (subquery) lets SQLite walk the primary key in order (a JOIN here
  // makes it sort the rows in a temporary B-tree).
  Statement p = db.Prepare(
      "SELECT setting_id, branch = 'compression', velocity_mps, force_N FROM curve_point "
      "WHERE setting_id IN (SELECT id FROM setting WHERE damper_id = ?) "
      "ORDER BY setting_id, branch, velocity_mps");
  p.Bind(1, damper.value);
  while (p.Step()) {
    SettingRow& s = *by_id.at(p.ColumnInt(0));
    ParsedBranch& b = p.ColumnInt(1) != 0 ? s.compression : s.rebound;
    b.speed_mps.push_back(std::abs(p.ColumnDouble(2)));
    b.force_N.push_back(std::abs(p.ColumnDouble(3)));
  }
  for (SettingRow& s : out) {  // compression arrived from the fastest point down
    std::reverse(s.compression.speed_mps.begin(), s.compression.speed_mps.end());
    std::reverse(s.compression.force_N.begin(), s.compression.force_N.end());
  }
  return out;
}

void StoreFit(Database& db, SettingId setting, damper::BranchKind branch, const damper::FitSummary& fit) {
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [name, value] : fit.parameters) params[name] = value;
  db.Prepare(
        "INSERT OR REPLACE INTO curve_fit(setting_id, branch, model, parameters, rms_residual_N, termination) "
        "VALUES (?, ?, ?, ?, ?, ?)")
      .Bind(1, setting.value)
      .Bind(2, damper::ToString(branch))
      .Bind(3, damper::ToString(fit.model))
      .Bind(4, params.dump())
      .Bind(5, fit.rms_residual_N)
      .Bind(6, damper::ToString(fit.termination))
      .Run();
}

std::vector<StoredFit> LoadFits(Database& db, DamperId damper) {
  Statement q = db.Prepare(
      "SELECT s.label, f.branch, f.model, f.parameters, f.rms_residual_N, f.termination "
      "FROM curve_fit f JOIN setting s ON s.id = f.setting_id WHERE s.damper_id = ? "
      "ORDER BY s.id, f.branch, f.model");
  q.Bind(1, damper.value);
  std::vector<StoredFit> out;
  while (q.Step())
    out.push_back(
        {q.ColumnText(0), q.ColumnText(1), q.ColumnText(2), q.ColumnText(3), q.ColumnDouble(4), q.ColumnText(5)});
  return out;
}

std::vector<damper::MeasuredSetting> MeasuredSettings(Database& db, DamperId damper) {
  return MeasuredSettings(LoadSettings(db, damper));
}

std::vector<damper::MeasuredSetting> MeasuredSettings(const std::vector<SettingRow>& settings) {
  std::vector<damper::MeasuredSetting> out;
  for (const SettingRow& s : settings) {
    if (s.complete()) out.push_back({s.label, s.adjusters, s.ToCurve()});
  }
  return out;
}

std::vector<damper::AdjusterSpec> DamperInfo::AdjusterSpecs() const {
  std::vector<damper::AdjusterSpec> out;
  out.reserve(adjusters.size());
  for (const AdjusterInfo& a : adjusters) out.push_back({a.name, a.unit, a.step, a.softer});
  return out;
}

std::optional<damper::AdjustableDamper> LoadAdjustable(const DamperInfo& info,
                                                       const std::vector<damper::MeasuredSetting>& settings,
                                                       std::string* why_not) {
  auto no = [why_not](const std::string& why) {
    if (why_not) *why_not = why;
    return std::nullopt;
  };
  if (!info.adjustable) return no("it is not adjustable");
  if (settings.size() < 2)
    return no(Counted(static_cast<long long>(settings.size()), "complete setting") + ", no sweep");
  try {
    return damper::AdjustableDamper(settings, info.AdjusterSpecs());
  } catch (const std::invalid_argument& e) {  // the settings do not form sweeps: they are used one by one
    const std::string what = e.what(), prefix = "adjustable damper: ";
    return no(what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
  }
}

std::vector<damper::CatalogueDamper> LoadCandidates(Database& db, const ListFilter& filter) {
  std::vector<damper::CatalogueDamper> out;
  for (const DamperRow& d : ListDampers(db, filter)) {
    const std::vector<SettingRow> settings = LoadSettings(db, d.id);
    damper::CatalogueDamper c{d.id, d.info.DisplayName(), MeasuredSettings(settings), std::nullopt, {}, {}, {}};
    for (const SettingRow& s : settings) {
      if (!s.complete())
        c.incomplete.emplace_back(
            s.label, s.compression.empty() ? damper::BranchKind::kCompression : damper::BranchKind::kRebound);
    }
    if (d.info.adjustable) {
      const DamperInfo info = FindDamper(db, d.id)->info;  // the list leaves the adjusters out
      c.adjusters = info.AdjusterSpecs();
      c.adjustable = LoadAdjustable(info, c.measured, &c.no_adjuster_model);
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<std::string> OneBranchSettings(const std::vector<damper::CatalogueDamper>& dampers) {
  std::vector<std::string> out;
  for (const damper::CatalogueDamper& d : dampers) {
    for (const auto& [label, missing] : d.incomplete) {
      out.push_back(d.name + " (" + std::to_string(d.id.value) + ") setting '" + label + "': no " +
                    damper::ToString(missing) + " branch");
    }
  }
  return out;
}

std::vector<std::string> WithoutAdjusterModel(const std::vector<damper::CatalogueDamper>& dampers) {
  std::vector<std::string> out;
  for (const damper::CatalogueDamper& d : dampers) {
    if (!d.no_adjuster_model.empty() && !d.measured.empty())
      out.push_back(d.name + " (" + std::to_string(d.id.value) + "): " + d.no_adjuster_model);
  }
  return out;
}

std::vector<StoredCrossCheck> LoadCrossChecks(Database& db, DamperId damper) {
  Statement q = db.Prepare(
      "SELECT s.label, c.source, c.branch, c.points, c.max_diff_N, c.max_diff_pct, c.rms_diff_N "
      "FROM cross_check c JOIN setting s ON s.id = c.setting_id WHERE s.damper_id = ? ORDER BY c.id");
  q.Bind(1, damper.value);
  std::vector<StoredCrossCheck> out;
  while (q.Step()) {
    out.push_back({q.ColumnText(0), q.ColumnText(1), q.ColumnText(2), static_cast<int>(q.ColumnInt(3)),
                   q.ColumnDouble(4), q.ColumnDouble(5), q.ColumnDouble(6)});
  }
  return out;
}

std::vector<RepairLogRow> LoadRepairs(Database& db, DamperId damper) {
  Statement q = db.Prepare(
      "SELECT i.file_name, r.rule, r.detail FROM repair_log r JOIN import_record i ON i.id = r.import_id "
      "WHERE i.id IN (SELECT import_id FROM setting WHERE damper_id = ?1 "
      "UNION SELECT c.import_id FROM cross_check c JOIN setting s ON s.id = c.setting_id WHERE s.damper_id = ?1) "
      "ORDER BY r.import_id, r.seq");
  q.Bind(1, damper.value);
  std::vector<RepairLogRow> out;
  while (q.Step()) out.push_back({q.ColumnText(0), q.ColumnText(1), q.ColumnText(2)});
  return out;
}

int64_t StoreRankRun(Database& db, const std::string& version, const std::string& inputs, const std::string& results) {
  Transaction t(db);
  db.Prepare("INSERT INTO rank_run(created_at, dampsel_version, inputs, results) VALUES (?, ?, ?, ?)")
      .Bind(1, NowUtc())
      .Bind(2, version)
      .Bind(3, inputs)
      .Bind(4, results)
      .Run();
  const int64_t id = db.LastInsertRowId();
  t.Commit();
  return id;
}

std::vector<StoredRankRun> ListRankRuns(Database& db) {
  Statement q = db.Prepare("SELECT id, created_at, dampsel_version FROM rank_run ORDER BY id");
  std::vector<StoredRankRun> out;
  while (q.Step()) out.push_back({q.ColumnInt(0), q.ColumnText(1), q.ColumnText(2), "", ""});
  return out;
}

DeleteKind DeleteKindFromString(const std::string& s) {
  if (s == "damper") return DeleteKind::kDamper;
  if (s == "setting") return DeleteKind::kSetting;
  if (s == "rig-run") return DeleteKind::kRigRun;
  if (s == "rank-run") return DeleteKind::kRankRun;
  throw std::invalid_argument("db delete: '" + s + "' is not damper, setting, rig-run or rank-run");
}

namespace {

int64_t Count(Database& db, const std::string& sql, int64_t id) {
  Statement st = db.Prepare(sql);
  st.Bind(1, id);
  return st.Step() ? st.ColumnInt(0) : 0;
}

// The settings a delete removes, as a WHERE clause on setting with one parameter.
std::string SettingsOf(DeleteKind kind) { return kind == DeleteKind::kDamper ? "damper_id = ?1" : "id = ?1"; }

// Import records that only the deleted settings reference (each import that
// created, completed or cross-checked one; schema 7): freed with them.
std::string FreedImports(DeleteKind kind) {
  const std::string deleted = "(SELECT id FROM setting WHERE " + SettingsOf(kind) + ")";
  return "SELECT id, file_name FROM import_record WHERE id IN (SELECT import_id FROM setting_import WHERE setting_id "
         "IN " +
         deleted + ") AND id NOT IN (SELECT import_id FROM setting_import WHERE setting_id NOT IN " + deleted + ")";
}

}  // namespace

DeletePlan PlanDelete(Database& db, DeleteKind kind, int64_t id) {
  DeletePlan p;
  // "1 curve point", "562 curve points": the noun is given in the singular.
  auto counted = [&](const std::string& sql, const std::string& noun) {
    const int64_t n = Count(db, sql, id);
    if (n > 0) p.dependants.push_back(Counted(n, noun));
  };
  switch (kind) {
    case DeleteKind::kDamper:
    case DeleteKind::kSetting: {
      Statement st = db.Prepare(kind == DeleteKind::kDamper
                                    ? "SELECT make || ' ' || model || CASE valving WHEN '' THEN '' ELSE ' ' || valving "
                                      "END FROM damper WHERE id = ?"
                                    : "SELECT d.make || ' ' || d.model || ', setting ' || s.label FROM setting s JOIN "
                                      "damper d ON d.id = s.damper_id WHERE s.id = ?");
      st.Bind(1, id);
      if (!st.Step()) {
        throw std::invalid_argument("db delete: no " + std::string(kind == DeleteKind::kDamper ? "damper" : "setting") +
                                    " with id " + std::to_string(id) +
                                    (kind == DeleteKind::kDamper ? " (see dampsel list)" : " (see dampsel show)"));
      }
      p.what = std::string(kind == DeleteKind::kDamper ? "damper " : "setting ") + std::to_string(id) + " (" +
               st.ColumnText(0) + ")";
      const std::string in = "(SELECT id FROM setting WHERE " + SettingsOf(kind) + ")";
      if (kind == DeleteKind::kDamper) counted("SELECT COUNT(*) FROM setting WHERE " + SettingsOf(kind), "setting");
      counted("SELECT COUNT(*) FROM curve_point WHERE setting_id IN " + in, "curve point");
      counted("SELECT COUNT(*) FROM curve_fit WHERE setting_id IN " + in, "parametric fit");
      counted("SELECT COUNT(*) FROM dyno_run WHERE setting_id IN " + in, "dyno run");
      counted("SELECT COUNT(*) FROM cross_check WHERE setting_id IN " + in, "cross-check");
      Statement imports = db.Prepare(FreedImports(kind));
      imports.Bind(1, id);
      std::string files;
      int n = 0;
      for (; imports.Step(); ++n) files += (files.empty() ? "" : ", ") + imports.ColumnText(1);
      if (n > 0) p.dependants.push_back(Counted(n, "import record") + " (" + files + "; importable again)");
      break;
    }
    case DeleteKind::kRigRun:
    case DeleteKind::kRankRun: {
      const bool rig = kind == DeleteKind::kRigRun;
      const std::string noun = rig ? "rig run" : "rank run";
      Statement st =
          db.Prepare(rig ? "SELECT name FROM rig_run WHERE id = ?" : "SELECT created_at FROM rank_run WHERE id = ?");
      st.Bind(1, id);
      if (!st.Step())
        throw std::invalid_argument("db delete: no " + noun + " with id " + std::to_string(id) + " (see dampsel runs)");
      p.what =
          noun + " " + std::to_string(id) + (rig ? " ('" + st.ColumnText(0) + "')" : " (" + st.ColumnText(0) + ")");
      if (rig) {
        counted("SELECT COUNT(*) FROM rig_channel WHERE run_id = ?", "channel");
        counted("SELECT COUNT(*) FROM rig_fit WHERE run_id = ?", "fit");
      }
      break;
    }
  }
  return p;
}

DeletePlan Delete(Database& db, DeleteKind kind, int64_t id) {
  Transaction t(db);
  DeletePlan p = PlanDelete(db, kind, id);
  auto run = [&db, id](const std::string& sql) { db.Prepare(sql).Bind(1, id).Run(); };
  switch (kind) {
    case DeleteKind::kDamper:
    case DeleteKind::kSetting: {
      std::vector<int64_t> freed;
      Statement imports = db.Prepare(FreedImports(kind));
      imports.Bind(1, id);
      while (imports.Step()) freed.push_back(imports.ColumnInt(0));
      run("DELETE FROM setting WHERE " + SettingsOf(kind));  // cascades to points, fits, dyno runs, cross-checks
      if (kind == DeleteKind::kDamper) run("DELETE FROM damper WHERE id = ?");
      for (const int64_t i : freed) db.Prepare("DELETE FROM import_record WHERE id = ?").Bind(1, i).Run();
      break;
    }
    case DeleteKind::kRigRun:
      run("DELETE FROM rig_run WHERE id = ?");
      break;
    case DeleteKind::kRankRun:
      run("DELETE FROM rank_run WHERE id = ?");
      break;
  }
  t.Commit();
  return p;
}

std::optional<StoredRankRun> LoadRankRun(Database& db, int64_t id) {
  Statement q = db.Prepare("SELECT id, created_at, dampsel_version, inputs, results FROM rank_run WHERE id = ?");
  q.Bind(1, id);
  if (!q.Step()) return std::nullopt;
  return StoredRankRun{q.ColumnInt(0), q.ColumnText(1), q.ColumnText(2), q.ColumnText(3), q.ColumnText(4)};
}

namespace {

// Every TEXT column of every table, each row named by its integer key
// columns: a value that is not UTF-8 text (a line feed is text), and a name
// or a label (RequireName at import) with any control character.
std::vector<std::string> StoredTextViolations(Database& db) {
  static const std::set<std::pair<std::string, std::string>> kNames = {
      {"damper", "make"},   {"damper", "model"},  {"damper", "valving"},
      {"setting", "label"}, {"adjuster", "name"}, {"setting_adjuster", "name"}};
  std::vector<std::string> found;
  Statement tables =
      db.Prepare("SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY name");
  while (tables.Step()) {
    const std::string table = tables.ColumnText(0);
    std::vector<std::string> keys, texts;
    Statement columns = db.Prepare("SELECT name, type, pk FROM pragma_table_info(?) ORDER BY cid");
    columns.Bind(1, table);
    while (columns.Step()) {
      const std::string type = columns.ColumnText(1);
      if (type == "TEXT") texts.push_back(columns.ColumnText(0));
      if (type == "INTEGER" && columns.ColumnInt(2) > 0) keys.push_back(columns.ColumnText(0));
    }
    if (texts.empty()) continue;
    std::string select;
    for (const std::string& c : keys) select += "\"" + c + "\", ";
    for (const std::string& c : texts) select += "\"" + c + "\", ";
    select.resize(select.size() - 2);
    Statement rows = db.Prepare("SELECT " + select + " FROM \"" + table + "\"");
    while (rows.Step()) {
      for (std::size_t t = 0; t < texts.size(); ++t) {
        const int column = static_cast<int>(keys.size() + t);
        if (rows.ColumnIsNull(column)) continue;
        const std::string value = rows.ColumnText(column);
        const bool name = kNames.count({table, texts[t]}) > 0;
        const std::size_t at = name ? FirstNonNameByte(value) : FirstNonTextByteOfLines(value);
        if (at == 0) continue;
        std::string where = table;
        for (std::size_t k = 0; k < keys.size(); ++k)
          where += (k == 0 ? " " : ",") + keys[k] + "=" + std::to_string(rows.ColumnInt(static_cast<int>(k)));
        found.push_back(where + ", " + texts[t] + ": " + DescribeNonTextByte(value, at));
      }
    }
  }
  return found;
}

}  // namespace

CheckReport CheckDatabase(Database& db) {
  CheckReport r;
  Statement ic = db.Prepare("PRAGMA integrity_check");
  while (ic.Step()) r.integrity += (r.integrity.empty() ? "" : "; ") + ic.ColumnText(0);
  Statement fk = db.Prepare("PRAGMA foreign_key_check");
  while (fk.Step())
    r.foreign_key_violations.push_back(fk.ColumnText(0) + " row " + std::to_string(fk.ColumnInt(1)) + " → " +
                                       fk.ColumnText(2));
  r.text_violations = StoredTextViolations(db);
  r.schema_version = db.UserVersion();
  r.latest_schema_version = static_cast<int>(Migrations().size());
  return r;
}

}  // namespace dampsel::catalogue
