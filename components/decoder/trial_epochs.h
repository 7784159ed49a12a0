#pragma once
// Fixed-length epoch covariances of cued trials, the input of the trial classifiers and of the
// MOABB within-session protocol: the decoder's own causal chain (band-pass at the input rate,
// resampling to 128 Hz, optional Laplacian + CAR), then (1/T) sum x_t x_t^T over
// [onset + start, onset + start + length) of each cue.

#include <cstddef>
#include <string>
#include <vector>

#include "decoder/calibration_trials.h"
#include "decoder/preprocessor.h"
#include "decoder/stop_check.h"
#include "decoder/trial_classifier.h"
#include "eeg/recording.h"

namespace mindstep::decoder {

struct EpochConfig {
  /// MOABB's motor-imagery defaults: 8-32 Hz, [0, 3] s after the cue, the raw channels (no
  /// spatial filter: CAR would make every covariance singular for the Riemannian decoders).
  PreprocessingConfig preprocessing = moabb_preprocessing();
  double start_s = 0.0;
  double length_s = 3.0;
  /// Shift the epoch by the causal chain's delay (the resampler's linear-phase FIR plus the
  /// band-pass group delay at the band's geometric centre, ~0.16 s at 8-32 Hz from 160 Hz), so
  /// that [start, start + length) after the cue means what it means on the zero-phase filtered
  /// data MOABB epochs. The online decoder has no such choice: it sees the delayed signal.
  bool compensate_delay = true;
  CalibrationLabels labels;
  /// Channels (canonical labels); empty: every 10-10 electrode of the first recording.
  std::vector<std::string> channels;

  static PreprocessingConfig moabb_preprocessing();
};

struct EpochSet {
  TrialCovariances trials;
  std::vector<std::string> channels;
  std::size_t cues = 0;     ///< labelled cues found in the annotations
  std::size_t dropped = 0;  ///< of them, epochs that ran past the end of their recording
  double delay_s = 0.0;     ///< the shift applied (0 unless compensate_delay)
};

/// The delay of the causal chain for a stream rate: resampler FIR plus band-pass group delay at
/// sqrt(low_hz * high_hz).
double chain_delay_s(const PreprocessingConfig& preprocessing, double stream_rate_hz);

/// Throws std::invalid_argument for invalid settings, missing channels or no complete epoch.
EpochSet epoch_covariances(const std::vector<eeg::Recording>& recordings, const EpochConfig& config,
                           const StopCheck& stop = {});

}  // namespace mindstep::decoder
