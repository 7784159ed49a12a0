#include "decoder/hysteresis.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

namespace mindstep::decoder {
namespace {

std::vector<int> run(Hysteresis& h, const std::vector<double>& p_plus) {
  std::vector<int> c;
  for (const double p : p_plus) c.push_back(h.update(p, 1.0 - p));
  return c;
}

TEST(Hysteresis, EquationSevenTransitions) {
  Hysteresis h;  // P_thresh 0.6, left (k=+1) -> +1
  // Sustained +1 evidence: +1 is not re-sent while c_{t-1} = +1, so it alternates with 0.
  EXPECT_EQ(run(h, {0.7, 0.7, 0.7, 0.7}), (std::vector<int>{1, 0, 1, 0}));
  h.reset();
  // Below threshold on both sides -> 0; exactly at threshold is not "greater than".
  EXPECT_EQ(run(h, {0.5, 0.6, 0.4, 0.41}), (std::vector<int>{0, 0, 0, 0}));
  // Direct switch from +1 to -1 is allowed (c_{t-1} = +1 != -1), then -1 alternates.
  h.reset();
  EXPECT_EQ(run(h, {0.9, 0.1, 0.1, 0.1, 0.5, 0.9}), (std::vector<int>{1, -1, 0, -1, 0, 1}));
}

TEST(Hysteresis, CommandMappingAndForcedZero) {
  Hysteresis h({0.6, -1});  // k = +1 -> way-point down
  EXPECT_EQ(run(h, {0.9, 0.9, 0.05}), (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(h.previous_command(), 1);
  h.force_zero();
  EXPECT_EQ(h.previous_command(), 0);
  // After forcing 0 the next confident -1 (class) step sends again immediately.
  EXPECT_EQ(h.update(0.05, 0.95), 1);
}

TEST(Hysteresis, HigherThresholdNeedsMoreConfidence) {
  Hysteresis h({0.8, 1});
  EXPECT_EQ(run(h, {0.7, 0.75, 0.81}), (std::vector<int>{0, 0, 1}));
}

TEST(Hysteresis, RejectsInvalidConfig) {
  EXPECT_THROW(Hysteresis({0.4, 1}), std::invalid_argument);
  EXPECT_THROW(Hysteresis({1.0, 1}), std::invalid_argument);
  EXPECT_THROW(Hysteresis({0.6, 0}), std::invalid_argument);
}

// Commands sent over `steps` steps of a constant p (and 1 - p for the other class).
std::vector<int> sustained(Hysteresis& h, double p_plus, int steps) {
  return run(h, std::vector<double>(static_cast<std::size_t>(steps), p_plus));
}
int count(const std::vector<int>& c, int value) {
  int n = 0;
  for (const int x : c) n += x == value ? 1 : 0;
  return n;
}
HysteresisConfig with(double refractory_s, bool rearm) {
  HysteresisConfig c;
  c.refractory_s = refractory_s;
  c.rearm = rearm;
  return c;
}

// 2 s at 128 Hz = 256 steps of p = 0.9: the literal rule sends every other step (128), a 0.25-s
// refractory one command per 32 steps (steps 0, 32, ..., 224: 8), re-arming a single one.
TEST(Hysteresis, SustainedEvidenceCommandCountPerRule) {
  Hysteresis literal;
  const auto l = sustained(literal, 0.9, 256);
  EXPECT_EQ(count(l, +1), 128);
  EXPECT_EQ(count(l, -1), 0);
  for (std::size_t i = 0; i < l.size(); ++i) EXPECT_EQ(l[i], i % 2 == 0 ? 1 : 0) << i;

  Hysteresis refractory(with(0.25, false));
  EXPECT_EQ(refractory.refractory_steps(), 32);
  const auto r = sustained(refractory, 0.9, 256);
  EXPECT_EQ(count(r, +1), 8);
  for (std::size_t i = 0; i < r.size(); ++i) EXPECT_EQ(r[i], i % 32 == 0 ? 1 : 0) << i;

  Hysteresis rearm(with(0.0, true));
  const auto a = sustained(rearm, 0.9, 256);
  EXPECT_EQ(count(a, +1), 1);
  EXPECT_EQ(a.front(), 1);

  // Both rules: the refractory time and one command per excursion.
  Hysteresis both(with(0.25, true));
  EXPECT_EQ(count(sustained(both, 0.9, 256), +1), 1);
}

TEST(Hysteresis, RefractoryInStepsFollowsTheStepRate) {
  HysteresisConfig c = with(0.25, false);
  c.step_rate_hz = 64.0;
  Hysteresis h(c);
  EXPECT_EQ(h.refractory_steps(), 16);
  EXPECT_EQ(count(sustained(h, 0.9, 128), +1), 8);  // 2 s at 64 Hz
  // A refractory between two steps rounds up: 0.1 s x 128 Hz = 12.8 -> 13 steps.
  Hysteresis up(with(0.1, false));
  EXPECT_EQ(up.refractory_steps(), 13);
  EXPECT_EQ(count(sustained(up, 0.9, 130), +1), 10);  // steps 0, 13, ..., 117
}

TEST(Hysteresis, DipBelowThresholdRearms) {
  Hysteresis h(with(0.0, true));
  std::vector<double> p(20, 0.9);
  p[10] = 0.6;  // at the threshold: not above, so it re-arms
  const auto c = run(h, p);
  EXPECT_EQ(count(c, +1), 2);
  EXPECT_EQ(c[0], 1);
  EXPECT_EQ(c[11], 1);  // first step above the threshold after the dip
  // A dip that stays above the threshold does not re-arm.
  h.reset();
  std::vector<double> q(20, 0.9);
  q[10] = 0.61;
  EXPECT_EQ(count(run(h, q), +1), 1);
}

TEST(Hysteresis, RefractoryEndsAfterItsTime) {
  Hysteresis h(with(0.25, false));
  std::vector<double> p(40, 0.9);
  for (int i = 5; i < 20; ++i) p[static_cast<std::size_t>(i)] = 0.5;  // a dip does not shorten it
  const auto c = run(h, p);
  EXPECT_EQ(c[0], 1);
  for (int i = 1; i < 32; ++i) EXPECT_EQ(c[static_cast<std::size_t>(i)], 0) << i;
  EXPECT_EQ(c[32], 1);
}

TEST(Hysteresis, SignsAreIndependent) {
  for (const auto& cfg : {with(0.25, false), with(0.0, true), with(0.25, true)}) {
    Hysteresis h(cfg);
    // +1 then immediately -1: the +1 refractory / disarm does not hold back the -1.
    EXPECT_EQ(run(h, {0.9, 0.1}), (std::vector<int>{1, -1}));
    // Back to +1 evidence: refractory still under a refractory time; under rearm alone the
    // step at 0.1 re-armed +1.
    const int next = h.update(0.9, 0.1);
    if (cfg.refractory_s > 0) {
      EXPECT_EQ(next, 0);
    } else {
      EXPECT_EQ(next, 1);
    }
  }
  // With the mapping reversed, the rules follow the class: class +1 sends -1.
  HysteresisConfig m = with(0.25, false);
  m.plus_command = -1;
  Hysteresis h(m);
  const auto c = sustained(h, 0.9, 64);
  EXPECT_EQ(count(c, -1), 2);
  EXPECT_EQ(count(c, +1), 0);
}

TEST(Hysteresis, SkippedStepsCountTowardsTheRefractory) {
  Hysteresis h(with(0.25, false));
  EXPECT_EQ(h.update(0.9, 0.1), 1);
  h.force_zero();
  h.skip(30);                        // a rejected chunk's outputs
  EXPECT_EQ(h.update(0.9, 0.1), 0);  // 31 steps since the command
  EXPECT_EQ(h.update(0.9, 0.1), 1);  // 32
}

TEST(Hysteresis, InvalidRateSettingsNameTheKey) {
  auto message = [](const HysteresisConfig& c) {
    try {
      Hysteresis h(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  HysteresisConfig c = with(-0.1, false);
  EXPECT_NE(message(c).find("hysteresis.refractory_s"), std::string::npos) << message(c);
  c.refractory_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(c).find("hysteresis.refractory_s"), std::string::npos) << message(c);
  c.refractory_s = 1e6;
  EXPECT_NE(message(c).find("hysteresis.refractory_s"), std::string::npos) << message(c);
  c = with(0.25, false);
  c.step_rate_hz = 0.0;
  EXPECT_NE(message(c).find("hysteresis.step_rate_hz"), std::string::npos) << message(c);
  c.step_rate_hz = std::numeric_limits<double>::infinity();
  EXPECT_NE(message(c).find("hysteresis.step_rate_hz"), std::string::npos) << message(c);
  EXPECT_NE(message({0.4, 1}).find("hysteresis.p_thresh"), std::string::npos);
}

}  // namespace
}  // namespace mindstep::decoder
