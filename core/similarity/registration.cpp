#include "similarity/registration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <numeric>
#include <utility>

#include "common/error.h"

namespace vp {

namespace {

// Every rotation is first scored on the 42 viewpoints of the level-1 sphere (a lower bound of its
// full distance). The rotations with the smallest bounds are finished first, which gives a tight
// best distance early; the rest are then swept in memory order (their maps stream through the
// cache), skipping any whose bound already reaches the best and giving up on the others once their
// partial sum does: exact, and most rotations cost a fraction of their lookups.
constexpr std::size_t prefix_viewpoints = 42;
constexpr std::size_t seed_rotations = 16;
// A shared rotation checks its combined cost (7.3) against the bound this often.
constexpr std::size_t joint_chunk = 64;

// Keeps the k smallest (value, index) pairs; its worst value bounds the early exit.
class BestFew {
 public:
  explicit BestFew(std::size_t k) : k_(k) {}
  float bound() const {
    return entries_.size() < k_ ? std::numeric_limits<float>::infinity() : entries_.back().first;
  }
  void offer(float value, std::size_t index) {
    if (value >= bound()) return;
    entries_.emplace_back(value, index);
    std::sort(entries_.begin(), entries_.end());
    if (entries_.size() > k_) entries_.pop_back();
  }
  const std::vector<std::pair<float, std::size_t>>& entries() const { return entries_; }

 private:
  std::size_t k_;
  std::vector<std::pair<float, std::size_t>> entries_;
};

// Finishes the `seed_rotations` (at least k) rotations of smallest `bounds` into `best` with
// `finish(r, bound, prefix_sum)` (the exact cost, or >= bound), and marks them done.
template <class Finish>
void finish_seeds(std::vector<float>& bounds, BestFew& best, std::size_t k, const Finish& finish) {
  std::vector<std::uint32_t> order(bounds.size());
  std::iota(order.begin(), order.end(), 0u);
  const std::size_t seeds = std::min(bounds.size(), std::max(k, seed_rotations));
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(seeds), order.end(),
                    [&](std::uint32_t a, std::uint32_t b) {
                      return bounds[a] < bounds[b] || (bounds[a] == bounds[b] && a < b);
                    });
  for (std::size_t s = 0; s < seeds; ++s) {
    const std::uint32_t r = order[s];
    best.offer(finish(r, best.bound(), bounds[r]), r);
    bounds[r] = std::numeric_limits<float>::infinity();
  }
}

// The k best grid rotations by `finish`, with `prefix(r)` a lower bound of the cost on the same
// monotone scale: the seeds first, then every other rotation in order.
template <class Prefix, class Finish>
BestFew search_grid(std::size_t rotations, std::size_t k, const Prefix& prefix,
                    const Finish& finish) {
  std::vector<float> bounds(rotations);
  for (std::size_t r = 0; r < rotations; ++r) bounds[r] = prefix(r);
  BestFew best(k);
  finish_seeds(bounds, best, k, finish);
  for (std::size_t r = 0; r < rotations; ++r) {
    if (bounds[r] < best.bound()) best.offer(finish(r, best.bound(), bounds[r]), r);
  }
  return best;
}

}  // namespace

std::shared_ptr<const RegistrationPlan> make_registration_plan(
    int sphere_level, const RegistrationSettings& settings) {
  return std::make_shared<const RegistrationPlan>(
      make_viewpoint_sphere(sphere_level),
      thesis_rotation_grid(settings.step_degrees, settings.mirror), settings.interpolation);
}

namespace {

void check_sizes(const RegistrationPlan& plan,
                 std::initializer_list<std::span<const float>> spheres) {
  for (const auto& s : spheres) {
    if (s.size() != plan.viewpoint_count()) {
      throw Error(ErrorCode::invalid_argument, "registration: sphere sizes do not match the plan");
    }
  }
}

// The registration of the best grid rotation found for one pair of spheres.
Registration registration_from(const RegistrationPlan& plan, const BestFew& best) {
  const auto& [best_squared, best_index] = best.entries().front();
  Registration result;
  result.distance = std::sqrt(static_cast<double>(best_squared));
  result.nearest = plan.rotation(best_index);
  result.rotation = result.nearest.matrix;
  return result;
}

// The grid search of register_spheres for one pair of spheres.
BestFew search_one(const RegistrationPlan& plan, std::span<const float> fixed,
                   std::span<const float> floating, std::size_t k) {
  const std::size_t n = plan.viewpoint_count();
  const std::size_t prefix = std::min(prefix_viewpoints, n);
  return search_grid(
      plan.rotation_count(), k,
      [&](std::size_t r) {
        return plan.squared_distance(r, fixed, floating, std::numeric_limits<float>::infinity(), 0,
                                     prefix);
      },
      [&](std::size_t r, float bound, float prefix_sum) {
        return plan.squared_distance(r, fixed, floating, bound, prefix, n, prefix_sum);
      });
}

std::vector<float> interleaved(std::span<const float> a, std::span<const float> b) {
  std::vector<float> out(2 * a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[2 * i] = a[i], out[2 * i + 1] = b[i];
  return out;
}

// The grid searches of two pairs of spheres in one sweep (nearest interpolation): the prefixes of
// both come from one pass over the maps, and a rotation that both still need is summed for both
// with one lookup per viewpoint until one gives up; the other then goes on alone. The results are
// those of two separate searches.
std::pair<BestFew, BestFew> search_each(const RegistrationPlan& plan,
                                        std::span<const float> fixed_a,
                                        std::span<const float> floating_a,
                                        std::span<const float> fixed_b,
                                        std::span<const float> floating_b, std::size_t k) {
  const std::size_t n = plan.viewpoint_count(), rotations = plan.rotation_count();
  const std::size_t prefix = std::min(prefix_viewpoints, n);
  constexpr float infinity = std::numeric_limits<float>::infinity();
  const std::vector<float> fixed_pairs = interleaved(fixed_a, fixed_b);
  const std::vector<float> floating_pairs = interleaved(floating_a, floating_b);
  std::vector<float> bounds_a(rotations), bounds_b(rotations);
  for (std::size_t r = 0; r < rotations; ++r) {
    float sa = 0, sb = 0;
    plan.squared_distances(r, fixed_pairs, floating_pairs, sa, sb, infinity, infinity, 0, prefix);
    bounds_a[r] = sa;
    bounds_b[r] = sb;
  }
  BestFew best_a(k), best_b(k);
  finish_seeds(bounds_a, best_a, k, [&](std::size_t r, float bound, float prefix_sum) {
    return plan.squared_distance(r, fixed_a, floating_a, bound, prefix, n, prefix_sum);
  });
  finish_seeds(bounds_b, best_b, k, [&](std::size_t r, float bound, float prefix_sum) {
    return plan.squared_distance(r, fixed_b, floating_b, bound, prefix, n, prefix_sum);
  });
  for (std::size_t r = 0; r < rotations; ++r) {
    const float limit_a = best_a.bound(), limit_b = best_b.bound();
    float sa = bounds_a[r], sb = bounds_b[r];
    std::size_t from = prefix;
    const bool need_a = sa < limit_a, need_b = sb < limit_b;
    if (need_a && need_b) {
      from = plan.squared_distances(r, fixed_pairs, floating_pairs, sa, sb, limit_a, limit_b,
                                    prefix, n);
    }
    if (need_a && sa < limit_a) {
      best_a.offer(plan.squared_distance(r, fixed_a, floating_a, limit_a, from, n, sa), r);
    }
    if (need_b && sb < limit_b) {
      best_b.offer(plan.squared_distance(r, fixed_b, floating_b, limit_b, from, n, sb), r);
    }
  }
  return {std::move(best_a), std::move(best_b)};
}

}  // namespace

Registration register_spheres(const RegistrationPlan& plan, std::span<const float> fixed,
                              std::span<const float> floating) {
  check_sizes(plan, {fixed, floating});
  return registration_from(plan, search_one(plan, fixed, floating, 1));
}

std::pair<Registration, Registration> register_each(const RegistrationPlan& plan,
                                                    std::span<const float> fixed_a,
                                                    std::span<const float> floating_a,
                                                    std::span<const float> fixed_b,
                                                    std::span<const float> floating_b) {
  check_sizes(plan, {fixed_a, floating_a, fixed_b, floating_b});
  if (plan.interpolation() != Interpolation::nearest) {
    return {register_spheres(plan, fixed_a, floating_a),
            register_spheres(plan, fixed_b, floating_b)};
  }
  const auto [best_a, best_b] = search_each(plan, fixed_a, floating_a, fixed_b, floating_b, 1);
  return {registration_from(plan, best_a), registration_from(plan, best_b)};
}

JointRegistration register_jointly(const RegistrationPlan& plan, std::span<const float> fixed_a,
                                   std::span<const float> floating_a,
                                   std::span<const float> fixed_b,
                                   std::span<const float> floating_b, double alpha) {
  const std::size_t n = plan.viewpoint_count();
  check_sizes(plan, {fixed_a, floating_a, fixed_b, floating_b});
  if (!(alpha >= 0 && alpha <= 1))
    throw Error(ErrorCode::invalid_argument, "alpha must be in [0, 1]");
  const float a = static_cast<float>(alpha), b = static_cast<float>(1 - alpha);
  constexpr float infinity = std::numeric_limits<float>::infinity();
  const std::size_t prefix = std::min(prefix_viewpoints, n);
  // Combined cost of grid rotation r over viewpoints [first, last), giving up once it cannot beat
  // `bound`; a prefix gives a lower bound of the full cost.
  auto grid_cost = [&](std::size_t r, float bound, std::size_t first, std::size_t last) {
    const float limit_a = a > 0 ? (bound / a) * (bound / a) : infinity;
    const float sa = plan.squared_distance(r, fixed_a, floating_a, limit_a, first, last);
    if (sa >= limit_a) return infinity;
    const float rest = bound - a * std::sqrt(sa);
    const float limit_b = b > 0 ? (rest / b) * (rest / b) : infinity;
    const float sb = plan.squared_distance(r, fixed_b, floating_b, limit_b, first, last);
    if (sb >= limit_b) return infinity;
    return a * std::sqrt(sa) + b * std::sqrt(sb);
  };
  // With nearest interpolation both sums come from one pass over the map (interleaved pairs), the
  // combined cost checked against the bound every `joint_chunk` viewpoints.
  const bool nearest = plan.interpolation() == Interpolation::nearest;
  const std::vector<float> fixed_pairs =
      nearest ? interleaved(fixed_a, fixed_b) : std::vector<float>{};
  const std::vector<float> floating_pairs =
      nearest ? interleaved(floating_a, floating_b) : std::vector<float>{};
  auto pair_cost = [&](std::size_t r, float bound, std::size_t first, std::size_t last) {
    float sa = 0, sb = 0, cost = 0;
    for (std::size_t start = first; start < last; start += joint_chunk) {
      plan.squared_distances(r, fixed_pairs, floating_pairs, sa, sb, infinity, infinity, start,
                             std::min(last, start + joint_chunk));
      cost = a * std::sqrt(sa) + b * std::sqrt(sb);
      if (cost >= bound) return infinity;
    }
    return cost;
  };
  auto cost_of = [&](std::size_t r, float bound, std::size_t first, std::size_t last) {
    return nearest ? pair_cost(r, bound, first, last) : grid_cost(r, bound, first, last);
  };
  const BestFew best = search_grid(
      plan.rotation_count(), 1, [&](std::size_t r) { return cost_of(r, infinity, 0, prefix); },
      [&](std::size_t r, float bound, float) { return cost_of(r, bound, 0, n); });

  auto split = [&](const Matrix3& rotation) {
    return std::pair{
        std::sqrt(static_cast<double>(plan.squared_distance(rotation, fixed_a, floating_a))),
        std::sqrt(static_cast<double>(plan.squared_distance(rotation, fixed_b, floating_b)))};
  };
  JointRegistration result;
  const std::size_t index = best.entries().front().second;
  result.rotation = plan.rotation(index).matrix;
  result.nearest = plan.rotation(index);
  // The exact split at the chosen rotation (the grid maps and on-the-fly lookups agree).
  const auto [da, db] = split(result.rotation);
  result.distance_a = da;
  result.distance_b = db;
  return result;
}

}  // namespace vp
