#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mesh/bounding_sphere.h"
#include "mesh/procedural.h"
#include "similarity/compute_descriptor.h"
#include "similarity/dissimilarity.h"
#include "similarity/rotation.h"

namespace vp {
namespace {

ChannelSettings small_settings() {
  ChannelSettings s;
  s.viewpoints = 162;
  s.visibility.width = 160;
  s.visibility.height = 120;
  return s;
}

double coefficient_of_variation(const std::vector<float>& v) {
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double var = 0;
  for (float x : v) var += (x - mean) * (x - mean);
  return std::sqrt(var / static_cast<double>(v.size())) / std::abs(mean);
}

Mesh rotated(Mesh mesh, const Matrix3& r) {
  for (auto& v : mesh.vertices) v = r * v;
  return mesh;
}

TEST(ComputeDescriptor, SphereDescriptorIsNearlyConstant) {
  const Mesh sphere = normalize_to_unit_sphere(make_icosphere(3));
  const Descriptor d = compute_descriptor(sphere, small_settings());
  ASSERT_EQ(d.vmi.size(), 162u);
  ASSERT_EQ(d.saliency.size(), 162u);
  EXPECT_LT(coefficient_of_variation(d.vmi), 0.05);
  EXPECT_LT(coefficient_of_variation(d.saliency), 0.05);
}

TEST(ComputeDescriptor, RotatedModelRegistersToNearlyZero) {
  Mesh box = make_box(1.0, 0.5, 0.25, 3);
  append_mesh(box, [] {
    Mesh c = make_cylinder(0.2, 0.8, 16);
    translate_mesh(c, {0.6, 0, 0.5});
    return c;
  }());
  const Mesh a = normalize_to_unit_sphere(box);
  // A rotation of the thesis grid: the floating model is rotated by its inverse.
  const Matrix3 grid_rotation = thesis_rotation(60, 45);
  const Mesh b = normalize_to_unit_sphere(rotated(box, transpose(grid_rotation)));
  const Mesh other = normalize_to_unit_sphere(make_torus(1.0, 0.3, 24, 12));
  const Descriptor da = compute_descriptor(a, small_settings());
  const Descriptor db = compute_descriptor(b, small_settings());
  const Descriptor dother = compute_descriptor(other, small_settings());
  SimilaritySettings settings;
  const Comparer comparer(2, settings);
  const Dissimilarity same = comparer.compare(da, db);
  const Dissimilarity different = comparer.compare(da, dother);
  EXPECT_LT(same.d, 0.35 * different.d);
  EXPECT_LT(rotation_angle_between(same.vmi.rotation, grid_rotation), 20.0);
  EXPECT_EQ(comparer.compare(da, da).d, 0.0);
}

}  // namespace
}  // namespace vp
