// The controller node's outputs that are not the torques: the ControllerStatus sample a user
// model and the scripted decoder steer by, and the run summary file batch scripts read. Each
// field is set to a distinct value so that a field copied from the wrong place shows.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include "controller/node/controller_run_summary.h"
#include "controller/node/controller_status_message.h"
#include "robot/robot_model.h"
#include "support/shared_data.h"

namespace mindstep::controller {
namespace {

robot::RobotModel hrp2() {
  return robot::load_robot(test::source_dir() / "models/hrp2/robot.yaml");
}

TEST(ControllerStatusMessage, FsmStateReportsPauseAndStallBeforeThePhase) {
  FsmOutput f;
  f.phase = FsmPhase::MoveToWaypoint;
  EXPECT_EQ(fsm_state(f), msg::FSM_MOVE_TO_WAYPOINT);
  f.stalled = true;
  EXPECT_EQ(fsm_state(f), msg::FSM_STALLED);
  f.paused = true;
  EXPECT_EQ(fsm_state(f), msg::FSM_HOLD);
  f = FsmOutput{};
  EXPECT_EQ(fsm_state(f), msg::FSM_SHIFT_COM);
  f.phase = FsmPhase::MoveToGoal;
  EXPECT_EQ(fsm_state(f), msg::FSM_MOVE_TO_GOAL);
  f.phase = FsmPhase::Done;
  EXPECT_EQ(fsm_state(f), msg::FSM_DONE);
}

TEST(ControllerStatusMessage, EveryFieldComesFromItsOwnSource) {
  const robot::RobotModel model = hrp2();
  ASSERT_GE(model.surfaces.size(), 2u);
  WholeBodyControllerOutput out;
  out.fsm.phase = FsmPhase::MoveToGoal;
  out.fsm.target_state = 3;
  out.fsm.moving_surface = 1;
  out.fsm.waypoint = {0.1, 0.2, 0.3};
  out.fsm.waypoint_height = 0.25;
  out.fsm.threshold_point = {1.1, 1.2, 1.3};
  out.fsm.threshold_normal = {0.0, 0.6, 0.8};
  out.qp.com_error = 0.011;
  out.qp.moving_position_error = 0.022;
  out.qp.moving_orientation_error = 0.033;
  out.qp.solve_time = 0.0015;
  out.qp.iterations = 17;
  out.qp.qp_status = qp::QpStatus::kMaxIterations;
  msg::ControllerStatus s;
  fill_status(out, model, CommandCounts{-1, 7, 2}, s);
  EXPECT_EQ(s.fsm_state(), msg::FSM_MOVE_TO_GOAL);
  EXPECT_EQ(s.plan_state_index(), 3u);
  EXPECT_EQ(s.moving_surface().to_string(), model.surfaces[1].name);
  EXPECT_EQ(s.waypoint()[0], 0.1);
  EXPECT_EQ(s.waypoint()[2], 0.3);
  EXPECT_EQ(s.waypoint_height(), 0.25);
  EXPECT_EQ(s.threshold_point()[1], 1.2);
  EXPECT_EQ(s.threshold_normal()[2], 0.8);
  EXPECT_EQ(s.com_error(), 0.011);
  EXPECT_EQ(s.link_position_error(), 0.022);
  EXPECT_EQ(s.link_orientation_error(), 0.033);
  EXPECT_DOUBLE_EQ(s.solve_time_us(), 1500.0);
  EXPECT_EQ(s.qp_iterations(), 17u);
  EXPECT_EQ(s.qp_status(), static_cast<std::int32_t>(qp::QpStatus::kMaxIterations));
  EXPECT_EQ(s.last_command(), -1);
  EXPECT_EQ(s.commands_applied(), 7u);
  EXPECT_EQ(s.commands_clipped(), 2u);

  out.fsm.moving_surface = -1;  // no moving link outside "Move contact link"
  fill_status(out, model, CommandCounts{}, s);
  EXPECT_EQ(s.moving_surface().to_string(), "");
}

std::map<std::string, std::string> read_key_values(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::map<std::string, std::string> kv;
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(": ");
    if (colon != std::string::npos) kv[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return kv;
}

TEST(ControllerRunSummary, FileHoldsTheCountersThePoseAndTheConfiguration) {
  const robot::RobotModel model = hrp2();
  RunSummary s;
  s.outcome = "stalled";
  s.end_time = 12.5;
  s.ticks = 4;
  s.failures = 1;
  s.relaxed = 2;
  s.bad_states = 3;
  s.commands.applied = 5;
  s.commands.clipped = 1;
  s.tick_sum_us = 10.0;
  s.tick_max_us = 4.0;
  s.qp_iterations_max = 9;
  s.stall_report = "moving link stalled";
  EXPECT_DOUBLE_EQ(s.tick_mean_us(), 2.5);
  WholeBodyControllerOutput out;
  out.fsm.target_state = 2;
  out.fsm.waypoint_height = 0.125;
  FinalPose pose;
  pose.com = {0.5, -0.25, 0.75};
  pose.surfaces = {"LeftSole"};
  pose.surface_positions = {{1.0, 2.0, 3.0}};
  const auto file = std::filesystem::temp_directory_path() / "mindstep_run_summary_test.yaml";
  write_run_summary(file, s, out, pose, "config: {controller: {mode: lockstep}}");
  const auto kv = read_key_values(file);
  std::filesystem::remove(file);
  EXPECT_EQ(kv.at("outcome"), "stalled");
  EXPECT_EQ(kv.at("done_time"), "-1.000000");
  EXPECT_EQ(kv.at("end_time"), "12.500000");
  EXPECT_EQ(kv.at("plan_state"), "2");
  EXPECT_EQ(kv.at("ticks"), "4");
  EXPECT_EQ(kv.at("failures"), "1");
  EXPECT_EQ(kv.at("relaxed"), "2");
  EXPECT_EQ(kv.at("bad_states"), "3");
  EXPECT_EQ(kv.at("commands_applied"), "5");
  EXPECT_EQ(kv.at("commands_clipped"), "1");
  EXPECT_EQ(kv.at("waypoint_height"), "0.125000");
  EXPECT_EQ(kv.at("tick_mean_us"), "2.500");
  EXPECT_EQ(kv.at("qp_iterations_max"), "9");
  EXPECT_EQ(kv.at("com"), "[0.5, -0.25, 0.75]");
  EXPECT_EQ(kv.at("surface_LeftSole"), "[1, 2, 3]");
  EXPECT_EQ(kv.at("stall"), "\"moving link stalled\"");
  EXPECT_EQ(kv.at("config"), "{controller: {mode: lockstep}}");
  EXPECT_THROW(write_run_summary(file / "no_such_folder" / "x", s, out, pose, ""),
               std::runtime_error);
}

TEST(ControllerRunSummary, FinalPoseIsTheModelsCentreOfMassOfTheLastState) {
  const robot::RobotModel model = hrp2();
  dynamics::FloatingBaseState state =
      dynamics::FloatingBaseState::zero(static_cast<Eigen::Index>(model.actuated_joints.size()));
  state.base_position = {0.0, 0.0, 0.65};
  const FinalPose pose = final_pose(model, state, true);
  EXPECT_EQ(pose.surfaces.size(), model.surfaces.size());
  // Zero posture, base 0.65 m up: the CoM is above the ground, near the base, on the sagittal
  // plane (the model is left-right symmetric).
  EXPECT_GT(pose.com.z(), 0.3);
  EXPECT_LT(pose.com.z(), 1.0);
  EXPECT_NEAR(pose.com.y(), 0.0, 1e-6);
  // Nothing measured, or a non-finite state: no pose.
  EXPECT_TRUE(final_pose(model, state, false).surfaces.empty());
  state.joint_positions[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(final_pose(model, state, true).surfaces.empty());
}

TEST(ControllerRunSummary, LogLineSaysHowTheRunEnded) {
  RunSummary s;
  s.outcome = "done";
  s.done_time = 9.5;
  s.ticks = 9500;
  const std::string line = run_summary_line(s, "stair", 4, 5, FinalPose{});
  EXPECT_NE(line.find("summary: done — plan 'stair' state 4/4, done at t = 9.500 s; 9500 ticks"),
            std::string::npos)
      << line;
}

}  // namespace
}  // namespace mindstep::controller
