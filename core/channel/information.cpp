#include "channel/information.h"

#include <cmath>
#include <limits>

#include "common/error.h"

namespace vp {

double entropy_term(double x) {
  return x > 0 ? -x * std::log2(x) : 0.0;
}

double entropy(std::span<const double> p) {
  double h = 0;
  for (const double x : p) h += entropy_term(x);
  return h;
}

double kl_divergence(std::span<const double> p, std::span<const double> q) {
  VP_CHECK(p.size() == q.size());
  double d = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] <= 0) continue;
    if (q[i] <= 0) return std::numeric_limits<double>::infinity();
    d += p[i] * std::log2(p[i] / q[i]);
  }
  return d;
}

double jensen_shannon(double w1, std::span<const double> p1, double w2,
                      std::span<const double> p2) {
  VP_CHECK(p1.size() == p2.size());
  double mixture_entropy = 0, h1 = 0, h2 = 0;
  for (std::size_t i = 0; i < p1.size(); ++i) {
    mixture_entropy += entropy_term(w1 * p1[i] + w2 * p2[i]);
    h1 += entropy_term(p1[i]);
    h2 += entropy_term(p2[i]);
  }
  return mixture_entropy - w1 * h1 - w2 * h2;
}

}  // namespace vp
