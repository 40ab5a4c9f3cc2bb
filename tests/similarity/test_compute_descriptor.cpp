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
  if (v.empty()) return 0;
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
  ASSERT_EQ(d.spheres.size(), all_sphere_kinds.size());
  // A sphere looks the same from everywhere: every measure is (nearly) constant over V.
  for (SphereKind kind : {SphereKind::vmi, SphereKind::saliency, SphereKind::area,
                          SphereKind::entropy, SphereKind::heuristic, SphereKind::kullback}) {
    const auto values = d.sphere(kind);
    ASSERT_EQ(values.size(), 162u);
    EXPECT_LT(coefficient_of_variation({values.begin(), values.end()}), 0.05) << sphere_name(kind);
  }
}

TEST(ComputeDescriptor, RotatedModelRegistersToNearlyZero) {
  Mesh box = make_box(1.0, 0.5, 0.25, 3);
  append_mesh(box, [] {
    Mesh c = make_cylinder(0.2, 0.8, 16);
    translate_mesh(c, {0.6, 0, 0.5});
    return c;
  }());
  const Mesh a = normalize_to_unit_sphere(box);
  // Any rotation: the floating model is rotated by its inverse.
  const Matrix3 turn = rotation_about_axis({1, 2, -0.5}, 1.1);
  const Mesh b = normalize_to_unit_sphere(rotated(box, transpose(turn)));
  const Mesh other = normalize_to_unit_sphere(make_torus(1.0, 0.3, 24, 12));
  const Descriptor da = compute_descriptor(a, small_settings());
  const Descriptor db = compute_descriptor(b, small_settings());
  const Descriptor dother = compute_descriptor(other, small_settings());
  const Comparer comparer(2, SimilaritySettings{});  // the default: SO(3), the fused spheres
  const Dissimilarity same = comparer.compare(da, db);
  const Dissimilarity different = comparer.compare(da, dother);
  EXPECT_LT(same.d, 0.2 * different.d);
  EXPECT_LT(rotation_angle_between(same.rotation, turn), 5.0);
  EXPECT_EQ(comparer.compare(da, da).d, 0.0);
}

}  // namespace
}  // namespace vp
