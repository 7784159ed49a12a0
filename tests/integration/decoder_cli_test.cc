// The decoder process's offline modes on real recordings: `train` writes a model the online
// decoder can load, `evaluate` runs, and a damaged file is refused with a non-zero exit.

#include <gtest/gtest.h>

#include <filesystem>

#include "decoder/decoder_model.h"
#include "support/child_process.h"
#include "support/shared_data.h"

using namespace mindstep;

TEST(DecoderCli, TrainWritesALoadableModelFromRecordings) {
  MINDSTEP_REQUIRE_SHARED(r04, "data/eeg/eegmmidb/S001R04.edf");
  MINDSTEP_REQUIRE_SHARED(r08, "data/eeg/eegmmidb/S001R08.edf");
  const auto model = std::filesystem::temp_directory_path() / "mindstep_cli_s001.yaml";
  std::filesystem::remove(model);
  pid_t p = test::spawn({MINDSTEP_DECODER_EXE, "train", r04.string(), r08.string(), "-o", model.string(),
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
  pid_t p = test::spawn({MINDSTEP_DECODER_EXE, "train", bad.string(), "-o", out.string(), "--log-level", "off"});
  EXPECT_EQ(test::stop(p, 0), 1);  // runtime failure: the file, not the configuration
  EXPECT_FALSE(std::filesystem::exists(out));
  pid_t q = test::spawn({MINDSTEP_DECODER_EXE, "train", bad.string(), "-o", out.string(), "--set",
                         "decoder.trainig.lambda=3", "--log-level", "off"});
  EXPECT_EQ(test::stop(q, 0), 2);  // configuration error
}
