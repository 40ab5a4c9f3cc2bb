#pragma once
// SQLite failures by kind since start: what /healthz judges the store by and /metrics counts.
#include <cstdint>
#include <string>

namespace vp::server {

/// Constraint violations are answers (409), not store errors, and are not counted.
struct StoreErrorCounts {
  std::uint64_t corrupt = 0;  ///< SQLITE_CORRUPT, SQLITE_NOTADB: a damaged file
  std::uint64_t io = 0;       ///< SQLITE_IOERR, SQLITE_CANTOPEN, SQLITE_READONLY, ...
  std::uint64_t full = 0;     ///< SQLITE_FULL: the disk (or the database's page limit) is full
  std::uint64_t busy = 0;     ///< SQLITE_BUSY, SQLITE_LOCKED after the busy timeout
  std::uint64_t other = 0;    ///< any other failure (a bug, or a schema someone changed)
  std::string last_damage;    ///< message of the last corrupt or I/O failure, if any

  StoreErrorCounts& operator+=(const StoreErrorCounts& more) {
    corrupt += more.corrupt;
    io += more.io;
    full += more.full;
    busy += more.busy;
    other += more.other;
    if (!more.last_damage.empty()) last_damage = more.last_damage;
    return *this;
  }
};

}  // namespace vp::server
