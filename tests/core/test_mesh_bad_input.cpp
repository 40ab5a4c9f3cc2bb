// Hostile input through the loader: each class gets a typed error with a reason, never a crash.
#include <gtest/gtest.h>

#include "common/error.h"
#include "mesh/load_mesh.h"
#include "mesh/procedural.h"
#include "mesh/write_mesh.h"
#include "mesh_files.h"
#include "support/test_paths.h"

namespace vp {
namespace {

ErrorCode code_of_loading(const std::filesystem::path& path, const LoadOptions& options = {}) {
  try {
    load_mesh_file(path, options);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()), "") << path;
    return e.code();
  }
  ADD_FAILURE() << path << " loaded without error";
  return ErrorCode::internal;
}

ErrorCode code_of_memory(const std::string& text, const std::string& hint) {
  try {
    load_mesh_memory({reinterpret_cast<const std::byte*>(text.data()), text.size()}, hint);
  } catch (const Error& e) {
    return e.code();
  }
  ADD_FAILURE() << "loaded without error: " << hint;
  return ErrorCode::internal;
}

class BadMeshInput : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::temporary_directory("bad"); }
  std::filesystem::path write(const std::string& name, const std::string& text) {
    test::write_text(dir_ / name, text);
    return dir_ / name;
  }
  std::filesystem::path dir_;
};

TEST_F(BadMeshInput, MissingAndEmptyFiles) {
  EXPECT_EQ(code_of_loading(dir_ / "absent.obj"), ErrorCode::bad_input);
  EXPECT_EQ(code_of_loading(write("empty.obj", "")), ErrorCode::bad_input);
  EXPECT_EQ(code_of_memory("", "obj"), ErrorCode::bad_input);
}

TEST_F(BadMeshInput, GarbageAndUnknownFormats) {
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage += static_cast<char>((i * 7919) % 251);
  EXPECT_EQ(code_of_loading(write("garbage.bin", garbage)), ErrorCode::unsupported_format);
  EXPECT_EQ(code_of_memory(garbage, "xyz"), ErrorCode::unsupported_format);
  // Garbage under a known extension: the parser rejects it.
  const ErrorCode as_ply = code_of_loading(write("garbage.ply", garbage));
  EXPECT_TRUE(as_ply == ErrorCode::bad_input) << to_string(as_ply);
  const ErrorCode as_obj = code_of_loading(write("garbage.obj", garbage));
  EXPECT_TRUE(as_obj == ErrorCode::bad_input) << to_string(as_obj);
}

TEST_F(BadMeshInput, NonFiniteCoordinates) {
  EXPECT_EQ(code_of_loading(write("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")),
            ErrorCode::bad_input);
  EXPECT_EQ(code_of_loading(write("inf.off", "OFF\n3 1 0\ninf 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")),
            ErrorCode::bad_input);
}

TEST_F(BadMeshInput, IndicesOutOfRange) {
  EXPECT_EQ(code_of_loading(write("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")),
            ErrorCode::bad_input);
  EXPECT_EQ(code_of_loading(write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")),
            ErrorCode::bad_input);
}

TEST_F(BadMeshInput, ZeroAreaAndNoTriangles) {
  EXPECT_EQ(code_of_loading(write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n")),
            ErrorCode::bad_input);
  EXPECT_EQ(code_of_loading(write("points.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\n")),
            ErrorCode::bad_input);
}

TEST_F(BadMeshInput, TruncatedBinaries) {
  const Mesh box = make_box(1, 1, 1, 3);
  write_ply(box, dir_ / "full.ply");
  std::ifstream in(dir_ / "full.ply", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(code_of_loading(write("cut.ply", bytes.substr(0, bytes.size() / 2))),
            ErrorCode::bad_input);
  auto stl = test::stl_binary_bytes(box);
  stl.resize(stl.size() - 20);
  test::write_bytes(dir_ / "cut.stl", stl);
  EXPECT_EQ(code_of_loading(dir_ / "cut.stl"), ErrorCode::bad_input);
  auto glb = test::glb_bytes(box);
  glb.resize(glb.size() / 2);
  test::write_bytes(dir_ / "cut.glb", glb);
  EXPECT_EQ(code_of_loading(dir_ / "cut.glb"), ErrorCode::bad_input);
}

TEST_F(BadMeshInput, AbsurdHeaderCounts) {
  EXPECT_EQ(
      code_of_loading(write("huge.ply",
                            "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                            "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                            "property list uchar int vertex_indices\nend_header\n")),
      ErrorCode::bad_input);
  EXPECT_EQ(code_of_loading(write("huge.off", "OFF\n900000000 1 0\n0 0 0\n")),
            ErrorCode::bad_input);
  EXPECT_EQ(code_of_loading(write("many.off", "OFF\n3 900000000 0\n0 0 0\n")),
            ErrorCode::too_large);
}

TEST_F(BadMeshInput, OverTheTriangleLimit) {
  const Mesh box = make_box(1, 1, 1, 2);  // 48 triangles
  write_obj(box, dir_ / "box.obj");
  LoadOptions options;
  options.max_triangles = 47;
  EXPECT_EQ(code_of_loading(dir_ / "box.obj", options), ErrorCode::too_large);
  options.max_triangles = 48;
  EXPECT_EQ(load_mesh_file(dir_ / "box.obj", options).mesh.triangles.size(), 48u);
}

TEST_F(BadMeshInput, ValidateMeshInMemory) {
  Mesh m = make_cube();
  m.vertices[0].y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(validate_mesh(m), Error);
  m = make_cube();
  m.triangles[3][1] = 100;
  EXPECT_THROW(validate_mesh(m), Error);
  EXPECT_THROW(validate_mesh(Mesh{}), Error);
}

TEST_F(BadMeshInput, GltfCannotReachOutsideItsFolder) {
  // A buffer URI that climbs out of the folder or is absolute is refused, even from disk.
  const Mesh box = make_box(1, 1, 1, 1);
  std::string json;
  const auto buffer = test::gltf_buffer_and_json(box, "box.bin", json);
  std::filesystem::create_directories(dir_ / "inner");
  test::write_bytes(dir_ / "box.bin", buffer);
  std::string escaping = json;
  escaping.replace(escaping.find("box.bin"), 7, "../box.bin");
  EXPECT_EQ(code_of_loading(write("inner/up.gltf", escaping)), ErrorCode::bad_input);
  std::string absolute = json;
  absolute.replace(absolute.find("box.bin"), 7, (dir_ / "box.bin").string());
  EXPECT_EQ(code_of_loading(write("inner/abs.gltf", absolute)), ErrorCode::bad_input);
}

}  // namespace
}  // namespace vp
