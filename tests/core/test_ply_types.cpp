// Binary PLY with narrow property types: the header check sizes records from the declared types,
// so char/short coordinates and uchar indices are as valid as floats and ints.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "common/error.h"
#include "mesh/load_mesh.h"
#include "mesh_files.h"

namespace vp {
namespace {

// A disk of `rim` triangles around its centre (few faces per vertex: the records are small).
std::vector<char> disk_ply(int rim, const std::string& coordinate_type) {
  std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex " +
                       std::to_string(rim + 1) + "\nproperty " + coordinate_type + " x\nproperty " +
                       coordinate_type + " y\nproperty " + coordinate_type + " z\nelement face " +
                       std::to_string(rim) +
                       "\nproperty list uchar uchar vertex_indices\nend_header\n";
  std::vector<char> out(header.begin(), header.end());
  const double radius = coordinate_type == "char" ? 100 : 30000;
  for (int v = 0; v <= rim; ++v) {
    const double angle = 2 * std::numbers::pi * v / rim;
    const double xyz[3] = {v == 0 ? 0 : radius * std::cos(angle),
                           v == 0 ? 0 : radius * std::sin(angle), 0};
    for (const double c : xyz) {
      if (coordinate_type == "char")
        test::append_pod(out, static_cast<std::int8_t>(std::lround(c)));
      else
        test::append_pod(out, static_cast<std::int16_t>(std::lround(c)));
    }
  }
  for (int f = 0; f < rim; ++f) {
    for (const int i : {3, 0, 1 + f, 1 + (f + 1) % rim}) {
      test::append_pod(out, static_cast<std::uint8_t>(i));
    }
  }
  return out;
}

TEST(PlyTypes, ShortAndCharCoordinatesLoad) {
  for (const char* type : {"short", "char"}) {
    const std::vector<char> bytes = disk_ply(24, type);
    // From end_header on, fewer bytes than twelve a vertex: what a float-only check demanded.
    const std::string text(bytes.begin(), bytes.end());
    ASSERT_LT(text.size() - text.find("end_header"), 12u * 25u) << type;
    const LoadedMesh loaded =
        load_mesh_memory({reinterpret_cast<const std::byte*>(bytes.data()), bytes.size()}, "ply");
    EXPECT_EQ(loaded.mesh.triangles.size(), 24u) << type;
    EXPECT_EQ(loaded.mesh.vertices.size(), 25u) << type;
    const double radius = std::string(type) == "char" ? 100 : 30000;
    for (const Vec3& v : loaded.mesh.vertices) {
      EXPECT_LE(std::hypot(v.x, v.y), radius + 1) << type;
      EXPECT_EQ(v.z, 0) << type;
    }
  }
}

TEST(PlyTypes, CountsTheNarrowRecordsCannotHoldAreRefused) {
  std::vector<char> bytes = disk_ply(24, "short");
  // Cut inside the vertices: the declared records no longer fit.
  bytes.resize(bytes.size() - 24 * 4 - 6);
  try {
    load_mesh_memory({reinterpret_cast<const std::byte*>(bytes.data()), bytes.size()}, "ply");
    ADD_FAILURE() << "loaded";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::bad_input) << e.what();
  }
}

}  // namespace
}  // namespace vp
