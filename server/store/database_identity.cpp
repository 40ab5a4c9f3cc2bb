#include "store/database_identity.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <set>

#include "common/error.h"

namespace vp::server {
namespace {

/// The tables every Viewpoint store has had since version 1.
const std::set<std::string> kStoreTables = {"models", "model_files", "descriptors", "jobs"};

std::int64_t pragma_integer(Database& db, const std::string& name) {
  auto statement = db.prepare("PRAGMA " + name);
  statement.step();
  return statement.column_int(0);
}

}  // namespace

DatabaseOwner::DatabaseOwner(const std::string& path) {
  if (path == ":memory:") return;
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  // Through symlinks and relative paths, so that two names of one file share one lock.
  std::error_code ec;
  const auto canonical = std::filesystem::weakly_canonical(path, ec);
  const std::string lock_path = (ec ? path : canonical.string()) + "-lock";
  lock_path_ = lock_path;
  fd_ = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  created_ = fd_ >= 0;
  if (fd_ < 0 && errno == EEXIST) fd_ = ::open(lock_path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd_ < 0) {
    throw Error(ErrorCode::unavailable,
                "cannot open the lock file " + lock_path + ": " + std::strerror(errno));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char holder[32] = {};
    const auto n = ::pread(fd_, holder, sizeof holder - 1, 0);
    ::close(fd_);
    fd_ = -1;
    const std::string pid = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : "unknown";
    throw Error(ErrorCode::conflict, "database " + path +
                                         " is in use by another viewpoint-server (pid " + pid +
                                         "); one server owns one database");
  }
  // The pid is only for the message a second server prints; the lock is what counts.
  const std::string pid = std::to_string(::getpid());
  const bool recorded = ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) ==
                                                        static_cast<ssize_t>(pid.size());
  (void)recorded;
}

DatabaseOwner::~DatabaseOwner() {
  // The file stays: removing it while another server has it open would let two servers lock two
  // different files.
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

void DatabaseOwner::remove_created_lock_file() {
  if (created_) ::unlink(lock_path_.c_str());
  created_ = false;
}

void require_viewpoint_database(Database& db) {
  std::int64_t application_id = 0;
  std::int64_t version = 0;
  std::set<std::string> tables;
  try {
    application_id = pragma_integer(db, "application_id");
    version = pragma_integer(db, "user_version");
    auto statement = db.prepare("SELECT name FROM sqlite_master WHERE type = 'table'");
    while (statement.step()) tables.insert(statement.column_text(0));
  } catch (const Error& e) {
    throw Error(ErrorCode::bad_input,
                db.path() + " is not a Viewpoint database (" + e.what() + "); left untouched");
  }
  if (application_id == kViewpointApplicationId) return;
  const bool empty = application_id == 0 && version == 0 && tables.empty();
  bool has_store_tables = version > 0;
  for (const std::string& table : kStoreTables) has_store_tables &= tables.count(table) > 0;
  if (empty || (application_id == 0 && has_store_tables)) return;
  std::string listed;
  for (const std::string& table : tables) listed += (listed.empty() ? "" : ", ") + table;
  throw Error(ErrorCode::bad_input,
              db.path() + " is not a Viewpoint database (application_id " +
                  std::to_string(application_id) + ", user_version " + std::to_string(version) +
                  ", tables: " + (listed.empty() ? "none" : listed) + "); left untouched");
}

std::string quick_check_problems(Database& db, const std::string& table) {
  std::string problems;
  int rows = 0;
  try {
    auto statement = db.prepare(table.empty() ? std::string("PRAGMA quick_check(5)")
                                              : "PRAGMA quick_check(\"" + table + "\")");
    while (statement.step()) {
      const std::string row = statement.column_text(0);
      if (row == "ok") continue;
      problems += (rows++ ? "; " : "") + row;
    }
  } catch (const Error& e) {
    problems = e.what();
  }
  return problems;
}

void require_intact_database(Database& db, const std::string& table) {
  const std::string problems = quick_check_problems(db, table);
  if (problems.empty()) return;
  throw Error(ErrorCode::bad_input,
              "database " + db.path() + " failed PRAGMA quick_check" +
                  (table.empty() ? "" : " of " + table) + ": " + problems +
                  " (restore a backup, or recover it with sqlite3's .recover)");
}

}  // namespace vp::server
