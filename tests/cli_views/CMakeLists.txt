find_package(nlohmann_json 3 REQUIRED)
vp_test(test_cli_views SOURCES test_cli_views.cpp
        LIBS vp_render vp_mesh nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(test_cli_views viewpoint)
