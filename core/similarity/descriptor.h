#pragma once
// The shape descriptor of thesis 7.1: the VMI sphere and the saliency sphere (one value per
// viewpoint), the sphere level and the settings they were computed with, and a compact versioned
// binary form.
#include <cstdint>
#include <span>
#include <vector>

#include "channel/channel.h"
#include "visibility/visibility.h"

namespace vp {

/// What a descriptor depends on besides the mesh (two descriptors compare only if these match).
struct DescriptorSettings {
  int sphere_level = 3;  ///< 642 viewpoints (thesis 7.2)
  VisibilitySettings visibility;
  InputDistribution input = InputDistribution::area;

  friend bool operator==(const DescriptorSettings& a, const DescriptorSettings& b) {
    return a.sphere_level == b.sphere_level && a.visibility.estimator == b.visibility.estimator &&
           a.visibility.width == b.visibility.width && a.visibility.height == b.visibility.height &&
           a.visibility.object_samples == b.visibility.object_samples && a.input == b.input;
  }
};

struct Descriptor {
  DescriptorSettings settings;
  std::vector<float> vmi;       ///< #N viewpoint mutual information I(v,O), eq. (3.4)
  std::vector<float> saliency;  ///< #N viewpoint saliency S(v), eq. (5.7)

  std::size_t viewpoint_count() const { return vmi.size(); }
};

/// Bytes of the binary form: magic "VPSD", version, settings, #N, then #N float32 VMI and #N
/// float32 saliency values (little-endian), then a 32-bit FNV-1a checksum of everything before it.
std::vector<std::uint8_t> encode_descriptor(const Descriptor& descriptor);

/// Reads the binary form; throws bad_input on truncated, corrupt or inconsistent bytes.
Descriptor decode_descriptor(std::span<const std::uint8_t> bytes);

/// 64-bit FNV-1a hash (cache keys and checksums: fast, not cryptographic).
std::uint64_t fnv1a_64(std::span<const std::uint8_t> bytes,
                       std::uint64_t seed = 0xcbf29ce484222325ull);

}  // namespace vp
