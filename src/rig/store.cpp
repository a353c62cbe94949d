#include "rig/store.h"

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "catalogue/catalogue.h"
#include "common/text.h"

namespace dampsel::rig {

using catalogue::Database;
using catalogue::Statement;
using catalogue::Transaction;

namespace {

const char* UnitOf(const std::string& channel) {
  if (channel == "t_s") return "s";
  if (channel == "force_N") return "N";
  if (channel == "acc_mps2") return "m/s^2";
  return "m";
}

RigRunInfo RunFrom(const Statement& q) {
  return {q.ColumnInt(0),  q.ColumnText(1),   q.ColumnText(2), q.ColumnText(3),
          q.ColumnText(4), q.ColumnDouble(5), q.ColumnInt(6),  q.ColumnText(7)};
}

bool AllDigits(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

constexpr const char* kRunColumns =
    "SELECT id, name, source_path, sha256, imported_at, sample_rate_hz, samples, metadata FROM rig_run";

}  // namespace

int64_t ImportRigRun(Database& db, const RigRecord& record, const std::string& name, const std::string& source_path,
                     const std::string& sha256, bool dry_run) {
  if (name.empty()) throw std::invalid_argument("--name: a run needs a name");
  RequireName("--name: the run name", name);
  if (AllDigits(name)) {
    throw std::invalid_argument("--name: the run name '" + name +
                                "' is all digits, which fit and match would read as a run id; give it a letter "
                                "(e.g. 'run" +
                                name + "')");
  }
  Transaction t(db);
  for (const auto& [column, value] : {std::pair{"name", name}, {"sha256", sha256}}) {
    Statement q = db.Prepare(std::string("SELECT id, name FROM rig_run WHERE ") + column + " = ?");
    q.Bind(1, value);
    if (q.Step()) {
      throw std::invalid_argument(
          source_path + ": " +
          (std::string(column) == "name" ? "a run named '" + name + "'" : std::string("this file")) +
          " is already in the catalogue as run " + std::to_string(q.ColumnInt(0)) + " ('" + q.ColumnText(1) +
          "'); to import it again (another --column mapping, say), delete that run first: dampsel db delete rig-run " +
          std::to_string(q.ColumnInt(0)) + " --yes");
    }
  }
  db.Prepare(
        "INSERT INTO rig_run(name, source_path, sha256, imported_at, sample_rate_hz, samples, metadata) VALUES (?, ?, "
        "?, ?, ?, ?, ?)")
      .Bind(1, name)
      .Bind(2, source_path)
      .Bind(3, sha256)
      .Bind(4, catalogue::NowUtc())
      .Bind(5, record.sample_rate_hz)
      .Bind(6, static_cast<int64_t>(record.size()))
      .Bind(7, nlohmann::json(record.metadata).dump())
      .Run();
  const int64_t id = db.LastInsertRowId();
  Statement channel = db.Prepare("INSERT INTO rig_channel(run_id, name, unit, data) VALUES (?, ?, ?, ?)");
  for (const std::string& c : RequiredChannels()) {
    channel.Bind(1, id).Bind(2, c).Bind(3, UnitOf(c)).BindDoubles(4, record.channel(c)).Run();
    channel.Reset();
  }
  for (const auto& [c, values] : record.extra) {
    channel.Bind(1, id).Bind(2, c).Bind(3, "").BindDoubles(4, values).Run();
    channel.Reset();
  }
  if (!dry_run) t.Commit();  // else rolled back when t goes out of scope
  return id;
}

std::vector<RigRunInfo> ListRigRuns(Database& db) {
  Statement q = db.Prepare(std::string(kRunColumns) + " ORDER BY id");
  std::vector<RigRunInfo> out;
  while (q.Step()) out.push_back(RunFrom(q));
  return out;
}

std::optional<RigRunInfo> FindRigRun(Database& db, const std::string& id_or_name) {
  auto find = [&db](const char* where, auto value) -> std::optional<RigRunInfo> {
    Statement q = db.Prepare(std::string(kRunColumns) + where);
    q.Bind(1, value);
    if (!q.Step()) return std::nullopt;
    return RunFrom(q);
  };
  if (!AllDigits(id_or_name)) return find(" WHERE name = ?", id_or_name);
  // All digits: an id (one too large for any is no run's). An earlier dampsel
  // let a name be all digits: such a name is found when no run has the id,
  // and refused as ambiguous when another run has it.
  const std::optional<RigRunInfo> by_name = find(" WHERE name = ?", id_or_name);
  const std::optional<int64_t> id = ParseDigits(id_or_name);
  const std::optional<RigRunInfo> by_id = id ? find(" WHERE id = ?", *id) : std::nullopt;
  if (by_id && by_name && by_id->id != by_name->id) {
    throw std::invalid_argument("RUN: '" + id_or_name + "' is the id of run " + std::to_string(by_id->id) + " ('" +
                                by_id->name + "') and the name of run " + std::to_string(by_name->id) +
                                "; give that one's id");
  }
  return by_id ? by_id : by_name;
}

RigRecord LoadRigRecord(Database& db, const RigRunInfo& run) {
  RigRecord r;
  r.sample_rate_hz = run.sample_rate_hz;
  const nlohmann::json metadata = nlohmann::json::parse(run.metadata_json);
  for (const auto& [k, v] : metadata.items()) r.metadata[k] = v.get<std::string>();
  Statement q = db.Prepare("SELECT name, unit, data FROM rig_channel WHERE run_id = ?");
  q.Bind(1, run.id);
  while (q.Step()) {
    const std::string name = q.ColumnText(0);
    const auto& required = RequiredChannels();
    if (std::find(required.begin(), required.end(), name) != required.end()) {
      r.channel(name) = q.ColumnDoubles(2);
    } else {
      r.extra[name] = q.ColumnDoubles(2);
    }
  }
  for (const std::string& c : RequiredChannels()) {
    if (r.channel(c).size() != static_cast<std::size_t>(run.samples)) {
      throw std::runtime_error("rig run " + std::to_string(run.id) + ": channel " + c + " has " +
                               std::to_string(r.channel(c).size()) + " samples, the run " +
                               std::to_string(run.samples));
    }
  }
  return r;
}

int64_t CountRigFits(Database& db, int64_t run_id) {
  Statement q = db.Prepare("SELECT count(*) FROM rig_fit WHERE run_id = ?");
  q.Bind(1, run_id);
  q.Step();
  return q.ColumnInt(0);
}

std::optional<StoredRigFit> LatestUsableFit(Database& db, int64_t run_id) {
  Statement q = db.Prepare(
      "SELECT id, model FROM rig_fit WHERE run_id = ? AND json_extract(result, '$.usable') = 1 ORDER BY id DESC "
      "LIMIT 1");
  q.Bind(1, run_id);
  if (!q.Step()) return std::nullopt;
  return StoredRigFit{q.ColumnInt(0), q.ColumnText(1)};
}

int64_t StoreRigFit(Database& db, int64_t run_id, const std::string& model, const std::string& result_json) {
  Transaction t(db);
  db.Prepare("INSERT INTO rig_fit(run_id, created_at, model, result) VALUES (?, ?, ?, ?)")
      .Bind(1, run_id)
      .Bind(2, catalogue::NowUtc())
      .Bind(3, model)
      .Bind(4, result_json)
      .Run();
  const int64_t id = db.LastInsertRowId();
  t.Commit();
  return id;
}

}  // namespace dampsel::rig
