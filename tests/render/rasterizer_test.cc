// Rasterizer against analytic projection: covered areas, occlusion order, near-plane clipping and
// Lambert shading.

#include "render/rasterizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace mindstep::render {
namespace {

const Eigen::Vector3d kBackground(0, 0, 0);

// Camera at the origin looking along +x, z up.
CameraConfig axis_camera(int width = 400, int height = 300, double fov = 60.0) {
  CameraConfig c;
  c.eye = Eigen::Vector3d::Zero();
  c.target = Eigen::Vector3d(1, 0, 0);
  c.width = width;
  c.height = height;
  c.fov_y_deg = fov;
  c.near = 0.01;
  return c;
}

Eigen::Isometry3d at(const Eigen::Vector3d& p) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = p;
  return pose;
}

std::size_t covered(const Image& image) {
  return image.size_in_pixels() - image.count(to_rgb8(kBackground));
}

TEST(Rasterizer, UnitBoxSeenFrontallyCoversItsProjectedArea) {
  const Camera camera(axis_camera());
  for (double distance : {3.0, 5.0, 8.0}) {
    Rasterizer raster(camera);
    raster.clear(kBackground);
    TriangleMesh box;
    box.add_box(at({distance, 0, 0}), {0.5, 0.5, 0.5}, {1, 1, 1});
    raster.draw(box, Light{});
    // Only the front face (x = distance - 0.5) is visible: a square of side f / (d - 0.5) pixels.
    const double side = camera.focal_px() / (distance - 0.5);
    const double expected = side * side;
    const double n = static_cast<double>(covered(raster.image()));
    EXPECT_NEAR(n, expected, 2.0 * side + 4.0) << "distance " << distance;
    // The square is centred: its first and last columns mirror each other about the centre.
    int min_x = camera.width(), max_x = -1;
    for (int y = 0; y < camera.height(); ++y) {
      for (int x = 0; x < camera.width(); ++x) {
        if (!(raster.image().at(x, y) == to_rgb8(kBackground))) {
          min_x = std::min(min_x, x);
          max_x = std::max(max_x, x);
        }
      }
    }
    EXPECT_NEAR(max_x - min_x + 1, side, 1.5);
    EXPECT_NEAR(0.5 * (min_x + max_x + 1), 0.5 * camera.width(), 1.0);
    EXPECT_NEAR(raster.depth_at(camera.width() / 2, camera.height() / 2), distance - 0.5, 1e-4);
  }
}

TEST(Rasterizer, OffAxisBoxLandsWhereItProjects) {
  const Camera camera(axis_camera());
  Rasterizer raster(camera);
  raster.clear(kBackground);
  TriangleMesh box;
  const Eigen::Vector3d centre(6.0, -1.0, 0.8);  // right of and above the axis
  box.add_box(at(centre), {0.1, 0.1, 0.1}, {1, 1, 1});
  raster.draw(box, Light{});
  const Eigen::Vector2d p =
      camera.project_camera(camera.to_camera(centre - Eigen::Vector3d(0.1, 0, 0)));
  EXPECT_GT(p.x(), 0.5 * camera.width());   // -y world is image right
  EXPECT_LT(p.y(), 0.5 * camera.height());  // +z world is image up
  EXPECT_FALSE(raster.image().at(static_cast<int>(p.x()), static_cast<int>(p.y())) ==
               to_rgb8(kBackground));
  EXPECT_TRUE(raster.image().at(camera.width() / 2, camera.height() / 2) == to_rgb8(kBackground));
}

TEST(Rasterizer, NearBoxHidesFarBoxWhateverTheDrawingOrder) {
  const Camera camera(axis_camera());
  TriangleMesh near_box, far_box;
  near_box.add_box(at({3, 0, 0}), {0.2, 0.2, 0.2}, {1, 0, 0});
  far_box.add_box(at({6, 0, 0}), {1.0, 1.0, 1.0}, {0, 0, 1});
  Light light;
  light.direction = Eigen::Vector3d(1, 0, 0);  // head-on: both front faces fully lit
  light.ambient = 0.0;
  light.diffuse = 1.0;
  for (bool near_first : {true, false}) {
    Rasterizer raster(camera);
    raster.clear(kBackground);
    raster.draw(near_first ? near_box : far_box, light);
    raster.draw(near_first ? far_box : near_box, light);
    const int cx = camera.width() / 2, cy = camera.height() / 2;
    EXPECT_EQ(raster.image().at(cx, cy), (Rgb8{255, 0, 0})) << "near first: " << near_first;
    EXPECT_NEAR(raster.depth_at(cx, cy), 2.8, 1e-4);
    // Beside the near box, the far box shows: near box half width = f * 0.2 / 2.8 pixels.
    const int beside = cx + static_cast<int>(camera.focal_px() * 0.2 / 2.8) + 5;
    EXPECT_EQ(raster.image().at(beside, cy), (Rgb8{0, 0, 255}));
    EXPECT_NEAR(raster.depth_at(beside, cy), 5.0, 1e-4);
  }
}

TEST(Rasterizer, ClipsTrianglesBehindTheCameraAtTheNearPlane) {
  // A floor 1 m below the camera extending behind it: everything below the horizon is floor.
  const Camera camera(axis_camera(200, 100));
  Rasterizer raster(camera);
  raster.clear(kBackground);
  TriangleMesh floor;
  floor.add_triangle({-50, -50, -1}, {50, -50, -1}, {50, 50, -1}, {1, 1, 1});
  floor.add_triangle({-50, -50, -1}, {50, 50, -1}, {-50, 50, -1}, {1, 1, 1});
  raster.draw(floor, Light{});
  const Rgb8 bg = to_rgb8(kBackground);
  for (int x = 0; x < camera.width(); ++x) {
    EXPECT_EQ(raster.image().at(x, 10), bg);                        // sky
    EXPECT_FALSE(raster.image().at(x, camera.height() - 1) == bg);  // floor under the camera
  }
  // The bottom row looks down at angle atan((h/2 - 0.5) / f) and meets the floor at depth 1 / tan.
  const double angle = std::atan((0.5 * camera.height() - 0.5) / camera.focal_px());
  const double expected_depth = 1.0 / std::tan(angle);
  EXPECT_NEAR(raster.depth_at(camera.width() / 2, camera.height() - 1), expected_depth,
              1e-3 * expected_depth);
}

TEST(Rasterizer, LambertShadingFollowsTheLightAngle) {
  const Camera camera(axis_camera());
  Light light;
  light.ambient = 0.2;
  light.diffuse = 0.8;
  const double angle = std::numbers::pi / 3.0;  // 60 degrees off the face normal (-x)
  light.direction = Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
  Rasterizer raster(camera);
  raster.clear(kBackground);
  TriangleMesh box;
  box.add_box(at({4, 0, 0}), {0.5, 0.5, 0.5}, {1, 1, 1});
  raster.draw(box, light);
  const Rgb8 expected = to_rgb8(Eigen::Vector3d::Constant(0.2 + 0.8 * std::cos(angle)));
  EXPECT_EQ(raster.image().at(camera.width() / 2, camera.height() / 2), expected);
}

TEST(Rasterizer, LinesAreDepthTested) {
  const Camera camera(axis_camera());
  Rasterizer raster(camera);
  raster.clear(kBackground);
  TriangleMesh box;
  box.add_box(at({4, 0, 0}), {0.5, 0.5, 0.5}, {1, 1, 1});
  raster.draw(box, Light{});
  raster.draw_line({6, 0, -0.2}, {6, 0, 0.2}, {0, 1, 0});  // behind the box
  const int cx = camera.width() / 2, cy = camera.height() / 2;
  EXPECT_FALSE(raster.image().at(cx, cy) == (Rgb8{0, 255, 0}));
  raster.draw_line({2, 0, -0.2}, {2, 0, 0.2}, {0, 1, 0});  // in front of it
  EXPECT_EQ(raster.image().at(cx, cy), (Rgb8{0, 255, 0}));
  EXPECT_NEAR(raster.depth_at(cx, cy), 2.0, 1e-3);
}

TEST(Camera, RejectsBadConfigurations) {
  CameraConfig c = axis_camera();
  c.target = c.eye;
  EXPECT_THROW(Camera{c}, std::invalid_argument);
  c = axis_camera();
  c.up = Eigen::Vector3d(1, 0, 0);
  EXPECT_THROW(Camera{c}, std::invalid_argument);
  c = axis_camera();
  c.fov_y_deg = 180.0;
  EXPECT_THROW(Camera{c}, std::invalid_argument);
  c = axis_camera();
  c.width = 0;
  EXPECT_THROW(Camera{c}, std::invalid_argument);
}

TEST(Camera, FrameBoxKeepsTheBoxInView) {
  Eigen::AlignedBox3d box(Eigen::Vector3d(-0.3, -0.4, 0.0), Eigen::Vector3d(0.9, 0.5, 1.6));
  const Camera camera(frame_box(box, 640, 480, 40.0, -60.0, 15.0));
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i));
    const Eigen::Vector3d c = camera.to_camera(corner);
    ASSERT_GT(c.z(), camera.near());
    const Eigen::Vector2d p = camera.project_camera(c);
    EXPECT_GE(p.x(), 0.0);
    EXPECT_LE(p.x(), 640.0);
    EXPECT_GE(p.y(), 0.0);
    EXPECT_LE(p.y(), 480.0);
  }
  const Eigen::Vector2d centre = camera.project_camera(camera.to_camera(box.center()));
  EXPECT_NEAR(centre.x(), 320.0, 1e-9);
  EXPECT_NEAR(centre.y(), 240.0, 1e-9);
}

}  // namespace
}  // namespace mindstep::render
