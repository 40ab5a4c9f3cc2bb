#include <gtest/gtest.h>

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
  for (std::size_t i = 0; i < viewpoints; ++i) {
    d.vmi.push_back(0.01f * static_cast<float>(i) + 0.125f);
    d.saliency.push_back(1.0f / static_cast<float>(i + 1));
  }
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
  EXPECT_EQ(bytes.size(), 34u + 8u * 162u + 4u);  // float32 values: compact
  const Descriptor back = decode_descriptor(bytes);
  EXPECT_EQ(back.vmi, d.vmi);
  EXPECT_EQ(back.saliency, d.saliency);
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
  EXPECT_EQ(found->vmi, d.vmi);
  EXPECT_FALSE(reopened.find(1235, d.settings).has_value());
  ChannelSettings other = d.settings;
  other.visibility.width = 640;
  EXPECT_FALSE(reopened.find(1234, other).has_value());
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
