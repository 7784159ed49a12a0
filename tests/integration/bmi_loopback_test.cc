// Source and decoder as two processes on loopback, observed from this (third) process:
// - decoder output arrives at 128 Hz with no gap over 20 s;
// - a killed source is noticed (liveliness / deadline) and the decoder outputs c_t = 0 with status
//   NO_INPUT, still at 128 Hz, until a new source streams again, without a decoder restart.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

#include "common/clock.h"
#include "mindstep/msg/DecoderOutputPubSubTypes.h"
#include "runtime/participant.h"
#include "runtime/reader.h"
#include "support/child_process.h"
#include "support/shared_data.h"

using namespace mindstep;
using namespace std::chrono_literals;
using test::Reaper;
using test::spawn;
using test::stop;

namespace {

constexpr int kDomain = 150;

std::string write_file(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("mindstep_loopback_" + name);
  std::ofstream(p) << text;
  return p.string();
}

struct Observed {
  std::int64_t rx_ns;
  std::uint64_t seq;
  msg::DecoderStatus status;
  int command;
};

}  // namespace

TEST(BmiLoopback, RateGapsAndSourceLoss) {
  const std::string qos = (test::source_dir() / "deploy/qos/mindstep_qos.xml").string();
  const std::string model =
      (std::filesystem::temp_directory_path() / "mindstep_loopback_model.yaml").string();
  // Short calibration streamed fast, then rest in real time, endless.
  const auto source_cal = write_file("source_cal.yaml", R"(
source:
  pace: fast
  wait_for_readers: 1
  synthetic:
    realtime_after_calibration: true
    duration_s: 100000   # keep streaming (rest) after the calibration
    subject: {seed: 3}
    calibration: {sessions: 1, trials_per_class: 10, seed: 3}
)");
  const auto source_rt = write_file("source_rt.yaml", R"(
source:
  pace: realtime
  synthetic:
    subject: {seed: 4}
)");
  const auto decoder_cfg = write_file(
      "decoder.yaml", "decoder:\n  mode: calibrate_then_online\n  model: " + model + "\n");

  runtime::DdsSettings s;
  s.domain_id = kDomain;
  s.qos_file = qos;
  runtime::Participant participant(s, "observer");
  std::mutex m;
  std::vector<Observed> seen;
  runtime::Reader<msg::DecoderOutputPubSubType> reader(
      participant, runtime::topics::kDecoderOutput,
      {[&](const msg::DecoderOutput& o, const auto&) {
         std::lock_guard l(m);
         seen.push_back({common::monotonic_ns(), o.sequence_number(), o.status(), o.command()});
       },
       {},
       {}});

  const std::string dom = std::to_string(kDomain);
  pid_t decoder = spawn({MINDSTEP_DECODER_EXE, "--config", decoder_cfg, "--domain", dom, "--qos",
                         qos, "--log-level", "warn"});
  pid_t source = spawn({MINDSTEP_SOURCE_EXE, "--config", source_cal, "--domain", dom, "--qos", qos,
                        "--log-level", "warn"});
  Reaper reap_decoder{decoder}, reap_source{source};

  // Wait for the decoder to go online (first OK output).
  const auto deadline = std::chrono::steady_clock::now() + 150s;
  auto online = [&] {
    std::lock_guard l(m);
    for (const auto& o : seen)
      if (o.status == msg::DECODER_OK) return true;
    return false;
  };
  while (!online() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(online()) << "decoder never produced an output";

  // 20 s of real-time decoding (2560 outputs): count, rate and gaps.
  std::size_t first;
  {
    std::lock_guard l(m);
    first = seen.size();
  }
  std::this_thread::sleep_for(20s);
  {
    std::lock_guard l(m);
    const auto& a = seen[first];
    const auto& b = seen.back();
    const double span = (b.rx_ns - a.rx_ns) * 1e-9;
    const std::size_t n = seen.size() - first;
    EXPECT_EQ(b.seq - a.seq + 1, n) << "sequence gaps in the decoder output";
    EXPECT_NEAR(n / span, 128.0, 1.0) << n << " outputs in " << span << " s";
    double max_gap_ms = 0;
    for (std::size_t i = first + 1; i < seen.size(); ++i) {
      EXPECT_EQ(seen[i].seq, seen[i - 1].seq + 1);
      EXPECT_EQ(seen[i].status, msg::DECODER_OK);
      max_gap_ms = std::max(max_gap_ms, (seen[i].rx_ns - seen[i - 1].rx_ns) * 1e-6);
    }
    EXPECT_LT(max_gap_ms, 100.0);  // no hole: a missing second of output would show here
    RecordProperty("max_interval_ms", std::to_string(max_gap_ms));
  }

  // Kill the source: within 1.5 s the decoder says NO_INPUT with c_t = 0, still at ~128 Hz.
  std::size_t at_kill;
  {
    std::lock_guard l(m);
    at_kill = seen.size();
  }
  stop(source, SIGKILL);
  std::this_thread::sleep_for(3s);
  {
    std::lock_guard l(m);
    std::size_t no_input = 0;
    for (std::size_t i = at_kill; i < seen.size(); ++i) {
      if (seen[i].status == msg::DECODER_NO_INPUT) {
        ++no_input;
        EXPECT_EQ(seen[i].command, 0);
      }
    }
    EXPECT_GT(no_input, 128u) << "the decoder did not report the lost source at 128 Hz";
  }

  // A new source: OK outputs again, same decoder process.
  std::size_t at_restart;
  {
    std::lock_guard l(m);
    at_restart = seen.size();
  }
  source = spawn({MINDSTEP_SOURCE_EXE, "--config", source_rt, "--domain", dom, "--qos", qos,
                  "--log-level", "warn"});
  std::this_thread::sleep_for(5s);
  {
    std::lock_guard l(m);
    std::size_t ok = 0;
    for (std::size_t i = at_restart; i < seen.size(); ++i) ok += seen[i].status == msg::DECODER_OK;
    EXPECT_GT(ok, 128u) << "decoding did not resume after the source returned";
  }
  EXPECT_EQ(stop(source), 0);
  EXPECT_EQ(stop(decoder), 0);
}
