#include "model_pages_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

namespace vp::server::test {
namespace {

std::string model_id(std::size_t i) {
  char id[17];
  std::snprintf(id, sizeof id, "%016zx", (i * 2654435761u) % 1000003u);  // not in insertion order
  return id;
}

std::vector<std::string> ids_of(const std::vector<ModelRecord>& models) {
  std::vector<std::string> ids;
  for (const ModelRecord& m : models) ids.push_back(m.id);
  return ids;
}

// Every page of `listing` (its limit the page size), each after the last model of the one before.
std::vector<std::string> paged(Store& store, ModelListing listing) {
  std::vector<std::string> all;
  for (int pages = 0; pages < 1000; ++pages) {
    const std::vector<ModelRecord> page = store.list_models(listing);
    EXPECT_LE(page.size(), listing.limit);
    for (const ModelRecord& m : page) all.push_back(m.id);
    if (page.size() < listing.limit) return all;
    listing.after = ModelCursor{page.back().created_at, page.back().id};
  }
  ADD_FAILURE() << "paging did not end";
  return all;
}

bool lowercase_contains(std::string text, std::string part) {
  for (std::string* s : {&text, &part}) {
    std::transform(s->begin(), s->end(), s->begin(), [](unsigned char c) {
      return static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    });
  }
  return text.find(part) != std::string::npos;
}

}  // namespace

const Comparer& small_comparer() {
  static const Comparer comparer(0, SimilaritySettings{});
  return comparer;
}

ModelAnalysis small_analysis(std::size_t viewpoints) {
  ModelAnalysis a;
  a.mesh.format = "obj";
  a.mesh.triangles = 12;
  a.mesh.vertices = 8;
  a.viewpoints = static_cast<int>(viewpoints);
  a.descriptor.settings.viewpoints = viewpoints;
  for (SphereKind kind : all_sphere_kinds) {
    std::vector<float> values;
    for (std::size_t v = 0; v < viewpoints; ++v) {
      values.push_back(static_cast<float>(v % 5) + 0.1f * static_cast<float>(kind));
    }
    a.descriptor.set(kind, values);
  }
  a.signature = small_comparer().signature(a.descriptor);
  a.features = small_comparer().features(a.signature);
  a.best_views = {{3, {0, 0, 3}, 0.5, 0.25}, {7, {3, 0, 0}, 0.1, 0.05}};
  a.thumbnail_png = {0x89, 'P', 'N', 'G'};
  a.vertex_saliency = std::vector<double>(8, 0.5);
  a.vertex_ao = std::vector<double>(8, 0.25);
  a.vertex_pmi = std::vector<double>(8, 0.125);
  a.guided_tour = {3, 1, 7};
  a.exploratory_tour = {3, 4};
  return a;
}

void expect_pages_cover_the_models(Store& store, std::size_t count) {
  const ModelAnalysis analysis = small_analysis(12);
  std::vector<NewModel> models;
  for (std::size_t i = 0; i < count; ++i) {
    const std::string name =
        i % 3 == 0 ? "Chair " + std::to_string(i) : "model-" + std::to_string(i);
    models.push_back(
        {model_record(model_id(i), name, "hash" + std::to_string(i), 0, analysis), &analysis, {}});
  }
  store.insert_models(models, "key");

  // The whole listing: every model once, oldest first, ties (the same second) by id.
  const std::vector<ModelRecord> all = store.list_models({});
  ASSERT_EQ(all.size(), count);
  EXPECT_TRUE(std::is_sorted(all.begin(), all.end(), [](const auto& a, const auto& b) {
    return std::tie(a.created_at, a.id) < std::tie(b.created_at, b.id);
  }));
  const std::vector<std::string> every = ids_of(all);

  // Pages of any size, one after another, are the listing.
  for (const std::size_t size :
       {std::size_t{1}, std::size_t{2}, std::size_t{7}, count, count + 3}) {
    ModelListing listing;
    listing.limit = size;
    EXPECT_EQ(paged(store, listing), every) << "pages of " << size;
  }

  // By name: those whose name holds the text in any case, in the same order, paged alike.
  std::vector<std::string> chairs;
  for (const ModelRecord& m : all) {
    if (lowercase_contains(m.name, "cHaIr")) chairs.push_back(m.id);
  }
  ASSERT_FALSE(chairs.empty());
  ModelListing by_name;
  by_name.name = "cHaIr";
  EXPECT_EQ(ids_of(store.list_models(by_name)), chairs);
  by_name.limit = 2;
  EXPECT_EQ(paged(store, by_name), chairs);
  by_name.name = "no such name";
  EXPECT_TRUE(store.list_models(by_name).empty());

  // A cursor stays good when its model, or the next page's first, is deleted meanwhile.
  ModelListing first;
  first.limit = 3;
  const std::vector<ModelRecord> page = store.list_models(first);
  ASSERT_EQ(page.size(), 3u);
  ASSERT_TRUE(store.delete_model(page.back().id));
  ASSERT_TRUE(store.delete_model(every[3]));
  ModelListing next;
  next.after = ModelCursor{page.back().created_at, page.back().id};
  next.limit = 2;
  EXPECT_EQ(ids_of(store.list_models(next)), (std::vector<std::string>{every[4], every[5]}));

  // After the last model: nothing.
  ModelListing past;
  past.after = ModelCursor{all.back().created_at, all.back().id};
  EXPECT_TRUE(store.list_models(past).empty());
}

}  // namespace vp::server::test
