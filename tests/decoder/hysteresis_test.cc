#include "decoder/hysteresis.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace mindstep::decoder
