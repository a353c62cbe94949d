#include "catalogue/database.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <stdexcept>
#include <string>
#include <thread>

namespace dampsel::catalogue {
namespace {

namespace fs = std::filesystem;

// A catalogue file in rollback-journal mode, as `dampsel db init` leaves it.
std::string RollbackJournalCatalogue(const std::string& name) {
  std::string path = (fs::temp_directory_path() / name).string();
  for (const char* s : {"", "-journal", "-wal", "-shm"}) fs::remove(path + s);
  Database db = Database::Open(path);
  db.Exec("INSERT INTO damper(make, model, valving, adjustable, kind) VALUES ('Acme', 'A1', '', 0, 'user')");
  db.Exec("PRAGMA journal_mode = DELETE");
  return path;
}

// Another program's connection (an sqlite3 shell, a database browser) with a
// write transaction open: in rollback-journal mode it keeps readers out too.
class ExclusiveLock {
 public:
  explicit ExclusiveLock(const std::string& path) {
    EXPECT_EQ(sqlite3_open(path.c_str(), &db_), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(db_, "BEGIN EXCLUSIVE; UPDATE damper SET notes = notes", nullptr, nullptr, nullptr),
              SQLITE_OK);
  }
  void Release() { sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr); }
  ExclusiveLock(const ExclusiveLock&) = delete;
  ExclusiveLock& operator=(const ExclusiveLock&) = delete;
  ~ExclusiveLock() {
    Release();
    sqlite3_close(db_);
  }

 private:
  sqlite3* db_ = nullptr;
};

// quick_check met the lock at once and reported "database is locked" as
// damage, so an import into a catalogue another program had open was told to
// restore it from a copy.
TEST(Database, AConnectionWaitsForAnotherOnesLock) {
  const std::string path = RollbackJournalCatalogue("dampsel_lock_wait.sqlite");
  ExclusiveLock lock(path);
  std::thread release([&lock] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    lock.Release();
  });
  EXPECT_EQ(Database::QuickCheck(path), "ok");
  release.join();
  Database db = Database::Open(path, /*create=*/false);
  Transaction t(db);
  db.Exec("INSERT INTO damper(make, model, valving, adjustable, kind) VALUES ('Acme', 'A2', '', 0, 'user')");
  t.Commit();
}

// A lock held past the busy timeout is said as a lock, for the check before a
// write and for a query alike; the query used to fall back to an immutable
// read, which can see the other connection's write half done.
TEST(Database, ALockHeldPastTheTimeoutIsSaidAsALock) {
  const std::string path = RollbackJournalCatalogue("dampsel_lock_held.sqlite");
  ExclusiveLock lock(path);
  const auto message = [](auto open) {
    try {
      open();
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Both wait out the 5 s timeout, at the same time.
  auto check = std::async(std::launch::async, [&] { return message([&] { Database::QuickCheck(path); }); });
  auto query = std::async(std::launch::async, [&] { return message([&] { Database::OpenReadOnly(path); }); });
  for (const std::string& m : {check.get(), query.get()}) {
    EXPECT_NE(m.find("'" + path + "' is locked: another connection held it for 5 s"), std::string::npos) << m;
    EXPECT_NE(m.find("nothing was changed; try again when it has finished"), std::string::npos) << m;
  }
}

// A file that is not an SQLite database was "damaged" to the check before a
// write (restore it, or `.recover` it), though the query said what it is.
TEST(Database, AFileThatIsNotADatabaseIsNamedAsSuch) {
  const std::string path = (fs::temp_directory_path() / "dampsel_not_a_db.csv").string();
  std::ofstream(path) << "velocity_mps,force_N\n0.1,100\n";
  for (const auto& open : {+[](const std::string& p) { Database::QuickCheck(p); },
                           +[](const std::string& p) { Database::OpenReadOnly(p); }}) {
    try {
      open(path);
      ADD_FAILURE() << "no error";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "--db: '" + path + "' is not a dampsel catalogue (not an SQLite database)");
    }
  }
}

}  // namespace
}  // namespace dampsel::catalogue
