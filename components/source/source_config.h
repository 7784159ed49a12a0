#pragma once
// Configuration of the signal source process (YAML section "source"), read strictly.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "common/config.h"
#include "eeg/synthetic_eeg.h"
#include "source/eeg_backend.h"
#include "source/file_backend.h"
#include "source/intent_schedule.h"

namespace mindstep::source {

enum class Pace { RealTime, Fast };

struct SourceConfig {
  std::string stream_id = "eeg";
  std::string backend = "synthetic";   ///< "synthetic" or "file"
  double chunk_duration_s = 1.0 / 128; ///< chunk k holds samples [floor(k*d*fs), floor((k+1)*d*fs))
  Pace pace = Pace::RealTime;          ///< real time, or as fast as the readers take it
  /// With pace fast: switch to real time from this stream time on (e.g. a calibration replayed
  /// fast, then online control in real time); negative: never.
  double realtime_from_s = -1.0;
  int wait_for_readers = 0;            ///< chunk readers to wait for before streaming
  double wait_timeout_s = 30.0;        ///< give up waiting for readers after this long
  bool exit_at_end = true;             ///< exit when a finite source ends (else idle until stopped)

  // synthetic backend
  eeg::SyntheticEegConfig subject;
  std::vector<IntentSegment> schedule;  ///< calibration cues then script segments
  std::optional<double> duration_s;     ///< end of the synthetic stream (nullopt: endless)

  // file backend
  FileBackendConfig file;
};

/// Reads section "source" (and calls finish() on it). Relative paths are resolved against the
/// configuration file's folder. Throws common::ConfigError naming the key.
SourceConfig read_source_config(common::ConfigNode& root);

/// Reads a synthetic subject mapping (keys = SyntheticEegConfig fields).
eeg::SyntheticEegConfig read_subject(common::ConfigNode node);

/// The backend the configuration asks for.
std::unique_ptr<EegBackend> make_backend(const SourceConfig& config);

}  // namespace mindstep::source
