#pragma once
// The shape descriptor of thesis 7.1, generalized: named spheres of viewpoint values (the VMI and
// saliency spheres of the thesis, and the channel's other viewpoint measures), the settings they
// were computed with, and a compact versioned binary form.
#include <cstdint>
#include <span>
#include <vector>

#include "channel/channel_analysis.h"
#include "common/byte_codec.h"
#include "similarity/sphere_kind.h"
#include "sphere/viewpoint_sphere.h"

namespace vp {

/// True when two channel settings give comparable descriptors (same sphere, camera and input).
bool same_descriptor_settings(const ChannelSettings& a, const ChannelSettings& b);

struct NamedSphere {
  SphereKind kind = SphereKind::vmi;
  std::vector<float> values;  ///< #N, one per viewpoint
};

struct Descriptor {
  ChannelSettings settings;          ///< what the spheres were computed with
  std::vector<NamedSphere> spheres;  ///< distinct kinds in kind order, all #N long

  std::size_t viewpoint_count() const {
    return spheres.empty() ? 0 : spheres.front().values.size();
  }
  int sphere_level() const { return level_for_viewpoint_count(viewpoint_count()); }
  bool has(SphereKind kind) const { return find(kind) != nullptr; }
  const NamedSphere* find(SphereKind kind) const;
  /// The values of a sphere; throws invalid_argument when the descriptor lacks it.
  std::span<const float> sphere(SphereKind kind) const;
  /// Inserts or replaces a sphere (kept in kind order).
  void set(SphereKind kind, std::vector<float> values);
};

/// The version encode_descriptor writes (a sphere whose measure changes gets a new version).
inline constexpr std::uint16_t descriptor_format_version = 3;

/// Bytes of the binary form (version 3): magic "VPSD", version, settings, #N, the number of
/// spheres, each as its kind byte and #N float32 values (little-endian), then a 32-bit FNV-1a
/// checksum of everything before it.
std::vector<std::uint8_t> encode_descriptor(const Descriptor& descriptor);

/// Reads the binary form (versions 1 to 3; version 1 held the VMI and saliency spheres only, and
/// version 2's unstability sphere, on the triangles, is left out: such a record lacks it).
/// Throws bad_input on truncated, corrupt or inconsistent bytes and on an unknown version or
/// sphere kind.
Descriptor decode_descriptor(std::span<const std::uint8_t> bytes);

}  // namespace vp
