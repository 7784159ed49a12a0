#include "source/intent_schedule.h"

#include <stdexcept>

namespace mindstep::source {

void validate_schedule(const std::vector<IntentSegment>& schedule) {
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    const auto& s = schedule[i];
    if (!(s.end_s > s.start_s) || s.start_s < 0) {
      throw std::invalid_argument("intent schedule segment " + std::to_string(i) + " (" + s.label +
                                  "): expected 0 <= start < end, got start " +
                                  std::to_string(s.start_s) + " s, end " + std::to_string(s.end_s) +
                                  " s");
    }
    if (i > 0 && s.start_s < schedule[i - 1].end_s - 1e-9) {
      throw std::invalid_argument("intent schedule segment " + std::to_string(i) + " (" + s.label +
                                  ") starts at " + std::to_string(s.start_s) +
                                  " s, before the previous one ends (" +
                                  std::to_string(schedule[i - 1].end_s) + " s)");
    }
  }
}

int intent_code(eeg::Intent intent) { return static_cast<int>(intent); }

const char* intent_name(eeg::Intent intent) {
  switch (intent) {
    case eeg::Intent::Rest:
      return "rest";
    case eeg::Intent::Left:
      return "left";
    case eeg::Intent::Right:
      return "right";
  }
  return "?";
}

}  // namespace mindstep::source
