#pragma once
// The identity of an upload: SHA-1 of its bytes (for deduplication, not security), and the model id
// derived from it, so the id is known the moment the bytes arrive.
#include <cstddef>
#include <span>
#include <string>

namespace vp::server {

/// 40 lowercase hex digits.
std::string content_hash(std::span<const std::byte> bytes);
/// The first 16 hex digits of the content hash.
std::string model_id_for_hash(const std::string& hash);
/// True for a string that can be a model id (16 lowercase hex digits); anything else is a 404
/// early.
bool is_model_id(const std::string& text);

}  // namespace vp::server
