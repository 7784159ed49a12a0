#include "eeg/cue_paradigm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace mindstep::eeg {
namespace {

TEST(CueParadigm, DefaultIsThreeBalancedFiveMinuteSessions) {
  const CueParadigmConfig cfg;
  const CueParadigm p(cfg);
  int left[3] = {0, 0, 0}, right[3] = {0, 0, 0};
  double session_start[3] = {-1, -1, -1}, session_end[3] = {0, 0, 0};
  for (const Cue& c : p.cues()) {
    ASSERT_GE(c.session, 0);
    ASSERT_LT(c.session, 3);
    if (c.intent == Intent::Left) ++left[c.session];
    if (c.intent == Intent::Right) ++right[c.session];
    if (c.intent != Intent::Rest) {
      EXPECT_DOUBLE_EQ(c.duration_s, cfg.cue_duration_s);
      EXPECT_EQ(c.text, to_string(c.intent));
      if (session_start[c.session] < 0) session_start[c.session] = c.onset_s;
      session_end[c.session] = c.onset_s + c.duration_s;
    } else {
      EXPECT_EQ(c.text, "rest");
    }
  }
  for (int s = 0; s < 3; ++s) {
    EXPECT_EQ(left[s], cfg.trials_per_class);
    EXPECT_EQ(right[s], cfg.trials_per_class);
    const double minutes = (session_end[s] - session_start[s]) / 60;
    EXPECT_GT(minutes, 4.5) << "session " << s;
    EXPECT_LT(minutes, 5.5) << "session " << s;
  }
}

TEST(CueParadigm, CuesTileTheScheduleAndTotalDurationAddsUp) {
  CueParadigmConfig cfg;
  cfg.sessions = 2;
  cfg.trials_per_class = 5;
  cfg.rest_jitter_s = 0;  // fixed durations: the total is known in closed form
  const CueParadigm p(cfg);
  double t = 0;
  for (const Cue& c : p.cues()) {
    EXPECT_DOUBLE_EQ(c.onset_s, t);
    EXPECT_GT(c.duration_s, 0);
    t += c.duration_s;
  }
  EXPECT_DOUBLE_EQ(p.duration_s(), t);
  const double per_session =
      cfg.initial_rest_s + 2 * cfg.trials_per_class * (cfg.cue_duration_s + cfg.rest_duration_s);
  EXPECT_NEAR(p.duration_s(), 2 * per_session + cfg.inter_session_rest_s, 1e-9);
  // intent_at agrees with the cue list at every cue's middle, and is Rest outside.
  for (const Cue& c : p.cues()) EXPECT_EQ(p.intent_at(c.onset_s + c.duration_s / 2), c.intent);
  EXPECT_EQ(p.intent_at(-1), Intent::Rest);
  EXPECT_EQ(p.intent_at(p.duration_s() + 1), Intent::Rest);
  const auto markers = p.annotations();
  ASSERT_EQ(markers.size(), p.cues().size());
  EXPECT_EQ(markers[1].text, p.cues()[1].text);
}

TEST(CueParadigm, DeterministicPerSeedAndRandomizedAcrossSeeds) {
  CueParadigmConfig cfg;
  const CueParadigm a(cfg), b(cfg);
  ASSERT_EQ(a.cues().size(), b.cues().size());
  for (std::size_t i = 0; i < a.cues().size(); ++i) {
    EXPECT_EQ(a.cues()[i].intent, b.cues()[i].intent);
    EXPECT_EQ(a.cues()[i].onset_s, b.cues()[i].onset_s);
  }
  cfg.seed = 99;
  const CueParadigm c(cfg);
  int differing = 0;
  std::vector<Intent> ta, tc;
  for (const Cue& x : a.cues())
    if (x.intent != Intent::Rest) ta.push_back(x.intent);
  for (const Cue& x : c.cues())
    if (x.intent != Intent::Rest) tc.push_back(x.intent);
  ASSERT_EQ(ta.size(), tc.size());
  for (std::size_t i = 0; i < ta.size(); ++i) differing += ta[i] != tc[i];
  EXPECT_GT(differing, 20);  // of 120 trials; a random pair of orders differs in ~60
  // Sessions are shuffled independently: not all in the same order.
  std::vector<Intent> s0(ta.begin(), ta.begin() + 40), s1(ta.begin() + 40, ta.begin() + 80);
  EXPECT_NE(s0, s1);
}

TEST(CueParadigm, RejectsBadConfiguration) {
  CueParadigmConfig cfg;
  cfg.cue_duration_s = 0;
  try {
    CueParadigm p(cfg);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cue_duration_s = 0"), std::string::npos) << e.what();
  }
  cfg = {};
  cfg.trials_per_class = 0;
  EXPECT_THROW(CueParadigm{cfg}, std::invalid_argument);
  cfg = {};
  cfg.rest_jitter_s = -1;
  EXPECT_THROW(CueParadigm{cfg}, std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::eeg

namespace mindstep::eeg {
namespace {

// Found by fuzzing deploy/config/bmi_source.yaml: 99999999 sessions made the source's
// configuration never finish loading. Counts and durations are bounded, NaN included.
TEST(CueParadigm, CountsAndDurationsAreBounded) {
  const auto error_of = [](const CueParadigmConfig& c) -> std::string {
    try {
      CueParadigm p(c);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  CueParadigmConfig c;
  c.sessions = 99999999;
  EXPECT_EQ(error_of(c), "CueParadigmConfig.sessions = 99999999 (expected 1 .. 100)");
  c = {};
  c.trials_per_class = 1001;
  EXPECT_EQ(error_of(c), "CueParadigmConfig.trials_per_class = 1001 (expected 1 .. 1000)");
  c = {};
  c.inter_session_rest_s = 1e9;
  EXPECT_EQ(error_of(c), "CueParadigmConfig.inter_session_rest_s = 1e+09 (expected 0 .. 86400 s)");
  c = {};
  c.rest_jitter_s = std::nan("");
  EXPECT_EQ(error_of(c), "CueParadigmConfig.rest_jitter_s = nan (expected 0 .. 86400 s)");
  c = {};
  c.cue_duration_s = 0;
  EXPECT_EQ(error_of(c), "CueParadigmConfig.cue_duration_s = 0 (expected > 0 and <= 86400 s)");
  c = {};
  c.sessions = 100;
  c.trials_per_class = 1000;
  EXPECT_EQ(error_of(c), "");  // the bounds themselves: 200000 trials
}

}  // namespace
}  // namespace mindstep::eeg
