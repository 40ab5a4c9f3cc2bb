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
// AVX.)
[[gnu::always_inline]] inline void largest_loops(const float* rows, std::size_t terms,
                                                 std::size_t stride, const float* const* b,
                                                 float* out) {
  constexpr float lowest = -std::numeric_limits<float>::infinity();
  Float8 best0 = {lowest, lowest, lowest, lowest, lowest, lowest, lowest, lowest};
  Float8 best1 = best0, best2 = best0, best3 = best0;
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
    s00 = s00 > s01 ? s00 : s01, s00 = s00 > s02 ? s00 : s02, best0 = best0 > s00 ? best0 : s00;
    s10 = s10 > s11 ? s10 : s11, s10 = s10 > s12 ? s10 : s12, best1 = best1 > s10 ? best1 : s10;
    s20 = s20 > s21 ? s20 : s21, s20 = s20 > s22 ? s20 : s22, best2 = best2 > s20 ? best2 : s20;
    s30 = s30 > s31 ? s30 : s31, s30 = s30 > s32 ? s30 : s32, best3 = best3 > s30 ? best3 : s30;
  }
  const Float8* best[kGridBatch] = {&best0, &best1, &best2, &best3};
  for (std::size_t c = 0; c < kGridBatch; ++c) {
    float value = (*best[c])[0];
    for (int t = 1; t < 8; ++t) value = std::max(value, (*best[c])[t]);
    out[c] = value;
  }
}

void largest_default(const float* rows, std::size_t terms, std::size_t stride,
                     const float* const* b, float* out) {
  largest_loops(rows, terms, stride, b, out);
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2,fma"))) void largest_avx2(const float* rows, std::size_t terms,
                                                      std::size_t stride, const float* const* b,
                                                      float* out) {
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
                         const float* const* b, float* out) {
  VP_CHECK(stride % kGridStride == 0);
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
  correlation_ = std::make_shared<const So3Correlation>(
      low_band_, low_band_search(low_band_, angle_steps, beta_steps));
  points_ = correlation_->coarse_points();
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

void GridScreen::operator()(const Query& query, std::span<const float* const> features,
                            std::span<const float> low, std::span<double> out) const {
  const std::size_t count = features.size(), per = kinds_.size() * terms_;
  VP_CHECK(count >= 1 && count <= kGridBatch && low.size() == count * per && out.size() == count);
  thread_local std::vector<float> b, mirrored;
  std::fill(out.begin(), out.end(), 0.0);
  for (std::size_t k = 0; k < groups_.size(); ++k) {
    const Group& group = groups_[k];
    const std::size_t width = group.spheres.size() * terms_;
    b.resize(kGridBatch * width);
    double energy[kGridBatch], high[kGridBatch];
    const float* each[kGridBatch];
    for (std::size_t c = 0; c < kGridBatch; ++c) {
      each[c] = b.data() + std::min(c, count - 1) * width;  // a short batch repeats its last
    }
    for (std::size_t c = 0; c < count; ++c) {
      float* to = b.data() + c * width;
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
    const std::vector<float>& rows = query.rows[k];
    float best[kGridBatch];
    largest_grid_values(rows.data(), width, stride_, each, best);
    if (mirror_) {
      mirrored.resize(b.size());
      for (std::size_t i = 0; i < b.size(); ++i) mirrored[i] = b[i] * mirror_signs_[i % terms_];
      for (std::size_t c = 0; c < kGridBatch; ++c) {
        each[c] = mirrored.data() + std::min(c, count - 1) * width;
      }
      float other[kGridBatch];
      largest_grid_values(rows.data(), width, stride_, each, other);
      for (std::size_t c = 0; c < kGridBatch; ++c) best[c] = std::max(best[c], other[c]);
    }
    for (std::size_t c = 0; c < count; ++c) {
      out[c] += std::sqrt(std::max(0.0, energy[c] - 2 * static_cast<double>(best[c])) + high[c]);
    }
  }
}

CandidateScreen GridScreen::candidate_screen(const Query& query) const {
  return {kinds_, terms_, kGridBatch,
          [this, &query](std::span<const float* const> rows, std::span<const float> low,
                         std::span<double> values) { (*this)(query, rows, low, values); }};
}

}  // namespace vp::server
