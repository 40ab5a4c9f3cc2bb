#include "store/postgres_migrations.h"

#include "common/error.h"

namespace vp::server {

int apply_postgres_migrations(pqxx::connection& connection, std::span<const Migration> migrations) {
  constexpr long long kMigrationLock = 1450659957;
  pqxx::nontransaction session(connection);
  session.exec("SELECT pg_advisory_lock(" + std::to_string(kMigrationLock) + ")");
  int version = 0;
  try {
    session.exec("CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL)");
    const auto r = session.exec("SELECT coalesce(max(version), 0) FROM schema_version");
    version = r[0][0].as<int>();
    session.commit();
  } catch (...) {
    pqxx::nontransaction unlock(connection);
    unlock.exec("SELECT pg_advisory_unlock(" + std::to_string(kMigrationLock) + ")");
    throw;
  }
  const int newest = migrations.empty() ? 0 : migrations.back().version;
  const auto unlock = [&] {
    pqxx::nontransaction u(connection);
    u.exec("SELECT pg_advisory_unlock(" + std::to_string(kMigrationLock) + ")");
  };
  if (version > newest) {
    unlock();
    throw Error(ErrorCode::conflict, "the database's schema (version " + std::to_string(version) +
                                         ") is newer than this server's (" +
                                         std::to_string(newest) + ")");
  }
  try {
    for (const Migration& migration : migrations) {
      if (migration.version <= version) continue;
      pqxx::work w(connection);
      w.exec(std::string(migration.sql));
      w.exec("DELETE FROM schema_version");
      w.exec("INSERT INTO schema_version (version) VALUES (" + std::to_string(migration.version) +
             ")");
      w.commit();
      version = migration.version;
    }
  } catch (...) {
    unlock();
    throw;
  }
  unlock();
  return version;
}

}  // namespace vp::server
