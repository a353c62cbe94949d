#include "catalogue/database.h"

#include <sqlite3.h>

#include <bit>
#include <cstring>
#include <stdexcept>

#include "catalogue/migrations.h"
#include "common/errors.h"

namespace dampsel::catalogue {
namespace {

// How long a connection waits for another one's lock before it gives up.
constexpr int kBusyTimeoutMs = 5000;

bool IsLocked(int rc) {
  const int primary = rc & 0xff;  // an extended code carries the primary one in its low byte
  return primary == SQLITE_BUSY || primary == SQLITE_LOCKED;
}

// Another connection's lock outlasted the busy timeout. Not damage: the file
// is as the other connection leaves it.
[[noreturn]] void FailLocked(const std::string& path) {
  throw std::runtime_error("'" + path + "' is locked: another connection held it for " +
                           std::to_string(kBusyTimeoutMs / 1000) +
                           " s (another dampsel writing to it, or an sqlite3 shell or a database browser with a "
                           "transaction open), and nothing was changed; try again when it has finished");
}

std::invalid_argument NotACatalogue(const std::string& path) {
  return std::invalid_argument("--db: '" + path + "' is not a dampsel catalogue (not an SQLite database)");
}

[[noreturn]] void Fail(sqlite3* db, const std::string& call, const std::string& detail) {
  if (db != nullptr && IsLocked(sqlite3_errcode(db))) FailLocked(sqlite3_db_filename(db, "main"));
  throw std::runtime_error("SQLite " + call + " failed: " + (db ? sqlite3_errmsg(db) : "out of memory") +
                           (detail.empty() ? "" : " [" + detail + "]"));
}

void Check(sqlite3* db, int rc, const char* call, const std::string& detail) {
  if (rc != SQLITE_OK) Fail(db, call, detail);
}

}  // namespace

Database Database::OpenRaw(const std::string& path, bool create) {
  sqlite3* db = nullptr;
  const int flags = SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0);
  const int rc = sqlite3_open_v2(path.c_str(), &db, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw std::runtime_error("cannot open database '" + path + "': " + msg);
  }
  Database d(db, path);
  Check(db, sqlite3_busy_timeout(db, kBusyTimeoutMs), "sqlite3_busy_timeout", path);
  d.Exec("PRAGMA foreign_keys = ON");
  if (path != ":memory:") d.Exec("PRAGMA journal_mode = WAL");
  return d;
}

namespace {

// A file: URI for sqlite3_open_v2 (RFC 3986: '%', '?' and '#' escaped).
std::string FileUri(const std::string& path, const std::string& query) {
  std::string uri = "file:";
  for (char c : path) {
    if (c == '%' || c == '?' || c == '#') {
      static const char* hex = "0123456789ABCDEF";
      uri += '%';
      uri += hex[(static_cast<unsigned char>(c) >> 4) & 0xF];
      uri += hex[static_cast<unsigned char>(c) & 0xF];
    } else {
      uri += c;
    }
  }
  return uri + "?" + query;
}

}  // namespace

Database Database::OpenReadOnly(const std::string& path) {
  for (const char* query : {"mode=ro", "mode=ro&immutable=1"}) {
    sqlite3* db = nullptr;
    int rc = sqlite3_open_v2(FileUri(path, query).c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
    int version = -1;
    if (rc == SQLITE_OK) {
      sqlite3_busy_timeout(db, kBusyTimeoutMs);
      sqlite3_stmt* stmt = nullptr;
      // The first read: a file that is not a database, or a WAL file whose
      // -shm cannot be made, fails here rather than at open.
      rc = sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &stmt, nullptr);
      if (rc == SQLITE_OK) {
        rc = sqlite3_step(stmt);
        if (rc == SQLITE_ROW) version = sqlite3_column_int(stmt, 0), rc = SQLITE_OK;
      }
      sqlite3_finalize(stmt);
    }
    if (rc == SQLITE_NOTADB) {
      sqlite3_close(db);
      throw NotACatalogue(path);
    }
    if (IsLocked(rc)) {  // an immutable read could see another connection's write half done
      sqlite3_close(db);
      FailLocked(path);
    }
    if (rc != SQLITE_OK) {
      const std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
      sqlite3_close(db);
      if (std::string(query).find("immutable") == std::string::npos) continue;  // try once more, as immutable
      throw std::runtime_error("cannot open database '" + path + "' for reading: " + msg);
    }
    const int latest = static_cast<int>(Migrations().size());
    if (version > latest) {
      sqlite3_close(db);
      throw std::invalid_argument("--db: '" + path + "' has schema version " + std::to_string(version) +
                                  ", newer than this dampsel (" + std::to_string(latest) +
                                  "): use the dampsel that wrote it, or a newer one");
    }
    if (version < latest) {
      sqlite3_close(db);
      throw std::invalid_argument("--db: '" + path + "' has schema version " + std::to_string(version) +
                                  ", older than this dampsel (" + std::to_string(latest) +
                                  "), and cannot be migrated here: it is read-only. Copy it somewhere writable "
                                  "and run `dampsel db check --db COPY` once");
    }
    Database d(db, path);
    d.Exec("PRAGMA foreign_keys = ON");
    return d;
  }
  throw std::runtime_error("cannot open database '" + path + "' for reading");
}

std::string Database::QuickCheck(const std::string& path) {
  sqlite3* db = nullptr;
  sqlite3_stmt* stmt = nullptr;
  std::string verdict;
  int rc = sqlite3_open_v2(FileUri(path, "mode=ro").c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
  if (rc == SQLITE_OK) rc = sqlite3_busy_timeout(db, kBusyTimeoutMs);
  if (rc == SQLITE_OK) rc = sqlite3_prepare_v2(db, "PRAGMA quick_check", -1, &stmt, nullptr);
  if (rc == SQLITE_OK && (rc = sqlite3_step(stmt)) == SQLITE_ROW) {
    const unsigned char* text = sqlite3_column_text(stmt, 0);
    verdict = text ? reinterpret_cast<const char*>(text) : "";
    rc = SQLITE_OK;
  }
  std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  if (rc == SQLITE_OK) return verdict;
  const int primary = rc & 0xff;
  if (primary == SQLITE_CORRUPT) return msg;  // "database disk image is malformed"
  if (primary == SQLITE_NOTADB) throw NotACatalogue(path);
  if (IsLocked(rc)) FailLocked(path);
  throw std::runtime_error("cannot read database '" + path + "': " + msg);
}

Database Database::Open(const std::string& path, bool create) {
  Database d = OpenRaw(path, create);
  d.Migrate();
  return d;
}

void Database::Migrate() {
  const auto& migrations = Migrations();
  const int current = UserVersion();
  if (current > static_cast<int>(migrations.size())) {
    throw std::runtime_error("database '" + path_ + "' has schema version " + std::to_string(current) +
                             ", newer than this dampsel (" + std::to_string(migrations.size()) + ")");
  }
  if (current == static_cast<int>(migrations.size())) return;
  // Foreign keys off while a migration rebuilds a table (dropping a parent
  // with them on would cascade to its children); the keys are checked
  // before the migrations commit. PRAGMA foreign_keys is a no-op inside a
  // transaction, so it is set around it.
  Exec("PRAGMA foreign_keys = OFF");
  try {
    Transaction t(*this);
    for (std::size_t i = static_cast<std::size_t>(current); i < migrations.size(); ++i) {
      Exec(migrations[i].sql);
      Exec("PRAGMA user_version = " + std::to_string(i + 1));
    }
    if (Prepare("PRAGMA foreign_key_check").Step())
      throw InternalError("database '" + path_ + "': a migration broke a foreign key; nothing was changed");
    t.Commit();
  } catch (...) {
    Exec("PRAGMA foreign_keys = ON");
    throw;
  }
  Exec("PRAGMA foreign_keys = ON");
}

Database::Database(Database&& o) noexcept : db_(o.db_), path_(std::move(o.path_)) { o.db_ = nullptr; }
Database& Database::operator=(Database&& o) noexcept {
  std::swap(db_, o.db_);
  std::swap(path_, o.path_);
  return *this;
}
Database::~Database() { sqlite3_close_v2(db_); }

void Database::Exec(const std::string& sql) {
  char* err = nullptr;
  if (const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err); rc != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    if (IsLocked(rc)) FailLocked(path_);
    throw std::runtime_error("SQLite exec failed: " + msg + " [" + sql.substr(0, 80) + "]");
  }
}

Statement Database::Prepare(const std::string& sql) {
  sqlite3_stmt* stmt = nullptr;
  Check(db_, sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr), "sqlite3_prepare_v2", sql);
  return Statement(db_, stmt, sql);
}

int Database::UserVersion() {
  Statement s = Prepare("PRAGMA user_version");
  s.Step();
  return static_cast<int>(s.ColumnInt(0));
}

int64_t Database::LastInsertRowId() const { return sqlite3_last_insert_rowid(db_); }

Statement::Statement(Statement&& o) noexcept : db_(o.db_), stmt_(o.stmt_), sql_(std::move(o.sql_)) {
  o.stmt_ = nullptr;
}
Statement::~Statement() { sqlite3_finalize(stmt_); }

Statement& Statement::Bind(int i, double v) {
  Check(db_, sqlite3_bind_double(stmt_, i, v), "sqlite3_bind_double", sql_);
  return *this;
}
Statement& Statement::Bind(int i, int64_t v) {
  Check(db_, sqlite3_bind_int64(stmt_, i, v), "sqlite3_bind_int64", sql_);
  return *this;
}
Statement& Statement::Bind(int i, const std::string& v) {
  Check(db_, sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT), "sqlite3_bind_text",
        sql_);
  return *this;
}
Statement& Statement::BindNull(int i) {
  Check(db_, sqlite3_bind_null(stmt_, i), "sqlite3_bind_null", sql_);
  return *this;
}

Statement& Statement::BindDoubles(int i, const std::vector<double>& v) {
  static_assert(std::endian::native == std::endian::little, "rig channels are stored little-endian");
  Check(db_, sqlite3_bind_blob64(stmt_, i, v.data(), v.size() * sizeof(double), SQLITE_TRANSIENT),
        "sqlite3_bind_blob64", sql_);
  return *this;
}

bool Statement::Step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  Fail(db_, "sqlite3_step", sql_);
}

void Statement::Run() {
  if (Step()) throw std::logic_error("statement returned a row: " + sql_);
  Reset();
}

void Statement::Reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

double Statement::ColumnDouble(int i) const { return sqlite3_column_double(stmt_, i); }
int64_t Statement::ColumnInt(int i) const { return sqlite3_column_int64(stmt_, i); }
std::string Statement::ColumnText(int i) const {
  const auto* p = sqlite3_column_text(stmt_, i);
  return p ? std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, i)))
           : "";
}
bool Statement::ColumnIsNull(int i) const { return sqlite3_column_type(stmt_, i) == SQLITE_NULL; }
std::vector<double> Statement::ColumnDoubles(int i) const {
  const auto bytes = static_cast<std::size_t>(sqlite3_column_bytes(stmt_, i));
  const void* p = sqlite3_column_blob(stmt_, i);
  if (bytes % sizeof(double) != 0)
    throw std::runtime_error("a BLOB of " + std::to_string(bytes) + " bytes is not a list of doubles: " + sql_);
  std::vector<double> v(bytes / sizeof(double));
  if (bytes > 0) std::memcpy(v.data(), p, bytes);
  return v;
}

Transaction::Transaction(Database& db) : db_(db) { db_.Exec("BEGIN IMMEDIATE"); }
Transaction::~Transaction() {
  if (!done_) {
    try {
      db_.Exec("ROLLBACK");
    } catch (...) {  // nothing more to do in a destructor
    }
  }
}
void Transaction::Commit() {
  db_.Exec("COMMIT");
  done_ = true;
}

}  // namespace dampsel::catalogue
