#include "similarity/harmonic_signature.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "common/error.h"
#include "similarity/band_invariants.h"

namespace vp {

namespace {

constexpr std::uint8_t magic[4] = {'V', 'P', 'H', 'S'};
constexpr std::uint16_t format_version = 1;
constexpr std::size_t checksum_size = 4;

}  // namespace

std::size_t HarmonicSignature::position(SphereKind kind) const {
  return static_cast<std::size_t>(std::find(kinds.begin(), kinds.end(), kind) - kinds.begin());
}

std::vector<double> HarmonicSignature::band_norms(std::size_t at) const {
  const std::span<const float> c = sphere(at);
  std::vector<double> norms;
  for (int l = 0; l <= bands; ++l) norms.push_back(band_norm(c, l));
  return norms;
}

HarmonicSignature harmonic_signature(const Descriptor& descriptor, const SphericalHarmonicFit& fit,
                                     std::span<const SphereKind> kinds,
                                     ScaleNormalization normalization) {
  if (fit.viewpoint_count() != descriptor.viewpoint_count()) {
    throw Error(ErrorCode::invalid_argument,
                "signature: the fit and the descriptor's sphere differ");
  }
  if (normalization == ScaleNormalization::collection_mean) {
    throw Error(ErrorCode::invalid_argument,
                "collection_mean normalizes distances of a collection, not one sphere");
  }
  HarmonicSignature s;
  s.bands = fit.max_band();
  s.viewpoints = descriptor.viewpoint_count();
  s.normalization = normalization;
  s.kinds.assign(kinds.begin(), kinds.end());
  std::sort(s.kinds.begin(), s.kinds.end());
  s.kinds.erase(std::unique(s.kinds.begin(), s.kinds.end()), s.kinds.end());
  for (SphereKind kind : s.kinds) {
    std::vector<double> real = fit.real_coefficients(descriptor.sphere(kind));
    normalize_coefficients(real, normalization);
    s.coefficients.insert(s.coefficients.end(), real.begin(), real.end());
  }
  return s;
}

std::vector<std::uint8_t> encode_signature(const HarmonicSignature& s) {
  VP_CHECK(s.coefficients.size() == s.kinds.size() * s.stride());
  ByteWriter w;
  w.bytes(magic, sizeof magic);
  w.little(format_version);
  w.little(static_cast<std::uint8_t>(s.bands));
  w.little(static_cast<std::uint32_t>(s.viewpoints));
  w.little(static_cast<std::uint8_t>(s.normalization));
  w.little(static_cast<std::uint8_t>(s.kinds.size()));
  for (SphereKind kind : s.kinds) w.little(static_cast<std::uint8_t>(kind));
  for (float c : s.coefficients) w.real32(c);
  w.little(record_checksum(w.out));
  return w.out;
}

HarmonicSignature decode_signature(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < sizeof magic + 2 + checksum_size) {
    throw Error(ErrorCode::bad_input, "signature: truncated");
  }
  if (std::memcmp(bytes.data(), magic, sizeof magic) != 0) {
    throw Error(ErrorCode::bad_input, "signature: not a signature (bad magic)");
  }
  const auto body = bytes.first(bytes.size() - checksum_size);
  ByteReader tail(bytes.subspan(body.size()), "signature");
  const bool intact = tail.little<std::uint32_t>() == record_checksum(body);
  ByteReader r(body.subspan(sizeof magic), "signature");
  const auto version = r.little<std::uint16_t>();
  if (version != format_version) {
    throw Error(ErrorCode::bad_input, "signature: unsupported version " + std::to_string(version));
  }
  if (!intact) throw Error(ErrorCode::bad_input, "signature: checksum mismatch (corrupt)");
  HarmonicSignature s;
  s.bands = r.little<std::uint8_t>();
  s.viewpoints = r.little<std::uint32_t>();
  const auto normalization = r.little<std::uint8_t>();
  const auto count = r.little<std::uint8_t>();
  if (s.bands > 64 || normalization > 2 || count == 0 || count > all_sphere_kinds.size() ||
      s.viewpoints == 0 || s.viewpoints > 1u << 20) {
    throw Error(ErrorCode::bad_input, "signature: inconsistent header");
  }
  s.normalization = static_cast<ScaleNormalization>(normalization);
  for (std::size_t i = 0; i < count; ++i) {
    const auto kind = r.little<std::uint8_t>();
    if (kind >= all_sphere_kinds.size() ||
        (i > 0 && kind <= static_cast<std::uint8_t>(s.kinds.back()))) {
      throw Error(ErrorCode::bad_input, "signature: unknown or repeated sphere kind");
    }
    s.kinds.push_back(static_cast<SphereKind>(kind));
  }
  if (r.remaining() != 4 * s.stride() * count) {
    throw Error(ErrorCode::bad_input, "signature: size does not match its header");
  }
  s.coefficients.resize(s.stride() * count);
  for (auto& c : s.coefficients) {
    c = r.real32();
    if (!std::isfinite(c)) throw Error(ErrorCode::bad_input, "signature: non-finite value");
  }
  return s;
}

}  // namespace vp
