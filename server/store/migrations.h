#pragma once
// Schema migrations: the numbered files of schema/sql (embedded at build time), applied in order at
// start-up inside one transaction each; PRAGMA user_version records the last one applied.
#include <span>
#include <string_view>

#include "store/database.h"

namespace vp::server {

struct Migration {
  int version;            ///< NNN of schema/sql/NNN_name.sql
  std::string_view name;  ///< file name
  std::string_view sql;
};

/// The migrations compiled into the server, ascending by version.
std::span<const Migration> embedded_migrations();

/// Applies every migration newer than the database's user_version; returns the resulting version.
/// A database newer than the server (user_version above the last migration) is refused.
int apply_migrations(Database& db, std::span<const Migration> migrations = embedded_migrations());

/// The database's PRAGMA user_version.
int schema_version(Database& db);

}  // namespace vp::server
