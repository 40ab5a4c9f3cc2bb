#pragma once
// Before the server touches a database file: one server per file (an exclusive lock held for the
// life of the process), the file is a Viewpoint store (its application_id, or the tables of a store
// written before the id was set) or an empty one to initialise, and it passes PRAGMA quick_check.
// A foreign or damaged file is refused with the reason and left exactly as it was: no WAL switch,
// no table added.
#include <cstdint>
#include <string>

#include "store/database.h"

namespace vp::server {

/// PRAGMA application_id of a Viewpoint store ("VwPt"), set by migration 004.
constexpr std::int32_t kViewpointApplicationId = 0x56775074;

/// An exclusive advisory lock (flock) on PATH-lock, held until destruction and released by the
/// kernel if the process dies. A second owner is refused with vp::Error(conflict) naming the
/// holder's pid. Creates the file's folder if needed. Nothing is locked for ":memory:".
class DatabaseOwner {
 public:
  explicit DatabaseOwner(const std::string& path);
  ~DatabaseOwner();
  DatabaseOwner(const DatabaseOwner&) = delete;
  DatabaseOwner& operator=(const DatabaseOwner&) = delete;

  /// Removes the lock file if this owner created it: for a start refused on a foreign file, so
  /// nothing is left beside it.
  void remove_created_lock_file();

 private:
  int fd_ = -1;
  std::string lock_path_;
  bool created_ = false;
};

/// Throws vp::Error(bad_input) unless `db` is a Viewpoint store or empty. Only reads.
void require_viewpoint_database(Database& db);

/// Files up to this size are checked whole before the server starts (PRAGMA quick_check reads
/// every page: about a minute per 10 GiB on this machine's disk when not cached); larger ones by
/// their small tables before, and whole in the background once the server is up
/// (store/background_check.h).
constexpr std::uintmax_t kWholeStartCheckBytes = std::uintmax_t{2} << 30;

/// The first problems PRAGMA quick_check reports (of `table` and its indexes only, when given),
/// "" when there are none; an error while checking is a problem too.
std::string quick_check_problems(Database& db, const std::string& table = {});

/// Throws vp::Error(bad_input) with the first problems PRAGMA quick_check reports (of `table`
/// only, when given).
void require_intact_database(Database& db, const std::string& table = {});

}  // namespace vp::server
