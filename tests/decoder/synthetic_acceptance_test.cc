// Acceptance on synthetic motor-imagery EEG (eeg::SyntheticEeg, default subject, 2048 Hz, 64
// channels): calibration -> training -> held-out trials -> online decoding of an intent script.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "decoder/evaluation.h"
#include "decoder/online_decoder.h"
#include "decoder/symmetric_features.h"
#include "decoder/trainer.h"
#include "eeg/synthetic_eeg.h"

namespace mindstep::decoder {
namespace {

// A cued calibration session in the style of the paper's (§6): blocks of rest, then a cue to
// imagine the left or the right arm, classes alternating in a seeded random order.
eeg::Recording cued_session(eeg::SyntheticEeg& gen, int trials, double rest_s, double cue_s,
                            unsigned seed) {
  eeg::Recording rec;
  rec.source = "synthetic";
  rec.sample_rate_hz = gen.sample_rate_hz();
  rec.labels = gen.montage().labels();
  rec.units.assign(rec.labels.size(), "uV");
  const auto fs = gen.sample_rate_hz();
  const auto rest_n = static_cast<Eigen::Index>(rest_s * fs);
  const auto cue_n = static_cast<Eigen::Index>(cue_s * fs);
  rec.samples.resize(trials * (rest_n + cue_n), static_cast<Eigen::Index>(gen.n_channels()));
  std::vector<int> order;
  for (int i = 0; i < trials; ++i) order.push_back(i % 2);
  std::mt19937 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  Eigen::Index row = 0;
  for (int i = 0; i < trials; ++i) {
    gen.set_intent(eeg::Intent::Rest);
    gen.generate(rec.samples.middleRows(row, rest_n));
    row += rest_n;
    const bool left = order[static_cast<std::size_t>(i)] == 0;
    rec.annotations.push_back({row / fs, cue_s, left ? "left" : "right"});
    gen.set_intent(left ? eeg::Intent::Left : eeg::Intent::Right);
    gen.generate(rec.samples.middleRows(row, cue_n));
    row += cue_n;
  }
  return rec;
}

TrainerConfig synthetic_config() {
  TrainerConfig c;
  c.labels.plus_texts = {"left"};
  c.labels.minus_texts = {"right"};
  // Skip the first second of a cue: ERD builds up (0.5 s time constant) and C_t follows it.
  c.dataset.epoch_start_s = 1.0;
  c.dataset.epoch_length_s = 3.0;
  return c;
}

TEST(DecoderSynthetic, HeldOutTrialsAndOnlineIntentScript) {
  eeg::SyntheticEegConfig cfg;  // default subject, 2048 Hz, 64 channels
  eeg::SyntheticEeg gen(cfg);
  // Short calibration (the full 3 x 5 min figure is produced by tools/bench/decoder).
  const eeg::Recording calibration = cued_session(gen, 30, 2.0, 4.0, 11);
  const TrainerConfig tc = synthetic_config();
  const DecoderModel model = train({calibration}, tc);
  std::printf("trained: %zu samples, rank %zu, %zu iterations, training accuracy %.3f\n",
              model.training.n_samples, model.training.rank, model.training.iterations,
              model.training.training_accuracy);

  // Held-out trials from the same subject, later in the session.
  const eeg::Recording test = cued_session(gen, 30, 2.0, 4.0, 12);
  const auto channels = model.channels;
  const auto sig = preprocess_recording(model.preprocessing, channels, test);
  const auto ds = build_dataset({sig}, calibration_trials(test, tc.labels), channels, tc.dataset);
  std::size_t correct = 0;
  std::vector<double> scores;
  std::vector<int> labels;
  for (Eigen::Index i = 0; i < ds.trial_mean_cov.rows(); ++i) {
    const double a = model.logit(from_svec(ds.trial_mean_cov.row(i).transpose(), channels.size()));
    correct += (a > 0) == (ds.trials[static_cast<std::size_t>(i)].trial.label > 0) ? 1 : 0;
    scores.push_back(a);
    labels.push_back(ds.trials[static_cast<std::size_t>(i)].trial.label);
  }
  const double accuracy = static_cast<double>(correct) / static_cast<double>(ds.trials.size());
  std::printf("held-out trial accuracy %.3f (%zu trials), AUC %.3f\n", accuracy, ds.trials.size(),
              roc_auc(scores, labels));
  EXPECT_GE(accuracy, 0.95);

  // Online: an intent script decoded chunk by chunk (16 samples = one 128-Hz period at 2048 Hz).
  OnlineDecoder dec(model, gen.montage().labels(), gen.sample_rate_hz());
  const std::vector<eeg::Intent> script = {
      eeg::Intent::Rest, eeg::Intent::Left,  eeg::Intent::Rest, eeg::Intent::Right,
      eeg::Intent::Rest, eeg::Intent::Right, eeg::Intent::Rest, eeg::Intent::Left,
      eeg::Intent::Rest, eeg::Intent::Left,  eeg::Intent::Rest, eeg::Intent::Right};
  const double block_s = 5.0;
  const double settle_s = 1.5;  // ERD onset + recursion time constant + filter delays
  Eigen::MatrixXd chunk(16, static_cast<Eigen::Index>(gen.n_channels()));
  double t = 0;
  int wrong = 0, rest_commands = 0;
  for (const auto intent : script) {
    gen.set_intent(intent);
    const int want = intent == eeg::Intent::Left ? 1 : intent == eeg::Intent::Right ? -1 : 0;
    int right_dir = 0;
    const double block_start = t;
    for (int c = 0; c < static_cast<int>(block_s * 128); ++c) {
      gen.generate(chunk);
      const auto res = dec.process(chunk, t);
      ASSERT_EQ(res.status, ChunkStatus::kOk);
      t += 16 / gen.sample_rate_hz();
      for (const auto& o : res.outputs) {
        if (o.command == 0) continue;
        if (want == 0) {
          ++rest_commands;
        } else if (o.source_time_s - block_start >= settle_s) {
          o.command == want ? ++right_dir : ++wrong;
        }
      }
    }
    if (want != 0) {
      EXPECT_GT(right_dir, 0) << "no command for intent " << eeg::to_string(intent)
                              << " in block at " << block_start << " s";
    }
  }
  std::printf("online script: %d wrong-direction commands, %d commands during rest blocks\n", wrong,
              rest_commands);
  EXPECT_EQ(wrong, 0);
}

}  // namespace
}  // namespace mindstep::decoder
