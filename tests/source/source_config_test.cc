// The source process's configuration: the BMI demo's file reads as written and makes its
// schedule, misspelt keys and bad values name the file and the key path, the dump reads back.

#include "source/source_config.h"

#include <gtest/gtest.h>

#include "support/shared_data.h"

namespace mindstep::source {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    auto root = common::ConfigNode::load_string(yaml, "source.yaml");
    read_source_config(root);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SourceConfigFile, TheBmiDemoFileReadsAsWritten) {
  auto root = common::ConfigNode::load_file(test::source_dir() / "deploy/config/bmi_source.yaml");
  const auto c = read_source_config(root);
  EXPECT_EQ(c.stream_id, "eeg");
  EXPECT_EQ(c.backend, "synthetic");
  EXPECT_EQ(c.pace, Pace::Fast);
  EXPECT_EQ(c.wait_for_readers, 1);
  EXPECT_EQ(c.subject.sample_rate_hz, 2048.0);
  EXPECT_EQ(c.subject.seed, 7u);
  ASSERT_TRUE(c.synthetic.calibration.has_value());
  EXPECT_EQ(c.synthetic.calibration->sessions, 3);
  EXPECT_EQ(c.synthetic.calibration->seed, 7u);
  EXPECT_EQ(c.synthetic.calibration->trials_per_class, eeg::CueParadigmConfig{}.trials_per_class);
  // 3 sessions x 2 classes x 20 trials of cues, then "calibration_end", then the script.
  int cues = 0;
  double calibration_end = -1;
  for (const auto& s : c.schedule) {
    cues += s.label == "left" || s.label == "right";
    if (s.label == "calibration_end") calibration_end = s.start_s;
  }
  EXPECT_EQ(cues, 3 * 2 * 20);
  ASSERT_GT(calibration_end, 0);
  // realtime_after_calibration: real time from the end of the calibration marker on.
  EXPECT_DOUBLE_EQ(c.realtime_from_s, calibration_end + 1.0);
  // The script ends 68 s after that.
  ASSERT_TRUE(c.duration_s.has_value());
  EXPECT_DOUBLE_EQ(*c.duration_s, c.realtime_from_s + 68.0);
}

TEST(SourceConfigFile, MisspeltKeysAndBadValuesNameTheirPath) {
  EXPECT_EQ(
      error_of("source: {synthetic: {calibration: {sesions: 2}}}")
          .find(
              "source.yaml: source.synthetic.calibration.sesions: unknown key (expected one of: "),
      0u);
  EXPECT_EQ(error_of("source: {synthetc: {}}").find("source.yaml: source.synthetc: unknown key"),
            0u);
  EXPECT_EQ(error_of("source: {chunk_duration_s: 2}"),
            "source.yaml: source.chunk_duration_s: '2': expected in (0, 1]");
  EXPECT_EQ(error_of("source: {chunk_duration_s: .nan}"),
            "source.yaml: source.chunk_duration_s: '.nan': expected in (0, 1]");
  EXPECT_EQ(error_of("source: {synthetic: {duration_s: -1}}"),
            "source.yaml: source.synthetic.duration_s: '-1': expected >= 0 (0: end of the "
            "schedule, or endless)");
  EXPECT_EQ(error_of("source: {backend: tape}"),
            "source.yaml: source.backend: 'tape': expected synthetic, file or user");
  EXPECT_EQ(error_of("source: {file: {class_labels: {T1: up}}}"),
            "source.yaml: source.file.class_labels: T1: 'up': expected rest, left or right");
  EXPECT_EQ(error_of("source: {synthetic: {script: \"0 rest\\n\", script_file: s.txt}}"),
            "source.yaml: source.synthetic.script: give either script or script_file, not both");
}

TEST(SourceConfigFile, TheRealEegUserFileReadsAsWritten) {
  auto root =
      common::ConfigNode::load_file(test::source_dir() / "deploy/config/brain_source_real.yaml");
  const auto c = read_source_config(root);
  EXPECT_EQ(c.backend, "user");
  EXPECT_EQ(c.pace, Pace::Lockstep);
  EXPECT_EQ(c.user.eeg, "recorded");
  EXPECT_EQ(c.user.recorded_subject, "S002");
  EXPECT_EQ(c.user.goal, "clear_obstacle");
  // Resolved against the file's folder: the shared folder next to the checkout.
  EXPECT_EQ(c.user.recorded_folder.lexically_normal(),
            (test::source_dir() / "../shared/data/eeg/eegmmidb").lexically_normal());
  EXPECT_TRUE(c.calibration_cues.empty()) << "the recorded user's calibration is its runs";
}

TEST(SourceConfigFile, TheRecordedUserNeedsAFolderAndASubject) {
  const std::string user = "source: {backend: user, pace: lockstep, user: {eeg: recorded";
  EXPECT_EQ(error_of(user + ", recorded_subject: S001}}"),
            "source.yaml: source.user.recorded_folder: the recorded user needs an EEGMMIDB folder");
  EXPECT_EQ(error_of(user + ", recorded_folder: eeg}}"),
            "source.yaml: source.user.recorded_subject: '': expected an EEGMMIDB subject, S and "
            "three digits (S001)");
  EXPECT_EQ(error_of(user + ", recorded_folder: eeg, recorded_subject: S1}}"),
            "source.yaml: source.user.recorded_subject: 'S1': expected an EEGMMIDB subject, S and "
            "three digits (S001)");
  EXPECT_EQ(error_of(user + ", recorded_folder: eeg, recorded_subject: s001}}"),
            "source.yaml: source.user.recorded_subject: 's001': expected an EEGMMIDB subject, S "
            "and three digits (S001)");
  EXPECT_EQ(error_of(user + ", recorded_folder: eeg, recorded_subject: S001}}"), "(no error)");
  // The synthetic user needs neither.
  EXPECT_EQ(error_of("source: {backend: user, pace: lockstep, user: {eeg: synthetic}}"),
            "(no error)");
}

TEST(SourceConfigFile, TheDumpReadsBackToTheSameConfiguration) {
  auto root = common::ConfigNode::load_file(test::source_dir() / "deploy/config/bmi_source.yaml");
  const auto c = read_source_config(root);
  const std::string text = common::to_yaml_text(dump_source_config(c));
  auto again = common::ConfigNode::load_string(text, "<dump>");
  const auto r = read_source_config(again);
  EXPECT_EQ(common::to_yaml_text(dump_source_config(r)), text);
  ASSERT_EQ(r.schedule.size(), c.schedule.size());
  for (std::size_t i = 0; i < c.schedule.size(); ++i) {
    EXPECT_EQ(r.schedule[i].start_s, c.schedule[i].start_s) << i;
    EXPECT_EQ(r.schedule[i].label, c.schedule[i].label) << i;
  }
  EXPECT_EQ(r.subject.labels, c.subject.labels);
  EXPECT_EQ(r.file.class_labels, c.file.class_labels);
}

}  // namespace
}  // namespace mindstep::source
