#pragma once
// Per-iteration timing samples of a loop benchmark reported as Google Benchmark counters:
// mean, p99 and max in microseconds (the figures DESIGN.md compares with the paper's).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <numeric>
#include <vector>

namespace mindstep::bench {

/// Sorts `samples_us` and sets counters mean_us, p99_us, max_us; returns the mean.
inline double report_samples(benchmark::State& state, std::vector<double>& samples_us) {
  std::sort(samples_us.begin(), samples_us.end());
  const double mean = samples_us.empty()
                          ? 0.0
                          : std::accumulate(samples_us.begin(), samples_us.end(), 0.0) /
                                static_cast<double>(samples_us.size());
  state.counters["mean_us"] = mean;
  state.counters["p99_us"] = samples_us.empty() ? 0.0 : samples_us[samples_us.size() * 99 / 100];
  state.counters["max_us"] = samples_us.empty() ? 0.0 : samples_us.back();
  return mean;
}

}  // namespace mindstep::bench
