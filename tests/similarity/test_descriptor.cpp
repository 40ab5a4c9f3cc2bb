#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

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
  auto v1 = w.out;
  w.little(record_checksum(v1));
  const Descriptor back = decode_descriptor(w.out);
  ASSERT_EQ(back.spheres.size(), 2u);
  EXPECT_TRUE(
      std::ranges::equal(back.sphere(SphereKind::saliency), d.sphere(SphereKind::saliency)));
  EXPECT_EQ(back.settings.input, InputDistribution::uniform);

  v1[4] = 9;  // version 9
  v1.resize(v1.size());
  const auto crc = record_checksum(v1);
  for (int i = 0; i < 4; ++i) v1.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
  try {
    decode_descriptor(v1);
    FAIL() << "version 9 was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::bad_input);
    EXPECT_NE(std::string(e.what()).find("unsupported version 9"), std::string::npos) << e.what();
  }
}

TEST(DescriptorCache, RejectsACorruptFile) {
  const auto dir = test::temporary_directory("descriptor_cache_corrupt");
  const auto file = dir / "cache.bin";
  {
    DescriptorCache cache(file);
    cache.insert(1, sample_descriptor());
    cache.save();
  }
  std::filesystem::resize_file(file, std::filesystem::file_size(file) - 10);
  EXPECT_THROW(DescriptorCache{file}, Error);
}

}  // namespace
}  // namespace vp
