#include "eeg/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mindstep::eeg {
namespace {

TEST(Random, SameSeedSameSequenceDifferentSeedDifferent) {
  Random a(42), b(42), c(43);
  int equal_c = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    equal_c += x == c.next_u64();
  }
  EXPECT_EQ(equal_c, 0);
}

TEST(Random, UniformAndGaussianMoments) {
  Random r(7);
  constexpr int kN = 200000;
  double su = 0, sg = 0, sg2 = 0, sg4 = 0;
  double umin = 1, umax = 0;
  for (int i = 0; i < kN; ++i) {
    const double u = r.uniform();
    umin = std::min(umin, u);
    umax = std::max(umax, u);
    su += u;
    const double g = r.gaussian();
    sg += g;
    sg2 += g * g;
    sg4 += g * g * g * g;
  }
  EXPECT_GE(umin, 0.0);
  EXPECT_LT(umax, 1.0);
  EXPECT_NEAR(su / kN, 0.5, 0.005);
  EXPECT_NEAR(sg / kN, 0.0, 0.01);
  EXPECT_NEAR(sg2 / kN, 1.0, 0.015);
  EXPECT_NEAR(sg4 / kN, 3.0, 0.1);  // Gaussian kurtosis
}

TEST(Random, BelowCoversRangeEvenly) {
  Random r(3);
  std::vector<int> counts(6, 0);
  for (int i = 0; i < 60000; ++i) ++counts[r.below(6)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

}  // namespace
}  // namespace mindstep::eeg
