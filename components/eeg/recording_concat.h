#pragma once
// Several recordings of one subject joined into one, as a session streams them: a brain-in-the-
// loop source has one calibration stream, so the real subject's calibration runs (eegmmidb
// R04, R08 and the executed R03, R07, R11) go out back to back. Each join is a raised-cosine
// crossfade over `crossfade_s`, the end of one run blended into the start of the next, because
// runs differ in DC offset and phase: a step there is broadband and would ring every band-pass
// of the decoder. The crossfade overlaps the two runs, so the joined recording is shorter than
// the sum of the parts by one crossfade per join, and part i's annotations are shifted by the
// start of part i in the joined recording: sum over j < i of (n_j - fade) samples. DDS-free.

#include <vector>

#include "eeg/recording.h"

namespace mindstep::eeg {

/// Samples of the crossfade of concatenate(parts, crossfade_s): round(crossfade_s * rate), at
/// least 1 when crossfade_s > 0, 0 for crossfade_s = 0 (plain concatenation).
Eigen::Index crossfade_rows(double crossfade_s, double sample_rate_hz);

/// `parts` in order, joined as the header says; source "a + b + ...", annotations of every part
/// (shifted, sorted by onset). Throws std::invalid_argument when there is no part, when a part's
/// rate, labels or units differ from the first's (naming both sources and what differs), when
/// crossfade_s is negative or not finite, or when a part is not longer than the crossfade.
Recording concatenate(const std::vector<Recording>& parts, double crossfade_s = 0.1);

}  // namespace mindstep::eeg
