#include "source/intent_schedule.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

std::size_t samples_with_intent(const std::vector<IntentSegment>& schedule, std::uint64_t sample,
                                double fs, std::size_t max_samples, eeg::Intent& intent) {
  const double t = static_cast<double>(sample) / fs;
  intent = eeg::Intent::Rest;
  double next_boundary = std::numeric_limits<double>::infinity();
  for (const auto& s : schedule) {
    if (t >= s.start_s && t < s.end_s) intent = s.intent;
    if (s.start_s > t) next_boundary = std::min(next_boundary, s.start_s);
    if (s.end_s > t) next_boundary = std::min(next_boundary, s.end_s);
  }
  std::size_t n = max_samples;
  if (std::isfinite(next_boundary)) {
    const auto boundary_sample = static_cast<std::uint64_t>(std::ceil(next_boundary * fs - 1e-9));
    if (boundary_sample > sample) n = std::min<std::size_t>(n, boundary_sample - sample);
  }
  return n;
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
