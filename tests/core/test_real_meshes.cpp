// Real meshes of ../shared/data (skipped on a fresh clone): every format loads and the channel
// identities hold.
#include <gtest/gtest.h>

#include <filesystem>

#include "channel/reversed_channel.h"
#include "channel/viewpoint_measures.h"
#include "channel_fixtures.h"
#include "common/error.h"
#include "mesh/load_mesh.h"
#include "support/test_paths.h"

namespace vp {
namespace {

class RealMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(RealMesh, LoadsAndSatisfiesTheIdentities) {
  VP_SHARED_DATA_OR_SKIP(path, std::string("classic/") + GetParam());
  const LoadedMesh loaded = load_mesh_file(path);
  EXPECT_GT(loaded.mesh.triangles.size(), 500u);
  const auto a = test::channel_of(loaded.mesh, test::small_settings(42, 160, 120));
  const auto t = channel_totals(a.channel);
  EXPECT_NEAR(t.H_O, t.H_O_given_V + t.I_VO, 1e-4);
  EXPECT_NEAR(reversed_mutual_information(a.channel), t.I_VO, 1e-4);
  EXPECT_GT(t.I_VO, 0.1);
}

// One of each format: OBJ, OFF, ascii PLY, binary PLY, triangle-strip PLY, binary STL.
INSTANTIATE_TEST_SUITE_P(Classic, RealMesh,
                         ::testing::Values("cow.obj", "ChineseDragon-10kv.off", "bunny.ply",
                                           "Laurana50k.ply", "igea.ply", "pig.stl"),
                         [](const auto& p) {
                           std::string name = p.param;
                           for (auto& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

// Every model of the labelled retrieval set loads: `viewpoint eval` stops at the first that does
// not (real files hold what procedural ones do not, e.g. two-vertex OBJ faces among polygons).
TEST(RealMeshCollection, EveryFurnitureModelLoads) {
  VP_SHARED_DATA_OR_SKIP(root, "furniture");
  std::size_t models = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".obj") continue;
    ++models;
    try {
      EXPECT_GT(load_mesh_file(entry.path()).mesh.triangles.size(), 0u) << entry.path();
    } catch (const Error& e) {
      ADD_FAILURE() << entry.path() << ": " << e.what();
    }
  }
  EXPECT_GE(models, 99u);
}

}  // namespace
}  // namespace vp
