#pragma once
// The D2 shape distribution, the baseline retrieval has to beat: the histogram of distances between
// random pairs of points on the surface, scale-normalized by their mean, compared by the L1
// distance of the histograms.
//
// This work is based on: R. Osada, T. Funkhouser, B. Chazelle and D. Dobkin, "Shape
// distributions", ACM Transactions on Graphics 21(4), 2002.
#include <vector>

#include "mesh/mesh.h"

namespace vp {

struct ShapeDistributionSettings {
  std::size_t points = 1024;  ///< area-uniform samples; every pair of them is measured
  int bins = 64;              ///< histogram bins over [0, 3 x mean distance)
  unsigned seed = 1;
};

/// #bins frequencies summing to 1 (rotation, translation and scale invariant).
std::vector<double> shape_distribution(const Mesh& mesh,
                                       const ShapeDistributionSettings& settings = {});

/// L1 distance of two histograms of equal length.
double shape_distribution_distance(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace vp
