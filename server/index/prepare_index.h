#pragma once
// Start-up: the in-memory index filled from the store's signatures, streamed in batches and
// decoded in parallel (the descriptor records are not read). Signatures made under other comparer
// settings, or unreadable, are made again from their descriptor records; models of another sphere
// size are left out (not comparable); models without a record (stored before the schema's version
// 3) or whose record lacks a compared sphere (an older descriptor version, whose sphere of that
// kind was another measure) get a reanalysis job each unless one is pending, and join the index
// when it is done.
#include <cstdint>
#include <vector>

#include "index/model_index.h"
#include "similarity/dissimilarity.h"
#include "store/store.h"

namespace vp::server {

struct IndexLoad {
  std::size_t indexed = 0;         ///< models in the index
  std::size_t remade = 0;          ///< signatures made again from their records
  std::size_t left_out = 0;        ///< of another sphere size, or without a readable record
  std::size_t outdated = 0;        ///< records lacking a compared sphere (reanalysed)
  std::vector<std::int64_t> jobs;  ///< reanalysis jobs created
};

IndexLoad prepare_index(Store& store, ModelIndex& index, const Comparer& comparer);

}  // namespace vp::server
