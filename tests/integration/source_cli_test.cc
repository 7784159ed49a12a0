// The source process refuses a sample rate outside the EEG bounds at configure time (it used to
// hang until SIGKILL at 1e12 Hz) and stops promptly on SIGTERM while streaming.

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "support/child_process.h"

using namespace mindstep;

TEST(SourceCli, TeraHertzSampleRateIsAConfigurationError) {
  pid_t p = test::spawn({MINDSTEP_SOURCE_EXE, "--set",
                         "source.synthetic.subject.sample_rate_hz=1e12", "--log-level", "off"});
  test::Reaper reaper{p};
  EXPECT_EQ(test::stop(p, 0), 2);
}

// An endless synthetic stream as fast as possible with no reader (chunks are never
// acknowledged; the acknowledgment waits are sliced at 0.1 s). It exited 0 0.14 s after SIGTERM
// here; the 10-s bound only tells a hang from a stop on a loaded machine.
TEST(SourceCli, FastEndlessStreamStopsOnSigterm) {
  pid_t p = test::spawn(
      {MINDSTEP_SOURCE_EXE, "--set", "source.pace=fast", "--domain", "117", "--log-level", "off"});
  test::Reaper reaper{p};
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(test::stop(p, SIGTERM), 0);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
}
