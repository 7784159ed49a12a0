#pragma once
// The synthetic motor-imagery subject as a stream: eeg::SyntheticEeg driven by an intent
// schedule, switching intent at the exact sample where a segment starts. Between and after the
// segments the subject rests. Endless unless `duration_s` is set.

#include <optional>

#include "eeg/synthetic_eeg.h"
#include "source/eeg_backend.h"
#include "source/intent_schedule.h"

namespace mindstep::source {

class SyntheticBackend final : public EegBackend {
 public:
  /// duration_s: stop after this stream time (nullopt: endless).
  SyntheticBackend(const eeg::SyntheticEegConfig& config, std::vector<IntentSegment> schedule,
                   std::optional<double> duration_s);

  const StreamDescription& description() const override { return description_; }
  std::size_t read(Eigen::Ref<Eigen::MatrixXd> out) override;
  void take_events(double until_s, std::vector<SourceEvent>& out) override;
  std::optional<double> duration_s() const override { return duration_s_; }

  /// Intent at a stream time (for tests and reports).
  eeg::Intent intent_at(double t_s) const;

 private:
  eeg::SyntheticEeg eeg_;
  std::vector<IntentSegment> schedule_;
  std::optional<double> duration_s_;
  StreamDescription description_;
  std::uint64_t sample_ = 0;
  std::size_t next_event_ = 0;
};

}  // namespace mindstep::source
