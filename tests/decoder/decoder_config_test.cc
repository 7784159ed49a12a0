// The decoder process's configuration: the BMI demo's file reads as written, the online model is
// looked up next to the file, misspelt keys and bad values name the file and the key path.

#include "decoder/node/decoder_config.h"

#include <gtest/gtest.h>

#include "support/shared_data.h"

namespace mindstep::decoder {
namespace {

std::string error_of(const std::string& yaml, bool model_required = true) {
  try {
    auto root = common::ConfigNode::load_string(yaml, "decoder.yaml");
    read_decoder_config(root, model_required);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DecoderConfig, TheBmiDemoFileReadsAsWritten) {
  auto root = common::ConfigNode::load_file(test::source_dir() / "deploy/config/bmi_decoder.yaml");
  const auto c = read_decoder_config(root);
  EXPECT_EQ(c.stream_id, "eeg");
  EXPECT_EQ(c.mode, DecoderMode::CalibrateThenOnline);
  EXPECT_EQ(c.model, "bmi_demo_model.yaml");  // an output of the calibration: as written
  EXPECT_EQ(c.online.hysteresis.p_thresh, 0.6);
  EXPECT_EQ(c.trainer.lambda, 14.0);
  EXPECT_EQ(c.trainer.method, TrainingMethod::SelectedOnline);
  EXPECT_EQ(c.clock, DecoderClock::Wall);
  EXPECT_TRUE(c.summary_file.empty());
  EXPECT_EQ(c.trainer.labels.plus_texts, (std::vector<std::string>{"left", "T1"}));
  EXPECT_EQ(c.trainer.labels.minus_texts, (std::vector<std::string>{"right", "T2"}));
  EXPECT_EQ(c.stale_after_s, 0.05);
  EXPECT_EQ(c.trainer.dataset.covariance_window, 128.0);
}

TEST(DecoderConfig, TheOnlineModelIsNextToTheFile) {
  auto root = common::ConfigNode::load_string(
      "decoder: {model: m.yaml, training: {band_low_hz: 8}}", "deploy/x/decoder.yaml");
  const auto c = read_decoder_config(root);
  EXPECT_EQ(c.model, std::filesystem::path("deploy/x/m.yaml"));
  EXPECT_EQ(c.trainer.preprocessing.band.low_hz, 8.0);
  EXPECT_EQ(c.trainer.preprocessing.band.high_hz, 30.0);
}

TEST(DecoderConfig, MisspeltKeysAndBadValuesNameTheirPath) {
  EXPECT_EQ(error_of("decoder: {model: m, hysteresis: {p_thres: 0.7}}")
                .find("decoder.yaml: decoder.hysteresis.p_thres: unknown key (expected one of: "
                      "dwell_s, p_thresh, plus_command, rearm, refractory_s)"),
            0u);
  EXPECT_EQ(error_of("decoder: {model: m, training: {lamda: 3}}")
                .find("decoder.yaml: decoder.training.lamda: unknown key"),
            0u);
  // NaN passed the old `stale_after_s <= 0` check.
  EXPECT_EQ(error_of("decoder: {model: m, stale_after_s: .nan}"),
            "decoder.yaml: decoder.stale_after_s: '.nan': expected > 0");
  EXPECT_EQ(error_of("decoder: {model: m, mode: offline}"),
            "decoder.yaml: decoder.mode: 'offline': expected online or calibrate_then_online");
  EXPECT_EQ(error_of("decoder: {stream_id: eeg}"),
            "decoder.yaml: decoder.model: online mode needs a trained model file");
  EXPECT_EQ(error_of("decoder: {stream_id: eeg}", /*model_required=*/false), "(no error)");
  EXPECT_EQ(error_of("decoder: {model: m, hysteresis: {p_thresh: 0.4}}")
                .find("decoder.yaml: decoder.hysteresis: "),
            0u);
  EXPECT_EQ(error_of("decoder: {model: m, training: {sample_stride: -2}}"),
            "decoder.yaml: decoder.training.sample_stride: '-2': expected >= 0");
}

TEST(DecoderConfig, ClockMethodAndSummaryKeys) {
  auto root = common::ConfigNode::load_string(
      "decoder: {mode: calibrate_then_online, clock: stream, summary_file: run.yaml, training: "
      "{method: paper, lambda: 3}}",
      "deploy/x/decoder.yaml");
  const auto c = read_decoder_config(root);
  EXPECT_EQ(c.clock, DecoderClock::Stream);
  EXPECT_EQ(c.trainer.method, TrainingMethod::Paper);
  EXPECT_EQ(c.trainer.lambda, 3.0);
  EXPECT_EQ(c.summary_file, std::filesystem::path("run.yaml"));  // an output: as written
  auto plain = common::ConfigNode::load_string("decoder: {model: m}", "decoder.yaml");
  EXPECT_EQ(read_decoder_config(plain).trainer.method, TrainingMethod::SelectedOnline);
  EXPECT_EQ(error_of("decoder: {model: m, clock: simulated}"),
            "decoder.yaml: decoder.clock: 'simulated': expected wall or stream");
}

TEST(DecoderConfig, CommandRateRulesOfEquationSeven) {
  auto root = common::ConfigNode::load_string(
      "decoder: {model: m, hysteresis: {refractory_s: 0.25, rearm: true}}", "decoder.yaml");
  const auto c = read_decoder_config(root);
  EXPECT_EQ(c.online.hysteresis.refractory_s, 0.25);
  EXPECT_TRUE(c.online.hysteresis.rearm);
  // The node's defaults are the rate users steer with (issue 20): one command per 0.5 s once P
  // has held for 0.5 s; zero for both is eq. 7 taken literally.
  auto plain = common::ConfigNode::load_string("decoder: {model: m}", "decoder.yaml");
  const auto d = read_decoder_config(plain);
  EXPECT_EQ(d.online.hysteresis.refractory_s, 0.5);
  EXPECT_EQ(d.online.hysteresis.dwell_s, 0.5);
  EXPECT_FALSE(d.online.hysteresis.rearm);
  auto literal = common::ConfigNode::load_string(
      "decoder: {model: m, hysteresis: {refractory_s: 0, dwell_s: 0}}", "decoder.yaml");
  EXPECT_EQ(read_decoder_config(literal).online.hysteresis.dwell_s, 0.0);
  EXPECT_EQ(error_of("decoder: {model: m, hysteresis: {refractory_s: -1}}"),
            "decoder.yaml: decoder.hysteresis.refractory_s: '-1': expected >= 0");
  EXPECT_EQ(error_of("decoder: {model: m, hysteresis: {rearm: maybe}}")
                .find("decoder.yaml: decoder.hysteresis.rearm: "),
            0u);
  EXPECT_NE(error_of("decoder: {model: m, hysteresis: {refractory_s: 7200}}")
                .find("decoder.hysteresis: hysteresis.refractory_s must be <= 3600 s"),
            std::string::npos);
}

TEST(DecoderConfig, TheDumpReadsBackToTheSameConfiguration) {
  auto root = common::ConfigNode::load_file(test::source_dir() / "deploy/config/bmi_decoder.yaml");
  const auto c = read_decoder_config(root);
  const std::string text = common::to_yaml_text(dump_decoder_config(c));
  auto again = common::ConfigNode::load_string(text, "<dump>");
  const auto r = read_decoder_config(again);
  EXPECT_EQ(common::to_yaml_text(dump_decoder_config(r)), text);
  EXPECT_EQ(r.trainer.labels.plus_texts, c.trainer.labels.plus_texts);
  EXPECT_EQ(r.mode, c.mode);
  EXPECT_NE(decoder_config_keys().find("  decoder.training.plus_labels = [left, T1] "),
            std::string::npos)
      << decoder_config_keys();
}

}  // namespace
}  // namespace mindstep::decoder
