#pragma once
// The listing of models in pages (Store::list_models), checked the same way on every store: a
// store of models with names that repeat in other cases, paged through at several page sizes, by
// name, and with a model deleted between two pages.
#include <cstddef>

#include "store/store.h"

namespace vp::server::test {

/// A small analysis of `viewpoints` viewpoints with every sphere, a signature and the artifacts
/// a stored model has (12 viewpoints: a level-0 sphere).
ModelAnalysis small_analysis(std::size_t viewpoints);
/// The comparer small analyses' signatures are made with.
const Comparer& small_comparer();

/// Stores `count` models at once (ids model_id(i), every third named "Chair <i>", the others
/// "model-<i>"), then asserts what the listing of ModelListing promises.
void expect_pages_cover_the_models(Store& store, std::size_t count);

}  // namespace vp::server::test
