#pragma once
// The calibration paradigm of the paper (§6): sessions of cued left/right arm motor imagery
// (3 sessions of about 5 min), in a randomized but class-balanced order.

#include <cstdint>
#include <string>
#include <vector>

#include "eeg/intent.h"
#include "eeg/recording.h"

namespace mindstep::eeg {

struct CueParadigmConfig {
  int sessions = 3;
  int trials_per_class = 20;           ///< per session, for each of left and right
  double initial_rest_s = 5.0;         ///< rest before the first cue of each session
  double cue_duration_s = 4.0;         ///< imagery period of one trial
  double rest_duration_s = 3.0;        ///< minimum rest after each trial
  double rest_jitter_s = 1.0;          ///< plus a uniform random extra rest in [0, jitter)
  double inter_session_rest_s = 30.0;  ///< pause between sessions
  std::uint64_t seed = 1;              ///< trial order and rest jitter

  static constexpr int kMaxSessions = 100;
  static constexpr int kMaxTrialsPerClass = 1000;
  static constexpr double kMaxDurationS = 86400.0;  ///< bound of every duration field, s

  /// Throws std::invalid_argument naming the field, its value and what was expected (counts
  /// within 1 .. kMax*, durations within 0 .. kMaxDurationS, cue_duration_s > 0; NaN fails).
  void validate() const;
};

/// One cue: over [onset_s, onset_s + duration_s) the user is asked to express `intent`.
struct Cue {
  double onset_s = 0;
  double duration_s = 0;
  Intent intent = Intent::Rest;
  std::string text;  ///< "left", "right" or "rest"
  int session = 0;   ///< 0-based
  int trial = -1;    ///< 0-based within the session; -1 for rests
};

/// The cue schedule of a whole calibration: rest cues fill every gap, so the cues tile
/// [0, duration_s()) without overlap.
class CueParadigm {
 public:
  explicit CueParadigm(const CueParadigmConfig& config);

  const std::vector<Cue>& cues() const { return cues_; }
  double duration_s() const { return duration_s_; }
  const CueParadigmConfig& config() const { return config_; }

  /// Intent asked for at time t (Rest outside the schedule). O(log n).
  Intent intent_at(double t_s) const;

  /// The cues as markers (text "left"/"right"/"rest").
  std::vector<Annotation> annotations() const;

 private:
  CueParadigmConfig config_;
  std::vector<Cue> cues_;
  double duration_s_ = 0;
};

}  // namespace mindstep::eeg
