#pragma once
// Whole synthetic recordings (e.g. a calibration session for offline decoder training), made by
// driving SyntheticEeg with a cue paradigm or an intent script.

#include <cstddef>

#include "eeg/cue_paradigm.h"
#include "eeg/intent_script.h"
#include "eeg/recording.h"
#include "eeg/synthetic_eeg.h"

namespace mindstep::eeg {

/// Generates paradigm.duration_s() of EEG following the cues; the cues become the annotations.
/// The intent is updated at the start of every `chunk`-sample block (16 samples at 2048 Hz = the
/// live source's 1/128-s chunks), so ERD onsets lag a cue by less than one chunk.
/// Memory: duration x rate x channels x 8 bytes (a default 3-session calibration at 2048 Hz and 64
/// channels is ~0.95 GB; use a lower sample_rate_hz for offline training sets).
/// Throws std::invalid_argument on a bad configuration or chunk == 0.
Recording synthesize_recording(const SyntheticEegConfig& config, const CueParadigm& paradigm,
                               std::size_t chunk = 16);

/// Generates duration_s of EEG following the script; each segment becomes an annotation
/// (text "rest"/"left"/"right").
Recording synthesize_recording(const SyntheticEegConfig& config, const IntentScript& script,
                               double duration_s, std::size_t chunk = 16);

}  // namespace mindstep::eeg
