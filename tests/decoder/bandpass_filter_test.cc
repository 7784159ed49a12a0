#include "decoder/bandpass_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace mindstep::decoder {
namespace {

// Steady-state RMS gain of the streaming filter for a sine, measured after the transient.
double measured_gain(double fs, double f) {
  BandpassFilter filter(BandpassConfig{}, fs, 2);
  const int n = static_cast<int>(fs * 6);
  double in2 = 0, out2 = 0;
  for (int i = 0; i < n; ++i) {
    const double s = std::sin(2 * std::numbers::pi * f * i / fs);
    double x[2] = {s, -2 * s};
    filter.process_sample(x);
    if (i >= n / 2) {
      in2 += s * s;
      out2 += x[0] * x[0];
      EXPECT_NEAR(x[1], -2 * x[0], 1e-9);  // channels independent and linear
    }
  }
  return std::sqrt(out2 / in2);
}

TEST(BandpassFilter, DesignMatchesAnalyticButterworthMagnitude) {
  for (const double fs : {128.0, 160.0, 256.0, 500.0, 2048.0}) {
    const BandpassConfig cfg;
    const auto sections = design_butterworth_bandpass(cfg, fs);
    ASSERT_EQ(sections.size(), 4u);
    for (const double f : {1.0, 3.0, 7.0, 10.0, 15.0, 22.0, 30.0, 40.0, 55.0}) {
      if (f >= fs / 2) continue;
      const double analytic = butterworth_bandpass_magnitude(cfg, fs, f);
      EXPECT_NEAR(cascade_magnitude(sections, fs, f), analytic, 1e-9 + 1e-7 * analytic)
          << "fs=" << fs << " f=" << f;
    }
    // -3 dB at the band edges, by construction of the prewarping.
    EXPECT_NEAR(cascade_magnitude(sections, fs, 7.0), std::sqrt(0.5), 1e-9);
    EXPECT_NEAR(cascade_magnitude(sections, fs, 30.0), std::sqrt(0.5), 1e-9);
  }
}

TEST(BandpassFilter, OddOrderDesignAlsoMatches) {
  BandpassConfig cfg;
  cfg.order = 3;
  const auto sections = design_butterworth_bandpass(cfg, 2048.0);
  EXPECT_EQ(sections.size(), 3u);
  for (const double f : {2.0, 7.0, 15.0, 30.0, 80.0}) {
    EXPECT_NEAR(cascade_magnitude(sections, 2048.0, f),
                butterworth_bandpass_magnitude(cfg, 2048.0, f), 1e-9);
  }
}

TEST(BandpassFilter, StreamingAttenuatesOutOfBandAndPassesInBand) {
  for (const double fs : {160.0, 2048.0}) {
    const double g15 = measured_gain(fs, 15.0);
    EXPECT_NEAR(g15, butterworth_bandpass_magnitude({}, fs, 15.0), 2e-3) << fs;
    EXPECT_GT(g15, 0.95);
    // Order-4 prototype: -48 dB at 2 Hz, -24 dB at 50 Hz (the resampler's low-pass adds more).
    const double g2 = measured_gain(fs, 2.0), g50 = measured_gain(fs, 50.0);
    EXPECT_NEAR(g2, butterworth_bandpass_magnitude({}, fs, 2.0), 1e-3) << fs;
    EXPECT_NEAR(g50, butterworth_bandpass_magnitude({}, fs, 50.0), 1e-3) << fs;
    EXPECT_LT(g2, 0.01) << fs;
    EXPECT_LT(g50, 0.1) << fs;
  }
}

TEST(BandpassFilter, RejectsInvalidDesigns) {
  EXPECT_THROW(design_butterworth_bandpass({7, 30, 4}, 50.0), std::invalid_argument);
  EXPECT_THROW(design_butterworth_bandpass({30, 7, 4}, 2048.0), std::invalid_argument);
  EXPECT_THROW(design_butterworth_bandpass({7, 30, 0}, 2048.0), std::invalid_argument);
  EXPECT_THROW(BandpassFilter({}, 2048.0, 0), std::invalid_argument);
}

TEST(BandpassFilter, ResetRestoresInitialState) {
  BandpassFilter f({}, 256.0, 1);
  std::vector<double> first, second;
  for (int pass = 0; pass < 2; ++pass) {
    auto& out = pass == 0 ? first : second;
    for (int i = 0; i < 100; ++i) {
      double x = std::cos(0.3 * i);
      f.process_sample(&x);
      out.push_back(x);
    }
    f.reset();
  }
  EXPECT_EQ(first, second);
}

}  // namespace
}  // namespace mindstep::decoder
