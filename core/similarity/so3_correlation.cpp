#include "similarity/so3_correlation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "common/error.h"
#include "similarity/spherical_harmonic_fit.h"

namespace vp {

namespace {

using Complex = std::complex<double>;
constexpr double pi = std::numbers::pi;

// C and its derivatives in (alpha, beta, gamma) at one point.
struct Local {
  double value = 0;
  std::array<double, 3> gradient{};  // d/dalpha, d/dbeta, d/dgamma
  std::array<double, 6> hessian{};   // aa, ab, ag, bb, bg, gg
};

// C = Re sum_{m >= 0} w_m sum_n T_mn exp(-i (m alpha + n gamma)), w_0 = 1, w_m = 2, with
// T_mn = sum_l K^l_mn d^l_mn(beta) (and T', T'' from d', d''). Real arithmetic throughout (the
// sums over l run down one column of both layouts).
Local evaluate(const CrossPower& k, const WignerDTables& tables, const WignerD& d,
               const EulerZyz& at, bool derivatives) {
  const int band = tables.max_band();
  const WignerLayout& kl = k.layout();
  const WignerLayout& dl = tables.layout();
  const double* kr = k.real().data();
  const double* ki = k.imaginary().data();
  std::vector<double> cos_a(static_cast<std::size_t>(band) + 1), sin_a(cos_a.size());
  std::vector<double> cos_g(static_cast<std::size_t>(2 * band) + 1), sin_g(cos_g.size());
  for (int m = 0; m <= band; ++m) {
    cos_a[static_cast<std::size_t>(m)] = std::cos(m * at.alpha);
    sin_a[static_cast<std::size_t>(m)] = std::sin(m * at.alpha);
  }
  for (int n = -band; n <= band; ++n) {
    cos_g[static_cast<std::size_t>(n + band)] = std::cos(n * at.gamma);
    sin_g[static_cast<std::size_t>(n + band)] = std::sin(n * at.gamma);
  }
  Local out;
  for (int m = 0; m <= band; ++m) {
    const double weight = m == 0 ? 1.0 : 2.0;
    for (int n = -band; n <= band; ++n) {
      const std::size_t count = static_cast<std::size_t>(band - WignerLayout::first_band(m, n) + 1);
      const double* kr_column = kr + kl.column(m, n);
      const double* ki_column = ki + kl.column(m, n);
      const std::size_t dc = dl.column(m, n);
      double tr = 0, ti = 0, t1r = 0, t1i = 0, t2r = 0, t2i = 0;
      for (std::size_t j = 0; j < count; ++j) {
        const double dv = d.value[dc + j];
        tr += kr_column[j] * dv;
        ti += ki_column[j] * dv;
      }
      if (derivatives) {
        for (std::size_t j = 0; j < count; ++j) {
          const double d1 = d.first[dc + j], d2 = d.second[dc + j];
          t1r += kr_column[j] * d1;
          t1i += ki_column[j] * d1;
          t2r += kr_column[j] * d2;
          t2i += ki_column[j] * d2;
        }
      }
      // exp(-i phi) with phi = m alpha + n gamma, weighted.
      const std::size_t mi = static_cast<std::size_t>(m), ni = static_cast<std::size_t>(n + band);
      const double ce = weight * (cos_a[mi] * cos_g[ni] - sin_a[mi] * sin_g[ni]);
      const double se = weight * (sin_a[mi] * cos_g[ni] + cos_a[mi] * sin_g[ni]);
      // T e^{-i phi} = (tr + i ti)(ce - i se).
      const double re = tr * ce + ti * se, im = ti * ce - tr * se;
      out.value += re;
      if (!derivatives) continue;
      const double re1 = t1r * ce + t1i * se, im1 = t1i * ce - t1r * se;
      const double re2 = t2r * ce + t2i * se;
      const double fm = m, fn = n;
      // d/dalpha multiplies by -i m, d/dgamma by -i n: Re(-i z) = Im z.
      out.gradient[0] += fm * im;
      out.gradient[1] += re1;
      out.gradient[2] += fn * im;
      out.hessian[0] -= fm * fm * re;
      out.hessian[1] += fm * im1;
      out.hessian[2] -= fm * fn * re;
      out.hessian[3] += re2;
      out.hessian[4] += fn * im1;
      out.hessian[5] -= fn * fn * re;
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

std::vector<double> uniform_betas(int steps) {
  std::vector<double> betas;
  for (int j = 0; j < steps; ++j) betas.push_back(pi * (j + 0.5) / steps);
  return betas;
}

}  // namespace

Matrix3 rotation_from_euler(const EulerZyz& angles) {
  return rotation_z(angles.alpha) * rotation_y(angles.beta) * rotation_z(angles.gamma);
}

CrossPower::CrossPower(int max_band)
    : layout_(max_band), real_(layout_.size(), 0.0), imaginary_(layout_.size(), 0.0) {}

void CrossPower::add(std::span<const Complex> fixed, std::span<const Complex> floating,
                     double weight) {
  const int big_l = layout_.max_band();
  VP_CHECK(fixed.size() >= harmonic_count(big_l) && floating.size() >= harmonic_count(big_l));
  for (int m = 0; m <= big_l; ++m) {
    for (int n = -big_l; n <= big_l; ++n) {
      std::size_t i = layout_.column(m, n);
      for (int l = WignerLayout::first_band(m, n); l <= big_l; ++l, ++i) {
        const Complex z =
            weight * std::conj(fixed[harmonic_index(l, m)]) * floating[harmonic_index(l, n)];
        real_[i] += z.real();
        imaginary_[i] += z.imag();
      }
    }
  }
}

void CrossPower::add(const CrossPower& other, double weight) {
  VP_CHECK(other.max_band() == max_band());
  for (std::size_t i = 0; i < real_.size(); ++i) {
    real_[i] += weight * other.real_[i];
    imaginary_[i] += weight * other.imaginary_[i];
  }
}

CrossPower CrossPower::mirrored() const {
  // Y_ln(x, y, -z) = (-1)^(l+n) Y_ln(x, y, z).
  CrossPower out = *this;
  const int big_l = layout_.max_band();
  for (int m = 0; m <= big_l; ++m) {
    for (int n = -big_l; n <= big_l; ++n) {
      std::size_t i = layout_.column(m, n);
      for (int l = WignerLayout::first_band(m, n); l <= big_l; ++l, ++i) {
        if ((l + n) % 2 != 0) out.real_[i] = -out.real_[i], out.imaginary_[i] = -out.imaginary_[i];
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

So3Correlation::So3Correlation(int max_band, const So3SearchSettings& settings)
    : max_band_(max_band),
      settings_(settings),
      tables_(max_band),
      coarse_tables_(std::min(settings.coarse_band, max_band)) {
  settings_.coarse_band = std::min(settings_.coarse_band, max_band);
  if (settings_.coarse_band < 1 || settings_.coarse_angle_steps < 2 * settings_.coarse_band + 1 ||
      settings_.coarse_beta_steps < 2 || settings_.peaks < 1) {
    throw Error(ErrorCode::invalid_argument, "SO(3) search: coarse grid too small for its bands");
  }
  for (double beta : uniform_betas(settings_.coarse_beta_steps)) {
    coarse_d_.emplace_back();
    coarse_tables_.evaluate(beta, coarse_d_.back(), false);
  }
}

std::vector<double> So3Correlation::grid_values(const CrossPower& k, const WignerDTables& tables,
                                                const Grid& grid,
                                                const std::vector<WignerD>* precomputed) const {
  const int band = tables.max_band();
  const WignerLayout& kl = k.layout();
  const WignerLayout& dl = tables.layout();
  const std::size_t steps = static_cast<std::size_t>(grid.angle_steps);
  const std::size_t rows = static_cast<std::size_t>(band) + 1;
  const std::size_t width = static_cast<std::size_t>(2 * band + 1);
  // cos and sin of m alpha_a (m = 0..band) and of n gamma_c (n = -band..band), by angle last.
  std::vector<double> cos_m(rows * steps), sin_m(rows * steps);
  std::vector<double> cos_n(width * steps), sin_n(width * steps);
  for (std::size_t a = 0; a < steps; ++a) {
    const double angle = 2 * pi * static_cast<double>(a) / grid.angle_steps;
    for (std::size_t m = 0; m < rows; ++m) {
      cos_m[m * steps + a] = std::cos(static_cast<double>(m) * angle);
      sin_m[m * steps + a] = std::sin(static_cast<double>(m) * angle);
    }
    for (std::size_t n = 0; n < width; ++n) {
      const double f = static_cast<double>(n) - band;
      cos_n[n * steps + a] = std::cos(f * angle);
      sin_n[n * steps + a] = std::sin(f * angle);
    }
  }
  std::vector<double> values(grid.betas.size() * steps * steps);
  std::vector<double> tr(rows * width), ti(rows * width);
  std::vector<double> ur(rows * steps), ui(rows * steps);
  WignerD d_here;
  const double* kr = k.real().data();
  const double* ki = k.imaginary().data();
  for (std::size_t j = 0; j < grid.betas.size(); ++j) {
    const WignerD* d = &d_here;
    if (precomputed != nullptr) {
      d = &(*precomputed)[j];
    } else {
      tables.evaluate(grid.betas[j], d_here, false);
    }
    for (int m = 0; m <= band; ++m) {  // T_mn(beta_j)
      for (int n = -band; n <= band; ++n) {
        const std::size_t count =
            static_cast<std::size_t>(band - WignerLayout::first_band(m, n) + 1);
        const double* krc = kr + kl.column(m, n);
        const double* kic = ki + kl.column(m, n);
        const double* dc = d->value.data() + dl.column(m, n);
        double sr = 0, si = 0;
        for (std::size_t q = 0; q < count; ++q) sr += krc[q] * dc[q], si += kic[q] * dc[q];
        const std::size_t at =
            static_cast<std::size_t>(m) * width + static_cast<std::size_t>(n + band);
        tr[at] = sr;
        ti[at] = si;
      }
    }
    // U_m(gamma_c) = sum_n T_mn exp(-i n gamma_c), vectorized over c.
    std::fill(ur.begin(), ur.end(), 0.0);
    std::fill(ui.begin(), ui.end(), 0.0);
    for (std::size_t m = 0; m < rows; ++m) {
      double* urm = ur.data() + m * steps;
      double* uim = ui.data() + m * steps;
      for (std::size_t n = 0; n < width; ++n) {
        const double a = tr[m * width + n], b = ti[m * width + n];
        const double* cn = cos_n.data() + n * steps;
        const double* sn = sin_n.data() + n * steps;
        for (std::size_t c = 0; c < steps; ++c) {
          urm[c] += a * cn[c] + b * sn[c];
          uim[c] += b * cn[c] - a * sn[c];
        }
      }
    }
    // C(alpha_a, gamma_c) = U_0 + 2 Re sum_{m>0} exp(-i m alpha_a) U_m.
    for (std::size_t a = 0; a < steps; ++a) {
      double* row = values.data() + (j * steps + a) * steps;
      for (std::size_t c = 0; c < steps; ++c) row[c] = ur[c];
      for (std::size_t m = 1; m < rows; ++m) {
        const double cm = 2 * cos_m[m * steps + a], sm = 2 * sin_m[m * steps + a];
        const double* urm = ur.data() + m * steps;
        const double* uim = ui.data() + m * steps;
        for (std::size_t c = 0; c < steps; ++c) row[c] += cm * urm[c] + sm * uim[c];
      }
    }
  }
  return values;
}

std::vector<EulerZyz> So3Correlation::best_local_maxima(const std::vector<double>& values,
                                                        const Grid& grid, std::size_t count) const {
  const std::size_t steps = static_cast<std::size_t>(grid.angle_steps);
  const std::size_t betas = grid.betas.size();
  auto is_maximum = [&](std::size_t index) {
    const std::size_t j = index / (steps * steps), a = index / steps % steps, c = index % steps;
    const double v = values[index];
    for (std::size_t jj = j == 0 ? 0 : j - 1; jj <= std::min(betas - 1, j + 1); ++jj) {
      for (std::size_t da = 0; da < 3; ++da) {
        for (std::size_t dc = 0; dc < 3; ++dc) {
          const std::size_t aa = (a + steps + da - 1) % steps;
          const std::size_t cc = (c + steps + dc - 1) % steps;
          if (values[(jj * steps + aa) * steps + cc] > v) return false;
        }
      }
    }
    return true;
  };
  std::vector<std::pair<double, std::uint32_t>> maxima;
  for (std::uint32_t index = 0; index < values.size(); ++index) {
    if (is_maximum(index)) maxima.emplace_back(values[index], index);
  }
  std::sort(maxima.begin(), maxima.end(),
            [](const auto& x, const auto& y) { return x.first > y.first; });
  // Plateaus and the poles (beta near 0 or pi, where only alpha + gamma matters) can give one
  // rotation twice: keep maxima at least half a grid step apart.
  const double apart_degrees = 0.5 * 360.0 / grid.angle_steps;
  std::vector<EulerZyz> chosen;
  std::vector<Matrix3> chosen_rotations;
  for (const auto& [value, index] : maxima) {
    if (chosen.size() == count) break;
    const EulerZyz angles =
        grid.angles(index / (steps * steps), index / steps % steps, index % steps);
    const Matrix3 rotation = rotation_from_euler(angles);
    bool distinct = true;
    for (const Matrix3& r : chosen_rotations) {
      if (rotation_angle_between(r, rotation) < apart_degrees) distinct = false;
    }
    if (!distinct) continue;
    chosen.push_back(angles);
    chosen_rotations.push_back(rotation);
  }
  return chosen;
}

CorrelationMaximum So3Correlation::newton(const CrossPower& k, const EulerZyz& start) const {
  WignerD d, d_next;
  EulerZyz x = start;
  tables_.evaluate(x.beta, d, true);
  Local here = evaluate(k, tables_, d, x, true);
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
    const Local there = evaluate(k, tables_, d_next, next, true);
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
  VP_CHECK(k.max_band() == max_band_);
  Grid grid;
  grid.angle_steps = settings_.coarse_angle_steps;
  grid.betas = uniform_betas(settings_.coarse_beta_steps);
  const std::vector<double> values = grid_values(k, coarse_tables_, grid, &coarse_d_);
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
  VP_CHECK(k.max_band() == max_band_ && angle_steps > 2 * max_band_ && beta_steps > 1);
  Grid grid;
  grid.angle_steps = angle_steps;
  grid.betas = uniform_betas(beta_steps);
  const std::vector<double> values = grid_values(k, tables_, grid, nullptr);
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
    VP_CHECK(k->max_band() == max_band_);
    out.push_back(evaluate(*k, tables_, d, angles, false).value);
  }
  return out;
}

}  // namespace vp
