#include "controller/fsm.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/shared_data.h"

namespace mindstep::controller {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

struct World {
  robot::RobotModel robot;
  robot::Scene scene;
  plans::ContactPlan plan;
  explicit World(const std::string& name)
      : robot(robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml")),
        scene(robot::load_scene(mindstep::test::source_dir() / "models/scenes" / (name + ".yaml"),
                                robot)),
        plan(plans::load_contact_plan(mindstep::test::source_dir() / "models/plans" /
                                      (name + ".yaml"))) {}
  int surface(const std::string& name) const {
    for (std::size_t i = 0; i < robot.surfaces.size(); ++i) {
      if (robot.surfaces[i].name == name) return static_cast<int>(i);
    }
    return -1;
  }
};

// A scripted stand-in for plant + QP: contacts to be removed unload at a constant rate, the
// moving surface moves towards the FSM's target with a first-order response (speed capped), and
// a surface that reaches its planned placement takes load. `jam` can freeze the moving surface.
class SyntheticRobot {
 public:
  SyntheticRobot(const World& w, double dt) : world_(w), in_(w.robot), dt_(dt) {
    weight_ = w.robot.total_mass() * 9.81;
    for (const plans::ContactPlacement& c : w.plan.states.front().contacts) {
      const int i = w.surface(c.robot_surface);
      in_.surface_position[static_cast<std::size_t>(i)] =
          plans::placement_pose(w.scene, c).translation();
      in_.surface_rotation[static_cast<std::size_t>(i)] =
          plans::placement_pose(w.scene, c).linear();
      in_.normal_force[i] = weight_ / static_cast<double>(w.plan.states.front().contacts.size());
    }
  }
  FsmInput& input() { return in_; }
  double weight() const { return weight_; }
  std::function<bool(const Eigen::Vector3d& p, const FsmOutput& out)> jam;
  double rock = 0.0;  // m: a jammed link rocks up and down this much at 2 Hz instead of resting

  // Advances by one tick answering the FSM's last output.
  void step(const FsmOutput& out) {
    in_.time += dt_;
    in_.com = out.com_target;  // the CoM follows its target at once
    for (auto& v : in_.surface_velocity) v.setZero();
    std::set<int> active;
    for (const ActiveContact& c : out.active_contacts) active.insert(c.robot_surface);
    if (out.phase == FsmPhase::ShiftCom) {
      // The surface to remove is the active one not in the next state.
      const plans::PlanState& next = world_.plan.states[static_cast<std::size_t>(out.target_state)];
      for (int s : active) {
        if (next.find_contact(world_.robot.surfaces[static_cast<std::size_t>(s)].name) == nullptr) {
          in_.normal_force[s] = std::max(0.0, in_.normal_force[s] - weight_ * dt_ / 0.8);
        }
      }
    }
    for (Eigen::Index s = 0; s < in_.normal_force.size(); ++s) {
      if (!active.count(static_cast<int>(s)) && s != out.moving_surface) in_.normal_force[s] = 0.0;
    }
    if (out.moving_surface >= 0) {
      const auto m = static_cast<std::size_t>(out.moving_surface);
      Eigen::Vector3d& p = in_.surface_position[m];
      Eigen::Vector3d v = 4.0 * (out.moving_target_position - p);
      if (v.norm() > 0.5) v *= 0.5 / v.norm();
      if (jam && jam(p, out)) {
        const double w = 2.0 * M_PI * 2.0;
        v = Eigen::Vector3d(0.0, 0.0, rock * w * std::cos(w * in_.time));
      }
      in_.surface_velocity[m] = v;
      in_.surface_rotation[m] = out.moving_target_orientation.toRotationMatrix();
      p += v * dt_;
      const bool touching = (p - out.moving_goal_position).norm() < 0.002;
      in_.normal_force[out.moving_surface] = touching ? 0.3 * weight_ : 0.0;
    }
  }

 private:
  const World& world_;
  FsmInput in_;
  double dt_;
  double weight_ = 0.0;
};

// The plan's initial contacts where it puts them (positions and orientations).
void place_initial_contacts(const World& w, FsmInput& in) {
  for (const plans::ContactPlacement& c : w.plan.states.front().contacts) {
    const auto i = static_cast<std::size_t>(w.surface(c.robot_surface));
    in.surface_position[i] = plans::placement_pose(w.scene, c).translation();
    in.surface_rotation[i] = plans::placement_pose(w.scene, c).linear();
  }
}

// Stands on the initial contacts and forces the first "Shift CoM" ("next step"): the left
// sole's move has begun.
void start_first_move(const World& w, Fsm& fsm, FsmInput& in, FsmOutput& out) {
  place_initial_contacts(w, in);
  fsm.tick(in, out);
  fsm.request_next_step();
  fsm.tick(in, out);
}

// The synthetic robot lands exactly on the goal: no touch-down offsets (those serve the plant).
FsmConfig synthetic_config(FsmConfig c = {}) {
  c.touchdown_depth = 0.0;
  c.touchdown_clearance = 0.0;
  return c;
}

struct Trace {
  std::vector<FsmPhase> phases;                 // collapsed
  std::vector<std::set<std::string>> contacts;  // active set at each phase change
  std::vector<std::string> removed, added;
  double max_moving_z = -1.0;
  int ticks = 0;
};

std::set<std::string> names(const World& w, const FsmOutput& out) {
  std::set<std::string> s;
  for (const ActiveContact& c : out.active_contacts) {
    s.insert(w.robot.surfaces[static_cast<std::size_t>(c.robot_surface)].name + "@" +
             w.scene.surfaces[static_cast<std::size_t>(c.scene_surface)].name);
  }
  return s;
}

Trace run(const World& w, Fsm& fsm, SyntheticRobot& robot, FsmOutput& out, int max_ticks,
          const std::function<void(int, Fsm&, SyntheticRobot&, const FsmOutput&)>& hook = {}) {
  Trace t;
  for (int i = 0; i < max_ticks; ++i) {
    fsm.tick(robot.input(), out);
    robot.input().has_command = false;  // each decoder command is delivered once
    ++t.ticks;
    if (t.phases.empty() || t.phases.back() != out.phase) {
      t.phases.push_back(out.phase);
      t.contacts.push_back(names(w, out));
    }
    if (out.contact_removed >= 0) t.removed.push_back(w.robot.surfaces[out.contact_removed].name);
    if (out.contact_added >= 0) t.added.push_back(w.robot.surfaces[out.contact_added].name);
    if (out.moving_surface >= 0) {
      t.max_moving_z = std::max(
          t.max_moving_z,
          robot.input().surface_position[static_cast<std::size_t>(out.moving_surface)].z());
    }
    if (out.phase == FsmPhase::Done) break;
    if (hook) hook(i, fsm, robot, out);
    robot.step(out);
  }
  return t;
}

TEST(Fsm, WalksTheWholeStairPlan) {
  const World w("stair");
  Fsm fsm(w.plan, w.robot, w.scene, synthetic_config());
  SyntheticRobot robot(w, 0.005);
  FsmOutput out = fsm.make_output();
  int crossings = 0;
  const Trace t =
      run(w, fsm, robot, out, 20000, [&](int, Fsm& f, SyntheticRobot& r, const FsmOutput& o) {
        if (o.threshold_crossed) {
          ++crossings;
          const Eigen::Vector3d& p =
              r.input().surface_position[static_cast<std::size_t>(o.moving_surface)];
          EXPECT_GE(f.waypoint().threshold_distance(p), 0.0);
          // One tick earlier (p - v dt) it had not crossed.
          const Eigen::Vector3d before = p - r.input().surface_velocity[o.moving_surface] * 0.005;
          EXPECT_LT(f.waypoint().threshold_distance(before), 0.0);
        }
        if (o.phase == FsmPhase::MoveToWaypoint) {
          EXPECT_LT((o.moving_target_position - o.waypoint).norm(), 1e-12);
        }
        if (o.phase == FsmPhase::MoveToGoal) {
          EXPECT_LT((o.moving_target_position - o.moving_goal_position).norm(), 1e-12);
        }
        EXPECT_LT(
            (o.com_target - w.plan.states[static_cast<std::size_t>(o.target_state)].com).norm(),
            1e-15);
      });
  ASSERT_EQ(out.phase, FsmPhase::Done) << "stopped after " << t.ticks << " ticks";
  EXPECT_EQ(crossings, 2);
  EXPECT_THAT(t.phases,
              ElementsAre(FsmPhase::ShiftCom, FsmPhase::MoveToWaypoint, FsmPhase::MoveToGoal,
                          FsmPhase::ShiftCom, FsmPhase::MoveToWaypoint, FsmPhase::MoveToGoal,
                          FsmPhase::Done));
  using S = std::set<std::string>;
  const S both_floor{"LeftSole@floor_top", "RightSole@floor_top"};
  const S right{"RightSole@floor_top"};
  const S split{"LeftSole@step_top", "RightSole@floor_top"};
  const S left{"LeftSole@step_top"};
  const S both_step{"LeftSole@step_top", "RightSole@step_top"};
  EXPECT_THAT(t.contacts, ElementsAre(both_floor, right, right, split, left, left, both_step));
  EXPECT_THAT(t.removed, ElementsAre("LeftSole", "RightSole"));
  EXPECT_THAT(t.added, ElementsAre("LeftSole", "RightSole"));
  // The swing foot went higher than the step top on its way via the way-point.
  EXPECT_GT(t.max_moving_z, 0.15 + 0.02);
  EXPECT_EQ(out.target_state, 4);
  EXPECT_EQ(out.moving_surface, -1);
  EXPECT_FALSE(out.stalled);
}

TEST(Fsm, ShiftComWaitsForTheForceToVanish) {
  const World w("stair");
  FsmConfig config;
  config.confirm_time = 0.05;
  Fsm fsm(w.plan, w.robot, w.scene, synthetic_config(config));
  FsmInput in(w.robot);
  const int left = w.surface("LeftSole");
  const int right = w.surface("RightSole");
  in.normal_force[left] = in.normal_force[right] = 280.0;
  FsmOutput out = fsm.make_output();
  fsm.tick(in, out);
  EXPECT_EQ(out.phase, FsmPhase::ShiftCom);
  EXPECT_EQ(out.active_contacts.size(), 2u);
  EXPECT_EQ(out.moving_surface, -1);
  // An unloaded contact under a CoM that has not arrived (3 cm > release_com_distance) is a
  // transient of the force distribution, not a release.
  in.normal_force[left] = 0.0;
  in.com = w.plan.states[1].com + Eigen::Vector3d(0.0, 0.03, 0.0);
  in.time = 0.5;
  fsm.tick(in, out);
  in.time = 0.9;
  fsm.tick(in, out);
  EXPECT_EQ(out.phase, FsmPhase::ShiftCom);
  in.com = w.plan.states[1].com + Eigen::Vector3d(0.0, 0.015, 0.0);
  in.normal_force[left] = 4.0;  // below release_force (5 N) ...
  in.time = 1.0;
  fsm.tick(in, out);
  EXPECT_EQ(out.phase, FsmPhase::ShiftCom);  // ... but not yet for confirm_time
  in.normal_force[left] = 6.0;               // a bounce resets the timer
  in.time = 1.03;
  fsm.tick(in, out);
  in.normal_force[left] = 1.0;
  in.time = 1.06;
  fsm.tick(in, out);
  in.time = 1.10;
  fsm.tick(in, out);
  EXPECT_EQ(out.phase, FsmPhase::ShiftCom);  // 0.04 s < 0.05 s
  in.time = 1.111;
  fsm.tick(in, out);
  EXPECT_EQ(out.phase, FsmPhase::MoveToWaypoint);
  EXPECT_EQ(out.contact_removed, left);
  ASSERT_EQ(out.active_contacts.size(), 1u);
  EXPECT_EQ(out.active_contacts[0].robot_surface, right);
  EXPECT_EQ(out.moving_surface, left);
  // The way-point starts from where the left sole is now (all zero in this input).
  EXPECT_LT(fsm.waypoint().start().norm(), 1e-15);
}

// The support guard of "Shift CoM" (FsmConfig::release_support_margin): with the right sole
// alone to remain, the measured capture point ξ = c + ċ/ω must be 2 cm inside its rectangle
// before the left sole may go, and until then the left sole keeps the share of the weight of a
// moment balance about the rectangle's edge. Expected values computed here from the geometry.
TEST(Fsm, ShiftComKeepsTheLoadUntilTheCapturePointIsOverTheSupport) {
  const World w("stair");
  FsmConfig config;
  config.confirm_time = 0.0;
  Fsm fsm(w.plan, w.robot, w.scene, synthetic_config(config));
  FsmInput in(w.robot);
  const int left = w.surface("LeftSole");
  const int right = w.surface("RightSole");
  place_initial_contacts(w, in);
  const Eigen::Vector3d right_sole = in.surface_position[static_cast<std::size_t>(right)];
  const robot::ContactSurface& sole = w.robot.surface("RightSole");
  const Eigen::Vector3d com = w.plan.states[1].com;  // at the target: no com distance to wait for
  in.com = com;
  in.normal_force[right] = 560.0;
  in.normal_force[left] = 0.0;  // already unloaded by the QP
  // Heading left at 0.3 m/s: the capture point is past the right sole's inner edge.
  in.com_velocity = Eigen::Vector3d(0.0, 0.3, 0.0);
  const double omega = std::sqrt(9.81 / (com.z() - right_sole.z()));
  const Eigen::Vector2d capture = com.head<2>() + in.com_velocity.head<2>() / omega;
  const double inner_edge = right_sole.y() + sole.half_y;
  const double outside = capture.y() - inner_edge;
  ASSERT_GT(outside, 0.0);
  const double lever =
      (in.surface_position[static_cast<std::size_t>(left)].head<2>() - capture).norm();
  FsmOutput out = fsm.make_output();
  for (int k = 0; k < 100; ++k) {
    in.time = 0.01 * k;
    fsm.tick(in, out);
    ASSERT_EQ(out.phase, FsmPhase::ShiftCom) << "tick " << k;
  }
  EXPECT_NEAR(out.support_distance, -outside, 1e-12);
  EXPECT_NEAR(out.release_load_floor, (config.release_support_margin + outside) / lever, 1e-12);
  EXPECT_GT(out.release_load_floor, 0.3);
  // At rest over the sole the nearest edge is the inner one, 6 cm away: no floor, and it goes.
  in.com_velocity.setZero();
  in.time += 0.01;
  fsm.tick(in, out);
  EXPECT_EQ(out.phase, FsmPhase::MoveToWaypoint);
  EXPECT_EQ(out.contact_removed, left);
  EXPECT_EQ(out.release_load_floor, 0.0);

  // A remaining contact that does not face up (here: its frame left unrotated, normal up) makes
  // the ground polygon meaningless: no guard.
  Fsm side(w.plan, w.robot, w.scene, synthetic_config(config));
  in.surface_rotation[static_cast<std::size_t>(right)].setIdentity();
  in.com_velocity = Eigen::Vector3d(0.0, 0.3, 0.0);
  side.tick(in, out);
  EXPECT_EQ(out.phase, FsmPhase::MoveToWaypoint);
}

// The CoM target follows the measured support (FsmConfig::com_support_margin): a remaining sole
// found 5 cm to the right of its placement leaves the plan's CoM 1 cm inside its inner edge; the
// target moves 2 cm further right, to 3 cm inside, and nowhere else.
TEST(Fsm, TheComTargetStaysInsideTheMeasuredSupport) {
  const World w("stair");
  FsmConfig config;
  Fsm fsm(w.plan, w.robot, w.scene, synthetic_config(config));
  FsmInput in(w.robot);
  const int right = w.surface("RightSole");
  place_initial_contacts(w, in);
  in.com = w.plan.states[0].com;
  FsmOutput out = fsm.make_output();
  fsm.tick(in, out);
  const Eigen::Vector3d planned = w.plan.states[1].com;
  // On its placement the sole has the plan's CoM 6 cm inside: the target is the plan's.
  EXPECT_EQ(out.com_target, planned);
  const auto ri = static_cast<std::size_t>(right);
  in.surface_position[ri].y() -= 0.05;
  const double inner_edge = in.surface_position[ri].y() + w.robot.surface("RightSole").half_y;
  ASSERT_NEAR(inner_edge - planned.y(), 0.01, 1e-9);
  in.time = 0.001;
  fsm.tick(in, out);
  EXPECT_NEAR(out.com_target.x(), planned.x(), 1e-12);
  EXPECT_NEAR(out.com_target.y(), inner_edge - config.com_support_margin, 1e-12);
  EXPECT_EQ(out.com_target.z(), planned.z());
  // The release test measures against the moved target.
  EXPECT_NEAR(out.com_error, (in.com - out.com_target).norm(), 1e-12);
}

TEST(Fsm, PauseHoldsAndNextStepForces) {
  const World w("stair");
  Fsm fsm(w.plan, w.robot, w.scene, synthetic_config());
  SyntheticRobot robot(w, 0.005);
  FsmOutput out = fsm.make_output();
  // Pause at once: the shift completes physically, but the FSM must not move on.
  fsm.request_pause();
  for (int i = 0; i < 400; ++i) {
    fsm.tick(robot.input(), out);
    ASSERT_EQ(out.phase, FsmPhase::ShiftCom);
    ASSERT_TRUE(out.paused);
    robot.step(out);
  }
  EXPECT_LT(robot.input().normal_force[w.surface("LeftSole")], 1.0);
  fsm.request_resume();
  fsm.tick(robot.input(), out);
  EXPECT_FALSE(out.paused);
  for (int i = 0; i < 5 && out.phase == FsmPhase::ShiftCom; ++i) {
    robot.step(out);
    fsm.tick(robot.input(), out);
  }
  ASSERT_EQ(out.phase, FsmPhase::MoveToWaypoint);
  // Move a little, then pause: the link target freezes where it is, commands are ignored.
  for (int i = 0; i < 20; ++i) {
    robot.step(out);
    fsm.tick(robot.input(), out);
  }
  fsm.request_pause();
  robot.step(out);
  fsm.tick(robot.input(), out);
  const Eigen::Vector3d held = robot.input().surface_position[w.surface("LeftSole")];
  EXPECT_TRUE(out.paused);
  EXPECT_LT((out.moving_target_position - held).norm(), 1e-15);
  const double height = fsm.waypoint().height();
  robot.step(out);
  robot.input().has_command = true;
  robot.input().command = 1;
  fsm.tick(robot.input(), out);
  EXPECT_EQ(out.command, CommandResult::Paused);
  EXPECT_DOUBLE_EQ(fsm.waypoint().height(), height);
  // The operator's "next step" forces the contact to be added even though the foot is in the air.
  fsm.request_next_step();
  robot.step(out);
  fsm.tick(robot.input(), out);
  EXPECT_TRUE(out.forced);
  EXPECT_EQ(out.contact_added, w.surface("LeftSole"));
  EXPECT_EQ(out.phase, FsmPhase::ShiftCom);
  EXPECT_EQ(out.target_state, 3);
  EXPECT_TRUE(out.paused);  // still paused: next step does not resume
  EXPECT_EQ(out.active_contacts.size(), 2u);
  // Forcing twice more finishes the plan.
  fsm.request_next_step();
  fsm.tick(robot.input(), out);
  EXPECT_EQ(out.phase, FsmPhase::MoveToWaypoint);
  EXPECT_EQ(out.contact_removed, w.surface("RightSole"));
  fsm.request_next_step();
  fsm.tick(robot.input(), out);
  EXPECT_EQ(out.phase, FsmPhase::Done);
  EXPECT_EQ(out.active_contacts.size(), 2u);
  // Further requests are harmless.
  fsm.request_next_step();
  fsm.request_pause();
  fsm.tick(robot.input(), out);
  EXPECT_EQ(out.phase, FsmPhase::Done);
  EXPECT_FALSE(out.forced);
}

// Touch-down on the plant's defaults: a foot resting on its placement but loaded below the
// contact threshold is pressed on harder and harder (the target sinks at touchdown_press_rate, to
// touchdown_max_depth), and the press starts over after the foot leaves the placement.
TEST(Fsm, TouchDownPressesOnUntilTheContactIsLoaded) {
  const World w("stair");
  const FsmConfig config;  // touchdown_depth 0.03 m, press rate 0.05 m/s, max depth 0.15 m
  Fsm fsm(w.plan, w.robot, w.scene, config);
  FsmInput in(w.robot);
  const int left = w.surface("LeftSole");
  const auto li = static_cast<std::size_t>(left);
  FsmOutput out = fsm.make_output();
  start_first_move(w, fsm, in, out);
  ASSERT_EQ(out.phase, FsmPhase::MoveToWaypoint);
  const Eigen::Vector3d goal =
      plans::placement_pose(w.scene, *w.plan.states[2].find_contact("LeftSole")).translation();
  const Eigen::Vector3d n = w.scene.surface_in_world("step_top").linear().col(2);
  const double dt = 1e-3;
  // The sole on its placement, touching with 10 N (between release_force and contact_force).
  in.surface_position[li] = goal;
  in.normal_force[left] = 10.0;
  std::vector<double> depth;
  for (int k = 0; k < 4000; ++k) {
    in.time += dt;
    fsm.tick(in, out);
    ASSERT_EQ(out.phase, FsmPhase::MoveToGoal) << "tick " << k;
    const Eigen::Vector3d offset = out.moving_target_position - goal;
    EXPECT_LT((offset - offset.dot(n) * n).norm(), 1e-12);  // straight beneath the goal
    depth.push_back(-offset.dot(n));
  }
  // Sinks by rate * dt per tick from touchdown_depth on, and stops at touchdown_max_depth.
  EXPECT_NEAR(depth[1] - depth[0], config.touchdown_press_rate * dt, 1e-12);
  EXPECT_NEAR(depth[999], config.touchdown_depth + 1000 * config.touchdown_press_rate * dt,
              2 * config.touchdown_press_rate * dt);
  EXPECT_DOUBLE_EQ(depth.back(), config.touchdown_max_depth);
  for (std::size_t k = 1; k < depth.size(); ++k) ASSERT_GE(depth[k], depth[k - 1]);
  // Off the placement (5 cm along the surface, untouched) it aims above the goal again ...
  in.surface_position[li] = goal + 0.05 * w.scene.surface_in_world("step_top").linear().col(0);
  in.normal_force[left] = 0.0;
  in.time += dt;
  fsm.tick(in, out);
  EXPECT_NEAR((out.moving_target_position - goal).dot(n), config.touchdown_clearance, 1e-12);
  // ... and back on it, the press starts over from touchdown_depth.
  in.surface_position[li] = goal;
  in.time += dt;
  fsm.tick(in, out);
  EXPECT_NEAR(-(out.moving_target_position - goal).dot(n), config.touchdown_depth, 1e-12);
  // Loaded above contact_force, the depth no longer grows, and the contact is established.
  in.normal_force[left] = config.contact_force + 1.0;
  const double before = -(out.moving_target_position - goal).dot(n);
  for (int k = 0; k < 100 && out.phase == FsmPhase::MoveToGoal; ++k) {
    in.time += dt;
    fsm.tick(in, out);
    if (out.phase == FsmPhase::MoveToGoal) {
      EXPECT_DOUBLE_EQ(-(out.moving_target_position - goal).dot(n), before);
    }
  }
  EXPECT_EQ(out.contact_added, left);
}

// A foot that stalls in "to goal" above the surface but near its placement (here 1.5 cm past
// it, 4 cm up, beyond touchdown_radius) is set down where it is, and stays aimed down while it
// stays within 3 touchdown_radius; farther away it is lifted back above the goal.
TEST(Fsm, AFootStalledNearItsGoalIsSetDownWhereItIs) {
  const World w("stair");
  const FsmConfig config;
  Fsm fsm(w.plan, w.robot, w.scene, config);
  FsmInput in(w.robot);
  const int left = w.surface("LeftSole");
  const auto li = static_cast<std::size_t>(left);
  FsmOutput out = fsm.make_output();
  start_first_move(w, fsm, in, out);
  ASSERT_EQ(out.phase, FsmPhase::MoveToWaypoint);
  const Eigen::Vector3d goal =
      plans::placement_pose(w.scene, *w.plan.states[2].find_contact("LeftSole")).translation();
  const Eigen::Isometry3d top = w.scene.surface_in_world("step_top");
  const Eigen::Vector3d n = top.linear().col(2), x = top.linear().col(0);
  in.surface_position[li] = goal + 0.015 * x + 0.04 * n;  // past the threshold plane
  const double dt = 1e-3;
  in.time += dt;
  fsm.tick(in, out);
  ASSERT_EQ(out.phase, FsmPhase::MoveToGoal);
  EXPECT_NEAR((out.moving_target_position - goal).dot(n), config.touchdown_clearance, 1e-12);
  // Held still: stalled after stall_time, and from then on aimed beneath the surface.
  bool stalled = false;
  for (int k = 0; k < 1500 && !stalled; ++k) {
    in.time += dt;
    fsm.tick(in, out);
    stalled = out.stalled;
    if (!stalled) {
      ASSERT_NEAR((out.moving_target_position - goal).dot(n), config.touchdown_clearance, 1e-12);
    }
  }
  ASSERT_TRUE(stalled);
  in.time += dt;  // the tick after the stall is detected
  fsm.tick(in, out);
  EXPECT_NEAR(-(out.moving_target_position - goal).dot(n), config.touchdown_depth, 1e-12);
  // Coming down (progress: no longer stalled) it stays aimed down ...
  in.surface_position[li] = goal + 0.015 * x + 0.005 * n;
  in.time += dt;
  fsm.tick(in, out);
  EXPECT_FALSE(out.stalled);
  EXPECT_LT((out.moving_target_position - goal).dot(n), 0.0);
  // ... and 4 cm off the placement it is lifted back above the goal.
  in.surface_position[li] = goal + 0.04 * x + 0.005 * n;
  in.time += dt;
  fsm.tick(in, out);
  EXPECT_NEAR((out.moving_target_position - goal).dot(n), config.touchdown_clearance, 1e-12);
}

TEST(Fsm, StallIsDetectedAndTheBrainCommandUnblocksIt) {
  // Figure 9: on stair_close the toe meets the step face below its top. The synthetic robot jams
  // the foot there (the QP's collision-avoidance equilibrium) until the way-point is at least
  // 0.16 m high; the user then raises it with +1 commands.
  const World w("stair_close");
  FsmConfig config;
  config.stall_time = 0.5;
  Fsm fsm(w.plan, w.robot, w.scene, synthetic_config(config));
  SyntheticRobot robot(w, 0.005);
  const double face_x = 0.235, top_z = 0.20, toe = 0.125;
  robot.jam = [&](const Eigen::Vector3d& p, const FsmOutput& out) {
    return p.x() + toe >= face_x && p.z() < top_z && out.waypoint_height < 0.16;
  };
  FsmOutput out = fsm.make_output();
  int stall_events = 0, applied = 0;
  double stalled_at = -1.0, jammed_since = -1.0;
  bool user_raising = false;
  const Trace t =
      run(w, fsm, robot, out, 20000, [&](int, Fsm&, SyntheticRobot& r, const FsmOutput& o) {
        if (o.moving_surface >= 0 && jammed_since < 0.0 &&
            r.input().surface_velocity[o.moving_surface].norm() == 0.0 &&
            o.phase == FsmPhase::MoveToWaypoint &&
            r.input().surface_position[o.moving_surface].x() > 0.05) {
          jammed_since = r.input().time;
        }
        if (o.stall_detected) {
          ++stall_events;
          stalled_at = r.input().time;
          user_raising = true;
        }
        if (o.command == CommandResult::Applied) {
          ++applied;
          EXPECT_FALSE(o.waypoint_status.clipped());
        }
        // The user answers the stall with "up" commands, one per tick.
        if (user_raising && o.waypoint_height < 0.17 && r.input().time > stalled_at + 0.2) {
          r.input().has_command = true;  // consumed at the next tick
          r.input().command = +1;
        }
      });
  ASSERT_EQ(out.phase, FsmPhase::Done);
  EXPECT_EQ(stall_events, 1);
  ASSERT_GT(jammed_since, 0.0);
  EXPECT_NEAR(stalled_at - jammed_since, config.stall_time, 0.011);
  EXPECT_GE(applied, 12);  // 0.10 -> 0.16 m at 5 mm per command
  EXPECT_THAT(t.added, ElementsAre("LeftSole", "RightSole"));
  EXPECT_GT(t.max_moving_z, top_z);
}

TEST(Fsm, AFootRockingInPlaceIsStalledAndACommandRestartsTheWindow) {
  // A foot held against a collision constraint still moves: it rocks (here ±1 mm at 2 Hz, up to
  // 12.6 mm/s, above stall_speed) without coming any closer to its way-point. That is a stall.
  // A command moves the target: the stall clears and is judged afresh from there.
  const World w("stair_close");
  FsmConfig config;
  config.stall_time = 0.5;
  Fsm fsm(w.plan, w.robot, w.scene, synthetic_config(config));
  SyntheticRobot robot(w, 0.005);
  robot.rock = 0.001;
  robot.jam = [&](const Eigen::Vector3d& p, const FsmOutput& out) {
    return out.phase == FsmPhase::MoveToWaypoint && p.x() + 0.125 >= 0.235;
  };
  FsmOutput out = fsm.make_output();
  std::vector<double> detections;
  double max_speed_while_stalled = 0.0, commanded_at = -1.0;
  bool cleared_by_command = false;
  double stall_distance_error = 0.0;
  run(w, fsm, robot, out, 2000, [&](int, Fsm&, SyntheticRobot& r, const FsmOutput& o) {
    if (o.stall_detected) detections.push_back(r.input().time);
    if (o.stalled && o.moving_surface >= 0) {
      max_speed_while_stalled =
          std::max(max_speed_while_stalled, r.input().surface_velocity[o.moving_surface].norm());
    }
    // One "up" command 0.3 s after the first stall.
    if (detections.size() == 1 && commanded_at < 0.0 && r.input().time > detections[0] + 0.3) {
      r.input().has_command = true;
      r.input().command = +1;
      commanded_at = r.input().time;
    }
    if (o.command == CommandResult::Applied) cleared_by_command = !o.stalled;
    if (o.phase == FsmPhase::MoveToWaypoint) {
      const Eigen::Vector3d& p =
          r.input().surface_position[static_cast<std::size_t>(o.moving_surface)];
      stall_distance_error =
          std::max(stall_distance_error, std::abs(o.stall_distance - (p - o.waypoint).norm()));
    }
  });
  ASSERT_GE(detections.size(), 2u);
  EXPECT_GT(max_speed_while_stalled, 2.0 * config.stall_speed);  // a speed test would miss it
  EXPECT_TRUE(cleared_by_command);
  // Re-detected one stall_time after the command (it takes effect at the next tick).
  EXPECT_NEAR(detections[1] - commanded_at, config.stall_time, 0.011);
  EXPECT_EQ(out.phase, FsmPhase::MoveToWaypoint);  // still jammed: h = 0.105 m
  // The distance the stall is judged (and reported) by: to the way-point in "to way-point".
  EXPECT_LT(stall_distance_error, 1e-12);
  EXPECT_GT(out.stall_distance, config.stall_distance);
}

TEST(Fsm, CommandsOutsideMoveContactLinkAreIgnored) {
  const World w("stair");
  Fsm fsm(w.plan, w.robot, w.scene, synthetic_config());
  FsmInput in(w.robot);
  in.normal_force.setConstant(200.0);
  FsmOutput out = fsm.make_output();
  in.has_command = true;
  in.command = 1;
  fsm.tick(in, out);
  EXPECT_EQ(out.phase, FsmPhase::ShiftCom);
  EXPECT_EQ(out.command, CommandResult::NotMoving);
  EXPECT_STREQ(command_result_name(out.command), "ignored: not in Move contact link");
  in.has_command = false;
  fsm.tick(in, out);
  EXPECT_EQ(out.command, CommandResult::None);
  fsm.request_next_step();
  fsm.tick(in, out);
  ASSERT_EQ(out.phase, FsmPhase::MoveToWaypoint);
  const double h0 = fsm.waypoint().height();
  in.has_command = true;
  in.command = 1;
  fsm.tick(in, out);
  EXPECT_EQ(out.command, CommandResult::Applied);
  EXPECT_DOUBLE_EQ(fsm.waypoint().height(), h0 + FsmConfig{}.waypoint.height_step);
  EXPECT_DOUBLE_EQ(out.waypoint_height, fsm.waypoint().height());
  in.command = 3;
  fsm.tick(in, out);
  EXPECT_EQ(out.command, CommandResult::Invalid);
  EXPECT_DOUBLE_EQ(fsm.waypoint().height(), h0 + FsmConfig{}.waypoint.height_step);
  for (int i = 0; i < 3; ++i) {
    fsm.request_next_step();
    fsm.tick(in, out);
  }
  ASSERT_EQ(out.phase, FsmPhase::Done);
  in.command = -1;
  fsm.tick(in, out);
  EXPECT_EQ(out.command, CommandResult::NotMoving);
}

TEST(Fsm, RejectsMisSizedInputAndBadConfig) {
  const World w("stair");
  Fsm fsm(w.plan, w.robot, w.scene, synthetic_config());
  FsmInput in(w.robot);
  in.normal_force.resize(2);
  FsmOutput out = fsm.make_output();
  try {
    fsm.tick(in, out);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("2 forces"));
    EXPECT_THAT(e.what(),
                HasSubstr("has " + std::to_string(w.robot.surfaces.size()) + " surfaces"));
  }
  FsmConfig c;
  c.contact_force = 1.0;  // below release_force
  EXPECT_THROW(Fsm(w.plan, w.robot, w.scene, c), std::invalid_argument);
  c = {};
  c.waypoint.height_step = -1.0;
  EXPECT_THROW(Fsm(w.plan, w.robot, w.scene, c), std::invalid_argument);
  c = {};
  c.touchdown_press_rate = -0.01;
  EXPECT_THROW(Fsm(w.plan, w.robot, w.scene, c), std::invalid_argument);
  c = {};
  c.touchdown_max_depth = 0.5 * c.touchdown_depth;  // shallower than the first aim
  try {
    Fsm bad(w.plan, w.robot, w.scene, c);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("FsmConfig.touchdown_max_depth"));
  }
  c = {};
  c.stall_time = 0.0;
  try {
    Fsm bad(w.plan, w.robot, w.scene, c);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("FsmConfig.stall_time"));
  }
  plans::ContactPlan broken = w.plan;
  broken.states[2].moved_surface = "RightSole";
  EXPECT_THROW(Fsm(broken, w.robot, w.scene), std::invalid_argument);
}

// Figure 9 as it failed in a real-time run: the last foot's contact force and speed said
// "established" while the sole rested tilted on the kerb, 7 cm above the tread. Done needs every
// final contact on its placement: a sole on the kerb, or the other sole slipped off its own
// placement, keeps the plan open (and names the surface); both soles placed and loaded end it.
TEST(Fsm, DoneOnlyWithEveryFinalContactOnItsPlacement) {
  const World w("stair_kerb");
  const FsmConfig config;
  Fsm fsm(w.plan, w.robot, w.scene, config);
  FsmInput in(w.robot);
  FsmOutput out = fsm.make_output();
  const std::size_t last = w.plan.states.size() - 1;
  const std::string moved = w.plan.states[last].moved_surface;
  const std::string other = moved == "RightSole" ? "LeftSole" : "RightSole";
  const int m = w.surface(moved), o = w.surface(other);
  const auto placement = [&](const std::string& surface) {
    return plans::placement_pose(w.scene, *w.plan.states[last].find_contact(surface));
  };
  const auto put = [&](int s, const Eigen::Isometry3d& pose, double force) {
    in.surface_position[static_cast<std::size_t>(s)] = pose.translation();
    in.surface_rotation[static_cast<std::size_t>(s)] = pose.linear();
    in.normal_force[s] = force;
  };
  const auto run_for = [&](double seconds) {
    for (int k = 0; k < static_cast<int>(seconds / 1e-3) && out.phase != FsmPhase::Done; ++k) {
      in.time += 1e-3;
      fsm.tick(in, out);
    }
  };
  // Forced ("next step") through every transition but the last, to its "to way-point".
  place_initial_contacts(w, in);
  fsm.tick(in, out);
  while (out.target_state < static_cast<int>(last)) {
    fsm.request_next_step();
    in.time += 1e-3;
    fsm.tick(in, out);
  }
  ASSERT_EQ(out.phase, FsmPhase::MoveToWaypoint);
  ASSERT_EQ(out.moving_surface, m);
  put(o, placement(other), 300.0);
  // Over its goal, untouched: past the threshold plane, "to goal".
  put(m, placement(moved), 0.0);
  run_for(0.01);
  ASSERT_EQ(out.phase, FsmPhase::MoveToGoal);
  // On the kerb: 0.12 m short of the goal, 0.076 m above the tread, pitched 0.35 rad, loaded
  // and still for 2 s.
  Eigen::Isometry3d on_kerb = placement(moved);
  on_kerb.translation() += Eigen::Vector3d(-0.12, 0.0, 0.076);
  on_kerb.linear() = on_kerb.linear() * Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitY());
  put(m, on_kerb, 250.0);
  run_for(2.0);
  EXPECT_EQ(out.phase, FsmPhase::MoveToGoal) << "Done with the sole on the kerb";
  // Flat on the tread but 0.12 m short of its placement: still not done.
  Eigen::Isometry3d short_of = placement(moved);
  short_of.translation().x() -= 0.12;
  put(m, short_of, 250.0);
  run_for(2.0);
  EXPECT_EQ(out.phase, FsmPhase::MoveToGoal) << "Done with the sole off its placement";
  // On its placement, but the other sole slipped 7.6 cm off its own: not done, and it says which.
  put(m, placement(moved), 250.0);
  Eigen::Isometry3d slipped = placement(other);
  slipped.translation() += Eigen::Vector3d(0.031, 0.070, 0.0);
  put(o, slipped, 300.0);
  run_for(2.0);
  EXPECT_EQ(out.phase, FsmPhase::MoveToGoal) << "Done with the other sole off its placement";
  EXPECT_EQ(out.unestablished_surface, o);
  // Within placement_distance, flat, loaded: Done.
  Eigen::Isometry3d near = placement(other);
  near.translation().x() += 0.5 * config.placement_distance;
  put(o, near, 300.0);
  run_for(0.1);
  EXPECT_EQ(out.phase, FsmPhase::Done);
  EXPECT_EQ(out.unestablished_surface, -1);
}

TEST(Fsm, SingleStatePlanIsDoneAtOnce) {
  const World w("stair");
  plans::ContactPlan plan = w.plan;
  plan.states.resize(1);
  Fsm fsm(plan, w.robot, w.scene);
  FsmInput in(w.robot);
  FsmOutput out = fsm.make_output();
  fsm.tick(in, out);
  EXPECT_EQ(out.phase, FsmPhase::Done);
  EXPECT_EQ(out.active_contacts.size(), 2u);
  EXPECT_EQ(out.target_state, 0);
}

}  // namespace
}  // namespace mindstep::controller
