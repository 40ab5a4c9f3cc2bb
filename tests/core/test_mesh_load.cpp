#include <gtest/gtest.h>

#include "common/error.h"
#include "mesh/load_mesh.h"
#include "mesh/procedural.h"
#include "mesh/write_mesh.h"
#include "mesh_files.h"
#include "support/test_paths.h"

namespace vp {
namespace {

// Every format round-trips the same closed box: same triangle count, vertex count and area.
class MeshFormats : public ::testing::Test {
 protected:
  void SetUp() override {
    box_ = make_box(1.0, 0.5, 0.25, 2);
    dir_ = test::temporary_directory("formats");
  }
  void expect_same_box(const LoadedMesh& loaded, const std::string& format) {
    EXPECT_EQ(loaded.format, format);
    EXPECT_EQ(loaded.mesh.triangles.size(), box_.triangles.size()) << format;
    EXPECT_EQ(loaded.mesh.vertices.size(), box_.vertices.size()) << format << " (vertices welded)";
    EXPECT_NEAR(surface_area(loaded.mesh), surface_area(box_), 1e-5) << format;
    EXPECT_EQ(loaded.degenerate_dropped, 0u);
  }
  Mesh box_;
  std::filesystem::path dir_;
};

TEST_F(MeshFormats, Obj) {
  write_obj(box_, dir_ / "box.obj");
  expect_same_box(load_mesh_file(dir_ / "box.obj"), "obj");
}

TEST_F(MeshFormats, Off) {
  test::write_text(dir_ / "box.off", test::off_text(box_));
  expect_same_box(load_mesh_file(dir_ / "box.off"), "off");
}

TEST_F(MeshFormats, PlyAsciiAndBinary) {
  test::write_text(dir_ / "ascii.ply", test::ply_ascii_text(box_));
  expect_same_box(load_mesh_file(dir_ / "ascii.ply"), "ply");
  write_ply(box_, dir_ / "binary.ply");
  expect_same_box(load_mesh_file(dir_ / "binary.ply"), "ply");
}

TEST_F(MeshFormats, StlAsciiAndBinary) {
  test::write_text(dir_ / "ascii.stl", test::stl_ascii_text(box_));
  expect_same_box(load_mesh_file(dir_ / "ascii.stl"), "stl");
  test::write_bytes(dir_ / "binary.stl", test::stl_binary_bytes(box_));
  expect_same_box(load_mesh_file(dir_ / "binary.stl"), "stl");
}

TEST_F(MeshFormats, GltfEmbeddedAndGlb) {
  test::write_text(dir_ / "box.gltf", test::gltf_embedded_text(box_));
  expect_same_box(load_mesh_file(dir_ / "box.gltf"), "gltf");
  test::write_bytes(dir_ / "box.glb", test::glb_bytes(box_));
  expect_same_box(load_mesh_file(dir_ / "box.glb"), "glb");
}

TEST_F(MeshFormats, GltfWithSiblingBufferFromDiskOnly) {
  std::string json;
  const auto buffer = test::gltf_buffer_and_json(box_, "box.bin", json);
  test::write_text(dir_ / "box.gltf", json);
  test::write_bytes(dir_ / "box.bin", buffer);
  expect_same_box(load_mesh_file(dir_ / "box.gltf"), "gltf");
  // From memory there is no folder: the external buffer cannot be read.
  const auto* bytes = reinterpret_cast<const std::byte*>(json.data());
  EXPECT_THROW(load_mesh_memory({bytes, json.size()}, "gltf"), Error);
}

TEST_F(MeshFormats, SniffedFromContentWithoutExtension) {
  const std::string ply = test::ply_ascii_text(box_);
  const auto* bytes = reinterpret_cast<const std::byte*>(ply.data());
  EXPECT_EQ(sniff_mesh_format({bytes, ply.size()}), "ply");
  expect_same_box(load_mesh_memory({bytes, ply.size()}, ""), "ply");
  const auto stl = test::stl_binary_bytes(box_);
  EXPECT_EQ(sniff_mesh_format({reinterpret_cast<const std::byte*>(stl.data()), stl.size()}), "stl");
  const std::string off = test::off_text(box_);
  EXPECT_EQ(sniff_mesh_format({reinterpret_cast<const std::byte*>(off.data()), off.size()}), "off");
  const auto glb = test::glb_bytes(box_);
  EXPECT_EQ(sniff_mesh_format({reinterpret_cast<const std::byte*>(glb.data()), glb.size()}), "glb");
}

// Loads OBJ text through a file (the path every user takes).
LoadedMesh load_obj_text(const std::string& name, const std::string& text) {
  const auto dir = test::temporary_directory(name);
  test::write_text(dir / (name + ".obj"), text);
  return load_mesh_file(dir / (name + ".obj"));
}

TEST(MeshLoad, QuadsAreTriangulated) {
  const auto loaded = load_obj_text("quads", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  EXPECT_EQ(loaded.mesh.triangles.size(), 2u);
  EXPECT_NEAR(surface_area(loaded.mesh), 1.0, 1e-12);
}

TEST(MeshLoad, ObjTwoVertexFacesAmongFacesAreIgnored) {
  // Real models (e.g. furniture lamps) have `f a b` edges among their polygons; assimp 5.2 files
  // them without the line flag, which its own validation then refuses.
  const auto loaded = load_obj_text("obj-lines",
                                    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\n"
                                    "g part\nf 1 2 3 4\nf 1 2 6 5\nf 2 3 6\nf 1 5\nf 3 5\n");
  EXPECT_EQ(loaded.mesh.triangles.size(), 5u);  // two quads and a triangle; the edges dropped
  EXPECT_NEAR(surface_area(loaded.mesh), 2.5, 1e-12);
}

TEST(MeshLoad, DegenerateTrianglesAreDroppedAndCounted) {
  // Two good triangles, one with a repeated vertex, one with three collinear vertices.
  const auto loaded = load_obj_text("degenerate",
                                    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
                                    "f 1 2 3\nf 1 3 4\nf 1 2 2\nf 1 2 5\n");
  EXPECT_EQ(loaded.input_triangles, 4u);
  EXPECT_EQ(loaded.degenerate_dropped, 2u);
  EXPECT_EQ(loaded.mesh.triangles.size(), 2u);
  EXPECT_EQ(loaded.unreferenced_vertices, 1u);  // vertex 5 only served the collinear triangle
  EXPECT_EQ(loaded.mesh.vertices.size(), 4u);
}

}  // namespace
}  // namespace vp
