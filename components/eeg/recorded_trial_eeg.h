#pragma once
// Real EEG in the order the user intends: a LiveEeg (eeg/live_eeg.h) whose samples are recorded
// trials of one subject, chosen by the intent set while it streams. Each intent has a pool of
// segments cut from the recordings' annotations (defaults: PhysioNet eegmmidb, T1 = left fist,
// T2 = right fist, T0 = rest), each as long as its annotation says (~4.1 s). set_intent(k) makes
// the next samples come from k's pool: the trial of k left off is continued, and at a trial's
// end the next trial of the pool follows (cyclic, in an order shuffled by the seed). Every
// splice, between trials of one class or between classes, is a raised-cosine crossfade
// (crossfade_s), so no step enters the decoder: a step is broadband and would light up every
// band-pass at once. A crossfade of two independent signals is not a recording, but it lasts
// 0.1 s against a 1-s covariance window. DDS-free.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "eeg/live_eeg.h"
#include "eeg/recording.h"

namespace mindstep::eeg {

struct RecordedTrialEegConfig {
  std::vector<std::string> left_texts = {"T1"};   ///< annotations of Intent::Left trials
  std::vector<std::string> right_texts = {"T2"};  ///< annotations of Intent::Right trials
  std::vector<std::string> rest_texts = {"T0"};   ///< annotations of Intent::Rest segments
  /// Length of every splice, s (> 0). A segment must be longer than twice this to be used.
  double crossfade_s = 0.1;
  /// Length of a segment whose annotation gives no duration (at most until the next one), s.
  double default_duration_s = 4.1;
  std::uint64_t seed = 1;  ///< order of each pool
};

/// Throws std::invalid_argument naming the field (recorded_trial_eeg.<field>).
void validate(const RecordedTrialEegConfig& config);

class RecordedTrialEeg final : public LiveEeg {
 public:
  /// A segment of the pool: rows [first_row, first_row + rows) of recording `recording`.
  struct Segment {
    std::size_t recording = 0;
    Eigen::Index first_row = 0;
    Eigen::Index rows = 0;
  };

  /// Throws std::invalid_argument when there is no recording, when a recording's rate or
  /// labels differ from the first's (naming both files and what differs), or when an intent has
  /// no segment (naming it and its annotation texts). Starts at rest.
  RecordedTrialEeg(std::vector<Recording> recordings, const RecordedTrialEegConfig& config = {});

  double sample_rate_hz() const override { return rate_hz_; }
  const std::vector<std::string>& labels() const override { return labels_; }
  std::string description() const override;
  void set_intent(Intent intent) override;
  /// No allocation.
  void generate(Eigen::Ref<Eigen::MatrixXd> out) override;

  Intent intent() const { return intent_; }
  /// The segments of an intent, in play order.
  const std::vector<Segment>& pool(Intent intent) const { return streams_[index(intent)].pool; }
  const Recording& recording(std::size_t i) const { return recordings_[i]; }
  std::size_t recordings() const { return recordings_.size(); }
  /// Samples of one crossfade.
  Eigen::Index crossfade_rows() const { return fade_; }
  /// Segments started so far by an intent's stream (the first included).
  std::uint64_t segments_started(Intent intent) const { return streams_[index(intent)].started; }

 private:
  // One intent's endless signal: its pool played in order, consecutive segments crossfaded.
  struct Stream {
    std::vector<Segment> pool;
    std::size_t segment = 0;  // index into pool
    Eigen::Index pos = 0;     // row within the segment
    std::uint64_t started = 0;
    Eigen::Index level = 0;  // 0..crossfade rows: how far this stream is faded in
  };
  static std::size_t index(Intent intent) { return static_cast<std::size_t>(intent); }
  // Adds w times the stream's current sample to out (a row), then advances the stream.
  void add_and_advance(Stream& s, double w, Eigen::Ref<Eigen::MatrixXd> out, Eigen::Index row);

  std::vector<Recording> recordings_;
  RecordedTrialEegConfig config_;
  double rate_hz_ = 0.0;
  std::vector<std::string> labels_;
  Eigen::Index fade_ = 1;
  std::array<Stream, 3> streams_;  // by Intent: Rest, Left, Right
  Intent intent_ = Intent::Rest;
};

/// One subject's runs of PhysioNet eegmmidb as a brain-in-the-loop session: the calibration is
/// the imagery runs R04 and R08 with the executed-movement runs R03, R07, R11 as train-only
/// trials (README, "Decoder on real EEG": with them selected-online goes from 0.690 to 0.757
/// mean AUC), and the online pool is the third imagery run, R12, never seen in the calibration.
struct SubjectSessionFiles {
  std::vector<std::filesystem::path> calibration;  ///< R04, R08
  std::vector<std::filesystem::path> train_only;   ///< R03, R07, R11
  std::vector<std::filesystem::path> online;       ///< R12
};

/// The files of `subject` ("S002") in `folder`, either folder/S002/S002R04.edf (PhysioNet's
/// layout) or folder/S002R04.edf. Throws std::invalid_argument naming every missing file.
SubjectSessionFiles subject_session_files(const std::filesystem::path& folder,
                                          const std::string& subject);

struct SubjectSession {
  std::vector<Recording> calibration, train_only, online;
};

/// Reads the files of subject_session_files (read_recording's errors name the file).
SubjectSession read_subject_session(const std::filesystem::path& folder,
                                    const std::string& subject);

}  // namespace mindstep::eeg
