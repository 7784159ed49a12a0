#pragma once
// Configuration of the decoder process (YAML section "decoder"), read strictly.

#include <filesystem>
#include <string>

#include "common/config.h"
#include "decoder/online_decoder.h"
#include "decoder/trainer.h"

namespace mindstep::decoder {

enum class DecoderMode { Online, CalibrateThenOnline };

struct DecoderNodeConfig {
  std::string decoder_id = "decoder";
  std::string stream_id = "eeg";        ///< EEG stream to decode
  DecoderMode mode = DecoderMode::Online;
  std::filesystem::path model;          ///< online: model to load; calibrate: where to save it
  double stale_after_s = 0.05;          ///< no chunk for this long: output c_t = 0 (NO_INPUT)
  double info_timeout_s = 30.0;         ///< wait this long for the stream info
  OnlineDecoderConfig online;
  TrainerConfig trainer;
  /// calibrate_then_online: the calibration ends at the marker with this label (sent by the
  /// source after the last cue), or after calibration_duration_s of EEG, whichever comes first.
  std::string calibration_end_marker = "calibration_end";
  double calibration_duration_s = 0.0;  ///< 0: only the marker ends it
};

/// model_required: the online mode needs decoder.model; the offline train/evaluate modes do not.
DecoderNodeConfig read_decoder_config(common::ConfigNode& root, bool model_required = true);

/// Shared by the process and the train tool: reads a trainer mapping (lambda, covariance_window,
/// sample_stride, plus_labels, minus_labels, epoch_start_s, epoch_length_s).
void read_trainer_config(common::ConfigNode node, TrainerConfig& config);

}  // namespace mindstep::decoder
