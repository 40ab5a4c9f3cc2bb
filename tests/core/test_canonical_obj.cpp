// OBJ text before assimp reads it (mesh/canonical_obj.h): every index resolved and checked, the
// geometry unchanged. The leak cases are assimp 5.2.5's (issue 4131): under `make sanitize` these
// loads run with leak detection, so a check that came too late would fail there.
#include <gtest/gtest.h>

#include <string>

#include "common/error.h"
#include "mesh/canonical_obj.h"
#include "mesh/load_mesh.h"

namespace vp {
namespace {

const std::string kSquare = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

LoadedMesh load(const std::string& text) {
  return load_mesh_memory({reinterpret_cast<const std::byte*>(text.data()), text.size()}, "obj");
}

// The message of canonical_obj's error (empty if it accepted the text).
std::string refusal(const std::string& text) {
  try {
    canonical_obj(text);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::bad_input);
    return e.what();
  }
  return {};
}

void expect_same_mesh(const LoadedMesh& a, const LoadedMesh& b) {
  ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
  ASSERT_EQ(a.mesh.triangles.size(), b.mesh.triangles.size());
  for (std::size_t i = 0; i < a.mesh.vertices.size(); ++i) {
    EXPECT_EQ(a.mesh.vertices[i].x, b.mesh.vertices[i].x);
    EXPECT_EQ(a.mesh.vertices[i].y, b.mesh.vertices[i].y);
    EXPECT_EQ(a.mesh.vertices[i].z, b.mesh.vertices[i].z);
  }
  for (std::size_t i = 0; i < a.mesh.triangles.size(); ++i) {
    EXPECT_EQ(a.mesh.triangles[i], b.mesh.triangles[i]);
  }
}

TEST(CanonicalObj, CanonicalTextIsAFixedPoint) {
  const std::string text = "# a comment\r\nmtllib m.mtl\r\n" + kSquare +
                           "vt 0 0\nvt 1 0 0\nvn 0 0 1\no square\nusemtl red\n"
                           "f 1/1/1 2/2/1 -2/2/1 \\\n -1/1/1\ns off\nf 1//1 2//1 3//1\n";
  const std::string once = canonical_obj(text);
  EXPECT_EQ(canonical_obj(once), once);
  EXPECT_EQ(once.find('#'), std::string::npos);
  EXPECT_EQ(once.find('\r'), std::string::npos);
  EXPECT_NE(once.find("f 1/1/1 2/2/1 3/2/1 4/1/1\n"), std::string::npos) << once;
  EXPECT_NE(once.find("f 1//1 2//1 3//1\n"), std::string::npos) << once;
  EXPECT_NE(once.find("usemtl red\n"), std::string::npos) << once;
}

TEST(CanonicalObj, RelativeAndForwardIndicesNameTheSameVertices) {
  // -1 is the last vertex read so far; a positive index may refer to a vertex defined later.
  EXPECT_EQ(canonical_obj(kSquare + "f -4 -3 -2\n"), kSquare + "f 1 2 3\n");
  EXPECT_EQ(canonical_obj("f 1 2 3\n" + kSquare), "f 1 2 3\n" + kSquare);
  EXPECT_EQ(canonical_obj("v 0 0 0\nv 1 0 0\nf -2 -1 3\nv 0 1 0\n"),
            "v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n");
  // The same mesh through the loader, written either way, with texture and normal references.
  expect_same_mesh(load(kSquare + "f -4 -3 -2 -1\n"), load(kSquare + "f 1 2 3 4\n"));
  expect_same_mesh(load(kSquare + "vt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1 4/1/1\n"),
                   load(kSquare + "f 1 2 3 4\n"));
}

TEST(CanonicalObj, LinesPointsAndStrayStatementsAreDropped) {
  EXPECT_EQ(canonical_obj(kSquare + "l 1 2 3\np 4\nlod 1\nvp 0.5\nf 1 2 3\n"),
            kSquare + "f 1 2 3\n");
  EXPECT_EQ(canonical_obj(kSquare + "f\n"), kSquare);
}

TEST(CanonicalObj, EveryBadIndexIsRefusedWithItsLine) {
  EXPECT_NE(refusal(kSquare + "f 1 2 5\n").find("OBJ line 5: vertex index 5 out of range"),
            std::string::npos);
  EXPECT_NE(refusal(kSquare + "f -1 -2 -5\n").find("OBJ line 5: relative index -5"),
            std::string::npos);
  EXPECT_NE(refusal(kSquare + "f 0 1 2\n").find("OBJ line 5"), std::string::npos);
  EXPECT_NE(refusal(kSquare + "f 1 2 4294967299\n"), "");  // would wrap around 32 bits
  EXPECT_NE(refusal(kSquare + "f 1 2 1.5\n"), "");         // assimp would read 1 and then .5
  EXPECT_NE(refusal(kSquare + "f 1/0 2 3\n"), "");
  EXPECT_NE(refusal(kSquare + "f 1/2/3/4 2 3\n"), "");
  EXPECT_NE(refusal(kSquare + "f 1// 2 3\n"), "");
  EXPECT_EQ(canonical_obj(kSquare + "f +1 02 3/\n"), kSquare + "f 1 2 3\n");
}

TEST(CanonicalObj, VectorsNeedTheirNumbersOfNumbers) {
  EXPECT_NE(refusal("v 1 2\n").find("OBJ line 1: 'v' with 2 numbers"), std::string::npos);
  EXPECT_NE(refusal("v 1 2 3 4 5\n"), "");
  EXPECT_NE(refusal("vt 1\n"), "");
  EXPECT_NE(refusal("vn 1 2\n"), "");
  EXPECT_NE(refusal("v 1 2 nan\n").find("'nan' is not a number"), std::string::npos);
  EXPECT_NE(refusal("v 1 2 .\n"), "");
  EXPECT_NE(refusal("v 1 2 1e\n"), "");
  EXPECT_NE(refusal(std::string("v 1 2 3\n\0", 9)), "");
  // Homogeneous and coloured vertices, numbers as written.
  EXPECT_EQ(canonical_obj("v 1 2 3 1\nv -.5 +2. 3e-2 1 0 0\n"),
            "v 1 2 3 1\nv -.5 +2. 3e-2 1 0 0\n");
}

TEST(CanonicalObj, AFailingSecondObjectLeaksNothing) {
  // assimp 5.2.5 made the first object's mesh, then threw on the second and lost the first.
  for (const std::string tail : {"o b\nf 1 2 9\n", "o b\nf -1 -2 -9\n", "g b\nf 1 2 22\n"}) {
    EXPECT_THROW(load(kSquare + "f 1 2 3\n" + tail), Error) << tail;
  }
  // A line of one vertex in a second object failed the same way; lines are dropped now.
  EXPECT_EQ(load(kSquare + "f 1 2 3\no b\nl 1\n").mesh.triangles.size(), 1u);
}

}  // namespace
}  // namespace vp
