#include "decoder/preprocessor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mindstep::decoder {
namespace {

std::string error_of(const PreprocessingConfig& config, double stream_rate_hz) {
  try {
    Preprocessor p(config, {"C3", "C4"}, {"C3", "C4"}, stream_rate_hz);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// Rates outside the EEG bounds are refused before any filter is designed: at 1e9 Hz the
// resampler's anti-alias filter alone was ~2e8 taps (69 s and 7 GB in `mindstep-decoder evaluate`).
TEST(Preprocessor, RefusesStreamRatesOutsideTheEegBounds) {
  PreprocessingConfig config;
  config.spatial.laplacian = false;
  EXPECT_EQ(error_of(config, 1e9),
            "preprocessor: stream rate = 1e+09 Hz is not an EEG sample rate (expected 1 .. 100000 "
            "Hz)");
  EXPECT_EQ(error_of(config, 0.5),
            "preprocessor: stream rate = 0.5 Hz is not an EEG sample rate (expected 1 .. 100000 "
            "Hz)");
  EXPECT_EQ(error_of(config, std::numeric_limits<double>::quiet_NaN()),
            "preprocessor: stream rate = nan Hz is not an EEG sample rate (expected 1 .. 100000 "
            "Hz)");
  config.output_rate_hz = 1e12;
  EXPECT_EQ(error_of(config, 2048),
            "preprocessing.output_rate_hz = 1e+12 Hz is not an EEG sample rate (expected 1 .. "
            "100000 Hz)");
}

TEST(Preprocessor, AcceptsTheBoundsThemselves) {
  PreprocessingConfig config;
  config.spatial.laplacian = false;
  EXPECT_EQ(error_of(config, 100000), "");
  // 1 Hz is a valid EEG rate but has no 7-30 Hz band: the band check names it.
  EXPECT_NE(error_of(config, 1).find("band"), std::string::npos) << error_of(config, 1);
}

}  // namespace
}  // namespace mindstep::decoder
