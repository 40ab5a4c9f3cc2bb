#include "synthetic_collection.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "similarity/rotation.h"

namespace vp::bench {

namespace {

// SplitMix64 of the seed and a few integers: independent streams per class, model and sphere.
std::uint64_t mix(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0, std::uint64_t c = 0) {
  std::uint64_t x = seed;
  for (std::uint64_t v : {a, b, c}) {
    x += 0x9e3779b97f4a7c15ull + v;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    x ^= x >> 31;
  }
  return x;
}

struct Field {
  std::vector<Vec3> centres;
  std::vector<double> weights;
  std::vector<double> widths;
  double even = 0;  // weight of the antipodal copy of each bump (1: even under x -> -x)
  Vec3 dipole;      // a linear term: band 1

  double at(const Vec3& u) const {
    double value = dot(dipole, u);
    for (std::size_t i = 0; i < centres.size(); ++i) {
      value += weights[i] * (std::exp(-squared_norm(u - centres[i]) / widths[i]) +
                             even * std::exp(-squared_norm(u + centres[i]) / widths[i]));
    }
    return value;
  }
};

// How even each kind of sphere is, and how strong its band 1, as measured on real ones
// (bench_index's band energies: VMI, VKL, projected area and unstability sit mostly in the even
// bands 2 and 4; saliency, VE and HM hold 30-50 % of their energy in band 1).
struct Shape {
  double even;
  double dipole;
};
Shape shape_of(SphereKind kind) {
  switch (kind) {
    case SphereKind::vmi:
    case SphereKind::kullback:
      return {0.7, 0.12};
    case SphereKind::area:
      return {0.9, 0.15};
    case SphereKind::unstability:
      return {0.7, 0.12};
    case SphereKind::heuristic:
      return {0.5, 0.3};
    case SphereKind::entropy:
    case SphereKind::saliency:
      return {0.3, 0.35};
  }
  return {0, 0};
}

Field random_field(std::uint64_t stream, SphereKind kind, const SyntheticSettings& s) {
  std::mt19937_64 random(stream);
  std::normal_distribution<double> normal;
  const double smoothness = std::exp(s.spectrum_spread * normal(random));
  std::uniform_real_distribution<double> weight(0.3, 1.0);
  Field field;
  field.even = shape_of(kind).even;
  field.dipole = shape_of(kind).dipole * std::exp(s.spectrum_spread * normal(random)) *
                 normalized(Vec3{normal(random), normal(random), normal(random)});
  for (int i = 0; i < s.bumps; ++i) {
    field.centres.push_back(normalized(Vec3{normal(random), normal(random), normal(random)}));
    field.weights.push_back(weight(random) * (i % 2 == 0 ? 1.0 : -0.6));
    // Broad and narrow bumps in turn: the slow decay of real spectra up to band 12.
    field.widths.push_back(smoothness * s.bump_width * (i % 2 == 0 ? 1.0 : 0.35));
  }
  return field;
}

Matrix3 random_rotation(std::uint64_t stream) {
  std::mt19937_64 random(stream);
  std::normal_distribution<double> normal;
  return rotation_from_quaternion(normal(random), normal(random), normal(random), normal(random));
}

/// Whether the class's `member` copies the member before it.
bool is_copy(const SyntheticSettings& s, std::size_t member) {
  return s.copy_every > 0 && member % s.copy_every == s.copy_every - 1;
}

}  // namespace

std::optional<std::size_t> SyntheticCollection::rotated_twin(std::size_t i) const {
  const std::size_t member = i % settings_.class_size;
  if (is_copy(settings_, member)) return i - 1;
  if (member + 1 < settings_.class_size && is_copy(settings_, member + 1)) return i + 1;
  return std::nullopt;
}

SyntheticCollection::SyntheticCollection(SyntheticSettings settings)
    : settings_(settings), sphere_(make_viewpoint_sphere(settings.level)) {}

Descriptor SyntheticCollection::descriptor(std::size_t i,
                                           std::span<const SphereKind> compared) const {
  const SyntheticSettings& s = settings_;
  const std::size_t cls = i / s.class_size, member = i % s.class_size;
  // A copy shares the deformation of the member before it; its pose and noise are its own.
  const bool copy = is_copy(s, member);
  const std::size_t shape = copy ? i - 1 : i;
  const Matrix3 pose = random_rotation(mix(s.seed, 1, i));
  std::mt19937_64 noise_random(mix(s.seed, 2, i));
  std::normal_distribution<double> noise(0, s.noise);
  Descriptor d;
  d.settings.viewpoints = sphere_.size();
  for (SphereKind kind : compared) {
    const auto k = static_cast<std::uint64_t>(kind);
    const Field base = random_field(mix(s.seed, 3, cls, k), kind, s);
    const Field own = random_field(mix(s.seed, 4, shape, k), kind, s);
    std::vector<float> values;
    values.reserve(sphere_.size());
    for (const Vec3& p : sphere_.positions) {
      // The model turned by `pose`: its value at x is the field's at pose^T x.
      const Vec3 u = transpose(pose) * normalized(p);
      values.push_back(
          static_cast<float>(base.at(u) + s.deformation * own.at(u) + noise(noise_random)));
    }
    d.set(kind, std::move(values));
  }
  const std::vector<float> first = d.spheres.front().values;  // (set() may move the spheres)
  for (SphereKind kind : all_sphere_kinds) {
    if (d.has(kind)) continue;
    std::vector<float> values(first.size());
    const std::size_t shift = 1 + static_cast<std::size_t>(kind);
    for (std::size_t v = 0; v < values.size(); ++v)
      values[v] = first[(v * 7 + shift) % first.size()];
    d.set(kind, std::move(values));
  }
  return d;
}

std::string SyntheticCollection::label(std::size_t i) const {
  return "class-" + std::to_string(i / settings_.class_size);
}

std::string SyntheticCollection::id(std::size_t i) const {
  char id[17];
  std::snprintf(id, sizeof id, "%016llx",
                static_cast<unsigned long long>(mix(settings_.seed, 5, i)));
  return id;
}

}  // namespace vp::bench
