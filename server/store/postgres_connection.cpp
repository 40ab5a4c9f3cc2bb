#include "store/postgres_connection.h"

#include <poll.h>

#include "common/error.h"

namespace vp::server {
namespace {

/// SQLSTATE classes of a server that is going away or not there: 08 connection exception, 57
/// operator intervention (admin shutdown, crash shutdown, cannot connect now), 53 insufficient
/// resources.
bool transient_state(const std::string& state) {
  return state.starts_with("08") || state.starts_with("57") || state.starts_with("53") ||
         state == "40001" || state == "40P01";
}

/// Whether an idle connection can be lent again: open, and nothing to read on its socket. An idle
/// pooled connection receives nothing (it listens to no channel) unless its server is closing it:
/// a server shutting down sends the termination notice and closes the socket. So anything to read
/// or a hang-up means the connection is dead, found by one poll and no round trip; a connection
/// lent without this check would fail its next operation as unavailable although the server is
/// back.
bool still_connected(const pqxx::connection& connection) {
  if (!connection.is_open() || connection.sock() < 0) return false;
  pollfd socket{connection.sock(), POLLIN, 0};
  return ::poll(&socket, 1, 0) == 0;
}

}  // namespace

void rethrow_postgres_failure(const std::string& what, StoreErrorCounts& errors) {
  try {
    throw;
  } catch (const Error&) {
    throw;
  } catch (const pqxx::broken_connection& e) {
    ++errors.io;
    errors.last_damage = e.what();
    throw Error(ErrorCode::unavailable, what + ": database unavailable: " + e.what());
  } catch (const pqxx::in_doubt_error& e) {
    ++errors.io;
    errors.last_damage = e.what();
    throw Error(ErrorCode::unavailable, what + ": database unavailable: " + e.what());
  } catch (const pqxx::unique_violation& e) {
    throw Error(ErrorCode::conflict, what + ": " + e.what());
  } catch (const pqxx::sql_error& e) {
    if (transient_state(e.sqlstate())) {
      ++errors.busy;
      throw Error(ErrorCode::unavailable, what + ": database unavailable: " + e.what());
    }
    ++errors.other;
    throw Error(ErrorCode::internal, what + ": " + e.what());
  } catch (const pqxx::failure& e) {
    ++errors.other;
    throw Error(ErrorCode::internal, what + ": " + e.what());
  }
}

std::string redacted_url(const std::string& url) {
  const auto scheme = url.find("://");
  const auto at = url.find('@');
  if (scheme == std::string::npos || at == std::string::npos || at < scheme) return url;
  const auto colon = url.find(':', scheme + 3);
  if (colon == std::string::npos || colon > at) return url;
  return url.substr(0, colon + 1) + "***" + url.substr(at);
}

PostgresPool::PostgresPool(std::string url, std::size_t size)
    : url_(std::move(url)), size_(std::max<std::size_t>(1, size)) {}

PostgresPool::~PostgresPool() = default;

std::unique_ptr<pqxx::connection> PostgresPool::borrow() {
  {
    std::unique_lock lock(mutex_);
    available_.wait(lock, [&] { return lent_ < size_; });
    ++lent_;
    while (!idle_.empty()) {
      auto connection = std::move(idle_.back());
      idle_.pop_back();
      if (still_connected(*connection)) return connection;
    }
  }
  try {
    return std::make_unique<pqxx::connection>(url_);
  } catch (...) {
    give_back(nullptr);
    throw;
  }
}

void PostgresPool::give_back(std::unique_ptr<pqxx::connection> connection) {
  std::lock_guard lock(mutex_);
  --lent_;
  if (connection && connection->is_open()) idle_.push_back(std::move(connection));
  available_.notify_one();
}

void PostgresPool::run(const std::function<void(pqxx::connection&)>& work) {
  std::unique_ptr<pqxx::connection> connection;
  try {
    connection = borrow();
    work(*connection);
  } catch (const Error&) {  // the work's own answer (not found, ...): the connection is fine
    give_back(std::move(connection));
    throw;
  } catch (...) {
    // A connection that failed may be in any state: it is not lent again.
    if (connection) give_back(nullptr);
    std::lock_guard lock(errors_mutex_);
    rethrow_postgres_failure("PostgreSQL", errors_);
  }
  give_back(std::move(connection));
}

void PostgresPool::transact(const std::function<void(pqxx::work&)>& work) {
  run([&](pqxx::connection& connection) {
    pqxx::work transaction(connection);
    work(transaction);
    transaction.commit();
  });
}

StoreErrorCounts PostgresPool::error_counts() const {
  std::lock_guard lock(errors_mutex_);
  return errors_;
}

}  // namespace vp::server
