// The source back-ends stream exactly what they hold: a recording replays sample for sample with
// its class annotations as events; the synthetic subject switches intent at the schedule's
// boundaries and gives the same samples whatever the chunking; configuration errors name keys.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "common/config.h"
#include "eeg/eeg_file_reader.h"
#include "source/file_backend.h"
#include "source/source_config.h"
#include "source/synthetic_backend.h"
#include "support/shared_data.h"

using namespace mindstep;

TEST(FileBackend, ReplaysARecordingSampleForSampleWithItsClassEvents) {
  MINDSTEP_REQUIRE_SHARED(edf, "data/eeg/eegmmidb/S001R04.edf");
  const eeg::Recording rec = eeg::read_recording(edf);
  source::FileBackendConfig cfg;
  cfg.path = edf;
  source::FileBackend backend(cfg);
  EXPECT_EQ(backend.description().labels.size(), 64u);
  EXPECT_DOUBLE_EQ(backend.description().sample_rate_hz, 160.0);
  // Irregular chunk sizes (160 Hz in 1/128-s chunks gives 1 or 2 samples) must not lose samples.
  Eigen::MatrixXd chunk(7, 64);
  Eigen::Index row = 0;
  for (int k = 0;; ++k) {
    const Eigen::Index want = 1 + (k % 7);
    const auto got = static_cast<Eigen::Index>(backend.read(chunk.topRows(want)));
    ASSERT_TRUE((chunk.topRows(got) - rec.samples.middleRows(row, got)).isZero(0.0));
    row += got;
    if (got < want) break;
  }
  EXPECT_EQ(row, rec.samples.rows());
  std::vector<source::SourceEvent> events;
  backend.take_events(1e9, events);
  int left = 0, right = 0;
  for (const auto& e : events) {
    left += e.code == 1;
    right += e.code == 2;
  }
  EXPECT_EQ(left + right, 15);  // 15 cued trials per PhysioNet task run
  EXPECT_GT(left, 0);
  EXPECT_GT(right, 0);
}

TEST(FileBackend, DamagedFileIsRejected) {
  MINDSTEP_REQUIRE_SHARED(bad, "data/eeg/fixtures/corrupted_crlf_S001R04.edf");
  source::FileBackendConfig cfg;
  cfg.path = bad;
  EXPECT_THROW(source::FileBackend{cfg}, eeg::EegFileError);
}

TEST(SyntheticBackend, IntentFollowsTheScheduleAndChunkingDoesNotMatter) {
  eeg::SyntheticEegConfig subject;
  subject.sample_rate_hz = 512;
  std::vector<source::IntentSegment> schedule{{0.5, 1.0, eeg::Intent::Left, "left", true},
                                              {1.0, 1.7, eeg::Intent::Right, "right", true}};
  source::SyntheticBackend a(subject, schedule, 2.0), b(subject, schedule, 2.0);
  Eigen::MatrixXd all_a(1024, 64), all_b(1024, 64);
  EXPECT_EQ(a.read(all_a), 1024u);  // 2 s at 512 Hz: the duration ends the stream
  Eigen::MatrixXd one(1, 64);
  EXPECT_EQ(a.read(one), 0u);
  std::size_t row = 0;
  for (int k = 0; row < 1024; ++k) {
    const std::size_t n = std::min<std::size_t>(1 + (k * 13) % 50, 1024 - row);
    ASSERT_EQ(b.read(all_b.middleRows(row, n)), n);
    row += n;
  }
  EXPECT_TRUE((all_a - all_b).isZero(0.0)) << "samples depend on the chunking";
  EXPECT_EQ(a.intent_at(0.7), eeg::Intent::Left);
  EXPECT_EQ(a.intent_at(1.2), eeg::Intent::Right);
  EXPECT_EQ(a.intent_at(1.8), eeg::Intent::Rest);
  std::vector<source::SourceEvent> ev;
  a.take_events(0.9, ev);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].code, 1);
  a.take_events(10, ev);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_DOUBLE_EQ(ev[1].duration_s, 0.7);
}

TEST(SyntheticBackend, OverlappingScheduleIsRejected) {
  std::vector<source::IntentSegment> schedule{{0.0, 2.0, eeg::Intent::Left, "a", true},
                                              {1.0, 3.0, eeg::Intent::Right, "b", true}};
  EXPECT_THROW(source::SyntheticBackend(eeg::SyntheticEegConfig{}, schedule, std::nullopt),
               std::invalid_argument);
}

namespace {
std::string config_error(const std::string& yaml) {
  auto root = common::ConfigNode::load_string(yaml, "source.yaml");
  try {
    source::read_source_config(root);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SourceConfig, ErrorsNameTheKey) {
  EXPECT_NE(config_error("source: {pace: slow}").find("source.yaml: source.pace: 'slow'"),
            std::string::npos);
  EXPECT_NE(config_error("source: {synthetic: {subject: {sead: 3}}}")
                .find("source.synthetic.subject.sead: unknown key"),
            std::string::npos);
  EXPECT_NE(config_error("source: {synthetic: {subject: {erd_depth: 2}}}").find("erd_depth"),
            std::string::npos);
  EXPECT_NE(config_error("source: {backend: file}").find("source.file.path"), std::string::npos);
  EXPECT_NE(config_error("source: {synthetic: {script: \"0 rest\\n1 jump\\n\"}}").find("jump"),
            std::string::npos);
}

TEST(SourceConfig, CalibrationThenScriptMakesOneSchedule) {
  auto root = common::ConfigNode::load_string(R"(
source:
  synthetic:
    calibration: {sessions: 1, trials_per_class: 2, seed: 5}
    script: "0 rest\n2 left\n4 end\n"
)");
  const auto cfg = source::read_source_config(root);
  int left = 0, right = 0;
  bool end_marker = false;
  double script_start = 0;
  for (const auto& s : cfg.schedule) {
    if (s.label == "left") ++left;
    if (s.label == "right") ++right;
    if (s.label == "calibration_end") {
      end_marker = true;
      script_start = s.end_s;
    }
  }
  EXPECT_EQ(left, 2);
  EXPECT_EQ(right, 2);
  EXPECT_TRUE(end_marker);
  ASSERT_TRUE(cfg.duration_s.has_value());
  EXPECT_NEAR(*cfg.duration_s, script_start + 4.0, 1e-9);
  EXPECT_EQ(cfg.schedule.back().label, "intent:left");
  EXPECT_NEAR(cfg.schedule.back().start_s, script_start + 2.0, 1e-9);
}

// Found by fuzzing: at 1e12 Hz the synthetic subject's set-up loop ran ~1e13 iterations and the
// process hung until SIGKILL. The bound is checked where the value enters the generator, so the
// configuration reader and every other caller get the same message.
TEST(SyntheticBackend, SampleRateOutsideTheEegBoundsIsRefused) {
  for (const double fs : {1e12, 0.5, std::nan("")}) {
    eeg::SyntheticEegConfig subject;
    subject.sample_rate_hz = fs;
    try {
      source::SyntheticBackend backend(subject, {}, 1.0);
      FAIL() << fs << " Hz accepted";
    } catch (const std::invalid_argument& e) {
      std::ostringstream expected;
      expected << "SyntheticEegConfig.sample_rate_hz = " << fs
               << " Hz (expected an EEG sample rate in 1 .. 100000 Hz)";
      EXPECT_EQ(e.what(), expected.str());
    }
  }
  auto root = common::ConfigNode::load_string(
      "source:\n  synthetic:\n    subject:\n      sample_rate_hz: 1e12\n", "fuzz.yaml");
  try {
    (void)source::read_source_config(root);
    FAIL() << "1e12 Hz accepted by the configuration";
  } catch (const std::exception& e) {
    EXPECT_NE(
        std::string(e.what()).find("sample_rate_hz = 1e+12 Hz (expected an EEG sample rate in 1 "
                                   ".. 100000 Hz)"),
        std::string::npos)
        << e.what();
  }
  eeg::SyntheticEegConfig subject;
  subject.background_sources = 1000000000;
  EXPECT_THROW(source::SyntheticBackend(subject, {}, 1.0), std::invalid_argument);
}

TEST(FileBackend, InMemoryRecordingOutsideTheBoundsIsRefused) {
  eeg::Recording rec;
  rec.source = "memory";
  rec.sample_rate_hz = 1e9;
  rec.labels = {"C3"};
  rec.units = {"uV"};
  rec.samples = Eigen::MatrixXd::Zero(4, 1);
  try {
    source::FileBackend backend(rec, {});
    FAIL() << "1e9 Hz accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "memory: sample_rate_hz = 1e+09 Hz is not an EEG sample rate (expected 1 .. "
                 "100000 Hz)");
  }
  rec.sample_rate_hz = 160;
  rec.labels = {"C3", "C4"};
  EXPECT_THROW(source::FileBackend(rec, {}), std::invalid_argument);
}
