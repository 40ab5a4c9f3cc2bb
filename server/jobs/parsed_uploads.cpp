#include "jobs/parsed_uploads.h"

namespace vp::server {

std::size_t ParsedUploads::bytes_of(const LoadedMesh& mesh) {
  return mesh.mesh.vertices.capacity() * sizeof(Vec3) +
         mesh.mesh.triangles.capacity() * sizeof(Triangle);
}

bool ParsedUploads::put(std::int64_t job, std::shared_ptr<const LoadedMesh> mesh) {
  if (!mesh) return false;
  const std::size_t bytes = bytes_of(*mesh);
  const std::lock_guard lock(mutex_);
  if (meshes_.count(job) != 0 || held_ + bytes > budget_) return false;
  held_ += bytes;
  meshes_.emplace(job, std::move(mesh));
  return true;
}

std::shared_ptr<const LoadedMesh> ParsedUploads::take(std::int64_t job) {
  const std::lock_guard lock(mutex_);
  const auto it = meshes_.find(job);
  if (it == meshes_.end()) return nullptr;
  std::shared_ptr<const LoadedMesh> mesh = std::move(it->second);
  meshes_.erase(it);
  held_ -= bytes_of(*mesh);
  return mesh;
}

std::size_t ParsedUploads::held_bytes() const {
  const std::lock_guard lock(mutex_);
  return held_;
}

}  // namespace vp::server
