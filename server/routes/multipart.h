#pragma once
// The file part of a multipart/form-data upload (RFC 7578): the first part that carries a filename,
// or else the part named "file".
#include <optional>
#include <string>
#include <string_view>

namespace vp::server {

struct UploadedFile {
  std::string filename;  ///< from Content-Disposition, may be empty
  std::string content;
};

/// The boundary parameter of a multipart/form-data Content-Type, or nullopt if it is not one.
std::optional<std::string> multipart_boundary(std::string_view content_type);

/// Extracts the file part; throws vp::Error(bad_input) when the body is not well-formed or has no
/// file.
UploadedFile extract_multipart_file(std::string_view body, const std::string& boundary);

}  // namespace vp::server
