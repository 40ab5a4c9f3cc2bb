// Classic ambient occlusion and obscurances by hemisphere rays (2.14, 2.10): the sampling against
// closed forms with analytic ray casters, and a cavity through Embree.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "common/error.h"
#include "mesh/procedural.h"
#include "occlusion/cup_regions.h"
#include "occlusion/embree_ray_caster.h"
#include "occlusion/hemisphere_occlusion.h"

namespace vp {
namespace {

constexpr double escape = std::numeric_limits<double>::infinity();

Mesh single_triangle(const Vec3& normal) {
  // A small triangle through the origin perpendicular to `normal`, counter-clockwise around it.
  const Vec3 n = normalized(normal);
  const Vec3 helper = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 t = normalized(cross(helper, n));
  const Vec3 b = cross(n, t);
  Mesh mesh;
  mesh.vertices = {0.1 * t, 0.1 * b, -0.1 * t - 0.1 * b};
  mesh.triangles = {{0, 1, 2}};
  return mesh;
}

TEST(HemisphereOcclusion, ConeOfOpenDirectionsGivesSineSquared) {
  // Open only within theta0 of the normal: the cosine-weighted open share is sin^2(theta0), which
  // uniform (not cosine-weighted) sampling would miss (it gives 1 - cos(theta0)).
  HemisphereSettings settings;
  settings.rays_per_triangle = 4096;
  for (const Vec3 normal : {Vec3{0, 0, 1}, Vec3{0, 0, -1}, Vec3{1, 2, -0.5}, Vec3{-1, 0, 0}}) {
    const Mesh mesh = single_triangle(normal);
    const Vec3 n = triangle_normal(mesh, 0);
    for (const double theta0 : {std::numbers::pi / 6, std::numbers::pi / 4, std::numbers::pi / 3}) {
      const RayCaster cone = [&](const Vec3&, const Vec3& d) {
        return dot(d, n) > std::cos(theta0) ? escape : 1.0;
      };
      const double open = hemisphere_ambient_occlusion(mesh, cone, settings)[0];
      EXPECT_NEAR(open, std::pow(std::sin(theta0), 2), 0.02) << theta0;
    }
  }
}

TEST(HemisphereOcclusion, RaysLeaveAboveTheSurface) {
  const Mesh mesh = single_triangle({0.3, -0.2, 1});
  const Vec3 n = triangle_normal(mesh, 0);
  const RayCaster half_space = [&](const Vec3& origin, const Vec3& d) {
    EXPECT_GT(dot(d, n), 0.0);
    EXPECT_GT(dot(origin, n), 0.0);
    return escape;
  };
  EXPECT_EQ(hemisphere_ambient_occlusion(mesh, half_space, {})[0], 1.0);
}

TEST(Obscurances, FollowTheDistanceFalloff) {
  const Mesh mesh = single_triangle({0, 1, 0});
  const RayCaster at = [](const Vec3&, const Vec3&) { return 0.25; };
  EXPECT_NEAR(obscurances(mesh, at, {}, 1.0)[0], std::sqrt(0.25), 1e-12);
  EXPECT_NEAR(obscurances(mesh, at, {}, 0.2)[0], 1.0, 1e-12);  // beyond dmax counts as open
  EXPECT_EQ(hemisphere_ambient_occlusion(mesh, at, {})[0], 0.0);
  EXPECT_EQ(obscurance_falloff(0.0, 1.0), 0.0);
  EXPECT_EQ(obscurance_falloff(escape, 1.0), 1.0);
  EXPECT_THROW(obscurances(mesh, at, {}, 0.0), Error);
}

TEST(HemisphereOcclusion, SamplingIsDeterministic) {
  const Mesh mesh = make_icosphere(1);
  const RayCaster half = [](const Vec3&, const Vec3& d) { return d.x > 0 ? 1.0 : escape; };
  EXPECT_EQ(hemisphere_ambient_occlusion(mesh, half, {}),
            hemisphere_ambient_occlusion(mesh, half, {}));
}

TEST(HemisphereOcclusion, CupCavityIsMoreOccludedThanItsOutside) {
  const Mesh cup = make_cup(1.0, 1.2, 0.1, 32);
  const EmbreeScene scene(cup);
  const RayCaster cast = embree_ray_caster(scene);
  const auto regions = test::cup_regions(cup, 1.0, 0.1);
  const std::vector<double> ao = hemisphere_ambient_occlusion(cup, cast, {});
  const double cavity = test::region_mean(ao, regions, test::CupRegion::cavity);
  const double outside = test::region_mean(ao, regions, test::CupRegion::outside);
  EXPECT_GT(outside, 0.95);  // a convex outer wall sees the whole hemisphere
  EXPECT_LT(cavity, outside - 0.3);
  const std::vector<double> obscurance = obscurances(cup, cast, {}, 2.0);
  EXPECT_LT(test::region_mean(obscurance, regions, test::CupRegion::cavity),
            test::region_mean(obscurance, regions, test::CupRegion::outside) - 0.1);
  for (std::size_t t = 0; t < ao.size(); ++t) EXPECT_GE(obscurance[t], ao[t] - 1e-12);
}

}  // namespace
}  // namespace vp
