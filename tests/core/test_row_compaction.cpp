// compact_nonzeros against a plain reference, on the vector kernel the CPU picks and (run again
// with VP_SCALAR_KERNELS=1, see CMakeLists.txt) on the scalar one.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "visibility/row_compaction.h"

namespace vp {
namespace {

struct Sparse {
  std::vector<std::uint32_t> indices;
  std::vector<float> values;
};

Sparse reference(const std::vector<float>& dense, std::size_t begin, std::size_t end) {
  Sparse s;
  for (std::size_t i = begin; i < end; ++i) {
    if (dense[i] > 0.0f) {
      s.indices.push_back(static_cast<std::uint32_t>(i));
      s.values.push_back(dense[i]);
    }
  }
  return s;
}

TEST(RowCompaction, MovesEveryPositiveEntryInOrderAndClearsTheRange) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t n = 1 + rng() % 300;
    const double fill = (trial % 5) / 4.0;  // empty, sparse, half, dense, full
    std::vector<float> dense(n, 0.0f);
    std::uniform_real_distribution<float> value(1e-30f, 4.0f);
    for (float& d : dense) {
      if (std::uniform_real_distribution<double>(0, 1)(rng) < fill) d = value(rng);
    }
    // Ranges that start and end anywhere, not only on whole lines of 16.
    const std::size_t begin = rng() % n;
    const std::size_t end = begin + rng() % (n - begin + 1);
    const Sparse expected = reference(dense, begin, end);
    const std::vector<float> before = dense;

    // Guard values after the room the caller reserves must survive.
    const std::size_t room = expected.indices.size() + kCompactionSlack;
    std::vector<std::uint32_t> indices(room + 4, 0xdeadbeefu);
    std::vector<float> values(room + 4, -1.0f);
    const std::size_t k = compact_nonzeros(dense.data(), begin, end, indices.data(), values.data());

    ASSERT_EQ(k, expected.indices.size()) << "trial " << trial;
    for (std::size_t j = 0; j < k; ++j) {
      EXPECT_EQ(indices[j], expected.indices[j]);
      EXPECT_EQ(values[j], expected.values[j]);
    }
    for (std::size_t j = room; j < indices.size(); ++j) {
      EXPECT_EQ(indices[j], 0xdeadbeefu) << "wrote past the slack";
      EXPECT_EQ(values[j], -1.0f);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const bool inside = i >= begin && i < end;
      EXPECT_EQ(dense[i], inside ? 0.0f : before[i]) << "entry " << i;
    }
  }
}

TEST(RowCompaction, KeepsTheSmallestPositiveValues) {
  std::vector<float> dense(40, 0.0f);
  dense[3] = 1e-45f;  // denormal: still a visible triangle
  dense[17] = 1e-38f;
  dense[39] = 2.0f;
  std::vector<std::uint32_t> indices(3 + kCompactionSlack);
  std::vector<float> values(3 + kCompactionSlack);
  ASSERT_EQ(compact_nonzeros(dense.data(), 0, 40, indices.data(), values.data()), 3u);
  EXPECT_EQ(indices[0], 3u);
  EXPECT_EQ(indices[1], 17u);
  EXPECT_EQ(indices[2], 39u);
}

}  // namespace
}  // namespace vp
