// The simulated BMI user's Figure 9 goal (ClearObstacle), step by step at 128 Hz on hand-made
// views: a stall is answered with "up" after a reaction time until the foot has risen
// clear_rise_m; between pushes, a sphere that sinks below its starting height by more than the
// tolerance is pushed back up (hold_start_height), and a user who sees nothing wrong rests.
// Lapses and fatigue are off so that only the rules under test act.
#include "eeg/bmi_user.h"

#include <gtest/gtest.h>

#include <functional>

namespace mindstep::eeg {
namespace {

constexpr double kDt = 1.0 / 128.0;

UserProfile steady_profile() {
  UserProfile p = user_profile("average");
  p.lapse_rate_per_min = 0.0;
  p.fatigue_per_min = 0.0;
  return p;
}

UserGoal clear_goal(bool hold) {
  UserGoal g;
  g.kind = GoalKind::ClearObstacle;
  g.hold_start_height = hold;
  return g;
}

UserView moving_view(double t, double height, double foot_z, bool stalled) {
  UserView v;
  v.time = t;
  v.moving = true;
  v.plan_state = 2;
  v.waypoint_height = height;
  v.stalled = stalled;
  v.link_position = Eigen::Vector3d(0.2, 0.1, foot_z);
  return v;
}

// Steps the user from t0 to t1 with views from `view(t)`; returns the first time it imagines
// `wanted`, or -1.
double first_time(BmiUser& user, double t0, double t1, Intent wanted,
                  const std::function<UserView(double)>& view) {
  for (double t = t0; t < t1; t += kDt) {
    if (user.step(t, view(t)) == wanted) return t;
  }
  return -1.0;
}

TEST(BmiUserClearObstacle, AStallIsAnsweredWithUpUntilTheFootHasRisen) {
  BmiUser user(clear_goal(false), steady_profile(), 3);
  // Two seconds of an unstalled move at a steady sphere: rest.
  EXPECT_LT(first_time(user, 0.0, 2.0, Intent::Left,
                       [](double t) { return moving_view(t, 0.10, 0.05, false); }),
            0.0);
  // Stalled from t = 2 s: "up" after a reaction time (0.25 s at least, 0.45 s on average).
  const double up = first_time(user, 2.0, 4.0, Intent::Left,
                               [](double t) { return moving_view(t, 0.10, 0.05, true); });
  ASSERT_GT(up, 2.0 + 0.25 - 1e-9);
  EXPECT_LT(up, 2.0 + 0.8);
  EXPECT_EQ(user.counters().pushes, 1);
  // The foot rises 1 cm/s from t = 4 s: rest once it is 6 cm above where the push began.
  const double rest = first_time(user, 4.0, 14.0, Intent::Rest, [](double t) {
    return moving_view(t, 0.16, 0.05 + 0.01 * (t - 4.0), false);
  });
  ASSERT_GT(rest, 0.0);
  EXPECT_GT(rest, 4.0 + 6.0);        // not before the 6 cm
  EXPECT_LT(rest, 4.0 + 6.0 + 0.8);  // letting go is quicker than starting
}

TEST(BmiUserClearObstacle, ASinkingSphereIsPushedBackToItsStartingHeight) {
  for (const bool hold : {true, false}) {
    SCOPED_TRACE(hold ? "hold_start_height" : "stalls only");
    BmiUser user(clear_goal(hold), steady_profile(), 5);
    // The move starts with the sphere at 0.10 m; it stays there for 2 s: rest.
    EXPECT_LT(first_time(user, 0.0, 2.0, Intent::Left,
                         [](double t) { return moving_view(t, 0.10, 0.05, false); }),
              0.0);
    // The decoder's errors sink it by 0.5 cm/s from t = 2 s: 1.2 cm (the tolerance) is reached
    // at t = 4.4 s as seen, earlier with the 2-s anticipation of the seen speed (1 cm lower).
    const auto sinking = [](double t) {
      return moving_view(t, 0.10 - 0.005 * (t - 2.0), 0.05, false);
    };
    const double up = first_time(user, 2.0, 8.0, Intent::Left, sinking);
    if (!hold) {
      EXPECT_LT(up, 0.0) << "without the hold only a stall makes the user act";
      continue;
    }
    ASSERT_GT(up, 0.0);
    EXPECT_GT(up, 2.0 + 0.25);
    EXPECT_LT(up, 4.4 + 0.8);
    EXPECT_EQ(user.counters().pushes, 0);  // not a push: nothing stalled
    // Back at 0.098 m, standing still (within half the tolerance): rest again.
    const double rest = first_time(user, 8.0, 10.0, Intent::Rest,
                                   [](double t) { return moving_view(t, 0.098, 0.05, false); });
    EXPECT_GT(rest, 0.0);
    // Above the starting height the user never pushes down: a higher sphere only helps.
    EXPECT_LT(first_time(user, 10.0, 14.0, Intent::Right,
                         [](double t) { return moving_view(t, 0.20, 0.05, false); }),
              0.0);
  }
}

}  // namespace
}  // namespace mindstep::eeg
