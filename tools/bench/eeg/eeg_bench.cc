// Cost of the EEG core: synthetic generation per 2048-Hz, 64-channel sample (the live source
// produces 16-sample chunks at 128 Hz), and reading a real EDF+ recording.
//
// Run: eeg_bench [--benchmark_filter=...]; the reader benchmark needs MINDSTEP_SHARED_DIR (the
// shared data folder) and is skipped without it.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "eeg/eeg_file_reader.h"
#include "eeg/synthetic_eeg.h"

namespace {

using mindstep::eeg::SyntheticEeg;
using mindstep::eeg::SyntheticEegConfig;

void BM_SyntheticEegChunk(benchmark::State& state) {
  SyntheticEegConfig cfg;  // 2048 Hz, the 64 PhysioNet channels
  cfg.blink_rate_per_min = state.range(1) != 0 ? 15 : 0;
  cfg.emg_burst_rate_per_min = state.range(1) != 0 ? 6 : 0;
  cfg.line_noise_uV = state.range(1) != 0 ? 2 : 0;
  SyntheticEeg eeg(cfg);
  Eigen::MatrixXd chunk(state.range(0), static_cast<Eigen::Index>(eeg.n_channels()));
  for (auto _ : state) {
    eeg.generate(chunk);
    benchmark::DoNotOptimize(chunk.data());
    benchmark::ClobberMemory();
  }
  const double samples =
      static_cast<double>(state.iterations()) * static_cast<double>(state.range(0));
  state.SetItemsProcessed(static_cast<std::int64_t>(samples));
  // Seconds of compute per multichannel sample, and how many times faster than real time.
  state.counters["s_per_sample"] =
      benchmark::Counter(samples, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["x_realtime"] =
      benchmark::Counter(samples / cfg.sample_rate_hz, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SyntheticEegChunk)
    ->ArgNames({"chunk", "artifacts"})
    ->Args({16, 0})
    ->Args({16, 1})
    ->Args({1, 0})
    ->Args({2048, 0});

void BM_ReadPhysioNetEdf(benchmark::State& state) {
  const char* shared = std::getenv("MINDSTEP_SHARED_DIR");
  const std::filesystem::path file =
      std::filesystem::path(shared != nullptr ? shared : "") / "data/eeg/eegmmidb/S001R04.edf";
  if (shared == nullptr || !std::filesystem::exists(file)) {
    state.SkipWithError("set MINDSTEP_SHARED_DIR to the shared folder to run this benchmark");
    return;
  }
  for (auto _ : state) {
    auto rec = mindstep::eeg::read_recording(file);
    benchmark::DoNotOptimize(rec.samples.data());
  }
}
BENCHMARK(BM_ReadPhysioNetEdf)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
