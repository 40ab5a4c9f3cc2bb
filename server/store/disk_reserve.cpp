#include "store/disk_reserve.h"

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>

namespace vp::server {

DiskReserve::DiskReserve(const std::string& database_path) {
  if (database_path.empty() || database_path == ":memory:") return;
  path_ = database_path + "-reserve";
}

bool DiskReserve::release() {
  std::error_code ec;
  return !path_.empty() && std::filesystem::remove(path_, ec);
}

void DiskReserve::restore() {
  std::error_code ec;
  if (path_.empty() || std::filesystem::file_size(path_, ec) == kBytes) return;
  const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return;
  // Allocated blocks, not a sparse file: the space must really be there to give back.
  const bool taken = ::posix_fallocate(fd, 0, static_cast<off_t>(kBytes)) == 0;
  ::close(fd);
  if (!taken) std::filesystem::remove(path_, ec);  // no room now: try again later
}

}  // namespace vp::server
