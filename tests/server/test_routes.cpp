// Handlers through the router, without sockets, on :memory: databases with real (small) ingestion.
#include <gtest/gtest.h>
#include <algorithm>
#include <cstring>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "index/prepare_index.h"
#include "mesh/load_mesh.h"
#include "mesh/procedural.h"
#include "model_pages_check.h"
#include "render/png.h"
#include "routes/router.h"
#include "server_fixture.h"
#include "sphere/viewpoint_sphere.h"
#include "store/database.h"
#include "support/test_paths.h"

namespace vp::server::test {
namespace {

using nlohmann::json;

Mesh rotated_about_z(Mesh mesh, double radians) {
  for (Vec3& v : mesh.vertices) {
    v = {std::cos(radians) * v.x - std::sin(radians) * v.y,
         std::sin(radians) * v.x + std::cos(radians) * v.y, v.z};
  }
  return mesh;
}

json body(const Response& response) {
  return json::parse(response.body);
}

std::string error_code(const Response& response) {
  return body(response)["error"]["code"].get<std::string>();
}

bool has_header(const Response& response, const std::string& name) {
  for (const auto& [key, value] : response.headers) {
    if (key == name) return true;
  }
  return false;
}

TEST(Routes, UploadIngestQueryDelete) {
  ServerFixture server;
  const std::string torus = obj_text(make_torus(1.0, 0.35, 24, 12));
  const std::string id = server.ingest(torus, "torus.obj");

  const json model = body(server.request("GET", "/api/models/" + id));
  EXPECT_EQ(model["name"], "torus.obj");
  EXPECT_EQ(model["format"], "obj");
  EXPECT_EQ(model["mesh"]["triangles"], 24 * 12 * 2);
  EXPECT_EQ(model["settings"]["viewpoints"], 162);
  EXPECT_GT(model["channel"]["I_VO"].get<double>(), 0);

  // The model is its own nearest neighbour, at distance 0.
  const json similar = body(server.request("GET", "/api/models/" + id + "/similar?k=5"));
  ASSERT_EQ(similar.size(), 1u);
  EXPECT_EQ(similar[0]["id"], id);
  EXPECT_EQ(similar[0]["d"], 0.0);
  EXPECT_EQ(similar[0]["name"], "torus.obj");

  // Every artifact is there and consistent with the mesh.
  const json descriptor = body(server.request("GET", "/api/models/" + id + "/descriptor"));
  EXPECT_EQ(descriptor["vmi"].size(), 162u);
  EXPECT_EQ(descriptor["saliency"].size(), 162u);
  EXPECT_EQ(descriptor["positions"].size(), 162u);
  EXPECT_FALSE(descriptor["features"].empty());
  const json views = body(server.request("GET", "/api/models/" + id + "/views"));
  ASSERT_FALSE(views["views"].empty());
  for (std::size_t i = 1; i < views["views"].size(); ++i) {  // merging only lowers I(v^,O)
    EXPECT_LE(views["views"][i]["vmi_merged"].get<double>(),
              views["views"][i - 1]["vmi_merged"].get<double>() + 1e-12);
  }
  // Tours step between sphere neighbours, never revisit a viewpoint; the guided one starts at the
  // best view.
  const ViewpointSphere sphere = make_viewpoint_sphere(level_for_viewpoint_count(162));
  ASSERT_TRUE(views.contains("tours"));
  for (const char* kind : {"guided", "exploratory"}) {
    const auto path = views["tours"][kind].get<std::vector<std::uint32_t>>();
    ASSERT_FALSE(path.empty()) << kind;
    EXPECT_EQ(std::set<std::uint32_t>(path.begin(), path.end()).size(), path.size()) << kind;
    for (std::size_t k = 1; k < path.size(); ++k) {
      ASSERT_LT(path[k], sphere.size());
      const auto& around = sphere.neighbours[path[k - 1]];
      EXPECT_NE(std::find(around.begin(), around.end(), path[k]), around.end())
          << kind << " step " << k;
    }
  }
  EXPECT_EQ(views["tours"]["guided"][0], views["views"][0]["viewpoint"]);
  // Unstability U(v) (3.10): one mean of divergences per viewpoint, so none negative.
  ASSERT_EQ(descriptor["unstability"].size(), 162u);
  for (const auto& value : descriptor["unstability"]) EXPECT_GE(value.get<double>(), 0.0);
  const Response thumbnail = server.request("GET", "/api/models/" + id + "/thumbnail.png");
  EXPECT_EQ(thumbnail.content_type, "image/png");
  EXPECT_EQ(thumbnail.body.substr(1, 3), "PNG");
  const json saliency = body(server.request("GET", "/api/models/" + id + "/saliency"));
  EXPECT_EQ(saliency["values"].size(), model["mesh"]["vertices"].get<std::size_t>());
  const json ao = body(server.request("GET", "/api/models/" + id + "/ao"));
  for (const auto& value : ao["values"]) {
    EXPECT_GE(value.get<double>(), 0.0);
    EXPECT_LE(value.get<double>(), 1.0);
  }
  // PMI I(o,V) at the vertices: a KL divergence per polygon, area-averaged, so never negative;
  // a torus seen from around is not seen the same from everywhere, so the values differ.
  const auto pmi = ao["pmi"].get<std::vector<double>>();
  ASSERT_EQ(pmi.size(), model["mesh"]["vertices"].get<std::size_t>());
  for (const double value : pmi) EXPECT_GE(value, 0.0);
  EXPECT_GT(*std::max_element(pmi.begin(), pmi.end()), *std::min_element(pmi.begin(), pmi.end()));
  EXPECT_EQ(server.request("GET", "/api/models/" + id + "/mesh").body, torus);
  EXPECT_EQ(body(server.request("GET", "/api/models")).size(), 1u);

  EXPECT_EQ(server.request("DELETE", "/api/models/" + id).status, 200);
  EXPECT_EQ(server.request("GET", "/api/models/" + id).status, 404);
  EXPECT_EQ(server.request("DELETE", "/api/models/" + id).status, 404);
  EXPECT_EQ(server.index().size(), 0u);
  EXPECT_TRUE(body(server.request("GET", "/api/models")).empty());
}

TEST(Routes, GeometryIsTheMeshTheServerAnalysed) {
  ServerFixture server;
  // A triangle soup: every face lists its own corners (the loader welds them) plus one degenerate
  // face (the loader drops it), so the file's numbering is not the analysed one.
  const Mesh cube = make_cube();
  std::string soup;
  for (const auto& t : cube.triangles) {
    for (const auto i : t) {
      const Vec3& v = cube.vertices[i];
      soup +=
          "v " + std::to_string(v.x) + " " + std::to_string(v.y) + " " + std::to_string(v.z) + "\n";
    }
  }
  soup += "v 0 0 0\nv 0 0 0\nv 1 1 1\n";
  for (std::size_t f = 0; f <= cube.triangles.size(); ++f) {
    soup += "f " + std::to_string(3 * f + 1) + " " + std::to_string(3 * f + 2) + " " +
            std::to_string(3 * f + 3) + "\n";
  }
  const std::string id = server.ingest(soup, "soup.obj");
  const json model = body(server.request("GET", "/api/models/" + id));
  EXPECT_EQ(model["mesh"]["degenerate_dropped"], 1);

  const Response reply = server.request("GET", "/api/models/" + id + "/geometry");
  ASSERT_EQ(reply.status, 200) << reply.body;
  const std::vector<std::byte> bytes(
      reinterpret_cast<const std::byte*>(reply.body.data()),
      reinterpret_cast<const std::byte*>(reply.body.data()) + reply.body.size());
  const Mesh geometry = load_mesh_memory(bytes, "ply").mesh;
  EXPECT_EQ(geometry.vertices.size(), model["mesh"]["vertices"].get<std::size_t>());
  EXPECT_EQ(geometry.triangles.size(), model["mesh"]["triangles"].get<std::size_t>());
  EXPECT_LT(geometry.vertices.size(), 3 * cube.triangles.size());  // welded
  EXPECT_EQ(geometry.triangles.size(), cube.triangles.size());
  // Vertex for vertex and face for face what the loader made of the upload (PLY keeps floats).
  const std::vector<std::byte> original(
      reinterpret_cast<const std::byte*>(soup.data()),
      reinterpret_cast<const std::byte*>(soup.data()) + soup.size());
  const Mesh analysed = load_mesh_memory(original, "obj").mesh;
  ASSERT_EQ(geometry.vertices.size(), analysed.vertices.size());
  for (std::size_t v = 0; v < analysed.vertices.size(); ++v) {
    EXPECT_EQ(geometry.vertices[v].x, static_cast<float>(analysed.vertices[v].x));
    EXPECT_EQ(geometry.vertices[v].y, static_cast<float>(analysed.vertices[v].y));
    EXPECT_EQ(geometry.vertices[v].z, static_cast<float>(analysed.vertices[v].z));
  }
  EXPECT_EQ(geometry.triangles, analysed.triangles);
  // The per-vertex values index these vertices.
  const json saliency = body(server.request("GET", "/api/models/" + id + "/saliency"));
  EXPECT_EQ(saliency["values"].size(), geometry.vertices.size());
  EXPECT_EQ(server.request("GET", "/api/models/0123456789abcdef/geometry").status, 404);
}
TEST(Routes, RankingIsRotationInvariantAndExhaustiveAgrees) {
  ServerFixture server;
  const Mesh torus = make_torus(1.0, 0.35, 24, 12);
  const std::string a = server.ingest(obj_text(torus), "torus");
  const std::string b = server.ingest(obj_text(rotated_about_z(torus, 0.7)), "torus-rotated");
  const std::string c = server.ingest(obj_text(make_cylinder(0.5, 2.0, 24)), "cylinder");
  const std::string d = server.ingest(obj_text(make_box(1.0, 0.5, 0.25, 2)), "box");
  const json ranked = body(server.request("GET", "/api/models/" + a + "/similar?k=4"));
  ASSERT_EQ(ranked.size(), 4u);
  EXPECT_EQ(ranked[0]["id"], a);
  EXPECT_EQ(ranked[1]["id"], b);  // a rotated copy is nearer than any other shape
  for (std::size_t i = 1; i < ranked.size(); ++i) {
    EXPECT_LE(ranked[i - 1]["d"].get<double>(), ranked[i]["d"].get<double>());
  }
  EXPECT_EQ(body(server.request("GET", "/api/models/" + a + "/similar?k=4&exhaustive=true")),
            ranked);
  EXPECT_EQ(body(server.request("GET", "/api/models/" + a + "/similar?k=2")).size(), 2u);
  // A query by mesh finds the stored copy first, at distance 0.
  const json query = body(server.request("POST", "/api/query?k=2", obj_text(torus)));
  EXPECT_EQ(query[0]["id"], a);
  EXPECT_NEAR(query[0]["d"].get<double>(), 0.0, 1e-4);

  // Reports: symmetric, zero diagonal, the rotated copy nearest to the torus.
  const json report = body(
      server.request("GET", "/api/reports/dissimilarity?ids=" + a + "," + b + "," + c + "," + d));
  ASSERT_EQ(report["models"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(report["d"][i][i].get<double>(), 0.0);
    for (std::size_t j = 0; j < 4; ++j) EXPECT_EQ(report["d"][i][j], report["d"][j][i]);
  }
  EXPECT_LT(report["d"][0][1].get<double>(), report["d"][0][2].get<double>());
  const Response csv =
      server.request("GET", "/api/reports/dissimilarity?ids=" + a + "," + b + "&format=csv");
  EXPECT_EQ(csv.content_type, "text/csv; charset=utf-8");
  EXPECT_EQ(std::count(csv.body.begin(), csv.body.end(), '\n'), 3);  // header + one row per model
  const Response svg =
      server.request("GET", "/api/reports/dissimilarity?ids=" + a + "," + b + "&format=svg");
  EXPECT_EQ(svg.content_type, "image/svg+xml");
  EXPECT_NE(svg.body.find("<svg"), std::string::npos);
  EXPECT_NE(svg.body.find("torus-rotated"), std::string::npos);
  const Response png =
      server.request("GET", "/api/reports/dissimilarity?ids=" + a + "," + b + "&format=png");
  EXPECT_EQ(png.body.substr(1, 3), "PNG");
  // Labelled: the model names and the title are dark text, which no colour of the map is.
  const Image map =
      decode_png({reinterpret_cast<const std::uint8_t*>(png.body.data()), png.body.size()});
  std::size_t dark = 0;
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const Rgb8 pixel = map.at(x, y);
      dark += pixel[0] < 100 && pixel[1] < 100 && pixel[2] < 100;
    }
  }
  EXPECT_GT(dark, 200u);
  const Response html =
      server.request("GET", "/api/reports/dissimilarity?ids=" + a + "," + b + "&format=html");
  EXPECT_NE(html.body.find("data:image/png;base64,"), std::string::npos);  // thumbnails embedded
  EXPECT_EQ(body(server.request("GET", "/api/reports/dissimilarity?ids=all"))["models"].size(), 4u);
}

/// An ASCII STL of the mesh (a format whose convention is +Z up).
std::string stl_text(const Mesh& mesh) {
  std::ostringstream out;
  out << "solid m\n";
  for (const auto& t : mesh.triangles) {
    out << "facet normal 0 0 0\nouter loop\n";
    for (const auto i : t) {
      const Vec3& p = mesh.vertices[i];
      out << "vertex " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    }
    out << "endloop\nendfacet\n";
  }
  out << "endsolid m\n";
  return out.str();
}

TEST(Routes, UpAxisComesFromTheUploadTheServerOrTheFormat) {
  ServerFixture server;
  const Mesh torus = make_torus(1.0, 0.35, 16, 8);
  EXPECT_EQ(
      body(server.request("GET", "/api/models/" + server.ingest(obj_text(torus), "t.obj")))["up"],
      "+Y");
  EXPECT_EQ(
      body(server.request("GET", "/api/models/" + server.ingest(stl_text(torus), "t.stl")))["up"],
      "+Z");
  // ?up= wins; an unencoded "+" arrives as a space and still counts.
  const std::string cylinder = obj_text(make_cylinder(0.5, 2.0, 12));
  EXPECT_EQ(
      body(server.request("GET", "/api/models/" + server.ingest(cylinder, "c.obj&up=-X")))["up"],
      "-X");
  const std::string box = obj_text(make_box(1.0, 0.5, 0.25, 1));
  EXPECT_EQ(body(server.request("GET", "/api/models/" + server.ingest(box, "b.obj&up=+Z")))["up"],
            "+Z");
  const Response bad = server.request("POST", "/api/models?name=x&up=up", obj_text(make_cube()));
  EXPECT_EQ(bad.status, 400);
  EXPECT_NE(body(bad)["error"]["message"].get<std::string>().find("+X, -X, +Y, -Y, +Z or -Z"),
            std::string::npos);
  EXPECT_EQ(body(server.request("GET", "/api/models")).size(), 4u)
      << "the bad upload stored nothing";

  // The server's --up-axis is the default for uploads without ?up=.
  ServiceSettings settings = small_settings();
  settings.ingest.up_axis = UpAxis::minus_y;
  ServerFixture other(settings);
  EXPECT_EQ(
      body(other.request("GET", "/api/models/" + other.ingest(stl_text(torus), "t.stl")))["up"],
      "-Y");
}

TEST(Routes, PatchChangesTheUpAxisAndTheThumbnailButNeverTheDescriptor) {
  ServerFixture server;
  const Mesh pole = make_box(0.1, 1.0, 0.1, 1);  // tall along Y
  const std::string id = server.ingest(obj_text(pole), "pole.obj");
  const std::string other = server.ingest(obj_text(make_torus(1.0, 0.35, 16, 8)), "torus.obj");
  const Response first = server.request("GET", "/api/models/" + id + "/thumbnail.png");
  const json descriptor = body(server.request("GET", "/api/models/" + id + "/descriptor"));
  const json similar = body(server.request("GET", "/api/models/" + id + "/similar?k=2"));
  std::string etag;
  for (const auto& [key, value] : first.headers) {
    if (key == "ETag") etag = value;
  }
  ASSERT_FALSE(etag.empty());
  EXPECT_EQ(
      server.request("GET", "/api/models/" + id + "/thumbnail.png", "", {{"if-none-match", etag}})
          .status,
      304);

  const Response changed = server.request("PATCH", "/api/models/" + id, R"({"up":"+Z"})");
  ASSERT_EQ(changed.status, 200) << changed.body;
  EXPECT_EQ(body(changed)["up"], "+Z");
  EXPECT_EQ(body(changed)["id"], id);
  ASSERT_TRUE(body(changed)["thumbnail_job"].is_number());
  server.workers().wait_idle();
  const json job = body(server.request(
      "GET", "/api/jobs/" + std::to_string(body(changed)["thumbnail_job"].get<long>())));
  EXPECT_EQ(job["state"], "done") << job.dump();
  EXPECT_EQ(body(server.request("GET", "/api/models/" + id))["up"], "+Z");
  // The picture is drawn again (the old ETag no longer matches), the numbers are not.
  const Response second =
      server.request("GET", "/api/models/" + id + "/thumbnail.png", "", {{"if-none-match", etag}});
  EXPECT_EQ(second.status, 200);
  EXPECT_NE(second.body, first.body);
  const Image before =
      decode_png({reinterpret_cast<const std::uint8_t*>(first.body.data()), first.body.size()});
  const Image after =
      decode_png({reinterpret_cast<const std::uint8_t*>(second.body.data()), second.body.size()});
  EXPECT_EQ(before.width, after.width);
  EXPECT_EQ(body(server.request("GET", "/api/models/" + id + "/descriptor")), descriptor);
  EXPECT_EQ(body(server.request("GET", "/api/models/" + id + "/similar?k=2")), similar);
  // The same axis again: nothing to draw.
  EXPECT_TRUE(body(server.request("PATCH", "/api/models/" + id, R"({"up":"+Z"})"))["thumbnail_job"]
                  .is_null());
  // A new name.
  const Response renamed = server.request("PATCH", "/api/models/" + id, R"({"name":"a pole"})");
  EXPECT_EQ(body(renamed)["name"], "a pole");
  EXPECT_EQ(body(server.request("GET", "/api/models/" + id))["name"], "a pole");

  // Refusals change nothing.
  for (const char* bad :
       {"", "[]", "{}", R"({"up":"sideways"})", R"({"up":3})", R"({"colour":"red"})",
        R"({"name":""})", R"({"up":"+X","name":""})", "{not json"}) {
    const Response refused = server.request("PATCH", "/api/models/" + id, bad);
    EXPECT_EQ(refused.status, 400) << bad;
    EXPECT_EQ(error_code(refused), "invalid_argument") << bad;
  }
  EXPECT_EQ(body(server.request("GET", "/api/models/" + id))["up"], "+Z");
  EXPECT_EQ(server.request("PATCH", "/api/models/0000000000000000", R"({"up":"+Y"})").status, 404);
  EXPECT_EQ(body(server.request("GET", "/api/models/" + other))["up"], "+Y");
}

TEST(Routes, CompareShowsTheMatchTurnedOntoTheQueryWithTheSearchsRotation) {
  ServerFixture server;
  const Mesh torus = make_torus(1.0, 0.35, 24, 12);
  const std::string a = server.ingest(obj_text(torus), "torus");
  const std::string b =
      server.ingest(obj_text(rotated_about_z(make_box(1.0, 0.5, 0.25, 2), 0.6)), "box");
  const json similar = body(server.request("GET", "/api/models/" + a + "/similar?k=2"));
  ASSERT_EQ(similar.size(), 2u);
  const json match = similar[1];
  ASSERT_EQ(match["id"], b);
  ASSERT_EQ(match["rotation"].size(), 9u);
  // The rotation is a rotation: R R^T = I.
  const auto r = match["rotation"].get<std::vector<double>>();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double dot_ij = 0;
      for (int k = 0; k < 3; ++k) dot_ij += r[3 * i + k] * r[3 * j + k];
      EXPECT_NEAR(dot_ij, i == j ? 1.0 : 0.0, 1e-9);
    }
  }
  const json query_results = body(server.request("POST", "/api/query?k=2", obj_text(torus)));
  EXPECT_EQ(query_results[1]["rotation"], match["rotation"]);

  const Response answer = server.request("GET", "/api/models/" + a + "/compare/" + b);
  ASSERT_EQ(answer.status, 200) << answer.body;
  const json comparison = body(answer);
  EXPECT_EQ(comparison["rotation"], match["rotation"]);
  EXPECT_DOUBLE_EQ(comparison["d"].get<double>(), match["d"].get<double>());
  EXPECT_DOUBLE_EQ(comparison["d_vmi"].get<double>(), match["d_vmi"].get<double>());
  EXPECT_EQ(comparison["query"]["name"], "torus");
  EXPECT_EQ(comparison["match"]["name"], "box");
  EXPECT_EQ(comparison["viewpoints"].size(), 162u);
  ASSERT_TRUE(comparison["spheres"].contains("vmi"));
  ASSERT_TRUE(comparison["spheres"].contains("saliency"));
  for (const auto& [name, spheres] : comparison["spheres"].items()) {
    for (const char* key : {"query", "match_aligned", "difference"}) {
      EXPECT_EQ(spheres[key].size(), 162u) << name << " " << key;
    }
    for (std::size_t v = 0; v < 162; ++v) {
      EXPECT_NEAR(spheres["difference"][v].get<double>(),
                  spheres["query"][v].get<double>() - spheres["match_aligned"][v].get<double>(),
                  1e-9);
    }
  }
  // The VMI spheres were registered by this rotation: the difference's norm is D_VMI, up to the
  // samples' interpolation (registration compares the spheres' harmonic expansions).
  double squared = 0;
  for (const auto& d : comparison["spheres"]["vmi"]["difference"])
    squared += d.get<double>() * d.get<double>();
  EXPECT_NEAR(std::sqrt(squared), comparison["d_vmi"].get<double>(),
              0.25 * comparison["d_vmi"].get<double>());
  EXPECT_DOUBLE_EQ(comparison["spheres"]["vmi"]["d"].get<double>(), match["d_vmi"].get<double>());
  // A model against itself: no turn, no difference.
  const json self = body(server.request("GET", "/api/models/" + a + "/compare/" + a));
  EXPECT_EQ(self["d"], 0.0);
  for (std::size_t v = 0; v < 162; ++v) {
    EXPECT_NEAR(self["spheres"]["vmi"]["match_aligned"][v].get<double>(),
                self["spheres"]["vmi"]["query"][v].get<double>(), 1e-6);
  }
  EXPECT_EQ(server.request("GET", "/api/models/" + a + "/compare/0000000000000000").status, 404);
  EXPECT_EQ(server.request("GET", "/api/models/nonsense/compare/" + a).status, 404);
}

TEST(Routes, ModelsStoredWithoutToursUnstabilityOrPmiStillAnswer) {
  const auto path = (vp::test::temporary_directory("routes") / "older.db").string();
  ServerFixture server(small_settings(), path);
  const std::string id = server.ingest(obj_text(make_torus(1.0, 0.35, 16, 8)), "torus.obj");
  {
    // What a model stored before migration 002 has: none of its rows.
    Database other(path);
    other.execute("DELETE FROM tours; DELETE FROM viewpoint_values;");
    other.execute("DELETE FROM vertex_values WHERE kind = 'pmi'");
  }
  const json views = body(server.request("GET", "/api/models/" + id + "/views"));
  EXPECT_FALSE(views["views"].empty());
  EXPECT_FALSE(views.contains("tours"));
  EXPECT_TRUE(views["picture_view"].is_number());
  const json descriptor = body(server.request("GET", "/api/models/" + id + "/descriptor"));
  EXPECT_EQ(descriptor["vmi"].size(), 162u);
  EXPECT_EQ(descriptor["unstability"].size(), 162u);  // from the descriptor record
  const json ao = body(server.request("GET", "/api/models/" + id + "/ao"));
  EXPECT_FALSE(ao["values"].empty());
  EXPECT_FALSE(ao.contains("pmi"));
}

struct StoredPair {
  std::string torus, cube;
  json before;  ///< the torus's /descriptor
};

StoredPair store_torus_and_cube(const std::string& path) {
  ServerFixture server(small_settings(), path);
  StoredPair stored;
  stored.torus = server.ingest(obj_text(make_torus(1.0, 0.35, 16, 8)), "torus.obj");
  stored.cube = server.ingest(obj_text(make_cube()), "cube.obj");
  stored.before = body(server.request("GET", "/api/models/" + stored.torus + "/descriptor"));
  return stored;
}

// A server started on `path` reanalyses the torus and the cube stored there from their files (both
// jobs done, on /api/jobs), gives the torus every sphere again, the same as before (the same
// analysis of the same file), and both answer queries.
void expect_reanalysed(const std::string& path, const StoredPair& stored) {
  const std::string& torus = stored.torus;
  ServerFixture server(small_settings(), path);
  server.workers().wait_idle();
  std::size_t reanalyses = 0;
  for (const auto& job : body(server.request("GET", "/api/jobs"))) {
    if (job["kind"] == "reanalyze") {
      EXPECT_EQ(job["state"], "done") << job;
      ++reanalyses;
    }
  }
  EXPECT_EQ(reanalyses, 2u);
  const json after = body(server.request("GET", "/api/models/" + torus + "/descriptor"));
  EXPECT_EQ(after["spheres"].size(), all_sphere_kinds.size());
  EXPECT_EQ(after["spheres"], stored.before["spheres"]);
  const json similar = body(server.request("GET", "/api/models/" + torus + "/similar?k=5"));
  ASSERT_EQ(similar.size(), 2u);
  EXPECT_EQ(similar[0]["id"], torus);
  EXPECT_EQ(similar[1]["id"], stored.cube);
  EXPECT_EQ(body(server.request("GET", "/api/models")).size(), 2u);
}

// Models stored before the descriptor record (schema version 3) have none: the server queues a
// reanalysis of each from its stored file at start-up, shows them on /api/jobs, and they answer
// queries again when done; nothing else of theirs changes.
TEST(Routes, ModelsWithoutADescriptorRecordAreReanalysedFromTheirFiles) {
  const auto path = (vp::test::temporary_directory("routes") / "reanalysis.db").string();
  const StoredPair stored = store_torus_and_cube(path);
  // What the migrations leave older models: neither a record nor a signature.
  Database(path).execute("DELETE FROM descriptors; DELETE FROM signatures;");
  expect_reanalysed(path, stored);
}

// A record of descriptor version 2 holds an unstability sphere of another measure (on the
// triangles): it is not read, the start-up remakes the signatures (their key names the descriptor
// version) and queues a reanalysis of each such model from its stored file; queries find them
// again when the jobs are done.
TEST(Routes, ModelsWithAnOlderDescriptorVersionAreReanalysed) {
  const auto path = (vp::test::temporary_directory("routes") / "older_version.db").string();
  const StoredPair stored = store_torus_and_cube(path);
  {
    // Each record rewritten as version 2 (the same bytes, the version and checksum changed) and
    // each signature given the key an older server wrote.
    Database db(path);
    std::vector<std::pair<std::string, std::vector<std::byte>>> records;
    auto rows = db.prepare("SELECT model_id, record FROM descriptors");
    while (rows.step()) records.emplace_back(rows.column_text(0), rows.column_blob(1));
    ASSERT_EQ(records.size(), 2u);
    for (auto& [id, bytes] : records) {
      std::vector<std::uint8_t> raw(bytes.size());
      std::memcpy(raw.data(), bytes.data(), bytes.size());
      ASSERT_EQ(raw[4], 3);
      raw[4] = 2;
      const std::size_t body = raw.size() - 4;
      const std::uint32_t crc = record_checksum(std::span(raw).first(body));
      for (std::size_t i = 0; i < 4; ++i) raw[body + i] = static_cast<std::uint8_t>(crc >> (8 * i));
      EXPECT_FALSE(decode_descriptor(raw).has(SphereKind::unstability));
      db.prepare("UPDATE descriptors SET record = ? WHERE model_id = ?")
          .bind_blob(1, std::as_bytes(std::span(raw)))
          .bind(2, id)
          .run();
    }
    db.execute("UPDATE signatures SET signature_key = 'so3 bands=8 (older)'");
  }
  expect_reanalysed(path, stored);
}

TEST(Routes, SameContentTwiceReturnsTheExistingModel) {
  ServerFixture server;
  const std::string cube = obj_text(make_cube());
  const std::string id = server.ingest(cube, "first");
  const Response again = server.request("POST", "/api/models?name=second", cube);
  EXPECT_EQ(again.status, 200);
  EXPECT_EQ(body(again)["id"], id);
  EXPECT_EQ(body(again)["existing"], true);
  EXPECT_EQ(body(server.request("GET", "/api/models")).size(), 1u);
  EXPECT_EQ(body(server.request("GET", "/api/models/" + id))["name"], "first");
}

TEST(Routes, MultipartUploadTakesNameAndFormatFromTheFilePart) {
  ServerFixture server;
  const std::string boundary = "----viewpoint42";
  const std::string multipart = "--" + boundary +
                                "\r\nContent-Disposition: form-data; name=\"note\"\r\n\r\nhello\r\n"
                                "--" +
                                boundary +
                                "\r\nContent-Disposition: form-data; name=\"file\"; "
                                "filename=\"my cube.obj\"\r\nContent-Type: model/obj\r\n\r\n" +
                                obj_text(make_cube()) + "\r\n--" + boundary + "--\r\n";
  const Response accepted =
      server.request("POST", "/api/models", multipart,
                     {{"content-type", "multipart/form-data; boundary=" + boundary}});
  ASSERT_EQ(accepted.status, 202) << accepted.body;
  server.workers().wait_idle();
  const json model =
      body(server.request("GET", "/api/models/" + body(accepted)["id"].get<std::string>()));
  EXPECT_EQ(model["name"], "my cube.obj");
  EXPECT_EQ(model["mesh"]["triangles"], 12);
  const Response broken =
      server.request("POST", "/api/models", "--" + boundary + "\r\nnothing",
                     {{"content-type", "multipart/form-data; boundary=" + boundary}});
  EXPECT_EQ(broken.status, 400);
}

TEST(Routes, BadUploadsAreRefusedOrFailTheirJob) {
  ServiceSettings settings = small_settings();
  settings.ingest.load.max_triangles = 100;
  ServerFixture server(settings);
  EXPECT_EQ(server.request("POST", "/api/models", "").status, 400);
  const Response garbage = server.request("POST", "/api/models", std::string("\x01\x02garbage", 9));
  EXPECT_EQ(garbage.status, 415);
  EXPECT_EQ(error_code(garbage), "unsupported_format");
  EXPECT_EQ(server.request("POST", "/api/models?format=doc", "v 0 0 0\n").status, 415);
  EXPECT_EQ(server.request("POST", "/api/models?name=a%01b", obj_text(make_cube())).status, 400);
  EXPECT_EQ(server.request("POST", "/api/models?name=" + std::string(201, 'x'), "v 0 0 0").status,
            400);

  // Not a valid mesh, or over the triangle limit: refused at once with the loader's reason, and no
  // job is created for it.
  const Response nan_upload =
      server.request("POST", "/api/models?name=bad.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(nan_upload.status, 400) << nan_upload.body;
  EXPECT_EQ(error_code(nan_upload), "bad_input");
  const Response too_many =
      server.request("POST", "/api/models?name=big.obj", obj_text(make_icosphere(2)));
  EXPECT_EQ(too_many.status, 413) << too_many.body;
  EXPECT_EQ(error_code(too_many), "too_large");
  EXPECT_TRUE(body(server.request("GET", "/api/models")).empty());
  // A query over the limit answers 413 at once.
  const Response large = server.request("POST", "/api/query", obj_text(make_icosphere(2)));
  EXPECT_EQ(large.status, 413);
  EXPECT_EQ(error_code(large), "too_large");
}

TEST(Routes, ErrorPathsAnswerJsonErrors) {
  ServerFixture server;
  const std::string id = server.ingest(obj_text(make_cube()), "cube");
  const std::pair<std::string, int> cases[] = {
      {"/api/models/0000000000000000", 404},
      {"/api/models/not-an-id", 404},
      {"/api/models/" + id + "/nothing", 404},
      {"/api/jobs/999", 404},
      {"/api/jobs/-1", 404},
      {"/api/jobs/abc", 404},
      {"/api/nothing", 404},
      {"/api/models/" + id + "/similar?k=0", 400},
      {"/api/models/" + id + "/similar?k=abc", 400},
      {"/api/models/" + id + "/similar?k=100000", 400},
      {"/api/models/" + id + "/similar?exhaustive=maybe", 400},
      {"/api/models/%zz", 400},
      {"/api/models/a%00b", 400},
      {"/api/reports/dissimilarity?ids=" + id, 400},
      {"/api/reports/dissimilarity?ids=" + id + ",0000000000000000", 404},
      {"/api/reports/dissimilarity?ids=" + id + "," + id + "x&format=pdf", 400},
  };
  for (const auto& [target, status] : cases) {
    const Response response = server.request("GET", target);
    EXPECT_EQ(response.status, status) << target;
    EXPECT_TRUE(body(response)["error"]["message"].is_string()) << target;
  }
  const Response wrong_method = server.request("PUT", "/api/models/" + id);
  EXPECT_EQ(wrong_method.status, 405);
  EXPECT_TRUE(has_header(wrong_method, "Allow"));
  EXPECT_EQ(server.request("POST", "/api/query", "").status, 400);
  EXPECT_EQ(server.request("POST", "/api/query", "\x7f garbage").status, 415);
}

// The value of a response's header, "" when absent.
std::string header(const Response& response, const std::string& name) {
  for (const auto& [key, value] : response.headers) {
    if (key == name) return value;
  }
  return "";
}

std::vector<std::string> ids_in(const json& models) {
  std::vector<std::string> ids;
  for (const json& m : models) ids.push_back(m["id"]);
  return ids;
}

// Pages from `first`, each through the Link of the one before, until a page has none.
std::vector<std::string> follow_links(ServerFixture& server, std::string target, std::size_t page) {
  std::vector<std::string> ids;
  for (int pages = 0; pages < 100 && !target.empty(); ++pages) {
    const Response response = server.request("GET", target);
    EXPECT_EQ(response.status, 200) << target;
    const json models = body(response);
    EXPECT_LE(models.size(), page) << target;
    for (const std::string& id : ids_in(models)) ids.push_back(id);
    const std::string link = header(response, "Link");
    target.clear();
    if (link.empty()) break;
    EXPECT_EQ(link.substr(link.find('>')), ">; rel=\"next\"");
    target = link.substr(1, link.find('>') - 1);
  }
  return ids;
}

TEST(Routes, ModelsArePagedThroughTheLinkHeader) {
  ServerFixture server;
  const ModelAnalysis analysis = small_analysis(12);
  const std::vector<std::string> names = {"Stuhl ü & co", "table",          "stuhl Ü & co 2",
                                          "lamp",         "stuhl ü & co 3", "sofa",
                                          "desk",         "shelf",          "bed"};
  std::vector<NewModel> models;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string id = "00000000000000a" + std::to_string(i);
    models.push_back(
        {model_record(id, names[i], "hash" + std::to_string(i), 0, analysis), &analysis, {}});
  }
  server.store().insert_models(models, "key");

  // Without limit: every model, no Link (the list as it always was).
  const Response whole = server.request("GET", "/api/models");
  EXPECT_EQ(header(whole, "Link"), "");
  const std::vector<std::string> every = ids_in(body(whole));
  ASSERT_EQ(every.size(), names.size());
  for (const json& m : body(whole)) {  // written model by model: each as GET of the one model
    EXPECT_EQ(m, body(server.request("GET", "/api/models/" + m["id"].get<std::string>())));
  }
  for (const std::size_t page : {1u, 4u, 9u, 10u}) {
    EXPECT_EQ(follow_links(server, "/api/models?limit=" + std::to_string(page), page), every)
        << page;
  }
  // By name, the filter kept in every link (percent-encoded: a space, "&" and a two-byte
  // character); ASCII letters in any case, other characters as they are.
  std::vector<std::string> stuhl;
  for (const json& m : body(whole)) {
    if (m["name"].get<std::string>().find("ü & co") != std::string::npos) stuhl.push_back(m["id"]);
  }
  ASSERT_EQ(stuhl.size(), 2u);
  EXPECT_EQ(follow_links(server, "/api/models?limit=1&name=%C3%BC%20%26%20CO", 1), stuhl);

  for (const std::string& target : std::vector<std::string>{
           "/api/models?limit=0", "/api/models?limit=10001", "/api/models?limit=x",
           "/api/models?limit=2&after=nonsense", "/api/models?after=2026-01-01T00:00:00Z.XYZ",
           "/api/models?after=.00000000000000a1", "/api/models?name=" + std::string(201, 'a')}) {
    const Response refused = server.request("GET", target);
    EXPECT_EQ(refused.status, 400) << target;
    EXPECT_EQ(error_code(refused), "invalid_argument") << target;
  }
}

TEST(Routes, ApiKeyGuardsWritesAndOptionallyReads) {
  ServiceSettings settings = small_settings();
  settings.api_key = "s3cret";
  ServerFixture server(settings);
  const std::string cube = obj_text(make_cube());
  const Response anonymous = server.request("POST", "/api/models", cube);
  EXPECT_EQ(anonymous.status, 401);
  EXPECT_TRUE(has_header(anonymous, "WWW-Authenticate"));
  EXPECT_EQ(server.request("POST", "/api/models", cube, {{"authorization", "Bearer wrong"}}).status,
            401);
  EXPECT_EQ(
      server.request("POST", "/api/models", cube, {{"authorization", "Bearer s3cret2"}}).status,
      401);
  EXPECT_EQ(server.request("POST", "/api/models", cube, {{"authorization", "s3cret"}}).status, 401);
  const Response keyed =
      server.request("POST", "/api/models", cube, {{"authorization", "Bearer s3cret"}});
  EXPECT_EQ(keyed.status, 202);
  server.workers().wait_idle();
  const std::string id = body(keyed)["id"];
  EXPECT_EQ(server.request("GET", "/api/models/" + id).status, 200);  // reads stay open
  EXPECT_EQ(server.request("DELETE", "/api/models/" + id).status, 401);
  server.settings().protect_reads = true;
  EXPECT_EQ(server.request("GET", "/api/models/" + id).status, 401);
  EXPECT_EQ(
      server.request("GET", "/api/models/" + id, "", {{"authorization", "Bearer s3cret"}}).status,
      200);
  EXPECT_EQ(server.request("GET", "/healthz").status, 200);  // operations stay open
  EXPECT_EQ(server.request("DELETE", "/api/models/" + id, "", {{"authorization", "Bearer s3cret"}})
                .status,
            200);
}

Admission admit(ServerFixture& server, const std::string& method, const std::string& target,
                std::map<std::string, std::string> headers = {}) {
  Request request;
  request.method = method;
  request.target = target;
  request.headers = std::move(headers);
  return admit_request(request, server.services());
}

TEST(Routes, AdmissionDecidesOnTheHeadersAlone) {
  ServiceSettings settings = small_settings();
  settings.api_key = "s3cret";
  ServerFixture keyed(settings);
  // The key, before any body: refused at once, or admitted.
  const Admission anonymous = admit(keyed, "POST", "/api/models");
  ASSERT_TRUE(anonymous.refusal);
  EXPECT_EQ(anonymous.refusal->status, 401);
  EXPECT_TRUE(has_header(*anonymous.refusal, "WWW-Authenticate"));
  EXPECT_FALSE(admit(keyed, "POST", "/api/models", {{"authorization", "bearer s3cret"}}).refusal);
  EXPECT_TRUE(admit(keyed, "DELETE", "/api/models/0123456789abcdef").refusal);
  EXPECT_FALSE(admit(keyed, "GET", "/api/models").refusal);  // reads stay open
  EXPECT_EQ(admit(keyed, "GET", "/a%2").refusal->status, 400);
  // Where each request runs.
  const std::map<std::string, std::string> key = {{"authorization", "Bearer s3cret"}};
  EXPECT_TRUE(admit(keyed, "POST", "/api/models", key).heavy);
  EXPECT_TRUE(admit(keyed, "POST", "/api/query").heavy);
  EXPECT_TRUE(admit(keyed, "GET", "/api/reports/dissimilarity?ids=all").heavy);
  EXPECT_TRUE(admit(keyed, "GET", "/api/models/0123456789abcdef/similar?exhaustive=true").heavy);
  EXPECT_FALSE(admit(keyed, "GET", "/api/models/0123456789abcdef/similar?k=3").heavy);
  EXPECT_FALSE(admit(keyed, "GET", "/api/models/0123456789abcdef/similar?exhaustive=odd").heavy);
  for (const std::string target : {"/healthz", "/metrics", "/api/models", "/api/jobs/1", "/"}) {
    EXPECT_FALSE(admit(keyed, "GET", target).heavy) << target;
  }
  // Geometry is cheap once stored; a model an older server stored gets it on the heavy pool once.
  const auto path = (vp::test::temporary_directory("routes") / "admission.db").string();
  std::string id;
  {
    ServerFixture server(small_settings(), path);
    id = server.ingest(obj_text(make_torus(1.0, 0.35, 16, 8)), "torus.obj");
    EXPECT_FALSE(admit(server, "GET", "/api/models/" + id + "/geometry").heavy);
  }
  {
    Database other(path);
    other.execute("DELETE FROM model_geometry");
  }
  ServerFixture server(small_settings(), path);
  EXPECT_TRUE(admit(server, "GET", "/api/models/" + id + "/geometry").heavy);
  EXPECT_EQ(server.request("GET", "/api/models/" + id + "/geometry").status, 200);
  EXPECT_FALSE(admit(server, "GET", "/api/models/" + id + "/geometry").heavy);
}

TEST(Routes, FullQueueAnswers503WithRetryAfter) {
  ServiceSettings settings = small_settings();
  settings.queue_capacity = 0;
  ServerFixture server(settings);
  const Response full = server.request("POST", "/api/models", obj_text(make_cube()));
  EXPECT_EQ(full.status, 503);
  EXPECT_EQ(error_code(full), "unavailable");
  EXPECT_TRUE(has_header(full, "Retry-After"));
  EXPECT_TRUE(body(server.request("GET", "/api/models")).empty());
}

TEST(Routes, HealthAndMetrics) {
  ServerFixture server;
  const std::string id = server.ingest(obj_text(make_cube()), "cube");
  server.request("GET", "/api/models/0000000000000000");
  // Two searches within the budget and one exhaustive (not a budgeted search: not observed).
  ASSERT_EQ(server.request("GET", "/api/models/" + id + "/similar?k=1").status, 200);
  ASSERT_EQ(server.request("GET", "/api/models/" + id + "/similar?k=1").status, 200);
  ASSERT_EQ(server.request("GET", "/api/models/" + id + "/similar?k=1&exhaustive=true").status,
            200);
  const json health = body(server.request("GET", "/healthz"));
  EXPECT_EQ(health["status"], "ok");
  EXPECT_EQ(health["models"], 1);
  EXPECT_EQ(health["store_errors"], 0);
  EXPECT_EQ(health["integrity_check"], "done");  // checked whole before the start: a small file
  const Response metrics = server.request("GET", "/metrics");
  EXPECT_TRUE(metrics.content_type.starts_with("text/plain"));
  EXPECT_NE(metrics.body.find("viewpoint_jobs{state=\"done\"} 1"), std::string::npos);
  EXPECT_NE(metrics.body.find("viewpoint_models 1"), std::string::npos);
  EXPECT_NE(metrics.body.find("viewpoint_index_size 1"), std::string::npos);
  EXPECT_NE(metrics.body.find("viewpoint_ingestions_total{outcome=\"done\"} 1"), std::string::npos);
  EXPECT_NE(metrics.body.find("viewpoint_store_errors_total{kind=\"io\"} 0"), std::string::npos);
  EXPECT_NE(
      metrics.body.find("viewpoint_ingestion_stage_duration_seconds_count{stage=\"store\"} 1"),
      std::string::npos);
  for (const char* step : {"screen", "bounds", "scores", "registration"}) {
    EXPECT_NE(
        metrics.body.find(std::string("viewpoint_search_step_duration_seconds_count{step=\"") +
                          step + "\"} 2"),
        std::string::npos)
        << step << "\n"
        << metrics.body;
  }
}

TEST(Routes, ModelsOfAnotherSphereSizeAreSkippedOrConflict) {
  ServerFixture server;
  const std::string id = server.ingest(obj_text(make_cube()), "cube");
  // A model stored by a server run with 12 viewpoints (rows written directly).
  ModelAnalysis coarse;
  coarse.mesh.format = "obj";
  coarse.viewpoints = 12;
  coarse.descriptor.settings.viewpoints = 12;
  for (SphereKind kind : all_sphere_kinds) {
    coarse.descriptor.set(kind,
                          {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f, 0.9f, 1, 1.1f, 1.2f});
  }
  coarse.signature = Comparer(0, SimilaritySettings{}).signature(coarse.descriptor);
  const auto job = server.store().create_job("00000000000000aa", "coarse", "hash-aa", "obj", {});
  server.store().complete_job(job.id,
                              model_record("00000000000000aa", "coarse", "hash-aa", 0, coarse), {},
                              coarse, "12-viewpoint key");
  // Not comparable: the index refuses it, and a start-up on this store leaves it out.
  EXPECT_THROW(server.index().insert({"00000000000000aa", "coarse", coarse.signature}), Error);
  const Comparer comparer = server.services().search.comparer();
  ModelIndex reloaded(comparer);
  const IndexLoad load = prepare_index(server.store(), reloaded, comparer);
  EXPECT_EQ(load.indexed, 1u);
  EXPECT_EQ(load.left_out, 1u);
  const json similar = body(server.request("GET", "/api/models/" + id + "/similar?k=10"));
  ASSERT_EQ(similar.size(), 1u);  // not comparable: left out, not mis-ranked
  EXPECT_EQ(similar[0]["id"], id);
  const Response report =
      server.request("GET", "/api/reports/dissimilarity?ids=" + id + ",00000000000000aa");
  EXPECT_EQ(report.status, 409);
  EXPECT_EQ(error_code(report), "conflict");
}

TEST(Routes, RouteNamesAreThePatterns) {
  ServerFixture server;
  EXPECT_EQ(server.request("GET", "/api/models/0000000000000000/similar").route,
            "/api/models/{id}/similar");
  EXPECT_EQ(server.request("GET", "/api/jobs/5").route, "/api/jobs/{id}");
}

}  // namespace
}  // namespace vp::server::test
