#pragma once
// Which vector kernels this CPU runs. Setting VP_SCALAR_KERNELS (to anything) selects the scalar
// twins everywhere, so that tests check them on any CPU.
namespace vp {

/// AVX2 and FMA, unless VP_SCALAR_KERNELS is set.
bool use_avx2_kernels();

/// AVX2 and FMA with F16C's half-precision conversions, unless VP_SCALAR_KERNELS is set.
bool use_f16c_kernels();

/// AVX-512 F, unless VP_SCALAR_KERNELS is set.
bool use_avx512_kernels();

}  // namespace vp
