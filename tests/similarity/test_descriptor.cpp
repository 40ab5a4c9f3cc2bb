#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/error.h"
#include "similarity/descriptor.h"
#include "similarity/descriptor_cache.h"
#include "support/test_paths.h"

namespace vp {
namespace {

Descriptor sample_descriptor(std::size_t viewpoints = 162) {
  Descriptor d;
  d.settings.viewpoints = viewpoints;
  d.settings.visibility.width = 160;
  d.settings.visibility.height = 120;
  d.settings.input = InputDistribution::uniform;
  std::vector<float> vmi, saliency, area;
  for (std::size_t i = 0; i < viewpoints; ++i) {
    vmi.push_back(0.01f * static_cast<float>(i) + 0.125f);
    saliency.push_back(1.0f / static_cast<float>(i + 1));
    area.push_back(static_cast<float>(i % 7));
  }
  d.set(SphereKind::area, area);  // out of kind order on purpose
  d.set(SphereKind::vmi, vmi);
  d.set(SphereKind::saliency, saliency);
  return d;
}

ErrorCode decode_error(std::span<const std::uint8_t> bytes) {
  try {
    decode_descriptor(bytes);
  } catch (const Error& e) {
    return e.code();
  }
  return ErrorCode::internal;
}

// The same bytes as another version: version and checksum rewritten.
std::vector<std::uint8_t> as_version(std::vector<std::uint8_t> bytes, std::uint8_t version) {
  bytes[4] = version;
  const std::size_t body = bytes.size() - 4;
  const std::uint32_t crc = record_checksum(std::span(bytes).first(body));
  for (std::size_t i = 0; i < 4; ++i) bytes[body + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  return bytes;
}

TEST(DescriptorBinary, RoundTripsExactly) {
  const Descriptor d = sample_descriptor();
  const auto bytes = encode_descriptor(d);
  // Header 34, sphere count 1, per sphere a kind byte and float32 values, checksum 4: compact.
  EXPECT_EQ(bytes.size(), 34u + 1u + 3u * (1u + 4u * 162u) + 4u);
  const Descriptor back = decode_descriptor(bytes);
  ASSERT_EQ(back.spheres.size(), 3u);
  EXPECT_EQ(back.spheres[0].kind, SphereKind::vmi);
  EXPECT_EQ(back.spheres[2].kind, SphereKind::area);
  for (SphereKind kind : {SphereKind::vmi, SphereKind::saliency, SphereKind::area}) {
    EXPECT_TRUE(std::ranges::equal(back.sphere(kind), d.sphere(kind)));
  }
  EXPECT_FALSE(back.has(SphereKind::unstability));
  EXPECT_THROW(back.sphere(SphereKind::unstability), Error);
  EXPECT_TRUE(same_descriptor_settings(back.settings, d.settings));
  EXPECT_EQ(back.sphere_level(), 2);
}

TEST(DescriptorBinary, RejectsTruncatedBytes) {
  const auto bytes = encode_descriptor(sample_descriptor());
  for (std::size_t size : {std::size_t{0}, std::size_t{3}, std::size_t{20}, bytes.size() - 1}) {
    EXPECT_EQ(decode_error(std::span(bytes).first(size)), ErrorCode::bad_input) << size;
  }
  auto longer = bytes;
  longer.push_back(0);
  EXPECT_EQ(decode_error(longer), ErrorCode::bad_input);
}

TEST(DescriptorBinary, RejectsAnyFlippedByte) {
  const auto bytes = encode_descriptor(sample_descriptor(42));
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    auto corrupt = bytes;
    corrupt[i] ^= 0x5a;
    EXPECT_EQ(decode_error(corrupt), ErrorCode::bad_input) << "byte " << i;
  }
}

TEST(DescriptorCache, StoresAndFindsByContentAndSettings) {
  const auto dir = test::temporary_directory("descriptor_cache");
  const auto file = dir / "cache.bin";
  const Descriptor d = sample_descriptor();
  {
    DescriptorCache cache(file);
    EXPECT_EQ(cache.size(), 0u);
    cache.insert(1234, d);
    cache.save();
  }
  DescriptorCache reopened(file);
  ASSERT_EQ(reopened.size(), 1u);
  const auto found = reopened.find(1234, d.settings);
  ASSERT_TRUE(found.has_value());
  EXPECT_TRUE(std::ranges::equal(found->sphere(SphereKind::vmi), d.sphere(SphereKind::vmi)));
  EXPECT_FALSE(reopened.find(1235, d.settings).has_value());
  ChannelSettings other = d.settings;
  other.visibility.width = 640;
  EXPECT_FALSE(reopened.find(1234, other).has_value());
}

// Version 1 (the VMI and saliency spheres only), as earlier builds wrote it, still reads; a
// version this build does not know is refused by name.
TEST(DescriptorBinary, ReadsVersionOneAndRefusesUnknownVersions) {
  const Descriptor d = sample_descriptor(12);
  ByteWriter w;
  const std::uint8_t magic[4] = {'V', 'P', 'S', 'D'};
  w.bytes(magic, 4);
  w.little(std::uint16_t{1});
  w.little(std::uint8_t{0});  // level 0: 12 viewpoints
  w.little(std::uint8_t{0});
  w.little(std::uint8_t{1});  // uniform input
  w.little(std::uint8_t{0});
  w.little(std::uint32_t{160});
  w.little(std::uint32_t{120});
  w.little(std::uint32_t{16});
  w.real64(3.0);
  w.little(std::uint32_t{12});
  for (float v : d.sphere(SphereKind::vmi)) w.real32(v);
  for (float v : d.sphere(SphereKind::saliency)) w.real32(v);
  w.little(record_checksum(w.out));
  const Descriptor back = decode_descriptor(w.out);
  ASSERT_EQ(back.spheres.size(), 2u);
  EXPECT_TRUE(
      std::ranges::equal(back.sphere(SphereKind::saliency), d.sphere(SphereKind::saliency)));
  EXPECT_EQ(back.settings.input, InputDistribution::uniform);

  try {
    decode_descriptor(as_version(w.out, 9));
    FAIL() << "version 9 was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::bad_input);
    EXPECT_NE(std::string(e.what()).find("unsupported version 9"), std::string::npos) << e.what();
  }
}

// Version 2's unstability sphere was U(v) on the triangles, another measure than version 3's: it
// is left out, so the record lacks it (and is recomputed); its other spheres read as they were.
TEST(DescriptorBinary, VersionTwoUnstabilityIsNotRead) {
  Descriptor d = sample_descriptor();
  d.set(SphereKind::unstability, std::vector<float>(162, 0.5f));
  const auto bytes = encode_descriptor(d);
  ASSERT_EQ(bytes[4], descriptor_format_version);
  EXPECT_TRUE(decode_descriptor(bytes).has(SphereKind::unstability));
  const Descriptor older = decode_descriptor(as_version(bytes, 2));
  EXPECT_FALSE(older.has(SphereKind::unstability));
  ASSERT_EQ(older.spheres.size(), 3u);
  EXPECT_TRUE(std::ranges::equal(older.sphere(SphereKind::area), d.sphere(SphereKind::area)));
  // A version-2 record of the unstability sphere alone has nothing this build reads.
  Descriptor alone;
  alone.settings = d.settings;
  alone.set(SphereKind::unstability, std::vector<float>(162, 0.5f));
  EXPECT_EQ(decode_error(as_version(encode_descriptor(alone), 2)), ErrorCode::bad_input);
}

// A cache file in a new directory holding sample_descriptor() under `hash`.
std::filesystem::path cache_of_one(const char* directory, std::uint64_t hash) {
  const auto file = test::temporary_directory(directory) / "cache.bin";
  DescriptorCache cache(file);
  cache.insert(hash, sample_descriptor());
  cache.save();
  return file;
}

// A cache file of version 1 held version-2 descriptors: read as empty (computed again), and the
// next save writes the current version.
TEST(DescriptorCache, AnOlderCacheVersionIsEmpty) {
  const auto file = cache_of_one("descriptor_cache_older", 7);
  std::vector<char> bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  ASSERT_EQ(bytes[4], 2);
  bytes[4] = 1;
  std::ofstream(file, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  DescriptorCache older(file);
  EXPECT_EQ(older.size(), 0u);
  EXPECT_FALSE(older.find(7, sample_descriptor().settings).has_value());
  bytes[4] = 3;  // newer than this build: refused
  std::ofstream(file, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  EXPECT_THROW(DescriptorCache{file}, Error);
}

TEST(DescriptorCache, RejectsACorruptFile) {
  const auto file = cache_of_one("descriptor_cache_corrupt", 1);
  std::filesystem::resize_file(file, std::filesystem::file_size(file) - 10);
  EXPECT_THROW(DescriptorCache{file}, Error);
}

}  // namespace
}  // namespace vp
