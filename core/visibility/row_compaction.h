#pragma once
// Reading a dense accumulator out as a sparse row: the nonzero entries of a range, with their
// indices, in order. A vector kernel where the CPU has one (about half the entries of a touched
// line are zero and unpredictable, so a branch per entry mispredicts often).
#include <cstddef>
#include <cstdint>

namespace vp {

/// How many entries compact_nonzeros may write past the count it returns.
inline constexpr std::size_t kCompactionSlack = 16;

/// Moves the positive values of dense[begin, end) to `values` and their indices to `indices`, in
/// index order, zeroes dense[begin, end), and returns how many were moved. `dense` holds no
/// negative values. Writes up to kCompactionSlack entries past the returned count.
std::size_t compact_nonzeros(float* dense, std::size_t begin, std::size_t end,
                             std::uint32_t* indices, float* values);

}  // namespace vp
