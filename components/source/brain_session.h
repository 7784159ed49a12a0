#pragma once
// A brain-in-the-loop session as the EEG source streams it (issue 20): first the calibration
// (cued imagery, the user follows the cues), then the online phase, where the simulated user
// (eeg::BmiUser) watches the robot and its imagery drives the EEG. One stream, one subject: the
// online samples continue the calibration's signal. DDS-free: the source node hands in what the
// user sees (controller status as eeg::UserView) and publishes what comes out.
//
// Time. Stream sample n is at stream time n / fs. The online phase starts at stream sample
// calibration_samples(); its session time t = 0 there. The user decides every decision_period_s
// of session time, from the newest view seen at least visual_latency_s before (views are stamped
// with the session time at which they are seen: in lockstep the robot time of the status, in
// real time its arrival).

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "eeg/bmi_user.h"
#include "eeg/live_eeg.h"
#include "eeg/recording.h"
#include "source/eeg_backend.h"
#include "source/intent_schedule.h"

namespace mindstep::source {

struct BrainSessionConfig {
  double decision_period_s = 1.0 / 128;  ///< how often the user reconsiders, s
  double visual_latency_s = 0.15;        ///< screen + perception delay, s
};

/// How the way-point followed what the user wanted (HeightProfile), and what the user did.
struct BrainSessionReport {
  struct Segment {
    double start_s = 0.0, end_s = 0.0;  ///< session time
    double wanted_m = 0.0;              ///< the target of this part of the profile
    double final_m = 0.0;               ///< the way-point height seen at its end
    double mean_abs_error_m = 0.0;      ///< over its second half
  };
  double steered_start_s = -1.0;  ///< when the user saw the steered transition begin (-1: never)
  double steered_end_s = -1.0;
  std::vector<Segment> segments;
  double intended_change_m = 0.0;  ///< sum of |height changes| the profile asks for
  double max_final_error_m = 0.0;
  eeg::BmiUser::Counters user;
  double up_s = 0.0, down_s = 0.0;
};

class BrainSession {
 public:
  /// Calibration from cues: `cues` on the stream clock from sample 0, `calibration_s` long (the
  /// last cue's end plus the rest that follows; a "calibration_end" marker is emitted there).
  BrainSession(std::unique_ptr<eeg::LiveEeg> eeg, std::vector<IntentSegment> cues,
               double calibration_s, eeg::BmiUser user, BrainSessionConfig config);
  /// Calibration from a recording replayed as it is (its annotations as markers), e.g. the real
  /// subject's other runs; the recording's rate and labels must be the live EEG's.
  BrainSession(std::unique_ptr<eeg::LiveEeg> eeg, eeg::Recording calibration, eeg::BmiUser user,
               BrainSessionConfig config);

  StreamDescription description() const;
  std::uint64_t calibration_samples() const { return calibration_samples_; }
  double sample_rate_hz() const { return fs_; }
  std::uint64_t samples_generated() const { return sample_; }
  /// Session time of the next sample (negative during the calibration).
  double next_sample_time() const;

  /// Fills `out` with the next samples: calibration ones first, then online ones (intent from
  /// the user's decisions). Allocation-free once the views are in.
  void generate(Eigen::Ref<Eigen::MatrixXd> out);
  /// Calibration cues and the "calibration_end" marker with onset < until_stream_s.
  void take_events(double until_stream_s, std::vector<SourceEvent>& out);

  /// Something the user sees from session time `seen_at` on (non-decreasing).
  void add_view(double seen_at, const eeg::UserView& view);

  const eeg::BmiUser& user() const { return user_; }
  BrainSessionReport report() const;

 private:
  void generate_calibration(Eigen::Ref<Eigen::MatrixXd> out);
  void generate_online(Eigen::Ref<Eigen::MatrixXd> out);
  const eeg::UserView& view_at(double t);

  std::unique_ptr<eeg::LiveEeg> eeg_;
  BrainSessionConfig config_;
  double fs_;
  std::vector<IntentSegment> cues_;
  std::optional<eeg::Recording> recording_;
  std::uint64_t calibration_samples_ = 0;
  std::size_t next_event_ = 0;
  eeg::BmiUser user_;
  std::uint64_t sample_ = 0;
  std::uint64_t next_decision_ = 0;  // index of the next decision (session time j * period)
  std::deque<std::pair<double, eeg::UserView>> views_;  // (seen_at, view), oldest first
  eeg::UserView current_view_;
  // Trace for the report: the wanted height per decision and the height seen per view.
  struct TimedHeight {
    double t, height;
  };
  std::vector<TimedHeight> wanted_, seen_;
};

}  // namespace mindstep::source
