#include "decoder/online_decoder.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>

#include "eeg/montage.h"

// Counts heap allocations so the test can check that process() allocates nothing.
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// GCC's -Wmismatched-new-delete cannot see that new is replaced too (malloc-backed).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace mindstep::decoder {
namespace {

DecoderModel test_model() {
  DecoderModel m;
  m.channels = {"FC3", "FCz", "FC4", "C5", "C3", "C1", "Cz", "C2", "C4", "C6", "CP3", "CPz", "CP4"};
  const auto n = static_cast<Eigen::Index>(m.channels.size());
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  Eigen::MatrixXd u(n, 2);
  for (int i = 0; i < u.size(); ++i) u.data()[i] = g(rng);
  m.w = u * Eigen::Vector2d(1.0, -1.5).asDiagonal() * u.transpose();
  m.b = 0.1;
  m.feature_scale = 50.0;
  m.covariance_window = 64;
  return m;
}

Eigen::MatrixXd noise(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 10);
  Eigen::MatrixXd x(rows, cols);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = g(rng);
  return x;
}

TEST(OnlineDecoder, OutputRateIsExactly128HzFor2048And160HzInput) {
  const auto& labels = eeg::physionet64_labels();
  for (const double fs : {2048.0, 160.0}) {
    OnlineDecoder dec(test_model(), labels, fs);
    std::mt19937 rng(1);
    std::uniform_int_distribution<int> len(1, 300);
    std::int64_t n_in = 0, n_out = 0;
    double last_time = -1;
    for (int c = 0; c < 400; ++c) {
      const Eigen::MatrixXd chunk = noise(len(rng), 64, static_cast<unsigned>(c));
      const auto res = dec.process(chunk, static_cast<double>(n_in) / fs);
      ASSERT_EQ(res.status, ChunkStatus::kOk);
      for (const auto& o : res.outputs) {
        ASSERT_TRUE(o.valid);
        ASSERT_TRUE(std::isfinite(o.logit));
        ASSERT_GT(o.source_time_s, last_time);
        // Output m carries the time of input floor(m * fs / 128).
        const auto expected_input = static_cast<std::int64_t>(std::floor(n_out * fs / 128.0));
        ASSERT_NEAR(o.source_time_s, static_cast<double>(expected_input) / fs, 1e-9);
        last_time = o.source_time_s;
        ++n_out;
      }
      n_in += chunk.rows();
    }
    const auto expected =
        static_cast<std::int64_t>(std::ceil(static_cast<double>(n_in) * 128.0 / fs));
    EXPECT_EQ(n_out, expected) << "fs=" << fs;
    EXPECT_EQ(static_cast<std::int64_t>(dec.outputs_emitted()), n_out);
  }
}

TEST(OnlineDecoder, NonFiniteChunkIsRejectedWithoutCorruptingState) {
  const auto& labels = eeg::physionet64_labels();
  OnlineDecoder a(test_model(), labels, 2048.0), b(test_model(), labels, 2048.0);
  std::vector<DecoderOutput> out_a, out_b;
  for (int c = 0; c < 300; ++c) {
    Eigen::MatrixXd chunk = noise(16, 64, static_cast<unsigned>(c));
    const double t0 = c * 16 / 2048.0;
    if (c == 150 || c == 151) {
      chunk(3, 7) = c == 150 ? std::numeric_limits<double>::quiet_NaN()
                             : std::numeric_limits<double>::infinity();
      const auto r = a.process(chunk, t0);
      EXPECT_EQ(r.status, ChunkStatus::kNonFinite);
      ASSERT_EQ(r.outputs.size(), 1u);  // the 128-Hz grid is kept
      EXPECT_FALSE(r.outputs[0].valid);
      EXPECT_EQ(r.outputs[0].command, 0);
      continue;  // b never sees the bad chunks
    }
    for (const auto& o : a.process(chunk, t0).outputs) out_a.push_back(o);
    for (const auto& o : b.process(chunk, t0).outputs) out_b.push_back(o);
  }
  EXPECT_EQ(a.rejected_chunks(), 2u);
  ASSERT_EQ(out_a.size(), out_b.size());
  // A 16-sample chunk at 2048 Hz is one output period, so skipping it leaves a's filters exactly
  // where b's are: everything after the rejection matches b's, apart from the hysteresis restart.
  for (std::size_t i = 0; i < out_a.size(); ++i) {
    ASSERT_TRUE(std::isfinite(out_a[i].logit)) << i;
    ASSERT_DOUBLE_EQ(out_a[i].logit, out_b[i].logit) << i;
  }
}

TEST(OnlineDecoder, BadChunksGiveStatusesNotExceptions) {
  const auto& labels = eeg::physionet64_labels();
  OnlineDecoderConfig cfg;
  cfg.max_chunk_samples = 64;
  OnlineDecoder dec(test_model(), labels, 2048.0, cfg);
  EXPECT_EQ(dec.process(noise(16, 63, 1), 0.0).status, ChunkStatus::kWrongChannelCount);
  EXPECT_EQ(dec.process(noise(65, 64, 1), 0.0).status, ChunkStatus::kTooLong);
  EXPECT_EQ(dec.process(noise(64, 64, 1), 0.0).status, ChunkStatus::kOk);
  EXPECT_EQ(dec.rejected_chunks(), 2u);
  EXPECT_STREQ(to_string(ChunkStatus::kNonFinite), "non-finite samples");
}

TEST(OnlineDecoder, RefusesModelWhoseChannelsTheStreamLacks) {
  const std::vector<std::string> stream = {"C3..", "C4..", "Cz..", "Fc3.", "Fcz."};
  try {
    OnlineDecoder dec(test_model(), stream, 2048.0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("FC4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("CPz"), std::string::npos) << msg;
    EXPECT_EQ(msg.find(" C3 "), std::string::npos) << msg;  // present channels are not listed
  }
  DecoderModel bad = test_model();
  bad.w = Eigen::MatrixXd::Zero(3, 3);
  EXPECT_THROW(OnlineDecoder(bad, eeg::physionet64_labels(), 2048.0), std::invalid_argument);
}

TEST(OnlineDecoder, ChannelOrderAndSpellingDoNotMatter) {
  const auto& labels = eeg::physionet64_labels();
  std::vector<std::string> shuffled_labels;
  std::vector<int> perm(64);
  for (int i = 0; i < 64; ++i) perm[i] = 63 - i;
  for (int i = 0; i < 64; ++i) {
    std::string l = labels[static_cast<std::size_t>(perm[i])];
    for (auto& ch : l) ch = static_cast<char>(std::tolower(ch));
    shuffled_labels.push_back(l + "..");
  }
  OnlineDecoder a(test_model(), labels, 160.0), b(test_model(), shuffled_labels, 160.0);
  for (int c = 0; c < 50; ++c) {
    const Eigen::MatrixXd chunk = noise(20, 64, static_cast<unsigned>(c));
    Eigen::MatrixXd permuted(20, 64);
    for (int i = 0; i < 64; ++i) permuted.col(i) = chunk.col(perm[i]);
    const auto ra = a.process(chunk, 0.0);
    const auto rb = b.process(permuted, 0.0);
    ASSERT_EQ(ra.outputs.size(), rb.outputs.size());
    for (std::size_t i = 0; i < ra.outputs.size(); ++i) {
      ASSERT_DOUBLE_EQ(ra.outputs[i].logit, rb.outputs[i].logit);
    }
  }
}

TEST(OnlineDecoder, ProcessDoesNotAllocateAndResetRestarts) {
  OnlineDecoder dec(test_model(), eeg::physionet64_labels(), 2048.0);
  const Eigen::MatrixXd chunk = noise(16, 64, 3);
  Eigen::MatrixXd bad = chunk;
  bad(0, 0) = std::numeric_limits<double>::quiet_NaN();
  const double first = dec.process(chunk, 0.0).outputs[0].logit;
  const long before = g_allocations.load();
  for (int i = 0; i < 200; ++i) dec.process(i % 50 == 7 ? bad : chunk, i / 128.0);
  EXPECT_EQ(g_allocations.load() - before, 0);
  dec.reset();
  EXPECT_EQ(dec.rejected_chunks(), 0u);
  EXPECT_DOUBLE_EQ(dec.process(chunk, 0.0).outputs[0].logit, first);
}

// The timing counters count what process() did: every accepted input sample once, every valid
// output once, split by its command; rejected chunks count nothing. (Speed is not tested.)
TEST(OnlineDecoder, TimingCountsSamplesAndStepsByCommand) {
  HysteresisConfig h;
  h.p_thresh = 0.5;  // many commands, so both step counters fill
  OnlineDecoderConfig oc;
  oc.hysteresis = h;
  OnlineDecoder dec(test_model(), eeg::physionet64_labels(), 160.0, oc);
  Eigen::MatrixXd bad = noise(20, 64, 9);
  bad(3, 5) = std::numeric_limits<double>::infinity();
  std::uint64_t samples = 0, with_command = 0, without = 0;
  for (int c = 0; c < 60; ++c) {
    const bool reject = c % 13 == 5;
    const Eigen::MatrixXd chunk = reject ? bad : noise(17, 64, static_cast<unsigned>(100 + c));
    const auto res = dec.process(chunk, c * 0.2);
    if (!reject) samples += static_cast<std::uint64_t>(chunk.rows());
    for (const auto& o : res.outputs) {
      if (!o.valid) continue;
      (o.command != 0 ? with_command : without) += 1;
    }
  }
  const DecoderTiming& t = dec.timing();
  EXPECT_EQ(t.samples, samples);
  EXPECT_EQ(t.steps_command, with_command);
  EXPECT_EQ(t.steps_no_command, without);
  EXPECT_GT(with_command, 10u);
  EXPECT_GT(without, 10u);
  EXPECT_GT(t.buffering_ns, 0);
  EXPECT_GT(t.classify_command_ns + t.classify_no_command_ns, 0);
  EXPECT_NEAR(t.mean_buffering_us(), t.buffering_ns * 1e-3 / static_cast<double>(samples), 1e-12);
  // reset() restarts the pipeline but not the run's timing; reset_timing() clears it.
  const DecoderTiming copy = t;
  dec.reset();
  EXPECT_EQ(dec.timing().samples, samples);
  dec.reset_timing();
  EXPECT_EQ(dec.timing().samples, 0u);
  EXPECT_EQ(dec.timing().mean_classify_command_us(), 0.0);
  DecoderTiming sum;
  sum += copy;
  sum += copy;
  EXPECT_EQ(sum.steps_command, 2 * with_command);
  EXPECT_EQ(sum.buffering_ns, 2 * copy.buffering_ns);
}

}  // namespace
}  // namespace mindstep::decoder
