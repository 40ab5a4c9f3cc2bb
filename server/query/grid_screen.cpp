#include "query/grid_screen.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>
#include <limits>
#include <numbers>

#include "common/cpu_features.h"
#include "common/error.h"
#include "similarity/band_invariants.h"
#include "similarity/spherical_harmonic_fit.h"

namespace vp::server {

namespace {

using Float8 = float __attribute__((vector_size(32)));

// Four candidates at once, 24 points at a time: each row's three vectors, loaded once, meet the
// four candidates' coefficients in twelve accumulators, so the loads keep up with the
// multiplications. Named accumulators, not arrays: GCC keeps those in registers. (Loads by memcpy
// and no vector passed by value: a 32-byte vector in a signature would change the ABI without
// AVX.) Each lane keeps its largest value and the point it was at (as a float: exact below 2^24);
// a later point replaces it only when larger, so ties go to the first.
#define VP_KEEP_LARGER(best, at, s, point) \
  at = s > best ? point : at;              \
  best = s > best ? s : best
[[gnu::always_inline]] inline void largest_loops(const float* rows, std::size_t terms,
                                                 std::size_t stride, const float* const* b,
                                                 GridSlots* out) {
  constexpr float lowest = -std::numeric_limits<float>::infinity();
  Float8 best0 = {lowest, lowest, lowest, lowest, lowest, lowest, lowest, lowest};
  Float8 best1 = best0, best2 = best0, best3 = best0;
  Float8 at0{}, at1{}, at2{}, at3{};
  const Float8 lane = {0, 1, 2, 3, 4, 5, 6, 7};
  static_assert(kGridBatch == 4, "the loops below take four candidates");
  const float *b0 = b[0], *b1 = b[1], *b2 = b[2], *b3 = b[3];
  for (std::size_t j = 0; j < stride; j += 24) {
    Float8 s00{}, s01{}, s02{}, s10{}, s11{}, s12{}, s20{}, s21{}, s22{}, s30{}, s31{}, s32{};
    const float* r = rows + j;
    for (std::size_t i = 0; i < terms; ++i, r += stride) {
      Float8 r0, r1, r2;
      std::memcpy(&r0, r, sizeof r0);
      std::memcpy(&r1, r + 8, sizeof r1);
      std::memcpy(&r2, r + 16, sizeof r2);
      float c = b0[i];
      Float8 x = {c, c, c, c, c, c, c, c};
      s00 += x * r0, s01 += x * r1, s02 += x * r2;
      c = b1[i];
      x = Float8{c, c, c, c, c, c, c, c};
      s10 += x * r0, s11 += x * r1, s12 += x * r2;
      c = b2[i];
      x = Float8{c, c, c, c, c, c, c, c};
      s20 += x * r0, s21 += x * r1, s22 += x * r2;
      c = b3[i];
      x = Float8{c, c, c, c, c, c, c, c};
      s30 += x * r0, s31 += x * r1, s32 += x * r2;
    }
    const float first = static_cast<float>(j);
    const Float8 p0 = lane + first, p1 = p0 + 8.0f, p2 = p0 + 16.0f;
    VP_KEEP_LARGER(best0, at0, s00, p0);
    VP_KEEP_LARGER(best0, at0, s01, p1);
    VP_KEEP_LARGER(best0, at0, s02, p2);
    VP_KEEP_LARGER(best1, at1, s10, p0);
    VP_KEEP_LARGER(best1, at1, s11, p1);
    VP_KEEP_LARGER(best1, at1, s12, p2);
    VP_KEEP_LARGER(best2, at2, s20, p0);
    VP_KEEP_LARGER(best2, at2, s21, p1);
    VP_KEEP_LARGER(best2, at2, s22, p2);
    VP_KEEP_LARGER(best3, at3, s30, p0);
    VP_KEEP_LARGER(best3, at3, s31, p1);
    VP_KEEP_LARGER(best3, at3, s32, p2);
  }
  const Float8* best[kGridBatch] = {&best0, &best1, &best2, &best3};
  const Float8* at[kGridBatch] = {&at0, &at1, &at2, &at3};
  for (std::size_t c = 0; c < kGridBatch; ++c) {
    for (int t = 0; t < 8; ++t) {
      out[c].value[t] = (*best[c])[t];
      out[c].point[t] = static_cast<std::uint32_t>((*at[c])[t]);
    }
  }
}
#undef VP_KEEP_LARGER

void largest_default(const float* rows, std::size_t terms, std::size_t stride,
                     const float* const* b, GridSlots* out) {
  largest_loops(rows, terms, stride, b, out);
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2,fma"))) void largest_avx2(const float* rows, std::size_t terms,
                                                      std::size_t stride, const float* const* b,
                                                      GridSlots* out) {
  largest_loops(rows, terms, stride, b, out);
}
#endif

double squared_norm(std::span<const float> v) {
  double sum = 0;
  for (const float x : v) sum += static_cast<double>(x) * x;
  return sum;
}

}  // namespace

void largest_grid_values(const float* rows, std::size_t terms, std::size_t stride,
                         const float* const* b, GridSlots* out) {
  VP_CHECK(stride % kGridStride == 0 && stride < (std::size_t{1} << 24));
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool avx2 = use_avx2_kernels();
  if (avx2) return largest_avx2(rows, terms, stride, b, out);
#endif
  largest_default(rows, terms, stride, b, out);
}

GridScreen::GridScreen(const Comparer& comparer, int low_band, int angle_steps, int beta_steps) {
  if (comparer.bands() == 0) {
    throw Error(ErrorCode::invalid_argument, "the grid screen needs the SO(3) search");
  }
  const SimilaritySettings& settings = comparer.settings();
  mirror_ = settings.registration.mirror;
  low_band_ = std::clamp(low_band, 1, comparer.bands());
  terms_ = harmonic_count(low_band_);
  invariants_ = band_invariant_count(comparer.bands());
  high_from_ = first_band_invariant(low_band_ + 1);
  const double root_scale =
      std::sqrt(static_cast<double>(comparer.viewpoint_count()) / (4 * std::numbers::pi));
  for (const SphereKind kind : comparer.compared_kinds()) {
    for (const SphereWeight& w : settings.weights) {
      if (w.kind != kind || w.weight <= 0) continue;
      kinds_.push_back(kind);
      factors_.push_back((settings.shared_rotation ? std::sqrt(w.weight) : w.weight) * root_scale /
                         w.scale);
    }
  }
  if (settings.shared_rotation) {
    groups_.emplace_back();
    for (std::size_t s = 0; s < kinds_.size(); ++s) groups_.back().spheres.push_back(s);
  } else {
    for (std::size_t s = 0; s < kinds_.size(); ++s) groups_.push_back({{s}});
  }
  for (int l = 0; l <= low_band_; ++l) {
    for (int m = -l; m <= l; ++m) mirror_signs_.push_back((l + m) % 2 == 0 ? 1.0f : -1.0f);
  }
  So3SearchSettings search;
  search.coarse_band = low_band_;
  search.coarse_angle_steps = std::max(angle_steps, 2 * low_band_ + 1);
  search.coarse_beta_steps = std::max(beta_steps, 2);
  correlation_ = std::make_shared<const So3Correlation>(low_band_, search);
  points_ = correlation_->coarse_points();
  angle_steps_ = static_cast<std::size_t>(search.coarse_angle_steps);
  beta_steps_ = static_cast<std::size_t>(search.coarse_beta_steps);
  for (std::size_t point = 0; point < points_; ++point) {
    grid_.push_back({static_cast<int>(point / (angle_steps_ * angle_steps_)),
                     static_cast<int>(point / angle_steps_ % angle_steps_),
                     static_cast<int>(point % angle_steps_)});
  }
  words_ = (points_ + 63) / 64;
  adjacent_.assign(points_ * words_, 0);
  for (std::size_t p = 0; p < points_; ++p) {
    for (std::size_t q = 0; q < points_; ++q) {
      if (neighbours(p, q)) adjacent_[p * words_ + q / 64] |= std::uint64_t{1} << (q % 64);
    }
  }
  stride_ = (points_ + kGridStride - 1) / kGridStride * kGridStride;
}

GridScreen::Query GridScreen::prepare(const HarmonicSignature& signature,
                                      std::span<const float> features) const {
  VP_CHECK(features.size() >= kinds_.size() * invariants_);
  Query out;
  out.features.assign(features.begin(), features.end());
  std::vector<double> real(terms_, 0.0);
  std::vector<std::complex<double>> fixed(terms_), unit(terms_);
  std::vector<float> values;
  CrossPower power(low_band_);
  for (const Group& group : groups_) {
    std::vector<float>& rows = out.rows.emplace_back(group.spheres.size() * terms_ * stride_);
    double energy = 0;
    for (std::size_t g = 0; g < group.spheres.size(); ++g) {
      const std::size_t s = group.spheres[g];
      const std::size_t at = signature.position(kinds_[s]);
      if (at == signature.kinds.size()) {
        throw Error(ErrorCode::invalid_argument,
                    std::string("signature has no ") + sphere_name(kinds_[s]) + " sphere");
      }
      const std::span<const float> a = signature.sphere(at).first(terms_);
      const double f2 = factors_[s] * factors_[s];
      energy += f2 * squared_norm(a);
      real.assign(a.begin(), a.end());
      complex_coefficients(real, fixed);
      // Row i: C of the query with the i-th real harmonic over the grid (times f_s^2).
      for (std::size_t i = 0; i < terms_; ++i) {
        std::fill(real.begin(), real.end(), 0.0);
        real[i] = 1;
        complex_coefficients(real, unit);
        power.clear();
        power.add(fixed, unit, f2);
        correlation_->coarse_values(power, values);
        float* row = rows.data() + (g * terms_ + i) * stride_;
        std::copy(values.begin(), values.end(), row);
        std::fill(row + points_, row + stride_, values.back());
      }
    }
    out.energies.push_back(energy);
  }
  return out;
}

void GridScreen::slots_of(const Query& query, std::size_t k, std::size_t count,
                          std::span<const float> b, GridSlots* plain, GridSlots* flipped) const {
  thread_local std::vector<float> mirrored;
  const std::size_t width = groups_[k].spheres.size() * terms_;
  const float* each[kGridBatch];
  for (std::size_t c = 0; c < kGridBatch; ++c) {
    each[c] = b.data() + std::min(c, count - 1) * width;  // a short batch repeats its last
  }
  largest_grid_values(query.rows[k].data(), width, stride_, each, plain);
  if (!mirror_) return;
  mirrored.resize(count * width);
  for (std::size_t i = 0; i < mirrored.size(); ++i) {
    mirrored[i] = b[i] * mirror_signs_[i % terms_];
  }
  for (std::size_t c = 0; c < kGridBatch; ++c) {
    each[c] = mirrored.data() + std::min(c, count - 1) * width;
  }
  largest_grid_values(query.rows[k].data(), width, stride_, each, flipped);
}

void GridScreen::operator()(const Query& query, std::span<const float* const> features,
                            std::span<const float> low, std::span<double> out) const {
  const std::size_t count = features.size(), per = kinds_.size() * terms_;
  VP_CHECK(count >= 1 && count <= kGridBatch && low.size() == count * per && out.size() == count);
  thread_local std::vector<float> b;
  std::fill(out.begin(), out.end(), 0.0);
  for (std::size_t k = 0; k < groups_.size(); ++k) {
    const Group& group = groups_[k];
    b.resize(count * group.spheres.size() * terms_);
    double energy[kGridBatch], high[kGridBatch];
    float* to = b.data();
    for (std::size_t c = 0; c < count; ++c) {
      energy[c] = query.energies[k];
      high[c] = 0;
      for (const std::size_t s : group.spheres) {
        const std::span<const float> own = low.subspan(c * per + s * terms_, terms_);
        to = std::copy(own.begin(), own.end(), to);
        energy[c] += factors_[s] * factors_[s] * squared_norm(own);
        for (std::size_t i = s * invariants_ + high_from_; i < (s + 1) * invariants_; ++i) {
          const double gap = static_cast<double>(features[c][i]) - query.features[i];
          high[c] += gap * gap;
        }
      }
    }
    GridSlots plain[kGridBatch], flipped[kGridBatch];
    slots_of(query, k, count, b, plain, flipped);
    for (std::size_t c = 0; c < count; ++c) {
      double largest = best_starts(plain[c], nullptr);
      if (mirror_) largest = std::max(largest, best_starts(flipped[c], nullptr));
      out[c] += std::sqrt(std::max(0.0, energy[c] - 2 * largest) + high[c]);
    }
  }
}

void GridScreen::starts(const Query& query, std::span<const HarmonicSignature* const> candidates,
                        std::span<LowBandBound::GridStarts> out) const {
  const std::size_t count = candidates.size();
  VP_CHECK(count >= 1 && count <= kGridBatch && out.size() == count);
  constexpr std::size_t most = LowBandBound::GridStarts::kMost;
  thread_local std::vector<float> b;
  for (LowBandBound::GridStarts& starts : out) starts.known.fill(false);
  for (std::size_t k = 0; k < groups_.size(); ++k) {
    const Group& group = groups_[k];
    b.resize(count * group.spheres.size() * terms_);
    float* to = b.data();
    for (const HarmonicSignature* signature : candidates) {
      for (const std::size_t s : group.spheres) {
        const std::size_t at = signature->position(kinds_[s]);
        if (at == signature->kinds.size()) {
          throw Error(ErrorCode::invalid_argument,
                      std::string("signature has no ") + sphere_name(kinds_[s]) + " sphere");
        }
        const std::span<const float> own = signature->sphere(at).first(terms_);
        to = std::copy(own.begin(), own.end(), to);
      }
    }
    GridSlots plain[kGridBatch], flipped[kGridBatch];
    slots_of(query, k, count, b, plain, flipped);
    for (std::size_t c = 0; c < count; ++c) {
      std::uint32_t points[2][most];
      best_starts(plain[c], points[0]);
      std::fill(points[1], points[1] + most, kNoStart);
      if (mirror_) best_starts(flipped[c], points[1]);
      for (const std::size_t s : group.spheres) {
        const auto kind = static_cast<std::size_t>(kinds_[s]);
        LowBandBound::GridStarts::Branch* branches[2] = {&out[c].plain[kind],
                                                         &out[c].mirrored[kind]};
        for (std::size_t m = 0; m < 2; ++m) {
          branches[m]->count = 0;
          for (const std::uint32_t point : points[m]) {
            if (point == kNoStart) continue;
            branches[m]->at[branches[m]->count++] = correlation_->coarse_angles(point);
          }
        }
        out[c].known[kind] = true;
      }
    }
  }
}

double GridScreen::best_starts(const GridSlots& slots, std::uint32_t* to) const {
  // Without branches on the data (a screen makes this for each grid of thousands of candidates,
  // on values no predictor guesses).
  std::size_t best = 0;
  for (std::size_t t = 1; t < kGridSlots; ++t) {
    const float v = slots.value[t], w = slots.value[best];
    best = v > w || (v == w && slots.point[t] < slots.point[best]) ? t : best;
  }
  if (to == nullptr) return slots.value[best];
  constexpr std::size_t most = LowBandBound::GridStarts::kMost;
  const std::size_t last = points_ - 1;  // padding repeats the last point
  std::array<std::size_t, most> chosen{};
  chosen[0] = std::min<std::size_t>(slots.point[best], last);
  std::size_t found = 1;
  std::uint32_t taken = 1u << best;  // slots chosen or next to one chosen
  for (; found < most; ++found) {
    const std::uint64_t* near = adjacent_.data() + chosen[found - 1] * words_;
    std::size_t next = kGridSlots;
    float next_value = -std::numeric_limits<float>::infinity();
    for (std::size_t t = 0; t < kGridSlots; ++t) {
      const std::size_t q = std::min<std::size_t>(slots.point[t], last);
      taken |= static_cast<std::uint32_t>((near[q / 64] >> (q % 64)) & 1) << t;
      const bool take = ((taken >> t) & 1) == 0 && slots.value[t] > next_value;
      next_value = take ? slots.value[t] : next_value;
      next = take ? t : next;
    }
    if (next == kGridSlots) break;
    taken |= 1u << next;
    chosen[found] = std::min<std::size_t>(slots.point[next], last);
  }
  for (std::size_t i = 0; i < most; ++i) {
    to[i] = i < found ? static_cast<std::uint32_t>(chosen[i]) : kNoStart;
  }
  return slots.value[best];
}

bool GridScreen::neighbours(std::size_t p, std::size_t q) const {
  const GridPoint& x = grid_[p];
  const GridPoint& y = grid_[q];
  const int steps = static_cast<int>(angle_steps_);
  auto near = [steps](int d) {  // on a circle of `steps`, |d| < 2 steps
    d += d < 0 ? steps : 0;
    d += d < 0 ? steps : 0;
    d -= d >= steps ? steps : 0;
    return (d <= 1) | (d >= steps - 1);
  };
  const int beta_gap = x.beta - y.beta;
  const bool same = beta_gap == 0;
  // At a pole only alpha + gamma (beta near 0) or alpha - gamma (near pi) tells rotations apart.
  const bool north = same & (x.beta == 0),
             south = same & (x.beta + 1 == static_cast<int>(beta_steps_));
  return (beta_gap >= -1) & (beta_gap <= 1) &
         ((near(x.alpha - y.alpha) & near(x.gamma - y.gamma)) |
          (north & near(x.alpha + x.gamma - y.alpha - y.gamma)) |
          (south & near(x.alpha - x.gamma - y.alpha + y.gamma)));
}

CandidateScreen GridScreen::candidate_screen(const Query& query) const {
  return {kinds_, terms_, kGridBatch,
          [this, &query](std::span<const float* const> rows, std::span<const float> low,
                         std::span<double> values) { (*this)(query, rows, low, values); }};
}

}  // namespace vp::server
