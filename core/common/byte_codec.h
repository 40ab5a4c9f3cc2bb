#pragma once
// Little-endian fixed-width encoding of the project's binary records (descriptors, signatures):
// a writer that appends, and a reader that throws bad_input with the record's name on truncation.
#include <bit>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/error.h"

namespace vp {

class ByteWriter {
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
  void real32(float value) { little(std::bit_cast<std::uint32_t>(value)); }
  void real64(double value) { little(std::bit_cast<std::uint64_t>(value)); }

  std::vector<std::uint8_t> out;
};

class ByteReader {
 public:
  ByteReader(std::span<const std::uint8_t> bytes, std::string record)
      : bytes_(bytes), record_(std::move(record)) {}
  template <class T>
  T little() {
    need(sizeof(T));
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) value |= std::uint64_t{bytes_[at_ + i]} << (8 * i);
    at_ += sizeof(T);
    return static_cast<T>(value);
  }
  float real32() { return std::bit_cast<float>(little<std::uint32_t>()); }
  double real64() { return std::bit_cast<double>(little<std::uint64_t>()); }
  std::size_t position() const { return at_; }
  std::size_t remaining() const { return bytes_.size() - at_; }

 private:
  void need(std::size_t size) const {
    if (bytes_.size() - at_ < size) throw Error(ErrorCode::bad_input, record_ + ": truncated");
  }
  std::span<const std::uint8_t> bytes_;
  std::string record_;
  std::size_t at_ = 0;
};

/// 64-bit FNV-1a hash (cache keys and checksums: fast, not cryptographic).
inline std::uint64_t fnv1a_64(std::span<const std::uint8_t> bytes,
                              std::uint64_t seed = 0xcbf29ce484222325ull) {
  std::uint64_t h = seed;
  for (auto b : bytes) {
    h ^= b;
    h *= 0x100000001b3ull;
  }
  return h;
}

/// The 32-bit checksum that closes a record: FNV-1a folded to 32 bits.
inline std::uint32_t record_checksum(std::span<const std::uint8_t> bytes) {
  const std::uint64_t h = fnv1a_64(bytes);
  return static_cast<std::uint32_t>(h ^ (h >> 32));
}

}  // namespace vp
