#include "similarity/wigner_d.h"

#include <cmath>
#include <cstdlib>

#include "common/error.h"

namespace vp {

namespace {

double log_factorial(int k) {
  return std::lgamma(static_cast<double>(k) + 1.0);
}

// sqrt(binomial(2 l, k)) through logarithms (exact enough for every band we use).
double sqrt_binomial(int two_l, int k) {
  return std::exp(0.5 * (log_factorial(two_l) - log_factorial(k) - log_factorial(two_l - k)));
}

std::size_t ladder_index(int l, int n) {
  return static_cast<std::size_t>(l * l + n + l);
}

}  // namespace

WignerDTables::WignerDTables(int max_band) : max_band_(max_band) {
  if (max_band < 0 || max_band > 64) {
    throw Error(ErrorCode::invalid_argument, "Wigner d bands must be in [0, 64]");
  }
  const int big_l = max_band;
  for (int m = 0; m <= big_l; ++m) {
    for (int n = -big_l; n <= big_l; ++n) {
      Column column;
      column.m = m;
      column.n = n;
      const int l0 = std::max(std::abs(m), std::abs(n));
      column.l0 = l0;
      // The seed d^{l0}_mn = coefficient cos(beta/2)^p sin(beta/2)^q (one term of Wigner's sum).
      if (m == l0) {
        column.seed = ((l0 - n) % 2 == 0 ? 1.0 : -1.0) * sqrt_binomial(2 * l0, l0 + n);
        column.cos_power = l0 + n;
        column.sin_power = l0 - n;
      } else if (m == -l0) {
        column.seed = sqrt_binomial(2 * l0, l0 - n);
        column.cos_power = l0 - n;
        column.sin_power = l0 + n;
      } else if (n == l0) {
        column.seed = sqrt_binomial(2 * l0, l0 + m);
        column.cos_power = l0 + m;
        column.sin_power = l0 - m;
      } else {
        column.seed = ((l0 + m) % 2 == 0 ? 1.0 : -1.0) * sqrt_binomial(2 * l0, l0 - m);
        column.cos_power = l0 - m;
        column.sin_power = l0 + m;
      }
      column.first_step = steps_.size();
      for (int l = l0; l < big_l; ++l) {
        // d^{l+1} = A_l ((cos beta - mn / (l (l+1))) d^l - B_l d^{l-1}).
        const double l1 = l + 1.0;
        Step step;
        step.a = l1 * (2.0 * l + 1.0) / std::sqrt((l1 * l1 - m * m) * (l1 * l1 - n * n));
        step.b = l == 0 ? 0.0
                        : std::sqrt((1.0 * l * l - m * m) * (1.0 * l * l - n * n)) /
                              (l * (2.0 * l + 1.0));
        step.c = l == 0 ? 0.0 : 1.0 * m * n / (l * l1);
        steps_.push_back(step);
      }
      columns_.push_back(column);
    }
  }
  ladder_.resize(static_cast<std::size_t>((big_l + 1) * (big_l + 1)));
  for (int l = 0; l <= big_l; ++l) {
    for (int n = -l; n <= l; ++n) {
      ladder_[ladder_index(l, n)] = 0.5 * std::sqrt(1.0 * (l + n) * (l - n + 1));
    }
  }
}

void WignerDTables::evaluate(double beta, WignerD& out, bool derivatives) const {
  const int big_l = max_band_;
  const std::size_t size = wigner_band_offset(big_l + 1);
  out.value.resize(size);
  std::vector<double> cos_powers(static_cast<std::size_t>(2 * big_l + 1), 1.0);
  std::vector<double> sin_powers(cos_powers.size(), 1.0);
  const double c = std::cos(beta / 2), s = std::sin(beta / 2), cos_beta = std::cos(beta);
  for (std::size_t k = 1; k < cos_powers.size(); ++k) {
    cos_powers[k] = cos_powers[k - 1] * c;
    sin_powers[k] = sin_powers[k - 1] * s;
  }
  for (const Column& column : columns_) {
    double previous = 0;
    double current = column.seed * cos_powers[static_cast<std::size_t>(column.cos_power)] *
                     sin_powers[static_cast<std::size_t>(column.sin_power)];
    out.value[wigner_index(column.l0, column.m, column.n)] = current;
    const Step* step = steps_.data() + column.first_step;
    for (int l = column.l0; l < big_l; ++l, ++step) {
      const double next = step->a * ((cos_beta - step->c) * current - step->b * previous);
      previous = current;
      current = next;
      out.value[wigner_index(l + 1, column.m, column.n)] = current;
    }
  }
  if (!derivatives) return;
  // d' = L(n) d_{m,n-1} - L(-n) d_{m,n+1} with L(n) = sqrt((l+n)(l-n+1)) / 2; d'' likewise of d'.
  auto ladder_pass = [&](const std::vector<double>& in, std::vector<double>& result) {
    result.resize(size);
    for (int l = 0; l <= big_l; ++l) {
      for (int m = 0; m <= l; ++m) {
        const double* row = in.data() + wigner_index(l, m, -l);
        double* target = result.data() + wigner_index(l, m, -l);
        for (int n = -l; n <= l; ++n) {
          const std::size_t i = static_cast<std::size_t>(n + l);
          const double down = n > -l ? ladder_[ladder_index(l, n)] * row[i - 1] : 0.0;
          const double up = n < l ? ladder_[ladder_index(l, -n)] * row[i + 1] : 0.0;
          target[i] = down - up;
        }
      }
    }
  };
  ladder_pass(out.value, out.first);
  ladder_pass(out.first, out.second);
}

double wigner_d_formula(int l, int m, int n, double beta) {
  // d^l_mn = sum_k (-1)^(m-n+k) sqrt((l+m)!(l-m)!(l+n)!(l-n)!) /
  //          ((l+n-k)! k! (m-n+k)! (l-m-k)!) cos(beta/2)^(2l+n-m-2k) sin(beta/2)^(m-n+2k)
  const double c = std::cos(beta / 2), s = std::sin(beta / 2);
  const double root = 0.5 * (log_factorial(l + m) + log_factorial(l - m) + log_factorial(l + n) +
                             log_factorial(l - n));
  double sum = 0;
  for (int k = std::max(0, n - m); k <= std::min(l + n, l - m); ++k) {
    const double magnitude = std::exp(root - log_factorial(l + n - k) - log_factorial(k) -
                                      log_factorial(m - n + k) - log_factorial(l - m - k));
    const double sign = (m - n + k) % 2 == 0 ? 1.0 : -1.0;
    sum += sign * magnitude * std::pow(c, 2 * l + n - m - 2 * k) * std::pow(s, m - n + 2 * k);
  }
  return sum;
}

}  // namespace vp
