// Hostile inputs too big or too odd to commit: generated here. Each is refused with a typed error,
// in bounded time, without following links out of the model's folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "common/error.h"
#include "core/mesh_files.h"
#include "mesh/load_mesh.h"
#include "mesh/procedural.h"
#include "reliability/bad_corpus.h"
#include "support/run_viewpoint.h"
#include "support/test_paths.h"

namespace vp {
namespace {

std::span<const std::byte> as_bytes(const std::string& s) {
  return {reinterpret_cast<const std::byte*>(s.data()), s.size()};
}

ErrorCode memory_error(const std::string& bytes, const std::string& hint) {
  try {
    load_mesh_memory(as_bytes(bytes), hint);
  } catch (const Error& e) {
    return e.code();
  }
  ADD_FAILURE() << "accepted as " << hint;
  return ErrorCode::internal;
}

ErrorCode file_error(const std::filesystem::path& path) {
  try {
    load_mesh_file(path);
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e.code();
  }
  ADD_FAILURE() << "accepted: " << path;
  return ErrorCode::internal;
}

TEST(PathologicalInput, ControlCharactersInTheFileNameStayOnOneLine) {
  const auto dir = test::temporary_directory("names");
  const auto path = dir / "two\nlines\r\x1b[31m.obj";
  test::write_text(path, "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  EXPECT_EQ(file_error(path), ErrorCode::bad_input);
  const auto r = test::run_viewpoint("analyze " + test::shell_quote(path.string()) +
                                     " --viewpoints 12 --resolution 32x24");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
}

TEST(PathologicalInput, DeeplyNestedJsonIsRefused) {
  for (const std::size_t depth : {1000u, 200000u}) {
    std::string nested = R"({"asset":{"version":"2.0"},"extras":)";
    nested.append(depth, '[').append(depth, ']').append("}");
    EXPECT_EQ(memory_error(nested, "gltf"), ErrorCode::bad_input) << depth;
    std::string objects = R"({"asset":{"version":"2.0"},"extras":)";
    for (std::size_t i = 0; i < depth; ++i) objects += R"({"a":)";
    objects.append("0").append(depth, '}').append("}");
    EXPECT_EQ(memory_error(objects, "gltf"), ErrorCode::bad_input) << depth;
  }
}

TEST(PathologicalInput, HugePolygonTakesBoundedTime) {
  // One face of 200 000 corners: a quadratic triangulation would not finish.
  std::string obj;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double a = 6.283185307179586 * i / n;
    obj.append("v ").append(std::to_string(std::cos(a))).append(" ");
    obj.append(std::to_string(std::sin(a))).append(" 0\n");
  }
  obj += "f";
  for (int i = 1; i <= n; ++i) obj.append(" ").append(std::to_string(i));
  obj += "\n";
  const auto start = std::chrono::steady_clock::now();
  try {
    const auto loaded = load_mesh_memory(as_bytes(obj), "obj");
    EXPECT_GT(loaded.mesh.triangles.size(), 0u);
  } catch (const Error& e) {
    EXPECT_NE(e.code(), ErrorCode::internal) << e.what();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(60));
}

TEST(PathologicalInput, MegabytesOfGarbageUnderEveryHint) {
  std::string garbage(4 << 20, '\0');
  std::uint32_t x = 12345;
  for (auto& c : garbage) {
    x = x * 1664525u + 1013904223u;
    c = static_cast<char>(x >> 24);
  }
  for (const char* hint : {"obj", "off", "ply", "stl", "gltf", "glb", ""}) {
    const ErrorCode code = memory_error(garbage, hint);
    // (too_large: random bytes 80..83 read as a binary STL's triangle count.)
    EXPECT_TRUE(code == ErrorCode::bad_input || code == ErrorCode::unsupported_format ||
                code == ErrorCode::too_large)
        << hint;
  }
  // A single line of a million digits, and a million blank lines.
  std::string digits = "v ";
  digits.append(1 << 20, '7').append(" 0 0\n");
  EXPECT_EQ(memory_error(digits, "obj"), ErrorCode::bad_input);
  EXPECT_EQ(memory_error(std::string(1 << 20, '\n'), "obj"), ErrorCode::bad_input);
}

TEST(PathologicalInput, CountsBeyondSixtyFourBits) {
  EXPECT_EQ(memory_error("OFF\n18446744073709551616 1 0\n0 0 0\n", "off"), ErrorCode::bad_input);
  EXPECT_EQ(memory_error("OFF\n3 18446744073709551617 0\n0 0 0\n", "off"), ErrorCode::bad_input);
}

TEST(PathologicalInput, SiblingSymlinkOutOfTheFolderIsNotFollowed) {
  // model/box.gltf names "box.bin", which is a link to a file outside model/.
  const auto dir = test::temporary_directory("links");
  const Mesh box = make_box(1, 1, 1, 1);
  std::string json;
  const auto buffer = test::gltf_buffer_and_json(box, "box.bin", json);
  std::filesystem::create_directories(dir / "model");
  test::write_bytes(dir / "outside.bin", buffer);
  test::write_text(dir / "model" / "box.gltf", json);
  std::filesystem::create_symlink(dir / "outside.bin", dir / "model" / "box.bin");
  EXPECT_EQ(file_error(dir / "model" / "box.gltf"), ErrorCode::bad_input);
  // The same buffer as a real sibling file loads: the refusal is the link's, not the file's.
  std::filesystem::remove(dir / "model" / "box.bin");
  test::write_bytes(dir / "model" / "box.bin", buffer);
  EXPECT_EQ(load_mesh_file(dir / "model" / "box.gltf").mesh.triangles.size(), box.triangles.size());
}

TEST(PathologicalInput, SpecialFilesAreNotRead) {
  EXPECT_EQ(file_error("/dev/zero"), ErrorCode::bad_input);
  EXPECT_EQ(file_error("/proc/self/mem"), ErrorCode::bad_input);
  const auto dir = test::temporary_directory("special");
  std::filesystem::create_symlink("/dev/urandom", dir / "random.stl");
  EXPECT_EQ(file_error(dir / "random.stl"), ErrorCode::bad_input);
}

}  // namespace
}  // namespace vp
