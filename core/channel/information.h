#pragma once
// Information-theoretic building blocks (thesis 2.1), base-2 logs, 0 log 0 = 0.
#include <span>

namespace vp {

/// -x log2 x, with 0 at x = 0.
double entropy_term(double x);

/// Shannon entropy H(X), eq. (2.1).
double entropy(std::span<const double> p);

/// Kullback-Leibler distance KL(p|q), eq. (2.5); +inf where p > 0 = q.
double kl_divergence(std::span<const double> p, std::span<const double> q);

/// Jensen-Shannon divergence of two distributions with weights (w1, w2), w1 + w2 = 1, eq. (2.6).
double jensen_shannon(double w1, std::span<const double> p1, double w2, std::span<const double> p2);

}  // namespace vp
