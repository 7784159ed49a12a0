// Scene-collision velocity dampers: FCL distances and witness points against boxes placed by hand
// relative to the foot, rows against finite differences of the distance along a seeded random
// velocity, contact exclusion, the influence distance and configuration errors.

#include "controller/scene_collision_dampers.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "robot/collision_geometry.h"
#include "robot/robot_model.h"
#include "robot/scene.h"
#include "support/shared_data.h"

namespace mindstep::controller {
namespace {

using ::testing::HasSubstr;

constexpr double kDt = 1e-3;

robot::RobotModel load_hrp2() {
  return robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml");
}

dynamics::FloatingBaseState initial_state(const robot::RobotModel& model,
                                          const robot::Scene& scene) {
  dynamics::FloatingBaseState s =
      dynamics::FloatingBaseState::zero(static_cast<Eigen::Index>(model.actuated_joints.size()));
  s.base_position = scene.base_pose.translation();
  s.base_orientation = Eigen::Quaterniond(scene.base_pose.linear());
  for (std::size_t j = 0; j < model.actuated_joints.size(); ++j) {
    const auto it = scene.posture.find(model.actuated_joints[j]);
    if (it != scene.posture.end()) s.joint_positions[static_cast<Eigen::Index>(j)] = it->second;
  }
  return s;
}

// The state reached from `s` after moving with constant generalized velocity nu for time h
// (world-frame base angular velocity: orientation ← exp(ω h) · orientation).
dynamics::FloatingBaseState advanced(const dynamics::FloatingBaseState& s,
                                     const Eigen::VectorXd& nu, double h) {
  dynamics::FloatingBaseState out = s;
  out.base_position += h * nu.head<3>();
  const Eigen::Vector3d w = nu.segment<3>(3);
  if (w.norm() > 0.0) {
    out.base_orientation =
        Eigen::Quaterniond(Eigen::AngleAxisd(w.norm() * h, w.normalized())) * s.base_orientation;
  }
  out.joint_positions += h * nu.tail(nu.size() - 6);
  out.set_generalized_velocity(nu);
  return out;
}

// The left foot's collision box (the sole box) in the world at the robot's current state.
struct FootBox {
  Eigen::Isometry3d pose;  // box frame -> world
  Eigen::Vector3d half;
};

FootBox left_foot_box(const robot::RobotModel& model, const dynamics::SimbodyRobot& robot) {
  for (const robot::CollisionShape& s : robot::collision_shapes(model, "LLEG_LINK5")) {
    if (s.type == robot::CollisionShape::Type::Box) {
      return {robot.link_pose(robot.link_index("LLEG_LINK5")) * s.origin, s.half_extents};
    }
  }
  throw std::runtime_error("LLEG_LINK5 has no collision box");
}

// A scene with one box `name` of half sizes `half` at `pose` (world), nothing else.
robot::Scene one_box_scene(const std::string& name, const Eigen::Vector3d& half,
                           const Eigen::Isometry3d& pose) {
  robot::Scene scene;
  scene.name = "one_box";
  robot::SceneBody body;
  body.name = name;
  body.half_extents = half;
  body.pose = pose;
  scene.bodies.push_back(body);
  return scene;
}

Eigen::Isometry3d translated(const Eigen::Isometry3d& frame, const Eigen::Vector3d& offset) {
  Eigen::Isometry3d out = frame;
  out.translation() = frame * offset;
  return out;
}

struct SceneCollisionDampersTest : ::testing::Test {
  robot::RobotModel model = load_hrp2();
  robot::Scene stair =
      robot::load_scene(mindstep::test::source_dir() / "models/scenes/stair.yaml", model);
  dynamics::SimbodyRobot robot{model};
  dynamics::FloatingBaseState state = initial_state(model, stair);
  int nv = 0;
  Eigen::MatrixXd C;
  Eigen::VectorXd lower;

  void SetUp() override {
    robot.set_state(state);
    nv = robot.num_velocities();
  }
  int assemble(SceneCollisionDampers& dampers, const SceneCollisionDampers::Exclusions& ex,
               const Eigen::VectorXd& nu) {
    C.setZero(dampers.num_shape_pairs(), nv);
    lower.setZero(dampers.num_shape_pairs());
    return dampers.assemble(robot, nu, kDt, ex, C, lower);
  }
  int surface(const std::vector<robot::ContactSurface>& list, const std::string& name) const {
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (list[i].name == name) return static_cast<int>(i);
    }
    return -1;
  }
};

SceneCollisionConfig foot_only() {
  SceneCollisionConfig c;
  c.links = {"LLEG_LINK5"};
  return c;
}

TEST_F(SceneCollisionDampersTest, FaceToFaceDistanceAndWitnessPointsBelowTheFoot) {
  const FootBox foot = left_foot_box(model, robot);
  const Eigen::Vector3d half_step(0.3, 0.3, 0.075);
  const double gap = 0.02;
  // The step's top face 2 cm below the sole box's bottom face, same orientation.
  const robot::Scene scene = one_box_scene(
      "step", half_step,
      translated(foot.pose, Eigen::Vector3d(0.0, 0.0, -(foot.half.z() + half_step.z() + gap))));
  SceneCollisionDampers dampers(model, robot, scene, foot_only());
  const auto ex = dampers.make_exclusions();
  ASSERT_EQ(assemble(dampers, ex, Eigen::VectorXd::Zero(nv)), 1);
  const auto& info = dampers.row_info(0);
  EXPECT_NEAR(info.distance, gap, 1e-7);
  EXPECT_NEAR(dampers.min_distance(), gap, 1e-7);
  EXPECT_EQ(*info.link, "LLEG_LINK5");
  EXPECT_EQ(*info.body, "step");
  const Eigen::Vector3d down = -foot.pose.linear().col(2);
  EXPECT_LT((info.normal - down).norm(), 1e-6);
  EXPECT_LT((info.body_point - info.link_point - gap * down).norm(), 1e-6);
  // The link's witness point lies on the sole box's bottom face.
  const Eigen::Vector3d p = foot.pose.inverse() * info.link_point;
  EXPECT_NEAR(p.z(), -foot.half.z(), 1e-6);
  EXPECT_LE(std::abs(p.x()), foot.half.x() + 1e-9);
  EXPECT_LE(std::abs(p.y()), foot.half.y() + 1e-9);
}

TEST_F(SceneCollisionDampersTest, FaceToFaceDistanceInFrontOfTheToes) {
  const FootBox foot = left_foot_box(model, robot);
  const Eigen::Vector3d half_step(0.25, 0.5, 0.075);
  const double gap = 0.03;
  const robot::Scene scene = one_box_scene(
      "step", half_step,
      translated(foot.pose, Eigen::Vector3d(foot.half.x() + half_step.x() + gap, 0.0, 0.0)));
  SceneCollisionDampers dampers(model, robot, scene, foot_only());
  const auto ex = dampers.make_exclusions();
  ASSERT_EQ(assemble(dampers, ex, Eigen::VectorXd::Zero(nv)), 1);
  const auto& info = dampers.row_info(0);
  EXPECT_NEAR(info.distance, gap, 1e-7);
  EXPECT_LT((info.normal - foot.pose.linear().col(0)).norm(), 1e-6);
  EXPECT_NEAR((foot.pose.inverse() * info.link_point).x(), foot.half.x(), 1e-6);
}

TEST_F(SceneCollisionDampersTest, EdgeToEdgeDistanceInFrontAndBelow) {
  // The step's top back edge in front of and below the toe's bottom edge: d = hypot(gx, gz).
  const FootBox foot = left_foot_box(model, robot);
  const Eigen::Vector3d half_step(0.25, 0.5, 0.075);
  const double gx = 0.02, gz = 0.015;
  const robot::Scene scene =
      one_box_scene("step", half_step,
                    translated(foot.pose, Eigen::Vector3d(foot.half.x() + half_step.x() + gx, 0.0,
                                                          -(foot.half.z() + half_step.z() + gz))));
  SceneCollisionDampers dampers(model, robot, scene, foot_only());
  const auto ex = dampers.make_exclusions();
  ASSERT_EQ(assemble(dampers, ex, Eigen::VectorXd::Zero(nv)), 1);
  const auto& info = dampers.row_info(0);
  EXPECT_NEAR(info.distance, std::hypot(gx, gz), 1e-7);
  const Eigen::Vector3d n_local = foot.pose.linear().transpose() * info.normal;
  EXPECT_LT((n_local - Eigen::Vector3d(gx, 0.0, -gz) / std::hypot(gx, gz)).norm(), 1e-6);
  const Eigen::Vector3d p = foot.pose.inverse() * info.link_point;
  EXPECT_NEAR(p.x(), foot.half.x(), 1e-6);
  EXPECT_NEAR(p.z(), -foot.half.z(), 1e-6);
}

// A large box whose top face is tilted (normal m, in the foot frame, not along an axis), 2 cm
// under the foot's lowest corner: the nearest feature of the foot is that one corner.
struct TiltedPlane {
  robot::Scene scene;
  Eigen::Vector3d corner_world;  // the foot's nearest corner
  Eigen::Vector3d normal_world;  // m: the plane's outward normal
  double gap = 0.02;
};

TiltedPlane tilted_plane(const FootBox& foot) {
  TiltedPlane t;
  const Eigen::Matrix3d R_local = (Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitX()) *
                                   Eigen::AngleAxisd(-0.35, Eigen::Vector3d::UnitY()))
                                      .toRotationMatrix();
  const Eigen::Vector3d m = R_local.col(2);  // plane normal in the foot frame
  // Lowest corner along m: minimises mᵀ corner.
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double lowest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d c((k & 1 ? 1 : -1) * foot.half.x(), (k & 2 ? 1 : -1) * foot.half.y(),
                            (k & 4 ? 1 : -1) * foot.half.z());
    if (m.dot(c) < lowest) {
      lowest = m.dot(c);
      best = c;
    }
  }
  const Eigen::Vector3d half(0.4, 0.4, 0.1);
  // Box centre: a half height below the plane point straight under the corner.
  const Eigen::Vector3d plane_point = best - t.gap * m;
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
  local.linear() = R_local;
  local.translation() = plane_point - half.z() * m;
  t.scene = one_box_scene("ramp", half, foot.pose * local);
  t.corner_world = foot.pose * best;
  t.normal_world = foot.pose.linear() * m;
  return t;
}

TEST_F(SceneCollisionDampersTest, VertexToTiltedFaceWitnessIsTheLowestCorner) {
  const FootBox foot = left_foot_box(model, robot);
  const TiltedPlane t = tilted_plane(foot);
  SceneCollisionDampers dampers(model, robot, t.scene, foot_only());
  const auto ex = dampers.make_exclusions();
  ASSERT_EQ(assemble(dampers, ex, Eigen::VectorXd::Zero(nv)), 1);
  const auto& info = dampers.row_info(0);
  EXPECT_NEAR(info.distance, t.gap, 1e-7);
  EXPECT_LT((info.link_point - t.corner_world).norm(), 1e-6);
  EXPECT_LT((info.body_point - (t.corner_world - t.gap * t.normal_world)).norm(), 1e-6);
  EXPECT_LT((info.normal + t.normal_world).norm(), 1e-6);
}

TEST_F(SceneCollisionDampersTest, RowMatchesFiniteDifferencesOfTheDistanceAlongARandomVelocity) {
  const FootBox foot = left_foot_box(model, robot);
  const TiltedPlane t = tilted_plane(foot);
  SceneCollisionConfig config = foot_only();
  SceneCollisionDampers dampers(model, robot, t.scene, config);
  const auto ex = dampers.make_exclusions();
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd nu(nv);
    for (int i = 0; i < nv; ++i) nu[i] = (i < 6 ? 0.2 : 0.5) * u(rng);
    const dynamics::FloatingBaseState s0 = advanced(state, nu, 0.0);
    const double h = 1e-4;
    auto distance_at = [&](double time) {
      robot.set_state(advanced(s0, nu, time));
      assemble(dampers, ex, nu);
      return dampers.min_distance();
    };
    auto link_point_velocity_at = [&](double time, const Eigen::Vector3d& local) {
      robot.set_state(advanced(s0, nu, time));
      return Eigen::Vector3d(robot.frame_velocity(robot.link_index("LLEG_LINK5"), local).head<3>());
    };
    const double d_plus = distance_at(h);
    const double d_minus = distance_at(-h);
    const double d_plus2 = distance_at(20 * h);
    const double d_minus2 = distance_at(-20 * h);
    robot.set_state(s0);
    ASSERT_EQ(assemble(dampers, ex, nu), 1) << "trial " << trial;
    const auto info = dampers.row_info(0);
    const double d = info.distance;
    const Eigen::Vector3d local =
        robot.link_pose(robot.link_index("LLEG_LINK5")).inverse() * info.link_point;
    const double c_nu = C.row(0).dot(nu);
    const double row_lower = lower[0];
    // ḋ: central difference of the FCL distance.
    const double d_dot_fd = (d_plus - d_minus) / (2.0 * h);
    EXPECT_NEAR(c_nu, d_dot_fd, 1e-4 * (1.0 + std::abs(d_dot_fd))) << "trial " << trial;
    // J̇ nu of the witness point by differencing its velocity, then the damper law.
    const Eigen::Vector3d jdot_nu =
        (link_point_velocity_at(h, local) - link_point_velocity_at(-h, local)) / (2.0 * h);
    const double di = config.influence_distance, ds = config.safety_distance;
    const double expected =
        std::min((-config.gain * (d - ds) / (di - ds) - d_dot_fd) / kDt + info.normal.dot(jdot_nu),
                 config.max_acceleration);
    EXPECT_NEAR(row_lower, expected, 1e-3 + 1e-6 * std::abs(expected)) << "trial " << trial;
    // d̈ at nudot = 0 is −nᵀ J̇ nu (the face normal is fixed while the corner stays nearest).
    const double h2 = 20 * h;
    const double d_ddot_fd = (d_plus2 - 2.0 * d + d_minus2) / (h2 * h2);
    EXPECT_NEAR(d_ddot_fd, -info.normal.dot(jdot_nu), 2e-2 * (1.0 + std::abs(d_ddot_fd)))
        << "trial " << trial;
  }
}

TEST_F(SceneCollisionDampersTest, PenetratingFootGetsASeparatingRow) {
  // Sole box 3 mm into a box below it: signed distance, n still from the link into the box.
  const FootBox foot = left_foot_box(model, robot);
  const Eigen::Vector3d half_step(0.3, 0.3, 0.075);
  const double depth = 0.003;
  const robot::Scene scene = one_box_scene(
      "step", half_step,
      translated(foot.pose, Eigen::Vector3d(0.0, 0.0, -(foot.half.z() + half_step.z() - depth))));
  SceneCollisionConfig config = foot_only();
  config.max_acceleration = 1e6;  // see the unclipped law
  SceneCollisionDampers dampers(model, robot, scene, config);
  const auto ex = dampers.make_exclusions();
  ASSERT_EQ(assemble(dampers, ex, Eigen::VectorXd::Zero(nv)), 1);
  const auto& info = dampers.row_info(0);
  EXPECT_NEAR(info.distance, -depth, 1e-6);
  EXPECT_NEAR(dampers.min_distance(), -depth, 1e-6);
  EXPECT_LT((info.normal + foot.pose.linear().col(2)).norm(), 1e-6);
  // Moving the foot up (along −n) increases d: C maps a pure upward base velocity to ḋ > 0.
  Eigen::VectorXd up = Eigen::VectorXd::Zero(nv);
  up.head<3>() = foot.pose.linear().col(2);
  EXPECT_NEAR(C.row(0).dot(up), 1.0, 1e-9);
  const double di = config.influence_distance, ds = config.safety_distance;
  const Eigen::Vector3d bias =
      robot
          .frame_bias_acceleration(
              robot.link_index("LLEG_LINK5"),
              robot.link_pose(robot.link_index("LLEG_LINK5")).inverse() * info.link_point)
          .head<3>();
  EXPECT_NEAR(lower[0], -config.gain * (-depth - ds) / (di - ds) / kDt + info.normal.dot(bias),
              1e-6);
}

TEST_F(SceneCollisionDampersTest, ExactlyTouchingBoxesGetTheFaceNormal) {
  // Sole box resting on a box (gap 0, and below FCL's resolution): the witness points coincide
  // and the direction comes from the box face.
  const FootBox foot = left_foot_box(model, robot);
  const Eigen::Vector3d half_step(0.3, 0.3, 0.075);
  for (const double gap : {0.0, 1e-12}) {
    const robot::Scene scene = one_box_scene(
        "step", half_step,
        translated(foot.pose, Eigen::Vector3d(0.0, 0.0, -(foot.half.z() + half_step.z() + gap))));
    SceneCollisionDampers dampers(model, robot, scene, foot_only());
    const auto ex = dampers.make_exclusions();
    ASSERT_EQ(assemble(dampers, ex, Eigen::VectorXd::Zero(nv)), 1) << gap;
    const auto& info = dampers.row_info(0);
    EXPECT_NEAR(info.distance, 0.0, 1e-9) << gap;
    EXPECT_LT((info.normal + foot.pose.linear().col(2)).norm(), 1e-6) << gap;
  }
}

TEST_F(SceneCollisionDampersTest, SolesOnTheFloorAreExcludedWhileTheirContactsAreActive) {
  SceneCollisionDampers dampers(model, robot, stair);
  auto ex = dampers.make_exclusions();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nv);

  // Contacts not excluded: each sole box rests on the floor, d ≈ 0, one row per foot.
  const int rows = assemble(dampers, ex, zero);
  int sole_rows = 0;
  for (int k = 0; k < rows; ++k) {
    const auto& info = dampers.row_info(k);
    EXPECT_EQ(*info.body, "floor") << *info.link;
    if (*info.link == "LLEG_LINK5" || *info.link == "RLEG_LINK5") {
      ++sole_rows;
      EXPECT_NEAR(info.distance, 0.0, 1e-6);
      EXPECT_LT((info.normal - Eigen::Vector3d(0, 0, -1)).norm(), 1e-6) << *info.link;
      EXPECT_GT(lower[k], 0.0);  // inside d_s: the damper asks for separation
    }
  }
  EXPECT_EQ(sole_rows, 2);
  EXPECT_EQ(rows, 2);  // the ankles (6.5 cm up) and the step (26.5 cm ahead) are out of reach

  // The scene's initial contacts excluded: nothing left within d_i.
  ex.clear();
  for (const robot::InitialContact& c : stair.initial_contacts) {
    dampers.exclude_contact(ex, surface(model.surfaces, c.robot_surface),
                            surface(stair.surfaces, c.scene_surface));
  }
  EXPECT_EQ(assemble(dampers, ex, zero), 0);
  EXPECT_GT(dampers.min_distance(), 0.05);
  ASSERT_NE(dampers.closest_pair().link, nullptr);

  // Only the left contact excluded: the right sole's row comes back.
  ex.clear();
  dampers.exclude_contact(ex, surface(model.surfaces, "LeftSole"),
                          surface(stair.surfaces, "floor_top"));
  ASSERT_EQ(assemble(dampers, ex, zero), 1);
  EXPECT_EQ(*dampers.row_info(0).link, "RLEG_LINK5");
  EXPECT_EQ(*dampers.closest_pair().link, "RLEG_LINK5");
  EXPECT_EQ(*dampers.closest_pair().body, "floor");
}

TEST_F(SceneCollisionDampersTest, AFootPutDownOnItsGoalSurfaceIsExcludedFromThatBodyOnly) {
  // A wide step top 2 cm under both soles (as when a foot comes down on it; the floor is gone).
  const FootBox foot = left_foot_box(model, robot);
  robot::Scene scene = one_box_scene(
      "step", Eigen::Vector3d(0.25, 0.5, 0.075),
      translated(foot.pose, Eigen::Vector3d(0.0, 0.0, -(foot.half.z() + 0.075 + 0.02))));
  robot::ContactSurface top;
  top.name = "step_top";
  top.frame = "step";
  top.pose.translation() = Eigen::Vector3d(0, 0, 0.075);
  top.half_x = 0.25;
  top.half_y = 0.5;
  top.friction = 0.7;
  scene.surfaces.push_back(top);
  SceneCollisionDampers dampers(model, robot, scene);
  auto ex = dampers.make_exclusions();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nv);
  ASSERT_EQ(assemble(dampers, ex, zero), 2);
  EXPECT_EQ(*dampers.closest_pair().body, "step");
  EXPECT_NEAR(dampers.min_distance(), 0.02, 1e-6);
  // The controller moves the left sole to step_top: that pair goes, the right foot's stays.
  dampers.exclude_contact(ex, surface(model.surfaces, "LeftSole"), 0);
  EXPECT_TRUE(ex.excluded(dampers.link_slot("LLEG_LINK5"), dampers.body_index("step")));
  EXPECT_FALSE(ex.excluded(dampers.link_slot("RLEG_LINK5"), dampers.body_index("step")));
  ASSERT_EQ(assemble(dampers, ex, zero), 1);
  EXPECT_EQ(*dampers.row_info(0).link, "RLEG_LINK5");
  EXPECT_EQ(*dampers.closest_pair().link, "RLEG_LINK5");
  // And the other way round.
  ex.clear();
  dampers.exclude_contact(ex, surface(model.surfaces, "RightSole"), 0);
  ASSERT_EQ(assemble(dampers, ex, zero), 1);
  EXPECT_EQ(*dampers.row_info(0).link, "LLEG_LINK5");
  EXPECT_EQ(*dampers.closest_pair().link, "LLEG_LINK5");
}

TEST_F(SceneCollisionDampersTest, TheDamperHoldsAFootPushedAgainstTheStepFace) {
  // Figure 9's situation, reduced to one degree of freedom: in the close-step scene the whole
  // robot slides forward (base x only), its left foot 10 cm from the step face, commanded toward
  // a point beyond the face. Each tick takes the acceleration nearest to the command that
  // satisfies the rows (the QP's job, closed form for one row), then integrates semi-implicitly.
  // The discrete damper law gives d_{k+1} − d_s ≥ (d_k − d_s)(1 − Δt ξ/(d_i − d_s)) > 0 as long as
  // the row is not clipped, so the foot must stop short of d_s and never cross it.
  const robot::Scene close =
      robot::load_scene(mindstep::test::source_dir() / "models/scenes/stair_close.yaml", model);
  SceneCollisionConfig config = foot_only();
  SceneCollisionDampers dampers(model, robot, close, config);
  auto ex = dampers.make_exclusions();
  dampers.exclude_contact(ex, surface(model.surfaces, "LeftSole"),
                          surface(close.surfaces, "floor_top"));
  dynamics::FloatingBaseState s = initial_state(model, close);
  Eigen::VectorXd nu = Eigen::VectorXd::Zero(nv);
  double closest = std::numeric_limits<double>::infinity();
  int constrained_ticks = 0;
  for (int k = 0; k < 3000; ++k) {
    s.set_generalized_velocity(nu);
    robot.set_state(s);
    const int rows = assemble(dampers, ex, nu);
    ASSERT_LE(rows, 1);
    closest = std::min(closest, dampers.min_distance());
    const double v = nu[0];
    double a = 5.0 * (0.15 - v);  // toward 0.15 m/s forward, i.e. into the step
    if (rows == 1 && C(0, 0) * a < lower[0]) {
      ASSERT_LT(lower[0], config.max_acceleration) << "clipped row at tick " << k;
      a = lower[0] / C(0, 0);
      ++constrained_ticks;
    }
    nu[0] = v + kDt * a;
    s.base_position.x() += kDt * nu[0];
  }
  EXPECT_GT(constrained_ticks, 100);
  EXPECT_GE(closest, config.safety_distance - 1e-9);
  EXPECT_LT(dampers.min_distance(), config.safety_distance + 2e-3);
  EXPECT_NEAR(nu[0], 0.0, 0.01);  // held
  ASSERT_NE(dampers.closest_pair().link, nullptr);
  EXPECT_EQ(*dampers.closest_pair().link, "LLEG_LINK5");
  EXPECT_EQ(*dampers.closest_pair().body, "step");
}

TEST_F(SceneCollisionDampersTest, ALandingFootMayComeDownOnTheTopButNotHitTheFace) {
  // A step box with its top surface: once 2 cm under the left sole, once 2 cm ahead of its toes.
  const FootBox foot = left_foot_box(model, robot);
  const Eigen::Vector3d half_step(0.25, 0.5, 0.075);
  auto with_top = [&](robot::Scene scene) {
    robot::ContactSurface top;
    top.name = "step_top";
    top.frame = "step";
    top.pose.translation() = Eigen::Vector3d(0, 0, half_step.z());
    top.half_x = half_step.x();
    top.half_y = half_step.y();
    top.friction = 0.7;
    scene.surfaces.push_back(top);
    return scene;
  };
  const robot::Scene below = with_top(one_box_scene(
      "step", half_step,
      translated(foot.pose, Eigen::Vector3d(0.0, 0.0, -(foot.half.z() + half_step.z() + 0.02)))));
  const robot::Scene ahead = with_top(one_box_scene(
      "step", half_step,
      translated(foot.pose, Eigen::Vector3d(foot.half.x() + half_step.x() + 0.02, 0.0, 0.0))));
  const int sole = surface(model.surfaces, "LeftSole");
  for (const robot::Scene* scene : {&below, &ahead}) {
    SceneCollisionDampers dampers(model, robot, *scene, foot_only());
    auto ex = dampers.make_exclusions();
    ASSERT_EQ(assemble(dampers, ex, Eigen::VectorXd::Zero(nv)), 1);
    dampers.allow_landing(ex, sole, 0);
    EXPECT_EQ(ex.landing(dampers.link_slot("LLEG_LINK5"), 0), 0);
    EXPECT_FALSE(ex.excluded(dampers.link_slot("LLEG_LINK5"), 0));
    const int rows = assemble(dampers, ex, Eigen::VectorXd::Zero(nv));
    if (scene == &below) {
      EXPECT_EQ(rows, 0) << "coming down onto the top";
      EXPECT_EQ(dampers.closest_pair().link, nullptr);
    } else {
      EXPECT_EQ(rows, 1) << "toe against the face";
      EXPECT_NEAR(dampers.min_distance(), 0.02, 1e-7);
    }
    // An excluded pair stays excluded.
    ex.clear();
    dampers.exclude_contact(ex, sole, 0);
    dampers.allow_landing(ex, sole, 0);
    EXPECT_TRUE(ex.excluded(dampers.link_slot("LLEG_LINK5"), 0));
    EXPECT_EQ(assemble(dampers, ex, Eigen::VectorXd::Zero(nv)), 0);
  }
}

TEST_F(SceneCollisionDampersTest, PairsBeyondTheInfluenceDistanceYieldNoRow) {
  const FootBox foot = left_foot_box(model, robot);
  const Eigen::Vector3d half_step(0.25, 0.5, 0.075);
  for (const double gap : {0.06, 1.0}) {
    const robot::Scene scene = one_box_scene(
        "step", half_step,
        translated(foot.pose, Eigen::Vector3d(foot.half.x() + half_step.x() + gap, 0.0, 0.0)));
    SceneCollisionDampers dampers(model, robot, scene, foot_only());
    const auto ex = dampers.make_exclusions();
    EXPECT_EQ(assemble(dampers, ex, Eigen::VectorXd::Zero(nv)), 0) << gap;
    // Within the bounding sphere's reach the exact distance, beyond it a lower bound ≥ d_i.
    if (gap < 0.1) {
      EXPECT_NEAR(dampers.min_distance(), gap, 1e-7);
    } else {
      EXPECT_GE(dampers.min_distance(), SceneCollisionConfig{}.influence_distance);
      EXPECT_LE(dampers.min_distance(), gap);
    }
    EXPECT_THROW(dampers.row_info(0), std::out_of_range);
  }
}

TEST_F(SceneCollisionDampersTest, DefaultLinksAreEveryLinkWithAPrimitiveShape) {
  SceneCollisionDampers dampers(model, robot, stair);
  int shapes = 0;
  for (const robot::CollisionShape& s : robot::collision_shapes(model)) {
    if (s.type == robot::CollisionShape::Type::Mesh) continue;
    ++shapes;
    EXPECT_GE(dampers.link_slot(s.link), 0) << s.link;
  }
  EXPECT_EQ(dampers.num_shape_pairs(), shapes * static_cast<int>(stair.bodies.size()));
  EXPECT_EQ(dampers.num_bodies(), 2);
  EXPECT_EQ(dampers.body_index("step"), 1);
  EXPECT_EQ(dampers.body_index("nowhere"), -1);
  EXPECT_GE(dampers.link_slot(model.root_link()), 0);
}

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

TEST_F(SceneCollisionDampersTest, BadConfigurationIsAnErrorNamingTheField) {
  auto with = [&](auto edit) {
    SceneCollisionConfig c;
    edit(c);
    return error_of([&] { SceneCollisionDampers d(model, robot, stair, c); });
  };
  EXPECT_THAT(with([](auto& c) { c.gain = 0.0; }), HasSubstr("SceneCollisionConfig.gain = 0"));
  EXPECT_THAT(with([](auto& c) { c.safety_distance = -0.01; }),
              HasSubstr("SceneCollisionConfig.safety_distance = -0.01"));
  EXPECT_THAT(with([](auto& c) { c.influence_distance = 0.005; }),
              HasSubstr("SceneCollisionConfig.influence_distance = 0.005"));
  EXPECT_THAT(with([](auto& c) { c.max_acceleration = std::nan(""); }),
              HasSubstr("SceneCollisionConfig.max_acceleration"));
  EXPECT_THAT(with([](auto& c) { c.landing_cone = 2.0; }),
              HasSubstr("SceneCollisionConfig.landing_cone = 2"));
  EXPECT_THAT(with([](auto& c) { c.links = {""}; }), HasSubstr("SceneCollisionConfig.links[0]"));
  EXPECT_THAT(with([](auto& c) {
                c.links = {"LLEG_LINK5", "NO_SUCH_LINK"};
              }),
              HasSubstr("SceneCollisionConfig.links[1] = 'NO_SUCH_LINK'"));
  EXPECT_THAT(with([](auto& c) {
                c.links = {"LLEG_LINK5", "LLEG_LINK5"};
              }),
              HasSubstr("listed twice"));
  SceneCollisionDampers dampers(model, robot, stair);
  SceneCollisionDampers::Exclusions foreign;  // not sized by make_exclusions()
  EXPECT_THAT(error_of([&] { assemble(dampers, foreign, Eigen::VectorXd::Zero(nv)); }),
              HasSubstr("exclusion mask"));
  auto ex = dampers.make_exclusions();
  EXPECT_THROW(dampers.exclude_contact(ex, 99, 0), std::out_of_range);
  EXPECT_THROW(dampers.exclude_contact(ex, 0, -1), std::out_of_range);
}

}  // namespace
}  // namespace mindstep::controller
