#include "eeg/bmi_user.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "eeg/number_text.h"

namespace mindstep::eeg {
namespace {

[[noreturn]] void bad(const std::string& where, const std::string& field, double value,
                      const char* expected) {
  throw std::invalid_argument(where + "." + field + " = " + number_text(value) + ": expected " +
                              expected);
}

void check_non_negative(const std::string& where, const char* field, double v) {
  if (!(v >= 0.0 && std::isfinite(v))) bad(where, field, v, "a finite value >= 0");
}

}  // namespace

void UserProfile::validate() const {
  const std::string w = "user profile '" + name + "'";
  check_non_negative(w, "reaction_time_s", reaction_time_s);
  check_non_negative(w, "reaction_sd_s", reaction_sd_s);
  check_non_negative(w, "min_reaction_s", min_reaction_s);
  check_non_negative(w, "switch_time_s", switch_time_s);
  check_non_negative(w, "lapse_rate_per_min", lapse_rate_per_min);
  check_non_negative(w, "lapse_duration_s", lapse_duration_s);
  check_non_negative(w, "fatigue_per_min", fatigue_per_min);
  check_non_negative(w, "anticipation_s", anticipation_s);
  if (!(min_strength >= 0.0 && min_strength <= 1.0))
    bad(w, "min_strength", min_strength, "a fraction in [0, 1]");
  if (!(erd_depth >= 0.0 && erd_depth <= 1.0))
    bad(w, "erd_depth", erd_depth, "a fraction in [0, 1]");
  if (!(tolerance_m > 0.0 && tolerance_m < 1.0))
    bad(w, "tolerance_m", tolerance_m, "a distance in (0, 1) m");
}

UserProfile user_profile(const std::string& name) {
  UserProfile p;
  p.name = name;
  if (name == "good") {
    p.reaction_time_s = 0.35;
    p.reaction_sd_s = 0.05;
    p.switch_time_s = 0.4;
    p.lapse_rate_per_min = 0.3;
    p.lapse_duration_s = 1.0;
    p.fatigue_per_min = 0.01;
    p.min_strength = 0.7;
    p.erd_depth = 0.6;
    p.anticipation_s = 2.5;
  } else if (name == "average") {
    // the defaults
  } else if (name == "poor") {
    p.reaction_time_s = 0.6;
    p.reaction_sd_s = 0.12;
    p.switch_time_s = 0.8;
    p.lapse_rate_per_min = 3.0;
    p.lapse_duration_s = 2.0;
    p.fatigue_per_min = 0.04;
    p.min_strength = 0.4;
    p.erd_depth = 0.3;
    p.anticipation_s = 1.2;
  } else {
    throw std::invalid_argument("user profile '" + name +
                                "': unknown; expected good, average or poor");
  }
  return p;
}

void UserGoal::validate() const {
  double last = -1.0;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const auto& h = profile[i];
    const std::string w = "user goal: profile[" + std::to_string(i) + "]";
    if (!(h.after_s >= 0.0 && std::isfinite(h.after_s)))
      bad(w, "after_s", h.after_s, "a finite time >= 0 s");
    if (!(h.after_s > last)) bad(w, "after_s", h.after_s, "times in increasing order");
    if (!std::isfinite(h.height_m)) bad(w, "height_m", h.height_m, "a finite height, m");
    last = h.after_s;
  }
  if (kind == GoalKind::HeightProfile && profile.empty())
    throw std::invalid_argument("user goal: a height profile needs at least one target");
  if (!(clear_rise_m > 0.0 && clear_rise_m < 1.0))
    bad("user goal", "clear_rise_m", clear_rise_m, "a rise in (0, 1) m");
  if (!(max_push_s > 0.0 && std::isfinite(max_push_s)))
    bad("user goal", "max_push_s", max_push_s, "a finite time > 0 s");
}

BmiUser::BmiUser(UserGoal goal, UserProfile profile, std::uint64_t seed)
    : goal_(std::move(goal)), profile_(std::move(profile)), rng_(seed) {
  goal_.validate();
  profile_.validate();
}

Intent BmiUser::step(double t, const UserView& seen) {
  const double dt = last_t_ < 0.0 ? 0.0 : std::max(0.0, t - last_t_);
  last_t_ = t;
  if (intent_ == Intent::Left) counters_.up_s += dt;
  if (intent_ == Intent::Right) counters_.down_s += dt;
  strength_ =
      std::max(profile_.min_strength, 1.0 - profile_.fatigue_per_min * std::max(0.0, t) / 60.0);
  update_lapse(t, dt);
  if (lapse_until_ > t) {
    // Blind and idle: no imagery, nothing planned; after the lapse the user looks again.
    if (intent_ != Intent::Rest) ++counters_.intent_changes;
    intent_ = Intent::Rest;
    pending_at_ = -1.0;
    return intent_;
  }
  schedule(t, want(t, seen));
  if (pending_at_ >= 0.0 && t >= pending_at_) {
    if (pending_ != intent_) ++counters_.intent_changes;
    // From one imagery straight to the other, the user rests switch_time_s in between.
    if (intent_ != Intent::Rest && pending_ != Intent::Rest && pending_ != intent_) {
      intent_ = Intent::Rest;
      pending_at_ = t + profile_.switch_time_s;
    } else {
      intent_ = pending_;
      pending_at_ = -1.0;
    }
  }
  return intent_;
}

void BmiUser::update_lapse(double t, double dt) {
  if (lapse_until_ > t || profile_.lapse_rate_per_min <= 0.0) return;
  // One draw per step keeps the random sequence tied to the step count, not to what is seen.
  const double p = profile_.lapse_rate_per_min / 60.0 * dt;
  if (rng_.uniform() < p) {
    const double u = std::max(rng_.uniform(), 1e-12);
    lapse_until_ = t + profile_.lapse_duration_s * -std::log(u);
    ++counters_.lapses;
  }
}

// A new reason to act is answered after a reaction time; a reason that goes away before the
// user acts on it is dropped.
void BmiUser::schedule(double t, Intent wanted) {
  if (wanted == intent_) {
    pending_at_ = -1.0;
    return;
  }
  if (pending_at_ >= 0.0 && pending_ == wanted) return;
  const double r = std::max(profile_.min_reaction_s,
                            profile_.reaction_time_s + profile_.reaction_sd_s * rng_.gaussian());
  // Stopping is quicker than starting: letting go of an imagery needs no new motor plan.
  pending_ = wanted;
  pending_at_ = t + (wanted == Intent::Rest ? 0.5 * r : r);
}

Intent BmiUser::want(double t, const UserView& seen) {
  const bool steered = seen.time >= 0.0 && seen.moving && !seen.done &&
                       (goal_.plan_state < 0 || seen.plan_state == goal_.plan_state);
  // The sphere's speed as seen, for anticipation: from consecutive views, smoothed over ~0.3 s.
  if (seen.time > last_view_time_) {
    if (last_view_time_ >= 0.0 && steered) {
      const double v = (seen.waypoint_height - last_view_height_) / (seen.time - last_view_time_);
      const double a = std::min(1.0, (seen.time - last_view_time_) / 0.3);
      seen_speed_ += a * (v - seen_speed_);
    }
    last_view_time_ = seen.time;
    last_view_height_ = seen.waypoint_height;
  }
  if (!steered) {
    if (seen.plan_state != phase_state_) phase_start_ = -1.0;
    wanted_ = std::numeric_limits<double>::quiet_NaN();
    push_start_ = -1.0;
    was_stalled_ = false;
    return Intent::Rest;
  }
  if (phase_start_ < 0.0 || seen.plan_state != phase_state_) {
    phase_start_ = t;
    phase_state_ = seen.plan_state;
    start_height_ = seen.waypoint_height;
  }
  return goal_.kind == GoalKind::HeightProfile ? want_height(t, seen) : want_clear(t, seen);
}

Intent BmiUser::want_height(double t, const UserView& seen) {
  const double rel = t - phase_start_;
  wanted_ = std::numeric_limits<double>::quiet_NaN();
  for (const auto& h : goal_.profile) {
    if (rel >= h.after_s) wanted_ = h.height_m;
  }
  if (std::isnan(wanted_) || seen.touching_down) return Intent::Rest;
  // The user judges where the sphere will come to rest, not where it is: the loop lags (the
  // decoder keeps deciding for a second or two after the imagery stops), so a user who has
  // watched it for a while lets go early — where the sphere, at the speed it is seen moving,
  // would be after anticipation_s.
  const double predicted = wanted_ - (seen.waypoint_height + seen_speed_ * profile_.anticipation_s);
  const double tol = profile_.tolerance_m;
  // Once imagining, go on until within half the tolerance (no chatter at the band's edge).
  const bool up = intent_ == Intent::Left || (pending_at_ >= 0.0 && pending_ == Intent::Left);
  const bool down = intent_ == Intent::Right || (pending_at_ >= 0.0 && pending_ == Intent::Right);
  if (predicted > (up ? 0.5 * tol : tol)) return Intent::Left;
  if (predicted < -(down ? 0.5 * tol : tol)) return Intent::Right;
  return Intent::Rest;
}

Intent BmiUser::want_clear(double t, const UserView& seen) {
  wanted_ = std::numeric_limits<double>::quiet_NaN();
  if (seen.touching_down) {
    push_start_ = -1.0;
    was_stalled_ = false;
    return Intent::Rest;
  }
  if (seen.stalled && !was_stalled_ && push_start_ < 0.0) {
    push_start_ = t;
    push_from_z_ = seen.link_position.z();
    ++counters_.pushes;
  }
  was_stalled_ = seen.stalled;
  if (push_start_ >= 0.0) {
    const bool risen = seen.link_position.z() - push_from_z_ >= goal_.clear_rise_m;
    if (!risen && t - push_start_ < goal_.max_push_s) return Intent::Left;
    push_start_ = -1.0;
  }
  if (!goal_.hold_start_height) return Intent::Rest;
  // As want_height's band, upwards only, with the same anticipation.
  const double below =
      start_height_ - (seen.waypoint_height + seen_speed_ * profile_.anticipation_s);
  const bool up = intent_ == Intent::Left || (pending_at_ >= 0.0 && pending_ == Intent::Left);
  return below > (up ? 0.5 : 1.0) * profile_.tolerance_m ? Intent::Left : Intent::Rest;
}

}  // namespace mindstep::eeg
