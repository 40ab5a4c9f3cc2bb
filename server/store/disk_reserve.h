#pragma once
// A little disk space kept aside next to the database (PATH-reserve, 1 MiB allocated), so that a
// deletion can still be written when the disk is full: a deletion only frees pages, but SQLite
// must first append them to the WAL, and on a full disk that append fails like any write. The
// store gives the reserve back for the deletion and takes it again when there is room.
#include <cstddef>
#include <string>

namespace vp::server {

class DiskReserve {
 public:
  static constexpr std::size_t kBytes = 1 << 20;

  /// The reserve of this database ("" or ":memory:": none); taken by restore().
  explicit DiskReserve(const std::string& database_path);
  /// Frees the reserve for the next write; false when there was none to free.
  bool release();
  /// Takes the reserve again if it is missing and there is room now.
  void restore();

 private:
  std::string path_;
};

}  // namespace vp::server
