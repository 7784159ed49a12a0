#include "common/running_stats.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

TEST(RunningStats, MatchesTwoPassComputation) {
  std::mt19937 rng(7);
  std::normal_distribution<double> d(1e6, 3.0);  // large offset: naive sum of squares would fail
  std::vector<double> xs(10000);
  mindstep::common::RunningStats s;
  for (auto& x : xs) {
    x = d(rng);
    s.add(x);
  }
  double mean = 0;
  for (double x : xs) mean += x;
  mean /= xs.size();
  double var = 0;
  for (double x : xs) var += (x - mean) * (x - mean);
  var /= xs.size();
  EXPECT_NEAR(s.mean(), mean, 1e-9 * mean);
  EXPECT_NEAR(s.stddev(), std::sqrt(var), 1e-6);
  EXPECT_EQ(s.count(), xs.size());
}
