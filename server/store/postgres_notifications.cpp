#include "store/postgres_notifications.h"

#include <pqxx/pqxx>

#include "common/error.h"
#include "store/postgres_connection.h"

namespace vp::server {

struct PostgresNotifications::Listener final : pqxx::notification_receiver {
  Listener(pqxx::connection& connection, const std::string& channel, int& received)
      : pqxx::notification_receiver(connection, channel), received_(received) {}
  void operator()(const std::string&, int) override { ++received_; }
  int& received_;
};

PostgresNotifications::PostgresNotifications(std::string url, std::string channel)
    : url_(std::move(url)), channel_(std::move(channel)) {}

PostgresNotifications::~PostgresNotifications() {
  listener_.reset();
  connection_.reset();
}

bool PostgresNotifications::connected() const {
  return connection_ && connection_->is_open();
}

bool PostgresNotifications::wait(std::chrono::milliseconds timeout) {
  try {
    if (!connected()) {
      listener_.reset();
      connection_.reset();
      connection_ = std::make_unique<pqxx::connection>(url_);
      listener_ = std::make_unique<Listener>(*connection_, channel_, received_);
    }
    received_ = 0;
    const auto micros = std::chrono::duration_cast<std::chrono::microseconds>(timeout).count();
    connection_->await_notification(static_cast<long>(micros / 1000000),
                                    static_cast<long>(micros % 1000000));
    connection_->get_notifs();
    if (!connection_->is_open()) throw pqxx::broken_connection("connection lost while listening");
    return received_ > 0;
  } catch (...) {
    listener_.reset();
    connection_.reset();
    StoreErrorCounts ignored;
    rethrow_postgres_failure("LISTEN " + channel_, ignored);
  }
}

}  // namespace vp::server
