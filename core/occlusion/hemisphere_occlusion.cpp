// Classic ambient occlusion (2.14) and obscurances (2.10) by Monte Carlo over the hemisphere.
//
// Each ray starts at its own stratified point of the triangle and leaves in a cosine-weighted
// direction (Malley's method), so the cos(theta)/pi of both integrals is the sampling density and
// the estimate is the plain mean of V or rho over the rays.
#include "occlusion/hemisphere_occlusion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <tbb/parallel_for.h>

#include "common/error.h"

namespace vp {

namespace {

/// A small counter-based generator (SplitMix64): sample k of triangle t depends only on (seed, t,
/// k).
class SampleGenerator {
 public:
  SampleGenerator(std::uint32_t seed, std::size_t triangle)
      : state_((static_cast<std::uint64_t>(seed) << 32) ^ (triangle * 0x9E3779B97F4A7C15ull)) {}
  double uniform() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

/// Two unit vectors completing `n` to an orthonormal frame (Duff et al. 2017).
void orthonormal_basis(const Vec3& n, Vec3& t, Vec3& b) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double c = n.x * n.y * a;
  t = {1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x};
  b = {c, sign + n.y * n.y * a, -n.y};
}

/// Mean of `falloff(distance)` over cosine-weighted rays from each triangle.
template <class Falloff>
std::vector<double> hemisphere_mean(const Mesh& mesh, const RayCaster& cast,
                                    const HemisphereSettings& settings, Falloff falloff) {
  if (settings.rays_per_triangle <= 0) {
    throw Error(ErrorCode::invalid_argument, "hemisphere rays per triangle must be positive");
  }
  const int rays = settings.rays_per_triangle;
  const int strata = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(rays))));
  std::vector<double> values(mesh.triangles.size(), 0.0);
  tbb::parallel_for(std::size_t{0}, mesh.triangles.size(), [&](std::size_t t) {
    const Vec3 normal = triangle_normal(mesh, t);
    if (squared_norm(normal) == 0) return;
    Vec3 tangent, bitangent;
    orthonormal_basis(normal, tangent, bitangent);
    const auto& tri = mesh.triangles[t];
    const Vec3& a = mesh.vertices[tri[0]];
    const Vec3& b = mesh.vertices[tri[1]];
    const Vec3& c = mesh.vertices[tri[2]];
    SampleGenerator random(settings.seed, t);
    double sum = 0;
    for (int k = 0; k < rays; ++k) {
      // Stratified point on the triangle (square strata folded onto the triangle).
      double u = ((k % strata) + random.uniform()) / strata;
      double w = (((k / strata) % strata) + random.uniform()) / strata;
      if (u + w > 1) {
        u = 1 - u;
        w = 1 - w;
      }
      const Vec3 origin = a + u * (b - a) + w * (c - a) + settings.offset * normal;
      // Cosine-weighted direction: a uniform point of the unit disc lifted to the hemisphere.
      const double r = std::sqrt(random.uniform());
      const double phi = 2 * std::numbers::pi * random.uniform();
      const double z = std::sqrt(std::max(0.0, 1 - r * r));
      const Vec3 direction =
          r * std::cos(phi) * tangent + r * std::sin(phi) * bitangent + z * normal;
      sum += falloff(cast(origin, direction));
    }
    values[t] = sum / rays;
  });
  return values;
}

}  // namespace

std::vector<double> hemisphere_ambient_occlusion(const Mesh& mesh, const RayCaster& cast,
                                                 const HemisphereSettings& settings) {
  return hemisphere_mean(mesh, cast, settings,
                         [](double distance) { return std::isinf(distance) ? 1.0 : 0.0; });
}

double obscurance_falloff(double distance, double dmax) {
  return std::sqrt(std::clamp(distance / dmax, 0.0, 1.0));
}

std::vector<double> obscurances(const Mesh& mesh, const RayCaster& cast,
                                const HemisphereSettings& settings, double dmax) {
  if (!(dmax > 0)) throw Error(ErrorCode::invalid_argument, "obscurance dmax must be positive");
  return hemisphere_mean(mesh, cast, settings,
                         [dmax](double distance) { return obscurance_falloff(distance, dmax); });
}

}  // namespace vp
