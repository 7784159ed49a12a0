#include "decoder/node/decoder_config.h"

namespace mindstep::decoder {

void read_trainer_config(common::ConfigNode t, TrainerConfig& c) {
  t.get("lambda", c.lambda);
  t.get("covariance_window", c.dataset.covariance_window);
  t.get("sample_stride", c.dataset.sample_stride);
  t.get("epoch_start_s", c.dataset.epoch_start_s);
  t.get("epoch_length_s", c.dataset.epoch_length_s);
  t.get("plus_labels", c.labels.plus_texts);
  t.get("minus_labels", c.labels.minus_texts);
  t.get("channels", c.channels);
  t.get("band_low_hz", c.preprocessing.band.low_hz);
  t.get("band_high_hz", c.preprocessing.band.high_hz);
  t.get("max_iterations", c.solver.max_iterations);
  t.finish();
  try {
    validate(c);
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(t.where() + e.what());
  }
}

DecoderNodeConfig read_decoder_config(common::ConfigNode& root, bool model_required) {
  DecoderNodeConfig c;
  auto d = root.child("decoder");
  d.get("decoder_id", c.decoder_id);
  d.get("stream_id", c.stream_id);
  std::string mode = "online";
  d.get("mode", mode);
  if (mode == "online") {
    c.mode = DecoderMode::Online;
  } else if (mode == "calibrate_then_online") {
    c.mode = DecoderMode::CalibrateThenOnline;
  } else {
    throw common::ConfigError(d.where("mode") + "'" + mode + "': expected online or calibrate_then_online");
  }
  std::string model;
  d.get("model", model);
  if (!model.empty()) {
    c.model = model;
  }
  if (c.model.empty() && c.mode == DecoderMode::Online && model_required) {
    throw common::ConfigError(d.where("model") + "online mode needs a trained model file");
  }
  // An input model is looked up next to the configuration file; an output model (calibration)
  // is written relative to the working directory, never into the deployment folder.
  if (c.mode == DecoderMode::Online && c.model.is_relative() && d.file().front() != '<') {
    c.model = std::filesystem::path(d.file()).parent_path() / c.model;
  }
  d.get("stale_after_s", c.stale_after_s);
  d.get("info_timeout_s", c.info_timeout_s);
  if (c.stale_after_s <= 0) throw common::ConfigError(d.where("stale_after_s") + "expected > 0");
  auto h = d.child("hysteresis");
  h.get("p_thresh", c.online.hysteresis.p_thresh);
  h.get("plus_command", c.online.hysteresis.plus_command);
  h.finish();
  try {
    validate(c.online.hysteresis);
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(h.where() + e.what());
  }
  // Cue labels of both the synthetic paradigm ("left"/"right") and PhysioNet/BCI2000 files
  // ("T1" left fist, "T2" right fist), so streams and recordings train without extra settings.
  c.trainer.labels.plus_texts = {"left", "T1"};
  c.trainer.labels.minus_texts = {"right", "T2"};
  read_trainer_config(d.child("training"), c.trainer);
  d.get("calibration_end_marker", c.calibration_end_marker);
  d.get("calibration_duration_s", c.calibration_duration_s);
  d.finish();
  return c;
}

}  // namespace mindstep::decoder
