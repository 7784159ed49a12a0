#pragma once
// The simulated BMI user of a brain-in-the-loop run (paper §5-6): watches the robot on the
// simulator's screen — the way-point sphere, the moving foot, whether it is stuck — and imagines
// left-arm ("up") or right-arm ("down") movements to put the way-point where it wants it, resting
// otherwise. Its intention follows from what it sees, not from a time script, with human limits:
// a visual latency (the caller shows it views at least that old), a reaction time per decision,
// the time to switch from one imagery to the other, attention lapses and fatigue. Seeded and
// deterministic: the same views at the same times give the same intents. DDS-free.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "eeg/intent.h"
#include "eeg/random.h"

namespace mindstep::eeg {

/// What the user sees of the robot at one moment (one controller status).
struct UserView {
  double time = -1.0;            ///< robot time of the view, s (< 0: nothing seen yet)
  bool moving = false;           ///< a contact link is moving ("Move contact link")
  bool touching_down = false;    ///< ... and going down onto its goal (past the threshold)
  bool stalled = false;          ///< the moving link is stuck
  bool done = false;             ///< the plan is done
  int plan_state = -1;           ///< target state of the current transition
  double waypoint_height = 0.0;  ///< the sphere's height along v, m
  Eigen::Vector3d link_position = Eigen::Vector3d::Zero();  ///< moving link, world, m
};

/// How well a person drives a motor-imagery BMI. The three shipped profiles (good, average,
/// poor) bracket what BCI studies report: reaction times of 0.3-0.6 s, a few lapses per minute
/// for poor performers, ERD that weakens over a session.
struct UserProfile {
  std::string name = "average";
  double reaction_time_s = 0.45;  ///< mean time from seeing a reason to act to imagining, s
  double reaction_sd_s = 0.08;    ///< its spread (normal, truncated at min_reaction_s)
  double min_reaction_s = 0.25;
  double switch_time_s = 0.5;       ///< rest between one imagery and the opposite one, s
  double lapse_rate_per_min = 1.0;  ///< attention lapses (Poisson): the user rests, blind
  double lapse_duration_s = 1.5;    ///< mean lapse length (exponential), s
  double fatigue_per_min = 0.02;    ///< imagery strength lost per minute of session
  double min_strength = 0.5;        ///< fatigue floor, fraction of the calibrated strength
  /// ERD depth of this user's synthetic EEG (eeg::SyntheticEegConfig::erd_depth): how strongly
  /// imagery desynchronizes the sensorimotor rhythms, i.e. how decodable the user is.
  double erd_depth = 0.5;
  /// The user acts when the sphere is this far from where it is wanted, m, ...
  double tolerance_m = 0.012;
  /// ... and stops imagining once the sphere, moving at the speed it is seen moving, would
  /// arrive within this long (a user learns the loop's lag and lets go early), s.
  double anticipation_s = 2.0;

  /// Throws std::invalid_argument naming the field, its value and what was expected.
  void validate() const;
};

/// "good", "average", "poor"; throws std::invalid_argument listing them for another name.
UserProfile user_profile(const std::string& name);

/// What the user tries to do.
enum class GoalKind {
  /// Figure 6: hold the way-point at a wanted height profile during the steered transition.
  HeightProfile,
  /// Figure 9: when the foot is stuck, imagine "up" until it clears, then rest.
  ClearObstacle,
};

/// From `after_s` after the steered transition is seen to start, the user wants the way-point at
/// `height_m` (along v, m).
struct HeightTarget {
  double after_s = 0.0;
  double height_m = 0.0;
};

struct UserGoal {
  GoalKind kind = GoalKind::HeightProfile;
  /// Plan state whose contact-adding transition the user steers; -1: every one.
  int plan_state = -1;
  /// HeightProfile: sorted by after_s; before the first target the user rests.
  std::vector<HeightTarget> profile;
  /// ClearObstacle: after a stall, "up" until the link rose this much (m) or starts touching
  /// down, for at most max_push_s; a new stall starts a new push.
  double clear_rise_m = 0.06;
  double max_push_s = 8.0;
  /// ClearObstacle, between pushes: the user does not let the sphere sink below the height it
  /// had when the move began (the planner's way-point) by more than the profile's tolerance —
  /// a sphere sinking to the floor in front of the kerb is against the goal — and imagines "up"
  /// until it is back within half the tolerance. Only the decoder's errors sink it: a user who
  /// rests sends nothing. false: push after stalls only.
  bool hold_start_height = true;

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

class BmiUser {
 public:
  BmiUser(UserGoal goal, UserProfile profile, std::uint64_t seed);

  /// One decision at robot time t (called at a fixed rate, e.g. every 1/128 s, t increasing)
  /// from the newest view the user has seen (its time is at least the visual latency before t).
  /// Returns what the user imagines from t on.
  Intent step(double t, const UserView& seen);

  /// Strength of the imagery at the last step (1 fresh; fatigue lowers it).
  double imagery_strength() const { return strength_; }
  /// Height the user wants now, m; NaN outside the steered transition or for ClearObstacle.
  double wanted_height() const { return wanted_; }
  Intent intent() const { return intent_; }
  bool in_lapse() const { return lapse_until_ > last_t_; }

  struct Counters {
    double up_s = 0.0, down_s = 0.0;  ///< time spent imagining each
    int lapses = 0;
    int intent_changes = 0;
    int pushes = 0;  ///< ClearObstacle: stalls answered
  };
  const Counters& counters() const { return counters_; }
  const UserGoal& goal() const { return goal_; }
  const UserProfile& profile() const { return profile_; }

 private:
  Intent want(double t, const UserView& seen);
  Intent want_height(double t, const UserView& seen);
  Intent want_clear(double t, const UserView& seen);
  void schedule(double t, Intent wanted);
  void update_lapse(double t, double dt);

  UserGoal goal_;
  UserProfile profile_;
  Random rng_;
  Intent intent_ = Intent::Rest;
  Intent pending_ = Intent::Rest;  // what the user is about to imagine ...
  double pending_at_ = -1.0;       // ... from this time (< 0: nothing pending)
  double lapse_until_ = -1.0;
  double last_t_ = -1.0;
  double strength_ = 1.0;
  double wanted_ = std::numeric_limits<double>::quiet_NaN();
  // The steered transition as seen: its start (user time), the last view's height and time,
  // and the sphere's seen speed (smoothed).
  double phase_start_ = -1.0;
  int phase_state_ = -1;
  double last_view_time_ = -1.0, last_view_height_ = 0.0, seen_speed_ = 0.0;
  // ClearObstacle: the push in progress.
  double push_start_ = -1.0, push_from_z_ = 0.0;
  bool was_stalled_ = false;
  double start_height_ = 0.0;  // the sphere's height as first seen in the steered move
  Counters counters_;
};

}  // namespace mindstep::eeg
