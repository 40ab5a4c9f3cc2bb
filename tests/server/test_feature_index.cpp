// The in-memory index: FLANN's sharded linear index finds the same neighbours as brute force after
// inserts (in runs of any length across the shards), deletes and rebuilds, though it scans rows in
// binary16; the model index gives back what it was given (exactly in float32, within binary16
// rounding when compact), across replacements, removals and compaction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <set>
#include <thread>
#if defined(__x86_64__)
#include <xmmintrin.h>
#endif

#include "common/error.h"
#include "index/feature_distance.h"
#include "index/feature_index.h"
#include "index/half_float.h"
#include "index/model_index.h"
#include "model_names.h"
#include "similarity/synthetic_spheres.h"

namespace vp::server {
namespace {

using vp::test::named;

std::vector<float> random_rows(std::size_t count, std::size_t dimension, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<float> normal;
  std::vector<float> rows(count * dimension);
  for (float& x : rows) x = normal(random);
  return rows;
}

double distance(const float* a, const float* b, std::size_t dimension) {
  double sum = 0;
  for (std::size_t i = 0; i < dimension; ++i) sum += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
  return std::sqrt(sum);
}

// The sum of the Euclidean distances of blocks of `block` entries (0: one block).
double summed_distance(const float* a, const float* b, std::size_t dimension, std::size_t block) {
  if (block == 0) return distance(a, b, dimension);
  double total = 0;
  for (std::size_t at = 0; at < dimension; at += block) total += distance(a + at, b + at, block);
  return total;
}

// The k nearest live points by brute force, nearest first (ties by point number).
std::vector<std::size_t> brute_force(const std::vector<float>& rows, std::size_t dimension,
                                     const std::set<std::size_t>& removed, const float* query,
                                     std::size_t k, std::size_t block = 0) {
  std::vector<std::pair<double, std::size_t>> scored;
  for (std::size_t p = 0; p < rows.size() / dimension; ++p) {
    if (!removed.count(p)) {
      scored.emplace_back(summed_distance(&rows[p * dimension], query, dimension, block), p);
    }
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < std::min(k, scored.size()); ++i) out.push_back(scored[i].second);
  return out;
}

std::vector<std::size_t> points_of(const std::vector<std::pair<std::size_t, double>>& found) {
  std::vector<std::size_t> out;
  for (const auto& [point, d] : found) out.push_back(point);
  return out;
}

// The prefilter's distance of one block is the Euclidean distance for every length (the lanes, the
// four-wide step and the scalar tail) through the vector kernel. Run again on the scalar twin
// (VP_SCALAR_KERNELS, CMakeLists).
TEST(FeatureDistance, OneBlockIsTheEuclideanDistanceAtEveryLength) {
  for (std::size_t size = 0; size <= 50; ++size) {
    const std::vector<float> a = random_rows(1, size, 7 + static_cast<unsigned>(size));
    const std::vector<float> b = random_rows(1, size, 1000 + static_cast<unsigned>(size));
    const double expected = size == 0 ? 0.0 : distance(a.data(), b.data(), size);
    EXPECT_NEAR(block_distance(a.data(), b.data(), size, 0), expected, 1e-5 * (1 + expected))
        << size;
    EXPECT_NEAR(block_distance(a.data(), b.data(), size, size), expected, 1e-5 * (1 + expected))
        << size;
    EXPECT_EQ(block_distance(a.data(), a.data(), size, 0), 0.0f) << size;
  }
}

// The scan's binary16 distance of rows of one block is the squared Euclidean distance of the
// rounded rows, at every length (the F16C lanes, the four-wide step, the scalar tail; the scalar
// twin again).
TEST(FeatureDistance, HalfIsTheSquaredDistanceOfTheRoundedRows) {
  const InterleavedL2 l2(1);
  for (std::size_t size = 0; size <= 50; ++size) {
    const std::vector<float> a = random_rows(1, size, 70 + static_cast<unsigned>(size));
    const std::vector<float> b = random_rows(1, size, 900 + static_cast<unsigned>(size));
    std::vector<std::uint16_t> ha, hb;
    double expected = 0;
    for (std::size_t j = 0; j < size; ++j) {
      ha.push_back(float_to_half(a[j]));
      hb.push_back(float_to_half(b[j]));
      const double gap = double(half_to_float(ha[j])) - half_to_float(hb[j]);
      expected += gap * gap;
    }
    EXPECT_NEAR(l2(ha.data(), hb.data(), size), expected, 1e-5 * (1 + expected)) << size;
    EXPECT_EQ(l2(ha.data(), ha.data(), size), 0.0f) << size;
  }
  // Subnormal halves, the largest finite ones and signed zeros widen exactly too: each value alone
  // in a row of zeros, at every position (the eight lanes, the four, the scalar tail).
  const std::vector<float> edge{5.9604645e-08f, -3.0e-5f, 6.0e-5f, 65504.0f, -65504.0f,
                                -0.0f,          1.0e-7f,  -2.5f,   1000.0f,  0.5f,
                                -6.1e-5f,       1.0e-6f,  7.0e-6f};
  const std::vector<std::uint16_t> zeros(edge.size(), float_to_half(0.0f));
  for (std::size_t at = 0; at < edge.size(); ++at) {
    for (const float x : edge) {
      std::vector<std::uint16_t> row = zeros;
      row[at] = float_to_half(x);
      const double widened = half_to_float(row[at]);
      EXPECT_EQ(l2(row.data(), zeros.data(), row.size()), static_cast<float>(widened * widened))
          << x << " at " << at;
    }
  }
}

// The block distance (a comparer's spheres, each on its own rotation) is the sum of the blocks'
// Euclidean distances for every block length and count, on floats, and on binary16 rows
// interleaved as the scan reads them (the rounded rows' distance); one block of the whole row is
// the Euclidean distance.
TEST(FeatureDistance, BlockDistanceSumsTheBlocksEuclideanDistances) {
  for (std::size_t block = 1; block <= 17; ++block) {
    for (std::size_t blocks : {1, 2, 4, 8}) {
      const std::size_t size = block * blocks;
      const std::vector<float> a = random_rows(1, size, 31 + static_cast<unsigned>(size));
      const std::vector<float> b = random_rows(1, size, 530 + static_cast<unsigned>(size));
      const double expected = summed_distance(a.data(), b.data(), size, block);
      EXPECT_NEAR(block_distance(a.data(), b.data(), size, block), expected, 1e-5 * (1 + expected))
          << block << " x " << blocks;
      EXPECT_EQ(block_distance(a.data(), a.data(), size, block), 0.0f);
      std::vector<std::uint16_t> ha(size), hb(size);  // interleaved: (j, k) at j * blocks + k
      std::vector<float> ra(size), rb(size);          // the rounded rows, by blocks
      for (std::size_t i = 0; i < size; ++i) {
        const std::size_t at = i % block * blocks + i / block;
        ha[at] = float_to_half(a[i]);
        hb[at] = float_to_half(b[i]);
        ra[i] = half_to_float(ha[at]);
        rb[i] = half_to_float(hb[at]);
      }
      // (One block: its square, the same order.)
      const double rounded = summed_distance(ra.data(), rb.data(), size, block);
      const double scanned = blocks == 1 ? rounded * rounded : rounded;
      EXPECT_NEAR(InterleavedL2(blocks)(ha.data(), hb.data(), size), scanned, 1e-5 * (1 + scanned))
          << block << " x " << blocks;
      EXPECT_EQ(InterleavedL2(blocks)(ha.data(), ha.data(), size), 0.0f);
      if (blocks > 1) {
        EXPECT_GT(rounded, distance(ra.data(), rb.data(), size));  // above the whole row's L2
      }
    }
  }
}

// Rows of blocks: the index ranks by the blocks' summed distances, exactly as brute force, for rows
// far apart and for rows binary16 cannot tell apart (its widening margin covers every block's
// rounding).
void rows_of_blocks_rank_by_their_distances(std::size_t dimension, std::size_t block) {
  std::vector<float> rows = random_rows(700, dimension, 21);
  std::vector<float> close = rows;  // rows 1000 + 0.01 x: binary16 steps are 0.5 there
  for (float& x : close) x = 1000 + 0.01f * x;
  for (const std::vector<float>* set : {&rows, &close}) {
    FeatureIndex index(dimension, 64, block);
    index.add(set->data(), 300);
    index.add(set->data() + 300 * dimension, 400);
    std::set<std::size_t> removed{3, 64, 65, 400};
    for (std::size_t p : removed) index.remove(p);
    const auto queries = random_rows(8, dimension, 22);
    for (std::size_t q = 0; q < 8; ++q) {
      std::vector<float> query(queries.begin() + static_cast<std::ptrdiff_t>(q * dimension),
                               queries.begin() + static_cast<std::ptrdiff_t>((q + 1) * dimension));
      if (set == &close) {  // every row's binary16 gap 0.5, its true gap ~0.45: ties to widen
        for (float& x : query) x = 1000.45f + 0.01f * x;
      }
      for (std::size_t k : {1, 10, 100}) {
        const auto found = index.nearest(query, k);
        // Brute force's order, up to ties within float rounding: the i-th found is as near as
        // brute force's i-th, and at its own distance.
        const auto expected = brute_force(*set, dimension, removed, query.data(), k, block);
        ASSERT_EQ(found.size(), expected.size());
        for (std::size_t i = 0; i < found.size(); ++i) {
          const double own =
              summed_distance(&(*set)[found[i].first * dimension], query.data(), dimension, block);
          const double theirs =
              summed_distance(&(*set)[expected[i] * dimension], query.data(), dimension, block);
          EXPECT_NEAR(own, theirs, 1e-6 * theirs) << k << " at " << i;
          EXPECT_NEAR(found[i].second, own, 1e-5 * own);
          EXPECT_EQ(removed.count(found[i].first), 0u);
        }
      }
    }
  }
}

TEST(FeatureIndex, RowsOfBlocksRankByTheBlocksSummedDistances) {
  // Four blocks (the default descriptor's), three (interleaved as four, one of zeros), seven (as
  // eight) and one (the Euclidean distance).
  for (const auto& [block, blocks] :
       std::vector<std::pair<std::size_t, std::size_t>>{{11, 4}, {5, 3}, {3, 7}, {13, 1}}) {
    SCOPED_TRACE(std::to_string(block) + " x " + std::to_string(blocks));
    const std::size_t dimension = blocks * block;
    rows_of_blocks_rank_by_their_distances(dimension, block == dimension ? 0 : block);
  }
  EXPECT_THROW(FeatureIndex(10, 64, 4), Error);  // blocks must divide the rows
}

// Rows apart by less than binary16 can tell (around 1000 its step is 0.5): the scan ranks them
// all alike, and only the float rows order them. The index must still give brute force's order
// and distances: it widens its scan until the rounding cannot have left a nearer row out.
TEST(FeatureIndex, RowsBinary16CannotTellApartStillComeInFloatOrder) {
  const std::size_t dimension = 12;
  std::vector<float> rows = random_rows(600, dimension, 11);
  for (std::size_t p = 0; p < 600; ++p) {
    for (std::size_t j = 0; j < dimension; ++j) {
      rows[p * dimension + j] = 1000 + 0.01f * rows[p * dimension + j];
    }
  }
  FeatureIndex index(dimension, 64);
  index.add(rows.data(), 600);
  std::vector<float> query(dimension, 1000.0f);
  query[0] = 1000.02f;
  for (std::size_t k : {1, 10, 100}) {
    const auto found = index.nearest(query, k);
    EXPECT_EQ(points_of(found), brute_force(rows, dimension, {}, query.data(), k)) << k;
    for (const auto& [point, d] : found) {
      EXPECT_NEAR(d, distance(&rows[point * dimension], query.data(), dimension), 1e-4);
    }
  }
}

TEST(FeatureIndex, EmptyIndexAnswersNothing) {
  FeatureIndex index(4);
  EXPECT_TRUE(index.nearest(std::vector<float>(4, 0.0f), 5).empty());
  EXPECT_EQ(index.size(), 0u);
  EXPECT_THROW(FeatureIndex(0), Error);
  EXPECT_THROW(FeatureIndex(4, 0), Error);
}

TEST(FeatureIndex, NearestMatchesBruteForceWithDistances) {
  const std::size_t dimension = 13;
  const auto rows = random_rows(500, dimension, 1);
  FeatureIndex index(dimension);
  index.add(rows.data(), 200);  // the first build, then points added to the tree
  index.add(rows.data() + 200 * dimension, 300);
  const auto queries = random_rows(20, dimension, 2);
  for (std::size_t q = 0; q < 20; ++q) {
    const float* query = &queries[q * dimension];
    const auto found = index.nearest(std::span(query, dimension), 25);
    EXPECT_EQ(points_of(found), brute_force(rows, dimension, {}, query, 25));
    for (const auto& [point, d] : found) {
      EXPECT_NEAR(d, distance(&rows[point * dimension], query, dimension), 1e-4);
    }
  }
  EXPECT_EQ(index.nearest(std::span(&queries[0], dimension), 10000).size(), 500u);
  EXPECT_THROW(index.nearest(std::vector<float>(3, 0.0f), 1), Error);
}

TEST(FeatureIndex, RemovalsAndRebuildsKeepMatchingBruteForce) {
  const std::size_t dimension = 8;
  const auto rows = random_rows(400, dimension, 3);
  FeatureIndex index(dimension);
  std::set<std::size_t> removed;
  for (std::size_t p = 0; p < 400; ++p) {
    index.add(&rows[p * dimension], 1);
    if (p % 3 == 1) {
      index.remove(p - 1);
      removed.insert(p - 1);
    }
  }
  EXPECT_EQ(index.size(), 400 - removed.size());
  const auto queries = random_rows(10, dimension, 4);
  for (int round = 0; round < 2; ++round) {
    for (std::size_t q = 0; q < 10; ++q) {
      const float* query = &queries[q * dimension];
      EXPECT_EQ(points_of(index.nearest(std::span(query, dimension), 15)),
                brute_force(rows, dimension, removed, query, 15));
    }
    index.rebuild();  // the same answers from a balanced tree
  }
}

TEST(FeatureIndex, UnevenRunsAcrossTheShardsAnswerAsOneScan) {
  // Runs that start and end anywhere among the shards, fewer points than shards in some, and as
  // many asked as there are points (more than any one shard holds).
  const std::size_t dimension = 5;
  const auto rows = random_rows(40, dimension, 6);
  FeatureIndex index(dimension, 3);  // chunks of 3: every shard holds some, in pieces
  std::size_t added = 0;
  for (std::size_t run : {1, 3, 7, 2, 13, 1, 9, 4}) {
    index.add(&rows[added * dimension], run);
    added += run;
  }
  ASSERT_EQ(added, 40u);
  std::set<std::size_t> removed{0, 8, 9, 17, 39};
  for (std::size_t p : removed) index.remove(p);
  const auto queries = random_rows(6, dimension, 7);
  for (int round = 0; round < 2; ++round) {
    for (std::size_t q = 0; q < 6; ++q) {
      const float* query = &queries[q * dimension];
      for (std::size_t k : {1, 3, 20, 35, 100}) {
        const auto found = index.nearest(std::span(query, dimension), k);
        EXPECT_EQ(points_of(found), brute_force(rows, dimension, removed, query, k)) << k;
      }
    }
    index.rebuild();  // removed points dropped from the scan, numbers kept
  }
  EXPECT_EQ(index.size(), 35u);
}

// Each shard is first asked for little more than its share of the nearest; when the nearest all
// lie in one shard, that shard must be asked again (and again) until the answer is one scan's.
TEST(FeatureIndex, NearestCrowdedIntoOneShardAnswerAsOneScan) {
  const std::size_t dimension = 6, chunk = 16, points = 2048;
  std::vector<float> rows = random_rows(points, dimension, 8);
  // Shard 0 holds chunks 0, 4, 8, ... (FeatureIndex deals chunks in turn to four shards): its
  // points lie near the origin, every other point far from it.
  for (std::size_t p = 0; p < points; ++p) {
    const float scale = p / chunk % 4 == 0 ? 0.01f : 10.0f;
    for (std::size_t j = 0; j < dimension; ++j) rows[p * dimension + j] *= scale;
  }
  // Two points tied with one of shard 0 at the same distance from every query: they come in
  // point order.
  for (std::size_t j = 0; j < dimension; ++j) {
    rows[17 * dimension + j] = rows[1 * dimension + j];
    rows[1000 * dimension + j] = rows[1 * dimension + j];
  }
  FeatureIndex index(dimension, chunk);
  index.add(rows.data(), points);
  const std::vector<float> query(dimension, 0.0f);
  for (std::size_t k : {1, 40, 200, 511, 512, 513, 700, 2048}) {
    EXPECT_EQ(points_of(index.nearest(query, k)), brute_force(rows, dimension, {}, query.data(), k))
        << k;
  }
}

TEST(HalfFloat, RoundsToNearestAndBack) {
  for (float x : {0.0f, 1.0f, -2.5f, 65504.0f, 6.103515625e-05f, 5.9604645e-08f}) {
    EXPECT_EQ(half_to_float(float_to_half(x)), x) << x;  // representable: exact
  }
  std::mt19937 random(5);
  std::normal_distribution<float> normal(0, 3);
  for (int i = 0; i < 10000; ++i) {
    const float x = normal(random);
    EXPECT_LE(std::abs(half_to_float(float_to_half(x)) - x), std::abs(x) * 0x1p-11f) << x;
  }
  EXPECT_TRUE(std::isinf(half_to_float(float_to_half(1e6f))));
  EXPECT_TRUE(std::isnan(half_to_float(float_to_half(std::nanf("")))));
  EXPECT_EQ(half_to_float(float_to_half(1e-9f)), 0.0f);
}

// Every half widens exactly (rounding it back gives the same bits; NaNs stay NaN), and to the same
// bits with flush-to-zero and denormals-are-zero set, as the visibility core leaves TBB's workers.
TEST(HalfFloat, EveryHalfWidensExactlyInAnyDenormalMode) {
  auto widened = [] {
    std::vector<float> out;
    for (std::uint32_t h = 0; h <= 0xffffu; ++h) {
      volatile std::uint16_t bits = static_cast<std::uint16_t>(h);  // computed at run time
      out.push_back(half_to_float(bits));
    }
    return out;
  };
  const std::vector<float> plain = widened();
  for (std::uint32_t h = 0; h <= 0xffffu; ++h) {
    const float x = plain[h];
    if ((h & 0x7c00u) == 0x7c00u && (h & 0x3ffu) != 0) {
      EXPECT_TRUE(std::isnan(x)) << h;
    } else {
      EXPECT_EQ(float_to_half(x), h) << h;
    }
  }
#if defined(__x86_64__)
  const unsigned mode = _mm_getcsr();
  _mm_setcsr(mode | 0x8040u);  // FTZ and DAZ
  const std::vector<float> flushing = widened();
  _mm_setcsr(mode);
  EXPECT_EQ(std::memcmp(plain.data(), flushing.data(), plain.size() * sizeof(float)), 0);
#endif
}

// Models of a comparer on 162 viewpoints (8 bands).
struct Models {
  Comparer comparer{2, SimilaritySettings{}};
  ViewpointSphere sphere = make_viewpoint_sphere(2);

  IndexedModel model(unsigned seed) const {
    const Descriptor d = test::synthetic_descriptor(sphere, seed, test::random_rotation(seed));
    return {named("m", seed), named("name ", seed), comparer.signature(d)};
  }
  std::vector<float> features(unsigned seed) const {
    return comparer.features(model(seed).signature);
  }
};

TEST(ModelIndex, GivesBackWhatItHolds) {
  const Models m;
  std::vector<std::size_t> bytes;
  for (auto precision : {CoefficientPrecision::float32, CoefficientPrecision::half}) {
    ModelIndex index(m.comparer, precision);
    for (unsigned seed = 0; seed < 10; ++seed) index.insert(m.model(seed));
    EXPECT_EQ(index.size(), 10u);
    bytes.push_back(index.memory_bytes());
    const IndexedModel original = m.model(3);
    const auto found = index.find("m3");
    ASSERT_TRUE(found);
    EXPECT_EQ(found->name, "name 3");
    ASSERT_EQ(found->signature.coefficients.size(), original.signature.coefficients.size());
    for (std::size_t i = 0; i < original.signature.coefficients.size(); ++i) {
      const float x = original.signature.coefficients[i];
      if (precision == CoefficientPrecision::float32) {
        EXPECT_EQ(found->signature.coefficients[i], x);
      } else {
        EXPECT_LE(std::abs(found->signature.coefficients[i] - x), std::abs(x) * 0x1p-11f + 1e-7f);
      }
    }
    // What registration compares: the same D (up to the rounding of half precision).
    EXPECT_NEAR(m.comparer.compare(found->signature, m.model(4).signature).d,
                m.comparer.compare(original.signature, m.model(4).signature).d,
                precision == CoefficientPrecision::half ? 1e-2 : 1e-9);
    EXPECT_FALSE(index.find("m99"));
  }
  EXPECT_LT(bytes[1], bytes[0]);
}

TEST(ModelIndex, NearestAreSortedByTheirFeatureDistance) {
  const Models m;
  ModelIndex index(m.comparer);
  std::vector<IndexedModel> batch;
  for (unsigned seed = 0; seed < 40; ++seed) batch.push_back(m.model(seed));
  index.insert(std::move(batch));
  const IndexedModel query = m.model(7);
  const std::vector<float> query_features = m.features(7);
  const auto near = index.nearest(query_features, 12);
  ASSERT_EQ(near.size(), 12u);
  EXPECT_EQ(near.front().id, "m7");
  EXPECT_NEAR(near.front().bound, 0, 1e-6);
  for (std::size_t i = 0; i < near.size(); ++i) {
    const auto held = m.features(static_cast<unsigned>(std::stoi(near[i].id.substr(1))));
    // The features' distance: one block per sphere when each takes its own rotation (the default).
    ASSERT_GT(m.comparer.feature_block(), 0u);
    EXPECT_NEAR(near[i].bound,
                summed_distance(held.data(), query_features.data(), held.size(),
                                m.comparer.feature_block()),
                1e-4);
    if (i > 0) {
      EXPECT_LE(near[i - 1].bound, near[i].bound);
    }
    // The bound is one: D is never below it.
    EXPECT_LE(near[i].bound, m.comparer.compare(query.signature, near[i].signature).d + 1e-6);
  }
}

TEST(ModelIndex, ReplacesRemovesAndCompacts) {
  const Models m;
  ModelIndex index(m.comparer);
  for (unsigned seed = 0; seed < 30; ++seed) index.insert(m.model(seed));
  IndexedModel renamed = m.model(5);
  renamed.name = "renamed";
  index.insert(renamed);  // the same id again: replaced
  EXPECT_EQ(index.size(), 30u);
  EXPECT_EQ(index.find("m5")->name, "renamed");
  // Removing more than a quarter compacts the storage; every model left is still found.
  for (unsigned seed = 0; seed < 20; ++seed) EXPECT_TRUE(index.remove(named("m", seed)));
  EXPECT_FALSE(index.remove("m0"));
  EXPECT_EQ(index.size(), 10u);
  for (unsigned seed = 20; seed < 30; ++seed) {
    const auto found = index.find(named("m", seed));
    ASSERT_TRUE(found);
    EXPECT_EQ(found->signature.coefficients, m.model(seed).signature.coefficients);
  }
  const auto near = index.nearest(m.features(25), 100);
  ASSERT_EQ(near.size(), 10u);
  EXPECT_EQ(near.front().id, "m25");
  std::vector<std::string> ids = index.ids();
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids.size(), 10u);
  EXPECT_EQ(ids.front(), "m20");
  index.rebalance();
  EXPECT_EQ(index.nearest(m.features(25), 1).front().id, "m25");
}

TEST(ModelIndex, RefusesSignaturesOfAnotherLayout) {
  const Models m;
  ModelIndex index(m.comparer);
  IndexedModel other = m.model(1);
  other.signature.bands = 4;
  EXPECT_THROW(index.insert(other), Error);
  IndexedModel fewer_spheres = m.model(1);
  fewer_spheres.signature.kinds.pop_back();
  EXPECT_THROW(index.insert(fewer_spheres), Error);
  EXPECT_EQ(index.size(), 0u);
}

// Readers (nearest, find) and writers (insert, remove) at once; under TSan a data race stops it.
TEST(ModelIndex, ConcurrentReadersAndWriters) {
  const Models m;
  ModelIndex index(m.comparer);
  std::vector<IndexedModel> models;
  std::vector<std::vector<float>> features;
  for (unsigned seed = 0; seed < 60; ++seed) {
    models.push_back(m.model(seed));
    features.push_back(m.features(seed));
  }
  for (unsigned seed = 0; seed < 30; ++seed) index.insert(models[seed]);
  std::thread writer([&] {
    for (unsigned seed = 30; seed < 60; ++seed) {
      index.insert(models[seed]);
      index.remove(named("m", seed - 30));
    }
  });
  std::size_t answers = 0;
  for (int i = 0; i < 200; ++i) {
    answers += index.nearest(features[static_cast<std::size_t>(i % 60)], 5).size();
    if (index.find("m59")) ++answers;
  }
  writer.join();
  EXPECT_GT(answers, 0u);
  EXPECT_EQ(index.size(), 30u);
}

}  // namespace
}  // namespace vp::server
