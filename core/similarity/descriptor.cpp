#include "similarity/descriptor.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <string>

#include "common/error.h"
#include "sphere/viewpoint_sphere.h"

namespace vp {

namespace {

constexpr std::uint8_t magic[4] = {'V', 'P', 'S', 'D'};
constexpr std::uint16_t format_version = 1;
// magic 4, version 2, level 1, estimator 1, input 1, reserved 1, width 4, height 4, samples 4,
// radius 8, count 4
constexpr std::size_t header_size = 34;
constexpr std::size_t checksum_size = 4;

class Writer {
 public:
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    out.insert(out.end(), p, p + size);
  }
  template <class T>
  void little(T value) {
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      out.push_back(static_cast<std::uint8_t>(static_cast<std::uint64_t>(value) >> (8 * i)));
    }
  }
  void real(float value) { little(std::bit_cast<std::uint32_t>(value)); }
  void real64(double value) { little(std::bit_cast<std::uint64_t>(value)); }
  std::vector<std::uint8_t> out;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  template <class T>
  T little() {
    need(sizeof(T));
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) value |= std::uint64_t{bytes_[at_ + i]} << (8 * i);
    at_ += sizeof(T);
    return static_cast<T>(value);
  }
  float real() { return std::bit_cast<float>(little<std::uint32_t>()); }
  double real64() { return std::bit_cast<double>(little<std::uint64_t>()); }

 private:
  void need(std::size_t size) const {
    if (bytes_.size() - at_ < size) throw Error(ErrorCode::bad_input, "descriptor: truncated");
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
};

std::uint32_t checksum(std::span<const std::uint8_t> bytes) {
  const std::uint64_t h = fnv1a_64(bytes);
  return static_cast<std::uint32_t>(h ^ (h >> 32));
}

}  // namespace

std::uint64_t fnv1a_64(std::span<const std::uint8_t> bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (auto b : bytes) {
    h ^= b;
    h *= 0x100000001b3ull;
  }
  return h;
}

bool same_descriptor_settings(const ChannelSettings& a, const ChannelSettings& b) {
  return a.viewpoints == b.viewpoints && a.sphere_radius == b.sphere_radius &&
         a.visibility.estimator == b.visibility.estimator &&
         a.visibility.width == b.visibility.width && a.visibility.height == b.visibility.height &&
         a.visibility.object_samples == b.visibility.object_samples && a.input == b.input;
}

std::vector<std::uint8_t> encode_descriptor(const Descriptor& d) {
  VP_CHECK(d.vmi.size() == d.saliency.size() && d.vmi.size() == d.settings.viewpoints);
  Writer w;
  w.bytes(magic, sizeof magic);
  w.little(format_version);
  w.little(static_cast<std::uint8_t>(level_for_viewpoint_count(d.vmi.size())));
  w.little(static_cast<std::uint8_t>(d.settings.visibility.estimator));
  w.little(static_cast<std::uint8_t>(d.settings.input));
  w.little(std::uint8_t{0});
  w.little(static_cast<std::uint32_t>(d.settings.visibility.width));
  w.little(static_cast<std::uint32_t>(d.settings.visibility.height));
  w.little(static_cast<std::uint32_t>(d.settings.visibility.object_samples));
  w.real64(d.settings.sphere_radius);
  w.little(static_cast<std::uint32_t>(d.vmi.size()));
  for (float v : d.vmi) w.real(v);
  for (float v : d.saliency) w.real(v);
  w.little(checksum(w.out));
  return w.out;
}

Descriptor decode_descriptor(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < header_size + checksum_size) {
    throw Error(ErrorCode::bad_input, "descriptor: truncated");
  }
  if (std::memcmp(bytes.data(), magic, sizeof magic) != 0) {
    throw Error(ErrorCode::bad_input, "descriptor: not a descriptor (bad magic)");
  }
  Reader r(bytes.subspan(sizeof magic));
  const auto version = r.little<std::uint16_t>();
  if (version != format_version) {
    throw Error(ErrorCode::bad_input, "descriptor: unsupported version " + std::to_string(version));
  }
  Descriptor d;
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
  const std::size_t expected = header_size + 8 * std::size_t{count} + checksum_size;
  if (bytes.size() != expected) {
    throw Error(ErrorCode::bad_input,
                bytes.size() < expected ? "descriptor: truncated" : "descriptor: trailing bytes");
  }
  const std::uint32_t stored = [&] {
    Reader tail(bytes.subspan(expected - checksum_size));
    return tail.little<std::uint32_t>();
  }();
  if (stored != checksum(bytes.first(expected - checksum_size))) {
    throw Error(ErrorCode::bad_input, "descriptor: checksum mismatch (corrupt)");
  }
  d.settings.viewpoints = count;
  d.settings.sphere_radius = radius;
  d.settings.visibility.estimator = static_cast<Estimator>(estimator);
  d.settings.input = static_cast<InputDistribution>(input);
  d.settings.visibility.width = static_cast<int>(width);
  d.settings.visibility.height = static_cast<int>(height);
  d.settings.visibility.object_samples = static_cast<int>(samples);
  d.vmi.resize(count);
  d.saliency.resize(count);
  for (auto& v : d.vmi) v = r.real();
  for (auto& v : d.saliency) v = r.real();
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(d.vmi[i]) || !std::isfinite(d.saliency[i])) {
      throw Error(ErrorCode::bad_input, "descriptor: non-finite value");
    }
  }
  return d;
}

}  // namespace vp
