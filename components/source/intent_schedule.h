#pragma once
// What the simulated user imagines over time: consecutive segments of constant intent. Built
// from a cue paradigm (calibration: the user follows cues) or an intent script (online control).
// Each segment may be announced as a marker.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "eeg/intent.h"
#include "eeg/synthetic_eeg.h"

namespace mindstep::source {

struct IntentSegment {
  double start_s = 0.0;
  double end_s = 0.0;
  eeg::Intent intent = eeg::Intent::Rest;
  std::string label;   ///< marker label ("left", "right", "rest", "intent:left", ...)
  bool marker = true;  ///< publish a marker at start_s
};

/// Checks ordering (start < end, no overlap); throws std::invalid_argument naming the segment.
void validate_schedule(const std::vector<IntentSegment>& schedule);

/// The intent of sample `sample` at rate fs (Rest outside every segment), written to `intent`,
/// and how many samples from it on keep that intent: up to the next segment boundary, at most
/// `max_samples`. Generators call it to switch intent at the exact sample a segment starts.
std::size_t samples_with_intent(const std::vector<IntentSegment>& schedule, std::uint64_t sample,
                                double fs, std::size_t max_samples, eeg::Intent& intent);

/// Class code of an intent: 0 rest, 1 left, 2 right.
int intent_code(eeg::Intent intent);
const char* intent_name(eeg::Intent intent);

}  // namespace mindstep::source
