vp_stage(render
  SOURCES image.cpp png.cpp bitmap_font.cpp color_map.cpp render_view.cpp sphere_map.cpp contact_sheet.cpp
          up_axis.cpp
  DEPS vp_visibility vp_sphere
  PRIVATE_DEPS PNG::PNG TBB::tbb)
