#pragma once
// What a decoder process run did, written at exit to decoder.summary_file (YAML) so that a
// deployment or a test reads the run's figures without parsing logs: outputs and commands sent,
// outputs that were not OK, the calibration (method, CV AUC and accuracy, training time), and the
// paper's BCI timing figures measured in this run (§6: buffering per input sample,
// classification per 128-Hz step without and with a command). DDS-free.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "decoder/node/calibration_training.h"
#include "decoder/online_decoder.h"

namespace mindstep::decoder {

struct DecoderRunSummary {
  std::string clock;          ///< wall or stream
  std::string mode;           ///< online or calibrate_then_online
  std::uint64_t outputs = 0;  ///< DecoderOutput samples published
  std::uint64_t commands_plus = 0, commands_minus = 0;
  std::uint64_t not_ok = 0;        ///< outputs with a status other than OK
  std::uint64_t no_input = 0;      ///< of them, NO_INPUT (wall clock only)
  std::uint64_t write_failed = 0;  ///< of them, refused by the DDS writer (never sent)
  std::uint64_t rejected_chunks = 0;
  /// Set when the run calibrated; empty method otherwise.
  CalibrationOutcome calibration;
  std::uint64_t calibration_samples = 0;  ///< EEG samples recorded for the calibration
  DecoderTiming timing;
};

/// The summary as YAML (`decoder_run: {...}`, figures in the units their keys name); `config`
/// (the effective configuration, may be null) is appended under `config`.
std::string summary_yaml(const DecoderRunSummary& summary, const YAML::Node& config = {});

/// Writes summary_yaml to `file`; throws std::runtime_error naming the file when it cannot.
void write_summary(const std::filesystem::path& file, const DecoderRunSummary& summary,
                   const YAML::Node& config = {});

}  // namespace mindstep::decoder
