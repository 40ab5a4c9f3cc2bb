#include "similarity/so3_correlation.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "common/error.h"
#include "similarity/correlation_grid_kernels.h"
#include "similarity/spherical_harmonic_fit.h"

namespace vp {

namespace {

using Complex = std::complex<double>;
constexpr double pi = std::numbers::pi;

using Local = CorrelationDerivatives;

// cos(k x) and sin(k x) for k = 0..band into c[0..band], s[0..band].
void multiple_angles(double x, int band, double* c, double* s) {
  const double c1 = std::cos(x), s1 = std::sin(x);
  c[0] = 1, s[0] = 0;
  for (int k = 1; k <= band; ++k) {
    c[k] = c[k - 1] * c1 - s[k - 1] * s1;
    s[k] = s[k - 1] * c1 + c[k - 1] * s1;
  }
}

// C = Re sum_{m >= 0} w_m sum_n T_mn exp(-i (m alpha + n gamma)), w_0 = 1, w_m = 2, with
// T_mn = sum_l K^l_mn d^l_mn(beta) (and T', T'' from d', d''). With a + i b = w_m K^l_mn
// exp(-i (m alpha + n gamma)) for each entry (l, m, n), C = sum d a and each derivative is a sum
// over all entries of d, d' or d'' times a or b and a power of m and n: flat loops over the whole
// layout (kernels::derivative_sums) instead of short ones down each column.
Local evaluate(const CrossPower& k, const WignerDTables& tables, const WignerD& d,
               const EulerZyz& at, bool derivatives) {
  VP_CHECK(k.max_band() == tables.max_band());
  const int band = tables.max_band();
  const double* kr = k.real().data();
  const double* ki = k.imaginary().data();
  // cos and sin of m alpha (m = 0..band) and n gamma (n = -band..band) by the angle-addition
  // recurrence from one sincos each (rounding grows like m eps: below 1e-14 for every band).
  std::array<double, WignerLayout::largest_band + 1> cos_a, sin_a;
  std::array<double, 2 * WignerLayout::largest_band + 1> cos_g, sin_g;
  multiple_angles(at.alpha, band, cos_a.data(), sin_a.data());
  multiple_angles(at.gamma, band, cos_g.data() + band, sin_g.data() + band);
  for (int n = 1; n <= band; ++n) {
    cos_g[static_cast<std::size_t>(band - n)] = cos_g[static_cast<std::size_t>(band + n)];
    sin_g[static_cast<std::size_t>(band - n)] = -sin_g[static_cast<std::size_t>(band + n)];
  }
  // w_m exp(-i (m alpha + n gamma)) by column (m-major, n from -band), then by entry.
  thread_local std::vector<double> ce, se;
  const std::size_t width = static_cast<std::size_t>(2 * band + 1);
  ce.resize((static_cast<std::size_t>(band) + 1) * width);
  se.resize(ce.size());
  for (std::size_t m = 0; m <= static_cast<std::size_t>(band); ++m) {
    const double weight = m == 0 ? 1.0 : 2.0;
    for (std::size_t n = 0; n < width; ++n) {
      ce[m * width + n] = weight * (cos_a[m] * cos_g[n] - sin_a[m] * sin_g[n]);
      se[m * width + n] = weight * (sin_a[m] * cos_g[n] + cos_a[m] * sin_g[n]);
    }
  }
  const std::size_t size = tables.layout().size();
  const std::uint32_t* col = tables.entry_column().data();
  const double* dv = d.value.data();
  Local out;
  if (!derivatives) {
    double value = 0;
    for (std::size_t i = 0; i < size; ++i) {
      value += dv[i] * (kr[i] * ce[col[i]] + ki[i] * se[col[i]]);
    }
    out.value = value;
    return out;
  }
  thread_local std::vector<double> ta, tb;
  ta.resize(size), tb.resize(size);
  for (std::size_t i = 0; i < size; ++i) {
    const double c = ce[col[i]], s = se[col[i]];
    ta[i] = kr[i] * c + ki[i] * s;
    tb[i] = ki[i] * c - kr[i] * s;
  }
  double sums[10];
  kernels::derivative_sums({size, ta.data(), tb.data(), dv, d.first.data(), d.second.data(),
                            tables.entry_m().data(), tables.entry_n().data()},
                           sums);
  out.value = sums[0];
  out.gradient = {sums[1], sums[2], sums[3]};
  out.hessian = {sums[4], sums[5], sums[6], sums[7], sums[8], sums[9]};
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

void CrossPower::clear() {
  std::fill(real_.begin(), real_.end(), 0.0);
  std::fill(imaginary_.begin(), imaginary_.end(), 0.0);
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

So3Correlation::Grid::Grid(int grid_band, int steps, int beta_steps)
    : band(grid_band), angle_steps(steps), betas(uniform_betas(beta_steps)) {
  const std::size_t m_count = static_cast<std::size_t>(band) + 1;
  const std::size_t n_count = static_cast<std::size_t>(2 * band + 1);
  const std::size_t count = static_cast<std::size_t>(steps);
  cos_m.resize(m_count * count), sin_m.resize(m_count * count);
  cos_n.resize(n_count * count), sin_n.resize(n_count * count);
  for (std::size_t a = 0; a < count; ++a) {
    const double angle = 2 * pi * static_cast<double>(a) / steps;
    for (std::size_t m = 0; m < m_count; ++m) {
      cos_m[m * count + a] = static_cast<float>(std::cos(static_cast<double>(m) * angle));
      sin_m[m * count + a] = static_cast<float>(std::sin(static_cast<double>(m) * angle));
    }
    for (std::size_t n = 0; n < n_count; ++n) {
      const double f = static_cast<double>(n) - band;
      cos_n[n * count + a] = static_cast<float>(std::cos(f * angle));
      sin_n[n * count + a] = static_cast<float>(std::sin(f * angle));
    }
  }
}

EulerZyz So3Correlation::Grid::angles(std::size_t j, std::size_t a, std::size_t c) const {
  const double step = 2 * pi / angle_steps;
  return {static_cast<double>(a) * step, betas[j], static_cast<double>(c) * step};
}

So3Correlation::So3Correlation(int max_band, const So3SearchSettings& settings)
    : max_band_(max_band),
      settings_(settings),
      tables_(max_band),
      coarse_tables_(std::min(settings.coarse_band, max_band)),
      coarse_grid_(std::min(settings.coarse_band, max_band), settings.coarse_angle_steps,
                   settings.coarse_beta_steps) {
  settings_.coarse_band = std::min(settings_.coarse_band, max_band);
  if (settings_.coarse_band < 1 || settings_.coarse_angle_steps < 2 * settings_.coarse_band + 1 ||
      settings_.coarse_beta_steps < 2 || settings_.peaks < 1) {
    throw Error(ErrorCode::invalid_argument, "SO(3) search: coarse grid too small for its bands");
  }
  for (double beta : coarse_grid_.betas) {
    coarse_d_.emplace_back();
    coarse_tables_.evaluate(beta, coarse_d_.back(), false);
  }
}

void So3Correlation::grid_values(const CrossPower& k, const WignerDTables& tables, const Grid& grid,
                                 const std::vector<WignerD>* precomputed,
                                 std::vector<float>& values) const {
  const int band = tables.max_band();
  VP_CHECK(grid.band == band);
  const WignerLayout& kl = k.layout();
  const WignerLayout& dl = tables.layout();
  const std::size_t steps = static_cast<std::size_t>(grid.angle_steps);
  const std::size_t rows = static_cast<std::size_t>(band) + 1;
  const std::size_t width = static_cast<std::size_t>(2 * band + 1);
  values.resize(grid.betas.size() * steps * steps);  // every entry written below
  thread_local std::vector<float> tr, ti, ur, ui;
  tr.resize(rows * width), ti.resize(rows * width), ur.resize(rows * steps),
      ui.resize(rows * steps);
  kernels::CorrelationSlice slice{rows,
                                  width,
                                  steps,
                                  tr.data(),
                                  ti.data(),
                                  grid.cos_n.data(),
                                  grid.sin_n.data(),
                                  grid.cos_m.data(),
                                  grid.sin_m.data(),
                                  ur.data(),
                                  ui.data(),
                                  nullptr};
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
    for (int m = 0; m <= band; ++m) {  // T_mn(beta_j) = sum_l K^l_mn d^l_mn(beta_j)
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
        tr[at] = static_cast<float>(sr);
        ti[at] = static_cast<float>(si);
      }
    }
    slice.out = values.data() + j * steps * steps;
    kernels::correlation_slice(slice);
  }
}

namespace {

// A point of a beta-major grid of Euler angles: beta, alpha and gamma indices.
struct GridPoint {
  std::size_t j, a, c;
};

// Sets bit c of `mask` (words of 64 bits, cleared first) for each point c of a row of the grid
// that is at least its 6 neighbours along the axes: v[c -+ 1] (gamma, periodic), below[c] and
// above[c] (alpha), lower[c] and upper[c] (beta). Four points a compare where SSE2 is (every
// x86-64), the mask taken from the compare's sign bits without a round trip through memory.
void axis_maxima(const float* v, const float* below, const float* above, const float* lower,
                 const float* upper, std::size_t steps, std::uint64_t* mask) {
  std::fill(mask, mask + (steps + 63) / 64, 0);
  auto set = [mask](std::size_t c) { mask[c / 64] |= std::uint64_t{1} << (c % 64); };
  auto test = [&](std::size_t c, std::size_t left, std::size_t right) {
    const float highest =
        std::max(std::max(std::max(v[left], v[right]), std::max(below[c], above[c])),
                 std::max(lower[c], upper[c]));
    if (v[c] >= highest) set(c);
  };
  std::size_t c = 1;
#if defined(__SSE2__)
  for (; c + 4 < steps; c += 4) {  // c .. c + 3, none at an end of the row
    __m128 highest = _mm_max_ps(_mm_loadu_ps(v + c - 1), _mm_loadu_ps(v + c + 1));
    highest = _mm_max_ps(highest, _mm_max_ps(_mm_loadu_ps(below + c), _mm_loadu_ps(above + c)));
    highest = _mm_max_ps(highest, _mm_max_ps(_mm_loadu_ps(lower + c), _mm_loadu_ps(upper + c)));
    auto bits = static_cast<unsigned>(_mm_movemask_ps(_mm_cmpge_ps(_mm_loadu_ps(v + c), highest)));
    for (; bits != 0; bits &= bits - 1) set(c + static_cast<std::size_t>(std::countr_zero(bits)));
  }
#endif
  for (; c + 1 < steps; ++c) test(c, c - 1, c + 1);
  test(0, steps - 1, 1);
  test(steps - 1, steps - 2, 0);
}

// The points of a beta-major grid (alpha and gamma periodic, beta clamped at the poles) that are
// at least each of their 26 neighbours, in grid order, into `found`. Row by row (gamma is
// contiguous): the 6 neighbours along the axes for every point of the row (axis_maxima), then the
// 20 diagonal ones for the few points that pass, found by the mask's set bits.
void local_maxima(const std::vector<float>& values, std::size_t betas, std::size_t steps,
                  std::vector<GridPoint>& found) {
  thread_local std::vector<std::uint64_t> mask;
  mask.resize((steps + 63) / 64);
  found.clear();
  const std::size_t slice = steps * steps;
  auto row = [&](std::size_t j, std::size_t a) { return values.data() + (j * steps + a) * steps; };
  for (std::size_t j = 0; j < betas; ++j) {
    for (std::size_t a = 0; a < steps; ++a) {
      const float* v = row(j, a);
      axis_maxima(v, row(j, a == 0 ? steps - 1 : a - 1), row(j, a + 1 == steps ? 0 : a + 1),
                  j > 0 ? v - slice : v, j + 1 < betas ? v + slice : v,  // at a pole: itself
                  steps, mask.data());
      const std::size_t alphas[3] = {a == 0 ? steps - 1 : a - 1, a, a + 1 == steps ? 0 : a + 1};
      for (std::size_t word = 0; word < mask.size(); ++word) {
        for (std::uint64_t bits = mask[word]; bits != 0; bits &= bits - 1) {
          const std::size_t c = 64 * word + static_cast<std::size_t>(std::countr_zero(bits));
          const std::size_t left = c == 0 ? steps - 1 : c - 1, right = c + 1 == steps ? 0 : c + 1;
          auto highest = [&] {
            for (std::size_t jj = j == 0 ? 0 : j - 1; jj <= std::min(j + 1, betas - 1); ++jj) {
              for (const std::size_t aa : alphas) {
                // Off the point's own row both gamma neighbours; (jj, aa, c) off both axes.
                const float* r = row(jj, aa);
                if ((jj != j || aa != a) && !(v[c] >= r[left] && v[c] >= r[right])) return false;
                if (jj != j && aa != a && !(v[c] >= r[c])) return false;
              }
            }
            return true;
          };
          if (highest()) found.push_back({j, a, c});
        }
      }
    }
  }
}

}  // namespace

std::vector<EulerZyz> So3Correlation::best_local_maxima(const std::vector<float>& values,
                                                        const Grid& grid, std::size_t count) const {
  const std::size_t steps = static_cast<std::size_t>(grid.angle_steps);
  const std::size_t betas = grid.betas.size();
  // The neighbours of an angle index on the periodic alpha and gamma axes.
  auto next = [steps](std::size_t a) { return a + 1 == steps ? 0 : a + 1; };
  auto previous = [steps](std::size_t a) { return a == 0 ? steps - 1 : a - 1; };
  // A point is a local maximum when no neighbour of its 3 x 3 x 3 block is larger.
  thread_local std::vector<GridPoint> found;
  local_maxima(values, betas, steps, found);
  // Each local maximum's peak estimated by a parabola through it and its two neighbours along each
  // axis: the grid value alone ranks a peak that falls between grid points too low.
  struct Peak {
    double height;
    EulerZyz angles;
  };
  const double step = 2 * pi / grid.angle_steps;
  const double beta_step = betas > 1 ? grid.betas[1] - grid.betas[0] : 0;
  auto parabola = [](double below, double at, double above, double& shift) {
    const double curvature = below - 2 * at + above;
    if (!(curvature < 0)) return shift = 0, 0.0;
    shift = std::clamp(0.5 * (below - above) / curvature, -0.5, 0.5);
    return -0.125 * (above - below) * (above - below) / curvature;
  };
  thread_local std::vector<Peak> maxima;
  maxima.clear();
  auto at = [&](std::size_t jj, std::size_t aa, std::size_t cc) {
    return static_cast<double>(values[(jj * steps + aa) * steps + cc]);
  };
  for (const auto [j, a, c] : found) {
    const double v = at(j, a, c);
    double da = 0, dc = 0, dj = 0;
    double height = v + parabola(at(j, previous(a), c), v, at(j, next(a), c), da) +
                    parabola(at(j, a, previous(c)), v, at(j, a, next(c)), dc);
    if (j > 0 && j + 1 < betas) height += parabola(at(j - 1, a, c), v, at(j + 1, a, c), dj);
    EulerZyz angles = grid.angles(j, a, c);
    angles.alpha += da * step;
    angles.gamma += dc * step;
    angles.beta += dj * beta_step;
    maxima.push_back({height, angles});
  }
  std::sort(maxima.begin(), maxima.end(),
            [](const Peak& x, const Peak& y) { return x.height > y.height; });
  // Plateaus and the poles (beta near 0 or pi, where only alpha + gamma matters) can give one
  // rotation twice: keep maxima at least half a grid step apart.
  const double apart_degrees = 0.5 * 360.0 / grid.angle_steps;
  std::vector<EulerZyz> chosen;
  std::vector<Matrix3> chosen_rotations;
  for (const Peak& peak : maxima) {
    if (chosen.size() == count) break;
    const Matrix3 rotation = rotation_from_euler(peak.angles);
    bool distinct = true;
    for (const Matrix3& r : chosen_rotations) {
      if (rotation_angle_between(r, rotation) < apart_degrees) distinct = false;
    }
    if (!distinct) continue;
    chosen.push_back(peak.angles);
    chosen_rotations.push_back(rotation);
  }
  return chosen;
}

namespace {

// The damped Newton step at a point (mu grows until the model is concave: a maximum) and the
// increase of C the quadratic model predicts for it, g.step - step.(-H).step / 2.
struct NewtonStep {
  std::array<double, 3> step{};
  double damping = 0;
  double predicted_increase = 0;
};

NewtonStep newton_step(const Local& here, double mu) {
  NewtonStep out;
  const double scale = std::max(
      {std::abs(here.hessian[0]), std::abs(here.hessian[3]), std::abs(here.hessian[5]), 1e-12});
  out.damping = mu;
  while (!damped_newton_step(here.hessian, here.gradient, out.damping, out.step)) {
    out.damping = out.damping == 0 ? 1e-6 * scale : out.damping * 4;
  }
  constexpr double max_step = 0.35;  // radians
  const auto& x = out.step;
  const double length = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  if (length > max_step) {
    for (auto& v : out.step) v *= max_step / length;
  }
  const auto& h = here.hessian;
  const double hx0 = h[0] * x[0] + h[1] * x[1] + h[2] * x[2];
  const double hx1 = h[1] * x[0] + h[3] * x[1] + h[4] * x[2];
  const double hx2 = h[2] * x[0] + h[4] * x[1] + h[5] * x[2];
  out.predicted_increase = here.gradient[0] * x[0] + here.gradient[1] * x[1] +
                           here.gradient[2] * x[2] + 0.5 * (x[0] * hx0 + x[1] * hx1 + x[2] * hx2);
  return out;
}

}  // namespace

So3Correlation::Start So3Correlation::start_at(const CrossPower& k, const EulerZyz& at) const {
  Start start;
  start.angles = at;
  thread_local WignerD d;  // buffers reused: no allocation per start
  tables_.evaluate(at.beta, d, true);
  start.local = evaluate(k, tables_, d, at, true);
  start.predicted = start.local.value + newton_step(start.local, 0).predicted_increase;
  return start;
}

CorrelationMaximum So3Correlation::newton(const CrossPower& k, const Start& start,
                                          int max_steps) const {
  thread_local WignerD d_next;  // buffers reused: no allocation per step or call
  EulerZyz x = start.angles;
  Local here = start.local;
  double mu = 0;
  for (int iteration = 0; iteration < max_steps; ++iteration) {
    const NewtonStep s = newton_step(here, mu);
    const auto& step = s.step;
    const double length = std::sqrt(step[0] * step[0] + step[1] * step[1] + step[2] * step[2]);
    // Converged: a step under 1e-6 rad (0.00006 degrees) or a predicted gain at rounding level.
    if (length < 1e-6 || s.predicted_increase <= 1e-13 * std::abs(here.value)) break;
    const EulerZyz next{x.alpha + step[0], x.beta + step[1], x.gamma + step[2]};
    tables_.evaluate(next.beta, d_next, true);
    const Local there = evaluate(k, tables_, d_next, next, true);
    const double scale = std::max(
        {std::abs(here.hessian[0]), std::abs(here.hessian[3]), std::abs(here.hessian[5]), 1e-12});
    if (there.value > here.value) {
      x = next;
      here = there;
      mu = s.damping / 4;
    } else {
      mu = std::max(s.damping * 4, 1e-6 * scale);
      if (mu > 1e6 * scale) break;
    }
  }
  return {x, here.value};
}

CorrelationMaximum So3Correlation::maximize(const CrossPower& k) const {
  VP_CHECK(k.max_band() == max_band_);
  thread_local std::vector<float> values;
  grid_values(k, coarse_tables_, coarse_grid_, &coarse_d_, values);
  // Every start screened by one evaluation (the quadratic model's maximum there); Newton finishes
  // the most promising few.
  std::vector<Start> starts;
  for (const EulerZyz& at : best_local_maxima(values, coarse_grid_, settings_.peaks)) {
    starts.push_back(start_at(k, at));
  }
  std::sort(starts.begin(), starts.end(),
            [](const Start& a, const Start& b) { return a.predicted > b.predicted; });
  if (starts.size() > settings_.finished) starts.resize(settings_.finished);
  CorrelationMaximum best;
  best.value = -std::numeric_limits<double>::infinity();
  for (const Start& start : starts) {
    const CorrelationMaximum refined = newton(k, start);
    if (refined.value > best.value) best = refined;
  }
  return best;
}

CorrelationMaximum So3Correlation::maximize_from(const CrossPower& k,
                                                 std::span<const EulerZyz> starts,
                                                 int steps) const {
  VP_CHECK(k.max_band() == max_band_ && !starts.empty() && steps >= 0);
  CorrelationMaximum best;
  best.value = -std::numeric_limits<double>::infinity();
  for (const EulerZyz& at : starts) {
    const CorrelationMaximum refined = newton(k, start_at(k, at), steps);
    if (refined.value > best.value) best = refined;
  }
  return best;
}

void So3Correlation::coarse_values(const CrossPower& k, std::vector<float>& values) const {
  VP_CHECK(k.max_band() == max_band_);
  grid_values(k, coarse_tables_, coarse_grid_, &coarse_d_, values);
}

std::size_t So3Correlation::coarse_points() const {
  const auto steps = static_cast<std::size_t>(coarse_grid_.angle_steps);
  return coarse_grid_.betas.size() * steps * steps;
}

CorrelationMaximum So3Correlation::maximize_exhaustively(const CrossPower& k, int angle_steps,
                                                         int beta_steps, std::size_t starts) const {
  VP_CHECK(k.max_band() == max_band_ && angle_steps > 2 * max_band_ && beta_steps > 1);
  const Grid grid(max_band_, angle_steps, beta_steps);
  std::vector<float> values;
  grid_values(k, tables_, grid, nullptr, values);
  CorrelationMaximum best;
  best.value = -std::numeric_limits<double>::infinity();
  for (const EulerZyz& at : best_local_maxima(values, grid, starts)) {
    const CorrelationMaximum refined = newton(k, start_at(k, at));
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

So3SearchSettings low_band_search(int band, int angle_steps, int beta_steps) {
  So3SearchSettings search;
  search.coarse_band = band;
  search.coarse_angle_steps = std::max(angle_steps, 2 * band + 1);
  search.coarse_beta_steps = std::max(beta_steps, 2);
  return search;
}

}  // namespace vp
