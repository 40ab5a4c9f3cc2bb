#pragma once
// Procedural model families for retrieval tests and samples, after the thesis's experiment (7.3,
// fig. 7.3: four families of four models): fish-, chair-, car- and cup-like shapes built from
// primitives, each variant with its own proportions drawn from a fixed seed.
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace vp {

enum class ShapeFamily { fish, chair, car, cup };

/// "fish", "chair", "car", "cup".
const char* to_string(ShapeFamily family);

/// Variant `variant` of a family (deterministic for a given seed), centred near the origin.
Mesh make_family_member(ShapeFamily family, int variant, unsigned seed = 1);

struct FamilyModel {
  std::string family;  ///< the class label
  std::string name;    ///< e.g. "chair_2"
  Mesh mesh;
};

/// `variants` members of each of the four families, family by family.
std::vector<FamilyModel> make_shape_families(int variants = 4, unsigned seed = 1);

}  // namespace vp
