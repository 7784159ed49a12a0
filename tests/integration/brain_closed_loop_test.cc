// The brain in the loop, in one process and lockstep (tools/brain: the simulated user's EEG,
// calibrated and decoded by the online decoder, steers the controller, which drives the plant;
// the same clock rules as deploy/brain_stair.yaml over DDS). Deterministic, so these hold on a
// loaded machine. `mindstep-brain --seeds 10` runs the seed sets the README reports.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "brain/brain_run.h"
#include "support/shared_data.h"

namespace mindstep::brain {
namespace {

std::filesystem::path models() { return test::source_dir() / "models"; }

std::string describe(const BrainRunResult& r) {
  std::string s = std::string(climb::to_string(r.outcome)) + " at t = " + std::to_string(r.time) +
                  " s " + r.detail + "; up " + std::to_string(r.commands_up) + ", down " +
                  std::to_string(r.commands_down) + ", stalls " + std::to_string(r.stalls);
  for (const auto& g : r.user.segments) {
    s += "; wanted " + std::to_string(g.wanted_m) + " reached " + std::to_string(g.final_m);
  }
  return s;
}

// Figure 6: the way-point follows the user's up, down, up; the operator's next step ends the
// brain-controlled phase and the climb completes.
TEST(BrainClosedLoop, TheWayPointFollowsTheUsersHeightsAndTheStairIsClimbed) {
  const BrainRunResult r = run_brain(figure6_config(models(), 1));
  EXPECT_EQ(r.outcome, climb::ClimbOutcome::Climbed) << describe(r);
  EXPECT_GT(r.calibration_auc, 0.9) << "the synthetic average user is easy to decode";
  ASSERT_EQ(r.user.segments.size(), 4u) << describe(r);
  for (const auto& g : r.user.segments) {
    // Each part of the profile ends within 2.5 cm (five 5-mm commands) of what the user wanted,
    // and stays within that on average over its second half.
    EXPECT_NEAR(g.final_m, g.wanted_m, 0.025) << describe(r);
    EXPECT_LT(g.mean_abs_error_m, 0.025) << describe(r);
  }
  // Up, down and up again: both kinds of command reached the way-point, and the highest it went
  // is the profile's 0.16 m give or take the overshoot.
  EXPECT_GE(r.commands_up, 20) << describe(r);
  EXPECT_GE(r.commands_down, 10) << describe(r);
  EXPECT_NEAR(r.max_waypoint_height, 0.17, 0.03) << describe(r);
}

// Figure 9 without the user's "up": the user watches another step (plan state 99 never comes)
// and rests, so only the decoder's own errors reach the way-point — about 1.4 commands/s of
// either sign on rest (a left-against-right classifier has no rest class; README). They may
// carry the first foot over the kerb by chance; they do not finish the climb: a foot stalls.
TEST(BrainClosedLoop, WithoutTheUsersUpTheClimbStallsAtTheKerb) {
  BrainRunConfig c = figure9_config(models(), 1);
  c.goal.plan_state = 99;
  c.time_limit = 30.0;
  const BrainRunResult r = run_brain(c);
  EXPECT_EQ(r.outcome, climb::ClimbOutcome::TimedOut) << describe(r);
  EXPECT_GE(r.stalls, 1) << describe(r);
  EXPECT_EQ(r.user.user.pushes, 0);
  EXPECT_EQ(r.user.up_s, 0.0) << "a resting user imagined something";
}

// Figure 9 with the brain: each stall is answered by the user's "up" imagery, decoded, and the
// foot clears the kerb (the README reports seeds 1-10).
TEST(BrainClosedLoop, TheUsersUpClearsTheKerb) {
  for (int seed : {1, 2}) {
    const BrainRunResult r = run_brain(figure9_config(models(), seed));
    EXPECT_EQ(r.outcome, climb::ClimbOutcome::Climbed) << "seed " << seed << ": " << describe(r);
    EXPECT_GE(r.user.user.pushes, 1) << "seed " << seed;
    EXPECT_GT(r.commands_up, r.commands_down) << "seed " << seed << ": " << describe(r);
  }
}

// The same seeds, the same run, to the last bit of the plant's state.
TEST(BrainClosedLoop, TheSameSeedRepeatsBitForBit) {
  BrainRunConfig c = figure9_config(models(), 3);
  c.time_limit = 8.0;
  const BrainRunResult a = run_brain(c);
  const BrainRunResult b = run_brain(c);
  ASSERT_EQ(a.final_state.size(), b.final_state.size());
  for (std::size_t i = 0; i < a.final_state.size(); ++i) {
    EXPECT_EQ(a.final_state[i], b.final_state[i]) << "coordinate " << i;
  }
  EXPECT_EQ(a.commands_up, b.commands_up);
  EXPECT_GT(a.commands_up, 0) << "8 s: the first stall (3.5 s) has been answered";
  // Another user seed is another run.
  c.user_seed = 4;
  c.subject.seed = 1004;
  const BrainRunResult other = run_brain(c);
  EXPECT_NE(other.final_state, a.final_state);
}

}  // namespace
}  // namespace mindstep::brain
