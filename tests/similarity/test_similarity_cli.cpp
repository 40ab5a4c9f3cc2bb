// The similarity subcommands end to end on procedural families written as OBJ files: `eval` scores
// them as the thesis's fig. 7.9 does, `map` writes every format, `compare` is zero on a model and
// itself, and bad input exits 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "mesh/write_mesh.h"
#include "render/png.h"
#include "similarity/shape_families.h"
#include "support/run_viewpoint.h"
#include "support/test_paths.h"

namespace vp {
namespace {

const std::string small = " --viewpoints 162 --resolution 160x120 ";

class SimilarityCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(test::temporary_directory("similarity_cli"));
    for (const auto& m : make_shape_families(4, 1)) {
      std::filesystem::create_directories(*dir_ / "families" / m.family);
      const auto path = *dir_ / "families" / m.family / (m.name + ".obj");
      write_obj(m.mesh, path);
      files_.push_back(' ');
      files_.append(path.string());
    }
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::filesystem::path* dir_;
  static std::string files_;
};

std::filesystem::path* SimilarityCli::dir_ = nullptr;
std::string SimilarityCli::files_;

TEST_F(SimilarityCli, EvalScoresFamiliesAndTheCacheGivesTheSameScores) {
  const std::string cache = (*dir_ / "cache.bin").string();
  const test::CommandResult first =
      test::run_viewpoint("eval " + (*dir_ / "families").string() + small + "--cache " + cache +
                          " --plot " + (*dir_ / "pr.png").string() + " --json");
  ASSERT_EQ(first.status, 0) << first.out;
  const auto j = nlohmann::json::parse(first.out);
  EXPECT_EQ(j["models"], 16);
  for (const char* descriptor : {"vmi", "saliency", "combined"}) {
    for (const char* score : {"NN", "FT", "ST", "E", "DCG"}) {
      const double v = j["scores"][descriptor][score];
      EXPECT_GE(v, 0);
      EXPECT_LE(v, 100);
    }
  }
  // Fig. 7.9 of the thesis: family members first; four classes of four make FT 100 the perfect
  // score.
  EXPECT_EQ(j["scores"]["combined"]["NN"], 100.0);
  EXPECT_GE(j["scores"]["combined"]["FT"].get<double>(), 90.0);
  EXPECT_TRUE(std::filesystem::file_size(*dir_ / "pr.png") > 100);
  // The plot shows all three descriptors in their colours (curves and legend) and carries text.
  const Image plot = read_png(*dir_ / "pr.png");
  std::map<std::array<std::uint8_t, 3>, std::size_t> colours;
  for (int y = 0; y < plot.height; ++y) {
    for (int x = 0; x < plot.width; ++x) ++colours[plot.at(x, y)];
  }
  for (const Rgb8 series : {Rgb8{40, 90, 220}, Rgb8{30, 160, 60}, Rgb8{220, 40, 40}}) {
    EXPECT_GT(colours[series], 20u);
  }
  const Rgb8 ink{25, 25, 25};
  EXPECT_GT(colours[ink], 200u);  // axis names, tick values, legend names
  ASSERT_TRUE(std::filesystem::exists(cache));

  const test::CommandResult second = test::run_viewpoint("eval " + (*dir_ / "families").string() +
                                                         small + "--cache " + cache + " --json");
  ASSERT_EQ(second.status, 0);
  EXPECT_EQ(nlohmann::json::parse(second.out)["scores"], j["scores"]);
}

TEST_F(SimilarityCli, MapWritesEveryFormatWithTheFirstFourOfEachFamilyInIt) {
  const auto d = *dir_ / "map";
  std::filesystem::create_directories(d);
  std::string outs;
  for (const char* ext : {"html", "svg", "png", "json", "csv"}) {
    outs += " --out " + (d / (std::string("report.") + ext)).string();
  }
  const test::CommandResult run = test::run_viewpoint("map" + files_ + small + outs + " --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const auto j = nlohmann::json::parse(run.out);
  ASSERT_EQ(j["names"].size(), 16u);
  for (const char* key : {"d", "d_vmi", "d_saliency"}) {
    ASSERT_EQ(j[key].size(), 16u);
    for (std::size_t i = 0; i < 16; ++i) {
      EXPECT_EQ(j[key][i][i], 0.0);
      for (std::size_t k = 0; k < 16; ++k) EXPECT_EQ(j[key][i][k], j[key][k][i]);
    }
  }
  // The first model of each family: its three nearest are its family (thesis fig. 7.9).
  for (std::size_t first = 0; first < 16; first += 4) {
    std::vector<std::pair<double, std::size_t>> row;
    for (std::size_t k = 0; k < 16; ++k) {
      if (k != first) row.emplace_back(j["d"][first][k].get<double>(), k);
    }
    std::sort(row.begin(), row.end());
    for (std::size_t r = 0; r < 3; ++r) EXPECT_EQ(row[r].second / 4, first / 4) << first;
  }
  std::ifstream html(d / "report.html");
  std::stringstream text;
  text << html.rdbuf();
  EXPECT_NE(text.str().find("data:image/png;base64,"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(d / "report.json"))["d"], j["d"]);
  for (const char* ext : {"svg", "png", "csv"}) {
    EXPECT_GT(std::filesystem::file_size(d / (std::string("report.") + ext)), 100u) << ext;
  }
}

TEST_F(SimilarityCli, CompareIsZeroOnItselfAndRejectsBadInput) {
  const auto chair = (*dir_ / "families" / "chair" / "chair_1.obj").string();
  const test::CommandResult same =
      test::run_viewpoint("compare " + chair + " " + chair + small + "--json");
  ASSERT_EQ(same.status, 0);
  const auto j = nlohmann::json::parse(same.out);
  EXPECT_EQ(j["d"], 0.0);
  EXPECT_EQ(j["d_vmi"], 0.0);
  EXPECT_EQ(j["rotation"]["angle"], 0.0);
  EXPECT_TRUE(j["spheres"].contains("vmi"));
  const test::CommandResult thesis =
      test::run_viewpoint("compare " + chair + " " + chair + small + "--search thesis --json");
  ASSERT_EQ(thesis.status, 0) << thesis.err;
  EXPECT_TRUE(nlohmann::json::parse(thesis.out)["rotation"].contains("theta"));
  EXPECT_EQ(
      test::run_viewpoint("compare " + chair + " " + chair + small + "--search thesis --bands 4")
          .status,
      2);
  EXPECT_EQ(
      test::run_viewpoint("compare " + chair + " " + chair + small + "--weights vmi:x").status, 2);

  const auto garbage = *dir_ / "garbage.obj";
  std::ofstream(garbage) << "this is not a mesh\n";
  EXPECT_EQ(test::run_viewpoint("compare " + chair + " " + garbage.string() + small).status, 1);
  EXPECT_EQ(test::run_viewpoint("compare " + chair + small).status, 2);
  EXPECT_EQ(test::run_viewpoint("compare " + chair + " " + chair + " --search sideways").status, 2);
}

}  // namespace
}  // namespace vp
