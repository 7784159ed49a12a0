#include "plan/contact_plan.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>

#include "support/shared_data.h"

namespace mindstep::plans {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

struct World {
  robot::RobotModel robot =
      robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml");
  robot::Scene scene =
      robot::load_scene(mindstep::test::source_dir() / "models/scenes/stair.yaml", robot);
  ContactPlan plan = load_contact_plan(mindstep::test::source_dir() / "models/plans/stair.yaml");
};

std::string validation_error(const World& w, const ContactPlan& plan) {
  try {
    validate_contact_plan(plan, w.robot, w.scene, "stair.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("mindstep_controller_" + std::to_string(::getpid()) + "_" + name);
}

std::string load_error(const std::string& text) {
  const std::filesystem::path file = scratch("plan.yaml");
  std::ofstream(file) << text;
  std::string message;
  try {
    load_contact_plan(file);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  std::filesystem::remove(file);
  return message;
}

TEST(ContactPlan, StairPlanLoadsAndValidates) {
  const World w;
  EXPECT_EQ(w.plan.robot, "hrp2");
  EXPECT_EQ(w.plan.scene, "stair");
  ASSERT_EQ(w.plan.states.size(), 5u);
  EXPECT_NO_THROW(validate_contact_plan(w.plan, w.robot, w.scene));
  // Figure 5: remove left, add left, remove right, add right.
  const TransitionType expected[] = {TransitionType::Initial, TransitionType::RemoveContact,
                                     TransitionType::AddContact, TransitionType::RemoveContact,
                                     TransitionType::AddContact};
  const char* moved[] = {"", "LeftSole", "LeftSole", "RightSole", "RightSole"};
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(w.plan.states[k].transition, expected[k]) << k;
    EXPECT_EQ(w.plan.states[k].moved_surface, moved[k]) << k;
  }
  for (const ContactPlacement& c : w.plan.states.back().contacts) {
    EXPECT_EQ(c.scene_surface, "step_top");
  }
}

TEST(ContactPlan, SaveThenLoadGivesTheSamePlan) {
  const World w;
  const std::filesystem::path file = scratch("roundtrip.yaml");
  save_contact_plan(w.plan, file, "round trip\nsecond line");
  const ContactPlan back = load_contact_plan(file);
  std::filesystem::remove(file);
  EXPECT_EQ(back.plan_id, w.plan.plan_id);
  EXPECT_EQ(back.joint_names, w.plan.joint_names);
  EXPECT_EQ(back.report, w.plan.report);
  ASSERT_EQ(back.states.size(), w.plan.states.size());
  for (std::size_t k = 0; k < back.states.size(); ++k) {
    const PlanState& a = back.states[k];
    const PlanState& b = w.plan.states[k];
    EXPECT_EQ(a.transition, b.transition);
    EXPECT_EQ(a.moved_surface, b.moved_surface);
    ASSERT_EQ(a.contacts.size(), b.contacts.size());
    for (std::size_t c = 0; c < a.contacts.size(); ++c) {
      EXPECT_EQ(a.contacts[c].robot_surface, b.contacts[c].robot_surface);
      EXPECT_NEAR(a.contacts[c].x, b.contacts[c].x, 1e-11);
      EXPECT_NEAR(a.contacts[c].y, b.contacts[c].y, 1e-11);
    }
    EXPECT_LT((a.joint_position - b.joint_position).cwiseAbs().maxCoeff(), 1e-11);
    EXPECT_LT((a.base_position - b.base_position).norm(), 1e-11);
    EXPECT_LT((a.com - b.com).norm(), 1e-11);
    EXPECT_NEAR(std::abs(a.base_orientation.dot(b.base_orientation)), 1.0, 1e-11);
  }
}

TEST(ContactPlan, PlacementPoseLiesOnTheSceneSurfaceFacingIt) {
  const World w;
  const ContactPlacement p{"LeftSole", "step_top", -0.1, 0.05, 0.3};
  const Eigen::Isometry3d pose = placement_pose(w.scene, p);
  const Eigen::Isometry3d surface = w.scene.surface_in_world("step_top");
  const Eigen::Vector3d local = surface.inverse() * pose.translation();
  EXPECT_NEAR(local.x(), -0.1, 1e-12);
  EXPECT_NEAR(local.y(), 0.05, 1e-12);
  EXPECT_NEAR(local.z(), 0.0, 1e-12);
  EXPECT_NEAR(pose.translation().z(), 0.15, 1e-12);  // the step is 0.15 m high
  EXPECT_NEAR(pose.linear().col(2).dot(surface.linear().col(2)), -1.0, 1e-12);
  EXPECT_NEAR(std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)), 0.3, 1e-12);
}

TEST(ContactPlan, UnknownRobotSurfaceNamesStateAndField) {
  World w;
  w.plan.states[2].contacts[1].robot_surface = "LeftHoof";
  EXPECT_THAT(validation_error(w, w.plan),
              AllOf(HasSubstr("stair.yaml"), HasSubstr("states[2].contacts[1]"),
                    HasSubstr("unknown robot surface 'LeftHoof'")));
}

TEST(ContactPlan, UnknownSceneSurfaceNamesStateAndField) {
  World w;
  w.plan.states[4].contacts[0].scene_surface = "roof";
  EXPECT_THAT(validation_error(w, w.plan),
              AllOf(HasSubstr("states[4].contacts[0]"), HasSubstr("unknown scene surface 'roof'")));
}

TEST(ContactPlan, TransitionMustDifferByExactlyTheMovedSurface) {
  {
    World w;  // "remove LeftSole" that keeps it
    w.plan.states[1].contacts = w.plan.states[0].contacts;
    EXPECT_THAT(validation_error(w, w.plan),
                AllOf(HasSubstr("states[1].moved_surface"), HasSubstr("remove LeftSole")));
  }
  {
    World w;  // "add LeftSole" whose other contact moved
    w.plan.states[2].contacts[0].x += 0.05;
    EXPECT_THAT(validation_error(w, w.plan),
                AllOf(HasSubstr("states[2].contacts"), HasSubstr("unchanged")));
  }
  {
    World w;  // "add" naming a surface that is not the one added
    w.plan.states[2].moved_surface = "RightSole";
    EXPECT_THAT(validation_error(w, w.plan), HasSubstr("states[2].moved_surface"));
  }
  {
    World w;  // "add" that also drops a contact
    w.plan.states[4].contacts.erase(w.plan.states[4].contacts.begin());
    EXPECT_THAT(validation_error(w, w.plan), HasSubstr("states[4]"));
  }
}

TEST(ContactPlan, WrongJointCountNamesBothSizes) {
  World w;
  w.plan.states[3].joint_position.conservativeResize(29);
  EXPECT_THAT(validation_error(w, w.plan),
              AllOf(HasSubstr("states[3].joints"), HasSubstr("expected 30"), HasSubstr("got 29")));
}

TEST(ContactPlan, JointOutsideItsLimitsIsNamed) {
  World w;
  w.plan.states[1].joint_position[21] = 3.5;  // LLEG_JOINT3 (knee)
  EXPECT_THAT(validation_error(w, w.plan),
              AllOf(HasSubstr("states[1].joints"), HasSubstr("LLEG_JOINT3")));
}

TEST(ContactPlan, NonFiniteValuesAreRejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  {
    World w;
    w.plan.states[2].com.y() = nan;
    EXPECT_THAT(validation_error(w, w.plan),
                AllOf(HasSubstr("states[2]"), HasSubstr("non-finite")));
  }
  {
    World w;
    w.plan.states[3].joint_position[5] = std::numeric_limits<double>::infinity();
    EXPECT_THAT(validation_error(w, w.plan),
                AllOf(HasSubstr("states[3].joints"), HasSubstr("non-finite")));
  }
  {
    World w;
    w.plan.states[3].contacts[0].yaw = nan;
    EXPECT_THAT(validation_error(w, w.plan),
                AllOf(HasSubstr("states[3].contacts[0]"), HasSubstr("non-finite")));
  }
}

TEST(ContactPlan, FirstStateMustMatchTheSceneInitialContacts) {
  World w;
  w.plan.states[0].contacts[0].scene_surface = "step_top";
  w.plan.states[0].contacts[0].x = 0.0;
  w.plan.states[0].contacts[0].y = 0.0;
  EXPECT_THAT(validation_error(w, w.plan), AllOf(HasSubstr("states[0].contacts"),
                                                 HasSubstr("initial contacts of scene 'stair'")));
}

TEST(ContactPlan, InitialOnlyFirst) {
  World w;
  w.plan.states[0].transition = TransitionType::AddContact;
  EXPECT_THAT(validation_error(w, w.plan), HasSubstr("states[0].transition"));
  World w1;
  w1.plan.states[0].moved_surface = "LeftSole";
  EXPECT_THAT(validation_error(w1, w1.plan), HasSubstr("states[0].moved_surface"));
  World w2;
  w2.plan.states[3].transition = TransitionType::Initial;
  EXPECT_THAT(validation_error(w2, w2.plan),
              AllOf(HasSubstr("states[3].transition"), HasSubstr("only the first")));
}

TEST(ContactPlan, PlacementOutsideTheSceneSurfaceIsRejected) {
  World w;
  w.plan.states[4].contacts[1].x = 0.3;  // step_top is 0.25 m half long
  w.plan.states[4].contacts[0].x = 0.3;
  w.plan.states[3].contacts[0].x = 0.3;
  w.plan.states[2].contacts[1].x = 0.3;
  EXPECT_THAT(validation_error(w, w.plan),
              AllOf(HasSubstr("states[2].contacts[1]"), HasSubstr("outside scene surface")));
}

TEST(ContactPlan, RobotSceneAndJointNamesMustMatch) {
  {
    World w;
    w.plan.scene = "stair_close";
    EXPECT_THAT(validation_error(w, w.plan), HasSubstr("scene"));
  }
  {
    World w;
    std::swap(w.plan.joint_names[0], w.plan.joint_names[1]);
    EXPECT_THAT(validation_error(w, w.plan),
                AllOf(HasSubstr("joint_names"), HasSubstr("first difference at index 0")));
  }
  {
    World w;
    w.plan.states.clear();
    EXPECT_THAT(validation_error(w, w.plan), HasSubstr("at least"));
  }
}

constexpr const char* kSmallPlan = R"(plan_id: p
robot: hrp2
scene: stair
joint_names: [A]
states:
  - transition: initial
    contacts:
      - {robot: LeftSole, scene: floor_top, xy: [0, 0.1]}
    base_position: [0, 0, 0.6]
    base_orientation: [1, 0, 0, 0]
    joints: [0]
    com: [0, 0, 0.8]
)";

TEST(ContactPlanFile, SmallPlanParses) {
  const std::filesystem::path file = scratch("small.yaml");
  std::ofstream(file) << kSmallPlan;
  const ContactPlan plan = load_contact_plan(file);
  std::filesystem::remove(file);
  ASSERT_EQ(plan.states.size(), 1u);
  EXPECT_TRUE(plan.complete);
  EXPECT_DOUBLE_EQ(plan.states[0].contacts[0].y, 0.1);
  EXPECT_DOUBLE_EQ(plan.states[0].contacts[0].yaw, 0.0);
}

TEST(ContactPlanFile, UnknownKeyIsNamedWithItsPath) {
  std::string text = kSmallPlan;
  text.replace(text.find("    com:"), 8, "    comm:");
  EXPECT_THAT(load_error(text),
              AllOf(HasSubstr("plan.yaml"), HasSubstr("states[0]"), HasSubstr("comm")));
  std::string top = kSmallPlan;
  top.replace(top.find("robot: hrp2"), 11, "robots: hrp2");
  EXPECT_THAT(load_error(top), HasSubstr("robots"));
  std::string contact = kSmallPlan;
  contact.replace(contact.find("xy:"), 3, "xz:");
  EXPECT_THAT(load_error(contact), AllOf(HasSubstr("states[0].contacts[0]"), HasSubstr("xz")));
}

TEST(ContactPlanFile, BadValuesAreNamed) {
  std::string word = kSmallPlan;
  word.replace(word.find("initial"), 7, "start");
  EXPECT_THAT(load_error(word),
              AllOf(HasSubstr("states[0].transition"), HasSubstr("unknown transition 'start'")));
  std::string nan = kSmallPlan;
  nan.replace(nan.find("[0, 0, 0.8]"), 11, "[0, .nan, 0.8]");
  EXPECT_THAT(load_error(nan), AllOf(HasSubstr("states[0].com"), HasSubstr("finite")));
  std::string quat = kSmallPlan;
  quat.replace(quat.find("[1, 0, 0, 0]"), 12, "[1, 1, 0, 0]");
  EXPECT_THAT(load_error(quat), AllOf(HasSubstr("base_orientation"), HasSubstr("unit")));
  std::string moved = kSmallPlan;
  moved.replace(moved.find("    contacts:"), 13, "    moved_surface: LeftSole\n    contacts:");
  EXPECT_THAT(load_error(moved), HasSubstr("initial state moves no surface"));
  std::string missing = kSmallPlan;
  missing.erase(missing.find("    joints: [0]\n"), 16);
  EXPECT_THAT(load_error(missing), AllOf(HasSubstr("states[0].joints"), HasSubstr("missing")));
}

}  // namespace
}  // namespace mindstep::plans
