#include "index/prepare_index.h"

#include <tbb/parallel_for.h>

#include <optional>

#include "common/error.h"

namespace vp::server {

namespace {

bool has_compared_spheres(const Descriptor& record, const Comparer& comparer) {
  for (const SphereKind kind : comparer.compared_kinds()) {
    if (!record.has(kind)) return false;
  }
  return true;
}

}  // namespace

IndexLoad prepare_index(Store& store, ModelIndex& index, const Comparer& comparer) {
  const std::string key = comparer.signature_key();
  IndexLoad load;
  std::vector<std::pair<std::string, std::string>> to_remake;  // id, name
  store.visit_signatures(4096, [&](std::vector<SignatureRow>& rows) {
    std::vector<std::optional<IndexedModel>> models(rows.size());
    std::vector<char> other_size(rows.size(), 0);
    tbb::parallel_for(std::size_t{0}, rows.size(), [&](std::size_t i) {
      SignatureRow& row = rows[i];
      if (row.signature_key != key) return;
      try {
        HarmonicSignature signature = decode_signature(row.signature);
        if (signature.viewpoints != comparer.viewpoint_count()) {
          other_size[i] = 1;
          return;
        }
        models[i] = IndexedModel{row.id, row.name, std::move(signature)};
      } catch (const Error&) {  // unreadable: made again from the record below
      }
    });
    std::vector<IndexedModel> batch;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (models[i]) {
        batch.push_back(std::move(*models[i]));
      } else if (other_size[i]) {
        ++load.left_out;
      } else {
        to_remake.emplace_back(rows[i].id, rows[i].name);
      }
    }
    index.insert(std::move(batch));
  });
  std::vector<std::string> outdated;  // records that lack a sphere the comparer needs
  for (const auto& [id, name] : to_remake) {
    std::optional<Descriptor> record;
    try {
      record = store.descriptor_record(id);
    } catch (const Error&) {  // the record is unreadable too: only a reanalysis can help
    }
    if (!record || record->viewpoint_count() != comparer.viewpoint_count()) {
      ++load.left_out;
      continue;
    }
    if (!has_compared_spheres(*record, comparer)) {  // an older record (descriptor.h): recomputed
      outdated.push_back(id);
      continue;
    }
    HarmonicSignature signature = comparer.signature(*record);
    store.replace_signature(id, signature, key);
    index.insert(IndexedModel{id, name, std::move(signature)});
    ++load.remade;
  }
  index.rebalance();
  load.indexed = index.size();
  std::vector<ModelRecord> to_reanalyse = store.models_without_descriptor();
  for (const std::string& id : outdated) {
    if (auto model = store.find_model(id)) to_reanalyse.push_back(std::move(*model));
  }
  for (const ModelRecord& model : to_reanalyse) {
    if (store.active_reanalysis(model.id)) continue;  // requeued with the unfinished jobs
    load.jobs.push_back(store.create_reanalysis_job(model).id);
  }
  load.outdated = outdated.size();
  return load;
}

}  // namespace vp::server
