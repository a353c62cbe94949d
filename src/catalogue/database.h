// The SQLite boundary: the only code (with catalogue.cpp) that includes
// sqlite3.h. Every call is checked once here and a failure names the call
// and the statement.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace dampsel::catalogue {

class Statement;

class Database {
 public:
  /// Opens (creating if asked) the file or ":memory:", turns foreign keys on,
  /// sets WAL (files) and a 5 s busy timeout, then applies the embedded
  /// migrations inside one transaction. Throws std::runtime_error.
  static Database Open(const std::string& path, bool create = true);
  /// Opens without migrating (for `db check` and migration tests).
  static Database OpenRaw(const std::string& path, bool create);
  /// Opens an existing file for queries only: nothing is written, not even
  /// the journal mode, so a catalogue installed read-only (or on read-only
  /// media) can be queried. A WAL database whose directory cannot take its
  /// -shm file is opened as immutable. Throws std::invalid_argument naming
  /// the file when it is not an SQLite database or its schema is not this
  /// dampsel's (older: say how to migrate; newer: say so), and
  /// std::runtime_error when another connection keeps it locked.
  static Database OpenReadOnly(const std::string& path);
  /// SQLite's PRAGMA quick_check of an existing file, read without writing
  /// anything: "ok", else its first finding (damage). Throws
  /// std::invalid_argument for a file that is not an SQLite database, and
  /// std::runtime_error for one that cannot be read, or that another
  /// connection keeps locked beyond the busy timeout (as every call here).
  static std::string QuickCheck(const std::string& path);

  Database(Database&&) noexcept;
  Database& operator=(Database&&) noexcept;
  ~Database();

  void Exec(const std::string& sql);
  Statement Prepare(const std::string& sql);
  int UserVersion();
  int64_t LastInsertRowId() const;
  const std::string& path() const { return path_; }
  /// Applies migrations above the current user_version.
  void Migrate();

 private:
  Database(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  friend class Statement;
  sqlite3* db_ = nullptr;
  std::string path_;
};

/// A prepared statement; bind with 1-based indices, Step() until false.
class Statement {
 public:
  Statement(Statement&&) noexcept;
  ~Statement();
  Statement& Bind(int i, double v);
  Statement& Bind(int i, int64_t v);
  Statement& Bind(int i, int v) { return Bind(i, static_cast<int64_t>(v)); }
  Statement& Bind(int i, const std::string& v);
  Statement& Bind(int i, const char* v) { return Bind(i, std::string(v)); }
  Statement& BindNull(int i);
  /// Samples as a BLOB of little-endian IEEE-754 doubles.
  Statement& BindDoubles(int i, const std::vector<double>& v);
  template <typename T>
  Statement& Bind(int i, const std::optional<T>& v) {
    return v ? Bind(i, *v) : BindNull(i);
  }
  /// True while a row is available.
  bool Step();
  /// Step() that must not return a row (INSERT, UPDATE, …).
  void Run();
  void Reset();
  double ColumnDouble(int i) const;
  int64_t ColumnInt(int i) const;
  std::string ColumnText(int i) const;
  bool ColumnIsNull(int i) const;
  std::vector<double> ColumnDoubles(int i) const;  // a BindDoubles BLOB

 private:
  friend class Database;
  Statement(sqlite3* db, sqlite3_stmt* stmt, std::string sql) : db_(db), stmt_(stmt), sql_(std::move(sql)) {}
  sqlite3* db_;
  sqlite3_stmt* stmt_;
  std::string sql_;
};

/// BEGIN IMMEDIATE on construction; ROLLBACK unless Commit() was called.
class Transaction {
 public:
  explicit Transaction(Database& db);
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  ~Transaction();
  void Commit();

 private:
  Database& db_;
  bool done_ = false;
};

}  // namespace dampsel::catalogue
