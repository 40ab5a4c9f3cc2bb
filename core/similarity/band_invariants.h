#pragma once
// Rotation invariants of one sphere's harmonic bands that bound the registered distance (7.1,
// 7.2 on harmonic expansions) from below, for the prefilter's features and the low-band bound.
//
// A rotation turns each band l of a function by an orthogonal D^l(R), so ||f_l - D^l g_l|| is at
// least | ||f_l|| - ||g_l|| |. Band 2 says more: it is the quadratic form x^T T x of a traceless
// symmetric 3 x 3 tensor T, a rotation turns T into R T R^T, and (Hoffman-Wielandt, attained by
// aligning the eigenframes)
//   min_R ||f_2 - D^2(R) g_2|| = ||lambda(T_f) - lambda(T_g)||   (eigenvalues sorted alike),
// with the eigenvalues scaled so that their norm is ||f_2||. Entries: band 0, band 1, the three
// eigenvalues of band 2 (decreasing), then bands 3..L: for any rotations R_l, one per band,
//   sum_i (a_i - b_i)^2 <= sum_l ||f_l - D^l(R_l) g_l||^2.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace vp {

/// The three eigenvalues (decreasing) of the band-2 tensor of real coefficients c_{2,-2..2}
/// (index order m = -2..2, as harmonic_index), scaled so that their norm is the band's norm.
std::array<double, 3> quadrupole_eigenvalues(std::span<const float, 5> band2);

/// ||f_l|| of real coefficients (harmonic_index order).
double band_norm(std::span<const float> coefficients, int l);

/// Number of entries for bands 0..max_band.
std::size_t band_invariant_count(int max_band);
/// Index of band l's first entry.
std::size_t first_band_invariant(int l);

/// The entries of bands 0..max_band of one sphere's real coefficients (harmonic_index order) into
/// `out` (resized).
void band_invariants(std::span<const float> coefficients, int max_band, std::vector<double>& out);

}  // namespace vp
