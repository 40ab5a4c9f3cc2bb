#include "index/index_follower.h"

#include <spdlog/spdlog.h>

#include "common/error.h"
#include "store/postgres_notifications.h"

namespace vp::server {

IndexFollower::IndexFollower(PostgresStore& store, ModelIndex& index, const Comparer& comparer,
                             std::int64_t seq)
    : store_(store),
      index_(index),
      comparer_(comparer),
      key_(comparer.signature_key()),
      applied_(seq),
      thread_([this] { run(); }) {}

IndexFollower::~IndexFollower() {
  stopping_ = true;
  wake_.notify_all();
  thread_.join();
}

std::size_t IndexFollower::catch_up() {
  std::size_t applied = 0;
  while (true) {
    const auto changes = store_.changes_since(applied_.load(), 512);
    for (const ModelChange& change : changes) {
      bool indexed = false;
      if (change.row && change.row->signature_key == key_) {
        try {
          HarmonicSignature signature = decode_signature(change.row->signature);
          if (signature.viewpoints == comparer_.viewpoint_count()) {
            index_.insert({change.id, change.row->name, std::move(signature)});
            indexed = true;
          }
        } catch (const Error& e) {
          spdlog::warn("index: model {} left out: {}", change.id, e.what());
        }
      }
      // Gone, or a signature of other settings (remade by a node that has them).
      if (!indexed) index_.remove(change.id);
      applied_ = change.seq;
      ++applied;
    }
    if (changes.size() < 512) return applied;
  }
}

void IndexFollower::run() {
  PostgresNotifications notifications(store_.url(), "model_changes");
  bool listening = false;
  auto pause = std::chrono::milliseconds(100);
  while (!stopping_) {
    try {
      // Listening first, then reading: a change committed in between is both read and notified.
      const bool notified = notifications.wait(std::chrono::milliseconds(listening ? 1000 : 0));
      (void)notified;
      listening = true;
      const std::size_t applied = catch_up();
      if (!following_) spdlog::info("index: following the store again ({} changes)", applied);
      following_ = true;
      pause = std::chrono::milliseconds(100);
    } catch (const Error& e) {
      if (following_) spdlog::warn("index: cannot follow the store: {}", e.what());
      following_ = false;
      listening = false;
      std::unique_lock lock(mutex_);
      wake_.wait_for(lock, pause, [&] { return stopping_.load(); });
      pause = std::min(pause * 2, std::chrono::milliseconds(2000));
    }
  }
}

}  // namespace vp::server
