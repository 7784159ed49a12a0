// The mindstep-planner process. Offline: `plan --scene stair.yaml -o F` writes a plan that loads,
// validates against the robot and scene, and has Figure 5's transitions; a scene without a goal
// is a configuration error. Online (DDS on a private domain): a PlanRequest is answered with a
// ContactPlan, also written to planner.output_file; an unknown scene and a goal on an unknown
// surface are answered with an incomplete, empty plan whose report names the problem.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <thread>

#include "mindstep/msg/ContactPlanPubSubTypes.h"
#include "plan/contact_plan.h"
#include "robot/robot_model.h"
#include "robot/scene.h"
#include "runtime/participant.h"
#include "runtime/reader.h"
#include "runtime/topics.h"
#include "runtime/writer.h"
#include "support/child_process.h"
#include "support/shared_data.h"

using namespace mindstep;

namespace {

constexpr int kDomain = 157;

std::string src(const std::string& rel) { return (test::source_dir() / rel).string(); }

std::filesystem::path temp(const std::string& name) {
  return std::filesystem::temp_directory_path() / name;
}

}  // namespace

TEST(PlannerProcess, OfflinePlanOfTheStair) {
  const auto out = temp("mindstep_planner_offline_stair.yaml");
  std::filesystem::remove(out);
  pid_t p = test::spawn({MINDSTEP_PLANNER_EXE, "plan", "--scene", src("models/scenes/stair.yaml"),
                         "-o", out.string(), "--set",
                         "planner.robot=" + src("models/hrp2/robot.yaml"), "--log-level", "warn"});
  test::Reaper reaper{p};
  ASSERT_EQ(test::stop(p, 0), 0);
  const auto model = robot::load_robot(src("models/hrp2/robot.yaml"));
  const auto scene = robot::load_scene(src("models/scenes/stair.yaml"), model);
  const plans::ContactPlan plan = plans::load_contact_plan(out);
  EXPECT_NO_THROW(plans::validate_contact_plan(plan, model, scene, out.string()));
  EXPECT_TRUE(plan.complete);
  ASSERT_EQ(plan.states.size(), 5u);
  using T = plans::TransitionType;
  const T expected[] = {T::Initial, T::RemoveContact, T::AddContact, T::RemoveContact,
                        T::AddContact};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(plan.states[i].transition, expected[i]) << i;
}

TEST(PlannerProcess, OfflineSceneWithoutGoalIsAConfigurationError) {
  const auto out = temp("mindstep_planner_offline_nogoal.yaml");
  std::filesystem::remove(out);
  pid_t p = test::spawn({MINDSTEP_PLANNER_EXE, "plan", "--scene",
                         src("models/scenes/flat_ground.yaml"), "-o", out.string(), "--set",
                         "planner.robot=" + src("models/hrp2/robot.yaml"), "--log-level", "off"});
  test::Reaper reaper{p};
  EXPECT_EQ(test::stop(p, 0), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(PlannerProcess, AnswersPlanRequestsOverDds) {
  const auto out = temp("mindstep_planner_online.yaml");
  std::filesystem::remove(out);
  const std::string qos = src("deploy/qos/mindstep_qos.xml");
  pid_t p = test::spawn({MINDSTEP_PLANNER_EXE, "--domain", std::to_string(kDomain), "--qos", qos,
                         "--set", "planner.robot=" + src("models/hrp2/robot.yaml"), "--set",
                         "planner.scenes_dir=" + src("models/scenes"), "--set",
                         "planner.output_file=" + out.string(), "--log-level", "warn"});
  test::Reaper reaper{p};
  ASSERT_GT(p, 0);

  runtime::DdsSettings dds;
  dds.domain_id = kDomain;
  dds.qos_file = qos;
  runtime::Participant participant(dds, "planner_test");
  runtime::Writer<msg::PlanRequestPubSubType> requests(participant, runtime::topics::kPlanRequest);
  runtime::Reader<msg::ContactPlanPubSubType> plans(participant, runtime::topics::kContactPlan);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while ((requests.matched() == 0 || plans.matched() == 0) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_GT(requests.matched(), 0) << "the planner did not come up";

  auto ask = [&](msg::PlanRequest r) {
    r.publish_time_ns(0);
    EXPECT_TRUE(requests.write(r));
    msg::ContactPlan plan;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (std::chrono::steady_clock::now() < until) {
      if (plans.wait_take(plan, std::chrono::milliseconds(200)) &&
          plan.plan_id().to_string() == r.request_id().to_string()) {
        return plan;
      }
    }
    ADD_FAILURE() << "no plan for request " << r.request_id().to_string();
    return msg::ContactPlan{};
  };

  msg::PlanRequest stair;
  stair.request_id("stair-1");
  stair.scene("stair");
  stair.use_scene_initial_state(true);
  const msg::ContactPlan plan = ask(stair);
  EXPECT_TRUE(plan.complete()) << plan.report().to_string();
  ASSERT_EQ(plan.states().size(), 5u) << plan.report().to_string();
  EXPECT_EQ(plan.states()[1].transition(), msg::TRANSITION_REMOVE_CONTACT);
  EXPECT_EQ(plan.states()[2].transition(), msg::TRANSITION_ADD_CONTACT);
  EXPECT_EQ(plan.scene().to_string(), "stair");
  // The file written is the same plan.
  const plans::ContactPlan file = plans::load_contact_plan(out);
  ASSERT_EQ(file.states.size(), 5u);
  EXPECT_EQ(file.plan_id, "stair-1");
  for (std::size_t i = 0; i < 5; ++i) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(file.states[i].com[k], plan.states()[i].com()[static_cast<std::size_t>(k)], 1e-9);
    }
  }

  msg::PlanRequest unknown_scene;
  unknown_scene.request_id("nowhere");
  unknown_scene.scene("no_such_scene");
  unknown_scene.use_scene_initial_state(true);
  const msg::ContactPlan a = ask(unknown_scene);
  EXPECT_FALSE(a.complete());
  EXPECT_TRUE(a.states().empty());
  EXPECT_NE(a.report().to_string().find("unknown scene 'no_such_scene'"), std::string::npos)
      << a.report().to_string();

  msg::PlanRequest bad_goal;
  bad_goal.request_id("bad-goal");
  bad_goal.scene("stair");
  bad_goal.use_scene_initial_state(true);
  msg::ContactPlacement g;
  g.robot_surface("LeftSole");
  g.scene_surface("roof_top");
  g.x(0.0);
  g.y(0.0);
  g.yaw(0.0);
  bad_goal.goal_contacts().push_back(g);
  const msg::ContactPlan b = ask(bad_goal);
  EXPECT_FALSE(b.complete());
  EXPECT_NE(b.report().to_string().find("unknown scene surface 'roof_top'"), std::string::npos)
      << b.report().to_string();

  msg::PlanRequest outside;
  outside.request_id("outside");
  outside.scene("stair");
  outside.use_scene_initial_state(true);
  g.scene_surface("step_top");
  g.x(2.0);  // the step top is 0.5 m deep
  outside.goal_contacts().push_back(g);
  const msg::ContactPlan c = ask(outside);
  EXPECT_FALSE(c.complete());
  EXPECT_NE(c.report().to_string().find("outside the surface"), std::string::npos)
      << c.report().to_string();

  EXPECT_EQ(test::stop(p, SIGTERM), 0);
}
