#include "source/synthetic_backend.h"

#include <algorithm>
#include <cmath>

#include "eeg/montage.h"

namespace mindstep::source {

SyntheticBackend::SyntheticBackend(const eeg::SyntheticEegConfig& config,
                                   std::vector<IntentSegment> schedule,
                                   std::optional<double> duration_s)
    : eeg_(config), schedule_(std::move(schedule)), duration_s_(duration_s) {
  validate_schedule(schedule_);
  if (duration_s_ && !(*duration_s_ > 0)) {
    throw std::invalid_argument("synthetic source: duration_s must be positive, got " +
                                std::to_string(*duration_s_));
  }
  description_.kind = "synthetic";
  description_.description = "synthetic motor-imagery subject, seed " + std::to_string(config.seed);
  description_.sample_rate_hz = config.sample_rate_hz;
  description_.labels = config.labels;
  description_.units.assign(config.labels.size(), "uV");
  for (const auto& l : config.labels)
    description_.positions.push_back(eeg::position_10_10(eeg::canonical_label(l)));
}

eeg::Intent SyntheticBackend::intent_at(double t_s) const {
  for (const auto& s : schedule_) {
    if (t_s >= s.start_s && t_s < s.end_s) return s.intent;
  }
  return eeg::Intent::Rest;
}

std::size_t SyntheticBackend::read(Eigen::Ref<Eigen::MatrixXd> out) {
  const double fs = description_.sample_rate_hz;
  std::size_t rows = static_cast<std::size_t>(out.rows());
  if (duration_s_) {
    const auto total = static_cast<std::uint64_t>(std::llround(*duration_s_ * fs));
    rows = static_cast<std::size_t>(
        std::min<std::uint64_t>(rows, total > sample_ ? total - sample_ : 0));
  }
  std::size_t done = 0;
  while (done < rows) {
    eeg::Intent intent = eeg::Intent::Rest;
    const std::size_t n = samples_with_intent(schedule_, sample_, fs, rows - done, intent);
    eeg_.set_intent(intent);
    eeg_.generate(out.middleRows(done, n));
    done += n;
    sample_ += n;
  }
  return done;
}

void SyntheticBackend::take_events(double until_s, std::vector<SourceEvent>& out) {
  while (next_event_ < schedule_.size() && schedule_[next_event_].start_s < until_s) {
    const auto& s = schedule_[next_event_++];
    if (!s.marker) continue;
    out.push_back({s.start_s, s.end_s - s.start_s, s.label, intent_code(s.intent)});
  }
}

}  // namespace mindstep::source
