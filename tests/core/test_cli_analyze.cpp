// `viewpoint analyze` end to end through the built binary: JSON contract, exit codes, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mesh/procedural.h"
#include "mesh/write_mesh.h"
#include "support/run_viewpoint.h"
#include "support/test_paths.h"

namespace vp {
namespace {

using test::run_viewpoint;

TEST(CliAnalyze, JsonContract) {
  const auto dir = test::temporary_directory("analyze");
  write_obj(make_box(1, 0.5, 0.3, 2), dir / "box.obj");
  const auto r = run_viewpoint("analyze " + (dir / "box.obj").string() +
                               " --viewpoints 42 --resolution 80x60 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mesh"]["triangles"], 48);
  EXPECT_EQ(j["mesh"]["vertices"], 26);
  EXPECT_NEAR(j["mesh"]["area"].get<double>(), 8 * (0.5 + 0.15 + 0.3), 1e-5);  // OBJ keeps floats
  EXPECT_EQ(j["settings"]["viewpoints"], 42);
  const auto& c = j["channel"];
  EXPECT_NEAR(c["H_O"].get<double>(), c["H_O_given_V"].get<double>() + c["I_VO"].get<double>(),
              1e-5);
  ASSERT_EQ(j["viewpoints"].size(), 42u);
  double p_total = 0, mean_vmi = 0;
  for (const auto& v : j["viewpoints"]) {
    for (const char* key : {"id", "position", "p", "vmi", "ve", "vkl", "hm", "unstability"}) {
      EXPECT_TRUE(v.contains(key)) << key;
    }
    p_total += v["p"].get<double>();
    mean_vmi += v["p"].get<double>() * v["vmi"].get<double>();
  }
  EXPECT_NEAR(p_total, 1.0, 1e-9);
  EXPECT_NEAR(mean_vmi, c["I_VO"].get<double>(), 1e-6);
}

TEST(CliAnalyze, HumanSummaryAndEstimators) {
  const auto dir = test::temporary_directory("analyze_text");
  write_obj(make_cube(), dir / "cube.obj");
  const auto text = run_viewpoint("analyze " + (dir / "cube.obj").string() +
                                  " --viewpoints 12 --resolution 64x48");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("I(V,O)"), std::string::npos);
  const auto object = run_viewpoint("analyze " + (dir / "cube.obj").string() +
                                    " --viewpoints 12 --estimator object --samples 4 --json");
  ASSERT_EQ(object.status, 0) << object.err;
  EXPECT_EQ(nlohmann::json::parse(object.out)["settings"]["estimator"], "object");
}

TEST(CliAnalyze, BadUsageExitsTwo) {
  EXPECT_EQ(run_viewpoint("").status, 2);
  EXPECT_EQ(run_viewpoint("no-such-command").status, 2);
  EXPECT_EQ(run_viewpoint("analyze").status, 2);
  EXPECT_EQ(run_viewpoint("analyze x.obj --viewpoints 100").status, 2);
  EXPECT_EQ(run_viewpoint("analyze x.obj --resolution 64by48").status, 2);
  EXPECT_EQ(run_viewpoint("analyze x.obj --input sideways").status, 2);
  EXPECT_EQ(run_viewpoint("analyze x.obj --frobnicate").status, 2);
}

TEST(CliAnalyze, BadInputExitsOneWithOneLine) {
  const auto dir = test::temporary_directory("analyze_bad");
  std::ofstream(dir / "nan.obj") << "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(dir / "empty.ply");
  std::ofstream(dir / "garbage.stl") << "this is not a mesh at all";
  std::ofstream(dir / "flat.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n";
  for (const char* name : {"nan.obj", "empty.ply", "garbage.stl", "flat.off", "absent.obj"}) {
    const auto r = run_viewpoint("analyze " + (dir / name).string() + " --viewpoints 12");
    EXPECT_EQ(r.status, 1) << name;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << name;
  }
}

}  // namespace
}  // namespace vp
