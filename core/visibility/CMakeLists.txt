vp_stage(visibility
  SOURCES camera.cpp closest_hit.cpp projected_areas.cpp embree_scene.cpp solid_angle.cpp image_estimator.cpp
          object_estimator.cpp row_arena.cpp row_compaction.cpp tile_packet.cpp visibility.cpp
  DEPS vp_mesh vp_sphere embree TBB::tbb)
