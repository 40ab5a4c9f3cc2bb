#pragma once
// The text form of a descriptor's weights, shared by the command line and the server:
// "vmi:0.5,saliency:0.25,area:0.25".
#include <span>
#include <string>
#include <vector>

#include "similarity/dissimilarity.h"

namespace vp {

/// Parses name:weight pairs separated by commas; throws invalid_argument on unknown or repeated
/// names and on weights that are not numbers >= 0.
std::vector<SphereWeight> parse_sphere_weights(const std::string& text);

/// The inverse of parse_sphere_weights (weights > 0 only).
std::string sphere_weights_text(std::span<const SphereWeight> weights);

}  // namespace vp
