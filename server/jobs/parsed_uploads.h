#pragma once
// Meshes the upload route has already loaded and validated, held for the local worker that runs
// their job, so the file is parsed once per ingestion rather than twice (the route must parse it to
// refuse a bad file with the loader's reason; at ~1M triangles that parse is ~1.3 s). Within a
// byte budget: past it, or after a restart, or for a shared store's queue (any node may claim the
// job), the worker parses the stored upload as before, and the mesh is the same either way (the
// same bytes, format and load settings).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>

#include "mesh/load_mesh.h"

namespace vp::server {

/// The budget the server gives it: a few uploads of a million triangles (~20 MB each).
inline constexpr std::size_t kParsedUploadsBudget = std::size_t{512} << 20;

class ParsedUploads {
 public:
  /// `budget`: most bytes of meshes held at once.
  explicit ParsedUploads(std::size_t budget) : budget_(budget) {}

  /// Holds the mesh of job `job` unless that would pass the budget; whether it is held.
  bool put(std::int64_t job, std::shared_ptr<const LoadedMesh> mesh);
  /// The mesh held for `job` (then no longer held), or null.
  std::shared_ptr<const LoadedMesh> take(std::int64_t job);
  /// Bytes held now.
  std::size_t held_bytes() const;

  /// What a mesh occupies: its vertex and triangle arrays.
  static std::size_t bytes_of(const LoadedMesh& mesh);

 private:
  std::size_t budget_;
  mutable std::mutex mutex_;
  std::size_t held_ = 0;
  std::unordered_map<std::int64_t, std::shared_ptr<const LoadedMesh>> meshes_;
};

}  // namespace vp::server
