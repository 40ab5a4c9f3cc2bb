#include "query/low_band_bound.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "common/error.h"
#include "similarity/spherical_harmonic_fit.h"

namespace vp::server {

namespace {

// One sphere of a signature: the complex coefficients of its low bands, their energy, and the
// norms of the bands above.
struct Split {
  std::vector<std::complex<double>> low;
  double low_energy = 0;
  std::vector<double> high_norms;  // bands low + 1 .. L
};

Split split(const HarmonicSignature& s, SphereKind kind, int low_band) {
  const std::size_t at = s.position(kind);
  if (at == s.kinds.size()) {
    throw Error(ErrorCode::invalid_argument,
                std::string("signature has no ") + sphere_name(kind) + " sphere");
  }
  const std::span<const float> c = s.sphere(at);
  Split out;
  const std::vector<double> real(c.begin(), c.begin() + harmonic_count(low_band));
  for (double r : real) out.low_energy += r * r;
  out.low = complex_coefficients(real);
  for (int l = low_band + 1; l <= s.bands; ++l) {
    double sum = 0;
    for (int m = -l; m <= l; ++m) sum += double{c[harmonic_index(l, m)]} * c[harmonic_index(l, m)];
    out.high_norms.push_back(std::sqrt(sum));
  }
  return out;
}

double squared_norm_gap(const Split& f, const Split& g) {
  double sum = 0;
  for (std::size_t i = 0; i < f.high_norms.size(); ++i) {
    sum += (f.high_norms[i] - g.high_norms[i]) * (f.high_norms[i] - g.high_norms[i]);
  }
  return sum;
}

}  // namespace

LowBandBound::LowBandBound(const Comparer& comparer, int low_band, int angle_steps,
                           int beta_steps) {
  if (comparer.bands() == 0) {
    throw Error(ErrorCode::invalid_argument, "the low-band bound needs the SO(3) search");
  }
  const SimilaritySettings& settings = comparer.settings();
  shared_rotation_ = settings.shared_rotation;
  mirror_ = settings.registration.mirror;
  scale_ = static_cast<double>(comparer.viewpoint_count()) / (4 * std::numbers::pi);
  low_band_ = std::clamp(low_band, 1, comparer.bands());
  for (const SphereWeight& w : settings.weights) {
    if (w.weight <= 0) continue;
    spheres_.push_back(
        {w.kind, shared_rotation_ ? w.weight / (w.scale * w.scale) : w.weight / w.scale});
  }
  So3SearchSettings search;
  search.coarse_band = low_band_;
  search.coarse_angle_steps = std::max(angle_steps, 2 * low_band_ + 1);
  search.coarse_beta_steps = std::max(beta_steps, 2);
  search.peaks = 2;
  search_ = std::make_shared<const So3Correlation>(low_band_, search);
}

double LowBandBound::operator()(const HarmonicSignature& a, const HarmonicSignature& b) const {
  // The largest correlation over the rotations and, with --mirror, the mirrored ones.
  auto best = [&](const CrossPower& k) {
    double value = search_->maximize(k).value;
    if (mirror_) value = std::max(value, search_->maximize(k.mirrored()).value);
    return value;
  };
  if (shared_rotation_) {
    CrossPower combined(low_band_);
    double energies = 0, high = 0;
    for (const Sphere& s : spheres_) {
      const Split f = split(a, s.kind, low_band_), g = split(b, s.kind, low_band_);
      combined.add(f.low, g.low, s.weight);
      energies += s.weight * (f.low_energy + g.low_energy);
      high += s.weight * squared_norm_gap(f, g);
    }
    const double low = std::max(0.0, energies - 2 * best(combined));
    return std::sqrt(scale_ * (low + high));
  }
  double sum = 0;
  for (const Sphere& s : spheres_) {
    const Split f = split(a, s.kind, low_band_), g = split(b, s.kind, low_band_);
    CrossPower k(low_band_);
    k.add(f.low, g.low, 1.0);
    const double low = std::max(0.0, f.low_energy + g.low_energy - 2 * best(k));
    sum += s.weight * std::sqrt(scale_ * (low + squared_norm_gap(f, g)));
  }
  return sum;
}

}  // namespace vp::server
