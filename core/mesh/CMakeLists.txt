vp_stage(mesh
  SOURCES mesh.cpp load_mesh.cpp canonical_obj.cpp printable_text.cpp read_off.cpp read_ply.cpp read_stl.cpp weld_vertices.cpp mesh_header_checks.cpp validate_mesh.cpp bounding_sphere.cpp subdivide.cpp adjacency.cpp
          triangle_patches.cpp procedural.cpp write_mesh.cpp
  DEPS vp_common
  PRIVATE_DEPS assimp::assimp)
