// The DDS-free parts of the decoder process: the calibration trainer of decoder.training.method
// (on a synthetic stream-like calibration, cue texts "left"/"right") and the run summary file.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "decoder/node/calibration_training.h"
#include "decoder/node/decoder_config.h"
#include "decoder/node/decoder_run_summary.h"
#include "decoder/trial_epochs.h"
#include "eeg/cue_paradigm.h"
#include "eeg/synthetic_recording.h"

namespace mindstep::decoder {
namespace {

// One session of 12 cued trials per class at 160 Hz, as the source streams a calibration (cue
// texts "left" / "right"), on 16 sensorimotor channels to keep the fits fast.
const eeg::Recording& calibration() {
  static const eeg::Recording rec = [] {
    eeg::SyntheticEegConfig s;
    s.sample_rate_hz = 160.0;
    s.seed = 21;
    eeg::CueParadigmConfig p;
    p.sessions = 1;
    p.trials_per_class = 12;
    return eeg::synthesize_recording(s, eeg::CueParadigm(p));
  }();
  return rec;
}

NodeTrainingConfig node_training(TrainingMethod method) {
  NodeTrainingConfig c{node_trainer_defaults()};
  c.method = method;
  c.channels = {"FC3", "FC1", "FCz", "FC2", "FC4", "C5",  "C3",  "C1",
                "Cz",  "C2",  "C4",  "C6",  "CP3", "CP1", "CPz", "CP2"};
  return c;
}

TEST(CalibrationTraining, EachMethodTrainsOnTheStreamsCueTexts) {
  for (const auto method : {TrainingMethod::CspLda, TrainingMethod::SelectedOnline}) {
    const auto out = train_calibration({calibration()}, node_training(method));
    EXPECT_EQ(out.method, to_string(method));
    EXPECT_EQ(out.model.training.n_plus_trials, 12u) << out.method;
    EXPECT_EQ(out.model.training.n_minus_trials, 12u) << out.method;
    EXPECT_TRUE(out.cross_validated) << out.method;
    EXPECT_GT(out.cv_auc, 0.8) << out.method;  // the synthetic user is decodable
    EXPECT_GT(out.cv_accuracy, 0.7) << out.method;
    EXPECT_DOUBLE_EQ(out.model.calibration_cv_auc, out.cv_auc);
    EXPECT_GT(out.training_s, 0.0);
    if (method == TrainingMethod::CspLda) {
      EXPECT_EQ(out.chosen, "csp-lda");
      EXPECT_EQ(out.model.kind, ModelKind::kCspLda);
    } else {
      EXPECT_TRUE(out.chosen == "csp-lda" || out.chosen == "paper-whitened") << out.chosen;
    }
  }
}

TEST(CalibrationTraining, PaperIsTheEquationFourTrainerWithoutCv) {
  auto cfg = node_training(TrainingMethod::Paper);
  cfg.dataset.sample_stride = 8;
  const auto out = train_calibration({calibration()}, cfg);
  EXPECT_EQ(out.method, "paper");
  EXPECT_EQ(out.chosen, "paper");
  EXPECT_FALSE(out.cross_validated);
  EXPECT_EQ(out.cv_auc, 0.0);
  EXPECT_DOUBLE_EQ(out.training_accuracy, out.model.training.training_accuracy);
  EXPECT_EQ(out.model.kind, ModelKind::kCovarianceLogit);
}

TEST(CalibrationTraining, MethodNamesRoundTrip) {
  for (const auto& [name, m] : kTrainingMethods.names) EXPECT_EQ(to_string(m), name);
  auto root = common::ConfigNode::load_string("decoder: {model: m, training: {method: ts-lr}}",
                                              "decoder.yaml");
  try {
    read_decoder_config(root);
    FAIL() << "ts-lr has no online form";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("decoder.training.method: 'ts-lr': expected paper, "
                                         "paper-literal, paper-whitened, csp-lda or "
                                         "selected-online"),
              std::string::npos)
        << e.what();
  }
}

TEST(DecoderRunSummary, TheFileHoldsEveryFigure) {
  DecoderRunSummary s;
  s.clock = "stream";
  s.mode = "calibrate_then_online";
  s.outputs = 1280;
  s.commands_plus = 7;
  s.commands_minus = 3;
  s.not_ok = 2;
  s.rejected_chunks = 1;
  s.calibration.method = "selected-online";
  s.calibration.chosen = "csp-lda";
  s.calibration.cross_validated = true;
  s.calibration.cv_auc = 0.875;
  s.calibration.cv_accuracy = 0.8125;
  s.calibration.training_s = 1.5;
  s.calibration_samples = 19200;
  s.timing.samples = 1000;
  s.timing.buffering_ns = 500'000;  // 0.5 us per sample
  s.timing.steps_no_command = 790;
  s.timing.classify_no_command_ns = 790 * 700;
  s.timing.steps_command = 10;
  s.timing.classify_command_ns = 10 * 900;
  const auto file = std::filesystem::temp_directory_path() / "mindstep_decoder_summary_test.yaml";
  YAML::Node config;
  config["decoder"]["clock"] = "stream";
  write_summary(file, s, config);
  const YAML::Node y = YAML::LoadFile(file.string());
  const YAML::Node r = y["decoder_run"];
  EXPECT_EQ(r["clock"].as<std::string>(), "stream");
  EXPECT_EQ(r["outputs"].as<std::uint64_t>(), 1280u);
  EXPECT_EQ(r["commands_plus"].as<int>(), 7);
  EXPECT_EQ(r["commands_minus"].as<int>(), 3);
  EXPECT_EQ(r["outputs_not_ok"].as<int>(), 2);
  EXPECT_EQ(r["calibration"]["method"].as<std::string>(), "selected-online");
  EXPECT_EQ(r["calibration"]["chosen"].as<std::string>(), "csp-lda");
  EXPECT_DOUBLE_EQ(r["calibration"]["cv_auc"].as<double>(), 0.875);
  EXPECT_DOUBLE_EQ(r["calibration"]["cv_accuracy"].as<double>(), 0.8125);
  EXPECT_DOUBLE_EQ(r["calibration"]["training_s"].as<double>(), 1.5);
  EXPECT_EQ(r["calibration"]["eeg_samples"].as<int>(), 19200);
  EXPECT_DOUBLE_EQ(r["timing"]["buffering_us_per_sample"].as<double>(), 0.5);
  EXPECT_DOUBLE_EQ(r["timing"]["classification_us_no_command"].as<double>(), 0.7);
  EXPECT_DOUBLE_EQ(r["timing"]["classification_us_command"].as<double>(), 0.9);
  EXPECT_EQ(r["timing"]["steps_command"].as<int>(), 10);
  EXPECT_EQ(y["config"]["decoder"]["clock"].as<std::string>(), "stream");
  std::filesystem::remove(file);
  // Without a calibration there is no calibration block.
  DecoderRunSummary online;
  online.mode = "online";
  EXPECT_FALSE(YAML::Load(summary_yaml(online))["decoder_run"]["calibration"]);
  // An unwritable file is an error naming it.
  try {
    write_summary("/nonexistent-dir/summary.yaml", online);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/summary.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace mindstep::decoder
