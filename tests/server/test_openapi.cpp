// schema/openapi.yaml is the contract: it parses, its references resolve, and it lists exactly the
// routes the router serves.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "routes/router.h"
#include "support/test_paths.h"
#include "yaml_subset.h"

namespace vp::server::test {
namespace {

nlohmann::json openapi() {
  const auto path =
      vp::test::test_data_dir().parent_path().parent_path() / "schema" / "openapi.yaml";
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  return parse_yaml_subset(text.str());
}

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

void collect_refs(const nlohmann::json& node, std::vector<std::string>& refs) {
  if (node.is_object()) {
    for (const auto& [key, value] : node.items()) {
      if (key == "$ref") refs.push_back(value.get<std::string>());
      collect_refs(value, refs);
    }
  } else if (node.is_array()) {
    for (const auto& value : node) collect_refs(value, refs);
  }
}

TEST(OpenApi, ParsesAsOpenApi3) {
  const auto document = openapi();
  EXPECT_TRUE(document["openapi"].get<std::string>().starts_with("3."));
  EXPECT_TRUE(document["info"]["title"].is_string());
  EXPECT_TRUE(document["paths"].is_object());
}

TEST(OpenApi, ListsEveryRouteAndNothingElse) {
  const auto document = openapi();
  static const std::set<std::string> http_methods{"get", "post", "put", "delete", "patch", "head"};
  std::set<std::string> documented;
  for (const auto& [path, item] : document["paths"].items()) {
    for (const auto& [method, operation] : item.items()) {
      if (!http_methods.count(method)) continue;
      documented.insert(method + " " + path);
      EXPECT_TRUE(operation.contains("responses")) << method << " " << path;
    }
  }
  std::set<std::string> served;
  for (const Route& route : api_routes())
    served.insert(lowercase(route.method) + " " + route.pattern);
  EXPECT_EQ(documented, served);
}

TEST(OpenApi, SecurityMatchesEachRouteAccess) {
  const auto document = openapi();
  const nlohmann::json bearer = {{"bearer", nlohmann::json::array()}};
  const nlohmann::json anyone = nlohmann::json::object();
  for (const Route& route : api_routes()) {
    const auto& operation = document["paths"][route.pattern][lowercase(route.method)];
    ASSERT_TRUE(operation.contains("security")) << route.pattern;
    const auto& security = operation["security"];
    switch (route.access) {
      case Access::open:
        EXPECT_EQ(security, nlohmann::json::array()) << route.pattern;
        break;
      case Access::read:  // the key is needed only with --protect-reads
        EXPECT_EQ(security, nlohmann::json::array({anyone, bearer})) << route.pattern;
        EXPECT_TRUE(operation["responses"].contains("401")) << route.pattern;
        break;
      case Access::write:
        EXPECT_EQ(security, nlohmann::json::array({bearer})) << route.pattern;
        EXPECT_TRUE(operation["responses"].contains("401")) << route.pattern;
        break;
    }
  }
}

TEST(OpenApi, HeavyRoutesDocumentTheirBound) {
  const auto document = openapi();
  for (const Route& route : api_routes()) {
    if (route.cost == Cost::cheap) continue;
    const auto& operation = document["paths"][route.pattern][lowercase(route.method)];
    EXPECT_TRUE(operation["responses"].contains("503")) << route.pattern;
  }
}

TEST(OpenApi, EveryOperationHasAUniqueId) {
  const auto document = openapi();
  std::set<std::string> ids;
  for (const Route& route : api_routes()) {
    const auto& operation = document["paths"][route.pattern][lowercase(route.method)];
    ASSERT_TRUE(operation["operationId"].is_string()) << route.pattern;
    EXPECT_TRUE(ids.insert(operation["operationId"].get<std::string>()).second) << route.pattern;
  }
}

TEST(OpenApi, EveryReferenceResolves) {
  const auto document = openapi();
  std::vector<std::string> refs;
  collect_refs(document, refs);
  EXPECT_FALSE(refs.empty());
  for (const std::string& ref : refs) {
    ASSERT_TRUE(ref.starts_with("#/")) << ref;
    EXPECT_NO_THROW(document.at(nlohmann::json::json_pointer(ref.substr(1)))) << ref;
  }
}

TEST(YamlSubset, ReadsTheConstructsTheDocumentUses) {
  const auto parsed = parse_yaml_subset(
      "a: 1\nb:\n  c: \"x: y\"\n  d: [p, q]\n  e:\n    - f: g\n      h: i\n    - j\n"
      "k: >-\n  folded\n  text\n\"200\":\n  z: true\n");
  EXPECT_EQ(parsed["a"], "1");
  EXPECT_EQ(parsed["b"]["c"], "x: y");
  EXPECT_EQ(parsed["b"]["d"], nlohmann::json::array({"p", "q"}));
  EXPECT_EQ(parsed["b"]["e"][0]["h"], "i");
  EXPECT_EQ(parsed["b"]["e"][1], "j");
  EXPECT_EQ(parse_yaml_subset("s:\n  - {}\n  - b: []\n")["s"][0], nlohmann::json::object());
  EXPECT_EQ(parsed["k"], "folded text");
  EXPECT_EQ(parsed["200"]["z"], true);
  EXPECT_THROW(parse_yaml_subset("a: 1\na: 2\n"), std::runtime_error);
  EXPECT_THROW(parse_yaml_subset("a:\n    b: 1\n  c: 2\n"), std::runtime_error);
}

}  // namespace
}  // namespace vp::server::test
