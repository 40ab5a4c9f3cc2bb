#pragma once
// Reads the block-style YAML subset our OpenAPI document is written in (nested mappings, "- "
// sequences, plain/quoted scalars, [a, b] flow sequences, ">-" folded scalars) into JSON, so the
// test can check the document without a YAML library. Anything outside the subset throws.
#include <nlohmann/json.hpp>
#include <string>

namespace vp::server::test {

nlohmann::json parse_yaml_subset(const std::string& text);

}  // namespace vp::server::test
