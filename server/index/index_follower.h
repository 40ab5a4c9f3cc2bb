#pragma once
// Keeps a node's in-memory index equal to a shared store's models: a thread that applies the
// store's change log (models added, renamed, deleted, by any node) in seq order. It wakes on the
// log's NOTIFY and, after a lost connection, catches up from the last seq it applied, so a model
// stored through another node answers here within a fraction of a second.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>

#include "index/model_index.h"
#include "store/postgres_store.h"

namespace vp::server {

class IndexFollower {
 public:
  /// Follows changes after `seq` (the log's last seq read before the index was loaded).
  IndexFollower(PostgresStore& store, ModelIndex& index, const Comparer& comparer,
                std::int64_t seq);
  ~IndexFollower();
  IndexFollower(const IndexFollower&) = delete;
  IndexFollower& operator=(const IndexFollower&) = delete;

  /// The last seq applied.
  std::int64_t applied() const { return applied_.load(); }
  /// True while the follower reaches the store (false after a failed catch-up, until one works).
  bool following() const { return following_.load(); }

 private:
  void run();
  /// Applies every change after applied_; returns how many.
  std::size_t catch_up();

  PostgresStore& store_;
  ModelIndex& index_;
  const Comparer& comparer_;
  std::string key_;
  std::atomic<std::int64_t> applied_;
  std::atomic<bool> following_{true};
  std::atomic<bool> stopping_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::thread thread_;
};

}  // namespace vp::server
