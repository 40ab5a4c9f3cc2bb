#include "query/low_band_bound.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "common/error.h"
#include "similarity/band_invariants.h"
#include "similarity/spherical_harmonic_fit.h"

namespace vp::server {

namespace {

using Split = LowBandBound::Split;

// Fills `out` (its buffers reused) with one sphere of a signature.
void split_into(const HarmonicSignature& s, SphereKind kind, int low_band, Split& out) {
  const std::size_t at = s.position(kind);
  if (at == s.kinds.size()) {
    throw Error(ErrorCode::invalid_argument,
                std::string("signature has no ") + sphere_name(kind) + " sphere");
  }
  const std::span<const float> c = s.sphere(at);
  thread_local std::vector<double> real;
  real.assign(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(harmonic_count(low_band)));
  out.low_energy = 0;
  for (const double r : real) out.low_energy += r * r;
  out.low.resize(real.size());
  complex_coefficients(real, out.low);
  band_invariants(c, s.bands, out.invariants);
  out.high_from = first_band_invariant(low_band + 1);
}

// Sum of (a_i - b_i)^2 over entries [from, to) of two splits' invariants.
double squared_gap(const Split& f, const Split& g, std::size_t from, std::size_t to) {
  double sum = 0;
  for (std::size_t i = from; i < to; ++i) {
    sum += (f.invariants[i] - g.invariants[i]) * (f.invariants[i] - g.invariants[i]);
  }
  return sum;
}

// The bands above the low ones, by their invariants.
double squared_norm_gap(const Split& f, const Split& g) {
  return squared_gap(f, g, f.high_from, f.invariants.size());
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
  std::stable_sort(spheres_.begin(), spheres_.end(),
                   [](const Sphere& a, const Sphere& b) { return a.weight > b.weight; });
  So3SearchSettings search = low_band_search(low_band_, angle_steps, beta_steps);
  search.peaks = 2;
  search.finished = 1;
  search_ = std::make_shared<const So3Correlation>(low_band_, search);
}

LowBandBound::Query LowBandBound::prepare(const HarmonicSignature& query) const {
  Query out;
  out.spheres.resize(spheres_.size());
  for (std::size_t i = 0; i < spheres_.size(); ++i) {
    split_into(query, spheres_[i].kind, low_band_, out.spheres[i]);
  }
  return out;
}

std::pair<double, RotationStart> LowBandBound::best_correlation(const CrossPower& k) const {
  CorrelationMaximum best = search_->maximize(k);
  bool mirrored = false;
  if (mirror_) {
    const CorrelationMaximum m = search_->maximize(k.mirrored());
    if (m.value > best.value) best = m, mirrored = true;
  }
  return {best.value, RotationStart{best.angles, mirrored, true}};
}

double LowBandBound::operator()(const Query& query, const HarmonicSignature& b, double enough,
                                Detail* detail) const {
  VP_CHECK(query.spheres.size() == spheres_.size());
  thread_local std::vector<Split> splits;
  thread_local std::unique_ptr<CrossPower> power;
  if (!power || power->max_band() != low_band_) power = std::make_unique<CrossPower>(low_band_);
  splits.resize(spheres_.size());
  for (std::size_t i = 0; i < spheres_.size(); ++i) {
    split_into(b, spheres_[i].kind, low_band_, splits[i]);
  }
  if (shared_rotation_) {
    power->clear();
    double energies = 0, high = 0;
    for (std::size_t i = 0; i < spheres_.size(); ++i) {
      const Split &f = query.spheres[i], &g = splits[i];
      power->add(f.low, g.low, spheres_[i].weight);
      energies += spheres_[i].weight * (f.low_energy + g.low_energy);
      high += spheres_[i].weight * squared_norm_gap(f, g);
    }
    const auto [correlation, start] = best_correlation(*power);
    const double low = std::max(0.0, energies - 2 * correlation);
    if (detail != nullptr) {
      ++detail->searches;
      for (const Sphere& sphere : spheres_) {
        detail->starts[static_cast<std::size_t>(sphere.kind)] = start;
      }
    }
    return std::sqrt(scale_ * (low + high));
  }
  // Each sphere's bound by invariants first (no search), then the searches, heaviest sphere first,
  // each raising the sum by its gain over that bound (the registered low bands are at least their
  // invariants' gap).
  thread_local std::vector<double> by_norms;
  by_norms.resize(spheres_.size());
  double sum = 0;
  for (std::size_t i = 0; i < spheres_.size(); ++i) {
    const Split &f = query.spheres[i], &g = splits[i];
    by_norms[i] = std::sqrt(scale_ * (squared_gap(f, g, 0, f.high_from) + squared_norm_gap(f, g)));
    sum += spheres_[i].weight * by_norms[i];
  }
  for (std::size_t i = 0; i < spheres_.size() && sum < enough; ++i) {
    const Split &f = query.spheres[i], &g = splits[i];
    power->clear();
    power->add(f.low, g.low, 1.0);
    const auto [correlation, start] = best_correlation(*power);
    const double low = std::max(0.0, f.low_energy + g.low_energy - 2 * correlation);
    const double registered = std::sqrt(scale_ * (low + squared_norm_gap(f, g)));
    sum += spheres_[i].weight * std::max(0.0, registered - by_norms[i]);
    by_norms[i] = std::max(registered, by_norms[i]);
    if (detail != nullptr) {
      ++detail->searches;
      detail->starts[static_cast<std::size_t>(spheres_[i].kind)] = start;
    }
  }
  if (detail != nullptr) {
    for (std::size_t i = 0; i < spheres_.size(); ++i) {
      detail->floors[static_cast<std::size_t>(spheres_[i].kind)] = by_norms[i];
    }
  }
  return sum;
}

}  // namespace vp::server
