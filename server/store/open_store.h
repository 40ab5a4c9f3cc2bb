#pragma once
// The store a --db value names: postgresql://USER@HOST:PORT/DBNAME (or postgres://) a shared
// PostgreSQL database, anything else an SQLite file (or ":memory:").
#include <memory>
#include <string>

#include "store/store.h"

namespace vp::server {

bool is_postgres_url(const std::string& database);

/// Opens (and migrates) the store; throws vp::Error as the back end's constructor does.
std::unique_ptr<Store> open_store(const std::string& database);

}  // namespace vp::server
