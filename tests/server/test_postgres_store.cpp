// The PostgreSQL store against a throwaway cluster: migrations applied once, jobs claimed under
// leases (one worker at a time, taken over after the lease, failed after too many), the change log
// the indexes follow, and a lost server as vp::Error(unavailable) that heals by itself.
#include <gtest/gtest.h>

#include <thread>

#include "common/error.h"
#include "model_pages_check.h"
#include "postgres_cluster.h"
#include "store/postgres_store.h"

namespace vp::server::test {
namespace {

class PostgresStoreTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { cluster_ = new PostgresCluster(); }
  static void TearDownTestSuite() {
    delete cluster_;
    cluster_ = nullptr;
  }
  void SetUp() override {
    if (!cluster_->unavailable().empty()) {
      GTEST_SKIP() << "PostgreSQL cannot be started: " << cluster_->unavailable();
    }
    url_ = cluster_->create_database("store_test");
  }

  static std::span<const std::byte> bytes(const std::string& text) {
    return std::as_bytes(std::span(text.data(), text.size()));
  }

  static PostgresCluster* cluster_;
  std::string url_;
};

PostgresCluster* PostgresStoreTest::cluster_ = nullptr;

TEST_F(PostgresStoreTest, MigratesOnceAndKeepsJobsAcrossOpenings) {
  std::int64_t id = 0;
  {
    PostgresStore store(url_);
    id = store.create_job("m1", "one", "hash1", "obj", bytes("v 0 0 0\n"), "+Y").id;
  }
  PostgresStore again(url_);  // the migrations are not applied twice
  const auto job = again.find_job(id);
  ASSERT_TRUE(job);
  EXPECT_EQ(job->state, JobState::pending);
  EXPECT_EQ(job->up_axis, "+Y");
  const auto upload = again.job_upload(id);
  ASSERT_TRUE(upload);
  EXPECT_EQ(upload->size(), 8u);
  EXPECT_FALSE(again.job_geometry(id));  // an empty geometry is stored as none
  EXPECT_EQ(again.active_job_for_hash("hash1")->id, id);
}

TEST_F(PostgresStoreTest, ModelsAreListedInPagesOldestFirst) {
  PostgresStore store(url_);
  expect_pages_cover_the_models(store, 23);
}

TEST_F(PostgresStoreTest, OneWorkerHoldsAJobUntilItsLeaseRunsOut) {
  PostgresStore store(url_);
  const auto id = store.create_job("m1", "one", "hash1", "obj", bytes("x")).id;
  const auto first = store.claim_job("a", std::chrono::seconds(2), 5);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->id, id);
  EXPECT_EQ(first->state, JobState::running);
  EXPECT_FALSE(store.claim_job("b", std::chrono::seconds(2), 5));  // held by a
  EXPECT_TRUE(store.renew_lease(id, "a", std::chrono::seconds(2)));
  EXPECT_FALSE(store.renew_lease(id, "b", std::chrono::seconds(2)));
  std::this_thread::sleep_for(std::chrono::milliseconds(2300));  // a died: its lease runs out
  const auto taken = store.claim_job("b", std::chrono::seconds(2), 5);
  ASSERT_TRUE(taken);
  EXPECT_EQ(taken->id, id);
  EXPECT_FALSE(store.renew_lease(id, "a", std::chrono::seconds(2)));  // a knows it lost it
  store.mark_job_done(id);
  store.fail_job(id, "late failure of a");  // a done job stays done
  EXPECT_EQ(store.find_job(id)->state, JobState::done);
}

TEST_F(PostgresStoreTest, AJobWhoseWorkersKeepDyingFailsWithTheReason) {
  PostgresStore store(url_);
  const auto id = store.create_job("m1", "one", "hash1", "obj", bytes("x")).id;
  ASSERT_TRUE(store.claim_job("a", std::chrono::seconds(2), 1));
  std::this_thread::sleep_for(std::chrono::milliseconds(2300));
  EXPECT_FALSE(store.claim_job("b", std::chrono::seconds(2), 1));
  const auto job = store.find_job(id);
  EXPECT_EQ(job->state, JobState::failed);
  ASSERT_TRUE(job->error);
  EXPECT_NE(job->error->find("abandoned"), std::string::npos) << *job->error;
  EXPECT_FALSE(store.job_upload(id));  // dropped with the failure
}

TEST_F(PostgresStoreTest, AReleasedJobIsPendingAgain) {
  PostgresStore store(url_);
  const auto id = store.create_job("m1", "one", "hash1", "obj", bytes("x")).id;
  ASSERT_TRUE(store.claim_job("a", std::chrono::seconds(30), 5));
  store.release_job(id, "a");
  const auto again = store.claim_job("b", std::chrono::seconds(30), 5);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->id, id);
}

TEST_F(PostgresStoreTest, AStoppedServerIsUnavailableAndHealsWithoutReopening) {
  PostgresStore store(url_);
  EXPECT_EQ(store.check_health(), 0u);
  const auto id = store.create_job("m1", "one", "hash1", "obj", bytes("x")).id;
  cluster_->stop();
  try {
    store.find_job(id);
    ADD_FAILURE() << "a stopped server answered";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::unavailable) << e.what();
  }
  try {
    store.check_health();
    ADD_FAILURE() << "a stopped server is healthy";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::unavailable);
    EXPECT_NE(std::string(e.what()).find("unavailable"), std::string::npos) << e.what();
  }
  cluster_->start();
  ASSERT_TRUE(cluster_->unavailable().empty()) << cluster_->unavailable();
  ASSERT_TRUE(store.find_job(id));
  EXPECT_EQ(store.check_health(), 0u);
  EXPECT_GT(store.error_counts().io + store.error_counts().busy, 0u);
}

TEST_F(PostgresStoreTest, AfterARestartNoOperationFailsOnAConnectionTheOldServerClosed) {
  PostgresStore store(url_);
  const auto id = store.create_job("m1", "one", "hash1", "obj", bytes("x")).id;
  // Several connections left idle in the pool (operations at once each borrow one).
  std::vector<std::thread> at_once;
  for (int i = 0; i < 4; ++i) at_once.emplace_back([&] { EXPECT_TRUE(store.find_job(id)); });
  for (auto& t : at_once) t.join();
  cluster_->stop();  // nothing asks while it is down: no operation finds the idle ones broken
  cluster_->start();
  ASSERT_TRUE(cluster_->unavailable().empty()) << cluster_->unavailable();
  for (int i = 0; i < 8; ++i) {
    try {
      EXPECT_TRUE(store.find_job(id));
    } catch (const Error& e) {
      ADD_FAILURE() << "operation " << i << " after the restart: " << e.what();
    }
  }
}

}  // namespace
}  // namespace vp::server::test
