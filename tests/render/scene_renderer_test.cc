// The robot and its scene rendered from the real model and scene files: where the robot's pixels
// are (against the analytic projection of its vertices), the ground below it, the stair's colour.

#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "render/robot_state_io.h"
#include "robot/robot_model.h"
#include "robot/scene.h"
#include "support/shared_data.h"

namespace mindstep::render {
namespace {

struct World {
  robot::RobotModel robot;
  robot::Scene scene;
};

World load(const std::string& scene_name) {
  const auto root = test::source_dir();
  World w;
  w.robot = robot::load_robot(root / "models/hrp2/robot.yaml");
  w.scene = robot::load_scene(root / "models/scenes" / (scene_name + ".yaml"), w.robot);
  return w;
}

RenderOptions plain_options(const CameraConfig& camera) {
  RenderOptions options;
  options.camera = camera;
  options.supersample = 1;  // exact face colours, no blending at edges
  options.grid.enabled = false;
  return options;
}

// The flat colour the rasterizer gives a face with this outward normal (two-sided: the normal is
// turned toward the camera).
Rgb8 shaded(const Eigen::Vector3d& rgb, Eigen::Vector3d normal, const Light& light,
            const Eigen::Vector3d& to_eye) {
  if (normal.dot(to_eye) < 0.0) normal = -normal;
  const double lambert = std::max(0.0, -normal.dot(light.direction.normalized()));
  return to_rgb8(rgb * (light.ambient + light.diffuse * lambert));
}

TEST(SceneRenderer, HalfSittingRobotOnFlatGroundIsCentredWithGroundBelow) {
  const World w = load("flat_ground");
  const SceneRenderer renderer(w.robot, w.scene);
  EXPECT_EQ(renderer.skipped_mesh_shapes(), 0u);
  const RobotState state = initial_state(w.scene, renderer.tree());
  const CameraConfig config = renderer.default_camera(state.base_pose, state.q, 400, 300, 40.0);
  const RenderOptions options = plain_options(config);
  const Image with_robot = renderer.render(state.base_pose, state.q, options);

  // The same camera without the robot: the pixels that differ are the robot's.
  const Camera camera(config);
  Rasterizer empty(camera);
  empty.clear(options.background);
  empty.draw(renderer.scene_mesh(), options.light);
  const Image& scene_only = empty.image();

  double sum_x = 0.0, sum_y = 0.0;
  std::size_t n = 0;
  int top = config.height;
  for (int y = 0; y < config.height; ++y) {
    for (int x = 0; x < config.width; ++x) {
      if (!(with_robot.at(x, y) == scene_only.at(x, y))) {
        sum_x += x + 0.5;
        sum_y += y + 0.5;
        ++n;
        top = std::min(top, y);
      }
    }
  }
  ASSERT_GT(n, 2000u) << "robot barely visible";
  EXPECT_NEAR(sum_x / n, 0.5 * config.width, 0.15 * config.width);
  EXPECT_NEAR(sum_y / n, 0.5 * config.height, 0.15 * config.height);
  EXPECT_FALSE(with_robot.at(config.width / 2, config.height / 2) ==
               scene_only.at(config.width / 2, config.height / 2))
      << "image centre is not robot";

  // The topmost robot pixel row matches the analytic projection of the robot's vertices.
  TriangleMesh robot_mesh;
  renderer.robot_mesh(state.base_pose, state.q, robot_mesh);
  double min_v = 1e9;
  for (const Triangle& t : robot_mesh.triangles()) {
    for (const Eigen::Vector3d* p : {&t.a, &t.b, &t.c})
      min_v = std::min(min_v, camera.project_camera(camera.to_camera(*p)).y());
  }
  EXPECT_NEAR(top, min_v, 2.0);

  // Below the robot is the floor, in its colour lit from above.
  const Rgb8 floor = shaded(w.scene.body("floor").rgb, Eigen::Vector3d::UnitZ(), options.light,
                            config.eye - Eigen::Vector3d::Zero());
  EXPECT_EQ(with_robot.at(config.width / 2, config.height - 2), floor);
  EXPECT_EQ(with_robot.at(5, config.height - 2), floor);
}

TEST(SceneRenderer, StairSceneShowsTheStairColour) {
  const World stair = load("stair");
  const World flat = load("flat_ground");
  const Eigen::Vector3d step_rgb = stair.scene.body("step").rgb;
  for (const World* w : {&stair, &flat}) {
    const SceneRenderer renderer(w->robot, w->scene);
    const RobotState state = initial_state(w->scene, renderer.tree());
    // Same camera for both scenes: the stair scene's default framing.
    const SceneRenderer stair_renderer(stair.robot, stair.scene);
    const CameraConfig config =
        stair_renderer.default_camera(state.base_pose, state.q, 400, 300, 40.0);
    const RenderOptions options = plain_options(config);
    const Image image = renderer.render(state.base_pose, state.q, options);
    std::size_t step_pixels = 0;
    const Eigen::Vector3d to_eye = config.eye - w->scene.base_pose.translation();
    for (const Eigen::Vector3d n :
         {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()}) {
      for (const Eigen::Vector3d& s : {n, Eigen::Vector3d(-n)}) {
        // Only faces turned toward the camera are visible; their shade is unique per face.
        if (s.dot(to_eye) > 0.0)
          step_pixels += image.count(shaded(step_rgb, s, options.light, to_eye));
      }
    }
    if (w == &stair) {
      EXPECT_GT(step_pixels, 1500u) << "stair colour missing";
    } else {
      EXPECT_EQ(step_pixels, 0u) << "flat ground shows the stair colour";
    }
  }
}

TEST(SceneRenderer, MarkersAndGridAreDrawn) {
  const World w = load("stair");
  const SceneRenderer renderer(w.robot, w.scene);
  const RobotState state = initial_state(w.scene, renderer.tree());
  const CameraConfig config = renderer.default_camera(state.base_pose, state.q, 320, 240, 40.0);
  RenderOptions options = plain_options(config);
  const Eigen::Vector3d waypoint(0.5, 0.4, 0.4);  // in front of the step, left of the robot
  options.spheres.push_back({waypoint, 0.04, {1.0, 0.0, 0.0}});
  options.lines.push_back({{0.3, -0.5, 0.3}, {0.3, 0.5, 0.3}, {0.0, 1.0, 0.0}, 3.0});
  options.light.ambient = 1.0;  // unlit colours: the marker is pure red wherever it shows
  options.light.diffuse = 0.0;
  const Image image = renderer.render(state.base_pose, state.q, options);
  const Camera camera(config);
  const Eigen::Vector2d p = camera.project_camera(camera.to_camera(waypoint));
  EXPECT_EQ(image.at(static_cast<int>(p.x()), static_cast<int>(p.y())), (Rgb8{255, 0, 0}));
  EXPECT_GT(image.count({0, 255, 0}), 50u);

  options.grid.enabled = true;
  options.grid.rgb = Eigen::Vector3d(0.0, 0.0, 1.0);
  const Image with_grid = renderer.render(state.base_pose, state.q, options);
  EXPECT_GT(with_grid.count({0, 0, 255}), 500u);
  EXPECT_EQ(image.count({0, 0, 255}), 0u);
}

TEST(SceneRenderer, SupersampledImageHasTheRequestedSize) {
  const World w = load("stair");
  const SceneRenderer renderer(w.robot, w.scene);
  const RobotState state = initial_state(w.scene, renderer.tree());
  RenderOptions options;
  options.width = 160;
  options.height = 120;
  options.supersample = 3;
  const Image image = renderer.render(state.base_pose, state.q, options);
  EXPECT_EQ(image.width(), 160);
  EXPECT_EQ(image.height(), 120);
  options.supersample = 5;
  EXPECT_THROW(renderer.render(state.base_pose, state.q, options), std::invalid_argument);
}

TEST(SceneRenderer, WrongJointVectorSizeNamesBothSizes) {
  const World w = load("flat_ground");
  const SceneRenderer renderer(w.robot, w.scene);
  TriangleMesh mesh;
  try {
    renderer.robot_mesh(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(3), mesh);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("3"), std::string::npos) << what;
    EXPECT_NE(what.find(std::to_string(renderer.tree().num_actuated())), std::string::npos) << what;
  }
}

// JVRC-1 draws nothing (every shape is a COLLADA mesh, which the renderer skips), so the default
// camera has no drawn bounds to frame; it frames the link frames, which span the robot.
TEST(SceneRenderer, DefaultCameraFramesAMeshOnlyRobot) {
  MINDSTEP_REQUIRE_SHARED(urdf, "models/jvrc1/urdf/jvrc1.urdf");
  const robot::RobotModel jvrc = robot::load_robot_urdf(urdf);
  const SceneRenderer renderer(jvrc, robot::Scene{});
  EXPECT_EQ(renderer.skipped_mesh_shapes(), 35u);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(0.4, -0.2, 0.854);  // PROVENANCE.md: pelvis above the sole
  const auto n = static_cast<Eigen::Index>(jvrc.actuated_joints.size());
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  const CameraConfig config = renderer.default_camera(base, q, 400, 300, 40.0);
  const Camera camera(config);
  std::vector<Eigen::Isometry3d> poses(renderer.tree().num_links());
  renderer.tree().forward(base, q, poses);
  double top = 1e9, bottom = -1e9;
  for (const Eigen::Isometry3d& p : poses) {
    const Eigen::Vector3d c = camera.to_camera(p.translation());
    ASSERT_GT(c.z(), config.near);
    const Eigen::Vector2d px = camera.project_camera(c);
    EXPECT_GT(px.x(), 0.0);
    EXPECT_LT(px.x(), config.width);
    EXPECT_GT(px.y(), 0.0);
    EXPECT_LT(px.y(), config.height);
    top = std::min(top, px.y());
    bottom = std::max(bottom, px.y());
  }
  // Framed, not a speck: the ~1.5-m skeleton spans over a third of the image height.
  EXPECT_GT(bottom - top, config.height / 3.0);
}

TEST(SceneRenderer, DefaultCameraFramesASingleBareLink) {
  const std::filesystem::path urdf = std::filesystem::path(::testing::TempDir()) / "dot.urdf";
  std::ofstream(urdf) << "<robot name='dot'><link name='base'/></robot>";
  const SceneRenderer renderer(robot::load_robot_urdf(urdf), robot::Scene{});
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(1.0, 2.0, 3.0);
  const CameraConfig config = renderer.default_camera(base, Eigen::VectorXd(), 320, 240, 40.0);
  EXPECT_TRUE(config.target.isApprox(base.translation(), 1e-12));
  EXPECT_TRUE(config.eye.allFinite());
  EXPECT_GT((config.eye - config.target).norm(), 0.1);
  EXPECT_NO_THROW(Camera{config});
}

TEST(SceneRenderer, FrameBoxRejectsAPointAndNonFiniteBoxes) {
  const Eigen::Vector3d p(1.0, 2.0, 3.0);
  EXPECT_THROW(frame_box(Eigen::AlignedBox3d(p, p), 320, 240, 40.0, -60.0, 15.0),
               std::invalid_argument);
  const Eigen::Vector3d nan = Eigen::Vector3d::Constant(std::nan(""));
  EXPECT_THROW(frame_box(Eigen::AlignedBox3d(p, nan), 320, 240, 40.0, -60.0, 15.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::render
