#pragma once
// Figures of a labelled collection of signatures, shared by bench_index (real shapes) and
// bench_server (synthetic ones made to match them): every pair's D, how far apart same-class
// models are against other classes, and how much energy each harmonic band holds.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "similarity/dissimilarity.h"

namespace vp::bench {

/// A labelled set as `labels.tsv` lists it (a header, then relpath TAB class TAB ...).
struct LabelledSet {
  std::string name;
  std::vector<std::filesystem::path> paths;
  std::vector<std::string> labels;
};
LabelledSet read_labelled_set(const std::filesystem::path& dir);

/// Every model's descriptor at `settings`, from the descriptor cache file when given (computed
/// and added to it otherwise).
std::vector<Descriptor> descriptors_of(const LabelledSet& set, const ChannelSettings& settings,
                                       const std::optional<std::filesystem::path>& cache);

using Matrix = std::vector<std::vector<double>>;

/// D of every pair (the comparison is symmetric by construction), on all cores; `ms_per_pair`
/// receives the CPU milliseconds per pair when given.
Matrix distance_matrix(const Comparer& comparer, const std::vector<HarmonicSignature>& signatures,
                       double* ms_per_pair = nullptr);

struct Separation {
  double within = 0;   ///< mean D between models of one class
  double between = 0;  ///< mean D between models of different classes
  double nearest = 0;  ///< median over models of (nearest same-class D / nearest other-class D)
  double ratio() const { return within / between; }
};

Separation separation(const Matrix& d, const std::vector<std::string>& labels);

/// How hard a collection's nearest neighbours are to find, from every model's D to the others:
/// the local intrinsic dimensionality of the k nearest (the maximum-likelihood estimate of Amsaleg
/// et al., KDD 2015: -1 / mean_i ln(D_i / D_k)) and the relative contrast (He, Kumar and Chang,
/// ICML 2012: the mean D over the k-th nearest D), each a median over models. A higher dimension
/// or a contrast nearer 1 makes the k nearest near ties that no index tells apart cheaply.
struct NeighbourHardness {
  double dimension = 0;
  double contrast = 0;
};
/// With `labels`, among the models of other classes only: how hard the classes themselves are to
/// tell apart.
NeighbourHardness neighbour_hardness(const Matrix& d, std::size_t k,
                                     const std::vector<std::string>* labels = nullptr);

/// The mean share of each band 0..L in each sphere's energy, "vmi 0.000 0.069 ..." per sphere.
std::vector<std::string> band_spectrum(const std::vector<HarmonicSignature>& signatures);

}  // namespace vp::bench
