#pragma once
// Connections to a PostgreSQL server (libpqxx), pooled: each operation borrows one, and a
// connection that broke (the server restarted, the network dropped) is thrown away and the next
// operation connects again, so nodes recover without a restart; an idle one its server closed
// meanwhile is found before it is lent, so no operation fails on it once the server is back. Every
// libpqxx failure leaves here as vp::Error: a lost or refused connection (or a server shutting
// down) is unavailable (503), a unique violation a conflict (409), anything else internal (500).
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <pqxx/pqxx>

#include "store/store_errors.h"

namespace vp::server {

class PostgresPool {
 public:
  /// `url`: postgresql://USER@HOST:PORT/DBNAME (any libpq connection string). Connects lazily.
  PostgresPool(std::string url, std::size_t size);
  ~PostgresPool();
  PostgresPool(const PostgresPool&) = delete;
  PostgresPool& operator=(const PostgresPool&) = delete;

  /// Runs `work` on a borrowed connection (waiting while all `size` are lent), translating
  /// failures to vp::Error and counting them.
  void run(const std::function<void(pqxx::connection&)>& work);
  /// Runs `work` in one transaction, committed when it returns.
  void transact(const std::function<void(pqxx::work&)>& work);

  const std::string& url() const { return url_; }
  StoreErrorCounts error_counts() const;

 private:
  std::unique_ptr<pqxx::connection> borrow();
  void give_back(std::unique_ptr<pqxx::connection> connection);

  std::string url_;
  std::size_t size_;
  std::mutex mutex_;
  std::condition_variable available_;
  std::vector<std::unique_ptr<pqxx::connection>> idle_;
  std::size_t lent_ = 0;
  mutable std::mutex errors_mutex_;
  StoreErrorCounts errors_;
};

/// The vp::Error of a libpqxx failure (unavailable for a lost connection), counted in `errors`.
[[noreturn]] void rethrow_postgres_failure(const std::string& what, StoreErrorCounts& errors);

/// A libpq URL with its password (if any) replaced by "***", for logs and /healthz.
std::string redacted_url(const std::string& url);

}  // namespace vp::server
