// Catalogue operations on top of Database: importing parsed curve files (one
// transaction per file; a failure leaves the database unchanged), recording
// cross-checks between independent digitizations, and the queries behind
// `list`, `show` and `db check`.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "catalogue/curve_file.h"
#include "catalogue/database.h"
#include "common/ids.h"
#include "damper/adjustable.h"
#include "damper/curve.h"
#include "damper/dyno.h"
#include "damper/fit.h"

namespace dampsel::catalogue {

inline constexpr const char* kImporterVersion = "dampsel-import/1";

using dampsel::DamperId;
using dampsel::SettingId;

struct DamperInfo {
  std::string make, model, valving;
  bool adjustable = false;
  std::optional<double> stroke_m;
  /// digitized_chart | dyno_measurement | vehicle_model_table | manufacturer_qc | user | target (a specified
  /// curve: the ideal damper of a ranking, rank --spec)
  std::string kind = "user";
  std::string source_repository, source_commit, source_path, licence, notes;
  std::vector<AdjusterInfo> adjusters;
  /// Names of the adjusters encoded in a setting label "a-b-…" (e.g. LS, HS
  /// for Öhlins "0-4.3"); empty: labels carry no adjuster values.
  std::vector<std::string> label_adjusters;
  /// Throws std::invalid_argument naming a missing or bad field.
  void Validate() const;
  /// "make model valving" (valving left out when empty).
  std::string DisplayName() const { return make + " " + model + (valving.empty() ? std::string() : " " + valving); }
  /// The adjusters as the damper model wants them, in the manufacturer's order.
  std::vector<damper::AdjusterSpec> AdjusterSpecs() const;
};

/// Now in UTC, ISO 8601; SOURCE_DATE_EPOCH pins it (reproducible builds).
std::string NowUtc();

/// SHA-256 of a file's bytes, lowercase hex (OpenSSL).
/// `suffix` is hashed after the file's bytes: an import of one row of a
/// table file (chrono-models-csv) hashes "\nrow=ID" after it, so that each
/// row is its own import and imports once.
std::string Sha256OfFile(const std::string& path, const std::string& suffix = "");
/// What an import of `path` is known by: Sha256OfFile, with the row of a
/// table file when one is chosen (empty: the whole file).
std::string ImportHash(const std::string& path, const std::string& row);

struct ImportRequest {
  const ParsedCurveFile* parsed = nullptr;
  std::string sha256;
  std::string options_text;  // what the import was told (units, repairs)
  DamperInfo damper;
  /// A branch the damper already has: false → error; true → keep the stored
  /// curve and record this file as an independent digitization of it.
  bool cross_check_duplicates = false;
};

/// One branch of a second digitization against the stored curve: the
/// differences at the second source's points inside the stored speed range.
struct CrossCheckRow {
  std::string setting, branch;
  int points = 0;
  double max_diff_N = 0, max_diff_pct = 0, rms_diff_N = 0;
};

enum class ImportOutcome { kImported, kAlreadyImported, kDryRun };
const char* ToString(ImportOutcome o);
struct ImportSummary {
  ImportOutcome outcome = ImportOutcome::kImported;
  int64_t import_id = 0;
  DamperId damper;
  int settings_added = 0, branches_added = 0, points_added = 0;
  int fits_added = 0;  // parametric fits of the new branches (bilinear and digressive, Ceres)
  std::vector<CrossCheckRow> cross_checks;
};

/// Imports every setting of the file into the damper (created if new), in
/// one transaction: on any error nothing is written. A file that gives only
/// one branch of a setting completes an existing setting that lacks it. The
/// same bytes (sha256) are never imported twice. With dry_run, everything is
/// checked and then rolled back.
ImportSummary ImportCurves(Database& db, const ImportRequest& request, bool dry_run = false);

/// A dyno run processed into a curve (damper/dyno.h), stored as one setting
/// with the binned curve as its points and a dyno_run record.
struct DynoImportRequest {
  std::string path, sha256, options_text;
  damper::DynoResult result;
  DamperInfo damper;
  std::string setting;
  std::map<std::string, double> adjusters;
  std::optional<double> gas_pressure_psi;
  nlohmann::json metadata;         // file-name fields, filter, columns
  std::vector<std::string> notes;  // the file's, for the user (DynoFile::notes)
};
ImportSummary ImportDyno(Database& db, const DynoImportRequest& request, bool dry_run = false);

struct StoredDynoRun {
  std::string setting;
  double sample_rate_hz, duration_s;
  int cycles;
  double peak_speed_mps;
  std::optional<double> gas_pressure_psi, temperature_min_C, temperature_max_C;
  std::string metadata;
  /// DynoResult's loops; empty for runs imported before schema 6.
  std::vector<double> loop_displacement_m, loop_velocity_mps, loop_force_N;
};
std::vector<StoredDynoRun> LoadDynoRuns(Database& db, DamperId damper);

struct DamperRow {
  DamperId id;
  DamperInfo info;
  int settings = 0;
  int points = 0;
};
struct ListFilter {
  std::optional<std::string> make;
  bool adjustable_only = false;
  std::set<std::string> kinds;  // DamperInfo::kind values; empty: every kind
};

/// "measured,digitized" as kinds: measured (dyno_measurement), digitized
/// (digitized_chart), vehicle_model (vehicle_model_table), manufacturer
/// (manufacturer_qc), user, or the stored names themselves. Throws
/// std::invalid_argument naming `option` and the kinds for anything else.
std::set<std::string> KindsFromText(const std::string& text, const std::string& option);
/// The short name of a stored kind, as --kind takes it ("measured" for dyno_measurement).
std::string ShortKind(const std::string& kind);
std::vector<DamperRow> ListDampers(Database& db, const ListFilter& filter = {});
std::optional<DamperRow> FindDamper(Database& db, DamperId id);
std::optional<DamperId> FindDamperByName(Database& db, const std::string& make, const std::string& model,
                                         const std::string& valving);

struct SettingRow {
  SettingId id;
  std::string label;
  std::map<std::string, double> adjusters;
  ParsedBranch compression, rebound;  // magnitudes, SI
  std::string source_file;            // the import it came from
  bool complete() const { return !compression.empty() && !rebound.empty(); }
  /// Throws std::invalid_argument unless both branches exist.
  damper::Curve ToCurve() const;
};
std::vector<SettingRow> LoadSettings(Database& db, DamperId damper);

/// Stores (replacing) a parametric fit of one branch.
void StoreFit(Database& db, SettingId setting, damper::BranchKind branch, const damper::FitSummary& fit);
struct StoredFit {
  std::string setting, branch, model, parameters;
  double rms_residual_N;
  std::string termination;
};
std::vector<StoredFit> LoadFits(Database& db, DamperId damper);

/// The complete settings of a damper as curves with their adjuster values.
std::vector<damper::MeasuredSetting> MeasuredSettings(Database& db, DamperId damper);
std::vector<damper::MeasuredSetting> MeasuredSettings(const std::vector<SettingRow>& settings);

/// The continuous adjuster model of an adjustable damper whose settings form
/// one sweep per adjuster (damper/adjustable.h), with the catalogue's steps
/// and softer directions; nullopt when the damper is not adjustable or its
/// settings do not form sweeps (dyno runs at scattered adjuster values),
/// and then `why_not`, if given, says why.
std::optional<damper::AdjustableDamper> LoadAdjustable(const DamperInfo& info,
                                                       const std::vector<damper::MeasuredSetting>& settings,
                                                       std::string* why_not = nullptr);

/// Every damper the filter passes, loaded for the ranking and the rig match
/// (damper::CatalogueDamper): its complete settings and, when they form
/// sweeps, the adjustable model. Empty when nothing passes.
std::vector<damper::CatalogueDamper> LoadCandidates(Database& db, const ListFilter& filter = {});
/// The dampers' settings with one branch only (CatalogueDamper::incomplete),
/// which rank and match leave out: "NAME (ID) setting 'S': no rebound branch".
std::vector<std::string> OneBranchSettings(const std::vector<damper::CatalogueDamper>& dampers);
/// The adjustable dampers whose settings form no adjuster model
/// (CatalogueDamper::no_adjuster_model), used one by one: "NAME (ID): why".
std::vector<std::string> WithoutAdjusterModel(const std::vector<damper::CatalogueDamper>& dampers);

struct StoredCrossCheck {
  std::string setting, source, branch;
  int points;
  double max_diff_N, max_diff_pct, rms_diff_N;
};
std::vector<StoredCrossCheck> LoadCrossChecks(Database& db, DamperId damper);

struct RepairLogRow {
  std::string file_name, rule, detail;
};
std::vector<RepairLogRow> LoadRepairs(Database& db, DamperId damper);

/// Rank runs (schema version 3): stored in one transaction.
int64_t StoreRankRun(Database& db, const std::string& dampsel_version, const std::string& inputs_json,
                     const std::string& results_json);
struct StoredRankRun {
  int64_t id;
  std::string created_at, dampsel_version, inputs, results;
};
std::vector<StoredRankRun> ListRankRuns(Database& db);  // without inputs and results
std::optional<StoredRankRun> LoadRankRun(Database& db, int64_t id);

/// What `db delete` removes: a damper (its settings, curves, fits, dyno runs
/// and cross-checks; and the import records of its settings, so that the
/// files can be imported again), one setting (likewise), a rig run (its
/// channels and fits) or a rank run.
enum class DeleteKind { kDamper, kSetting, kRigRun, kRankRun };
/// "damper" | "setting" | "rig-run" | "rank-run"; throws std::invalid_argument.
DeleteKind DeleteKindFromString(const std::string& s);
struct DeletePlan {
  std::string what;                     // "damper 4 (Öhlins TTX25 …)"
  std::vector<std::string> dependants;  // "11 settings", "6105 curve points", "2 import records (files: …)"
};
/// What Delete would remove, read-only. Throws std::invalid_argument when
/// there is no such row.
DeletePlan PlanDelete(Database& db, DeleteKind kind, int64_t id);
/// Removes it and its dependants in one transaction (nothing on failure).
DeletePlan Delete(Database& db, DeleteKind kind, int64_t id);

/// PRAGMA integrity_check and foreign_key_check, the schema version, and
/// every stored text value.
struct CheckReport {
  std::string integrity;  // "ok" when sound
  std::vector<std::string> foreign_key_violations;
  /// "damper id=3, make: byte 2 (0xFF) is not UTF-8": a TEXT value that is
  /// not UTF-8 text (FirstNonTextByte; a name or label, which a table prints
  /// on one line, also without a tab, CR or line feed). Imports refuse such
  /// names since 2026-12-17; one stored before garbles the tables and stops
  /// every JSON output that carries it.
  std::vector<std::string> text_violations;
  int schema_version = 0;
  int latest_schema_version = 0;
  bool ok() const {
    return integrity == "ok" && foreign_key_violations.empty() && text_violations.empty() &&
           schema_version == latest_schema_version;
  }
};
CheckReport CheckDatabase(Database& db);

}  // namespace dampsel::catalogue
