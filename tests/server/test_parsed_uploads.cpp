// An upload is parsed once: the route's mesh is held for this process's worker, which analyzes it
// instead of parsing the stored upload again; without it (a restart, the budget passed) the worker
// parses the upload, as before.
#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "jobs/parsed_uploads.h"
#include "mesh/load_mesh.h"
#include "mesh/procedural.h"
#include "server_fixture.h"
#include "store/content_hash.h"

namespace vp::server::test {
namespace {

std::shared_ptr<const LoadedMesh> loaded(const Mesh& mesh) {
  auto out = std::make_shared<LoadedMesh>();
  out->mesh = mesh;
  out->format = "obj";
  out->input_triangles = mesh.triangles.size();
  return out;
}

TEST(ParsedUploads, HoldsWithinItsBudgetAndGivesEachMeshOnce) {
  const auto cube = loaded(make_cube());
  const auto torus = loaded(make_torus(1.0, 0.35, 24, 12));
  const std::size_t cube_bytes = ParsedUploads::bytes_of(*cube);
  EXPECT_GE(cube_bytes, make_cube().triangles.size() * sizeof(Triangle));
  ParsedUploads held(cube_bytes + ParsedUploads::bytes_of(*torus));
  EXPECT_TRUE(held.put(1, cube));
  EXPECT_FALSE(held.put(1, torus)) << "one mesh per job";
  EXPECT_TRUE(held.put(2, torus));
  EXPECT_EQ(held.held_bytes(), cube_bytes + ParsedUploads::bytes_of(*torus));
  EXPECT_FALSE(held.put(3, cube)) << "past the budget";
  EXPECT_FALSE(held.put(4, nullptr));
  EXPECT_EQ(held.take(1), cube);
  EXPECT_EQ(held.take(1), nullptr) << "taken once";
  EXPECT_EQ(held.take(3), nullptr);
  EXPECT_TRUE(held.put(3, cube)) << "room again once taken";
  EXPECT_EQ(held.take(2), torus);
  EXPECT_EQ(held.take(3), cube);
  EXPECT_EQ(held.held_bytes(), 0u);
}

// Queues a job for the bytes of `obj` as the upload route does (holding `mesh` for it when given)
// and returns the stored model's triangle count once the worker is done.
std::size_t ingested_triangles(ServerFixture& server, const std::string& obj,
                               std::shared_ptr<const LoadedMesh> mesh) {
  const auto bytes = std::as_bytes(std::span(obj.data(), obj.size()));
  const std::string hash = content_hash(bytes);
  const JobRecord job =
      server.store().create_job(model_id_for_hash(hash), "job", hash, "obj", bytes, "", {});
  if (mesh) {
    EXPECT_TRUE(server.parsed_uploads().put(job.id, mesh));
  }
  EXPECT_TRUE(server.workers().submit(job.id));
  server.workers().wait_idle();
  EXPECT_EQ(server.parsed_uploads().held_bytes(), 0u) << "the worker takes what is held";
  const auto model = server.store().find_model(model_id_for_hash(hash));
  EXPECT_TRUE(model.has_value());
  return model ? static_cast<std::size_t>(model->triangles) : 0;
}

TEST(ParsedUploads, TheWorkerAnalyzesTheHeldMeshElseParsesTheUpload) {
  ServerFixture server;
  const Mesh torus = make_torus(1.0, 0.35, 24, 12);
  const std::string obj = obj_text(torus);
  // Held: the worker analyzes that mesh, not the upload's bytes (a cube stands in to tell them
  // apart).
  EXPECT_EQ(ingested_triangles(server, obj, loaded(make_cube())), make_cube().triangles.size());
  // Not held (a restart, the budget passed): the worker parses the upload.
  ServerFixture other;
  EXPECT_EQ(ingested_triangles(other, obj, nullptr), torus.triangles.size());
}

TEST(ParsedUploads, AnUploadThroughTheRouteIsHeldUntilItsJobRuns) {
  ServerFixture server;
  const Mesh torus = make_torus(1.0, 0.35, 24, 12);
  const std::string id = server.ingest(obj_text(torus), "torus.obj");
  EXPECT_EQ(server.parsed_uploads().held_bytes(), 0u);
  const auto model = server.store().find_model(id);
  ASSERT_TRUE(model.has_value());
  EXPECT_EQ(static_cast<std::size_t>(model->triangles), torus.triangles.size());
  // The same content again is the stored model: nothing is held for it.
  const Response again = server.request("POST", "/api/models?name=again.obj", obj_text(torus));
  EXPECT_EQ(again.status, 200) << again.body;
  EXPECT_EQ(server.parsed_uploads().held_bytes(), 0u);
}

}  // namespace
}  // namespace vp::server::test
