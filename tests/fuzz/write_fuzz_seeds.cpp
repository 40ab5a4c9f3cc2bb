// Writes small valid meshes of every format into a folder: the fuzzers' starting points besides
// the hostile corpus of tests/data/bad.
#include <cstdio>
#include <filesystem>

#include "core/mesh_files.h"
#include "mesh/procedural.h"
#include "mesh/write_mesh.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_fuzz_seeds DIR\n");
    return 2;
  }
  namespace fs = std::filesystem;
  const fs::path dir = argv[1];
  fs::create_directories(dir);
  using namespace vp;
  const Mesh shapes[] = {make_cube(), make_box(1, 2, 3, 2), make_icosphere(1)};
  int k = 0;
  for (const Mesh& m : shapes) {
    const std::string n = std::to_string(k++);
    write_obj(m, dir / ("seed" + n + ".obj"));
    write_ply(m, dir / ("seed" + n + "_binary.ply"));
    test::write_text(dir / ("seed" + n + "_ascii.ply"), test::ply_ascii_text(m));
    test::write_text(dir / ("seed" + n + ".off"), test::off_text(m));
    test::write_text(dir / ("seed" + n + "_ascii.stl"), test::stl_ascii_text(m));
    test::write_bytes(dir / ("seed" + n + "_binary.stl"), test::stl_binary_bytes(m));
    test::write_text(dir / ("seed" + n + ".gltf"), test::gltf_embedded_text(m));
    test::write_bytes(dir / ("seed" + n + ".glb"), test::glb_bytes(m));
  }
  // A PLY triangle strip and an OBJ with quads, negative indices and groups.
  test::write_text(dir / "strip.ply",
                   "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                   "property float z\nelement tristrips 1\nproperty list int int vertex_indices\n"
                   "end_header\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n5 0 1 2 -1 3\n");
  test::write_text(dir / "quads.obj",
                   "o quad\ng a\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nvt 0 0\n"
                   "f 1/1/1 2/1/1 3/1/1 4/1/1\nf -1 -2 -3\n");
  return 0;
}
