#pragma once
// The shape descriptor of thesis 7.1: the VMI sphere and the saliency sphere (one value per
// viewpoint), the sphere level and the settings they were computed with, and a compact versioned
// binary form.
#include <cstdint>
#include <span>
#include <vector>

#include "sphere/viewpoint_sphere.h"

#include "channel/channel_analysis.h"

namespace vp {

/// True when two channel settings give comparable descriptors (same sphere, camera and input).
bool same_descriptor_settings(const ChannelSettings& a, const ChannelSettings& b);

struct Descriptor {
  ChannelSettings settings;  ///< what the spheres were computed with

  std::vector<float> vmi;       ///< #N viewpoint mutual information I(v,O), eq. (3.4)
  std::vector<float> saliency;  ///< #N viewpoint saliency S(v), eq. (5.7)

  std::size_t viewpoint_count() const { return vmi.size(); }
  int sphere_level() const { return level_for_viewpoint_count(vmi.size()); }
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
