#pragma once
// IEEE 754 binary16 ("half") conversions, so the in-memory index can hold harmonic coefficients in
// two bytes (11 significant bits: a relative rounding error below 2^-11). Round to nearest, ties
// to even; values beyond the half range become infinities, which decoding gives back as such.
#include <bit>
#include <cstdint>

namespace vp::server {

/// The nearest half to a float (NaN stays NaN).
constexpr std::uint16_t float_to_half(float value) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(value);
  const std::uint32_t sign = (bits >> 16) & 0x8000u;
  const std::uint32_t magnitude = bits & 0x7fffffffu;
  if (magnitude >= 0x7f800000u) {  // infinity or NaN (a quiet NaN keeps a mantissa bit)
    return static_cast<std::uint16_t>(sign | 0x7c00u | (magnitude > 0x7f800000u ? 0x200u : 0u));
  }
  if (magnitude >= 0x477ff000u) return static_cast<std::uint16_t>(sign | 0x7c00u);  // overflow
  if (magnitude < 0x38800000u) {  // below the smallest normal half: a subnormal or zero
    if (magnitude < 0x33000000u) return static_cast<std::uint16_t>(sign);  // rounds to zero
    const std::uint32_t exponent = magnitude >> 23;
    const std::uint32_t mantissa = (magnitude & 0x7fffffu) | 0x800000u;
    const std::uint32_t shift = 126 - exponent;  // 14 + (113 - exponent)
    std::uint32_t half = mantissa >> shift;
    const std::uint32_t rest = mantissa & ((1u << shift) - 1);
    const std::uint32_t halfway = 1u << (shift - 1);
    if (rest > halfway || (rest == halfway && (half & 1u))) ++half;
    return static_cast<std::uint16_t>(sign | half);
  }
  // Normal: rebias the exponent (127 -> 15) and round the 23-bit mantissa to 10 bits.
  std::uint32_t half = (magnitude - 0x38000000u) >> 13;
  const std::uint32_t rest = magnitude & 0x1fffu;
  if (rest > 0x1000u || (rest == 0x1000u && (half & 1u))) ++half;  // may carry into the exponent
  return static_cast<std::uint16_t>(sign | half);
}

/// The float a half stands for (exact). Without branches, so that loops over halves vectorize,
/// and without a float subnormal on the way, so that flush-to-zero and denormals-are-zero modes
/// (which the visibility core sets on its threads, TBB's shared workers) cannot change it.
constexpr float half_to_float(std::uint16_t half) {
  const std::uint32_t sign = std::uint32_t{half & 0x8000u} << 16;
  const std::uint32_t magnitude = half & 0x7fffu;
  // Normal: the exponent rebiased (15 -> 127) under the shifted mantissa.
  const std::uint32_t normal = (magnitude << 13) + (112u << 23);
  // Subnormal or zero: the mantissa times 2^-24, from an exact integer conversion.
  const std::uint32_t subnormal =
      std::bit_cast<std::uint32_t>(static_cast<float>(magnitude) * 0x1p-24f);
  // Infinity or NaN (the mantissa kept).
  const std::uint32_t special = 0x7f800000u | ((magnitude & 0x3ffu) << 13);
  const std::uint32_t is_subnormal = 0u - std::uint32_t{magnitude < 0x400u};
  const std::uint32_t is_special = 0u - std::uint32_t{magnitude >= 0x7c00u};
  return std::bit_cast<float>(sign | (normal & ~(is_subnormal | is_special)) |
                              (subnormal & is_subnormal) | (special & is_special));
}

}  // namespace vp::server
