#include "store/migrations.h"

#include <string>

#include "common/error.h"

namespace vp::server {

int schema_version(Database& db) {
  auto statement = db.prepare("PRAGMA user_version");
  statement.step();
  return static_cast<int>(statement.column_int(0));
}

int apply_migrations(Database& db, std::span<const Migration> migrations) {
  int version = schema_version(db);
  const int newest = migrations.empty() ? 0 : migrations.back().version;
  if (version > newest) {
    throw Error(ErrorCode::unavailable, "database schema version " + std::to_string(version) +
                                            " is newer than this server (" +
                                            std::to_string(newest) + ")");
  }
  for (const Migration& migration : migrations) {
    if (migration.version <= version) continue;
    Transaction transaction(db);
    db.execute(std::string(migration.sql));
    // PRAGMA takes no bound parameters; the version is our own integer.
    db.execute("PRAGMA user_version = " + std::to_string(migration.version));
    transaction.commit();
    version = migration.version;
  }
  return version;
}

}  // namespace vp::server
