#include "similarity/so3_correlation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "common/error.h"
#include "similarity/spherical_harmonic_fit.h"

namespace vp {

namespace {

using Complex = std::complex<double>;
constexpr double pi = std::numbers::pi;

// exp(-i k theta) for k = first..last.
std::vector<Complex> phases(int first, int last, double theta) {
  std::vector<Complex> out(static_cast<std::size_t>(last - first + 1));
  const Complex step = std::polar(1.0, -theta);
  Complex value = std::polar(1.0, -first * theta);
  for (auto& p : out) {
    p = value;
    value *= step;
  }
  return out;
}

// C and its derivatives in (alpha, beta, gamma) at one point.
struct Local {
  double value = 0;
  std::array<double, 3> gradient{};  // d/dalpha, d/dbeta, d/dgamma
  std::array<double, 6> hessian{};   // aa, ab, ag, bb, bg, gg
};

// C = Re sum_{m >= 0} w_m sum_n T_mn exp(-i (m alpha + n gamma)), w_0 = 1, w_m = 2, with
// T_mn = sum_l K^l_mn d^l_mn(beta) (and T', T'' from d', d'').
Local evaluate(const CrossPower& k, const WignerD& d, const EulerZyz& at, int band,
               bool derivatives) {
  const auto& entries = k.entries();
  const std::vector<Complex> alpha_phase = phases(0, band, at.alpha);
  const std::vector<Complex> gamma_phase = phases(-band, band, at.gamma);
  Local out;
  for (int m = 0; m <= band; ++m) {
    const double weight = m == 0 ? 1.0 : 2.0;
    for (int n = -band; n <= band; ++n) {
      Complex t = 0, t1 = 0, t2 = 0;
      for (int l = std::max(m, std::abs(n)); l <= band; ++l) {
        const std::size_t i = wigner_index(l, m, n);
        t += entries[i] * d.value[i];
        if (derivatives) {
          t1 += entries[i] * d.first[i];
          t2 += entries[i] * d.second[i];
        }
      }
      const Complex e = weight * alpha_phase[static_cast<std::size_t>(m)] *
                        gamma_phase[static_cast<std::size_t>(n + band)];
      const Complex te = t * e;
      out.value += te.real();
      if (!derivatives) continue;
      const Complex t1e = t1 * e, t2e = t2 * e;
      const double fm = m, fn = n;
      // d/dalpha multiplies by -i m, d/dgamma by -i n: Re(-i z) = Im z.
      out.gradient[0] += fm * te.imag();
      out.gradient[1] += t1e.real();
      out.gradient[2] += fn * te.imag();
      out.hessian[0] -= fm * fm * te.real();
      out.hessian[1] += fm * t1e.imag();
      out.hessian[2] -= fm * fn * te.real();
      out.hessian[3] += t2e.real();
      out.hessian[4] += fn * t1e.imag();
      out.hessian[5] -= fn * fn * te.real();
    }
  }
  return out;
}

// Solves (mu I - H) x = g for symmetric 3x3 H (packed aa, ab, ag, bb, bg, gg) when that matrix is
// positive definite; false otherwise.
bool damped_newton_step(const std::array<double, 6>& h, const std::array<double, 3>& g, double mu,
                        std::array<double, 3>& x) {
  const double a[3][3] = {
      {mu - h[0], -h[1], -h[2]}, {-h[1], mu - h[3], -h[4]}, {-h[2], -h[4], mu - h[5]}};
  double l[3][3] = {};
  for (int j = 0; j < 3; ++j) {
    double diagonal = a[j][j];
    for (int p = 0; p < j; ++p) diagonal -= l[j][p] * l[j][p];
    if (!(diagonal > 1e-12)) return false;
    l[j][j] = std::sqrt(diagonal);
    for (int i = j + 1; i < 3; ++i) {
      double sum = a[i][j];
      for (int p = 0; p < j; ++p) sum -= l[i][p] * l[j][p];
      l[i][j] = sum / l[j][j];
    }
  }
  double y[3];
  for (int i = 0; i < 3; ++i) {
    double sum = g[static_cast<std::size_t>(i)];
    for (int p = 0; p < i; ++p) sum -= l[i][p] * y[p];
    y[i] = sum / l[i][i];
  }
  for (int i = 2; i >= 0; --i) {
    double sum = y[i];
    for (int p = i + 1; p < 3; ++p) sum -= l[p][i] * x[static_cast<std::size_t>(p)];
    x[static_cast<std::size_t>(i)] = sum / l[i][i];
  }
  return true;
}

}  // namespace

Matrix3 rotation_from_euler(const EulerZyz& angles) {
  return rotation_z(angles.alpha) * rotation_y(angles.beta) * rotation_z(angles.gamma);
}

CrossPower::CrossPower(int max_band)
    : max_band_(max_band), entries_(wigner_band_offset(max_band + 1)) {}

void CrossPower::add(std::span<const Complex> fixed, std::span<const Complex> floating,
                     double weight) {
  VP_CHECK(fixed.size() >= harmonic_count(max_band_) &&
           floating.size() >= harmonic_count(max_band_));
  for (int l = 0; l <= max_band_; ++l) {
    for (int m = 0; m <= l; ++m) {
      const Complex f = weight * std::conj(fixed[harmonic_index(l, m)]);
      Complex* row = entries_.data() + wigner_index(l, m, -l);
      const Complex* g = floating.data() + harmonic_index(l, -l);
      for (int n = 0; n <= 2 * l; ++n) row[n] += f * g[n];
    }
  }
}

void CrossPower::add(const CrossPower& other, double weight) {
  VP_CHECK(other.max_band_ == max_band_);
  for (std::size_t i = 0; i < entries_.size(); ++i) entries_[i] += weight * other.entries_[i];
}

CrossPower CrossPower::mirrored() const {
  // Y_ln(x, y, -z) = (-1)^(l+n) Y_ln(x, y, z).
  CrossPower out = *this;
  for (int l = 0; l <= max_band_; ++l) {
    for (int m = 0; m <= l; ++m) {
      for (int n = -l; n <= l; ++n) {
        if ((l + n) % 2 != 0) out.entries_[wigner_index(l, m, n)] *= -1.0;
      }
    }
  }
  return out;
}

struct So3Correlation::Grid {
  int angle_steps = 0;
  std::vector<double> betas;
  EulerZyz angles(std::size_t j, std::size_t a, std::size_t c) const {
    const double step = 2 * pi / angle_steps;
    return {static_cast<double>(a) * step, betas[j], static_cast<double>(c) * step};
  }
};

namespace {

std::vector<double> uniform_betas(int steps) {
  std::vector<double> betas;
  for (int j = 0; j < steps; ++j) betas.push_back(pi * (j + 0.5) / steps);
  return betas;
}

}  // namespace

So3Correlation::So3Correlation(int max_band, const So3SearchSettings& settings)
    : max_band_(max_band), settings_(settings), tables_(max_band) {
  settings_.coarse_band = std::min(settings_.coarse_band, max_band);
  if (settings_.coarse_band < 1 || settings_.coarse_angle_steps < 2 * settings_.coarse_band + 1 ||
      settings_.coarse_beta_steps < 2 || settings_.peaks < 1) {
    throw Error(ErrorCode::invalid_argument, "SO(3) search: coarse grid too small for its bands");
  }
  const WignerDTables coarse(settings_.coarse_band);
  for (double beta : uniform_betas(settings_.coarse_beta_steps)) {
    coarse_d_.emplace_back();
    coarse.evaluate(beta, coarse_d_.back(), false);
  }
}

std::vector<double> So3Correlation::grid_values(const CrossPower& k, int band, const Grid& grid,
                                                const std::vector<WignerD>* precomputed) const {
  const auto& entries = k.entries();
  const std::size_t steps = static_cast<std::size_t>(grid.angle_steps);
  const std::size_t width = static_cast<std::size_t>(2 * band + 1);
  // exp(-i m alpha_a) for m = 0..band and exp(-i n gamma_c) for n = -band..band.
  std::vector<Complex> alpha_phase((static_cast<std::size_t>(band) + 1) * steps);
  std::vector<Complex> gamma_phase(width * steps);
  for (std::size_t a = 0; a < steps; ++a) {
    const double angle = 2 * pi * static_cast<double>(a) / grid.angle_steps;
    const auto pa = phases(0, band, angle), pg = phases(-band, band, angle);
    for (std::size_t m = 0; m < pa.size(); ++m) alpha_phase[m * steps + a] = pa[m];
    for (std::size_t n = 0; n < width; ++n) gamma_phase[n * steps + a] = pg[n];
  }
  std::vector<double> values(grid.betas.size() * steps * steps);
  std::vector<Complex> t(static_cast<std::size_t>(band + 1) * width);
  std::vector<Complex> u(static_cast<std::size_t>(band + 1) * steps);
  WignerD d_here;
  for (std::size_t j = 0; j < grid.betas.size(); ++j) {
    const WignerD* d = &d_here;
    if (precomputed != nullptr) {
      d = &(*precomputed)[j];
    } else {
      tables_.evaluate(grid.betas[j], d_here, false);
    }
    for (int m = 0; m <= band; ++m) {  // T_mn(beta_j)
      for (int n = -band; n <= band; ++n) {
        Complex sum = 0;
        for (int l = std::max(m, std::abs(n)); l <= band; ++l) {
          const std::size_t i = wigner_index(l, m, n);
          sum += entries[i] * d->value[i];
        }
        t[static_cast<std::size_t>(m) * width + static_cast<std::size_t>(n + band)] = sum;
      }
    }
    for (std::size_t m = 0; m <= static_cast<std::size_t>(band); ++m) {  // U_m(gamma_c)
      for (std::size_t c = 0; c < steps; ++c) {
        Complex sum = 0;
        for (std::size_t n = 0; n < width; ++n)
          sum += t[m * width + n] * gamma_phase[n * steps + c];
        u[m * steps + c] = sum;
      }
    }
    for (std::size_t a = 0; a < steps; ++a) {  // C = U_0 + 2 Re sum_{m>0} exp(-i m alpha) U_m
      double* row = values.data() + (j * steps + a) * steps;
      for (std::size_t c = 0; c < steps; ++c) row[c] = u[c].real();
      for (std::size_t m = 1; m <= static_cast<std::size_t>(band); ++m) {
        const Complex p = 2.0 * alpha_phase[m * steps + a];
        const Complex* um = u.data() + m * steps;
        for (std::size_t c = 0; c < steps; ++c) {
          row[c] += p.real() * um[c].real() - p.imag() * um[c].imag();
        }
      }
    }
  }
  return values;
}

std::vector<EulerZyz> So3Correlation::best_local_maxima(const std::vector<double>& values,
                                                        const Grid& grid, std::size_t count) const {
  const std::size_t steps = static_cast<std::size_t>(grid.angle_steps);
  const std::size_t betas = grid.betas.size();
  auto at = [&](std::size_t j, std::size_t a, std::size_t c) {
    return values[(j * steps + a) * steps + c];
  };
  std::vector<std::pair<double, std::array<std::size_t, 3>>> maxima;
  for (std::size_t j = 0; j < betas; ++j) {
    for (std::size_t a = 0; a < steps; ++a) {
      for (std::size_t c = 0; c < steps; ++c) {
        const double v = at(j, a, c);
        bool is_maximum = true;
        for (int dj = -1; dj <= 1 && is_maximum; ++dj) {
          const auto jj = static_cast<std::ptrdiff_t>(j) + dj;
          if (jj < 0 || jj >= static_cast<std::ptrdiff_t>(betas)) continue;
          for (int da = -1; da <= 1 && is_maximum; ++da) {
            for (int dc = -1; dc <= 1; ++dc) {
              if (dj == 0 && da == 0 && dc == 0) continue;
              const std::size_t aa = (a + steps + static_cast<std::size_t>(da + 1) - 1) % steps;
              const std::size_t cc = (c + steps + static_cast<std::size_t>(dc + 1) - 1) % steps;
              if (at(static_cast<std::size_t>(jj), aa, cc) > v) {
                is_maximum = false;
                break;
              }
            }
          }
        }
        if (is_maximum) maxima.push_back({v, {j, a, c}});
      }
    }
  }
  std::sort(maxima.begin(), maxima.end(),
            [](const auto& x, const auto& y) { return x.first > y.first; });
  // Plateaus and the poles (beta near 0 or pi, where only alpha + gamma matters) can give one
  // rotation twice: keep maxima at least half a grid step apart.
  const double apart_degrees = 0.5 * 360.0 / grid.angle_steps;
  std::vector<EulerZyz> chosen;
  std::vector<Matrix3> chosen_rotations;
  for (const auto& [value, index] : maxima) {
    const EulerZyz angles = grid.angles(index[0], index[1], index[2]);
    const Matrix3 rotation = rotation_from_euler(angles);
    bool distinct = true;
    for (const Matrix3& r : chosen_rotations) {
      if (rotation_angle_between(r, rotation) < apart_degrees) distinct = false;
    }
    if (!distinct) continue;
    chosen.push_back(angles);
    chosen_rotations.push_back(rotation);
    if (chosen.size() == count) break;
  }
  return chosen;
}

CorrelationMaximum So3Correlation::newton(const CrossPower& k, const EulerZyz& start) const {
  WignerD d, d_next;
  EulerZyz x = start;
  tables_.evaluate(x.beta, d, true);
  Local here = evaluate(k, d, x, max_band_, true);
  double mu = 0;
  constexpr int max_iterations = 30;
  constexpr double max_step = 0.35;  // radians
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    std::array<double, 3> step{};
    // The damping grows until the model is concave (a maximum), then shrinks after each success.
    const double scale = std::max(
        {std::abs(here.hessian[0]), std::abs(here.hessian[3]), std::abs(here.hessian[5]), 1e-12});
    double damping = mu;
    while (!damped_newton_step(here.hessian, here.gradient, damping, step)) {
      damping = damping == 0 ? 1e-6 * scale : damping * 4;
    }
    const double length = std::sqrt(step[0] * step[0] + step[1] * step[1] + step[2] * step[2]);
    if (length > max_step) {
      for (auto& s : step) s *= max_step / length;
    }
    if (length < 1e-7) break;
    const EulerZyz next{x.alpha + step[0], x.beta + step[1], x.gamma + step[2]};
    tables_.evaluate(next.beta, d_next, true);  // reused buffers: no allocation per step
    const Local there = evaluate(k, d_next, next, max_band_, true);
    if (there.value > here.value) {
      x = next;
      here = there;
      mu = damping / 4;
    } else {
      mu = std::max(damping * 4, 1e-6 * scale);
      if (mu > 1e6 * scale) break;
    }
  }
  return {x, here.value};
}

CorrelationMaximum So3Correlation::maximize(const CrossPower& k) const {
  VP_CHECK(k.max_band() >= max_band_);
  Grid grid;
  grid.angle_steps = settings_.coarse_angle_steps;
  grid.betas = uniform_betas(settings_.coarse_beta_steps);
  const std::vector<double> values = grid_values(k, settings_.coarse_band, grid, &coarse_d_);
  CorrelationMaximum best;
  best.value = -std::numeric_limits<double>::infinity();
  for (const EulerZyz& start : best_local_maxima(values, grid, settings_.peaks)) {
    const CorrelationMaximum refined = newton(k, start);
    if (refined.value > best.value) best = refined;
  }
  return best;
}

CorrelationMaximum So3Correlation::maximize_exhaustively(const CrossPower& k, int angle_steps,
                                                         int beta_steps, std::size_t starts) const {
  VP_CHECK(k.max_band() >= max_band_ && angle_steps > 2 * max_band_ && beta_steps > 1);
  Grid grid;
  grid.angle_steps = angle_steps;
  grid.betas = uniform_betas(beta_steps);
  const std::vector<double> values = grid_values(k, max_band_, grid, nullptr);
  CorrelationMaximum best;
  best.value = -std::numeric_limits<double>::infinity();
  for (const EulerZyz& start : best_local_maxima(values, grid, starts)) {
    const CorrelationMaximum refined = newton(k, start);
    if (refined.value > best.value) best = refined;
  }
  return best;
}

std::vector<double> So3Correlation::correlations(std::span<const CrossPower* const> powers,
                                                 const EulerZyz& angles) const {
  WignerD d;
  tables_.evaluate(angles.beta, d, false);
  std::vector<double> out;
  for (const CrossPower* k : powers) {
    VP_CHECK(k->max_band() >= max_band_);
    out.push_back(evaluate(*k, d, angles, max_band_, false).value);
  }
  return out;
}

}  // namespace vp
