// viewpoint-samples DIR: writes the procedural sample shapes as OBJ files (for `make run`'s first
// start and for demos), one file per shape.
#include <filesystem>
#include <iostream>
#include <utility>

#include "common/error.h"
#include "mesh/procedural.h"
#include "mesh/write_mesh.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: viewpoint-samples DIR\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  try {
    std::filesystem::create_directories(dir);
    const std::pair<const char*, vp::Mesh> shapes[] = {
        {"cube.obj", vp::make_cube()},
        {"box.obj", vp::make_box(1.0, 0.5, 0.25, 4)},
        {"sphere.obj", vp::make_icosphere(3)},
        {"torus.obj", vp::make_torus(1.0, 0.35, 48, 24)},
        {"cylinder.obj", vp::make_cylinder(0.5, 2.0, 48)},
        {"cup.obj", vp::make_cup(1.0, 1.2, 0.1, 48)},
    };
    for (const auto& [name, mesh] : shapes) {
      vp::write_obj(mesh, dir / name);
      std::cout << (dir / name).string() << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "viewpoint-samples: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
