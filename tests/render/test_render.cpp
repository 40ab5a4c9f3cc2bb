// Pictures: PNG round trips, rendered views and sphere maps decode, have their size, are not blank.
#include <gtest/gtest.h>

#include <set>

#include "common/error.h"
#include "mesh/bounding_sphere.h"
#include "mesh/procedural.h"
#include "render/color_map.h"
#include "render/contact_sheet.h"
#include "render/png.h"
#include "render/render_view.h"
#include "render/sphere_map.h"
#include "render/up_axis.h"
#include "sphere/viewpoint_sphere.h"
#include "support/test_paths.h"

namespace vp {
namespace {

std::size_t pixels_unlike(const Image& image, Rgb8 color) {
  std::size_t count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) count += image.at(x, y) != color;
  }
  return count;
}

TEST(Png, RoundTripsInMemoryAndOnDisk) {
  Image image(7, 5);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) {
      image.set(x, y, {static_cast<std::uint8_t>(30 * x), static_cast<std::uint8_t>(50 * y), 7});
    }
  }
  const std::vector<std::uint8_t> bytes = encode_png(image);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes[1], 'P');
  const Image decoded = decode_png(bytes);
  EXPECT_EQ(decoded.width, 7);
  EXPECT_EQ(decoded.height, 5);
  EXPECT_EQ(decoded.rgb, image.rgb);
  const auto path = test::temporary_directory("png") / "pattern.png";
  write_png(image, path);
  EXPECT_EQ(read_png(path).rgb, image.rgb);
}

TEST(Png, RejectsGarbage) {
  const std::vector<std::uint8_t> garbage{0x89, 'P', 'N', 'G', 1, 2, 3};
  EXPECT_THROW(decode_png(garbage), Error);
  EXPECT_THROW(decode_png({}), Error);
}

TEST(ColorMap, RunsFromBlueToRed) {
  EXPECT_EQ(map_color(ColorMap::rainbow, 0.0), (Rgb8{0, 0, 255}));
  EXPECT_EQ(map_color(ColorMap::rainbow, 1.0), (Rgb8{255, 0, 0}));
  EXPECT_EQ(map_color(ColorMap::rainbow, 7.0), (Rgb8{255, 0, 0}));
  EXPECT_EQ(map_color(ColorMap::grey, 0.0), (Rgb8{0, 0, 0}));
  EXPECT_EQ(map_color(ColorMap::grey, 1.0), (Rgb8{255, 255, 255}));
  const std::vector<double> values{2, 4, 3};
  EXPECT_EQ(normalize_range(values), (std::vector<double>{0, 1, 0.5}));
}

TEST(RenderView, ShadedViewDecodesWithTheRequestedSizeAndShowsTheObject) {
  const Mesh mesh = normalize_to_unit_sphere(make_torus(1.0, 0.4, 32, 16));
  const EmbreeScene scene(mesh);
  const Camera camera = make_viewpoint_camera({1.5, -2.0, 1.5}, 160, 120);
  const Image decoded = decode_png(encode_png(render_view(mesh, scene, camera)));
  EXPECT_EQ(decoded.width, 160);
  EXPECT_EQ(decoded.height, 120);
  const std::size_t object = pixels_unlike(decoded, {255, 255, 255});
  EXPECT_GT(object, 160u * 120u / 10);
  EXPECT_LT(object, 160u * 120u);
  EXPECT_EQ(decoded.at(0, 0), (Rgb8{255, 255, 255}));  // the corner is background
}

TEST(UpAxis, NamesRoundTripAndFormatsHaveTheirConventions) {
  for (const UpAxis axis : {UpAxis::plus_x, UpAxis::minus_x, UpAxis::plus_y, UpAxis::minus_y,
                            UpAxis::plus_z, UpAxis::minus_z}) {
    EXPECT_EQ(parse_up_axis(up_axis_name(axis)), axis);
    EXPECT_NEAR(norm(up_vector(axis)), 1.0, 1e-12);
  }
  EXPECT_EQ(parse_up_axis("y"), UpAxis::plus_y);
  EXPECT_EQ(parse_up_axis("-z"), UpAxis::minus_z);
  for (const char* bad : {"", "+", "W", "+W", "++Y", "Y+", "+YY", " Y"}) {
    EXPECT_FALSE(parse_up_axis(bad)) << bad;
  }
  EXPECT_EQ(format_up_axis("stl"), UpAxis::plus_z);
  for (const char* format : {"obj", "off", "ply", "gltf", "glb"}) {
    EXPECT_EQ(format_up_axis(format), UpAxis::plus_y) << format;
  }
}

/// Rows and columns of the picture that show something other than the white background.
std::pair<int, int> object_extent(const Image& image) {
  int rows = 0, columns = 0;
  for (int y = 0; y < image.height; ++y) {
    bool any = false;
    for (int x = 0; x < image.width; ++x) any = any || image.at(x, y) != Rgb8{255, 255, 255};
    rows += any;
  }
  for (int x = 0; x < image.width; ++x) {
    bool any = false;
    for (int y = 0; y < image.height; ++y) any = any || image.at(x, y) != Rgb8{255, 255, 255};
    columns += any;
  }
  return {rows, columns};
}

TEST(RenderView, APoleStandsOnTheUpAxisItIsGiven) {
  // A thin box along Y, seen from +X: upright with +Y up, lying down with the old +Z.
  const Mesh pole = normalize_to_unit_sphere(make_box(0.1, 1.0, 0.1, 1));
  const EmbreeScene scene(pole);
  const auto [rows_y, columns_y] = object_extent(
      render_view(pole, scene, make_viewpoint_camera({3, 0, 0}, 96, 96, 1.0, {0, 1, 0})));
  const auto [rows_z, columns_z] =
      object_extent(render_view(pole, scene, make_viewpoint_camera({3, 0, 0}, 96, 96)));
  EXPECT_GT(rows_y, 4 * columns_y);
  EXPECT_GT(columns_z, 4 * rows_z);
}

TEST(SphereMap, TheUpAxisIsAtTheTopOfBothViews) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  for (const Vec3 up : {Vec3{0, 0, 1}, Vec3{0, 1, 0}, Vec3{-1, 0, 0}}) {
    // Height along the axis, higher is better: red at the top of each disc, blue at the bottom.
    std::vector<double> height(sphere.size());
    for (std::size_t v = 0; v < sphere.size(); ++v)
      height[v] = dot(normalized(sphere.positions[v]), up);
    const int size = 64;
    const Image map =
        render_sphere_map(sphere, height, MeasureSense::higher_is_better, {}, size, up);
    for (const int half : {0, 1}) {
      const Rgb8 top = map.at(half * size + size / 2, size / 2 - size / 3);
      const Rgb8 bottom = map.at(half * size + size / 2, size / 2 + size / 3);
      EXPECT_GT(top[0], top[2]) << "top of view " << half;
      EXPECT_GT(bottom[2], bottom[0]) << "bottom of view " << half;
    }
  }
}

TEST(RenderView, ColoursByTriangleAndVertexFields) {
  const Mesh mesh = normalize_to_unit_sphere(make_icosphere(2));
  const EmbreeScene scene(mesh);
  const Camera camera = make_viewpoint_camera({0, -3, 0}, 96, 72);
  std::vector<double> by_height(mesh.vertices.size());
  for (std::size_t v = 0; v < by_height.size(); ++v) by_height[v] = mesh.vertices[v].z;
  RenderOptions options;
  options.vertex_values = by_height;
  options.shade = false;
  const Image image = render_view(mesh, scene, camera, options);
  // Unshaded rainbow by height: red-dominant at the top of the sphere, blue-dominant at the bottom.
  const Rgb8 top = image.at(48, 36 - 25);
  const Rgb8 bottom = image.at(48, 36 + 25);
  EXPECT_GT(top[0], top[2]);
  EXPECT_GT(bottom[2], bottom[0]);
  std::vector<double> by_triangle(mesh.triangles.size(), 0.0);
  by_triangle[0] = 1;
  options.vertex_values = {};
  options.triangle_values = by_triangle;
  options.color_map = ColorMap::grey;
  std::set<Rgb8> colours;
  const Image grey = render_view(mesh, scene, camera, options);
  for (int y = 0; y < grey.height; ++y) {
    for (int x = 0; x < grey.width; ++x) colours.insert(grey.at(x, y));
  }
  EXPECT_TRUE(colours.count({0, 0, 0}));  // triangles of value 0 are black, unshaded
}

TEST(SphereMap, TwoViewsColouredWithMarks) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  std::vector<double> values(sphere.size());
  for (std::size_t v = 0; v < sphere.size(); ++v) values[v] = sphere.positions[v].z;
  const std::vector<std::uint32_t> marked{nearest_viewpoint(sphere, {0, -1, 0})};
  const Image map = render_sphere_map(sphere, values, MeasureSense::higher_is_better, marked, 100);
  const Image decoded = decode_png(encode_png(map));
  EXPECT_EQ(decoded.width, 200);
  EXPECT_EQ(decoded.height, 100);
  EXPECT_EQ(decoded.at(0, 0), (Rgb8{255, 255, 255}));
  EXPECT_EQ(decoded.at(50, 50), (Rgb8{0, 0, 0}));   // the mark at -Y, centre of the first view
  EXPECT_NE(decoded.at(150, 50), (Rgb8{0, 0, 0}));  // not visible from +Y
  // Higher is better: red near the top (+Z), blue near the bottom.
  const Rgb8 top = decoded.at(50, 10);
  const Rgb8 bottom = decoded.at(50, 90);
  EXPECT_GT(top[0], top[2]);
  EXPECT_GT(bottom[2], bottom[0]);
  const Image flipped = render_sphere_map(sphere, values, MeasureSense::lower_is_better, {}, 100);
  EXPECT_GT(flipped.at(50, 10)[2], flipped.at(50, 10)[0]);
}

TEST(ContactSheet, LaysImagesOutInAGrid) {
  const std::vector<Image> images(5, Image(10, 8, {0, 0, 0}));
  const Image sheet = contact_sheet(images, 3, 2);
  EXPECT_EQ(sheet.width, 3 * 10 + 4 * 2);
  EXPECT_EQ(sheet.height, 2 * 8 + 3 * 2);
  EXPECT_EQ(sheet.at(2, 2), (Rgb8{0, 0, 0}));
  EXPECT_EQ(sheet.at(0, 0), (Rgb8{255, 255, 255}));
  EXPECT_EQ(sheet.at(sheet.width - 5, sheet.height - 5), (Rgb8{255, 255, 255}));  // no sixth image
}

}  // namespace
}  // namespace vp
