#pragma once
// LISTEN on one PostgreSQL channel over a connection of its own: wait() returns when a NOTIFY
// arrives or the timeout passes. A lost connection is vp::Error(unavailable); the next wait()
// connects (and listens) again, and the caller catches up on what it missed by other means (the
// change log's seq). One thread uses an instance.
#include <chrono>
#include <memory>
#include <string>

#include <pqxx/pqxx>

namespace vp::server {

class PostgresNotifications {
 public:
  PostgresNotifications(std::string url, std::string channel);
  ~PostgresNotifications();
  PostgresNotifications(const PostgresNotifications&) = delete;
  PostgresNotifications& operator=(const PostgresNotifications&) = delete;

  /// True when at least one notification arrived within `timeout`. Connects first if needed.
  bool wait(std::chrono::milliseconds timeout);
  /// False until connected (and after a connection is lost): the caller then catches up.
  bool connected() const;

 private:
  struct Listener;
  std::string url_;
  std::string channel_;
  std::unique_ptr<pqxx::connection> connection_;
  std::unique_ptr<Listener> listener_;
  int received_ = 0;
};

}  // namespace vp::server
