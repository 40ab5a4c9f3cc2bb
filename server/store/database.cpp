#include "store/database.h"

#include <bit>
#include <cstring>

#include "common/error.h"

namespace vp::server {
namespace {

/// The WAL is cut back to this whenever SQLite restarts it (journal_size_limit).
constexpr std::int64_t kWalSizeLimit = 4 << 20;

}  // namespace

Database::Database(const std::string& path) : path_(path) {
  const int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw Error(ErrorCode::unavailable, "cannot open database " + path + ": " + message);
  }
  sqlite3_busy_timeout(db_, 5000);
  // secure_delete=FAST: a deletion writes only the pages it changes, not every page it frees
  // (Debian builds SQLite with secure_delete on), so it needs little room in the WAL, which is
  // what lets it work on a full disk, and it is quicker.
  execute("PRAGMA foreign_keys=ON; PRAGMA secure_delete=FAST;");
}

Database::~Database() {
  sqlite3_close_v2(db_);
}

void Database::use_write_ahead_log() {
  if (path_ == ":memory:") return;
  execute("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA journal_size_limit=" +
          std::to_string(kWalSizeLimit) + ";");
}

bool Database::checkpoint_and_truncate() {
  if (path_ == ":memory:") return false;
  const int rc =
      sqlite3_wal_checkpoint_v2(db_, nullptr, SQLITE_CHECKPOINT_TRUNCATE, nullptr, nullptr);
  if (rc == SQLITE_BUSY) return false;  // a reader still needs the WAL: the next one finishes it
  // The transactions are committed whatever happens here (e.g. a full disk keeps the database
  // from growing): counted, not thrown.
  if (rc != SQLITE_OK) {
    (void)failure("checkpoint failed");
    return false;
  }
  return true;
}

void Database::fail(const std::string& what) {
  throw failure(what);
}

Error Database::failure(const std::string& what) {
  const int code = db_ ? sqlite3_extended_errcode(db_) : SQLITE_ERROR;
  const std::string message = what + ": " + (db_ ? sqlite3_errmsg(db_) : "no connection");
  const int primary = code & 0xff;
  {
    std::lock_guard lock(errors_mutex_);
    switch (primary) {
      case SQLITE_CORRUPT:
      case SQLITE_NOTADB:
        ++errors_.corrupt;
        errors_.last_damage = message;
        break;
      case SQLITE_IOERR:
      case SQLITE_CANTOPEN:
      case SQLITE_READONLY:
      case SQLITE_PROTOCOL:
      case SQLITE_NOLFS:
        ++errors_.io;
        errors_.last_damage = message;
        break;
      case SQLITE_FULL:
        ++errors_.full;
        break;
      case SQLITE_BUSY:
      case SQLITE_LOCKED:
        ++errors_.busy;
        break;
      case SQLITE_CONSTRAINT:
        break;
      default:
        ++errors_.other;
    }
  }
  // A full disk or a locked database is a temporary condition for the client, not a bug.
  if (primary == SQLITE_BUSY || primary == SQLITE_LOCKED || primary == SQLITE_FULL) {
    return Error(ErrorCode::unavailable, message);
  }
  if (primary == SQLITE_CONSTRAINT) return Error(ErrorCode::conflict, message);
  return Error(ErrorCode::internal, message);
}

StoreErrorCounts Database::error_counts() const {
  std::lock_guard lock(errors_mutex_);
  return errors_;
}

void Database::execute(const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message ? message : "unknown error";
    sqlite3_free(message);
    fail("sql failed (" + text + ")");
  }
}

Statement Database::prepare(std::string_view sql) {
  return Statement(*this, sql);
}
std::int64_t Database::last_insert_rowid() const {
  return sqlite3_last_insert_rowid(db_);
}
int Database::changes() const {
  return sqlite3_changes(db_);
}

Statement::Statement(Database& db, std::string_view sql) : db_(&db) {
  if (sqlite3_prepare_v2(db.handle(), sql.data(), static_cast<int>(sql.size()), &statement_,
                         nullptr) != SQLITE_OK) {
    db.fail("prepare failed");
  }
}

Statement::~Statement() {
  sqlite3_finalize(statement_);
}

Statement::Statement(Statement&& other) noexcept : db_(other.db_), statement_(other.statement_) {
  other.statement_ = nullptr;
}

Statement& Statement::bind(int index, std::int64_t value) {
  if (sqlite3_bind_int64(statement_, index, value) != SQLITE_OK) db_->fail("bind");
  return *this;
}
Statement& Statement::bind(int index, double value) {
  if (sqlite3_bind_double(statement_, index, value) != SQLITE_OK) db_->fail("bind");
  return *this;
}
Statement& Statement::bind(int index, std::string_view text) {
  if (sqlite3_bind_text64(statement_, index, text.data(), text.size(), SQLITE_TRANSIENT,
                          SQLITE_UTF8) != SQLITE_OK) {
    db_->fail("bind");
  }
  return *this;
}
Statement& Statement::bind_blob(int index, std::span<const std::byte> bytes) {
  // An empty span still binds a zero-length blob, not NULL.
  static const std::byte empty{};
  const void* data = bytes.empty() ? &empty : bytes.data();
  if (sqlite3_bind_blob64(statement_, index, data, bytes.size(), SQLITE_TRANSIENT) != SQLITE_OK) {
    db_->fail("bind");
  }
  return *this;
}
Statement& Statement::bind_null(int index) {
  if (sqlite3_bind_null(statement_, index) != SQLITE_OK) db_->fail("bind");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(statement_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_->fail("step failed");
}

void Statement::run() {
  while (step()) {
  }
}

void Statement::reset() {
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
}

std::int64_t Statement::column_int(int column) const {
  return sqlite3_column_int64(statement_, column);
}
double Statement::column_double(int column) const {
  return sqlite3_column_double(statement_, column);
}
std::string Statement::column_text(int column) const {
  const auto* text = sqlite3_column_text(statement_, column);
  const int size = sqlite3_column_bytes(statement_, column);
  return text ? std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(size))
              : std::string();
}
std::vector<std::byte> Statement::column_blob(int column) const {
  const auto* data = static_cast<const std::byte*>(sqlite3_column_blob(statement_, column));
  const int size = sqlite3_column_bytes(statement_, column);
  return data ? std::vector<std::byte>(data, data + size) : std::vector<std::byte>();
}
bool Statement::column_is_null(int column) const {
  return sqlite3_column_type(statement_, column) == SQLITE_NULL;
}

Transaction::Transaction(Database& db) : db_(db) {
  db_.execute("BEGIN IMMEDIATE");
}

Transaction::~Transaction() {
  if (done_) return;
  // Rollback can only fail if the connection is gone; a destructor must not throw.
  sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
  db_.execute("COMMIT");
  done_ = true;
}

std::vector<std::byte> doubles_to_blob(std::span<const double> values) {
  static_assert(std::endian::native == std::endian::little, "blob format is little-endian");
  std::vector<std::byte> bytes(values.size() * sizeof(double));
  if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}

std::vector<double> blob_to_doubles(std::span<const std::byte> bytes) {
  if (bytes.size() % sizeof(double) != 0) {
    throw Error(ErrorCode::internal, "stored array has a size that is not a multiple of 8");
  }
  std::vector<double> values(bytes.size() / sizeof(double));
  if (!values.empty()) std::memcpy(values.data(), bytes.data(), bytes.size());
  return values;
}

}  // namespace vp::server
