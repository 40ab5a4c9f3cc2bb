#include "similarity/shape_distribution.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "common/error.h"

namespace vp {

std::vector<double> shape_distribution(const Mesh& mesh, const ShapeDistributionSettings& s) {
  if (mesh.triangles.empty() || s.points < 2 || s.bins < 1) {
    throw Error(ErrorCode::invalid_argument, "shape distribution: empty mesh or settings");
  }
  // Area-uniform points: a triangle by its area (cumulative table), then uniform barycentrics.
  const std::vector<double> areas = triangle_areas(mesh);
  std::vector<double> cumulative(areas.size());
  std::partial_sum(areas.begin(), areas.end(), cumulative.begin());
  const double total = cumulative.back();
  if (!(total > 0)) throw Error(ErrorCode::bad_input, "shape distribution: zero surface area");
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < s.points; ++i) {
    const auto t = static_cast<std::size_t>(
        std::lower_bound(cumulative.begin(), cumulative.end(), uniform(rng) * total) -
        cumulative.begin());
    const auto& tri = mesh.triangles[std::min(t, areas.size() - 1)];
    double u = uniform(rng), v = uniform(rng);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Vec3 a = mesh.vertices[tri[0]], b = mesh.vertices[tri[1]], c = mesh.vertices[tri[2]];
    points.push_back(a + (b - a) * u + (c - a) * v);
  }
  std::vector<double> distances;
  distances.reserve(s.points * (s.points - 1) / 2);
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j)
      distances.push_back(norm(points[i] - points[j]));
  }
  double mean = 0;
  for (double d : distances) mean += d;
  mean /= static_cast<double>(distances.size());
  std::vector<double> histogram(static_cast<std::size_t>(s.bins), 0.0);
  const double width = 3 * mean / s.bins;
  for (double d : distances) {
    const auto bin = width > 0 ? static_cast<std::size_t>(d / width) : 0;
    histogram[std::min(bin, histogram.size() - 1)] += 1;
  }
  for (auto& h : histogram) h /= static_cast<double>(distances.size());
  return histogram;
}

double shape_distribution_distance(const std::vector<double>& a, const std::vector<double>& b) {
  VP_CHECK(a.size() == b.size());
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += std::abs(a[i] - b[i]);
  return sum;
}

}  // namespace vp
