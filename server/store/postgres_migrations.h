#pragma once
// The PostgreSQL schema: the numbered files of schema/sql/postgresql (embedded at build time),
// applied in order, each in its own transaction, under an advisory lock so that nodes starting
// together apply them once; the table schema_version records the last one applied.
#include <span>

#include <pqxx/pqxx>

#include "store/migrations.h"

namespace vp::server {

/// The PostgreSQL migrations compiled into the server, ascending by version.
std::span<const Migration> embedded_postgres_migrations();

/// Applies every migration newer than the database's version; returns the resulting version. A
/// database newer than the server is refused (vp::Error(conflict)).
int apply_postgres_migrations(pqxx::connection& connection, std::span<const Migration> migrations =
                                                                embedded_postgres_migrations());

}  // namespace vp::server
