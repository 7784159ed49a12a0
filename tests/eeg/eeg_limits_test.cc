#include "eeg/eeg_limits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace mindstep::eeg {
namespace {

std::string rate_error(double hz) {
  try {
    check_sample_rate(hz, "x.rate");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(EegLimits, SampleRateBoundsAreInclusiveAndNanFails) {
  EXPECT_EQ(rate_error(1.0), "");
  EXPECT_EQ(rate_error(100000.0), "");
  EXPECT_EQ(rate_error(2048.0), "");
  EXPECT_EQ(rate_error(std::nextafter(1.0, 0.0)),
            "x.rate = 1 Hz is not an EEG sample rate (expected 1 .. 100000 Hz)");
  EXPECT_EQ(rate_error(100000.5),
            "x.rate = 100000 Hz is not an EEG sample rate (expected 1 .. 100000 Hz)");
  EXPECT_EQ(rate_error(std::nan("")),
            "x.rate = nan Hz is not an EEG sample rate (expected 1 .. 100000 Hz)");
  EXPECT_EQ(rate_error(-INFINITY),
            "x.rate = -inf Hz is not an EEG sample rate (expected 1 .. 100000 Hz)");
}

TEST(EegLimits, ChannelCounts) {
  EXPECT_NO_THROW(check_channel_count(1, "n"));
  EXPECT_NO_THROW(check_channel_count(kMaxChannels, "n"));
  EXPECT_THROW(check_channel_count(0, "n"), std::invalid_argument);
  try {
    check_channel_count(kMaxChannels + 1, "stream.channels");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "stream.channels = 4097 channels (expected 1 .. 4096)");
  }
}

}  // namespace
}  // namespace mindstep::eeg
