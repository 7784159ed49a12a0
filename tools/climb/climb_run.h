#pragma once
// One climb of a contact plan in closed loop, judged as a user would judge it: the robot got to
// the plan's last state and stands there with every final contact established, or it fell, the
// simulation diverged, or it ran out of time (and where it was then). A scripted user answers
// each stall of a foot heading for its way-point with "up" commands at the decoder's 128 Hz, as
// the paper's user does in Figure 9.

#include <string>
#include <vector>

#include "climb/closed_loop.h"
#include "climb/realtime_disturbance.h"

namespace mindstep::climb {

struct ClimbOptions {
  /// Simulated time limit, s.
  double time_limit = 60.0;
  /// Standing time after Done before the final contacts are judged, s.
  double hold_time = 1.0;
  /// "Up" commands the scripted user sends after each stall in "to way-point" (0: none).
  int ups_per_stall = 32;
  /// Final contact tolerances: sole origin within this of its placement along the surface
  /// normal (m) and along the surface (m), its normal within tilt (rad) of the surface's, and a
  /// normal force above min_force (N).
  double normal_tolerance = 0.02;
  double surface_tolerance = 0.05;
  double tilt_tolerance = 0.1;
  double min_force = 5.0;
  RealTimeDisturbanceConfig disturbance;
  /// Print a line per FSM event (transition, stall, threshold crossing) to stdout.
  bool trace = false;
  /// Period of the trace's contact lines, s.
  double trace_period = 1.0;
  std::string trace_label;  ///< printed first on each trace line (scene and seed)
};

enum class ClimbOutcome {
  Climbed,        ///< Done, standing, every final contact established
  BadFinalState,  ///< Done, but a final contact is off its placement, unloaded or the CoM fell
  Fell,           ///< CoM dropped or the base tipped over before Done
  Diverged,       ///< the plant's state became non-finite
  TimedOut,       ///< time_limit reached before Done
};
const char* to_string(ClimbOutcome outcome);

struct ClimbResult {
  ClimbOutcome outcome = ClimbOutcome::TimedOut;
  double time = 0.0;  ///< s, simulated, when the outcome was decided
  int target_state = 0;
  std::string phase;  ///< FSM phase then
  bool stalled = false;
  int stalls = 0;
  int commands = 0;  ///< "up" commands applied
  int missed = 0;    ///< plant steps without an answer (disturbance)
  int failures = 0;  ///< controller ticks that were not kOk
  int relaxed = 0;   ///< controller ticks solved without the collision dampers (infeasible)
  double max_tilt = 0.0;
  double max_penetration = 0.0;
  std::string detail;  ///< what was wrong, for anything but Climbed
};

/// Runs `loop` to an outcome.
ClimbResult run_climb(ClosedLoop& loop, const ClimbOptions& options = {});

/// Empty when every contact of the plan's last state is established at the plant's current state
/// (placement, flatness, load per ClimbOptions); else what is wrong, naming the surface.
std::string final_contact_problems(const ClosedLoop& loop, const ClimbOptions& options);

}  // namespace mindstep::climb
