// Issue #4 §7: the controller stands 30 s under frontal and lateral pushes without falling.
// In-process closed loop (controller tick + plant step at 1 kHz) on flat ground with the one-state
// standing plan; the plant applies the pushes (plant/external_push.h) on the waist, the root link,
// at its origin, each a constant force for 0.1 s. What is checked, against the plant's own state
// (not the controller's estimate): no fall (base height in a band, base tilt bounded), the soles
// stay where they were placed (no slide, no lift), the QP never fails, and after each push the CoM
// comes back over its pre-push position within a stated time.
//
// The impulses are ~70 % of the largest the controller survives in each direction, found by the
// bisection DISABLED_LargestSurvivableImpulse (run it with --gtest_also_run_disabled_tests
// --gtest_filter='*Largest*'; it prints every probe). "Survives" (see survives()): no fall, no QP
// failure, no sole sliding 2 cm, CoM back within 3 s. Measured (0.1-s pushes on the waist, Release,
// the controller as this test was written): forward 15.5 N·s (first failure 16 N·s: a fall; the
// forward boundary is ragged: 16.25 and 17 N·s survive, 18 N·s slides 5 cm, 19 N·s falls),
// backward 21.5 N·s (22 N·s: a sole slides 2.7 cm; 32 N·s falls), left and right 34 N·s
// (34.5 N·s: a sole slides 2.4 cm; 48 N·s falls). The forward falls start with the soles creeping
// inwards and yawing until the feet links (LLEG_LINK5 / RLEG_LINK5) overlap in the controller's
// self-collision model; the QP then runs with its dampers relaxed, the contact forces chatter and
// the torques saturate.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "closed_loop.h"

namespace mindstep::controller::test {
namespace {

constexpr double kPushDuration = 0.1;  // s
// "Back over the support": the horizontal CoM within this distance of where it was before the
// push and slower than kSettledSpeed.
constexpr double kSettledDistance = 0.003;  // m
constexpr double kSettledSpeed = 0.01;      // m/s
constexpr const char* kSoles[2] = {"LeftSole", "RightSole"};

struct PushResponse {
  std::string name;
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();  // N·s
  double start = 0.0;                                 // s
  Eigen::Vector2d com_before = Eigen::Vector2d::Zero();
  double peak_com_speed = 0.0;  // horizontal, m/s
  double max_excursion = 0.0;   // horizontal CoM distance from com_before, m
  double recovery_time = -1.0;  // s after the push ends; -1: not recovered
  // Sole slip caused by this push: horizontal displacement of either sole from where it was
  // just before the push, the largest over the 5 s after it, and what remains at the end of them.
  double max_sole_slide = 0.0;       // m
  double residual_sole_slide = 0.0;  // m
  double max_tilt = 0.0;             // rad, base z axis to vertical, in the same 5 s
  Eigen::Vector3d soles_before[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
};

// Runs the loop, watching the robot. All quantities from the plant's state.
class PushRun {
 public:
  explicit PushRun(std::vector<PushResponse> pushes)
      : loop_("flat_ground", "flat_stand.yaml"), responses_(std::move(pushes)) {
    loop_.controller.check_initial_state(loop_.sim.state().robot);
    std::vector<plant::ExternalPush> schedule;
    for (const PushResponse& r : responses_) {
      plant::ExternalPush p;
      p.link = "WAIST";
      p.start_s = r.start;
      p.duration_s = kPushDuration;
      p.force_n = r.impulse / kPushDuration;
      schedule.push_back(p);
    }
    loop_.sim.set_pushes(schedule);
    base_height0_ = loop_.sim.state().robot.base_position.z();
    for (int i = 0; i < 2; ++i)
      soles0_[i] = surface_pose(loop_.sim, loop_.robot, kSoles[i]).translation();
    com_prev_ = loop_.sim.robot().center_of_mass();
  }

  // Steps until simulated time t_end or a fall; returns false on a fall.
  bool run_until(double t_end) {
    const double h = loop_.sim.config().time_step;
    while (loop_.sim.state().time < t_end - 0.5 * h) {
      loop_.step();
      const double t = loop_.sim.state().time;
      const Eigen::Vector3d com = loop_.sim.robot().center_of_mass();
      const Eigen::Vector2d v = (com - com_prev_).head<2>() / h;
      com_prev_ = com;
      const double base_z = loop_.sim.state().robot.base_position.z();
      max_base_height_error_ = std::max(max_base_height_error_, std::abs(base_z - base_height0_));
      const Eigen::Vector3d up =
          loop_.sim.state().robot.base_orientation * Eigen::Vector3d::UnitZ();
      const double tilt = std::acos(std::clamp(up.z(), -1.0, 1.0));
      Eigen::Vector3d soles[2];
      double slide = 0.0;
      for (int i = 0; i < 2; ++i) {
        soles[i] = surface_pose(loop_.sim, loop_.robot, kSoles[i]).translation();
        slide = std::max(slide, (soles[i] - soles0_[i]).head<2>().norm());
        max_sole_lift_ = std::max(max_sole_lift_, soles[i].z() - soles0_[i].z());
      }
      max_sole_slide_ = std::max(max_sole_slide_, slide);
      final_sole_slide_ = slide;
      for (PushResponse& r : responses_) {
        const double end = r.start + kPushDuration;
        if (t <= r.start) {
          r.com_before = com.head<2>();  // the last tick before the push
          for (int i = 0; i < 2; ++i) r.soles_before[i] = soles[i];
          continue;
        }
        if (t < r.start + 5.0) {
          double d = 0.0;
          for (int i = 0; i < 2; ++i)
            d = std::max(d, (soles[i] - r.soles_before[i]).head<2>().norm());
          r.max_sole_slide = std::max(r.max_sole_slide, d);
          r.residual_sole_slide = d;
          r.max_tilt = std::max(r.max_tilt, tilt);
        }
        if (r.recovery_time >= 0.0) continue;
        const double d = (com.head<2>() - r.com_before).norm();
        r.peak_com_speed = std::max(r.peak_com_speed, v.norm());
        r.max_excursion = std::max(r.max_excursion, d);
        if (t > end && d < kSettledDistance && v.norm() < kSettledSpeed) r.recovery_time = t - end;
      }
      if (std::abs(base_z - base_height0_) > 0.15 || loop_.max_tilt > 0.6 || com.z() < 0.6) {
        fell_ = true;
        fall_time_ = t;
        return false;
      }
    }
    return true;
  }

  ClosedLoop& loop() { return loop_; }
  const ClosedLoop& loop() const { return loop_; }
  const std::vector<PushResponse>& responses() const { return responses_; }
  bool fell() const { return fell_; }
  double fall_time() const { return fall_time_; }
  double max_base_height_error() const { return max_base_height_error_; }
  double max_sole_slide() const { return max_sole_slide_; }
  double max_sole_lift() const { return max_sole_lift_; }
  double final_sole_slide() const { return final_sole_slide_; }

 private:
  ClosedLoop loop_;
  std::vector<PushResponse> responses_;
  double base_height0_ = 0.0;
  Eigen::Vector3d soles0_[2];
  Eigen::Vector3d com_prev_;
  double max_base_height_error_ = 0.0, max_sole_slide_ = 0.0, max_sole_lift_ = 0.0;
  double final_sole_slide_ = 0.0;
  bool fell_ = false;
  double fall_time_ = -1.0;
};

PushResponse make_push(const std::string& name, const Eigen::Vector3d& impulse, double start) {
  PushResponse r;
  r.name = name;
  r.impulse = impulse;
  r.start = start;
  return r;
}

void print(const PushRun& run) {
  for (const PushResponse& r : run.responses()) {
    std::printf(
        "push %-9s %5.1f N·s at %4.1f s: peak CoM speed %.3f m/s, CoM excursion %.4f m, "
        "recovered in %.2f s, sole slip %.4f m (%.4f m left), base tilt %.3f rad\n",
        r.name.c_str(), r.impulse.norm(), r.start, r.peak_com_speed, r.max_excursion,
        r.recovery_time, r.max_sole_slide, r.residual_sole_slide, r.max_tilt);
  }
  std::printf(
      "base height error max %.4f m, base tilt max %.4f rad, sole slide max %.5f m "
      "(%.5f m at the end), sole lift max %.5f m, QP failures %d, max QP iterations %d%s\n",
      run.max_base_height_error(), run.loop().max_tilt, run.max_sole_slide(),
      run.final_sole_slide(), run.max_sole_lift(), run.loop().failures, run.loop().max_iterations,
      run.fell() ? ", FELL" : "");
}

// A single push in `direction` of size `impulse` at t = 2 s; survived when the robot does not fall,
// the QP never fails, no sole slides 2 cm and the CoM is back within 3 s. `why`: what failed.
bool survives(const Eigen::Vector3d& direction, double impulse, PushResponse* out,
              std::string* why) {
  PushRun run({make_push("probe", direction * impulse, 2.0)});
  const bool standing = run.run_until(2.0 + kPushDuration + 3.0);
  const PushResponse& r = run.responses().front();
  *out = r;
  *why = !standing                      ? "fell at " + std::to_string(run.fall_time()) + " s"
         : run.loop().failures > 0      ? std::to_string(run.loop().failures) + " QP failures"
         : run.max_sole_slide() >= 0.02 ? "a sole slid"
         : r.recovery_time < 0.0        ? "CoM not back within 3 s"
                                        : "";
  return why->empty();
}

// The impulses of the acceptance test, N·s: ~70 % of the limits found by the bisection below
// (forward 15.5, backward 21.5, left 34, right 34 N·s; see the file comment).
constexpr double kForward = 11.0, kBackward = 15.0, kLeft = 24.0, kRight = 24.0;

TEST(PushStandingTest, StandsThirtySecondsUnderFrontalAndLateralPushes) {
  PushRun run({make_push("forward", {kForward, 0, 0}, 5.0),
               make_push("backward", {-kBackward, 0, 0}, 10.0),
               make_push("left", {0, kLeft, 0}, 15.0), make_push("right", {0, -kRight, 0}, 20.0)});
  const bool standing = run.run_until(30.0);
  print(run);
  ASSERT_TRUE(standing) << "fell at t = " << run.fall_time() << " s";
  ClosedLoop& loop = run.loop();
  EXPECT_EQ(loop.failures, 0);
  EXPECT_NEAR(loop.sim.state().time, 30.0, 1e-9);
  // Standing: the base within 3 cm of its height (the knees do not buckle), tilted < 0.25 rad
  // (measured up to 0.17 rad: the waist is pushed, the torso pitches / rolls with it).
  EXPECT_LT(run.max_base_height_error(), 0.03);
  EXPECT_LT(loop.max_tilt, 0.25);
  // The soles stay put. The compliant contact lets a loaded sole move elastically by f_t / k_t
  // (~1-2 mm at these loads), and the larger pushes make the soles creep on the floor: measured
  // per push 1.5 mm (forward 11 N·s), 10 mm (backward 15 N·s), 8-10 mm (lateral 24 N·s), of which
  // 0.3 / 8 / 6-7 mm remain, and 14 mm accumulated over the four. Bounds: 15 mm per push, 20 mm
  // in all; no heel or toe lifts more than 1 cm (measured 5 mm).
  EXPECT_LT(run.max_sole_slide(), 0.02);
  EXPECT_LT(run.max_sole_lift(), 0.01);
  const double mass = loop.sim.robot().total_mass();
  for (const PushResponse& r : run.responses()) {
    // The push was applied and moved the robot: peak CoM speed at least half of the free
    // body's impulse / mass (the controller pushes back on the floor during the push).
    EXPECT_GT(r.peak_com_speed, 0.5 * r.impulse.norm() / mass) << r.name;
    EXPECT_LT(r.max_sole_slide, 0.015) << r.name;
    // Back within 3 mm of the pre-push CoM and below 1 cm/s within 1.5 s (measured 0.7-0.8 s).
    EXPECT_GE(r.recovery_time, 0.0) << r.name << " did not come back";
    EXPECT_LT(r.recovery_time, 1.5) << r.name;
  }
  // At the end the CoM is over the support: inside the rectangle spanned by the two soles
  // (0.23 x 0.14 m each), 2 cm in from its edges.
  const Eigen::Vector3d com = loop.sim.robot().center_of_mass();
  const Eigen::Vector3d l = surface_pose(loop.sim, loop.robot, "LeftSole").translation();
  const Eigen::Vector3d r = surface_pose(loop.sim, loop.robot, "RightSole").translation();
  EXPECT_GT(com.x(), std::max(l.x(), r.x()) - 0.115 + 0.02);
  EXPECT_LT(com.x(), std::min(l.x(), r.x()) + 0.115 - 0.02);
  EXPECT_GT(com.y(), r.y() - 0.07 + 0.02);
  EXPECT_LT(com.y(), l.y() + 0.07 - 0.02);
}

// Bisection of the largest survivable impulse per direction (0.5 N·s resolution). Slow (~1 min):
// disabled, run by hand when the controller changes, and the constants above updated.
TEST(PushStandingTest, DISABLED_LargestSurvivableImpulse) {
  const std::pair<const char*, Eigen::Vector3d> directions[] = {
      {"forward", {1, 0, 0}}, {"backward", {-1, 0, 0}}, {"left", {0, 1, 0}}, {"right", {0, -1, 0}}};
  for (const auto& [name, dir] : directions) {
    double lo = 0.0, hi = 64.0;
    while (hi - lo > 0.5) {
      const double mid = 0.5 * (lo + hi);
      PushResponse r;
      std::string why;
      const bool ok = survives(dir, mid, &r, &why);
      std::printf(
          "  %s %.2f N·s: %s%s (peak CoM speed %.3f m/s, excursion %.4f m, recovery %.2f s, "
          "sole slide %.4f m, tilt %.3f rad)\n",
          name, mid, ok ? "survived" : "failed: ", why.c_str(), r.peak_com_speed, r.max_excursion,
          r.recovery_time, r.max_sole_slide, r.max_tilt);
      std::fflush(stdout);
      (ok ? lo : hi) = mid;
    }
    std::printf("largest survivable %s impulse: %.2f N·s (failed at %.2f)\n", name, lo, hi);
  }
}

}  // namespace
}  // namespace mindstep::controller::test
