#include "store/background_check.h"

#include <sys/resource.h>
#include <unistd.h>

#include "store/database_identity.h"

namespace vp::server {

BackgroundCheck::BackgroundCheck(const std::string& path) : db_(path) {}

BackgroundCheck::~BackgroundCheck() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  sqlite3_interrupt(db_.handle());  // thread-safe: the check's step returns SQLITE_INTERRUPT
  if (thread_.joinable()) thread_.join();
}

void BackgroundCheck::start() {
  const std::lock_guard lock(mutex_);
  if (thread_.joinable() || stopping_) return;
  thread_ = std::thread([this] {
    // The lowest CPU priority for this thread alone (Linux: a thread is a process to setpriority):
    // queries come first. Best effort; the check runs either way.
    (void)setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 19);
    const std::string found = quick_check_problems(db_);
    const std::lock_guard done(mutex_);
    if (stopping_) return;  // interrupted: what it says is about the interruption
    problems_ = found;
    finished_ = true;
  });
}

std::optional<std::string> BackgroundCheck::problems() const {
  const std::lock_guard lock(mutex_);
  if (!finished_ || problems_.empty()) return std::nullopt;
  return problems_;
}

bool BackgroundCheck::finished() const {
  const std::lock_guard lock(mutex_);
  return finished_;
}

}  // namespace vp::server
