// The FLANN prefilter: the same neighbours as brute force, and correct after inserts and deletes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "common/error.h"
#include "index/feature_index.h"

namespace vp::server {
namespace {

std::vector<std::pair<std::string, std::vector<double>>> random_rows(std::size_t count,
                                                                     std::size_t dimension,
                                                                     unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  std::vector<std::pair<std::string, std::vector<double>>> rows;
  for (std::size_t i = 0; i < count; ++i) {
    std::vector<double> v(dimension);
    for (double& x : v) x = normal(random);
    std::string id = "m";  // (not "m" + ...: GCC 12 misreports -Wrestrict there)
    id += std::to_string(i);
    rows.emplace_back(id, v);
  }
  return rows;
}

std::vector<std::string> brute_force(
    const std::vector<std::pair<std::string, std::vector<double>>>& rows,
    const std::vector<double>& query, std::size_t k) {
  std::vector<std::pair<double, std::string>> scored;
  for (const auto& [id, v] : rows) {
    double d = 0;
    for (std::size_t i = 0; i < v.size(); ++i) d += (v[i] - query[i]) * (v[i] - query[i]);
    scored.emplace_back(d, id);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < std::min(k, scored.size()); ++i) ids.push_back(scored[i].second);
  return ids;
}

std::vector<std::string> ids_of(const std::vector<Neighbour>& neighbours) {
  std::vector<std::string> ids;
  for (const auto& n : neighbours) ids.push_back(n.id);
  return ids;
}

TEST(FeatureIndex, EmptyIndexAnswersNothing) {
  FeatureIndex index;
  EXPECT_EQ(index.size(), 0u);
  EXPECT_TRUE(index.nearest(std::vector<double>{1, 2}, 5).empty());
  index.rebuild({});
  EXPECT_TRUE(index.nearest(std::vector<double>{1, 2}, 5).empty());
}

TEST(FeatureIndex, NearestMatchesBruteForce) {
  const auto rows = random_rows(500, 16, 1);
  FeatureIndex index;
  index.rebuild(rows);
  const auto queries = random_rows(20, 16, 2);
  for (const auto& [name, query] : queries) {
    EXPECT_EQ(ids_of(index.nearest(query, 10)), brute_force(rows, query, 10));
  }
}

TEST(FeatureIndex, EveryPointIsItsOwnNearestAtDistanceZero) {
  const auto rows = random_rows(200, 8, 3);
  FeatureIndex index;
  index.rebuild(rows);
  for (const auto& [id, v] : rows) {
    const auto nearest = index.nearest(v, 1);
    ASSERT_EQ(nearest.size(), 1u);
    EXPECT_EQ(nearest[0].id, id);
    EXPECT_EQ(nearest[0].distance, 0.0);
  }
}

TEST(FeatureIndex, InsertsAndDeletesKeepMatchingBruteForce) {
  auto rows = random_rows(300, 12, 4);
  FeatureIndex index;
  std::vector<std::pair<std::string, std::vector<double>>> live;
  std::mt19937 random(5);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    index.insert(rows[i].first, rows[i].second);
    live.push_back(rows[i]);
    if (i % 3 == 2) {  // delete a random live point every third insert
      const std::size_t victim = random() % live.size();
      EXPECT_TRUE(index.remove(live[victim].first));
      live.erase(live.begin() + static_cast<long>(victim));
    }
  }
  EXPECT_EQ(index.size(), live.size());
  EXPECT_FALSE(index.remove("never-there"));
  for (const auto& [name, query] : random_rows(20, 12, 6)) {
    EXPECT_EQ(ids_of(index.nearest(query, 7)), brute_force(live, query, 7));
  }
  // Asking for more than there is returns everything, nearest first.
  EXPECT_EQ(index.nearest(live[0].second, 10000).size(), live.size());
}

TEST(FeatureIndex, ReinsertingAnIdReplacesIt) {
  FeatureIndex index;
  index.insert("a", std::vector<double>{0, 0});
  index.insert("b", std::vector<double>{10, 10});
  index.insert("a", std::vector<double>{20, 20});
  EXPECT_EQ(index.size(), 2u);
  EXPECT_EQ(index.nearest(std::vector<double>{19, 19}, 1)[0].id, "a");
  EXPECT_EQ(index.nearest(std::vector<double>{1, 1}, 1)[0].id, "b");
}

TEST(FeatureIndex, RefusesMixedDimensions) {
  FeatureIndex index;
  index.insert("a", std::vector<double>{0, 0});
  EXPECT_THROW(index.insert("b", std::vector<double>{0, 0, 0}), Error);
  EXPECT_THROW(index.nearest(std::vector<double>{0, 0, 0}, 1), Error);
}

}  // namespace
}  // namespace vp::server
