// viewpoint-server over real HTTP on loopback and its database file: one server per database, a
// foreign or damaged file refused and left exactly as it was, health that reports a corrupt page,
// no silent empty API key, deletion on a full disk, and a WAL that does not keep the size of the
// largest upload.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include "database_file.h"
#include "mesh/procedural.h"
#include "server_fixture.h"
#include "server_process.h"
#include "store/database.h"
#include "store/database_identity.h"
#include "store/migrations.h"
#include "store/sqlite_store.h"
#include "support/test_paths.h"

namespace vp::server::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Overwrites the b-tree header of `table`'s root page with garbage.
void damage_root_page(const fs::path& path, const std::string& table) {
  const long page_size = std::stol(sqlite_scalar(path, "PRAGMA page_size"));
  const long root = std::stol(
      sqlite_scalar(path, "SELECT rootpage FROM sqlite_master WHERE name = '" + table + "'"));
  ASSERT_GT(root, 1);
  std::fstream file(path, std::ios::binary | std::ios::in | std::ios::out);
  file.seekp((root - 1) * page_size);
  const std::string garbage(16, '\xee');
  file.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
}

TEST(ServerStoreSafety, ASecondServerOnTheSameDatabaseIsRefused) {
  const auto dir = vp::test::temporary_directory("safety-owner");
  const std::string db = (dir / "viewpoint.db").string();
  {
    ServerProcess first(small_server_args(db), (dir / "first.log").string());
    const std::string id = upload_and_wait(first, make_cube(), "cube");
    const ServerExit second = run_server_to_exit(small_server_args(db));
    EXPECT_EQ(second.status, 1) << second.err;
    EXPECT_NE(second.err.find("in use by another viewpoint-server"), std::string::npos)
        << second.err;
    EXPECT_NE(second.err.find("pid " + std::to_string(first.pid())), std::string::npos)
        << second.err;
    // The first one is undisturbed.
    EXPECT_EQ(first.get("/api/models/" + id).status, 200);
    EXPECT_EQ(parse_or_null(first.get("/healthz"))["index_size"], 1);
    EXPECT_EQ(first.stop(), 0);
  }
  // Once the owner is gone, the next server takes over.
  ServerProcess next(small_server_args(db), (dir / "next.log").string());
  EXPECT_EQ(parse_or_null(next.get("/healthz"))["models"], 1);
}

TEST(ServerStoreSafety, AForeignFileIsRefusedAndLeftUntouched) {
  const auto dir = vp::test::temporary_directory("safety-foreign");
  const auto expect_refused = [&](const fs::path& path, const std::string& what) {
    const std::string before = file_bytes(path);
    const ServerExit run = run_server_to_exit(small_server_args(path.string()));
    EXPECT_EQ(run.status, 1) << what << ": " << run.err;
    EXPECT_NE(run.err.find("is not a Viewpoint database"), std::string::npos) << what << run.err;
    EXPECT_EQ(file_bytes(path), before) << what << ": the file changed";
    for (const char* beside : {"-wal", "-shm", "-journal", "-lock", "-reserve"}) {
      EXPECT_FALSE(fs::exists(path.string() + beside)) << what << ": left " << beside;
    }
  };
  // Someone else's database, with tables that do not clash with ours.
  const fs::path shop = dir / "shop.db";
  sqlite_execute(shop,
                 "CREATE TABLE customers (id INTEGER PRIMARY KEY, name TEXT);"
                 "INSERT INTO customers (name) VALUES ('ada');");
  expect_refused(shop, "unrelated schema");
  EXPECT_EQ(sqlite_scalar(shop, "PRAGMA journal_mode"), "delete");
  EXPECT_EQ(sqlite_scalar(shop, "SELECT count(*) FROM sqlite_master"), "1");
  // One whose table names clash with ours.
  const fs::path clash = dir / "clash.db";
  sqlite_execute(clash, "CREATE TABLE models (x TEXT); CREATE TABLE jobs (y TEXT);");
  expect_refused(clash, "clashing schema");
  // Not SQLite at all.
  const fs::path text = dir / "notes.db";
  std::ofstream(text) << "these are my notes, not a database\n";
  expect_refused(text, "text file");
  // A new path and an empty file are initialised; a store of an earlier version is recognised
  // by its tables and gets the application id.
  const fs::path empty = dir / "empty.db";
  std::ofstream(empty).flush();
  {
    ServerProcess server(small_server_args(empty.string()), (dir / "empty.log").string());
    EXPECT_EQ(server.get("/healthz").status, 200);
  }
  EXPECT_EQ(sqlite_scalar(empty, "PRAGMA application_id"), std::to_string(kViewpointApplicationId));
  const fs::path older = dir / "older.db";
  {
    Database db(older.string());
    apply_migrations(db, embedded_migrations().first(2));
  }
  EXPECT_EQ(sqlite_scalar(older, "PRAGMA application_id"), "0");
  {
    ServerProcess server(small_server_args(older.string()), (dir / "older.log").string());
    EXPECT_EQ(server.get("/healthz").status, 200);
  }
  EXPECT_EQ(sqlite_scalar(older, "PRAGMA application_id"), std::to_string(kViewpointApplicationId));
}

TEST(ServerStoreSafety, ACorruptPageFailsHealthAndTheNextStart) {
  const auto dir = vp::test::temporary_directory("safety-corrupt");
  const fs::path db = dir / "viewpoint.db";
  const std::string log = (dir / "server.log").string();
  std::string id;
  {
    ServerProcess server(small_server_args(db.string()), log);
    id = upload_and_wait(server, make_torus(1.0, 0.3, 16, 8), "torus");
    EXPECT_EQ(server.stop(), 0);  // checkpoints: every page is in the main file
  }
  {
    ServerProcess server(small_server_args(db.string()), log);
    EXPECT_EQ(server.get("/api/models/" + id + "/thumbnail.png").status, 200);
    EXPECT_EQ(parse_or_null(server.get("/healthz"))["status"], "ok");
    // A page goes bad under the running server; a write from elsewhere makes the server's
    // connections drop the copies they cache, as any later write would.
    damage_root_page(db, "thumbnails");  // read from the file on every request
    sqlite_execute(
        db, "UPDATE jobs SET progress = progress + 1; UPDATE jobs SET progress = progress - 1;");
    EXPECT_EQ(server.get("/api/models/" + id + "/thumbnail.png").status, 500);
    const auto health = server.get("/healthz");
    EXPECT_EQ(health.status, 503) << health.body;
    EXPECT_NE(parse_or_null(health)["error"]["message"].get<std::string>().find("malformed"),
              std::string::npos)
        << health.body;
    EXPECT_TRUE(health.headers.count("retry-after"));
    const std::string metrics = server.get("/metrics").body;
    EXPECT_EQ(metrics.find("viewpoint_store_errors_total{kind=\"corrupt\"} 0"), std::string::npos)
        << metrics;
    EXPECT_NE(metrics.find("viewpoint_store_errors_total{kind=\"corrupt\"}"), std::string::npos);
  }
  // The next start runs PRAGMA quick_check and refuses, with the reason.
  const ServerExit restart = run_server_to_exit(small_server_args(db.string()));
  EXPECT_EQ(restart.status, 1) << restart.err;
  EXPECT_NE(restart.err.find("quick_check"), std::string::npos) << restart.err;
}

// The health message once the background check of `store` has finished ("" if healthy), waiting
// for it at most a minute.
std::string health_after_background_check(SqliteStore& store) {
  EXPECT_TRUE(store.background_checks_pending()) << "not started yet";
  store.start_background_checks();
  for (int i = 0; i < 1200 && store.background_checks_pending(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_FALSE(store.background_checks_pending()) << "finished within a minute";
  try {
    store.check_health();
    return "";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::unavailable);
    return e.what();
  }
}

TEST(ServerStoreSafety, ALargeStoreIsCheckedWholeOnceStarted) {
  const auto dir = vp::test::temporary_directory("safety-large");
  const fs::path db = dir / "viewpoint.db";
  {
    ServerProcess server(small_server_args(db.string()), (dir / "server.log").string());
    upload_and_wait(server, make_torus(1.0, 0.3, 16, 8), "torus");
    EXPECT_EQ(server.stop(), 0);
  }
  {  // Small: checked whole before it opens, nothing pending.
    SqliteStore store(db.string());
    EXPECT_FALSE(store.background_checks_pending());
  }
  {  // Intact, opened as a large store (every file above the limit): checked, and healthy.
    SqliteStore store(db.string(), 0);
    EXPECT_EQ(health_after_background_check(store), "");
  }
  damage_root_page(db, "thumbnails");  // a table the start does not read
  // Small enough to be checked whole first: refused.
  try {
    SqliteStore refused(db.string());
    ADD_FAILURE() << "a damaged store was opened";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("quick_check"), std::string::npos) << e.what();
  }
  // As a large store: it opens and answers, then the background check finds the damage.
  SqliteStore store(db.string(), 0);
  EXPECT_EQ(store.model_count(), 1u);
  const std::string health = health_after_background_check(store);
  EXPECT_NE(health.find("quick_check"), std::string::npos) << health;
}

TEST(ServerStoreSafety, AnEmptyApiKeyIsRefusedAtStart) {
  const auto dir = vp::test::temporary_directory("safety-key");
  const std::string db = (dir / "viewpoint.db").string();
  auto args = small_server_args(db);
  args.insert(args.end(), {"--api-key", ""});
  const ServerExit flag = run_server_to_exit(args);
  EXPECT_EQ(flag.status, 2) << flag.err;
  EXPECT_NE(flag.err.find("--api-key"), std::string::npos) << flag.err;
  Launch empty_variable;
  empty_variable.environment = {"VIEWPOINT_API_KEY="};
  const ServerExit variable = run_server_to_exit(small_server_args(db), empty_variable);
  EXPECT_EQ(variable.status, 2) << variable.err;
  EXPECT_NE(variable.err.find("empty"), std::string::npos) << variable.err;
  EXPECT_FALSE(fs::exists(db)) << "a refused start created the database";
}

/// The server runs in its own mount namespace on a small tmpfs at `dir` (gone when it exits), or
/// nullopt when this machine cannot do that.
std::optional<Launch> on_small_tmpfs(const fs::path& dir, const std::string& size) {
  const std::string script =
      "mount -t tmpfs -o size=" + size + " viewpoint-full \"$0\" && exec \"$@\"";
  const std::string probe = "unshare --mount --propagation private sh -c '" +
                            std::string("mount -t tmpfs -o size=1m probe \"$0\"") + "' " +
                            dir.string() + " >/dev/null 2>&1";
  if (std::system(probe.c_str()) != 0) return std::nullopt;
  Launch launch;
  launch.prefix = {"unshare", "--mount", "--propagation", "private",
                   "sh",      "-c",      script,          dir.string()};
  return launch;
}

TEST(ServerStoreSafety, DeletionWorksWhenTheDiskIsFull) {
  const auto dir = vp::test::temporary_directory("safety-full");
  const fs::path disk = dir / "disk";
  fs::create_directories(disk);
  const auto launch = on_small_tmpfs(disk, "12m");
  if (!launch) GTEST_SKIP() << "cannot mount a small tmpfs here (needs unshare and mount)";
  ServerProcess server(small_server_args((disk / "viewpoint.db").string()),
                       (dir / "server.log").string(), *launch);
  // Distinct tori of 16k triangles (about 0.6 MB of OBJ each) until the disk is full.
  std::vector<std::string> stored;
  bool full = false;
  for (int i = 0; i < 60 && !full; ++i) {
    const auto reply = server.post("/api/models?name=t" + std::to_string(i),
                                   obj_text(make_torus(1.0, 0.2 + 0.005 * i, 128, 64)));
    if (reply.status == 503) {
      full = true;
      break;
    }
    ASSERT_EQ(reply.status, 202) << reply.body;
    const json state = wait_for_job(server, parse_or_null(reply)["job"]);
    if (state["state"] == "done") {
      stored.push_back(state["model"]);
    } else {
      EXPECT_NE(state.value("error", "").find("full"), std::string::npos) << state.dump();
      full = true;
    }
  }
  ASSERT_TRUE(full) << "60 uploads did not fill a 12 MiB disk";
  ASSERT_FALSE(stored.empty());
  std::printf("disk full after %zu models\n", stored.size());
  // Space can be freed through the API: the deletion answers and the model is gone.
  const auto deleted = server.del("/api/models/" + stored.back());
  EXPECT_EQ(deleted.status, 200) << deleted.body;
  EXPECT_EQ(server.get("/api/models/" + stored.back()).status, 404);
  for (std::size_t i = 0; i + 1 < stored.size(); ++i) {
    EXPECT_EQ(server.get("/api/models/" + stored[i]).status, 200) << stored[i];
  }
  // A full disk is not a damaged store.
  EXPECT_EQ(server.get("/healthz").status, 200);
  EXPECT_EQ(server.get("/metrics").body.find("viewpoint_store_errors_total{kind=\"full\"} 0"),
            std::string::npos);
}

TEST(ServerStoreSafety, TheWalDoesNotKeepTheSizeOfALargeUpload) {
  const auto dir = vp::test::temporary_directory("safety-wal");
  const fs::path db = dir / "viewpoint.db";
  auto args = small_server_args(db.string());
  args.insert(args.end(), {"--viewpoints", "12", "--resolution", "64x48"});
  ServerProcess server(args, (dir / "server.log").string());
  const std::string big = obj_text(make_box(1, 1, 1, 160));  // 307 200 triangles, ~13 MB of OBJ
  ASSERT_GT(big.size(), 8u << 20);
  const auto reply = server.post("/api/models?name=big", big);
  ASSERT_EQ(reply.status, 202) << reply.body;
  EXPECT_EQ(wait_for_job(server, parse_or_null(reply)["job"])["state"], "done");
  const fs::path wal = db.string() + "-wal";
  const auto wal_size = fs::exists(wal) ? fs::file_size(wal) : 0;
  std::printf("upload %zu bytes; WAL %ju bytes after ingestion\n", big.size(),
              static_cast<std::uintmax_t>(wal_size));
  EXPECT_LE(wal_size, 4u << 20);
}

}  // namespace
}  // namespace vp::server::test
