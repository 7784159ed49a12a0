// decoder.clock stream over DDS: source (synthetic, streamed as fast as the decoder takes it,
// a cued calibration then rest) and decoder (calibrate_then_online) as processes, observed from
// this one. With the stream clock the decoder publishes nothing on the wall clock (no NO_INPUT,
// though the source exits and disappears before the end of the queue is decoded), drops
// nothing (the chunks that arrive while it trains are decoded afterwards: the outputs tile the
// stream from the calibration's end to its last sample at 1/128 s), writes its run summary, and
// two runs give bit-identical outputs.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

#include "mindstep/msg/DecoderOutputPubSubTypes.h"
#include "runtime/participant.h"
#include "runtime/reader.h"
#include "support/child_process.h"
#include "support/shared_data.h"

using namespace mindstep;
using namespace std::chrono_literals;

namespace {

// One domain per clock: CTest runs the two tests of this file at the same time, and an observer
// on a shared domain would see the other test's decoder too.
constexpr int kStreamDomain = 211, kWallDomain = 212;  // not used by another test
constexpr std::uint64_t kStreamSamples = 170 * 256;    // duration_s x sample_rate_hz below

struct Output {
  std::uint64_t seq;
  std::int64_t source_time_ns;
  double p_plus, logit;
  int command;
  int status;
  bool operator==(const Output& o) const {
    // Bitwise on the doubles: "identical" means identical.
    return seq == o.seq && source_time_ns == o.source_time_ns &&
           std::memcmp(&p_plus, &o.p_plus, sizeof p_plus) == 0 &&
           std::memcmp(&logit, &o.logit, sizeof logit) == 0 && command == o.command &&
           status == o.status;
  }
};

std::filesystem::path temp(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("mindstep_stream_clock_" + name);
}

std::string write_file(const std::string& name, const std::string& text) {
  const auto p = temp(name);
  std::ofstream(p) << text;
  return p.string();
}

// One run: the outputs observed, and the decoder's exit code.
std::vector<Output> run_once(const std::string& tag, const std::string& clock, int& decoder_exit) {
  const std::string qos = (test::source_dir() / "deploy/qos/mindstep_qos.xml").string();
  const int domain = clock == "wall" ? kWallDomain : kStreamDomain;
  const auto source_cfg = write_file(tag + "_source.yaml", R"(
source:
  pace: fast
  wait_for_readers: 1
  synthetic:
    duration_s: 170   # the calibration ends at ~125 s (+1 s end marker), then rest
    subject: {seed: 3, sample_rate_hz: 256}
    calibration: {sessions: 1, trials_per_class: 8, seed: 3}
)");
  const auto summary = temp(tag + "_summary.yaml");
  std::filesystem::remove(summary);
  const auto decoder_cfg =
      write_file(tag + "_decoder.yaml",
                 "decoder:\n  mode: calibrate_then_online\n  clock: " + clock +
                     "\n  model: " + temp(tag + "_model.yaml").string() +
                     "\n  summary_file: " + summary.string() + "\n  training: {method: csp-lda}\n");
  runtime::DdsSettings s;
  s.domain_id = domain;
  s.qos_file = qos;
  runtime::Participant participant(s, "observer");
  std::mutex m;
  std::vector<Output> seen;
  runtime::Reader<msg::DecoderOutputPubSubType> reader(
      participant,
      clock == "stream" ? runtime::topics::kDecoderOutputStream : runtime::topics::kDecoderOutput,
      {[&](const msg::DecoderOutput& o, const auto&) {
         std::lock_guard l(m);
         seen.push_back({o.sequence_number(), o.source_time_ns(), o.p_plus(), o.logit(),
                         o.command(), static_cast<int>(o.status())});
       },
       {},
       {}});
  const std::string dom = std::to_string(domain);
  pid_t decoder = test::spawn({MINDSTEP_DECODER_EXE, "--config", decoder_cfg, "--domain", dom,
                               "--qos", qos, "--log-level", "warn"});
  pid_t source = test::spawn({MINDSTEP_SOURCE_EXE, "--config", source_cfg, "--domain", dom, "--qos",
                              qos, "--log-level", "warn"});
  test::Reaper reap_decoder{decoder}, reap_source{source};
  EXPECT_EQ(test::stop(source, 0), 0);  // waits for the end of the stream
  // Then until the decoder has decoded its queue: no new output for 3 s (with the wall clock,
  // whose NO_INPUT outputs never stop, 5 s; at most 60 s).
  std::size_t last = 0;
  const int max_wait = clock == "wall" ? 50 : 600;
  for (int quiet = 0, waited = 0; quiet < 30 && waited < max_wait; ++waited) {
    std::this_thread::sleep_for(100ms);
    std::lock_guard l(m);
    quiet = seen.size() == last ? quiet + 1 : 0;
    last = seen.size();
  }
  decoder_exit = test::stop(decoder, SIGTERM);
  std::lock_guard l(m);
  return seen;
}

TEST(DecoderStreamClock, NothingDroppedNothingOnTheWallClockBitIdentical) {
  int exit_a = -1, exit_b = -1;
  const auto a = run_once("a", "stream", exit_a);
  EXPECT_EQ(exit_a, 0);
  ASSERT_GT(a.size(), 100u);
  // Every output OK (no NO_INPUT although the source exited), one per 1/128 s of stream time,
  // in order, from the calibration's end to the last sample.
  const std::int64_t step_ns = 7'812'500;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].status, static_cast<int>(msg::DECODER_OK)) << i;
    ASSERT_EQ(a[i].seq, i);
    if (i > 0) {
      ASSERT_NEAR(static_cast<double>(a[i].source_time_ns - a[i - 1].source_time_ns),
                  static_cast<double>(step_ns), 1.0)
          << "output " << i;
    }
  }
  // The summary counts what was observed, and every sample of the stream went either into the
  // calibration or through the online decoder.
  const YAML::Node y = YAML::LoadFile(temp("a_summary.yaml").string());
  const YAML::Node r = y["decoder_run"];
  EXPECT_EQ(r["clock"].as<std::string>(), "stream");
  EXPECT_EQ(r["outputs"].as<std::size_t>(), a.size());
  EXPECT_EQ(r["outputs_not_ok"].as<int>(), 0);
  EXPECT_EQ(r["outputs_no_input"].as<int>(), 0);
  EXPECT_EQ(r["outputs_write_failed"].as<int>(), 0);
  std::size_t plus = 0, minus = 0;
  for (const auto& o : a) {
    plus += o.command > 0 ? 1 : 0;
    minus += o.command < 0 ? 1 : 0;
  }
  EXPECT_EQ(r["commands_plus"].as<std::size_t>(), plus);
  EXPECT_EQ(r["commands_minus"].as<std::size_t>(), minus);
  EXPECT_EQ(r["calibration"]["method"].as<std::string>(), "csp-lda");
  EXPECT_GT(r["calibration"]["cv_auc"].as<double>(), 0.7);
  EXPECT_GT(r["calibration"]["training_s"].as<double>(), 0.0);
  const auto online_samples = r["timing"]["input_samples"].as<std::uint64_t>();
  EXPECT_EQ(r["calibration"]["eeg_samples"].as<std::uint64_t>() + online_samples, kStreamSamples);
  EXPECT_EQ(r["timing"]["steps_command"].as<std::size_t>() +
                r["timing"]["steps_no_command"].as<std::size_t>(),
            a.size());
  // 256 Hz in, 128 Hz out: one output per two samples (a half step at either end).
  EXPECT_LE(std::abs(static_cast<double>(online_samples) - 2.0 * static_cast<double>(a.size())),
            1.0);

  const auto b = run_once("b", "stream", exit_b);
  EXPECT_EQ(exit_b, 0);
  EXPECT_EQ(
      YAML::LoadFile(temp("b_summary.yaml").string())["decoder_run"]["outputs"].as<std::size_t>(),
      b.size())
      << "published outputs not observed";
  ASSERT_EQ(a.size(), b.size());
  // The stream's clock starts at the source's wall-clock start: compare times from the first
  // output on, everything else as it is.
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    Output x = a[i], y = b[i];
    x.source_time_ns -= a.front().source_time_ns;
    y.source_time_ns -= b.front().source_time_ns;
    if (!(x == y)) {
      if (differ < 5) {
        ADD_FAILURE() << "output " << i << ": p " << x.p_plus << " / " << y.p_plus << ", t "
                      << x.source_time_ns << " / " << y.source_time_ns << ", c " << x.command
                      << " / " << y.command;
      }
      ++differ;
    }
  }
  EXPECT_EQ(differ, 0u);
}

// The same run with the wall clock fails the checks above: it drops the chunks that arrive
// during the training and publishes NO_INPUT once the source is gone.
TEST(DecoderStreamClock, TheWallClockDropsAndPublishesNoInput) {
  int exit_code = -1;
  const auto w = run_once("w", "wall", exit_code);
  EXPECT_EQ(exit_code, 0);
  ASSERT_GT(w.size(), 100u);
  std::size_t no_input = 0, gaps = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    no_input += w[i].status == static_cast<int>(msg::DECODER_NO_INPUT) ? 1 : 0;
    if (i > 0 && w[i].status == w[i - 1].status &&
        w[i].status == static_cast<int>(msg::DECODER_OK) &&
        w[i].source_time_ns - w[i - 1].source_time_ns > 2 * 7'812'500) {
      ++gaps;
    }
  }
  EXPECT_GT(no_input, 0u);
  const YAML::Node r = YAML::LoadFile(temp("w_summary.yaml").string())["decoder_run"];
  EXPECT_EQ(r["clock"].as<std::string>(), "wall");
  // The samples that arrived while it trained went nowhere.
  EXPECT_LT(r["calibration"]["eeg_samples"].as<std::uint64_t>() +
                r["timing"]["input_samples"].as<std::uint64_t>(),
            kStreamSamples);
  RecordProperty("gaps", static_cast<int>(gaps));
}

}  // namespace
