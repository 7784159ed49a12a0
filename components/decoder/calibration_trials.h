#pragma once
// Labelled calibration trials from the cue annotations of a recording (paper §6: a motor-imagery
// calibration, imagined left arm -> class k = +1, right arm -> k = -1).

#include <cstddef>
#include <string>
#include <vector>

#include "eeg/recording.h"

namespace mindstep::decoder {

/// Which annotation texts mark trials of each class. Defaults: PhysioNet eegmmidb / BCI2000
/// (T1 = left fist, T2 = right fist, T0 rest).
struct CalibrationLabels {
  std::vector<std::string> plus_texts = {"T1"};   ///< class k = +1 (imagined left arm)
  std::vector<std::string> minus_texts = {"T2"};  ///< class k = -1 (imagined right arm)
  /// Rest (no trial; used to centre the bias on rest, rest_centring.h): EEGMMIDB's T0 and the
  /// synthetic cue paradigm's "rest".
  std::vector<std::string> rest_texts = {"T0", "rest"};
  /// Used when an annotation has no duration: the trial lasts until the next annotation, at most
  /// this long (s).
  double default_duration_s = 4.0;
};

struct CalibrationTrial {
  std::size_t recording = 0;  ///< index into the list of recordings
  double onset_s = 0.0;       ///< cue onset, s from the recording's first sample
  double duration_s = 0.0;
  int label = 0;  ///< +1 or -1
};

/// The trials of one recording, in onset order. Throws std::invalid_argument if a text is listed
/// for both classes.
std::vector<CalibrationTrial> calibration_trials(const eeg::Recording& recording,
                                                 const CalibrationLabels& labels,
                                                 std::size_t recording_index = 0);

}  // namespace mindstep::decoder
