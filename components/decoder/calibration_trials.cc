#include "decoder/calibration_trials.h"

#include <algorithm>
#include <stdexcept>

namespace mindstep::decoder {

std::vector<CalibrationTrial> calibration_trials(const eeg::Recording& recording,
                                                 const CalibrationLabels& labels,
                                                 std::size_t recording_index) {
  auto listed = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (const auto& t : labels.plus_texts) {
    if (listed(labels.minus_texts, t)) {
      throw std::invalid_argument("calibration labels: '" + t + "' is listed for both classes");
    }
  }
  std::vector<eeg::Annotation> sorted = recording.annotations;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.onset_s < b.onset_s; });
  std::vector<CalibrationTrial> trials;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const auto& a = sorted[i];
    const int label = listed(labels.plus_texts, a.text)    ? +1
                      : listed(labels.minus_texts, a.text) ? -1
                                                           : 0;
    if (label == 0) continue;
    double duration = a.duration_s;
    if (!(duration > 0)) {
      duration = labels.default_duration_s;
      if (i + 1 < sorted.size()) duration = std::min(duration, sorted[i + 1].onset_s - a.onset_s);
    }
    trials.push_back({recording_index, a.onset_s, duration, label});
  }
  return trials;
}

}  // namespace mindstep::decoder
