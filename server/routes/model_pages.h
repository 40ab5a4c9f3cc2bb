#pragma once
// GET /api/models in pages: `limit` models at a time, oldest first, each page after the last model
// of the one before (a keyset cursor, "<created_at>.<id>", carried by the response's
// `Link: <...>; rel="next"`), optionally only names containing `name`. Without `limit` the whole
// list, as before pages existed.
#include <optional>
#include <string>
#include <vector>

#include "routes/target.h"
#include "store/store.h"

namespace vp::server {

/// The listing a request asks for; one more than `limit` (to tell whether a next page exists).
/// vp::Error(invalid_argument) for a limit outside [1, 10000], a malformed cursor or a name over
/// 200 bytes.
ModelListing model_listing(const Target& target);

/// The cursor of a page ending at `last`.
std::string model_cursor(const ModelRecord& last);
/// The cursor parsed; nullopt if it is not one model_cursor writes.
std::optional<ModelCursor> parse_model_cursor(const std::string& text);

/// Trims `models` (as listed for `listing`) to the page and returns the Link header's value for
/// the next page, or nullopt when this page is the last (or the listing had no limit).
std::optional<std::string> next_page_link(const ModelListing& listing,
                                          std::vector<ModelRecord>& models);

}  // namespace vp::server
