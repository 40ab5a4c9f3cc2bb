#include "similarity/dissimilarity.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <string>
#include <thread>
#include <tuple>

#include "common/error.h"
#include "similarity/band_invariants.h"
#include "similarity/so3_correlation.h"

namespace vp {

namespace {

constexpr double four_pi = 4 * std::numbers::pi;

double weight_of(std::span<const SphereWeight> weights, SphereKind kind) {
  for (const auto& w : weights) {
    if (w.kind == kind) return w.weight;
  }
  return 0;
}

double scale_of(std::span<const SphereWeight> weights, SphereKind kind) {
  for (const auto& w : weights) {
    if (w.kind == kind) return w.scale;
  }
  return 1;
}

void check_weights(std::span<const SphereWeight> weights) {
  bool any = false;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const auto& w = weights[i];
    if (!(std::isfinite(w.weight) && w.weight >= 0) || !(std::isfinite(w.scale) && w.scale > 0)) {
      throw Error(ErrorCode::invalid_argument, std::string("the weight of the ") +
                                                   sphere_name(w.kind) +
                                                   " sphere must be finite and >= 0 (scale > 0)");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (weights[j].kind == w.kind) {
        throw Error(ErrorCode::invalid_argument,
                    std::string("the ") + sphere_name(w.kind) + " sphere is weighted twice");
      }
    }
    any = any || w.weight > 0;
  }
  if (!any) throw Error(ErrorCode::invalid_argument, "at least one sphere needs a weight > 0");
}

// Weighted spheres and the thesis's two (reported as d_vmi, d_saliency), in kind order.
std::vector<SphereKind> compared_kinds_of(std::span<const SphereWeight> weights) {
  std::vector<SphereKind> kinds{SphereKind::vmi, SphereKind::saliency};
  for (const auto& w : weights) {
    if (w.weight > 0) kinds.push_back(w.kind);
  }
  std::sort(kinds.begin(), kinds.end());
  kinds.erase(std::unique(kinds.begin(), kinds.end()), kinds.end());
  return kinds;
}

// One sphere of a signature as complex coefficients, with its energy sum |c|^2.
struct Expanded {
  std::vector<std::complex<double>> coefficients;
  double energy = 0;
};

Expanded expand(const HarmonicSignature& s, SphereKind kind) {
  const std::span<const float> c = s.sphere(s.position(kind));
  const std::vector<double> real(c.begin(), c.end());
  Expanded e;
  for (double r : real) e.energy += r * r;
  e.coefficients = complex_coefficients(real);
  return e;
}

// ||f - R g|| on the scale of (7.1): sum over #N viewpoints ~ (N / 4 pi) times the integral.
double registered_distance(double energy_f, double energy_g, double correlation,
                           std::size_t viewpoints) {
  const double squared =
      static_cast<double>(viewpoints) / four_pi * (energy_f + energy_g - 2 * correlation);
  return std::sqrt(std::max(0.0, squared));
}

Matrix3 maybe_mirrored(const Matrix3& rotation, bool mirrored) {
  return mirrored ? rotation * mirror_z() : rotation;
}

}  // namespace

std::vector<SphereWeight> thesis_weights(double alpha) {
  if (!(alpha >= 0 && alpha <= 1))
    throw Error(ErrorCode::invalid_argument, "alpha must be in [0, 1]");
  return {{SphereKind::vmi, alpha, 1}, {SphereKind::saliency, 1 - alpha, 1}};
}

std::vector<SphereWeight> default_sphere_weights() {
  // Chosen by 5-fold cross-validation on two labelled collections (README, "Retrieval"):
  // VKL carries most; projected area, VE and unstability add what it misses. The search gave
  // VMI no weight beside VKL, and saliency changes by up to 81 % under subdivision of the same
  // shape: both are computed, stored and reported, but weigh 0.
  return {{SphereKind::kullback, 0.4, 1},
          {SphereKind::area, 0.2, 1},
          {SphereKind::entropy, 0.2, 1},
          {SphereKind::unstability, 0.2, 1}};
}

int default_harmonic_bands(int sphere_level) {
  return std::min(8, max_fitted_band(viewpoint_count_for_level(sphere_level)));
}

SimilaritySettings thesis_similarity_settings(double alpha) {
  SimilaritySettings s;
  s.registration.search = RotationSearch::thesis_grid;
  s.weights = thesis_weights(alpha);
  s.normalization = ScaleNormalization::none;
  s.shared_rotation = false;
  return s;
}

const SphereDistance* Dissimilarity::find(SphereKind kind) const {
  for (const auto& s : spheres) {
    if (s.kind == kind) return &s;
  }
  return nullptr;
}

Comparer::Comparer(int sphere_level, const SimilaritySettings& settings)
    : settings_(settings),
      level_(sphere_level),
      viewpoints_(viewpoint_count_for_level(sphere_level)) {
  check_weights(settings_.weights);
  kinds_ = compared_kinds_of(settings_.weights);
  for (std::size_t i = 0; i < kinds_.size(); ++i) {
    if (weight_of(settings_.weights, kinds_[i]) > 0) heaviest_first_.push_back(i);
  }
  std::stable_sort(
      heaviest_first_.begin(), heaviest_first_.end(), [&](std::size_t x, std::size_t y) {
        return weight_of(settings_.weights, kinds_[x]) > weight_of(settings_.weights, kinds_[y]);
      });
  if (settings_.registration.search == RotationSearch::so3) {
    if (settings_.normalization == ScaleNormalization::collection_mean) {
      throw Error(ErrorCode::invalid_argument,
                  "--normalization collection_mean needs --search thesis");
    }
    bands_ = settings_.bands > 0 ? settings_.bands : default_harmonic_bands(sphere_level);
    fit_ =
        std::make_shared<const SphericalHarmonicFit>(make_viewpoint_sphere(sphere_level), bands_);
    correlation_ = std::make_shared<const So3Correlation>(bands_);
    return;
  }
  if (settings_.shared_rotation) {
    for (const auto& w : settings_.weights) {
      if (w.weight > 0 && w.kind != SphereKind::vmi && w.kind != SphereKind::saliency) {
        throw Error(ErrorCode::invalid_argument,
                    "a shared rotation on the thesis grid takes the VMI and saliency spheres only");
      }
    }
  }
  plan_ = make_registration_plan(sphere_level, settings_.registration);
}

HarmonicSignature Comparer::signature(const Descriptor& descriptor) const {
  if (!fit_) throw Error(ErrorCode::invalid_argument, "harmonic signatures need --search so3");
  if (descriptor.viewpoint_count() != viewpoints_) {
    throw Error(
        ErrorCode::invalid_argument,
        "descriptors must have " + std::to_string(viewpoints_) + " viewpoints to be compared");
  }
  return harmonic_signature(descriptor, *fit_, kinds_, settings_.normalization);
}

std::string Comparer::signature_key() const {
  // The descriptor version first: signatures made from an older record's spheres are remade.
  std::string key = "descriptor=" + std::to_string(descriptor_format_version) +
                    " so3 bands=" + std::to_string(bands_) +
                    " normalization=" + to_string(settings_.normalization) + " spheres=";
  for (std::size_t i = 0; i < kinds_.size(); ++i) {
    if (i > 0) key += ',';
    key += sphere_name(kinds_[i]);
  }
  return key;
}

void Comparer::check_signature(const HarmonicSignature& s) const {
  if (!fit_) throw Error(ErrorCode::invalid_argument, "harmonic signatures need --search so3");
  if (s.bands != bands_ || s.viewpoints != viewpoints_ ||
      s.normalization != settings_.normalization) {
    throw Error(ErrorCode::invalid_argument,
                "signature of " + std::to_string(s.bands) + " bands, " +
                    std::to_string(s.viewpoints) + " viewpoints, " + to_string(s.normalization) +
                    " does not match the comparer's " + std::to_string(bands_) + ", " +
                    std::to_string(viewpoints_) + ", " + to_string(settings_.normalization));
  }
  for (SphereKind kind : kinds_) {
    if (s.position(kind) == s.kinds.size()) {
      throw Error(ErrorCode::invalid_argument,
                  std::string("signature has no ") + sphere_name(kind) + " sphere");
    }
  }
}

Dissimilarity Comparer::compare(const Descriptor& fixed, const Descriptor& floating) const {
  if (settings_.registration.search == RotationSearch::so3) {
    return compare(signature(fixed), signature(floating));
  }
  return compare_on_grid(fixed, floating);
}

Dissimilarity Comparer::compare(const HarmonicSignature& a, const HarmonicSignature& b,
                                bool exhaustive) const {
  return *compare_signatures(a, b, exhaustive ? Search::exhaustive : Search::fast,
                             std::numeric_limits<double>::infinity(), nullptr);
}

std::optional<Dissimilarity> Comparer::compare_unless(const HarmonicSignature& fixed,
                                                      const HarmonicSignature& floating,
                                                      double enough,
                                                      const SphereFloors& floors) const {
  return compare_signatures(fixed, floating, Search::fast, enough, &floors);
}

std::optional<double> Comparer::refine_unless(const HarmonicSignature& fixed,
                                              const HarmonicSignature& floating,
                                              const SphereStarts& starts, double enough,
                                              const SphereFloors& floors) const {
  const auto r = compare_signatures(fixed, floating, Search::from_starts, enough, &floors, &starts);
  return r ? std::optional(r->d) : std::nullopt;
}

std::optional<Dissimilarity> Comparer::compare_signatures(const HarmonicSignature& a,
                                                          const HarmonicSignature& b, Search search,
                                                          double enough, const SphereFloors* floors,
                                                          const SphereStarts* starts) const {
  check_signature(a);
  check_signature(b);
  VP_CHECK((search == Search::from_starts) == (starts != nullptr));
  // The canonical order makes D(a, b) and D(b, a) one computation: symmetric to the last bit.
  // Starts are rotations of the order given.
  const bool swapped = starts == nullptr &&
                       std::lexicographical_compare(b.coefficients.begin(), b.coefficients.end(),
                                                    a.coefficients.begin(), a.coefficients.end());
  const HarmonicSignature& fixed = swapped ? b : a;
  const HarmonicSignature& floating = swapped ? a : b;
  const bool mirror = settings_.registration.mirror;
  if (a.kinds == b.kinds && a.coefficients == b.coefficients) {  // itself: exactly 0, no turn
    Dissimilarity same;
    for (SphereKind kind : kinds_) same.spheres.push_back({kind, 0, {}});
    return same;
  }

  // Each sphere's cross power and energies, made when first needed (a comparison stopped early,
  // or an estimate, needs only some).
  std::vector<std::optional<CrossPower>> powers(kinds_.size());
  std::vector<double> energy_f(kinds_.size()), energy_g(kinds_.size());
  auto power = [&](std::size_t i) -> const CrossPower& {
    if (!powers[i]) {
      const Expanded f = expand(fixed, kinds_[i]), g = expand(floating, kinds_[i]);
      powers[i].emplace(bands_);
      powers[i]->add(f.coefficients, g.coefficients, 1.0);
      energy_f[i] = f.energy;
      energy_g[i] = g.energy;
    }
    return *powers[i];
  };
  // The best of the rotations and, with --mirror, the mirrored rotations of one cross power.
  // The reference grid: 4L alpha and gamma steps, 2L beta steps, Newton from its 32 best maxima.
  auto maximize = [&](const CrossPower& k) {
    return search == Search::exhaustive
               ? correlation_->maximize_exhaustively(k, 4 * bands_ + 4, 2 * bands_ + 2, 32)
               : correlation_->maximize(k);
  };
  // The start of sphere kinds_[i]: its own, else the heaviest sphere's that is known.
  auto start_of = [&](std::size_t i) -> const RotationStart* {
    if (starts == nullptr) return nullptr;
    const RotationStart& own = (*starts)[static_cast<std::size_t>(kinds_[i])];
    if (own.known) return &own;
    for (const std::size_t j : heaviest_first_) {
      const RotationStart& other = (*starts)[static_cast<std::size_t>(kinds_[j])];
      if (other.known) return &other;
    }
    return nullptr;
  };
  auto best_of = [&](const CrossPower& k, const RotationStart* start = nullptr) {
    if (start != nullptr) {
      const EulerZyz at[] = {start->angles};
      return std::pair{correlation_->maximize_from(start->mirrored ? k.mirrored() : k, at),
                       start->mirrored};
    }
    CorrelationMaximum best = maximize(k);
    bool mirrored = false;
    if (mirror) {
      const CorrelationMaximum m = maximize(k.mirrored());
      if (m.value > best.value) best = m, mirrored = true;
    }
    return std::pair{best, mirrored};
  };

  Dissimilarity result;
  if (settings_.shared_rotation) {
    CrossPower combined(bands_);
    for (std::size_t i = 0; i < kinds_.size(); ++i) {
      const double w = weight_of(settings_.weights, kinds_[i]);
      const double s = scale_of(settings_.weights, kinds_[i]);
      if (w > 0) combined.add(power(i), w / (s * s));
    }
    const auto [best, mirrored] =
        best_of(combined, heaviest_first_.empty() ? nullptr : start_of(heaviest_first_.front()));
    std::vector<CrossPower> at_best;
    std::vector<const CrossPower*> pointers;
    for (std::size_t i = 0; i < kinds_.size(); ++i) {
      at_best.push_back(mirrored ? power(i).mirrored() : power(i));
    }
    for (auto& k : at_best) pointers.push_back(&k);
    const std::vector<double> correlations = correlation_->correlations(pointers, best.angles);
    result.rotation = maybe_mirrored(rotation_from_euler(best.angles), mirrored);
    double squared = 0;
    for (std::size_t i = 0; i < kinds_.size(); ++i) {
      SphereDistance sd;
      sd.kind = kinds_[i];
      sd.distance = registered_distance(energy_f[i], energy_g[i], correlations[i], viewpoints_);
      sd.registration = {sd.distance, result.rotation, {result.rotation}};
      const double w =
          weight_of(settings_.weights, sd.kind) / std::pow(scale_of(settings_.weights, sd.kind), 2);
      squared += w * sd.distance * sd.distance;
      result.spheres.push_back(sd);
    }
    result.d = std::sqrt(squared);
  } else {
    // Each weighted sphere on its own rotation; the others reported (the thesis's two when
    // unweighted) at the rotation of the heaviest, which is the registration's rotation.
    result.spheres.resize(kinds_.size());
    double heaviest = -1;
    EulerZyz main_angles;
    bool main_mirrored = false;
    // Heaviest first, so that a comparison asked to stop at `enough` stops as early as it can.
    const std::vector<std::size_t>& order = heaviest_first_;
    for (std::size_t i = 0; i < kinds_.size(); ++i) result.spheres[i].kind = kinds_[i];
    for (std::size_t at = 0; at < order.size(); ++at) {
      const std::size_t i = order[at];
      SphereDistance& sd = result.spheres[i];
      const double w = weight_of(settings_.weights, sd.kind);
      if (floors != nullptr) {
        double reach = result.d;  // what D is at least: the spheres registered and the floors
        for (std::size_t rest = at; rest < order.size(); ++rest) {
          const SphereKind kind = kinds_[order[rest]];
          reach += weight_of(settings_.weights, kind) * (*floors)[static_cast<std::size_t>(kind)] /
                   scale_of(settings_.weights, kind);
        }
        if (reach > enough) return std::nullopt;
      }
      const auto [best, mirrored] = best_of(power(i), start_of(i));
      sd.distance = registered_distance(energy_f[i], energy_g[i], best.value, viewpoints_);
      const Matrix3 rotation = maybe_mirrored(rotation_from_euler(best.angles), mirrored);
      sd.registration = {sd.distance, rotation, {rotation}};
      result.d += w * sd.distance / scale_of(settings_.weights, sd.kind);  // eq. (7.3)
      if (w > heaviest) {
        heaviest = w;
        result.rotation = rotation;
        main_angles = best.angles;
        main_mirrored = mirrored;
      }
    }
    // The unweighted spheres, reported only: not for an estimate.
    for (std::size_t i = 0; i < kinds_.size() && search != Search::from_starts; ++i) {
      SphereDistance& sd = result.spheres[i];
      if (weight_of(settings_.weights, sd.kind) > 0) continue;
      const CrossPower at_main = main_mirrored ? power(i).mirrored() : power(i);
      const CrossPower* one[] = {&at_main};
      const double c = correlation_->correlations(one, main_angles).front();
      sd.distance = registered_distance(energy_f[i], energy_g[i], c, viewpoints_);
      sd.registration = {sd.distance, result.rotation, {result.rotation}};
    }
  }
  if (swapped) {  // the rotation found turns a onto b; the caller asked for b onto a
    result.rotation = transpose(result.rotation);
    for (auto& s : result.spheres) {
      s.registration.rotation = transpose(s.registration.rotation);
      s.registration.nearest.matrix = s.registration.rotation;
    }
  }
  result.d_vmi = result.find(SphereKind::vmi)->distance;
  result.d_saliency = result.find(SphereKind::saliency)->distance;
  return result;
}

Dissimilarity Comparer::compare_on_grid(const Descriptor& fixed, const Descriptor& floating) const {
  const std::size_t n = plan_->viewpoint_count();
  if (fixed.viewpoint_count() != n || floating.viewpoint_count() != n) {
    throw Error(ErrorCode::invalid_argument,
                "descriptors must have " + std::to_string(n) + " viewpoints to be compared");
  }
  const auto norm = settings_.normalization;
  std::vector<std::vector<float>> f, g;
  for (SphereKind kind : kinds_) {
    f.push_back(normalized_sphere(fixed.sphere(kind), norm));
    g.push_back(normalized_sphere(floating.sphere(kind), norm));
  }
  std::vector<Registration> registrations(kinds_.size());
  // kinds_ always holds VMI and saliency first (kind order): the thesis's pair.
  const std::size_t vmi = 0, saliency = 1;
  if (settings_.shared_rotation) {
    // One rotation minimizing the combination (7.3) on the scale it is reported on.
    const double wv = weight_of(settings_.weights, SphereKind::vmi);
    const double ws = weight_of(settings_.weights, SphereKind::saliency);
    const double sv = scale_of(settings_.weights, SphereKind::vmi);
    const double ss = scale_of(settings_.weights, SphereKind::saliency);
    for (auto& v : f[vmi]) v = static_cast<float>(v / sv);
    for (auto& v : g[vmi]) v = static_cast<float>(v / sv);
    for (auto& v : f[saliency]) v = static_cast<float>(v / ss);
    for (auto& v : g[saliency]) v = static_cast<float>(v / ss);
    const JointRegistration joint =
        register_jointly(*plan_, f[vmi], g[vmi], f[saliency], g[saliency], wv / (wv + ws));
    registrations[vmi] = {joint.distance_a * sv, joint.rotation, joint.nearest};
    registrations[saliency] = {joint.distance_b * ss, joint.rotation, joint.nearest};
  } else {
    std::tie(registrations[vmi], registrations[saliency]) =
        register_each(*plan_, f[vmi], g[vmi], f[saliency], g[saliency]);
    for (std::size_t i = 2; i < kinds_.size(); ++i) {
      registrations[i] = register_spheres(*plan_, f[i], g[i]);
    }
  }
  Dissimilarity result;
  double heaviest = -1;
  for (std::size_t i = 0; i < kinds_.size(); ++i) {
    const double w = weight_of(settings_.weights, kinds_[i]);
    result.spheres.push_back({kinds_[i], registrations[i].distance, registrations[i]});
    result.d += w * registrations[i].distance / scale_of(settings_.weights, kinds_[i]);  // (7.3)
    if (w > heaviest) {
      heaviest = w;
      result.rotation = registrations[i].rotation;
      result.nearest = registrations[i].nearest;
    }
  }
  result.d_vmi = registrations[vmi].distance;
  result.d_saliency = registrations[saliency].distance;
  return result;
}

std::vector<float> Comparer::features(const HarmonicSignature& signature) const {
  check_signature(signature);
  std::vector<float> out;
  const double root_scale = std::sqrt(static_cast<double>(viewpoints_) / four_pi);
  for (SphereKind kind : kinds_) {
    const double w = weight_of(settings_.weights, kind);
    if (w <= 0) continue;
    // Shared rotation: D^2 = sum w_s D_s^2 >= sum w_s (N / 4 pi) sum_l (||f_l|| - ||g_l||)^2.
    // Each its own: D = sum w_s D_s >= sqrt(sum (w_s D_s)^2), the same with w_s^2.
    const double factor = (settings_.shared_rotation ? std::sqrt(w) : w) * root_scale /
                          scale_of(settings_.weights, kind);
    // The band norms, band 2 by its eigenvalues (band_invariants.h): still a lower bound, tighter.
    std::vector<double> invariants;
    band_invariants(signature.sphere(signature.position(kind)), bands_, invariants);
    for (double v : invariants) out.push_back(static_cast<float>(factor * v));
  }
  return out;
}

std::size_t Comparer::feature_block() const {
  return settings_.shared_rotation || bands_ == 0 ? 0 : band_invariant_count(bands_);
}

const DistanceMatrix& DissimilarityMatrices::sphere(SphereKind kind) const {
  for (const auto& [k, m] : spheres) {
    if (k == kind) return m;
  }
  throw Error(ErrorCode::invalid_argument,
              std::string("no distances of the ") + sphere_name(kind) + " sphere");
}

DissimilarityMatrices dissimilarity_matrices(const Comparer& comparer,
                                             std::span<const Descriptor> descriptors,
                                             unsigned threads, const PairProgress& progress) {
  const std::size_t m = descriptors.size();
  const bool harmonic = comparer.settings().registration.search == RotationSearch::so3;
  // Checked (and signatures made) here, not in the workers: an exception must not escape a
  // thread.
  std::vector<HarmonicSignature> signatures;
  for (const auto& d : descriptors) {
    if (d.viewpoint_count() != comparer.viewpoint_count()) {
      throw Error(ErrorCode::invalid_argument, "descriptors must all have " +
                                                   std::to_string(comparer.viewpoint_count()) +
                                                   " viewpoints to be compared");
    }
    for (SphereKind kind : comparer.compared_kinds()) d.sphere(kind);  // throws when absent
    if (harmonic) signatures.push_back(comparer.signature(d));
  }
  DissimilarityMatrices out;
  out.d.assign(m, std::vector<double>(m, 0.0));
  for (SphereKind kind : comparer.compared_kinds()) out.spheres.emplace_back(kind, out.d);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = i + 1; j < m; ++j) pairs.emplace_back(i, j);
  }
  std::atomic<std::size_t> next{0}, done{0};
  auto work = [&] {
    for (std::size_t k; (k = next++) < pairs.size();) {
      const auto [i, j] = pairs[k];
      const Dissimilarity r = harmonic ? comparer.compare(signatures[i], signatures[j])
                                       : comparer.compare(descriptors[i], descriptors[j]);
      out.d[i][j] = out.d[j][i] = r.d;
      for (std::size_t s = 0; s < r.spheres.size(); ++s) {
        out.spheres[s].second[i][j] = out.spheres[s].second[j][i] = r.spheres[s].distance;
      }
      const std::size_t finished = ++done;
      if (progress) progress(finished, pairs.size());
    }
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::jthread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  pool.clear();
  if (comparer.settings().normalization == ScaleNormalization::collection_mean) {
    std::vector<SphereWeight> weights = comparer.settings().weights;
    for (auto& w : weights) {
      double sum = 0;
      std::size_t count = 0;
      const DistanceMatrix& d = out.sphere(w.kind);
      for (std::size_t i = 0; i < m; ++i) {
        for (std::size_t j = 0; j < m; ++j) {
          if (i != j) sum += d[i][j], ++count;
        }
      }
      w.scale = count > 0 && sum > 0 ? sum / static_cast<double>(count) : 1.0;
    }
    out.d = combine_distances(out, weights,
                              comparer.settings().shared_rotation &&
                                  comparer.settings().registration.search == RotationSearch::so3);
  }
  return out;
}

DistanceMatrix combine_distances(const DissimilarityMatrices& matrices,
                                 std::span<const SphereWeight> weights, bool shared_rotation) {
  const std::size_t m = matrices.d.size();
  DistanceMatrix d(m, std::vector<double>(m, 0.0));
  for (const auto& w : weights) {
    if (w.weight <= 0) continue;
    const DistanceMatrix& s = matrices.sphere(w.kind);
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t j = 0; j < m; ++j) {
        const double v = s[i][j] / w.scale;
        d[i][j] += shared_rotation ? w.weight * v * v : w.weight * v;
      }
    }
  }
  if (shared_rotation) {
    for (auto& row : d) {
      for (auto& v : row) v = std::sqrt(v);
    }
  }
  return d;
}

}  // namespace vp
