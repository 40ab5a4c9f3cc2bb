// Our STL reader: ASCII and binary forms of one mesh give the same mesh, welded; every cut of a
// valid file is a typed error or a valid mesh; hostile ASCII is refused with a one-line reason.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/error.h"
#include "mesh/load_mesh.h"
#include "mesh/procedural.h"
#include "mesh/read_stl.h"
#include "mesh_files.h"

namespace vp {
namespace {

std::span<const std::byte> as_bytes(std::string_view text) {
  return {reinterpret_cast<const std::byte*>(text.data()), text.size()};
}

ErrorCode code_of(std::string_view bytes) {
  try {
    load_mesh_memory(as_bytes(bytes), "stl");
  } catch (const Error& e) {
    return e.code();
  }
  ADD_FAILURE() << "loaded";
  return ErrorCode::internal;
}

TEST(ReadStl, AsciiAndBinaryFormsLoadIdentical) {
  for (const Mesh& shape :
       {make_box(1.0, 0.5, 0.25, 2), make_torus(1.0, 0.3, 16, 8), make_icosphere(2)}) {
    const std::vector<char> binary = test::stl_binary_bytes(shape);
    const Mesh b = read_stl(as_bytes({binary.data(), binary.size()}));
    // The ASCII form of the floats the binary form holds (17 digits: exact) is the same mesh.
    const std::string ascii = test::stl_ascii_text(b);
    const Mesh a = read_stl(as_bytes(ascii));
    ASSERT_EQ(a.triangles, b.triangles);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    for (std::size_t i = 0; i < a.vertices.size(); ++i) {
      EXPECT_EQ(a.vertices[i].x, b.vertices[i].x);
      EXPECT_EQ(a.vertices[i].y, b.vertices[i].y);
      EXPECT_EQ(a.vertices[i].z, b.vertices[i].z);
    }
    // Corners repeated per facet weld back into the shape's shared vertices; the ASCII form of
    // the shape itself (doubles) gives the same mesh up to float rounding.
    const Mesh c = read_stl(as_bytes(test::stl_ascii_text(shape)));
    ASSERT_EQ(c.triangles, b.triangles);
    EXPECT_EQ(b.vertices.size(), shape.vertices.size());
    for (std::size_t i = 0; i < c.vertices.size(); ++i) {
      EXPECT_LT(norm(c.vertices[i] - b.vertices[i]), 1e-6) << i;
    }
    EXPECT_NEAR(surface_area(b), surface_area(shape), 1e-5 * surface_area(shape));
  }
}

TEST(ReadStl, BinaryHeaderStartingWithSolidIsBinary) {
  const Mesh box = make_box(1, 1, 1, 1);
  const std::vector<char> plain = test::stl_binary_bytes(box);
  std::string binary = "solid exported by a CAD tool, with facet in its name";
  binary.resize(80, ' ');
  binary.append(plain.begin() + 80, plain.end());
  const auto bytes = as_bytes(binary);
  EXPECT_FALSE(stl_is_ascii(bytes));
  EXPECT_EQ(load_mesh_memory(bytes, "stl").mesh.triangles.size(), box.triangles.size());
}

TEST(ReadStl, EveryCutOfAValidFileIsATypedErrorOrAValidMesh) {
  const Mesh box = make_box(1.0, 0.5, 0.25, 1);
  const std::string ascii = test::stl_ascii_text(box);
  const std::vector<char> binary_bytes = test::stl_binary_bytes(box);
  const std::string binary(binary_bytes.begin(), binary_bytes.end());
  for (const std::string* file : {&ascii, &binary}) {
    for (std::size_t n = 0; n < file->size(); ++n) {
      try {
        const LoadedMesh loaded =
            load_mesh_memory(as_bytes(std::string_view(*file).substr(0, n)), "stl");
        // A prefix that loads is a mesh of some of the facets, never of invented ones.
        EXPECT_LE(loaded.mesh.triangles.size(), box.triangles.size()) << n;
        EXPECT_LE(loaded.mesh.vertices.size(), box.vertices.size()) << n;
      } catch (const Error& e) {
        EXPECT_TRUE(e.code() == ErrorCode::bad_input || e.code() == ErrorCode::too_large)
            << n << ": " << e.what();
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << n;
      }
    }
  }
}

TEST(ReadStl, SeveralSolidsUppercaseKeywordsAndPolygonLoops) {
  const std::string text =
      "SOLID one\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 1 0 0\nVERTEX 1 1 0\n"
      "VERTEX 0 1 0\nENDLOOP\nENDFACET\nENDSOLID one\n"
      "solid two\nfacet normal 0 0 1\nouter loop\nvertex 0 0 1\nvertex 1 0 1\nvertex 1 1 1\n"
      "endloop\nendfacet\nendsolid";
  const Mesh mesh = read_stl(as_bytes(text));
  EXPECT_EQ(mesh.triangles.size(), 3u);  // the quad as a fan of two, and one triangle
  EXPECT_EQ(mesh.vertices.size(), 7u);
  EXPECT_NEAR(surface_area(mesh), 1.5, 1e-12);
}

TEST(ReadStl, HostileAsciiIsRefusedWithTheLine) {
  const std::string facet =
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\n"
      "endfacet\n";
  const std::string head = "solid \xff\xfe name\n";
  // A name of any bytes is fine; what follows it must be STL.
  EXPECT_EQ(read_stl(as_bytes(head + facet + "endsolid\n")).triangles.size(), 1u);
  EXPECT_EQ(code_of(head + facet), ErrorCode::bad_input);  // no endsolid
  EXPECT_EQ(code_of(head + facet + "\xc3\x28\x01garbage\nendsolid\n"), ErrorCode::bad_input);
  EXPECT_EQ(code_of("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 zero 0\n"),
            ErrorCode::bad_input);
  EXPECT_EQ(code_of("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                    "endloop\nendfacet\nendsolid\n"),
            ErrorCode::bad_input);  // two corners
  EXPECT_EQ(code_of("solid x\nfacet normal 0 0 1\nouter loop\nvertex nan 0 0\nvertex 1 0 0\n"
                    "vertex 0 1 0\nendloop\nendfacet\nendsolid\n"),
            ErrorCode::bad_input);
  EXPECT_EQ(code_of(head + facet + "endsolid\nsolid again\n"), ErrorCode::bad_input);
  try {
    read_stl(as_bytes("solid x\n\n\nfacet normal 0 0 1\nouter loop\nvertex 1 2\nendloop\n"));
    ADD_FAILURE() << "parsed";
  } catch (const Error& e) {
    // The vertex of line 6 has two coordinates: the third number was due on line 7.
    EXPECT_NE(std::string(e.what()).find("line 7: expected a number, found 'endloop'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace vp
