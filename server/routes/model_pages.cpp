#include "routes/model_pages.h"

#include <algorithm>
#include <limits>

#include "common/error.h"

namespace vp::server {
namespace {

constexpr long kMaxPage = 10000;
constexpr std::size_t kMaxNameBytes = 200;
constexpr std::size_t kMaxCursorPart = 64;

bool is_hex(char c) {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
}

// Printable ASCII without '.', the separator (store timestamps are ISO 8601 text).
bool is_timestamp_char(char c) {
  return c > ' ' && c < 127 && c != '.';
}

}  // namespace

std::string model_cursor(const ModelRecord& last) {
  return last.created_at + "." + last.id;
}

std::optional<ModelCursor> parse_model_cursor(const std::string& text) {
  const auto dot = text.rfind('.');
  if (dot == std::string::npos) return std::nullopt;
  ModelCursor cursor{text.substr(0, dot), text.substr(dot + 1)};
  const auto fits = [](const std::string& part) {
    return !part.empty() && part.size() <= kMaxCursorPart;
  };
  if (!fits(cursor.created_at) || !fits(cursor.id) ||
      !std::all_of(cursor.created_at.begin(), cursor.created_at.end(), is_timestamp_char) ||
      !std::all_of(cursor.id.begin(), cursor.id.end(), is_hex)) {
    return std::nullopt;
  }
  return cursor;
}

ModelListing model_listing(const Target& target) {
  ModelListing listing;
  const long limit = query_integer(target, "limit", 0, 1, kMaxPage);
  if (limit > 0) listing.limit = static_cast<std::size_t>(limit) + 1;
  if (const auto after = target.query.find("after"); after != target.query.end()) {
    listing.after = parse_model_cursor(after->second);
    if (!listing.after) {
      throw Error(ErrorCode::invalid_argument,
                  "after must be the cursor of a page (from the Link header of the one before)");
    }
  }
  if (const auto name = target.query.find("name"); name != target.query.end()) {
    if (name->second.size() > kMaxNameBytes) {
      throw Error(ErrorCode::invalid_argument,
                  "name must be at most " + std::to_string(kMaxNameBytes) + " bytes");
    }
    listing.name = name->second;
  }
  return listing;
}

std::optional<std::string> next_page_link(const ModelListing& listing,
                                          std::vector<ModelRecord>& models) {
  if (listing.limit == std::numeric_limits<std::size_t>::max() || models.size() < listing.limit) {
    return std::nullopt;  // everything asked for, or the last page
  }
  const std::size_t page = listing.limit - 1;
  models.resize(page);
  std::string link = "</api/models?limit=" + std::to_string(page) +
                     "&after=" + percent_encode(model_cursor(models.back()));
  if (!listing.name.empty()) link += "&name=" + percent_encode(listing.name);
  return link + ">; rel=\"next\"";
}

}  // namespace vp::server
