// Prefilter recall on real shapes (issue 11, item 5): the real server, at its default search budget
// and descriptor, ingests the furniture set, the classic meshes and rotated and remeshed copies of
// some of them (small channel settings: 162 viewpoints, 160x120), and every model's
// /similar?k=10 is compared with its exhaustive=true answer. Recall@10 must be at least 0.98.
// Skipped without ../shared/data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mesh/load_mesh.h"
#include "mesh/subdivide.h"
#include "server_fixture.h"
#include "server_process.h"
#include "support/test_paths.h"

namespace vp::server::test {
namespace {

// R_z(a) R_y(b) R_x(c): an arbitrary pose, off the thesis grid.
Mesh rotated(Mesh mesh, double a, double b, double c) {
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b),
               cc = std::cos(c), sc = std::sin(c);
  const double r[3][3] = {{ca * cb, ca * sb * sc - sa * cc, ca * sb * cc + sa * sc},
                          {sa * cb, sa * sb * sc + ca * cc, sa * sb * cc - ca * sc},
                          {-sb, cb * sc, cb * cc}};
  for (Vec3& v : mesh.vertices) {
    v = {r[0][0] * v.x + r[0][1] * v.y + r[0][2] * v.z,
         r[1][0] * v.x + r[1][1] * v.y + r[1][2] * v.z,
         r[2][0] * v.x + r[2][1] * v.y + r[2][2] * v.z};
  }
  return mesh;
}

std::vector<std::string> top_ids(const ServerProcess& server, const std::string& target) {
  const auto reply = server.get(target);
  EXPECT_EQ(reply.status, 200) << target << ": " << reply.body;
  std::vector<std::string> ids;
  for (const auto& match : parse_or_null(reply)) ids.push_back(match.value("id", ""));
  return ids;
}

TEST(RealRecall, SimilarFindsTheExhaustiveTopTenOnRealMeshes) {
  VP_SHARED_DATA_OR_SKIP(furniture, "furniture");
  VP_SHARED_DATA_OR_SKIP(classic, "classic");
  // name -> mesh: every furniture model, the classic meshes up to 40k triangles, and rotated
  // (every classic) and remeshed (those under 10k triangles, 4x the triangles) copies.
  std::map<std::string, Mesh> meshes;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(furniture)) {
    if (entry.path().extension() == ".obj") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& path : files) {
    meshes["f-" + path.parent_path().filename().string() + "-" + path.stem().string()] =
        load_mesh_file(path).mesh;
  }
  files.clear();
  for (const auto& entry : std::filesystem::directory_iterator(classic)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".obj" || ext == ".off" || ext == ".ply" || ext == ".stl")
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  int copy = 0;
  for (const auto& path : files) {
    Mesh mesh = load_mesh_file(path).mesh;
    if (mesh.triangles.size() > 40000) continue;
    const std::string name = "c-" + path.stem().string();
    ++copy;
    meshes[name + "-rotated"] = rotated(mesh, 0.3 * copy, 0.7 + 0.11 * copy, 1.9 - 0.13 * copy);
    if (mesh.triangles.size() < 10000) meshes[name + "-remeshed"] = subdivide_midpoint(mesh);
    meshes[name] = std::move(mesh);
  }
  ASSERT_GE(meshes.size(), 120u);

  const auto dir = vp::test::temporary_directory("real-recall");
  auto args = small_server_args((dir / "db").string());
  args.insert(args.end(), {"--workers", "2", "--queue-capacity", "1000"});
  ServerProcess server(args, (dir / "server.log").string());
  std::vector<long> jobs;
  for (const auto& [name, mesh] : meshes) {
    const auto reply = server.post("/api/models?name=" + name, obj_text(mesh));
    ASSERT_TRUE(reply.status == 202 || reply.status == 200) << name << ": " << reply.body;
    const auto accepted = parse_or_null(reply);
    if (accepted.contains("job") && accepted["job"].is_number()) jobs.push_back(accepted["job"]);
  }
  for (long job : jobs) ASSERT_EQ(wait_for_job(server, job)["state"], "done") << job;

  std::vector<std::string> ids;
  for (const auto& model : parse_or_null(server.get("/api/models"))) {
    ids.push_back(model.value("id", ""));
  }
  ASSERT_EQ(ids.size(), jobs.size());  // (identical files are stored once)
  double recall = 0;
  for (const std::string& id : ids) {
    const auto found = top_ids(server, "/api/models/" + id + "/similar?k=10");
    const auto truth = top_ids(server, "/api/models/" + id + "/similar?k=10&exhaustive=true");
    ASSERT_EQ(truth.size(), 10u);
    std::size_t hits = 0;
    for (const auto& t : truth) hits += std::count(found.begin(), found.end(), t);
    recall += static_cast<double>(hits) / 10.0;
  }
  recall /= static_cast<double>(ids.size());
  std::printf("recall@10 of /similar against exhaustive=true on %zu real models: %.4f\n",
              ids.size(), recall);
  EXPECT_GE(recall, 0.98);
}

}  // namespace
}  // namespace vp::server::test
