// The stair climb over DDS: mindstep-plant and mindstep-controller as separate processes.
// - lockstep: the climb completes, and the same configuration twice gives bit-identical final
//   plant states;
// - real time: plant (1 kHz, wall clock) and controller climb the stair (one climb in at most
//   two runs), and hold the robot standing for 20 s;
// - a plan file naming an unknown scene surface is a configuration error (exit code 2).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/child_process.h"
#include "support/shared_data.h"

namespace {

using Lines = std::map<std::string, std::string>;

Lines read_lines(const std::string& file, char separator) {
  Lines lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    const auto sp = line.find(separator);
    if (sp == std::string::npos) continue;
    std::string value = line.substr(sp + 1);
    if (!value.empty() && value.front() == ' ') value.erase(0, 1);
    lines[line.substr(0, sp)] = value;
  }
  return lines;
}

struct ClimbRun {
  int controller_exit = -1;
  int plant_exit = -1;
  Lines plant;    // final state file
  Lines summary;  // controller summary
};

ClimbRun climb(const std::string& mode, int domain, const std::string& tag,
               const std::vector<std::string>& controller_sets = {}) {
  const auto root = mindstep::test::source_dir();
  const std::string cfg = (root / "deploy/config").string();
  const std::string qos = (root / "deploy/qos/mindstep_qos.xml").string();
  const auto tmp = std::filesystem::temp_directory_path();
  const std::string state_file = (tmp / ("mindstep_climb_state_" + tag + ".txt")).string();
  const std::string summary_file = (tmp / ("mindstep_climb_summary_" + tag + ".yaml")).string();
  std::filesystem::remove(state_file);
  std::filesystem::remove(summary_file);
  const std::string dom = std::to_string(domain);
  pid_t plant =
      mindstep::test::spawn({MINDSTEP_PLANT_EXE, "--config", cfg + "/plant_stair.yaml", "--set",
                             "plant.mode=" + mode, "--set", "plant.final_state_file=" + state_file,
                             "--domain", dom, "--qos", qos, "--log-level", "warn"});
  mindstep::test::Reaper reap_plant{plant};
  std::vector<std::string> args{MINDSTEP_CONTROLLER_EXE,
                                "--config",
                                cfg + "/controller_stair.yaml",
                                "--set",
                                "controller.mode=" + mode,
                                "--set",
                                "controller.use_decoder=false",
                                "--set",
                                "controller.summary_file=" + summary_file,
                                "--domain",
                                dom,
                                "--qos",
                                qos,
                                "--log-level",
                                "warn"};
  for (const std::string& set : controller_sets) {
    args.push_back("--set");
    args.push_back(set);
  }
  pid_t controller = mindstep::test::spawn(args);
  mindstep::test::Reaper reap_controller{controller};
  ClimbRun r;
  r.controller_exit = mindstep::test::stop(controller, 0);  // ends by itself when the plan is done
  r.plant_exit = mindstep::test::stop(plant);
  r.plant = read_lines(state_file, ' ');
  r.summary = read_lines(summary_file, ':');
  return r;
}

std::array<double, 3> vec3(const std::string& text) {
  std::array<double, 3> v{NAN, NAN, NAN};
  std::sscanf(text.c_str(), "[%lf, %lf, %lf]", &v[0], &v[1], &v[2]);
  return v;
}

void expect_on_the_step(const ClimbRun& r) {
  ASSERT_EQ(r.controller_exit, 0);
  ASSERT_TRUE(r.summary.count("outcome")) << "the controller wrote no summary";
  EXPECT_EQ(r.summary.at("outcome"), "done");
  // A tick whose QP fails holds the last torque for 1 ms; a handful per climb is benign (the
  // in-process test counts them too), hundreds mean the controller lost the robot.
  EXPECT_LT(std::stoi(r.summary.at("failures")), 20);
  for (const char* sole : {"surface_LeftSole", "surface_RightSole"}) {
    const auto p = vec3(r.summary.at(sole));
    EXPECT_NEAR(p[2], 0.15, 0.01) << sole << " not on the 0.15 m step top";
    EXPECT_GT(p[0] - 0.115, 0.40 - 0.005) << sole << " heel not past the step edge (x = 0.40 m)";
  }
  const auto com = vec3(r.summary.at("com"));
  EXPECT_GT(com[2], 0.85) << "CoM too low: fallen or crouched";
  const auto left = vec3(r.summary.at("surface_LeftSole"));
  const auto right = vec3(r.summary.at("surface_RightSole"));
  EXPECT_LT(std::abs(com[0] - 0.5 * (left[0] + right[0])), 0.10) << "CoM not over the soles";
  EXPECT_GT(com[1], right[1]);
  EXPECT_LT(com[1], left[1]);
}

}  // namespace

TEST(StairClimbLoopback, LockstepClimbsAndIsBitReproducible) {
  const ClimbRun a = climb("lockstep", 171, "ls_a");
  expect_on_the_step(a);
  EXPECT_EQ(a.plant_exit, 0);
  const ClimbRun b = climb("lockstep", 172, "ls_b");
  expect_on_the_step(b);
  ASSERT_TRUE(a.plant.count("joint_position") && b.plant.count("joint_position"));
  for (const char* key :
       {"step", "time", "base_position", "base_orientation", "joint_position", "joint_velocity"}) {
    EXPECT_EQ(a.plant.at(key), b.plant.at(key)) << key;
  }
  EXPECT_EQ(a.summary.at("done_time"), b.summary.at("done_time"));
  std::printf("lockstep climb: done at %s s, controller tick mean %s us, max %s us; plant %s\n",
              a.summary.at("done_time").c_str(), a.summary.at("tick_mean_us").c_str(),
              a.summary.at("tick_max_us").c_str(), a.plant.at("stats").c_str());
}

// Real time: the whole climb with the plant paced at 1 kHz by the wall clock. The controller
// misses some plant steps (1-6 % of them on this machine), for which the plant holds the last
// torque. Real-time runs are not reproducible, and the climb does not succeed every time: 8 of
// 10 by hand on an idle machine and 3 of 3 beside a busy core with this controller (the two
// falls in the second weight transfer). The test therefore asks for one climb in at most two runs,
// which a controller that climbs 85 % of the time fails about 2 % of the time, and one that climbs
// half the time fails 25 % of the time; the closing note of the controller issue has the rates.
TEST(StairClimbLoopback, RealTimeClimbsInOneOfTwoRuns) {
  ClimbRun r;
  for (int attempt = 0; attempt < 2; ++attempt) {
    r = climb("realtime", 174 + attempt, "rtc" + std::to_string(attempt));
    const bool done =
        r.controller_exit == 0 && r.summary.count("outcome") && r.summary.at("outcome") == "done";
    std::printf("real-time climb, run %d: %s\n", attempt + 1,
                done ? "done" : ("controller exit " + std::to_string(r.controller_exit)).c_str());
    if (done) break;
  }
  expect_on_the_step(r);
  ASSERT_TRUE(r.plant.count("stats")) << "the plant wrote no final state";
  std::printf(
      "real-time climb: done at %s s, %s controller ticks, tick mean %s us, max %s us; plant %s\n",
      r.summary.at("done_time").c_str(), r.summary.at("ticks").c_str(),
      r.summary.at("tick_mean_us").c_str(), r.summary.at("tick_max_us").c_str(),
      r.plant.at("stats").c_str());
}

// Real time: the plant paced at 1 kHz by the wall clock and the controller answering the latest
// state, standing 20 s in front of the step (models/plans/stair_stand.yaml): no drift of the
// soles or the CoM over a time much longer than a climb.
TEST(StairClimbLoopback, RealTimeStandsTwentySeconds) {
  const auto plan = (mindstep::test::source_dir() / "models/plans/stair_stand.yaml").string();
  const ClimbRun r = climb("realtime", 173, "rt",
                           {"controller.plan_file=" + plan, "controller.exit_after_done_s=20"});
  ASSERT_EQ(r.controller_exit, 0);
  ASSERT_TRUE(r.summary.count("outcome")) << "the controller wrote no summary";
  EXPECT_EQ(r.summary.at("outcome"), "done");
  EXPECT_EQ(r.summary.at("failures"), "0");
  ASSERT_TRUE(r.plant.count("stats")) << "the plant wrote no final state";
  // The controller answered (nearly) every 1-ms state.
  EXPECT_GT(std::stod(r.summary.at("ticks")), 0.9 * std::stod(r.summary.at("end_time")) / 1e-3);
  // Still standing where it started: soles on the floor at their placements, CoM over them.
  const auto left = vec3(r.summary.at("surface_LeftSole"));
  const auto right = vec3(r.summary.at("surface_RightSole"));
  const auto com = vec3(r.summary.at("com"));
  // Within 15 mm in the plane: in 2 of 3 runs of one session both soles crept 10 mm backward
  // together. A likely cause, since fixed: the plant stepped on zero torques until the first
  // torque arrived (up to 64 ms measured), so the robot sagged at the start. After the fix two
  // runs ended with the soles on their placements to 1e-10 m; the bound stays until more runs
  // confirm it.
  EXPECT_NEAR(left[0], 0.0195, 0.015);
  EXPECT_NEAR(left[1], 0.095, 0.015);
  EXPECT_NEAR(right[0], 0.0195, 0.015);
  EXPECT_NEAR(right[1], -0.095, 0.015);
  EXPECT_NEAR(left[2], 0.0, 0.005);
  EXPECT_NEAR(right[2], 0.0, 0.005);
  EXPECT_NEAR(com[0], 0.0213, 0.02);
  EXPECT_NEAR(com[1], 0.0, 0.02);
  EXPECT_GT(com[2], 0.78);
  std::printf("real-time standing 20 s: controller tick mean %s us, max %s us; plant %s\n",
              r.summary.at("tick_mean_us").c_str(), r.summary.at("tick_max_us").c_str(),
              r.plant.at("stats").c_str());
  RecordProperty("plant_stats", r.plant.at("stats"));
}

TEST(StairClimbLoopback, APlanWithAnUnknownSurfaceIsAConfigurationError) {
  const auto root = mindstep::test::source_dir();
  std::ifstream in(root / "models/plans/stair.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string plan = text.str();
  for (std::size_t at = plan.find("step_top"); at != std::string::npos;
       at = plan.find("step_top", at + 1)) {
    plan.replace(at, 8, "stair_top");
  }
  const auto file = std::filesystem::temp_directory_path() / "mindstep_bad_plan.yaml";
  std::ofstream(file) << plan;
  pid_t controller = mindstep::test::spawn(
      {MINDSTEP_CONTROLLER_EXE, "--config", (root / "deploy/config/controller_stair.yaml").string(),
       "--set", "controller.plan_file=" + file.string(), "--domain", "174", "--log-level", "warn"});
  EXPECT_EQ(mindstep::test::stop(controller, 0), 2);
}
