// The decoder process's offline modes on real recordings: `train` writes a model the online
// decoder can load, `evaluate` runs, and a damaged file is refused with a non-zero exit.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "decoder/decoder_model.h"
#include "support/child_process.h"
#include "support/edf_writer.h"
#include "support/shared_data.h"

using namespace mindstep;

TEST(DecoderCli, TrainWritesALoadableModelFromRecordings) {
  MINDSTEP_REQUIRE_SHARED(r04, "data/eeg/eegmmidb/S001R04.edf");
  MINDSTEP_REQUIRE_SHARED(r08, "data/eeg/eegmmidb/S001R08.edf");
  const auto model = std::filesystem::temp_directory_path() / "mindstep_cli_s001.yaml";
  std::filesystem::remove(model);
  pid_t p =
      test::spawn({MINDSTEP_DECODER_EXE, "train", r04.string(), r08.string(), "-o", model.string(),
                   "--set", "decoder.training.lambda=3", "--log-level", "warn"});
  ASSERT_EQ(test::stop(p, 0), 0);
  const auto m = decoder::load_model(model);
  EXPECT_EQ(m.channels.size(), 64u);
  EXPECT_DOUBLE_EQ(m.training.lambda, 3.0);
  EXPECT_GT(m.training.n_plus_trials, 5u);  // T1 trials of two runs
  EXPECT_GT(m.training.n_minus_trials, 5u);
  ASSERT_EQ(m.training.source_files.size(), 2u);
  EXPECT_EQ(m.training.source_files[0], "S001R04.edf");
}

TEST(DecoderCli, DamagedRecordingAndUnknownKeyAreRefused) {
  MINDSTEP_REQUIRE_SHARED(bad, "data/eeg/fixtures/corrupted_crlf_S001R04.edf");
  const auto out = std::filesystem::temp_directory_path() / "mindstep_cli_bad.yaml";
  std::filesystem::remove(out);
  pid_t p = test::spawn(
      {MINDSTEP_DECODER_EXE, "train", bad.string(), "-o", out.string(), "--log-level", "off"});
  EXPECT_EQ(test::stop(p, 0), 2);  // bad input (common/exit_code.h): the file
  EXPECT_FALSE(std::filesystem::exists(out));
  pid_t q = test::spawn({MINDSTEP_DECODER_EXE, "train", bad.string(), "-o", out.string(), "--set",
                         "decoder.trainig.lambda=3", "--log-level", "off"});
  EXPECT_EQ(test::stop(q, 0), 2);  // bad input: the configuration
}

// Found by fuzzing: one sample at 1e9 Hz made `evaluate` build a ~1e8-tap filter (69 s, 7.1 GB).
// The reader now refuses the header; exit 2 (bad input).
TEST(DecoderCli, EvaluateRefusesOneSampleAtOneGigahertz) {
  test::EdfSpec spec;
  spec.signals = {{"C3", 1}};
  spec.records = 1;
  spec.record_duration = "1e-9";
  const auto edf = std::filesystem::temp_directory_path() / "mindstep_cli_1ghz.edf";
  test::write_file(edf, test::edf_bytes(spec));
  pid_t p = test::spawn({MINDSTEP_DECODER_EXE, "evaluate", edf.string(), "--log-level", "off"});
  test::Reaper reaper{p};
  EXPECT_EQ(test::stop(p, 0), 2);
  std::filesystem::remove(edf);
}

// SIGTERM in the middle of a cross-validation that takes well over 10 s: the process stops at the
// next poll with exit 1 (nothing was produced), where it used to run to the end. By hand it
// stopped 0.13-0.14 s after the signal, in preprocessing and in the solver alike; the 10-s bound
// only tells a hang from a stop on a loaded machine.
TEST(DecoderCli, EvaluateStopsOnSigterm) {
  std::vector<std::string> args{MINDSTEP_DECODER_EXE, "evaluate", "--folds", "10",
                                "--log-level",        "off"};
  for (const char* run : {"S001R04", "S001R08", "S001R12", "S002R04", "S002R08", "S002R12"}) {
    MINDSTEP_REQUIRE_SHARED(f, std::string("data/eeg/eegmmidb/") + run + ".edf");
    args.push_back(f.string());
  }
  pid_t p = test::spawn(args);
  test::Reaper reaper{p};
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(test::stop(p, SIGTERM), 1);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
}
