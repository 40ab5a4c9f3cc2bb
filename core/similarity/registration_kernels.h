#pragma once
// The inner loops of grid registration: squared L2 distance between fixed values and floating
// values gathered through a precomputed map, over viewpoints [first, last), giving up once the sum
// reaches a bound. An AVX2 version (hardware gathers) is chosen at run time when the CPU has it.
#include <cstddef>
#include <cstdint>

namespace vp::kernels {

/// sum + sum_i (f[i] - g[map[i]])^2, stopping early once >= give_up_at.
float nearest_squared_distance(const float* f, const float* g, const std::uint16_t* map,
                               std::size_t first, std::size_t last, float sum, float give_up_at);

/// Two spheres a and b at once, their values interleaved as (a, b) pairs per viewpoint in fab and
/// gab (one index then reads both): adds the squared differences over [first, last) to sum_a and
/// sum_b, stopping early once either sum reaches its bound; returns the viewpoint it stopped at.
std::size_t nearest_squared_distances_pair(const float* fab, const float* gab,
                                           const std::uint16_t* map, std::size_t first,
                                           std::size_t last, float& sum_a, float& sum_b,
                                           float give_up_a, float give_up_b);

/// The same with g blended by three planar maps/weights: value_i = sum_k w_k[i] g[map_k[i]], where
/// map_k = map + k * stride and w_k = w + k * stride.
float barycentric_squared_distance(const float* f, const float* g, const std::uint16_t* map,
                                   const float* w, std::size_t stride, std::size_t first,
                                   std::size_t last, float sum, float give_up_at);

}  // namespace vp::kernels
