#include "similarity/descriptor.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "common/error.h"
#include "sphere/viewpoint_sphere.h"

namespace vp {

namespace {

constexpr std::uint8_t magic[4] = {'V', 'P', 'S', 'D'};
// Version 3 has the layout of version 2; its unstability sphere is U(v) on equal-area patches per
// squared neighbour angle (compute_descriptor.cpp). A version-2 record's unstability (on the
// triangles) is a different measure: it is not read, so that record lacks the sphere.
constexpr std::uint16_t format_version = descriptor_format_version;
constexpr std::size_t checksum_size = 4;

void write_settings(ByteWriter& w, const ChannelSettings& s, std::size_t viewpoints) {
  w.little(static_cast<std::uint8_t>(level_for_viewpoint_count(viewpoints)));
  w.little(static_cast<std::uint8_t>(s.visibility.estimator));
  w.little(static_cast<std::uint8_t>(s.input));
  w.little(std::uint8_t{0});
  w.little(static_cast<std::uint32_t>(s.visibility.width));
  w.little(static_cast<std::uint32_t>(s.visibility.height));
  w.little(static_cast<std::uint32_t>(s.visibility.object_samples));
  w.real64(s.sphere_radius);
  w.little(static_cast<std::uint32_t>(viewpoints));
}

// The settings block (same in versions 1 and 2); returns #N.
std::uint32_t read_settings(ByteReader& r, ChannelSettings& s) {
  const auto level = r.little<std::uint8_t>();
  const auto estimator = r.little<std::uint8_t>();
  const auto input = r.little<std::uint8_t>();
  r.little<std::uint8_t>();
  const auto width = r.little<std::uint32_t>();
  const auto height = r.little<std::uint32_t>();
  const auto samples = r.little<std::uint32_t>();
  const double radius = r.real64();
  const auto count = r.little<std::uint32_t>();
  if (level > 6 || estimator > 1 || input > 1 || width > 1u << 16 || height > 1u << 16 ||
      samples > 1u << 16 || !(radius > 0 && radius < 1e6) ||
      count != viewpoint_count_for_level(level)) {
    throw Error(ErrorCode::bad_input, "descriptor: inconsistent header");
  }
  s.viewpoints = count;
  s.sphere_radius = radius;
  s.visibility.estimator = static_cast<Estimator>(estimator);
  s.input = static_cast<InputDistribution>(input);
  s.visibility.width = static_cast<int>(width);
  s.visibility.height = static_cast<int>(height);
  s.visibility.object_samples = static_cast<int>(samples);
  return count;
}

std::vector<float> read_values(ByteReader& r, std::size_t count) {
  std::vector<float> values(count);
  for (auto& v : values) {
    v = r.real32();
    if (!std::isfinite(v)) throw Error(ErrorCode::bad_input, "descriptor: non-finite value");
  }
  return values;
}

}  // namespace

bool same_descriptor_settings(const ChannelSettings& a, const ChannelSettings& b) {
  return a.viewpoints == b.viewpoints && a.sphere_radius == b.sphere_radius &&
         a.visibility.estimator == b.visibility.estimator &&
         a.visibility.width == b.visibility.width && a.visibility.height == b.visibility.height &&
         a.visibility.object_samples == b.visibility.object_samples && a.input == b.input;
}

const NamedSphere* Descriptor::find(SphereKind kind) const {
  for (const auto& s : spheres) {
    if (s.kind == kind) return &s;
  }
  return nullptr;
}

std::span<const float> Descriptor::sphere(SphereKind kind) const {
  const NamedSphere* s = find(kind);
  if (s == nullptr) {
    throw Error(ErrorCode::invalid_argument,
                std::string("descriptor has no ") + sphere_name(kind) + " sphere");
  }
  return s->values;
}

void Descriptor::set(SphereKind kind, std::vector<float> values) {
  for (auto& s : spheres) {
    if (s.kind == kind) {
      s.values = std::move(values);
      return;
    }
  }
  spheres.push_back({kind, std::move(values)});
  std::sort(spheres.begin(), spheres.end(),
            [](const NamedSphere& a, const NamedSphere& b) { return a.kind < b.kind; });
}

std::vector<std::uint8_t> encode_descriptor(const Descriptor& d) {
  const std::size_t n = d.viewpoint_count();
  VP_CHECK(!d.spheres.empty() && n == d.settings.viewpoints);
  ByteWriter w;
  w.bytes(magic, sizeof magic);
  w.little(format_version);
  write_settings(w, d.settings, n);
  w.little(static_cast<std::uint8_t>(d.spheres.size()));
  for (const NamedSphere& s : d.spheres) {
    VP_CHECK(s.values.size() == n);
    w.little(static_cast<std::uint8_t>(s.kind));
    for (float v : s.values) w.real32(v);
  }
  w.little(record_checksum(w.out));
  return w.out;
}

Descriptor decode_descriptor(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < sizeof magic + 2 + checksum_size) {
    throw Error(ErrorCode::bad_input, "descriptor: truncated");
  }
  if (std::memcmp(bytes.data(), magic, sizeof magic) != 0) {
    throw Error(ErrorCode::bad_input, "descriptor: not a descriptor (bad magic)");
  }
  // The checksum covers everything before it, whatever the version says.
  const std::span<const std::uint8_t> body = bytes.first(bytes.size() - checksum_size);
  ByteReader tail(bytes.subspan(body.size()), "descriptor");
  const bool intact = tail.little<std::uint32_t>() == record_checksum(body);
  ByteReader r(body.subspan(sizeof magic), "descriptor");
  const auto version = r.little<std::uint16_t>();
  if (version < 1 || version > format_version) {
    throw Error(ErrorCode::bad_input, "descriptor: unsupported version " + std::to_string(version) +
                                          " (this build reads 1 to 3)");
  }
  if (!intact) throw Error(ErrorCode::bad_input, "descriptor: checksum mismatch (corrupt)");
  Descriptor d;
  const std::uint32_t count = read_settings(r, d.settings);
  if (version == 1) {  // the thesis's pair: #N VMI values, then #N saliency values
    d.spheres.push_back({SphereKind::vmi, read_values(r, count)});
    d.spheres.push_back({SphereKind::saliency, read_values(r, count)});
  } else {
    const auto spheres = r.little<std::uint8_t>();
    if (spheres == 0 || spheres > all_sphere_kinds.size()) {
      throw Error(ErrorCode::bad_input, "descriptor: inconsistent header");
    }
    for (std::size_t s = 0; s < spheres; ++s) {
      const auto kind = r.little<std::uint8_t>();
      if (kind >= all_sphere_kinds.size()) {
        throw Error(ErrorCode::bad_input,
                    "descriptor: unknown sphere kind " + std::to_string(kind));
      }
      if (d.has(static_cast<SphereKind>(kind))) {
        throw Error(ErrorCode::bad_input, "descriptor: a sphere appears twice");
      }
      std::vector<float> values = read_values(r, count);
      if (version == 2 && kind == static_cast<std::uint8_t>(SphereKind::unstability)) continue;
      d.set(static_cast<SphereKind>(kind), std::move(values));
    }
  }
  if (r.remaining() != 0) throw Error(ErrorCode::bad_input, "descriptor: trailing bytes");
  if (d.spheres.empty())
    throw Error(ErrorCode::bad_input, "descriptor: no sphere this build reads");
  return d;
}

}  // namespace vp
