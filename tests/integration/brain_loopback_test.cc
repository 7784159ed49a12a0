// Figure 9 with a brain over DDS (deploy/brain_figure9.yaml): mindstep-plant, mindstep-decoder,
// mindstep-controller and mindstep-source with the simulated user, four processes, lockstep end
// to end (the EEG on the robot's clock, commands applied at their EEG time). The user's decoded
// "up" clears the kerb, and a second run with the same seeds repeats the first bit for bit: every
// recorded robot state, the model the decoder trained, the final state. The calibration is
// shortened (one session of 20 trials per class, 512 Hz); the two runs go side by side, about a
// minute in all.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/child_process.h"
#include "support/shared_data.h"
#include "support/summary_file.h"

namespace {

using Lines = mindstep::test::SummaryLines;
using mindstep::test::read_summary_lines;

std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The final state file without its wall-clock figures.
std::string without_wall_time(const std::string& text) {
  std::string out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto w = line.find(" wall_s ");
    out += (w == std::string::npos ? line : line.substr(0, w)) + "\n";
  }
  return out;
}

struct BrainRun {
  int plant_exit = -1, decoder_exit = -1, controller_exit = -1, source_exit = -1;
  Lines controller, user;
  std::string record, final_state, model;
};

BrainRun run(int domain, const std::string& tag) {
  const auto root = mindstep::test::source_dir();
  const std::string cfg = (root / "deploy/config").string();
  const std::string qos = (root / "deploy/qos/mindstep_qos.xml").string();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("mindstep_brain_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto f = [&](const char* name) { return (dir / name).string(); };
  const std::string dom = std::to_string(domain);
  const std::vector<std::string> common{"--domain", dom, "--qos", qos, "--log-level", "warn"};
  const auto with = [&](std::vector<std::string> args) {
    args.insert(args.end(), common.begin(), common.end());
    return args;
  };
  pid_t plant = mindstep::test::spawn(with(
      {MINDSTEP_PLANT_EXE, "--config", cfg + "/plant_brain_kerb.yaml", "--set",
       "plant.final_state_file=" + f("final.txt"), "--set", "plant.record_file=" + f("run.csv")}));
  mindstep::test::Reaper reap_plant{plant};
  pid_t decoder = mindstep::test::spawn(
      with({MINDSTEP_DECODER_EXE, "--config", cfg + "/brain_decoder.yaml", "--set",
            "decoder.model=" + f("model.yaml"), "--set", "decoder.summary_file=" + f("dec.yaml")}));
  mindstep::test::Reaper reap_decoder{decoder};
  pid_t controller = mindstep::test::spawn(
      with({MINDSTEP_CONTROLLER_EXE, "--config", cfg + "/controller_brain_kerb.yaml", "--set",
            "controller.summary_file=" + f("summary.yaml"), "--set",
            "controller.decoder_timeout_s=120"}));
  mindstep::test::Reaper reap_controller{controller};
  pid_t source = mindstep::test::spawn(with(
      {MINDSTEP_SOURCE_EXE, "--config", cfg + "/brain_source_kerb.yaml", "--set",
       "source.synthetic.calibration.sessions=1", "--set",
       "source.synthetic.subject.sample_rate_hz=512", "--set",
       "source.user.summary_file=" + f("user.yaml"), "--set", "source.user.status_timeout_s=5"}));
  mindstep::test::Reaper reap_source{source};
  BrainRun r;
  r.controller_exit = mindstep::test::stop(controller, 0);  // ends by itself: done, or given up
  r.source_exit = mindstep::test::stop(source, 0);  // ends once the statuses stop after done
  r.decoder_exit = mindstep::test::stop(decoder);
  r.plant_exit = mindstep::test::stop(plant);
  r.controller = read_summary_lines(f("summary.yaml"));
  r.user = read_summary_lines(f("user.yaml"));
  r.record = read_all(f("run.csv"));
  r.final_state = without_wall_time(read_all(f("final.txt")));
  r.model = read_all(f("model.yaml"));
  std::filesystem::remove_all(dir);
  return r;
}

TEST(BrainLoopback, TheUsersUpClearsTheKerbAndTheRunRepeatsBitForBit) {
  // The two runs at once, on two domains: each is paced by the round trips of its lockstep
  // loop more than by the CPU, and what they compute must not depend on what runs beside them.
  auto second = std::async(std::launch::async, [] { return run(192, "b"); });
  const BrainRun a = run(191, "a");
  const BrainRun b = second.get();
  ASSERT_EQ(a.controller_exit, 0) << "the climb did not complete";
  EXPECT_EQ(a.controller.at("outcome"), "done");
  EXPECT_EQ(a.source_exit, 0);
  EXPECT_GT(std::stoi(a.controller.at("commands_up")), 0);
  ASSERT_TRUE(a.user.count("pushes")) << "the user wrote no summary";
  EXPECT_GE(std::stoi(a.user.at("pushes")), 1) << "the user never saw the foot stuck";
  EXPECT_GT(std::stod(a.user.at("imagined_up_s")), 1.0);
  EXPECT_GT(a.record.size(), 100000u) << "no state record";

  ASSERT_EQ(b.controller_exit, 0);
  EXPECT_EQ(a.model, b.model) << "the decoder trained differently";
  EXPECT_TRUE(a.record == b.record) << "the robot-state records differ";
  EXPECT_EQ(a.final_state, b.final_state);
  EXPECT_EQ(a.controller.at("commands_up"), b.controller.at("commands_up"));
  EXPECT_EQ(a.controller.at("done_time"), b.controller.at("done_time"));
}

}  // namespace
