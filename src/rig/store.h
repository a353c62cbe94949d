// Rig runs in the catalogue (schema v4, schemas/rig-records.md): a record's
// channels stored atomically, read back, and the fits made on them. It lives
// in rig/ and talks to SQLite only through catalogue::Database, so the
// catalogue knows nothing of rig records.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "catalogue/database.h"
#include "rig/record.h"

namespace dampsel::rig {

struct RigRunInfo {
  int64_t id = 0;
  std::string name, source_path, sha256, imported_at;
  double sample_rate_hz = 0.0;
  int64_t samples = 0;
  std::string metadata_json;
};

/// Stores the run, its metadata and every channel in one transaction.
/// Throws std::invalid_argument for a name that is blank, padded or all
/// digits (fit and match would read it as an id), or if the name or the file's SHA-256 is
/// already in the catalogue (naming the run it is), leaving it unchanged.
/// With dry_run, every write is made and rolled back: the catalogue is left
/// unchanged, and the id is the one the run would get.
int64_t ImportRigRun(catalogue::Database& db, const RigRecord& record, const std::string& name,
                     const std::string& source_path, const std::string& sha256, bool dry_run = false);

std::vector<RigRunInfo> ListRigRuns(catalogue::Database& db);
/// By id ("3": all digits) or by name. Throws std::invalid_argument when
/// the digits are one run's id and another's name (a name that an earlier
/// dampsel let be all digits; ImportRigRun now refuses one).
std::optional<RigRunInfo> FindRigRun(catalogue::Database& db, const std::string& id_or_name);
/// The record as imported (metadata, channels, extra columns).
RigRecord LoadRigRecord(catalogue::Database& db, const RigRunInfo& run);

/// How many fits are stored for the run.
int64_t CountRigFits(catalogue::Database& db, int64_t run_id);

int64_t StoreRigFit(catalogue::Database& db, int64_t run_id, const std::string& model, const std::string& result_json);

struct StoredRigFit {
  int64_t id = 0;
  std::string model;  // "linear" | "asymmetric" | "bilinear"
};
/// The run's latest fit that `dampsel fit` stored as usable, if any.
std::optional<StoredRigFit> LatestUsableFit(catalogue::Database& db, int64_t run_id);

}  // namespace dampsel::rig
