#include "decoder/resampler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace mindstep::decoder {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Resampler, ReducedRatios) {
  EXPECT_EQ(reduced_ratio(2048, 128).up, 1);
  EXPECT_EQ(reduced_ratio(2048, 128).down, 16);
  EXPECT_EQ(reduced_ratio(160, 128).up, 4);
  EXPECT_EQ(reduced_ratio(160, 128).down, 5);
  EXPECT_EQ(reduced_ratio(500, 128).up, 32);
  EXPECT_EQ(reduced_ratio(500, 128).down, 125);
  EXPECT_THROW(reduced_ratio(160.5, 128), std::invalid_argument);
  EXPECT_THROW(reduced_ratio(-1, 128), std::invalid_argument);
}

// A 10 Hz sine resampled equals the analytic sine at the output times minus the filter delay.
TEST(Resampler, TenHertzSineMatchesAnalyticAtOutputTimes) {
  for (const double fs : {2048.0, 160.0, 256.0, 500.0, 200.0, 100.0}) {
    Resampler rs({}, fs, 128.0, 1);
    const double delay = rs.delay_s();
    EXPECT_GT(delay, 0.0);
    std::vector<double> out(static_cast<std::size_t>(rs.max_outputs_per_input()));
    std::int64_t m = 0;
    double max_err = 0;
    const std::int64_t n_in = static_cast<std::int64_t>(fs * 4);
    for (std::int64_t i = 0; i < n_in; ++i) {
      const double x = std::sin(2 * kPi * 10.0 * static_cast<double>(i) / fs);
      const int k = rs.push(&x, out.data());
      for (int j = 0; j < k; ++j, ++m) {
        const double t = static_cast<double>(m) / 128.0;
        // Output m is produced by input floor(m * down / up).
        EXPECT_EQ(i, m * rs.ratio().down / rs.ratio().up);
        if (t < 2 * delay + 0.1) continue;  // start-up transient of the FIR
        max_err = std::max(max_err, std::abs(out[j] - std::sin(2 * kPi * 10.0 * (t - delay))));
      }
    }
    EXPECT_LT(max_err, 2e-3) << "fs=" << fs << " delay=" << delay;
    std::printf("fs=%g Hz: %zu taps, delay %.2f ms, max error %.2e\n", fs, rs.n_taps(), 1e3 * delay,
                max_err);
  }
}

TEST(Resampler, OutputCountExactOverLongRunsWithRandomChunks) {
  std::mt19937 rng(7);
  for (const double fs : {2048.0, 160.0, 500.0, 100.0}) {
    Resampler rs({}, fs, 128.0, 3);
    std::vector<double> in(3, 0.5), out(3 * static_cast<std::size_t>(rs.max_outputs_per_input()));
    std::int64_t n_in = 0, n_out = 0;
    std::uniform_int_distribution<int> chunk(1, 40);
    for (int c = 0; c < 20000; ++c) {
      const int len = chunk(rng);
      if (c % 7 == 3) {
        n_out += rs.skip(len);  // skipped input keeps the grid
      } else {
        for (int i = 0; i < len; ++i) n_out += rs.push(in.data(), out.data());
      }
      n_in += len;
      // Outputs m = 0 .. floor((n_in*up - 1) / down) have been produced.
      const std::int64_t expected = (n_in * rs.ratio().up - 1) / rs.ratio().down + 1;
      ASSERT_EQ(n_out, expected) << "fs=" << fs << " after " << n_in << " inputs";
    }
  }
}

TEST(Resampler, NoAliasingOfSeventyHertzTone) {
  for (const double fs : {2048.0, 160.0, 256.0}) {
    Resampler rs({}, fs, 128.0, 1);
    std::vector<double> out(static_cast<std::size_t>(rs.max_outputs_per_input()));
    std::vector<double> y;
    for (int i = 0; i < static_cast<int>(fs * 6); ++i) {
      const double x = std::sin(2 * kPi * 70.0 * i / fs);
      const int k = rs.push(&x, out.data());
      for (int j = 0; j < k; ++j) y.push_back(out[j]);
    }
    // 70 Hz would fold to 58 Hz at 128 Hz; the stopband starts at 64 Hz (60 dB).
    double rms = 0;
    const std::size_t start = y.size() / 2;
    for (std::size_t i = start; i < y.size(); ++i) rms += y[i] * y[i];
    rms = std::sqrt(rms / static_cast<double>(y.size() - start));
    EXPECT_LT(rms, std::sqrt(0.5) * 1e-3 * 1.5) << "fs=" << fs;
  }
}

// Kaiser's length formula (Oppenheim & Schafer 7.6), written out for the checks below.
double kaiser_taps(double in_hz, double out_hz, const ResamplerConfig& c) {
  const RationalRatio r = reduced_ratio(in_hz, out_hz);
  const double f_stop = 0.5 * std::min(in_hz, out_hz);
  const double dw = 2 * kPi * (f_stop - c.passband_fraction * f_stop) / (r.up * in_hz);
  double n = std::ceil((c.attenuation_db - 8) / (2.285 * dw)) + 1;
  if (std::fmod(n, 2.0) == 0) n += 1;
  return n;
}

TEST(Resampler, FilterLengthIsBounded) {
  // A prime rate just under the 100 kHz bound: up 128, down 99991, ~2.9e6 taps, still allowed.
  const Resampler prime({}, 99991, 128, 1);
  EXPECT_EQ(static_cast<double>(prime.n_taps()), kaiser_taps(99991, 128, {}));
  EXPECT_LT(prime.n_taps(), Resampler::kMaxTaps);
  // A passband edge a millionth below Nyquist asks ~1.2e8 taps: refused with the reason.
  try {
    Resampler({0.999999, 60}, 2048, 128, 1);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("2048 Hz -> 128 Hz (ratio 1/16) with passband_fraction 0.999999 and "
                       "attenuation_db 60 needs a 1.15"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find("-tap anti-alias filter, more than the 4194304 allowed"), std::string::npos)
        << msg;
    EXPECT_NEAR(kaiser_taps(2048, 128, {0.999999, 60}), 1.159e8, 0.001e8);
  }
}

TEST(Resampler, RefusesRatesOutsideTheEegBounds) {
  try {
    Resampler({}, 1e9, 128, 1);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "resampler: input rate = 1e+09 Hz is not an EEG sample rate (expected 1 .. "
                 "100000 Hz)");
  }
  EXPECT_THROW(Resampler({}, 2048, 0.5, 1), std::invalid_argument);
  EXPECT_THROW(Resampler({}, 2048, 128, 5000), std::invalid_argument);  // > 4096 channels
}

TEST(Resampler, RejectsInvalidSettings) {
  EXPECT_THROW(Resampler({}, 2048, 128, 0), std::invalid_argument);
  EXPECT_THROW(Resampler({1.5, 60}, 2048, 128, 1), std::invalid_argument);
  EXPECT_THROW(Resampler({0.75, 5}, 2048, 128, 1), std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::decoder
