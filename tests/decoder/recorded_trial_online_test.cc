// The real-EEG user, end to end without DDS: a decoder trained on S002's calibration runs (R04,
// R08, executed R03/R07/R11 train-only; train_trial_decoder), run online (OnlineDecoder, 1/8-s
// chunks) over 60 s of RecordedTrialEeg from the unseen run R12 driven by an alternating intent
// script, says left when the user imagines left: mean P(+1) is higher in the Left stretches
// than in the Right ones. S002 has a calibration CV AUC of ~0.95 (README, "Decoder on real EEG").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "decoder/online_decoder.h"
#include "decoder/trial_trainer.h"
#include "eeg/recorded_trial_eeg.h"
#include "support/shared_data.h"

namespace mindstep::decoder {
namespace {

struct StretchMeans {
  double left = 0, right = 0;
  std::size_t left_n = 0, right_n = 0;
  int commands_plus_in_left = 0, commands_plus_in_right = 0;
  int commands = 0;  // of either sign, over the whole run
};

// A subject's runs from ../shared; what is missing (empty when read), for the skip message.
std::string read_subject(const std::string& subject, eeg::SubjectSession& out) {
  const auto folder = test::shared_path("data/eeg/eegmmidb");
  if (folder.empty()) {
    return "shared data missing: " + (test::shared_dir() / "data/eeg/eegmmidb").string() +
           " (set MINDSTEP_SHARED_DIR to the shared folder to run this test)";
  }
  try {
    out = eeg::read_subject_session(folder, subject);
  } catch (const std::invalid_argument& e) {
    return std::string("shared data missing: ") + e.what();
  }
  return {};
}

// 60 s, 5 s per intent, Left first; outputs of the first second of a stretch are left out (the
// covariance window of eq. 6 still holds the previous intent).
StretchMeans run_online(const DecoderModel& model, eeg::RecordedTrialEeg& user,
                        const OnlineDecoderConfig& config = {}) {
  OnlineDecoder decoder(model, user.labels(), user.sample_rate_hz(), config);
  const double fs = user.sample_rate_hz();
  const auto chunk = static_cast<Eigen::Index>(fs / 8);
  Eigen::MatrixXd x(chunk, static_cast<Eigen::Index>(user.labels().size()));
  StretchMeans m;
  for (Eigen::Index first = 0; first < static_cast<Eigen::Index>(60 * fs); first += chunk) {
    const double t = static_cast<double>(first) / fs;
    const bool left = static_cast<int>(t / 5) % 2 == 0;
    user.set_intent(left ? eeg::Intent::Left : eeg::Intent::Right);
    user.generate(x);
    const auto result = decoder.process(x, t);
    EXPECT_EQ(result.status, ChunkStatus::kOk);
    for (const auto& o : result.outputs) {
      m.commands += o.command != 0 ? 1 : 0;
      if (std::fmod(o.source_time_s, 5.0) < 1.0) continue;
      if (left) {
        m.left += o.p_plus;
        ++m.left_n;
        m.commands_plus_in_left += o.command > 0;
      } else {
        m.right += o.p_plus;
        ++m.right_n;
        m.commands_plus_in_right += o.command > 0;
      }
    }
  }
  m.left /= static_cast<double>(m.left_n);
  m.right /= static_cast<double>(m.right_n);
  return m;
}

TEST(RecordedTrialOnline, S002DecodesTheIntendedSide) {
  eeg::SubjectSession s;
  if (const std::string missing = read_subject("S002", s); !missing.empty()) {
    GTEST_SKIP() << missing;
  }
  // csp-lda: what selected-online chooses for S002 (the same figures, measured), in a tenth of
  // its training time (0.6 s against 7 s), which keeps this test in the unit tier.
  for (const char* method : {"csp-lda"}) {
    TrialTrainerConfig tc;
    tc.method = method;
    const TrialTraining t = train_trial_decoder(s.calibration, tc, s.train_only);
    eeg::RecordedTrialEegConfig rc;
    rc.seed = 5;
    eeg::RecordedTrialEeg user(s.online, rc);
    const StretchMeans m = run_online(t.model, user);
    RecordProperty(std::string(method) + "_mean_p_plus_left_x1000",
                   static_cast<int>(m.left * 1000));
    RecordProperty(std::string(method) + "_mean_p_plus_right_x1000",
                   static_cast<int>(m.right * 1000));
    EXPECT_EQ(m.left_n, m.right_n);
    // Measured (seed 5): 0.767 in the Left stretches, 0.487 in the Right ones.
    EXPECT_GT(m.left, m.right + 0.1) << method << ": left " << m.left << ", right " << m.right;
    EXPECT_GT(m.commands_plus_in_left, m.commands_plus_in_right) << method;
  }
}

// The command rate of eq. 7 on this real user, per rule (the figures the shipped default is
// chosen from): the literal rule sends several commands per second, the refractory time at most
// one per 0.25 s and sign, re-arming one per excursion of P above the threshold.
TEST(RecordedTrialOnline, S002CommandRatePerHysteresisRule) {
  eeg::SubjectSession s;
  if (const std::string missing = read_subject("S002", s); !missing.empty()) {
    GTEST_SKIP() << missing;
  }
  TrialTrainerConfig tc;
  tc.method = "csp-lda";
  const TrialTraining t = train_trial_decoder(s.calibration, tc, s.train_only);
  // Rules: eq. 7 literally, refractory 0.25 s, rearm, and the decoder process's default
  // (refractory 0.5 s once P has held above the threshold for a 0.5-s dwell).
  int counts[4] = {0, 0, 0, 0};
  int wrong_side[4] = {0, 0, 0, 0};  // +1 during Right stretches
  for (int rule = 0; rule < 4; ++rule) {
    OnlineDecoderConfig oc;
    oc.hysteresis.refractory_s = rule == 1 ? 0.25 : rule == 3 ? 0.5 : 0.0;
    oc.hysteresis.rearm = rule == 2;
    oc.hysteresis.dwell_s = rule == 3 ? 0.5 : 0.0;
    eeg::RecordedTrialEegConfig rc;
    rc.seed = 5;
    eeg::RecordedTrialEeg user(s.online, rc);
    const StretchMeans m = run_online(t.model, user, oc);
    counts[rule] = m.commands;
    wrong_side[rule] = m.commands_plus_in_right;
    EXPECT_GE(m.commands_plus_in_left, m.commands_plus_in_right) << "rule " << rule;
  }
  RecordProperty("commands_per_min_literal", counts[0]);
  RecordProperty("commands_per_min_refractory_0_25", counts[1]);
  RecordProperty("commands_per_min_rearm", counts[2]);
  RecordProperty("commands_per_min_node_default", counts[3]);
  RecordProperty("plus_in_right_node_default", wrong_side[3]);
  // At most one command per 0.25 s and sign: 2 x 4 x 60 over the minute; per 0.5 s: 2 x 2 x 60.
  EXPECT_LE(counts[1], 480);
  EXPECT_LE(counts[3], 240);
  EXPECT_LT(counts[1], counts[0]);
  EXPECT_LT(counts[2], counts[0]);
  EXPECT_LE(counts[3], counts[1]);
  EXPECT_GT(counts[2], 0);
  EXPECT_GT(counts[3], 0);
}

TEST(RecordedTrialOnline, TheSessionHelperNamesTheMissingFile) {
  const auto dir = std::filesystem::temp_directory_path() / "mindstep_empty_session";
  std::filesystem::create_directories(dir);
  try {
    eeg::subject_session_files(dir, "S009");
    FAIL() << "no files";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find((dir / "S009R04.edf").string()), std::string::npos) << m;
    EXPECT_NE(m.find((dir / "S009R12.edf").string()), std::string::npos) << m;
    EXPECT_NE(m.find((dir / "S009" / "S009R11.edf").string()), std::string::npos) << m;
  }
  std::filesystem::remove_all(dir);
}

// Rest centring (rest_centring.h) on the subject it was made for: S004's rest decodes as "right"
// (the README's real-EEG table: the way-point sat at its floor, 222 down against 54 up). The bias
// is centred on the rest of the calibration runs; judged here on the rest of the unseen run R12
// (60 s of its T0 stretches): the median logit moves towards 0, and a resting user sends fewer
// commands with the decoder process's default rate rule.
TEST(RecordedTrialOnline, S004RestIsCentredOnTheUnseenRun) {
  eeg::SubjectSession s;
  if (const std::string missing = read_subject("S004", s); !missing.empty()) {
    GTEST_SKIP() << missing;
  }
  struct AtRest {
    double median_logit;
    int commands;
  };
  const auto at_rest = [&](bool centre) {
    TrialTrainerConfig tc;
    tc.method = "csp-lda";  // what selected-online chooses for S004 (CV AUC 0.844)
    tc.centre_on_rest = centre;
    const TrialTraining t = train_trial_decoder(s.calibration, tc, s.train_only);
    OnlineDecoderConfig oc;
    oc.hysteresis.refractory_s = 0.5;  // the decoder process's default rule
    oc.hysteresis.dwell_s = 0.5;
    eeg::RecordedTrialEegConfig rc;
    rc.seed = 5;
    eeg::RecordedTrialEeg user(s.online, rc);
    user.set_intent(eeg::Intent::Rest);
    OnlineDecoder decoder(t.model, user.labels(), user.sample_rate_hz(), oc);
    const auto chunk = static_cast<Eigen::Index>(user.sample_rate_hz() / 8);
    Eigen::MatrixXd x(chunk, static_cast<Eigen::Index>(user.labels().size()));
    std::vector<double> logits;
    AtRest r{0.0, 0};
    for (int i = 0; i < 60 * 8; ++i) {
      user.generate(x);
      for (const auto& o : decoder.process(x, i / 8.0).outputs) {
        if (o.source_time_s < 2.0) continue;  // the recursion of eq. 6 settling from zero
        logits.push_back(o.logit);
        r.commands += o.command != 0 ? 1 : 0;
      }
    }
    std::nth_element(logits.begin(), logits.begin() + logits.size() / 2, logits.end());
    r.median_logit = logits[logits.size() / 2];
    return r;
  };
  const AtRest plain = at_rest(false), centred = at_rest(true);
  RecordProperty("median_rest_logit_plain_x1000", static_cast<int>(plain.median_logit * 1000));
  RecordProperty("median_rest_logit_centred_x1000", static_cast<int>(centred.median_logit * 1000));
  RecordProperty("rest_commands_plain", plain.commands);
  RecordProperty("rest_commands_centred", centred.commands);
  EXPECT_LT(plain.median_logit, -1.0) << "S004's rest no longer reads as right without centring";
  EXPECT_LT(std::abs(centred.median_logit), 0.5 * std::abs(plain.median_logit))
      << "plain " << plain.median_logit << ", centred " << centred.median_logit;
  EXPECT_LT(centred.commands, plain.commands);
}

}  // namespace
}  // namespace mindstep::decoder
