#pragma once
// Configuration of the signal source process (YAML section "source"), read strictly; its fields
// are declared once, in the Serialize functions below (loading, --help and the dump come from
// them).

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "common/config.h"
#include "common/config_archive.h"
#include "eeg/bmi_user.h"
#include "eeg/cue_paradigm.h"
#include "eeg/synthetic_eeg.h"
#include "source/eeg_backend.h"
#include "source/file_backend.h"
#include "source/intent_schedule.h"

namespace mindstep::eeg {

/// `source.synthetic.subject`: the synthetic user's EEG.
template <class Archive>
void Serialize(Archive* a, SyntheticEegConfig& c) {
  a->Visit("sample_rate_hz", &c.sample_rate_hz, "sample rate, Hz");
  a->Visit("labels", &c.labels, "10-10 labels, output column order");
  a->Visit("seed", &c.seed, "random seed of the subject");
  a->Visit("background_sources", &c.background_sources, "pink-noise cortical patches");
  a->Visit("background_uV", &c.background_uV, "background RMS per electrode, uV");
  a->Visit("background_spread_rad", &c.background_spread_rad,
           "spatial kernel width of a patch, rad");
  a->Visit("alpha_hz", &c.alpha_hz, "alpha rhythm frequency, Hz");
  a->Visit("alpha_uV", &c.alpha_uV, "alpha amplitude, uV");
  a->Visit("mu_hz", &c.mu_hz, "mu rhythm frequency, Hz");
  a->Visit("mu_uV", &c.mu_uV, "mu amplitude, uV");
  a->Visit("beta_hz", &c.beta_hz, "beta rhythm frequency, Hz");
  a->Visit("beta_uV", &c.beta_uV, "beta amplitude, uV");
  a->Visit("rhythm_bandwidth_hz", &c.rhythm_bandwidth_hz,
           "-3 dB width of each rhythm generator, Hz");
  a->Visit("rhythm_spread_rad", &c.rhythm_spread_rad,
           "spatial kernel width of the rhythm generators, rad");
  a->Visit("erd_depth", &c.erd_depth, "contralateral mu/beta amplitude removed by imagery, 0..1");
  a->Visit("ers_fraction", &c.ers_fraction, "ipsilateral amplitude increase");
  a->Visit("erd_time_constant_s", &c.erd_time_constant_s,
           "onset/offset time constant of ERD/ERS, s");
  a->Visit("sensor_noise_uV", &c.sensor_noise_uV, "white noise per electrode, RMS uV");
  a->Visit("blink_rate_per_min", &c.blink_rate_per_min, "eye blinks per minute");
  a->Visit("blink_uV", &c.blink_uV, "blink peak at Fpz, uV");
  a->Visit("blink_duration_s", &c.blink_duration_s, "blink duration, s");
  a->Visit("emg_burst_rate_per_min", &c.emg_burst_rate_per_min, "EMG bursts per minute");
  a->Visit("emg_uV", &c.emg_uV, "EMG RMS at T7/T8 during a burst, uV");
  a->Visit("emg_burst_duration_s", &c.emg_burst_duration_s, "EMG burst duration, s");
  a->Visit("line_noise_uV", &c.line_noise_uV, "line noise amplitude (peak), uV");
  a->Visit("line_hz", &c.line_hz, "line frequency, Hz");
  a->Visit("flat_channel", &c.flat_channel, "label of a channel that outputs 0, or empty");
  a->Visit("popping_channel", &c.popping_channel,
           "label of an electrode with random DC jumps, or empty");
  a->Visit("popping_rate_per_min", &c.popping_rate_per_min, "DC jumps per minute");
  a->Visit("popping_uV", &c.popping_uV, "size of a DC jump, uV");
  a->Visit("popping_decay_s", &c.popping_decay_s, "time constant of a jump's decay, s");
}

/// `source.synthetic.calibration`: the cued paradigm streamed first.
template <class Archive>
void Serialize(Archive* a, CueParadigmConfig& c) {
  a->Visit("sessions", &c.sessions, "sessions");
  a->Visit("trials_per_class", &c.trials_per_class, "trials per session of each of left and right");
  a->Visit("initial_rest_s", &c.initial_rest_s, "rest before the first cue of a session, s");
  a->Visit("cue_duration_s", &c.cue_duration_s, "imagery period of a trial, s");
  a->Visit("rest_duration_s", &c.rest_duration_s, "minimum rest after a trial, s");
  a->Visit("rest_jitter_s", &c.rest_jitter_s, "plus a uniform random rest in [0, jitter), s");
  a->Visit("inter_session_rest_s", &c.inter_session_rest_s, "pause between sessions, s");
  a->Visit("seed", &c.seed, "seed of the trial order and the rest jitter");
}

/// `source.user.profile_heights`: one target of the user's height profile.
template <class Archive>
void Serialize(Archive* a, HeightTarget& h) {
  a->Visit("after_s", &h.after_s, "from this long after the steered step is seen to start, s ...");
  a->Visit("height_m", &h.height_m, "... the user wants the way-point at this height, m");
}

}  // namespace mindstep::eeg

namespace mindstep::source {

/// Realtime: paced by the wall clock. Fast: as fast as the readers take it. Lockstep (the user
/// backend): the calibration fast, then the online EEG on the robot's simulated clock.
enum class Pace { RealTime, Fast, Lockstep };

inline const common::Choices<Pace> kPaces{
    {{"realtime", Pace::RealTime}, {"fast", Pace::Fast}, {"lockstep", Pace::Lockstep}}};

/// `source.user`: the simulated BMI user who watches the robot (backend "user"). The calibration
/// is `source.synthetic.calibration`'s cues (synthetic EEG) or the recorded subject's other runs.
struct UserSourceConfig {
  std::string eeg = "synthetic";        ///< synthetic (source.synthetic.subject) or recorded
  std::string profile = "average";      ///< good, average, poor (eeg::user_profile)
  std::uint64_t seed = 1;               ///< the user's reactions and lapses
  std::string goal = "height_profile";  ///< height_profile (Figure 6) or clear_obstacle (Figure 9)
  int plan_state = -1;  ///< the contact-adding transition the user steers; -1: every one
  /// height_profile: Figure 6's up, down, up after the default way-point (h = 0.10 m).
  std::vector<eeg::HeightTarget> profile_heights{
      {0.0, 0.10}, {6.0, 0.16}, {18.0, 0.08}, {30.0, 0.14}};
  double clear_rise_m = 0.06;      ///< clear_obstacle: "up" until the foot rose this much, m ...
  double max_push_s = 8.0;         ///< ... for at most this long, s
  bool hold_start_height = true;   ///< clear_obstacle: keep the sphere up (eeg::UserGoal)
  double visual_latency_s = 0.15;  ///< screen and perception delay, s
  double decision_period_s = 1.0 / 128;
  /// Lockstep: the EEG runs at most this far ahead of the newest controller status (robot time,
  /// s); it must exceed controller.status_period_s + one decoder step (1/128 s) + one tick, and
  /// be at most visual_latency_s (the user never needs a status that has not come).
  double lead_s = 0.05;
  double start_timeout_s = 600.0;      ///< lockstep: wait this long for the first status, s
  double status_timeout_s = 20.0;      ///< ... and then this long between statuses, s
  std::filesystem::path summary_file;  ///< what the user did and how the way-point followed
  /// recorded: a PhysioNet EEGMMIDB folder (S001/S001R04.edf ..., or S001R04.edf ...) ...
  std::filesystem::path recorded_folder;
  /// ... and the subject whose runs are the calibration and the online EEG (source/
  /// recorded_user_session.h).
  std::string recorded_subject;

  template <class Archive>
  void Serialize(Archive* a) {
    using common::Range;
    a->Visit(MINDSTEP_NVP(eeg), "synthetic or recorded");
    a->Visit(MINDSTEP_NVP(profile), "good, average or poor BCI performer");
    a->Visit(MINDSTEP_NVP(seed), "seed of the user's reactions and lapses");
    a->Visit(MINDSTEP_NVP(goal), "height_profile (Figure 6) or clear_obstacle (Figure 9)");
    a->Visit(MINDSTEP_NVP(plan_state), "plan state whose adding transition is steered; -1: all",
             Range::at_least(-1));
    a->Visit(MINDSTEP_NVP(profile_heights), "height_profile: [{after_s, height_m}, ...]");
    a->Visit(MINDSTEP_NVP(clear_rise_m), "clear_obstacle: imagine up until the foot rose this, m",
             Range::above_at_most(0, 1));
    a->Visit(MINDSTEP_NVP(max_push_s), "... for at most this long, s", Range::above(0));
    a->Visit(MINDSTEP_NVP(hold_start_height),
             "clear_obstacle: between pushes, imagine up when the sphere sinks below its height "
             "at the move's start by more than the profile's tolerance");
    a->Visit(MINDSTEP_NVP(visual_latency_s), "screen and perception delay, s", Range::at_least(0));
    a->Visit(MINDSTEP_NVP(decision_period_s), "the user reconsiders this often, s",
             Range::above_at_most(0, 1));
    a->Visit(MINDSTEP_NVP(lead_s), "lockstep: EEG ahead of the newest status, s",
             Range::above_at_most(0, 1));
    a->Visit(MINDSTEP_NVP(start_timeout_s), "lockstep: wait this long for the first status, s",
             Range::above(0));
    a->Visit(MINDSTEP_NVP(status_timeout_s), "... then this long between statuses, s",
             Range::above(0));
    a->Visit(MINDSTEP_NVP(summary_file), "user summary written at the end; empty: none");
    a->Visit(MINDSTEP_NVP(recorded_folder), "recorded: EEGMMIDB folder", common::InputPath{});
    a->Visit(MINDSTEP_NVP(recorded_subject), "recorded: EEGMMIDB subject, e.g. S001");
  }
};

/// `source.file`: replay of a recording.
template <class Archive>
void Serialize(Archive* a, FileBackendConfig& f) {
  a->Visit("path", &f.path, "EDF/BDF/GDF recording (the file backend needs it)",
           common::InputPath{});
  a->Visit("loop", &f.loop, "start again at the end");
  a->Visit("class_labels", &f.class_labels, "annotation text -> rest, left or right");
}

/// The synthetic stream's schedule as written: calibration, then the intent script, then rest.
struct SyntheticSchedule {
  std::optional<eeg::CueParadigmConfig> calibration;  ///< absent: no calibration
  bool realtime_after_calibration = false;            ///< pace fast: real time after it
  std::string script;                                 ///< intent script text
  std::filesystem::path script_file;                  ///< or the script in a file
  double duration_s = 0.0;                            ///< 0: end of the schedule, or endless
};

struct SourceConfig {
  std::string stream_id = "eeg";
  std::string backend = "synthetic";  ///< "synthetic", "file" or "user"
  double chunk_duration_s =
      1.0 / 128;               ///< chunk k holds samples [floor(k*d*fs), floor((k+1)*d*fs))
  Pace pace = Pace::RealTime;  ///< real time, or as fast as the readers take it
  /// With pace fast: switch to real time from this stream time on (e.g. a calibration replayed
  /// fast, then online control in real time); negative: never.
  double realtime_from_s = -1.0;
  int wait_for_readers = 0;      ///< chunk readers to wait for before streaming
  double wait_timeout_s = 30.0;  ///< give up waiting for readers after this long
  bool exit_at_end = true;       ///< exit when a finite source ends (else idle until stopped)

  // synthetic backend
  eeg::SyntheticEegConfig subject;
  SyntheticSchedule synthetic;          ///< as written; schedule and duration_s are made from it
  std::vector<IntentSegment> schedule;  ///< calibration cues then script segments
  std::optional<double> duration_s;     ///< end of the synthetic stream (nullopt: endless)

  // file backend
  FileBackendConfig file;

  // user backend
  UserSourceConfig user;
  std::vector<IntentSegment> calibration_cues;  ///< made from synthetic.calibration
  double calibration_s = 0.0;                   ///< the cues and the rest after them

  template <class Archive>
  void Serialize(Archive* a) {
    using common::Range;
    a->Visit(MINDSTEP_NVP(stream_id), "name of the EEG stream");
    a->Visit(MINDSTEP_NVP(backend), "synthetic, file, or user (the simulated BMI user)");
    a->Visit(MINDSTEP_NVP(chunk_duration_s), "chunk length, s", Range::above_at_most(0, 1));
    a->Visit(MINDSTEP_NVP(pace), "real time, or as fast as the readers take it", kPaces);
    a->Visit(MINDSTEP_NVP(realtime_from_s),
             "pace fast: real time from this stream time on, s; negative: never");
    a->Visit(MINDSTEP_NVP(wait_for_readers), "chunk readers to wait for before streaming",
             Range::at_least(0));
    a->Visit(MINDSTEP_NVP(wait_timeout_s), "give up waiting for readers after this long, s");
    a->Visit(MINDSTEP_NVP(exit_at_end), "exit when a finite source ends (else idle until stopped)");
    a->Section("synthetic", "synthetic backend", [&](auto* s) {
      s->Visit("subject", &subject, "the synthetic subject");
      s->Visit("calibration", &synthetic.calibration, "cued calibration streamed first");
      s->Visit("realtime_after_calibration", &synthetic.realtime_after_calibration,
               "pace fast: real time after the calibration");
      s->Visit("script", &synthetic.script, "intent script after the calibration (or script_file)");
      s->Visit("script_file", &synthetic.script_file, "intent script file (or script)",
               common::InputPath{});
      s->Visit("duration_s", &synthetic.duration_s,
               "end of the stream, s; 0: end of the schedule, or endless",
               Range::at_least(0).expect(">= 0 (0: end of the schedule, or endless)"));
    });
    a->Visit(MINDSTEP_NVP(file), "file backend");
    a->Visit(MINDSTEP_NVP(user), "user backend: the simulated BMI user");
  }
};

/// Reads section "source" (and calls finish() on it). Relative paths are resolved against the
/// configuration file's folder. Throws common::ConfigError naming the key.
SourceConfig read_source_config(common::ConfigNode& root);

/// Reads a synthetic subject mapping (keys = SyntheticEegConfig fields).
eeg::SyntheticEegConfig read_subject(common::ConfigNode node);

/// Every key of the `source:` section with its default and doc string (for --help).
std::string source_config_keys();

/// The effective `source:` section as YAML, `{source: {...}}`.
YAML::Node dump_source_config(const SourceConfig& config);

/// The simulated user's goal from `source.user`.
eeg::UserGoal make_user_goal(const UserSourceConfig& u);

/// The backend the configuration asks for (synthetic or file; the user backend is a session).
std::unique_ptr<EegBackend> make_backend(const SourceConfig& config);

}  // namespace mindstep::source
