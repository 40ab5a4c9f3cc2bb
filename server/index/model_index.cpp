#include "index/model_index.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <mutex>
#include <numeric>

#include "common/error.h"
#include "index/half_float.h"
#include "similarity/spherical_harmonic_fit.h"

namespace vp::server {

const char* to_string(CoefficientPrecision precision) {
  return precision == CoefficientPrecision::half ? "half" : "float32";
}

ModelIndex::ModelIndex(const Comparer& comparer, CoefficientPrecision precision)
    : comparer_(comparer),
      bands_(comparer.bands()),
      viewpoints_(comparer.viewpoint_count()),
      normalization_(comparer.settings().normalization),
      kinds_(comparer.compared_kinds()),
      precision_(precision) {
  if (bands_ == 0) throw Error(ErrorCode::invalid_argument, "the index needs the SO(3) search");
  coefficient_count_ = kinds_.size() * harmonic_count(bands_);
  coefficient_bytes_ =
      coefficient_count_ *
      (precision == CoefficientPrecision::half ? sizeof(std::uint16_t) : sizeof(float));
  // The features' length, from a signature of the layout (its values do not matter).
  HarmonicSignature probe;
  probe.bands = bands_;
  probe.viewpoints = viewpoints_;
  probe.normalization = normalization_;
  probe.kinds = kinds_;
  probe.coefficients.assign(coefficient_count_, 0.0f);
  dimension_ = comparer.features(probe).size();
  sphere_features_ = comparer.feature_block();
  prefilter_ = std::make_unique<FeatureIndex>(dimension_, kBlockSlots, sphere_features_);
}

ModelIndex::~ModelIndex() = default;

void ModelIndex::check(const IndexedModel& m) const {
  const HarmonicSignature& s = m.signature;
  if (s.bands != bands_ || s.viewpoints != viewpoints_ || s.normalization != normalization_ ||
      s.kinds != kinds_ || s.coefficients.size() != coefficient_count_) {
    throw Error(ErrorCode::invalid_argument,
                "model " + m.id + ": signature of another layout than the index's");
  }
}

std::byte* ModelIndex::coefficients_of(std::size_t slot) const {
  return coefficient_blocks_[slot / kBlockSlots].get() + (slot % kBlockSlots) * coefficient_bytes_;
}

float* ModelIndex::features_of(std::size_t slot) const {
  return feature_blocks_[slot / kBlockSlots].get() + (slot % kBlockSlots) * dimension_;
}

HarmonicSignature ModelIndex::signature_of(std::size_t slot) const {
  HarmonicSignature s;
  s.bands = bands_;
  s.viewpoints = viewpoints_;
  s.normalization = normalization_;
  s.kinds = kinds_;
  s.coefficients.resize(coefficient_count_);
  copy_coefficients(slot, 0, coefficient_count_, s.coefficients.data());
  return s;
}

void ModelIndex::copy_coefficients(std::size_t slot, std::size_t from, std::size_t count,
                                   float* to) const {
  const std::byte* at = coefficients_of(slot);
  if (precision_ == CoefficientPrecision::half) {
    for (std::size_t i = 0; i < count; ++i) {
      std::uint16_t h;
      std::memcpy(&h, at + (from + i) * sizeof h, sizeof h);
      to[i] = half_to_float(h);
    }
  } else {
    std::memcpy(to, at + from * sizeof(float), count * sizeof(float));
  }
}

HarmonicSignature ModelIndex::as_held(HarmonicSignature signature) const {
  if (precision_ == CoefficientPrecision::half) {
    for (float& c : signature.coefficients) c = half_to_float(float_to_half(c));
  }
  return signature;
}

void ModelIndex::insert_locked(IndexedModel& m, std::span<const float> features) {
  if (const auto it = slot_of_.find(m.id); it != slot_of_.end()) remove_locked(it->second);
  const std::size_t slot = slots_.size();
  if (slot % kBlockSlots == 0) {
    coefficient_blocks_.push_back(std::make_unique<std::byte[]>(kBlockSlots * coefficient_bytes_));
    feature_blocks_.push_back(std::make_unique<float[]>(kBlockSlots * dimension_));
  }
  std::byte* at = coefficients_of(slot);
  if (precision_ == CoefficientPrecision::half) {
    for (std::size_t i = 0; i < coefficient_count_; ++i) {
      const std::uint16_t h = float_to_half(m.signature.coefficients[i]);
      std::memcpy(at + i * sizeof h, &h, sizeof h);
    }
  } else {
    std::memcpy(at, m.signature.coefficients.data(), coefficient_bytes_);
  }
  std::copy(features.begin(), features.end(), features_of(slot));
  slot_of_[m.id] = slot;
  slots_.push_back({std::move(m.id), std::move(m.name)});
}

void ModelIndex::remove_locked(std::size_t slot) {
  slot_of_.erase(slots_[slot].id);
  slots_[slot] = {};
  prefilter_->remove(slot);
  ++removed_;
}

void ModelIndex::insert(IndexedModel model) {
  std::vector<IndexedModel> one;
  one.push_back(std::move(model));
  insert(std::move(one));
}

void ModelIndex::insert(std::vector<IndexedModel> models) {
  // Held as the query path sees them (rounded when compact), with the features of what is held,
  // so the features bound the D that registration finds. Outside the lock: it is the work.
  std::vector<std::vector<float>> features(models.size());
  for (std::size_t i = 0; i < models.size(); ++i) {
    check(models[i]);
    models[i].signature = as_held(std::move(models[i].signature));
    features[i] = comparer_.features(models[i].signature);
  }
  // An id given twice counts once, the last time.
  std::unordered_map<std::string, std::size_t> last;
  for (std::size_t i = 0; i < models.size(); ++i) last[models[i].id] = i;
  std::unique_lock lock(mutex_);
  const std::size_t first = slots_.size();
  for (std::size_t i = 0; i < models.size(); ++i) {
    if (last[models[i].id] == i) insert_locked(models[i], features[i]);
  }
  // Rows are contiguous within a block: add each block's run at once.
  for (std::size_t slot = first; slot < slots_.size();) {
    const std::size_t run = std::min(slots_.size(), (slot / kBlockSlots + 1) * kBlockSlots) - slot;
    prefilter_->add(features_of(slot), run);
    slot += run;
  }
}

bool ModelIndex::remove(const std::string& id) {
  std::unique_lock lock(mutex_);
  const auto it = slot_of_.find(id);
  if (it == slot_of_.end()) return false;
  remove_locked(it->second);
  // Removed models still cost memory and search time: compact once they are a quarter.
  if (removed_ * 4 > slots_.size()) compact_locked();
  return true;
}

void ModelIndex::compact_locked() {
  std::vector<Slot> slots = std::move(slots_);
  std::vector<std::unique_ptr<std::byte[]>> coefficients = std::move(coefficient_blocks_);
  std::vector<std::unique_ptr<float[]>> features = std::move(feature_blocks_);
  slots_.clear();
  coefficient_blocks_.clear();
  feature_blocks_.clear();
  slot_of_.clear();
  removed_ = 0;
  prefilter_ = std::make_unique<FeatureIndex>(dimension_, kBlockSlots, sphere_features_);
  for (std::size_t old = 0; old < slots.size(); ++old) {
    if (slots[old].id.empty()) continue;
    const std::size_t slot = slots_.size();
    if (slot % kBlockSlots == 0) {
      coefficient_blocks_.push_back(
          std::make_unique<std::byte[]>(kBlockSlots * coefficient_bytes_));
      feature_blocks_.push_back(std::make_unique<float[]>(kBlockSlots * dimension_));
    }
    const std::size_t block = old / kBlockSlots, offset = old % kBlockSlots;
    std::memcpy(coefficients_of(slot), coefficients[block].get() + offset * coefficient_bytes_,
                coefficient_bytes_);
    std::copy_n(features[block].get() + offset * dimension_, dimension_, features_of(slot));
    slot_of_[slots[old].id] = slot;
    slots_.push_back(std::move(slots[old]));
  }
  for (std::size_t slot = 0; slot < slots_.size();) {
    const std::size_t run = std::min(slots_.size(), (slot / kBlockSlots + 1) * kBlockSlots) - slot;
    prefilter_->add(features_of(slot), run);
    slot += run;
  }
}

void ModelIndex::rebalance() {
  std::unique_lock lock(mutex_);
  if (removed_ > 0) {
    compact_locked();
  } else {
    prefilter_->rebuild();
  }
}

std::size_t ModelIndex::size() const {
  std::shared_lock lock(mutex_);
  return slot_of_.size();
}

std::size_t ModelIndex::memory_bytes() const {
  std::shared_lock lock(mutex_);
  std::size_t bytes =
      coefficient_blocks_.size() * kBlockSlots * (coefficient_bytes_ + dimension_ * sizeof(float));
  for (const Slot& s : slots_) {
    bytes += sizeof s + s.id.capacity() + s.name.capacity();
  }
  bytes += prefilter_->memory_bytes();
  return bytes + slot_of_.size() * (sizeof(std::pair<std::string, std::size_t>) + 16);
}

std::optional<IndexedModel> ModelIndex::find(const std::string& id) const {
  std::shared_lock lock(mutex_);
  const auto it = slot_of_.find(id);
  if (it == slot_of_.end()) return std::nullopt;
  const std::size_t slot = it->second;
  return IndexedModel{slots_[slot].id, slots_[slot].name, signature_of(slot)};
}

std::vector<Candidate> ModelIndex::nearest(std::span<const float> features,
                                           std::size_t count) const {
  std::shared_lock lock(mutex_);
  const std::vector<std::pair<std::size_t, double>> found = prefilter_->nearest(features, count);
  std::vector<Candidate> out(found.size());
  // Decoding a thousand signatures is a tenth of a query: on every core.
  tbb::parallel_for(std::size_t{0}, found.size(), [&](std::size_t i) {
    const auto [slot, distance] = found[i];
    out[i] = {slots_[slot].id, slots_[slot].name, distance, signature_of(slot)};
  });
  return out;
}

ScreenedCandidates ModelIndex::screened(std::span<const float> features, std::size_t count,
                                        std::size_t keep, const CandidateScreen& screen) const {
  std::vector<std::size_t> positions;
  for (const SphereKind kind : screen.spheres) {
    const auto at = std::find(kinds_.begin(), kinds_.end(), kind);
    if (at == kinds_.end()) {
      throw Error(ErrorCode::invalid_argument,
                  std::string("the index holds no ") + sphere_name(kind) + " sphere");
    }
    positions.push_back(static_cast<std::size_t>(at - kinds_.begin()));
  }
  const std::size_t stride = harmonic_count(bands_);
  VP_CHECK(screen.terms <= stride);
  std::shared_lock lock(mutex_);
  const std::vector<std::pair<std::size_t, double>> found = prefilter_->nearest(features, count);
  ScreenedCandidates out;
  out.rest = found.size() < slot_of_.size() && !found.empty()
                 ? found.back().second
                 : std::numeric_limits<double>::infinity();
  std::vector<std::size_t> order(found.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (found.size() > keep) {
    std::vector<double> value(found.size());
    const std::size_t batch = std::max<std::size_t>(screen.batch, 1);
    const std::size_t per = positions.size() * screen.terms;
    const std::size_t batches = (found.size() + batch - 1) / batch;
    tbb::parallel_for(std::size_t{0}, batches, [&](std::size_t n) {
      thread_local std::vector<float> low;
      thread_local std::vector<const float*> rows;
      const std::size_t first = n * batch, taken = std::min(batch, found.size() - first);
      low.resize(taken * per);
      rows.resize(taken);
      for (std::size_t c = 0; c < taken; ++c) {
        const std::size_t slot = found[first + c].first;
        rows[c] = features_of(slot);
        for (std::size_t p = 0; p < positions.size(); ++p) {
          copy_coefficients(slot, positions[p] * stride, screen.terms,
                            low.data() + c * per + p * screen.terms);
        }
      }
      screen.value(rows, low, std::span<double>(value).subspan(first, taken));
    });
    auto before = [&](std::size_t a, std::size_t b) {
      return value[a] != value[b] ? value[a] < value[b] : a < b;
    };
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep), order.end(),
                     before);
    for (std::size_t i = keep; i < order.size(); ++i) {
      out.rest = std::min(out.rest, found[order[i]].second);
    }
    order.resize(keep);
    std::sort(order.begin(), order.end(), before);
  }
  out.kept.resize(order.size());
  tbb::parallel_for(std::size_t{0}, order.size(), [&](std::size_t i) {
    const auto [slot, distance] = found[order[i]];
    out.kept[i] = {slots_[slot].id, slots_[slot].name, distance, signature_of(slot)};
  });
  return out;
}

std::vector<std::string> ModelIndex::ids() const {
  std::shared_lock lock(mutex_);
  std::vector<std::string> out;
  out.reserve(slot_of_.size());
  for (const Slot& s : slots_) {
    if (!s.id.empty()) out.push_back(s.id);
  }
  return out;
}

}  // namespace vp::server
