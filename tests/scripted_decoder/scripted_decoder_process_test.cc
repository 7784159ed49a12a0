// mindstep-scripted-decoder as a process over DDS: the test plays the controller (publishes
// ControllerStatus) and records every DecoderOutput, then checks the exact command sequence,
// the fields that go with each command, and how the process ends (plan done, max_duration_s,
// SIGTERM, bad configuration).

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "mindstep/msg/ControllerStatusPubSubTypes.h"
#include "mindstep/msg/DecoderOutputPubSubTypes.h"
#include "runtime/participant.h"
#include "runtime/reader.h"
#include "runtime/writer.h"
#include "support/child_process.h"
#include "support/shared_data.h"

namespace {

using namespace std::chrono_literals;
namespace rt = mindstep::runtime;
namespace msg = mindstep::msg;

constexpr int kDomain = 187;

std::map<std::string, std::string> read_summary(const std::filesystem::path& file) {
  std::map<std::string, std::string> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    const auto sp = line.find(": ");
    if (sp != std::string::npos) lines[line.substr(0, sp)] = line.substr(sp + 2);
  }
  return lines;
}

std::filesystem::path write_config(const std::string& name, const std::string& text) {
  const auto file = std::filesystem::temp_directory_path() / name;
  std::ofstream(file) << text;
  return file;
}

std::vector<std::string> args_for(const std::filesystem::path& config, int domain) {
  const auto qos = (mindstep::test::source_dir() / "deploy/qos/mindstep_qos.xml").string();
  return {MINDSTEP_SCRIPTED_DECODER_EXE,
          "--config",
          config.string(),
          "--domain",
          std::to_string(domain),
          "--qos",
          qos,
          "--log-level",
          "warn"};
}

// Plays the controller: a status writer and a recorder of every decoder output.
class FakeController {
 public:
  explicit FakeController(int domain)
      : participant_(settings(domain), "fake_controller"),
        status_writer_(participant_, rt::topics::kControllerStatus),
        output_reader_(participant_, rt::topics::kDecoderOutput,
                       {[this](const msg::DecoderOutput& o, const auto&) {
                          std::lock_guard lock(mutex_);
                          outputs_.push_back(o);
                        },
                        {},
                        {}}) {}

  bool wait_matched(std::chrono::seconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      if (status_writer_.matched() > 0 && output_reader_.matched() > 0 && count() > 0) return true;
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }

  // Best-effort topic: each report is sent a few times, which the script must treat as one.
  void report(double t, msg::FsmState state, std::uint32_t plan_state,
              const std::string& id = "controller") {
    msg::ControllerStatus s;
    s.controller_id(id);
    s.source_time_ns(static_cast<std::int64_t>(std::llround(t * 1e9)));
    s.fsm_state(state);
    s.plan_state_index(plan_state);
    for (int i = 0; i < 3; ++i) {
      status_writer_.write(s);
      std::this_thread::sleep_for(5ms);
    }
    std::this_thread::sleep_for(30ms);  // a few decoder ticks between reports
  }

  std::size_t count() {
    std::lock_guard lock(mutex_);
    return outputs_.size();
  }
  std::vector<msg::DecoderOutput> outputs() {
    std::lock_guard lock(mutex_);
    return outputs_;
  }

 private:
  static rt::DdsSettings settings(int domain) {
    rt::DdsSettings s;
    s.domain_id = domain;
    s.qos_file = mindstep::test::source_dir() / "deploy/qos/mindstep_qos.xml";
    return s;
  }

  rt::Participant participant_;
  rt::Writer<msg::ControllerStatusPubSubType> status_writer_;
  std::mutex mutex_;
  std::vector<msg::DecoderOutput> outputs_;
  rt::Reader<msg::DecoderOutputPubSubType> output_reader_;
};

TEST(ScriptedDecoderProcess, PublishesTheScriptedCommandsAndExitsAfterDone) {
  const auto summary = std::filesystem::temp_directory_path() / "mindstep_sd_process_summary.yaml";
  std::filesystem::remove(summary);
  const auto config = write_config("mindstep_sd_process.yaml",
                                   "scripted_decoder:\n"
                                   "  decoder_id: scripted\n"
                                   "  rules:\n"
                                   "    - {on: stall, command: +1, count: 5}\n"
                                   "    - {at_s: 2.0, command: -1, count: 3}\n"
                                   "  done_grace_s: 0.3\n"
                                   "  max_duration_s: 60\n"
                                   "  summary_file: " +
                                       summary.string() + "\n");
  FakeController fake(kDomain);
  pid_t sd = mindstep::test::spawn(args_for(config, kDomain));
  mindstep::test::Reaper reap{sd};
  ASSERT_TRUE(fake.wait_matched(20s)) << "no decoder output from mindstep-scripted-decoder";
  fake.report(0.5, msg::FSM_SHIFT_COM, 1);
  fake.report(1.0, msg::FSM_MOVE_TO_WAYPOINT, 2);
  fake.report(1.5, msg::FSM_STALLED, 2, "another_controller");  // not ours: ignored
  fake.report(1.6, msg::FSM_STALLED, 2);                        // +1 x 5
  fake.report(1.7, msg::FSM_STALLED, 2);                        // the same stall
  std::this_thread::sleep_for(100ms);                           // > 5 ticks: the burst is out
  fake.report(2.1, msg::FSM_STALLED, 2);                        // at_s 2.0: -1 x 3
  fake.report(2.2, msg::FSM_MOVE_TO_WAYPOINT, 2);
  std::this_thread::sleep_for(100ms);
  fake.report(3.0, msg::FSM_DONE, 2);
  const int code = mindstep::test::stop(sd, 0);  // exits by itself 0.3 s after DONE
  EXPECT_EQ(code, 0);

  const auto out = fake.outputs();
  ASSERT_GT(out.size(), 20u);
  std::vector<int> commands;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto& o = out[i];
    EXPECT_EQ(o.decoder_id().to_string(), "scripted");
    EXPECT_EQ(o.status(), msg::DECODER_OK);
    const double p = o.command() > 0 ? 0.9 : (o.command() < 0 ? 0.1 : 0.5);
    EXPECT_DOUBLE_EQ(o.p_plus(), p) << "output " << i;
    EXPECT_NEAR(o.logit(), std::log(p / (1 - p)), 1e-12) << "output " << i;
    if (i > 0) {
      EXPECT_EQ(o.sequence_number(), out[i - 1].sequence_number() + 1) << "reliable: nothing lost";
    }
    if (o.command() != 0) commands.push_back(o.command());
  }
  EXPECT_EQ(commands, (std::vector<int>{+1, +1, +1, +1, +1, -1, -1, -1}));
  // The last output carries the robot time of the last status.
  EXPECT_EQ(out.back().source_time_ns(), 3'000'000'000);

  const auto s = read_summary(summary);
  ASSERT_TRUE(s.count("reason")) << "no summary written";
  EXPECT_EQ(s.at("reason"), "plan done");
  EXPECT_EQ(s.at("up_commands"), "5");
  EXPECT_EQ(s.at("down_commands"), "3");
  EXPECT_EQ(s.at("bursts"), "2");
  EXPECT_EQ(s.at("pending"), "0");
  EXPECT_EQ(s.at("done_reported"), "true");
  EXPECT_EQ(std::stoul(s.at("outputs")), out.back().sequence_number() + 1);
}

TEST(ScriptedDecoderProcess, ExitsZeroAfterMaxDurationWithoutAController) {
  const auto summary = std::filesystem::temp_directory_path() / "mindstep_sd_maxdur_summary.yaml";
  std::filesystem::remove(summary);
  const auto config =
      write_config("mindstep_sd_maxdur.yaml",
                   "scripted_decoder:\n  rules: [{on: stall, command: +1, count: 5}]\n"
                   "  max_duration_s: 1.0\n  summary_file: " +
                       summary.string() + "\n");
  pid_t sd = mindstep::test::spawn(args_for(config, kDomain + 1));
  mindstep::test::Reaper reap{sd};
  EXPECT_EQ(mindstep::test::stop(sd, 0), 0);
  const auto s = read_summary(summary);
  ASSERT_TRUE(s.count("reason"));
  EXPECT_EQ(s.at("reason"), "max_duration_s");
  EXPECT_EQ(s.at("statuses"), "0");
  EXPECT_EQ(s.at("up_commands"), "0");
  EXPECT_EQ(s.at("bursts"), "0");
  EXPECT_GT(std::stoul(s.at("outputs")), 0u);
}

TEST(ScriptedDecoderProcess, StopsCleanlyOnSigterm) {
  const auto config = write_config("mindstep_sd_sigterm.yaml", "scripted_decoder:\n  rules: []\n");
  pid_t sd = mindstep::test::spawn(args_for(config, kDomain + 1));
  mindstep::test::Reaper reap{sd};
  std::this_thread::sleep_for(1s);
  EXPECT_EQ(mindstep::test::stop(sd, SIGTERM), 0);
}

TEST(ScriptedDecoderProcess, ABadRuleIsAConfigurationError) {
  const auto config = write_config(
      "mindstep_sd_bad.yaml", "scripted_decoder:\n  rules: [{on: stall, command: +2, count: 5}]\n");
  pid_t sd = mindstep::test::spawn(args_for(config, kDomain + 1));
  mindstep::test::Reaper reap{sd};
  EXPECT_EQ(mindstep::test::stop(sd, 0), 2);
  const auto unknown = write_config("mindstep_sd_unknown.yaml", "scripted_decoder:\n  rulez: []\n");
  pid_t sd2 = mindstep::test::spawn(args_for(unknown, kDomain + 1));
  mindstep::test::Reaper reap2{sd2};
  EXPECT_EQ(mindstep::test::stop(sd2, 0), 2);
}

}  // namespace
