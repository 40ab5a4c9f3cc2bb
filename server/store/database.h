#pragma once
// RAII over SQLite: a connection, prepared statements and a transaction that rolls back unless
// committed. Every failure throws vp::Error and is counted by kind (corrupt, I/O, full, busy), so
// /healthz and /metrics can tell the truth about the store; destructors never throw.
#include <sqlite3.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.h"
#include "store/store_errors.h"

namespace vp::server {

class Statement;

class Database {
 public:
  /// Opens (creating) the file, or ":memory:", with foreign keys and a busy timeout so concurrent
  /// connections wait instead of failing. Nothing is written to the file until asked: see
  /// use_write_ahead_log.
  explicit Database(const std::string& path);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// WAL (readers never wait for the writer) with synchronous=NORMAL; the WAL is truncated back to
  /// a few MiB whenever SQLite restarts it. Files only.
  void use_write_ahead_log();
  /// Checkpoints the whole WAL into the database and truncates it to zero bytes, so that a big
  /// transaction does not leave the WAL at its size. False when readers kept it from finishing or
  /// there is no WAL.
  bool checkpoint_and_truncate();

  /// Runs one or more statements without results (migrations, pragmas).
  void execute(const std::string& sql);
  Statement prepare(std::string_view sql);
  std::int64_t last_insert_rowid() const;
  int changes() const;
  sqlite3* handle() const { return db_; }
  const std::string& path() const { return path_; }
  /// The failures counted on this connection so far.
  StoreErrorCounts error_counts() const;

  /// Throws the vp::Error of the connection's last failure (after counting it): full disk and
  /// locks are unavailable (503), constraints conflict (409), anything else internal (500).
  [[noreturn]] void fail(const std::string& what);

 private:
  /// Counts the connection's last failure and returns its vp::Error.
  Error failure(const std::string& what);

  sqlite3* db_ = nullptr;
  std::string path_;
  mutable std::mutex errors_mutex_;
  StoreErrorCounts errors_;
};

/// One prepared statement. Bind parameters are 1-based; columns 0-based.
class Statement {
 public:
  Statement(Database& db, std::string_view sql);
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& operator=(Statement&&) = delete;

  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view text);
  Statement& bind_blob(int index, std::span<const std::byte> bytes);
  Statement& bind_null(int index);

  /// Advances to the next row; false when done.
  bool step();
  /// Runs a statement that returns no rows.
  void run();
  void reset();

  std::int64_t column_int(int column) const;
  double column_double(int column) const;
  std::string column_text(int column) const;
  std::vector<std::byte> column_blob(int column) const;
  bool column_is_null(int column) const;

 private:
  Database* db_ = nullptr;
  sqlite3_stmt* statement_ = nullptr;
};

/// BEGIN IMMEDIATE (takes the write lock at once, so two writers never deadlock on upgrade); rolls
/// back in the destructor unless commit() ran.
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Database& db_;
  bool done_ = false;
};

/// Encodes doubles as little-endian float64 blobs (the storage format of every per-viewpoint and
/// per-vertex array) and back.
std::vector<std::byte> doubles_to_blob(std::span<const double> values);
std::vector<double> blob_to_doubles(std::span<const std::byte> bytes);

}  // namespace vp::server
