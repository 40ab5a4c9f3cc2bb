#pragma once
// PRAGMA quick_check of a whole store file on a connection and thread of its own (at the lowest CPU
// priority), for stores too large to check before the server starts (database_identity.h): the
// server answers meanwhile (at 1 000 000 models the check reads 27 GiB for minutes), and
// what the check finds makes the store unhealthy (/healthz 503 with the problems) until restart.
// Stopped (sqlite3_interrupt) and joined on destruction.
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "store/database.h"

namespace vp::server {

class BackgroundCheck {
 public:
  /// Opens the connection now; the check runs once start() is called.
  explicit BackgroundCheck(const std::string& path);
  ~BackgroundCheck();
  BackgroundCheck(const BackgroundCheck&) = delete;
  BackgroundCheck& operator=(const BackgroundCheck&) = delete;

  /// Starts the check (once; later calls do nothing).
  void start();
  /// The problems found, once the check has finished and found any.
  std::optional<std::string> problems() const;
  /// Whether the check has run to its end.
  bool finished() const;

 private:
  Database db_;
  mutable std::mutex mutex_;
  bool stopping_ = false;
  bool finished_ = false;
  std::string problems_;
  std::thread thread_;
};

}  // namespace vp::server
