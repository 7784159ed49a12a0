// Figure 9 (paper §5) over DDS: mindstep-plant on stair_kerb and mindstep-controller on its
// one-step plan, as separate processes, in lockstep (and the commanded climb also in real time).
// - no command source: the swing foot stalls against the kerb, the controller gives up at
//   controller.give_up_after_s with outcome "stalled" (exit 1) and its stall report names the
//   kerb;
// - mindstep-scripted-decoder answering each stall with 32 "up" commands (the deployment
//   deploy/figure9.yaml): the foot goes over the kerb and the climb completes.
// In-process (tests/controller/figure9_stall_test.cc) the first stall comes at t = 3.47 s and the
// commanded climb is done at t = 14.1 s.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "support/child_process.h"
#include "support/shared_data.h"
#include "support/summary_file.h"

namespace {

constexpr double kKerbFace = 0.25;  // m, x of the kerb's front face (models/scenes/stair_kerb.yaml)
constexpr double kKerbBack = 0.28;  // m, x where the tread behind the kerb begins
constexpr double kKerbTop = 0.29;   // m
constexpr double kTread = 0.15;     // m
constexpr double kHalfSole = 0.115;  // m, sole centre to toe / heel

using Lines = mindstep::test::SummaryLines;
using mindstep::test::read_summary_lines;

std::array<double, 3> vec3(const std::string& text) {
  std::array<double, 3> v{NAN, NAN, NAN};
  std::sscanf(text.c_str(), "[%lf, %lf, %lf]", &v[0], &v[1], &v[2]);
  return v;
}

struct Figure9Run {
  int plant_exit = -1, controller_exit = -1, decoder_exit = -1;
  Lines summary;  // the controller's
  Lines decoder;  // the scripted decoder's
};

// with_decoder: also run mindstep-scripted-decoder with
// deploy/config/scripted_decoder_figure9.yaml.
Figure9Run run_figure9(int domain, const std::string& tag, bool with_decoder,
                       const std::vector<std::string>& controller_sets,
                       const std::string& mode = "lockstep") {
  const auto root = mindstep::test::source_dir();
  const std::string cfg = (root / "deploy/config").string();
  const std::string qos = (root / "deploy/qos/mindstep_qos.xml").string();
  const auto tmp = std::filesystem::temp_directory_path();
  const auto state_file = tmp / ("mindstep_fig9_state_" + tag + ".txt");
  const auto summary_file = tmp / ("mindstep_fig9_summary_" + tag + ".yaml");
  const auto decoder_file = tmp / ("mindstep_fig9_decoder_" + tag + ".yaml");
  for (const auto& f : {state_file, summary_file, decoder_file}) std::filesystem::remove(f);
  const std::string dom = std::to_string(domain);

  pid_t plant = mindstep::test::spawn({MINDSTEP_PLANT_EXE, "--config", cfg + "/plant_kerb.yaml",
                                       "--set", "plant.final_state_file=" + state_file.string(),
                                       "--set", "plant.mode=" + mode, "--domain", dom, "--qos", qos,
                                       "--log-level", "warn"});
  mindstep::test::Reaper reap_plant{plant};
  pid_t decoder = -1;
  mindstep::test::Reaper reap_decoder{decoder};
  if (with_decoder) {
    // max_duration_s: a run that goes wrong still ends; the test waits for it.
    decoder = mindstep::test::spawn({MINDSTEP_SCRIPTED_DECODER_EXE, "--config",
                                     cfg + "/scripted_decoder_figure9.yaml", "--set",
                                     "scripted_decoder.summary_file=" + decoder_file.string(),
                                     "--set", "scripted_decoder.max_duration_s=80", "--domain", dom,
                                     "--qos", qos, "--log-level", "info"});
  }
  std::vector<std::string> args{MINDSTEP_CONTROLLER_EXE,
                                "--config",
                                cfg + "/controller_kerb.yaml",
                                "--set",
                                "controller.summary_file=" + summary_file.string(),
                                "--set",
                                "controller.mode=" + mode,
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
  Figure9Run r;
  r.controller_exit = mindstep::test::stop(controller, 0);  // ends by itself: done, or given up
  // After a done climb it ends by itself (done_grace_s); after a failed one nothing ends it soon.
  if (with_decoder)
    r.decoder_exit = mindstep::test::stop(decoder, r.controller_exit == 0 ? 0 : SIGTERM);
  r.plant_exit = mindstep::test::stop(plant);
  r.summary = read_summary_lines(summary_file);
  r.decoder = read_summary_lines(decoder_file);
  return r;
}

TEST(Figure9Loopback, WithoutCommandsTheFootStallsAgainstTheKerb) {
  const Figure9Run r = run_figure9(
      185, "stall", false, {"controller.use_decoder=false", "controller.give_up_after_s=12"});
  EXPECT_EQ(r.controller_exit, 1) << "a stall nobody answers must end the run as a failure";
  ASSERT_TRUE(r.summary.count("outcome")) << "the controller wrote no summary";
  EXPECT_EQ(r.summary.at("outcome"), "stalled");
  EXPECT_EQ(r.summary.at("done_time"), "-1.000000");
  EXPECT_EQ(r.summary.at("plan_state"), "2") << "not in the first 'Move contact link'";
  EXPECT_EQ(r.summary.at("commands_applied"), "0");
  EXPECT_GE(std::stod(r.summary.at("end_time")), 12.0);
  ASSERT_TRUE(r.summary.count("stall")) << "no stall report";
  const std::string stall = r.summary.at("stall");
  EXPECT_NE(stall.find("from kerb"), std::string::npos) << stall;
  // The summary keeps the last stall report: the first comes at t = 3.47 s (in process and in the
  // scripted run), and the foot, sliding a little against the face, may report again later.
  double distance = NAN, stall_time = NAN;
  const char* text = stall.c_str() + (stall.front() == '"' ? 1 : 0);  // the summary quotes it
  ASSERT_EQ(std::sscanf(text, "moving link stalled %lf m from its way-point at t = %lf s",
                        &distance, &stall_time),
            2)
      << stall;
  EXPECT_GT(stall_time, 3.0) << stall;
  EXPECT_LT(stall_time, 12.0) << stall;
  EXPECT_GT(distance, 0.08) << "stalled, but close to its way-point: " << stall;
  // The left foot in front of the kerb, below its top; the right one still on the floor.
  const auto left = vec3(r.summary.at("surface_LeftSole"));
  const auto right = vec3(r.summary.at("surface_RightSole"));
  EXPECT_LT(left[0] + kHalfSole, kKerbFace) << "toe past the kerb face";
  EXPECT_GT(left[0] + kHalfSole, kKerbFace - 0.03);
  EXPECT_GT(left[2], kTread);
  EXPECT_LT(left[2], kKerbTop - 0.03);
  EXPECT_NEAR(right[2], 0.0, 0.01);
  EXPECT_GT(vec3(r.summary.at("com"))[2], 0.78) << "fallen while stalled";
  std::printf("no commands: outcome %s at t = %s s; %s; left sole [%.3f, %.3f, %.3f] m\n",
              r.summary.at("outcome").c_str(), r.summary.at("end_time").c_str(), stall.c_str(),
              left[0], left[1], left[2]);
}

void expect_commanded_climb(const Figure9Run& r) {
  EXPECT_EQ(r.controller_exit, 0);
  EXPECT_EQ(r.decoder_exit, 0);
  ASSERT_TRUE(r.summary.count("outcome")) << "the controller wrote no summary";
  EXPECT_EQ(r.summary.at("outcome"), "done");
  EXPECT_LT(std::stoi(r.summary.at("failures")), 20);
  const int applied = std::stoi(r.summary.at("commands_applied"));
  EXPECT_GE(applied, 32);
  // Both soles on the tread behind the kerb.
  for (const char* sole : {"surface_LeftSole", "surface_RightSole"}) {
    const auto p = vec3(r.summary.at(sole));
    EXPECT_NEAR(p[2], kTread, 0.01) << sole << " not on the tread";
    EXPECT_GT(p[0] - kHalfSole, kKerbBack - 0.01) << sole << " heel on the kerb";
  }
  const auto com = vec3(r.summary.at("com"));
  EXPECT_GT(com[2], 0.85) << "CoM too low: fallen or crouched";
  // The scripted decoder saw the plan done and sent whole bursts of 32 "up", nothing else; the
  // controller applied at most what was sent.
  ASSERT_TRUE(r.decoder.count("reason")) << "the scripted decoder wrote no summary";
  EXPECT_EQ(r.decoder.at("reason"), "plan done");
  const int bursts = std::stoi(r.decoder.at("bursts"));
  const int ups = std::stoi(r.decoder.at("up_commands"));
  EXPECT_GE(bursts, 1);
  EXPECT_LE(bursts, 4) << "more stalls than one or two per foot";
  EXPECT_EQ(ups, 32 * bursts - std::stoi(r.decoder.at("pending")));
  EXPECT_EQ(r.decoder.at("down_commands"), "0");
  EXPECT_LE(applied, ups);
  std::printf(
      "32 up per stall: outcome %s at t = %s s; %d stall burst(s), %d up sent, %d applied (%s "
      "clipped), "
      "way-point h %s m; soles %s / %s; CoM %s\n",
      r.summary.at("outcome").c_str(), r.summary.at("done_time").c_str(), bursts, ups, applied,
      r.summary.at("commands_clipped").c_str(), r.summary.at("waypoint_height").c_str(),
      r.summary.at("surface_LeftSole").c_str(), r.summary.at("surface_RightSole").c_str(),
      r.summary.at("com").c_str());
}

TEST(Figure9Loopback, ScriptedUpCommandsAfterEachStallCompleteTheClimb) {
  expect_commanded_climb(run_figure9(
      186, "cmd", true, {"controller.use_decoder=true", "controller.give_up_after_s=40"}));
}

// The same three processes in real time: the plant paced at 1 kHz, the controller answering the
// latest state, the scripted decoder at 128 Hz, all on the wall clock (paper §6: a command source
// with plant and controller, in real time). Real-time runs are not reproducible and this climb
// does not succeed every time: it fell in 2 of 9 runs on a quiet machine (once in a clean-clone CI
// run: QP infeasible with the dampers at t = 9.8 s, the plant diverged at 11.2 s). As for the
// real-time stair climb, the test asks for one climb in a few runs, here three: a controller that
// climbs 78 % of the time fails it about 1 % of the time, one that climbs half the time 12 %.
TEST(Figure9Loopback, RealTimeScriptedUpCommandsCompleteTheClimbInOneOfThreeRuns) {
  Figure9Run r;
  for (int attempt = 0; attempt < 3; ++attempt) {
    r = run_figure9(187 + 10 * attempt, "cmd_rt" + std::to_string(attempt), true,
                    {"controller.use_decoder=true", "controller.give_up_after_s=40"}, "realtime");
    const bool done =
        r.controller_exit == 0 && r.summary.count("outcome") && r.summary.at("outcome") == "done";
    std::printf("real-time Figure 9, run %d: %s\n", attempt + 1,
                done ? "done" : ("controller exit " + std::to_string(r.controller_exit)).c_str());
    if (done) break;
  }
  expect_commanded_climb(r);
}

}  // namespace
