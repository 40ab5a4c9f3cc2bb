#include <gtest/gtest.h>

#include <cmath>

#include "similarity/retrieval_metrics.h"

namespace vp {
namespace {

using Matrix = std::vector<std::vector<double>>;

// Distance = |class(i) - class(j)| * 10 + small index term: members of a class always come first.
Matrix perfect_matrix(const std::vector<std::string>& labels) {
  Matrix d(labels.size(), std::vector<double>(labels.size()));
  for (std::size_t i = 0; i < labels.size(); ++i) {
    for (std::size_t j = 0; j < labels.size(); ++j) {
      d[i][j] = (labels[i] == labels[j] ? 0.0 : 10.0) + 0.001 * static_cast<double>((i + j) % 7);
    }
  }
  return d;
}

TEST(RetrievalMetrics, PerfectRankingScoresOneEverywhere) {
  const std::vector<std::string> labels{"a", "a", "a", "b", "b", "b", "b", "c", "c"};
  const RetrievalScores s = retrieval_scores(perfect_matrix(labels), labels);
  EXPECT_EQ(s.queries, labels.size());
  EXPECT_DOUBLE_EQ(s.nearest_neighbor, 1);
  EXPECT_DOUBLE_EQ(s.first_tier, 1);
  EXPECT_DOUBLE_EQ(s.second_tier, 1);
  EXPECT_NEAR(s.dcg, 1, 1e-12);
  for (const auto& p : precision_recall_curve(perfect_matrix(labels), labels)) {
    EXPECT_DOUBLE_EQ(p.precision, 1);
  }
}

TEST(RetrievalMetrics, WorstRankingPutsEveryRelevantModelLast) {
  const std::vector<std::string> labels{"a", "a", "b", "b"};
  Matrix d = perfect_matrix(labels);
  for (auto& row : d) {
    for (auto& x : row) x = 10.0 - x;  // reversed: other classes first
  }
  const RetrievalScores s = retrieval_scores(d, labels);
  EXPECT_DOUBLE_EQ(s.nearest_neighbor, 0);
  EXPECT_DOUBLE_EQ(s.first_tier, 0);
  // Second tier: 2 (|C| - 1) = 2 results of 3, the relevant one is third.
  EXPECT_DOUBLE_EQ(s.second_tier, 0);
  // The relevant model at rank 3: DCG = 1/log2(3), ideal = 1.
  EXPECT_NEAR(s.dcg, 1 / std::log2(3.0), 1e-12);
}

TEST(RetrievalMetrics, HandCheckedScoresOfOneQuery) {
  // Query 0 of class "x" (3 relevant: 1, 2, 3); ranking of the others by distance: 4, 1, 5, 2, 3.
  const std::vector<std::string> labels{"x", "x", "x", "x", "y", "y"};
  Matrix d(6, std::vector<double>(6, 1.0));
  d[0] = {0, 2, 4, 5, 1, 3};
  // The other rows: perfect, so their scores are 1 and query 0 is read off the average.
  for (std::size_t i = 1; i < 6; ++i) {
    for (std::size_t j = 0; j < 6; ++j) d[i][j] = (labels[i] == labels[j] ? 0.1 : 1.0) + 0.01 * j;
  }
  const RetrievalScores s = retrieval_scores(d, labels);
  // Query 0: NN 0; FT: hits in first 3 (4,1,5) = 1 of 3; ST: first 6 -> 3 of 3; E: P = 3/5, R = 1.
  EXPECT_NEAR(s.nearest_neighbor, 5.0 / 6.0, 1e-12);
  EXPECT_NEAR(s.first_tier, (1.0 / 3.0 + 5.0) / 6.0, 1e-12);
  EXPECT_NEAR(s.second_tier, 1.0, 1e-12);
  const double e0 = 2.0 / (1.0 / 0.6 + 1.0);
  // The y queries: 1 relevant of 5 results: P = 1/5, R = 1.
  const double ey = 2.0 / (5.0 + 1.0);
  // The other x queries: 3 relevant of 5: P = 3/5, R = 1.
  EXPECT_NEAR(s.e_measure, (e0 + 3 * e0 + 2 * ey) / 6.0, 1e-12);
  // DCG of query 0: relevant at ranks 2, 4, 5: 1/log2(2) + 1/log2(4) + 1/log2(5); ideal 1 + 1 +
  // 1/log2(3).
  const double dcg0 = (1 + 0.5 + 1 / std::log2(5.0)) / (2 + 1 / std::log2(3.0));
  EXPECT_NEAR(s.dcg, (dcg0 + 5.0) / 6.0, 1e-12);
}

TEST(RetrievalMetrics, SingletonClassesAreNotQueries) {
  const std::vector<std::string> labels{"a", "a", "lonely"};
  const RetrievalScores s = retrieval_scores(perfect_matrix(labels), labels);
  EXPECT_EQ(s.queries, 2u);
  EXPECT_DOUBLE_EQ(s.nearest_neighbor, 1);
}

TEST(RetrievalMetrics, RejectsMismatchedShapes) {
  const std::vector<std::string> labels{"a", "b"};
  EXPECT_ANY_THROW(retrieval_scores(Matrix(3, std::vector<double>(3)), labels));
  EXPECT_ANY_THROW(retrieval_scores(Matrix(2, std::vector<double>(1)), labels));
}

}  // namespace
}  // namespace vp
