// The real-EEG user's session (source/recorded_user_session.h): subject names, the streamed
// calibration (calibration runs then train-only runs, joined), and, on PhysioNet eegmmidb S001
// (skipped without ../shared), the session's calibration length and markers against the files'
// own lengths and annotations, and the online phase at the recording's rate.
#include "source/recorded_user_session.h"

#include <gtest/gtest.h>

#include "eeg/eeg_file_reader.h"
#include "support/shared_data.h"

namespace mindstep::source {
namespace {

eeg::Recording run(const std::string& source, int rows, double value) {
  eeg::Recording r;
  r.source = source;
  r.sample_rate_hz = 160.0;
  r.labels = {"C3", "C4"};
  r.units = {"uV", "uV"};
  r.samples = Eigen::MatrixXd::Constant(rows, 2, value);
  r.annotations = {{0.0, 1.0, "T0"}, {1.0, 1.0, "T1"}};
  return r;
}

eeg::BmiUser resting_user() {
  eeg::UserGoal g;
  g.kind = eeg::GoalKind::ClearObstacle;
  return eeg::BmiUser(g, eeg::user_profile("average"), 1);
}

TEST(RecordedUserSession, SubjectNamesAreSAndThreeDigits) {
  EXPECT_TRUE(is_eegmmidb_subject("S001"));
  EXPECT_TRUE(is_eegmmidb_subject("S109"));
  for (const char* bad : {"", "S01", "S0001", "s001", "X001", "S00a", "S 01"})
    EXPECT_FALSE(is_eegmmidb_subject(bad)) << bad;
}

TEST(RecordedUserSession, TheCalibrationIsTheCalibrationRunsThenTheTrainOnlyRuns) {
  eeg::SubjectSession runs;
  runs.calibration = {run("R04", 400, 1.0), run("R08", 300, 2.0)};
  runs.train_only = {run("R03", 200, 3.0)};
  const eeg::Recording cal = streamed_calibration(runs);
  const int fade = 16;  // 0.1 s at 160 Hz
  EXPECT_EQ(cal.n_samples(), static_cast<std::size_t>(400 + 300 + 200 - 2 * fade));
  EXPECT_EQ(cal.source, "R04 + R08 + R03");
  ASSERT_EQ(cal.annotations.size(), 6u);
  EXPECT_DOUBLE_EQ(cal.annotations[2].onset_s, (400 - fade) / 160.0);
  EXPECT_DOUBLE_EQ(cal.annotations[5].onset_s, (400 + 300 - 2 * fade) / 160.0 + 1.0);
  EXPECT_EQ(cal.samples(500, 0), 2.0);  // inside R08
  EXPECT_EQ(cal.samples(cal.n_samples() - 1, 1), 3.0);
}

TEST(RecordedUserSession, AMissingSubjectNamesItsFiles) {
  try {
    make_recorded_session("no-such-folder", "S001", resting_user(), 1, {});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(
        std::string(e.what()).find("subject S001 session: missing no-such-folder/S001R04.edf"),
        std::string::npos)
        << e.what();
  }
}

TEST(RecordedUserSession, OnS001TheCalibrationIsItsFiveRunsAndOnlineIsR12) {
  MINDSTEP_REQUIRE_SHARED(folder, "data/eeg/eegmmidb");
  const auto files = eeg::subject_session_files(folder, "S001");
  std::size_t samples = 0, markers = 0;
  for (const auto* list : {&files.calibration, &files.train_only}) {
    for (const auto& f : *list) {
      const eeg::Recording r = eeg::read_recording(f);
      samples += r.n_samples();
      markers += r.annotations.size();
    }
  }
  auto session = make_recorded_session(folder, "S001", resting_user(), 3, {});
  EXPECT_EQ(session->sample_rate_hz(), 160.0);
  EXPECT_EQ(session->description().labels.size(), 64u);
  EXPECT_EQ(session->calibration_samples(), samples - 4 * 16) << "five runs, four crossfades";
  // Every annotation of the five runs, then the end marker, in onset order.
  Eigen::MatrixXd all(static_cast<Eigen::Index>(session->calibration_samples()), 64);
  std::vector<SourceEvent> events;
  session->take_events(1e9, events);
  session->generate(all);
  ASSERT_EQ(events.size(), markers + 1);
  EXPECT_EQ(events.back().label, "calibration_end");
  EXPECT_NEAR(events.back().onset_s, all.rows() / 160.0, 1e-9);
  for (std::size_t i = 1; i < events.size(); ++i)
    EXPECT_LE(events[i - 1].onset_s, events[i].onset_s);
  // The online phase: R12's rest trials while the user rests.
  EXPECT_NE(session->description().description.find("S001R12.edf"), std::string::npos)
      << session->description().description;
  Eigen::MatrixXd online(160, 64);
  session->generate(online);
  EXPECT_GT(online.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_NEAR(session->next_sample_time(), 1.0, 1e-12);
}

}  // namespace
}  // namespace mindstep::source
