#pragma once
// A navigable small-world graph (Malkov, Ponomarenko, Logvinov and Krylov, Information Systems 45,
// 2014) on the low-band bound of D (query/low_band_bound.h) instead of the features: what a first
// step of the multi-step search that follows the bound would reach, for bench_index --graph. Each
// model is linked to the `links` nearest by the bound among those inserted before it (and they to
// it, each keeping its 2 x links nearest); a search walks from a few spread entries to the
// `breadth` nearest it can reach, bounding each neighbour of the nearest not yet expanded.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "query/low_band_bound.h"

namespace vp::bench {

class BoundGraph {
 public:
  struct Found {
    double bound = 0;
    std::uint32_t model = 0;
    bool operator<(const Found& o) const { return bound < o.bound; }
    bool operator>(const Found& o) const { return bound > o.bound; }
  };

  BoundGraph(const server::LowBandBound& bound, const std::vector<HarmonicSignature>& models,
             std::size_t links);

  /// Inserts every model in order, each found by a search of `breadth`.
  void build(std::size_t breadth);
  /// The `breadth` nearest by the bound that a walk from entries spread by `seed` reaches,
  /// nearest first.
  std::vector<Found> search(const HarmonicSignature& query, std::size_t breadth,
                            std::uint32_t seed);
  /// Bounds computed since the last reset.
  std::size_t bounds() const { return bounds_; }
  void reset_bounds() { bounds_ = 0; }

 private:
  std::vector<Found> walk(const server::LowBandBound::Query& query, std::size_t among,
                          std::size_t breadth, std::uint32_t seed);

  const server::LowBandBound& bound_;
  const std::vector<HarmonicSignature>& models_;
  std::size_t links_;
  std::vector<std::vector<Found>> neighbours_;
  std::vector<std::uint32_t> seen_;  // the walk that last bounded each model
  std::uint32_t walk_ = 0;
  std::size_t bounds_ = 0;
};

}  // namespace vp::bench
