#include "similarity/registration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>

#include "common/error.h"

namespace vp {

namespace {

// The coarse SO(3) grid: 162 directions x 24 spins (about 15 degrees apart), refined locally from
// the best grid rotations of distinct basins (at least `basin_degrees` apart).
constexpr int so3_grid_level = 2;
constexpr int so3_grid_spins = 24;
constexpr std::size_t kept_grid_rotations = 8;
constexpr std::size_t refined_candidates = 2;
constexpr double basin_degrees = 20;
constexpr double refine_start_degrees = 4;
constexpr double refine_end_degrees = 0.5;
constexpr int moves_per_step = 3;
// Every rotation is first scored on the 42 viewpoints of the level-1 sphere (a lower bound of its
// full distance). The rotations with the smallest bounds are finished first, which gives a tight
// best distance early; the rest are then swept in memory order (their maps stream through the
// cache), skipping any whose bound already reaches the best and giving up on the others once their
// partial sum does: exact, and most rotations cost a fraction of their lookups.
constexpr std::size_t prefix_viewpoints = 42;
constexpr std::size_t seed_rotations = 16;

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

// The k best grid rotations by `finish(r, bound, prefix_sum)` (the exact cost, or >= bound), with
// `prefix(r)` a lower bound of the cost on the same monotone scale: the seeds with the smallest
// bounds first, then every other rotation in order.
template <class Prefix, class Finish>
BestFew search_grid(std::size_t rotations, std::size_t k, const Prefix& prefix,
                    const Finish& finish) {
  std::vector<float> bounds(rotations);
  for (std::size_t r = 0; r < rotations; ++r) bounds[r] = prefix(r);
  std::vector<std::uint32_t> order(rotations);
  std::iota(order.begin(), order.end(), 0u);
  const std::size_t seeds = std::min(rotations, std::max(k, seed_rotations));
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(seeds), order.end(),
                    [&](std::uint32_t a, std::uint32_t b) {
                      return bounds[a] < bounds[b] || (bounds[a] == bounds[b] && a < b);
                    });
  constexpr float done = std::numeric_limits<float>::infinity();
  BestFew best(k);
  for (std::size_t s = 0; s < seeds; ++s) {
    const std::uint32_t r = order[s];
    best.offer(finish(r, best.bound(), bounds[r]), r);
    bounds[r] = done;
  }
  for (std::size_t r = 0; r < rotations; ++r) {
    if (bounds[r] < best.bound()) best.offer(finish(r, best.bound(), bounds[r]), r);
  }
  return best;
}

// Up to `count` entries of `best`, skipping any within basin_degrees of one already taken.
std::vector<std::pair<float, std::size_t>> distinct_basins(const RegistrationPlan& plan,
                                                           const BestFew& best, std::size_t count) {
  std::vector<std::pair<float, std::size_t>> chosen;
  for (const auto& entry : best.entries()) {
    bool distinct = true;
    for (const auto& c : chosen) {
      if (plan.rotation(c.second).mirrored == plan.rotation(entry.second).mirrored &&
          rotation_angle_between(plan.rotation(c.second).matrix,
                                 plan.rotation(entry.second).matrix) < basin_degrees) {
        distinct = false;
      }
    }
    if (distinct) chosen.push_back(entry);
    if (chosen.size() == count) break;
  }
  return chosen;
}

// Hill-climbs from `start` by small rotations about the axes, halving the step; `cost(m, bound)` is
// any function of a rotation matrix, exact below `bound` and >= bound otherwise.
template <class Cost>
std::pair<double, Matrix3> refine_locally(const Matrix3& start, double start_cost,
                                          const Cost& cost) {
  Matrix3 best = start;
  double best_cost = start_cost;
  const std::array<Vec3, 3> axes{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  for (double step = refine_start_degrees; step >= refine_end_degrees - 1e-12; step /= 2) {
    const double radians = step * std::numbers::pi / 180.0;
    for (int move = 0; move < moves_per_step; ++move) {
      Matrix3 candidate_best = best;
      double candidate_cost = best_cost;
      for (const auto& axis : axes) {
        for (double sign : {-1.0, 1.0}) {
          const Matrix3 candidate = best * rotation_about_axis(axis, sign * radians);
          const double c = cost(candidate, candidate_cost);
          if (c < candidate_cost) candidate_cost = c, candidate_best = candidate;
        }
      }
      if (candidate_cost >= best_cost) break;
      best_cost = candidate_cost;
      best = candidate_best;
    }
  }
  return {best_cost, best};
}

}  // namespace

std::shared_ptr<const RegistrationPlan> make_registration_plan(
    int sphere_level, const RegistrationSettings& settings) {
  const ViewpointSphere sphere = make_viewpoint_sphere(sphere_level);
  std::vector<GridRotation> grid =
      settings.search == RotationSearch::thesis_grid
          ? thesis_rotation_grid(settings.step_degrees, settings.mirror)
          : uniform_rotation_grid(so3_grid_level, so3_grid_spins, settings.mirror);
  return std::make_shared<const RegistrationPlan>(sphere, std::move(grid), settings.interpolation);
}

Registration register_spheres(const RegistrationPlan& plan, std::span<const float> fixed,
                              std::span<const float> floating, bool refine) {
  const std::size_t n = plan.viewpoint_count();
  if (fixed.size() != n || floating.size() != n) {
    throw Error(ErrorCode::invalid_argument, "registration: sphere sizes do not match the plan");
  }
  const std::size_t prefix = std::min(prefix_viewpoints, n);
  const BestFew best = search_grid(
      plan.rotation_count(), refine ? kept_grid_rotations : 1,
      [&](std::size_t r) {
        return plan.squared_distance(r, fixed, floating, std::numeric_limits<float>::infinity(), 0,
                                     prefix);
      },
      [&](std::size_t r, float bound, float prefix_sum) {
        return plan.squared_distance(r, fixed, floating, bound, prefix, n, prefix_sum);
      });
  const auto& [best_squared, best_index] = best.entries().front();
  Registration result;
  result.distance = std::sqrt(static_cast<double>(best_squared));
  result.nearest = plan.rotation(best_index);
  result.rotation = result.nearest.matrix;
  if (!refine) return result;
  auto cost = [&](const Matrix3& rotation, double bound) {
    return static_cast<double>(
        plan.squared_distance(rotation, fixed, floating, static_cast<float>(bound)));
  };
  for (const auto& [squared, index] : distinct_basins(plan, best, refined_candidates)) {
    const auto [refined_squared, rotation] =
        refine_locally(plan.rotation(index).matrix, static_cast<double>(squared), cost);
    const double distance = std::sqrt(refined_squared);
    if (distance < result.distance) {
      result.distance = distance;
      result.rotation = rotation;
      result.nearest = plan.rotation(index);
    }
  }
  return result;
}

JointRegistration register_jointly(const RegistrationPlan& plan, std::span<const float> fixed_a,
                                   std::span<const float> floating_a,
                                   std::span<const float> fixed_b,
                                   std::span<const float> floating_b, double alpha, bool refine) {
  const std::size_t n = plan.viewpoint_count();
  if (fixed_a.size() != n || floating_a.size() != n || fixed_b.size() != n ||
      floating_b.size() != n) {
    throw Error(ErrorCode::invalid_argument, "registration: sphere sizes do not match the plan");
  }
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
  const BestFew best = search_grid(
      plan.rotation_count(), refine ? kept_grid_rotations : 1,
      [&](std::size_t r) { return grid_cost(r, infinity, 0, prefix); },
      [&](std::size_t r, float bound, float) { return grid_cost(r, bound, 0, n); });

  auto split = [&](const Matrix3& rotation) {
    return std::pair{
        std::sqrt(static_cast<double>(plan.squared_distance(rotation, fixed_a, floating_a))),
        std::sqrt(static_cast<double>(plan.squared_distance(rotation, fixed_b, floating_b)))};
  };
  JointRegistration result;
  double best_cost = std::numeric_limits<double>::infinity();
  const auto candidates = refine ? distinct_basins(plan, best, refined_candidates) : best.entries();
  for (const auto& [value, index] : candidates) {
    Matrix3 rotation = plan.rotation(index).matrix;
    double cost_value = value;
    if (refine) {
      auto cost = [&](const Matrix3& m, double) {
        const auto [da, db] = split(m);
        return alpha * da + (1 - alpha) * db;
      };
      std::tie(cost_value, rotation) = refine_locally(rotation, cost(rotation, 0), cost);
    }
    if (cost_value < best_cost) {
      best_cost = cost_value;
      result.rotation = rotation;
      result.nearest = plan.rotation(index);
    }
  }
  // The exact split at the chosen rotation (the grid maps and on-the-fly lookups agree).
  const auto [da, db] = split(result.rotation);
  result.distance_a = da;
  result.distance_b = db;
  return result;
}

}  // namespace vp
