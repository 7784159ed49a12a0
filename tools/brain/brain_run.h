#pragma once
// One brain-in-the-loop run in one process (issue 20): the simulated BMI user's EEG, calibrated
// and decoded by the online decoder, steers the whole-body controller, which drives the Simbody
// plant — the deployment of deploy/brain_stair.yaml without DDS, on the same clock rules: the
// EEG runs at most lead_s ahead of the newest controller status, the user sees a status
// visual_latency_s after its robot time, and every command acts at its EEG time. Deterministic
// (seeded); the harness of the brain closed-loop tests and of mindstep-brain. The user's EEG is
// the synthetic subject's, or a real eegmmidb subject's recorded trials (RealEegUser; 160 Hz,
// which the decoder resamples to its 128-Hz steps).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "climb/climb_run.h"
#include "decoder/hysteresis.h"
#include "eeg/bmi_user.h"
#include "eeg/cue_paradigm.h"
#include "eeg/synthetic_eeg.h"
#include "plan/contact_plan.h"
#include "source/brain_session.h"

namespace mindstep::brain {

/// The real-EEG user: a PhysioNet eegmmidb subject's runs in place of the synthetic subject
/// (source/recorded_user_session.h). The decoder is trained on the calibration runs R04/R08
/// with R03/R07/R11 as train-only trials; online the user's intents pick trials of R12.
struct RealEegUser {
  std::filesystem::path folder;  ///< the eegmmidb folder
  std::string subject;           ///< "S001"
};

struct BrainRunConfig {
  std::filesystem::path models_dir;
  std::string scene = "stair";
  plans::ContactPlan plan;
  controller::WholeBodyControllerConfig controller;
  eeg::SyntheticEegConfig subject;  ///< erd_depth is taken from the user profile
  eeg::CueParadigmConfig calibration;
  /// Set: the real-EEG user instead of `subject` and `calibration` (their fields unused).
  std::optional<RealEegUser> real_eeg;
  eeg::UserGoal goal;
  eeg::UserProfile profile;
  std::uint64_t user_seed = 1;
  source::BrainSessionConfig session;
  double lead_s = 0.05;                            ///< EEG ahead of the newest status, s
  double status_period_s = 0.01;                   ///< controller status (what the user sees), s
  std::string decoder_method = "selected-online";  ///< decoder::train_trial_decoder
  bool centre_on_rest = true;                      ///< decoder::TrialTrainerConfig::centre_on_rest
  double covariance_window = 128.0;                ///< N of eq. 6 online, 128-Hz steps
  decoder::HysteresisConfig hysteresis;
  double time_limit = 90.0;  ///< simulated, s
  /// A calibration whose CV AUC is below this is not used to steer (the result says not steered),
  /// as a BMI session stops after a failed calibration; 0: always steer.
  double min_calibration_auc = 0.0;
  climb::ClimbOptions judge;  ///< hold time and final-contact tolerances
  /// Print, every trace_period_s, what the user imagines and wants, the decoder's p and the
  /// way-point height (0: no trace).
  double trace_period_s = 0.0;
};

struct BrainRunResult {
  climb::ClimbOutcome outcome = climb::ClimbOutcome::TimedOut;
  double time = 0.0;  ///< simulated, when the outcome was decided
  std::string detail;
  std::string decoder;  ///< what the calibration chose
  double calibration_auc = 0.0;
  bool steered = true;  ///< false: calibration below min_calibration_auc, no climb was run
  int commands_up = 0, commands_down = 0;
  int stalls = 0;
  double max_waypoint_height = 0.0;
  source::BrainSessionReport user;
  std::vector<double> final_state;  ///< q and u of the plant at the end (repeatability)
};

BrainRunResult run_brain(const BrainRunConfig& config);

/// The two experiments with the shipped user and decoder settings (average user, one calibration
/// session of 20 trials per class at 512 Hz, the node's command rate), user seed `seed` (the
/// subject's and the calibration's seeds follow it):
/// Figure 6 — the stair plan, the user steers the way-point of plan state 2 up, down, up
/// (0.10, 0.16, 0.08, 0.14 m at 0, 6, 18, 30 s), the operator's next step after 40 s;
BrainRunConfig figure6_config(const std::filesystem::path& models_dir, int seed);
/// Figure 9 — stair_kerb's one-step plan, the user imagines "up" when the foot stalls.
BrainRunConfig figure9_config(const std::filesystem::path& models_dir, int seed);

}  // namespace mindstep::brain
