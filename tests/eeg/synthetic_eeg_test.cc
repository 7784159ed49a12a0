#include "eeg/synthetic_eeg.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "spectrum.h"

// Counts heap allocations (glibc: every allocator path, Eigen's and operator new's, goes through
// malloc) while a test enables counting, to check the hot path's "no allocation" contract.
namespace {
std::atomic<bool> g_count_allocations{false};
std::atomic<long> g_allocations{0};
}  // namespace
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  if (g_count_allocations.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_malloc(size);
}

namespace mindstep::eeg {
namespace {

using test::welch;

Eigen::MatrixXd run(SyntheticEeg& eeg, double seconds, Eigen::Index chunk = 16) {
  const auto n = static_cast<Eigen::Index>(std::lround(seconds * eeg.sample_rate_hz()));
  Eigen::MatrixXd out(n, static_cast<Eigen::Index>(eeg.n_channels()));
  for (Eigen::Index i = 0; i < n; i += chunk) {
    const Eigen::Index m = std::min(chunk, n - i);
    eeg.generate(out.middleRows(i, m));
  }
  return out;
}

Eigen::VectorXd channel(const SyntheticEeg& eeg, const Eigen::MatrixXd& x, const char* label) {
  return x.col(static_cast<Eigen::Index>(*eeg.montage().index_of(label)));
}

// Least-squares slope of log10(PSD) against log10(f) over the given bands.
double log_log_slope(const test::Psd& psd, std::initializer_list<std::pair<double, double>> bands) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (auto [lo, hi] : bands) {
    for (double f = lo; f <= hi; f += psd.df) {
      const double x = std::log10(f), y = std::log10(psd.at(f));
      sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
    }
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

TEST(SyntheticEeg, PinkBackgroundAndPosteriorAlphaPeak) {
  SyntheticEegConfig cfg;
  cfg.sample_rate_hz = 512;
  SyntheticEeg eeg(cfg);
  const Eigen::MatrixXd x = run(eeg, 120);
  // Fz is far from every rhythm generator: background + sensor noise only.
  const auto fz = welch(channel(eeg, x, "Fz"), 512, 1024);
  const double slope = log_log_slope(fz, {{2, 6}, {32, 60}});
  EXPECT_GT(slope, -1.4) << "1/f background expected";
  EXPECT_LT(slope, -0.6) << "1/f background expected";
  EXPECT_GT(fz.band_mean(2, 4), 10 * fz.band_mean(40, 60));
  for (const char* label : {"O1", "O2"}) {
    const auto p = welch(channel(eeg, x, label), 512, 1024);
    // Peak frequency of 6-14 Hz near alpha_hz, and well above the 1/f trend through its flanks.
    double best = 0, best_f = 0;
    for (double f = 6; f <= 14; f += p.df) {
      if (p.at(f) > best) best = p.at(f), best_f = f;
    }
    EXPECT_NEAR(best_f, cfg.alpha_hz, 1.0) << label;
    const double trend = std::sqrt(p.band_mean(5, 6.5) * 5.75 * p.band_mean(15, 17) * 16) / 10;
    EXPECT_GT(p.band_mean(9.5, 10.5), 5 * trend) << label;
  }
  // No alpha peak at the frontal midline.
  EXPECT_LT(fz.band_mean(9.5, 10.5),
            2 * std::sqrt(fz.band_mean(5, 6.5) * 5.75 * fz.band_mean(15, 17) * 16) / 10);
}

struct ErdResult {
  // Amplitude during imagery / during rest: of the sensorimotor rhythm itself (mu-band power with
  // the same-seed rhythm-free background subtracted), and of the raw mu-band signal.
  double c3_rhythm, c4_rhythm, c3_raw, c4_raw;
};

ErdResult mu_amplitude_ratio(Intent imagery, const SyntheticEegConfig& cfg) {
  const double fs = cfg.sample_rate_hz;
  struct Powers {
    double rest_c3, rest_c4, task_c3, task_c4;
  };
  auto measure = [&](const SyntheticEegConfig& c) {
    SyntheticEeg eeg(c);
    const Eigen::MatrixXd rest = run(eeg, 40);
    eeg.set_intent(imagery);
    run(eeg, 2.0);  // ERD onset (time constant 0.5 s)
    const Eigen::MatrixXd task = run(eeg, 40);
    auto mu_power = [&](const Eigen::MatrixXd& x, const char* label) {
      return welch(channel(eeg, x, label), fs, 4096).band_power(cfg.mu_hz - 1.5, cfg.mu_hz + 1.5);
    };
    return Powers{mu_power(rest, "C3"), mu_power(rest, "C4"), mu_power(task, "C3"),
                  mu_power(task, "C4")};
  };
  const Powers with = measure(cfg);
  SyntheticEegConfig silent = cfg;  // same seed: identical background and sensor noise
  silent.mu_uV = 0;
  silent.beta_uV = 0;
  const Powers bg = measure(silent);
  return {std::sqrt((with.task_c3 - bg.task_c3) / (with.rest_c3 - bg.rest_c3)),
          std::sqrt((with.task_c4 - bg.task_c4) / (with.rest_c4 - bg.rest_c4)),
          std::sqrt(with.task_c3 / with.rest_c3), std::sqrt(with.task_c4 / with.rest_c4)};
}

TEST(SyntheticEeg, LeftImageryDesynchronizesRightHemisphere) {
  SyntheticEegConfig cfg;  // defaults: 2048 Hz, 64 channels, erd_depth 0.5
  const ErdResult r = mu_amplitude_ratio(Intent::Left, cfg);
  EXPECT_NEAR(r.c4_rhythm, 1.0 - cfg.erd_depth, 0.1);
  EXPECT_GT(r.c3_rhythm, 0.9);
  EXPECT_LT(r.c3_rhythm, 1.1 + cfg.ers_fraction);
  // What a decoder sees: a clear drop at C4, none at C3.
  EXPECT_LT(r.c4_raw, 1.0 - cfg.erd_depth / 2);
  EXPECT_GT(r.c3_raw, 0.9);
}

TEST(SyntheticEeg, RightImageryDesynchronizesLeftHemisphere) {
  SyntheticEegConfig cfg;
  cfg.seed = 7;
  cfg.erd_depth = 0.7;
  const ErdResult r = mu_amplitude_ratio(Intent::Right, cfg);
  EXPECT_NEAR(r.c3_rhythm, 1.0 - cfg.erd_depth, 0.1);
  EXPECT_GT(r.c4_rhythm, 0.9);
  EXPECT_LT(r.c4_rhythm, 1.1 + cfg.ers_fraction);
  EXPECT_LT(r.c3_raw, 1.0 - cfg.erd_depth / 2);
  EXPECT_GT(r.c4_raw, 0.9);
}

TEST(SyntheticEeg, ErdFollowsFirstOrderOnset) {
  SyntheticEegConfig cfg;
  cfg.sample_rate_hz = 1000;
  SyntheticEeg eeg(cfg);
  EXPECT_DOUBLE_EQ(eeg.left_rhythm_gain(), 1.0);
  eeg.set_intent(Intent::Left);
  run(eeg, cfg.erd_time_constant_s);  // one time constant
  const double done = 1.0 - std::exp(-1.0);
  EXPECT_NEAR(eeg.right_rhythm_gain(), 1.0 - cfg.erd_depth * done, 1e-3);
  EXPECT_NEAR(eeg.left_rhythm_gain(), 1.0 + cfg.ers_fraction * done, 1e-3);
  eeg.set_intent(Intent::Rest);
  run(eeg, 10 * cfg.erd_time_constant_s);
  EXPECT_NEAR(eeg.right_rhythm_gain(), 1.0, 1e-3);
  EXPECT_NEAR(eeg.left_rhythm_gain(), 1.0, 1e-3);
}

double correlation(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::ArrayXd da = a.array() - a.mean(), db = b.array() - b.mean();
  return (da * db).sum() / std::sqrt(da.square().sum() * db.square().sum());
}

TEST(SyntheticEeg, NeighbouringElectrodesCorrelateMoreThanDistantOnes) {
  SyntheticEegConfig cfg;
  cfg.sample_rate_hz = 256;
  SyntheticEeg eeg(cfg);
  const Eigen::MatrixXd x = run(eeg, 60);
  const Montage& m = eeg.montage();
  const auto nb = m.neighbours(4, 0.6);
  // Correlation matrix from standardized columns.
  Eigen::MatrixXd z = x.rowwise() - x.colwise().mean();
  z = z.array().rowwise() / (z.colwise().norm().array() + 1e-300);
  const Eigen::MatrixXd corr = z.transpose() * z;
  double near = 0, far = 0;
  int n_near = 0, n_far = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    for (std::size_t j : nb[i]) {
      near += corr(i, j);
      ++n_near;
    }
    for (std::size_t j = 0; j < m.size(); ++j) {
      if (m.angle(i, j) > std::numbers::pi / 2) {
        far += std::abs(corr(i, j));
        ++n_far;
      }
    }
  }
  near /= n_near;
  far /= n_far;
  EXPECT_GT(near, 0.6);
  EXPECT_LT(far, 0.15);
  EXPECT_GT(correlation(channel(eeg, x, "C3"), channel(eeg, x, "C1")),
            correlation(channel(eeg, x, "C3"), channel(eeg, x, "C4")) + 0.3);
  // Per-electrode RMS close to the configured background (plus rhythms and sensor noise).
  const double rms_fz =
      std::sqrt((channel(eeg, x, "Fz").array() - channel(eeg, x, "Fz").mean()).square().mean());
  EXPECT_NEAR(rms_fz, std::hypot(cfg.background_uV, cfg.sensor_noise_uV), 2.5);
}

TEST(SyntheticEeg, LineNoiseAppearsAtLineFrequency) {
  SyntheticEegConfig cfg;
  cfg.sample_rate_hz = 512;
  cfg.labels = {"C3", "Cz", "C4", "Pz"};
  SyntheticEegConfig noisy = cfg;
  noisy.line_noise_uV = 5;
  SyntheticEeg clean_eeg(cfg), noisy_eeg(noisy);
  const auto clean = welch(run(clean_eeg, 30).col(1), 512, 1024);
  const auto dirty = welch(run(noisy_eeg, 30).col(1), 512, 1024);
  const double flank = (dirty.band_mean(44, 48) + dirty.band_mean(52, 56)) / 2;
  EXPECT_GT(dirty.at(50), 50 * flank);
  EXPECT_LT(clean.at(50), 3 * (clean.band_mean(44, 48) + clean.band_mean(52, 56)) / 2);
  // Total 50 Hz power close to A^2/2 times the channel's pick-up factor (0.7..1.3).
  const double line_power = dirty.band_power(49, 51) - clean.band_power(49, 51);
  EXPECT_GT(line_power, 0.49 * 12.5 * 0.9);
  EXPECT_LT(line_power, 1.69 * 12.5 * 1.1);
}

TEST(SyntheticEeg, SameSeedSameSamplesWhateverTheChunking) {
  SyntheticEegConfig cfg;
  cfg.blink_rate_per_min = 20;
  cfg.emg_burst_rate_per_min = 10;
  cfg.line_noise_uV = 2;
  cfg.popping_channel = "T8";
  SyntheticEeg a(cfg), b(cfg), c(cfg);
  const Eigen::MatrixXd xa = run(a, 3, 16);
  const Eigen::MatrixXd xb = run(b, 3, 7);
  Eigen::MatrixXd xc = run(c, 3, 1000);
  EXPECT_EQ((xa - xb).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((xa - xc).cwiseAbs().maxCoeff(), 0.0);
  cfg.seed = 2;
  SyntheticEeg d(cfg);
  const Eigen::MatrixXd xd = run(d, 3, 16);
  EXPECT_GT((xa - xd).cwiseAbs().maxCoeff(), 1.0);
  EXPECT_GT(std::abs(correlation(xa.col(10), xd.col(10))), 0.0);
  EXPECT_LT(std::abs(correlation(xa.col(10), xd.col(10))), 0.2);
}

TEST(SyntheticEeg, ArtifactsAddOnTopOfTheCleanSignal) {
  SyntheticEegConfig cfg;
  cfg.sample_rate_hz = 512;
  SyntheticEegConfig art = cfg;
  art.blink_rate_per_min = 30;
  art.emg_burst_rate_per_min = 20;
  art.flat_channel = "Oz";
  art.popping_channel = "PO3";
  art.popping_rate_per_min = 20;
  SyntheticEeg clean_eeg(cfg), art_eeg(art);
  const Eigen::MatrixXd clean = run(clean_eeg, 60);
  const Eigen::MatrixXd dirty = run(art_eeg, 60);
  const Eigen::MatrixXd diff = dirty - clean;
  const Montage& m = clean_eeg.montage();
  auto col = [&](const Eigen::MatrixXd& x, const char* l) {
    return Eigen::VectorXd(x.col(static_cast<Eigen::Index>(*m.index_of(l))));
  };
  // Blinks: positive frontal deflections peaking near blink_uV at Fpz, nothing at the back.
  EXPECT_NEAR(col(diff, "Fpz").maxCoeff(), art.blink_uV, 2.0);
  EXPECT_GT(col(diff, "Fpz").minCoeff(), -1e-3);  // only the far EMG tail can be negative
  EXPECT_GT(col(diff, "Fp1").maxCoeff(), 0.5 * art.blink_uV);
  EXPECT_LT(col(diff, "Pz").cwiseAbs().maxCoeff(), 1.0);
  // EMG: band-limited 20-100 Hz bursts at the temples.
  const auto emg = welch(col(diff, "T7") + col(diff, "T8"), 512, 512);
  EXPECT_GT(emg.band_mean(30, 90), 20 * emg.band_mean(2, 8));
  EXPECT_GT(emg.band_mean(30, 90), 20 * emg.band_mean(170, 250));
  EXPECT_LT(col(diff, "Cz").cwiseAbs().maxCoeff(), 0.05 * col(diff, "T7").cwiseAbs().maxCoeff());
  // Flat channel: exactly zero. Popping: jumps of popping_uV at PO3 only.
  EXPECT_EQ(col(dirty, "Oz").cwiseAbs().maxCoeff(), 0.0);
  const Eigen::VectorXd pop = col(diff, "PO3");
  double largest_jump = 0;
  for (Eigen::Index i = 1; i < pop.size(); ++i)
    largest_jump = std::max(largest_jump, std::abs(pop(i) - pop(i - 1)));
  EXPECT_GT(largest_jump, 0.9 * art.popping_uV);
  EXPECT_LT(col(diff, "POz").cwiseAbs().maxCoeff(), 1.0);
}

TEST(SyntheticEeg, GenerateDoesNotAllocate) {
  SyntheticEegConfig cfg;
  cfg.blink_rate_per_min = 60;
  cfg.emg_burst_rate_per_min = 60;
  cfg.line_noise_uV = 1;
  cfg.popping_channel = "C5";
  cfg.popping_rate_per_min = 60;
  cfg.flat_channel = "C6";
  SyntheticEeg eeg(cfg);
  Eigen::MatrixXd chunk(16, 64);
  eeg.generate(chunk);
  // Sanity check of the counter itself.
  g_count_allocations = true;
  void* volatile probe = std::malloc(64);
  g_count_allocations = false;
  std::free(probe);
  ASSERT_EQ(g_allocations.exchange(0), 1);

  g_count_allocations = true;
  for (int i = 0; i < 128 * 5; ++i) eeg.generate(chunk);  // 5 s at 128 Hz
  g_count_allocations = false;
  EXPECT_EQ(g_allocations.exchange(0), 0);
}

TEST(SyntheticEeg, RejectsBadConfiguration) {
  auto message = [](SyntheticEegConfig cfg) -> std::string {
    try {
      SyntheticEeg eeg(cfg);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  SyntheticEegConfig cfg;
  cfg.erd_depth = 1.5;
  EXPECT_NE(message(cfg).find("erd_depth = 1.5"), std::string::npos) << message(cfg);
  cfg = {};
  cfg.sample_rate_hz = 0;
  EXPECT_NE(message(cfg).find("sample_rate_hz"), std::string::npos);
  cfg = {};
  cfg.labels = {"C3", "Cx"};
  EXPECT_NE(message(cfg).find("'Cx'"), std::string::npos) << message(cfg);
  cfg = {};
  cfg.flat_channel = "A1";
  EXPECT_NE(message(cfg).find("flat_channel"), std::string::npos);
  cfg = {};
  cfg.sample_rate_hz = 80;
  cfg.line_noise_uV = 1;  // 50 Hz above Nyquist
  EXPECT_NE(message(cfg).find("line_hz"), std::string::npos) << message(cfg);
  cfg = {};
  cfg.sample_rate_hz = 160;
  cfg.emg_burst_rate_per_min = 1;
  EXPECT_NE(message(cfg).find("EMG"), std::string::npos) << message(cfg);

  SyntheticEeg eeg(SyntheticEegConfig{});
  Eigen::MatrixXd wrong(16, 63);
  try {
    eeg.generate(wrong);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("63"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("64"), std::string::npos);
  }
}

}  // namespace
}  // namespace mindstep::eeg
