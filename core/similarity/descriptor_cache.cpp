#include "similarity/descriptor_cache.h"

#include <algorithm>
#include <fstream>
#include <iterator>

#include "common/error.h"

namespace vp {

namespace {

constexpr std::uint8_t cache_magic[4] = {'V', 'P', 'D', 'C'};
// Version 2 holds descriptors of version 3 (descriptor.h). A file of version 1, whose records
// have an unstability sphere of another measure, is read as an empty cache: its models are
// computed again and the file rewritten on save.
constexpr std::uint8_t cache_version = 2;

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::bad_input, "cannot read " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The settings part of a key: a hash of the encoded settings fields.
std::uint64_t settings_hash(const ChannelSettings& s) {
  const double fields[] = {static_cast<double>(s.viewpoints),
                           s.sphere_radius,
                           static_cast<double>(s.visibility.estimator),
                           static_cast<double>(s.visibility.width),
                           static_cast<double>(s.visibility.height),
                           static_cast<double>(s.visibility.object_samples),
                           static_cast<double>(s.input)};
  return fnv1a_64({reinterpret_cast<const std::uint8_t*>(fields), sizeof fields});
}

void put64(std::vector<std::uint8_t>& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

std::uint64_t get64(std::span<const std::uint8_t> bytes, std::size_t at) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8; ++i) v |= std::uint64_t{bytes[at + i]} << (8 * i);
  return v;
}

}  // namespace

DescriptorCache::DescriptorCache(std::filesystem::path path) : path_(std::move(path)) {
  if (!std::filesystem::exists(path_)) return;
  const std::vector<std::uint8_t> bytes = read_bytes(path_);
  const auto corrupt = [&] {
    return Error(ErrorCode::bad_input, "descriptor cache " + path_.string() + " is corrupt");
  };
  if (bytes.size() < 5 || !std::equal(cache_magic, cache_magic + 4, bytes.begin()) ||
      bytes[4] == 0 || bytes[4] > cache_version) {
    throw corrupt();
  }
  if (bytes[4] < cache_version) return;
  // Records: content hash (8), length (8), descriptor bytes.
  for (std::size_t at = 5; at < bytes.size();) {
    if (bytes.size() - at < 16) throw corrupt();
    const std::uint64_t content = get64(bytes, at), length = get64(bytes, at + 8);
    at += 16;
    if (length > bytes.size() - at) throw corrupt();
    std::vector<std::uint8_t> record(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                                     bytes.begin() + static_cast<std::ptrdiff_t>(at + length));
    at += length;
    const Descriptor d = decode_descriptor(record);  // validates: throws bad_input
    entries_[{content, settings_hash(d.settings)}] = std::move(record);
  }
}

std::optional<Descriptor> DescriptorCache::find(std::uint64_t content_hash,
                                                const ChannelSettings& settings) const {
  const auto it = entries_.find({content_hash, settings_hash(settings)});
  if (it == entries_.end()) return std::nullopt;
  Descriptor d = decode_descriptor(it->second);
  if (!same_descriptor_settings(d.settings, settings)) return std::nullopt;
  return d;
}

void DescriptorCache::insert(std::uint64_t content_hash, const Descriptor& descriptor) {
  entries_[{content_hash, settings_hash(descriptor.settings)}] = encode_descriptor(descriptor);
}

void DescriptorCache::save() const {
  std::vector<std::uint8_t> out(cache_magic, cache_magic + 4);
  out.push_back(cache_version);
  for (const auto& [key, record] : entries_) {
    put64(out, key.first);
    put64(out, record.size());
    out.insert(out.end(), record.begin(), record.end());
  }
  const std::filesystem::path temporary = path_.string() + ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size()));
    if (!file) throw Error(ErrorCode::bad_input, "cannot write " + temporary.string());
  }
  std::filesystem::rename(temporary, path_);
}

std::uint64_t file_content_hash(const std::filesystem::path& path) {
  return fnv1a_64(read_bytes(path));
}

}  // namespace vp
