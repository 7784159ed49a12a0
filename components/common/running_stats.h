#pragma once
// Welford's running mean/variance with min/max: numerically stable over long runs, O(1) memory,
// no allocation — usable inside the 1-kHz loops.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace mindstep::common {

class RunningStats {
 public:
  void add(double x) {
    ++n_;
    const double d = x - mean_;
    mean_ += d / static_cast<double>(n_);
    m2_ += d * (x - mean_);
    min_ = std::min(min_, x);
    max_ = std::max(max_, x);
  }
  void reset() { *this = RunningStats{}; }
  std::uint64_t count() const { return n_; }
  double mean() const { return n_ ? mean_ : 0.0; }
  /// Population standard deviation.
  double stddev() const { return n_ > 1 ? std::sqrt(m2_ / static_cast<double>(n_)) : 0.0; }
  double min() const { return n_ ? min_ : 0.0; }
  double max() const { return n_ ? max_ : 0.0; }

 private:
  std::uint64_t n_ = 0;
  double mean_ = 0.0;
  double m2_ = 0.0;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
};

}  // namespace mindstep::common
