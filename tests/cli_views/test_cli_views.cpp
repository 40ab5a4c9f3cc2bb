// The selection, saliency, occlusion and picture subcommands through the built `viewpoint` binary:
// exit codes, JSON keys and sizes, and the files they write.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>

#include "mesh/load_mesh.h"
#include "mesh/procedural.h"
#include "mesh/write_mesh.h"
#include "render/png.h"
#include "sphere/viewpoint_sphere.h"
#include "support/run_viewpoint.h"
#include "support/test_paths.h"

namespace vp {
namespace {

nlohmann::json json_of(const std::string& arguments) {
  const auto run = test::run_viewpoint(arguments);
  EXPECT_EQ(run.status, 0) << arguments;
  return nlohmann::json::parse(run.out);
}

/// A torus beside a cup, written once as OBJ; small settings for speed.
struct Fixture {
  std::filesystem::path dir = test::temporary_directory("cli-views");
  std::filesystem::path mesh = dir / "shape.obj";
  Mesh shape;
  std::string small = " --viewpoints 42 --resolution 80x60";
  Fixture() {
    shape = make_cup(0.6, 0.8, 0.08, 16);
    Mesh torus = make_torus(0.5, 0.15, 16, 8);
    translate_mesh(torus, {1.3, 0, 0.2});
    append_mesh(shape, torus);
    write_obj(shape, mesh);
  }
  std::string with(const std::string& command) const {
    return command + " " + mesh.string() + small;
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

std::size_t non_white(const Image& image) {
  std::size_t count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) count += image.at(x, y) != Rgb8{255, 255, 255};
  }
  return count;
}

TEST(CliBestViews, JsonHasTheViewsClustersAndSheet) {
  const auto& f = fixture();
  const auto sheet = f.dir / "views.png";
  const auto doc = json_of(f.with("best-views") + " --count 4 --clusters --json --sheet " +
                           sheet.string() + " --size 64x48");
  ASSERT_EQ(doc["views"].size(), 4u);
  for (const auto& view : doc["views"]) {
    for (const char* key : {"id", "position", "vmi", "vmi_merged", "ratio"}) {
      EXPECT_TRUE(view.contains(key)) << key;
    }
    EXPECT_EQ(view["position"].size(), 3u);
  }
  EXPECT_GT(doc["I_VO"].get<double>(), 0.0);
  ASSERT_EQ(doc["clusters"].size(), 42u);
  for (const auto& c : doc["clusters"]) EXPECT_LT(c.get<int>(), 4);
  const Image image = read_png(sheet);
  EXPECT_EQ(image.width, 3 * 64 + 4 * 8);
  EXPECT_EQ(image.height, 2 * 48 + 3 * 8);
  EXPECT_GT(non_white(image), 100u);
}

TEST(CliBestViews, SaliencyDrivenAndRatioStop) {
  const auto& f = fixture();
  const auto doc = json_of(f.with("best-views") + " --saliency --json");
  EXPECT_EQ(doc["views"].size(), 6u);
  EXPECT_TRUE(doc.contains("I_VO_saliency"));
  const auto by_ratio = json_of(f.with("best-views") + " --ratio 0.2 --json");
  EXPECT_LT(by_ratio["views"].back()["ratio"].get<double>(), 0.2);
  EXPECT_EQ(test::run_viewpoint(f.with("best-views") + " --count 0").status, 2);
  EXPECT_EQ(test::run_viewpoint(f.with("best-views") + " --neighbours faces").status, 2);
}

TEST(CliTour, GuidedAndExploratoryStepBetweenNeighbours) {
  const auto& f = fixture();
  const ViewpointSphere sphere = make_viewpoint_sphere(1);
  for (const std::string mode : {"--guided", "--exploratory"}) {
    const auto doc = json_of(f.with("tour") + " " + mode + " --json");
    const auto path = doc["path"].get<std::vector<std::uint32_t>>();
    ASSERT_FALSE(path.empty());
    EXPECT_EQ(doc["ratio"].size(), path.size());
    EXPECT_EQ(std::set<std::uint32_t>(path.begin(), path.end()).size(), path.size());
    for (std::size_t k = 1; k < path.size(); ++k) {
      const auto& around = sphere.neighbours[path[k - 1]];
      EXPECT_NE(std::find(around.begin(), around.end(), path[k]), around.end()) << mode;
    }
  }
  EXPECT_EQ(test::run_viewpoint(f.with("tour")).status, 2);
  EXPECT_EQ(test::run_viewpoint(f.with("tour") + " --guided --exploratory").status, 2);
}

TEST(CliSaliency, PerTriangleAndPerViewpointValues) {
  const auto& f = fixture();
  const auto doc = json_of(f.with("saliency") + " --json");
  EXPECT_EQ(doc["pmi"].size(), f.shape.triangles.size());
  ASSERT_EQ(doc["saliency"].size(), f.shape.triangles.size());
  for (const auto& s : doc["saliency"]) EXPECT_GE(s.get<double>(), 0.0);
  EXPECT_EQ(doc["viewpoint_saliency"].size(), 42u);
  const auto vertex = json_of(f.with("saliency") + " --neighbours vertex --json");
  EXPECT_NE(vertex["saliency"], doc["saliency"]);
  const auto analyze = json_of(f.with("analyze") + " --json");
  ASSERT_EQ(analyze["viewpoints"].size(), 42u);
  EXPECT_NEAR(analyze["viewpoints"][5]["saliency"].get<double>(),
              doc["viewpoint_saliency"][5].get<double>(), 1e-9);
}

TEST(CliAo, EveryMethodGivesTriangleAndVertexValuesAndAPly) {
  const auto& f = fixture();
  for (const std::string method : {"it", "classic", "obscurance"}) {
    const auto ply = f.dir / ("ao_" + method + ".ply");
    const auto doc =
        json_of(f.with("ao") + " --method " + method + " --rays 16 --json --out " + ply.string());
    ASSERT_EQ(doc["triangle_ao"].size(), f.shape.triangles.size()) << method;
    ASSERT_EQ(doc["vertex_ao"].size(), f.shape.vertices.size()) << method;
    for (const auto& a : doc["vertex_ao"]) {
      EXPECT_GE(a.get<double>(), 0.0);
      EXPECT_LE(a.get<double>(), 1.0);
    }
    const LoadedMesh loaded = load_mesh_file(ply);
    EXPECT_EQ(loaded.mesh.triangles.size(), f.shape.triangles.size()) << method;
  }
  const auto important = json_of(f.with("ao") + " --best-views 2 --json");
  EXPECT_EQ(important["triangle_ao"].size(), f.shape.triangles.size());
  EXPECT_EQ(test::run_viewpoint(f.with("ao") + " --method bogus").status, 2);
  EXPECT_EQ(test::run_viewpoint(f.with("ao") + " --method classic --best-views 2").status, 2);
}

TEST(CliAo, ColourFromAnEnvironmentImage) {
  const auto& f = fixture();
  Image sky(32, 16, {40, 90, 230});
  const auto path = f.dir / "sky.png";
  write_png(sky, path);
  const auto doc = json_of(f.with("ao") + " --environment " + path.string() + " --json");
  ASSERT_EQ(doc["vertex_color_ao"].size(), f.shape.vertices.size());
  EXPECT_EQ(doc["vertex_color_ao"][0].size(), 3u);
  const auto garbage = f.dir / "garbage.png";
  {
    std::FILE* out = std::fopen(garbage.c_str(), "wb");
    std::fputs("not a png", out);
    std::fclose(out);
  }
  EXPECT_EQ(test::run_viewpoint(f.with("ao") + " --environment " + garbage.string()).status, 1);
}

TEST(CliPictures, RenderAndSphereWritePngsOfTheRequestedSize) {
  const auto& f = fixture();
  const auto view = f.dir / "view.png";
  ASSERT_EQ(
      test::run_viewpoint(f.with("render") + " --viewpoint 5 --size 120x90 --out " + view.string())
          .status,
      0);
  Image image = read_png(view);
  EXPECT_EQ(image.width, 120);
  EXPECT_EQ(image.height, 90);
  EXPECT_GT(non_white(image), 500u);
  for (const std::string color : {"saliency", "ao", "pmi"}) {
    ASSERT_EQ(test::run_viewpoint(f.with("render") + " --viewpoint best --size 64x48 --color " +
                                  color + " --out " + view.string())
                  .status,
              0)
        << color;
    EXPECT_GT(non_white(read_png(view)), 100u) << color;
  }
  EXPECT_EQ(test::run_viewpoint(f.with("render") + " --viewpoint 42 --out " + view.string()).status,
            2);
  EXPECT_EQ(test::run_viewpoint(f.with("render") + " --viewpoint 1").status, 2);

  const auto map = f.dir / "map.png";
  for (const std::string measure : {"vmi", "ve", "vkl", "hm", "saliency", "unstability"}) {
    ASSERT_EQ(test::run_viewpoint(f.with("sphere") + " --measure " + measure + " --size 64 --out " +
                                  map.string())
                  .status,
              0)
        << measure;
    image = read_png(map);
    EXPECT_EQ(image.width, 128);
    EXPECT_EQ(image.height, 64);
    EXPECT_GT(non_white(image), 2000u);
  }
  EXPECT_EQ(
      test::run_viewpoint(f.with("sphere") + " --measure beauty --out " + map.string()).status, 2);
}

void write_ascii_stl(const Mesh& mesh, const std::filesystem::path& path) {
  std::ofstream out(path);
  out << "solid shape\n";
  for (const auto& t : mesh.triangles) {
    out << "facet normal 0 0 0\nouter loop\n";
    for (const auto i : t) {
      out << "vertex " << mesh.vertices[i].x << ' ' << mesh.vertices[i].y << ' '
          << mesh.vertices[i].z << '\n';
    }
    out << "endloop\nendfacet\n";
  }
  out << "endsolid shape\n";
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(CliPictures, PicturesStandOnTheFormatsUpAxisOrTheOneGiven) {
  const auto& f = fixture();
  const auto view = f.dir / "up.png";
  // OBJ is +Y up by convention, STL +Z.
  const auto stl = f.dir / "shape.stl";
  write_ascii_stl(f.shape, stl);
  EXPECT_EQ(json_of(f.with("render") + " --viewpoint 5 --size 64x48 --json --out " +
                    view.string())["up_axis"],
            "+Y");
  const std::string y_up = read_file(view);
  EXPECT_EQ(json_of("render " + stl.string() + f.small +
                    " --viewpoint 5 --size 64x48 --json --out " + view.string())["up_axis"],
            "+Z");
  EXPECT_EQ(json_of(f.with("render") + " --viewpoint 5 --size 64x48 --up-axis +Z --json --out " +
                    view.string())["up_axis"],
            "+Z");
  EXPECT_NE(read_file(view), y_up) << "another up axis turns the picture";
  for (const std::string& command :
       {"render --viewpoint 5 --out " + view.string(), "sphere --out " + view.string(),
        "best-views --sheet " + view.string()}) {
    EXPECT_EQ(test::run_viewpoint(f.with(command) + " --up-axis -X").status, 0) << command;
    EXPECT_EQ(test::run_viewpoint(f.with(command) + " --up-axis sideways").status, 2) << command;
  }
}

TEST(CliViews, MissingMeshFailsWithExitOne) {
  EXPECT_EQ(test::run_viewpoint("best-views /nonexistent/mesh.obj --json").status, 1);
  EXPECT_EQ(test::run_viewpoint("saliency /nonexistent/mesh.obj").status, 1);
}

}  // namespace
}  // namespace vp
