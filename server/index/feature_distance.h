#pragma once
// The prefilter's distance: FLANN's Distance concept (its L2: squared Euclidean, the same
// ordering) with the sum over a row's floats in eight lanes at once, AVX2 when the CPU has it.
// FLANN's own L2 sums four terms at a time in one scalar chain, which made the linear scan of a
// million 44-float rows twice as slow as this (README). The scan itself reads the rows in binary16
// (HalfL2: half the bytes of a memory-bound pass, F16C's conversions when the CPU has them).
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace vp::server {

/// sum_j (a_j - b_j)^2 over `size` floats (the lanes' partial sums added at the end).
using SquaredDistance = float (*)(const float* a, const float* b, std::size_t size);
/// The kernel for this CPU (chosen once: the scan calls it for every row).
SquaredDistance squared_distance_kernel();

struct FeatureL2 {
  typedef bool is_kdtree_distance;
  typedef float ElementType;
  typedef float ResultType;

  /// The squared distance (FLANN's early stop at `worst` is not taken: the row is summed whole).
  template <typename A, typename B>
  ResultType operator()(A a, B b, std::size_t size, ResultType /*worst*/ = -1) const {
    if constexpr (std::is_convertible_v<A, const float*> &&
                  std::is_convertible_v<B, const float*>) {
      return kernel_(a, b, size);
    } else {  // FLANN's trees instantiate it on their double centres too
      ResultType sum = 0;
      for (std::size_t j = 0; j < size; ++j) sum += (a[j] - b[j]) * (a[j] - b[j]);
      return sum;
    }
  }
  /// One dimension's part (what FLANN's k-d trees ask for).
  template <typename U, typename V>
  ResultType accum_dist(const U& a, const V& b, int) const {
    return (a - b) * (a - b);
  }

 private:
  SquaredDistance kernel_ = squared_distance_kernel();
};

/// The same over `size` binary16 values (index/half_float.h), summed in float.
using HalfSquaredDistance = float (*)(const std::uint16_t* a, const std::uint16_t* b,
                                      std::size_t size);
HalfSquaredDistance half_squared_distance_kernel();

/// FLANN's Distance concept on binary16 rows, for its linear index only (no tree asks for it).
struct HalfL2 {
  typedef bool is_kdtree_distance;
  typedef std::uint16_t ElementType;
  typedef float ResultType;

  ResultType operator()(const std::uint16_t* a, const std::uint16_t* b, std::size_t size,
                        ResultType /*worst*/ = -1) const {
    return kernel_(a, b, size);
  }

 private:
  HalfSquaredDistance kernel_ = half_squared_distance_kernel();
};

}  // namespace vp::server
