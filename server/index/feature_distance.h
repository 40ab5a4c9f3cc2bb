#pragma once
// The prefilter's distance: the sum over a feature row's equal blocks, one per sphere of a
// comparer whose spheres each take their own rotation (Comparer::feature_block), of their
// Euclidean distances, as D sums the spheres' D_s (a tighter lower bound of D than the rows' L2;
// one block: the Euclidean distance). Each block is summed in eight lanes at once, AVX2 when the
// CPU has it: FLANN's own L2 sums four terms at a time in one scalar chain, which made the linear
// scan of a million 44-float rows twice as slow (README). The scan itself reads the rows in
// binary16 (InterleavedL2: half the bytes of a memory-bound pass, F16C's conversions when the CPU
// has them), interleaved (entry j of block b at j * blocks + b, blocks 1, 2, 4 or 8), so that each
// lane of the sum stays in one block and the blocks cost one sqrt each beyond the L2.
#include <cstddef>
#include <cstdint>

namespace vp::server {

/// sum over the blocks of `block` floats (of `size`, a multiple; 0: one block) of their Euclidean
/// distances, by the kernel for this CPU.
float block_distance(const float* a, const float* b, std::size_t size, std::size_t block);
/// The block distance over binary16 values (index/half_float.h), summed in float, of rows of
/// `blocks` interleaved blocks (2, 4 or 8; `size` a multiple); for one block the squared
/// Euclidean distance, the same order without a square root per row.
using InterleavedDistance = float (*)(const std::uint16_t* a, const std::uint16_t* b,
                                      std::size_t size, std::size_t blocks);
InterleavedDistance interleaved_distance_kernel();

/// The block distance on interleaved binary16 rows of `blocks` blocks, for FLANN's linear index
/// (one block: the squared Euclidean distance).
class InterleavedL2 {
 public:
  typedef bool is_kdtree_distance;
  typedef std::uint16_t ElementType;
  typedef float ResultType;

  explicit InterleavedL2(std::size_t blocks = 1) : blocks_(blocks) {}
  ResultType operator()(const std::uint16_t* a, const std::uint16_t* b, std::size_t size,
                        ResultType /*worst*/ = -1) const {
    return kernel_(a, b, size, blocks_);
  }

 private:
  std::size_t blocks_;
  InterleavedDistance kernel_ = interleaved_distance_kernel();
};

}  // namespace vp::server
