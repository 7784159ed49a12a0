#include "eeg/synthetic_recording.h"

#include <gtest/gtest.h>

#include <cmath>

#include "spectrum.h"

namespace mindstep::eeg {
namespace {

// Mean mu-band power of one channel over the cue intervals of one intent, skipping each cue's
// first second (ERD onset).
double mu_power(const Recording& rec, const std::vector<Cue>& cues, Intent intent,
                Eigen::Index channel, double mu_hz) {
  double sum = 0;
  int n = 0;
  for (const Cue& c : cues) {
    if (c.intent != intent || c.duration_s < 3) continue;
    const auto start = static_cast<Eigen::Index>((c.onset_s + 1.0) * rec.sample_rate_hz);
    const auto len = static_cast<Eigen::Index>(2.0 * rec.sample_rate_hz);
    const Eigen::VectorXd x = rec.samples.col(channel).segment(start, len);
    sum += test::welch(x, rec.sample_rate_hz, 256).band_power(mu_hz - 1.5, mu_hz + 1.5);
    ++n;
  }
  return sum / n;
}

TEST(SyntheticRecording, CalibrationSessionCarriesCuesAndErd) {
  SyntheticEegConfig eeg_cfg;
  eeg_cfg.sample_rate_hz = 256;
  CueParadigmConfig cue_cfg;
  cue_cfg.sessions = 1;
  cue_cfg.trials_per_class = 8;
  cue_cfg.rest_duration_s = 4.0;
  const CueParadigm paradigm(cue_cfg);
  const Recording rec = synthesize_recording(eeg_cfg, paradigm);
  EXPECT_EQ(rec.source, "synthetic");
  EXPECT_EQ(rec.labels, physionet64_labels());
  EXPECT_EQ(rec.units.front(), "uV");
  EXPECT_EQ(rec.samples.rows(), std::llround(paradigm.duration_s() * 256));
  ASSERT_EQ(rec.annotations.size(), paradigm.cues().size());
  EXPECT_EQ(rec.annotations[1].text, paradigm.cues()[1].text);

  const Montage m(rec.labels);
  const auto c3 = static_cast<Eigen::Index>(*m.index_of("C3"));
  const auto c4 = static_cast<Eigen::Index>(*m.index_of("C4"));
  const auto& cues = paradigm.cues();
  // Left imagery lowers mu power over C4 relative to rest; right imagery over C3.
  EXPECT_LT(mu_power(rec, cues, Intent::Left, c4, eeg_cfg.mu_hz),
            0.6 * mu_power(rec, cues, Intent::Rest, c4, eeg_cfg.mu_hz));
  EXPECT_LT(mu_power(rec, cues, Intent::Right, c3, eeg_cfg.mu_hz),
            0.6 * mu_power(rec, cues, Intent::Rest, c3, eeg_cfg.mu_hz));
  EXPECT_GT(mu_power(rec, cues, Intent::Left, c3, eeg_cfg.mu_hz),
            0.8 * mu_power(rec, cues, Intent::Rest, c3, eeg_cfg.mu_hz));
}

TEST(SyntheticRecording, ScriptDrivenRecordingMatchesManualDriving) {
  SyntheticEegConfig cfg;
  cfg.sample_rate_hz = 128;
  cfg.labels = {"C3", "Cz", "C4"};
  const IntentScript script = IntentScript::parse("0 rest\n1 left\n2.5 right\n3 end\n");
  const Recording rec = synthesize_recording(cfg, script, 4.0, 16);
  ASSERT_EQ(rec.annotations.size(), 3u);
  EXPECT_EQ(rec.annotations[1].text, "left");
  EXPECT_DOUBLE_EQ(rec.annotations[1].duration_s, 1.5);
  EXPECT_DOUBLE_EQ(rec.annotations[2].duration_s, 0.5);

  SyntheticEeg eeg(cfg);  // the same seed, driven by hand chunk by chunk
  Eigen::MatrixXd manual(4 * 128, 3);
  for (Eigen::Index i = 0; i < manual.rows(); i += 16) {
    eeg.set_intent(script.intent_at(i / 128.0));
    eeg.generate(manual.middleRows(i, 16));
  }
  EXPECT_EQ((manual - rec.samples).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_THROW(synthesize_recording(cfg, script, 1.0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::eeg
