#pragma once
// A file of descriptors keyed by the content hash of the mesh file they came from and by their
// settings, so that a second `map` or `eval` over the same files only registers.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "similarity/descriptor.h"

namespace vp {

class DescriptorCache {
 public:
  /// Reads the cache file; a missing file, or one of an older version (descriptor_cache.cpp), is an
  /// empty cache. Throws bad_input when it is corrupt or of a newer version.
  explicit DescriptorCache(std::filesystem::path path);

  std::optional<Descriptor> find(std::uint64_t content_hash, const ChannelSettings& settings) const;
  void insert(std::uint64_t content_hash, const Descriptor& descriptor);
  std::size_t size() const { return entries_.size(); }
  /// Writes the file (to a temporary next to it, then renamed, so a crash never leaves half a
  /// file).
  void save() const;

 private:
  std::filesystem::path path_;
  // (content hash, settings hash) -> encoded descriptor
  std::map<std::pair<std::uint64_t, std::uint64_t>, std::vector<std::uint8_t>> entries_;
};

/// 64-bit FNV-1a of a file's bytes. Throws bad_input when it cannot be read.
std::uint64_t file_content_hash(const std::filesystem::path& path);

}  // namespace vp
