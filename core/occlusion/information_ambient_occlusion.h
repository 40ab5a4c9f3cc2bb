#pragma once
// Information-theoretic ambient occlusion (thesis ch. 6): the polygonal mutual information I(o,V)
// of the reversed channel read as occlusion, since a triangle that "sees" few viewpoints is
// occluded.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "channel/channel.h"
#include "sphere/viewpoint_sphere.h"

namespace vp {

using Rgb = std::array<double, 3>;

/// Ambient occlusion from PMI, sec. 6.1: 1 - (I(o,V) - min) / (max - min) over the seen triangles,
/// so 1 is open and 0 the most occluded; triangles no viewpoint sees (p(o) = 0) get 0. `pmi` and
/// `p_o` #F values.
std::vector<double> ambient_occlusion_from_information(std::span<const double> pmi,
                                                       std::span<const double> p_o);

/// Per-triangle information-theoretic ambient occlusion of the channel (#F values in [0,1]), 6.1.
/// The viewpoint importance of 6.2.1 enters through the channel's p(V) (see
/// with_input_distribution).
std::vector<double> information_ambient_occlusion(const ViewpointChannel& channel);

/// Viewpoint importance that puts weight 1 on each of `views` and `rest` on every other viewpoint
/// (#N values), for the importance-driven occlusion of 6.2.1 (e.g. the k best views).
std::vector<double> view_importance(std::size_t viewpoint_count,
                                    std::span<const std::uint32_t> views, double rest = 0.0);

/// Colour ambient occlusion, eq. (6.2): per channel a, I_a(o,V) = sum_v I(o,v) (1 - c_a(v)) with
/// I(o,v) = p(v|o) log p(v|o)/p(v), mapped like PMI in 6.1 (the same min/max of I(o,V), clamped to
/// [0,1]), so a black environment gives the grey occlusion in every channel. `viewpoint_colors` #N
/// colours in [0,1]; returns #F colours (unseen triangles black).
std::vector<Rgb> color_ambient_occlusion(const ViewpointChannel& channel,
                                         std::span<const Rgb> viewpoint_colors);

/// The colour of every viewpoint from an equirectangular (longitude x latitude) RGB image warped
/// onto the viewpoint sphere (6.2.2): longitude atan2(y,x) runs over the columns from -pi at the
/// left, latitude from +pi/2 (+Z) at the top row; bilinear. `rgb` row-major width*height*3 bytes.
std::vector<Rgb> equirectangular_viewpoint_colors(const ViewpointSphere& sphere, int width,
                                                  int height, std::span<const std::uint8_t> rgb);

}  // namespace vp
