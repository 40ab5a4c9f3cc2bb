#include "similarity/shape_families.h"

#include <numbers>
#include <random>

#include "common/error.h"
#include "mesh/procedural.h"

namespace vp {

namespace {

// Non-uniform scale (the primitives come in canonical sizes).
Mesh scaled(Mesh mesh, const Vec3& s) {
  for (auto& v : mesh.vertices) v = {v.x * s.x, v.y * s.y, v.z * s.z};
  return mesh;
}

// Cyclic axis swap (x, y, z) -> (z, x, y), orientation kept: a primitive along Z comes out along X;
// applied twice, along Y.
Mesh swap_axes(Mesh mesh) {
  for (auto& v : mesh.vertices) v = {v.z, v.x, v.y};
  return mesh;
}

void add(Mesh& model, Mesh part, const Vec3& at) {
  translate_mesh(part, at);
  append_mesh(model, part);
}

class Proportions {
 public:
  Proportions(ShapeFamily family, int variant, unsigned seed)
      : rng_(seed * 7919u + static_cast<unsigned>(family) * 104729u +
             static_cast<unsigned>(variant)) {}
  /// A value in [low, high].
  double between(double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(rng_);
  }

 private:
  std::mt19937 rng_;
};

Mesh make_fish(Proportions& p) {
  Mesh fish;
  const double length = p.between(1.6, 2.2), height = p.between(0.45, 0.7);
  add(fish, scaled(make_icosphere(2), {length / 2, height / 3.2, height / 2}), {0, 0, 0});
  // Tail: a thin vertical fin behind the body, and a dorsal fin on top.
  const double tail = p.between(0.35, 0.55);
  add(fish, scaled(make_icosphere(1), {tail / 2.5, 0.04, tail}), {-length / 2 - tail / 4, 0, 0});
  add(fish, scaled(make_icosphere(1), {length / 6, 0.03, p.between(0.12, 0.22)}),
      {p.between(-0.1, 0.15), 0, height / 2});
  return fish;
}

Mesh make_chair(Proportions& p) {
  Mesh chair;
  const double seat = p.between(0.8, 1.1), legs = p.between(0.8, 1.1), back = p.between(0.9, 1.3);
  const double leg = p.between(0.05, 0.08), thick = 0.08;
  add(chair, make_box(seat / 2, seat / 2, thick / 2, 2), {0, 0, legs});
  for (double x : {-1.0, 1.0}) {
    for (double y : {-1.0, 1.0}) {
      add(chair, make_box(leg, leg, legs / 2, 2),
          {x * (seat / 2 - leg), y * (seat / 2 - leg), legs / 2});
    }
  }
  add(chair, make_box(thick / 2, seat / 2, back / 2, 2),
      {-seat / 2 + thick / 2, 0, legs + back / 2});
  return chair;
}

Mesh make_car(Proportions& p) {
  Mesh car;
  const double length = p.between(2.0, 2.6), width = p.between(0.9, 1.1),
               body = p.between(0.35, 0.5);
  const double cabin = p.between(0.3, 0.45), wheel = p.between(0.2, 0.28);
  add(car, make_box(length / 2, width / 2, body / 2, 3), {0, 0, wheel + body / 2});
  add(car, make_box(length * p.between(0.25, 0.32), width / 2 * 0.9, cabin / 2, 2),
      {-length * 0.05, 0, wheel + body + cabin / 2});
  // Wheels: cylinders along Y (two axis swaps take Z to Y).
  const Mesh tyre = swap_axes(swap_axes(make_cylinder(wheel, 0.18, 16)));
  for (double x : {-1.0, 1.0}) {
    for (double y : {-1.0, 1.0}) add(car, tyre, {x * length * 0.33, y * width / 2, wheel});
  }
  return car;
}

Mesh make_cup_model(Proportions& p) {
  Mesh cup;
  const double radius = p.between(0.45, 0.6), height = p.between(0.9, 1.3);
  add(cup, make_cup(radius, height, 0.06, 24), {0, 0, 0});
  // Handle: a torus standing in the XZ plane (one axis swap takes Z to X; a second to Y).
  const double handle = p.between(0.22, 0.32);
  Mesh ring = swap_axes(swap_axes(make_torus(handle, 0.05, 16, 8)));
  add(cup, ring, {radius + handle * 0.6, 0, height / 2});
  return cup;
}

}  // namespace

const char* to_string(ShapeFamily family) {
  switch (family) {
    case ShapeFamily::fish:
      return "fish";
    case ShapeFamily::chair:
      return "chair";
    case ShapeFamily::car:
      return "car";
    case ShapeFamily::cup:
      return "cup";
  }
  return "unknown";
}

Mesh make_family_member(ShapeFamily family, int variant, unsigned seed) {
  if (variant < 0) throw Error(ErrorCode::invalid_argument, "family variant must be >= 0");
  Proportions p(family, variant, seed);
  switch (family) {
    case ShapeFamily::fish:
      return make_fish(p);
    case ShapeFamily::chair:
      return make_chair(p);
    case ShapeFamily::car:
      return make_car(p);
    case ShapeFamily::cup:
      return make_cup_model(p);
  }
  throw Error(ErrorCode::invalid_argument, "unknown shape family");
}

std::vector<FamilyModel> make_shape_families(int variants, unsigned seed) {
  std::vector<FamilyModel> models;
  for (auto family : {ShapeFamily::fish, ShapeFamily::chair, ShapeFamily::car, ShapeFamily::cup}) {
    for (int v = 0; v < variants; ++v) {
      models.push_back({to_string(family),
                        std::string(to_string(family)) + "_" + std::to_string(v + 1),
                        make_family_member(family, v, seed)});
    }
  }
  return models;
}

}  // namespace vp
