#include "climb/climb_run.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

namespace mindstep::climb {

namespace {

// A CoM this far below the lowest CoM of the plan, or a base tipped this far, is a fall: the
// plan's postures never crouch that low, and no posture tips the pelvis by 1 rad.
constexpr double kFallDrop = 0.25;  // m
constexpr double kFallTilt = 1.0;   // rad

double lowest_plan_com(const plans::ContactPlan& plan) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const plans::PlanState& s : plan.states) lowest = std::min(lowest, s.com.z());
  return lowest;
}

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char text[200];
  std::snprintf(text, sizeof text, format, a, b, c);
  return text;
}

// Why the robot counts as fallen now, or "".
std::string fall_reason(const ClosedLoop& loop, double lowest_com) {
  const double com_z = loop.sim.robot().center_of_mass().z();
  if (com_z < lowest_com - kFallDrop) {
    return fmt("CoM at %.3f m, %.3f m below the plan's lowest", com_z, lowest_com - com_z);
  }
  const Eigen::Vector3d up = loop.sim.state().robot.base_orientation * Eigen::Vector3d::UnitZ();
  const double tilt = std::acos(std::clamp(up.z(), -1.0, 1.0));
  if (tilt > kFallTilt) return fmt("base tilted %.2f rad", tilt);
  return "";
}

// Where the moving link is, for a run that did not finish.
std::string moving_detail(const ClosedLoop& loop) {
  const controller::FsmOutput& f = loop.out.fsm;
  if (f.moving_surface < 0) return fmt("com error %.3f m", f.com_error);
  const auto m = static_cast<std::size_t>(f.moving_surface);
  const Eigen::Vector3d p =
      surface_pose(loop.sim, loop.robot, loop.robot.surfaces[m].name).translation();
  const Eigen::Vector3d d = p - f.moving_goal_position;
  return loop.robot.surfaces[m].name +
         fmt(" (%.3f, %.3f, %.3f) m from its goal", d.x(), d.y(), d.z()) +
         fmt(", normal force %.1f N", loop.sim.state().contacts[m].force.z());
}

std::string contact_load(const plant::SurfaceContactState& c) {
  // Centre of pressure relative to the surface origin (world axes; ground contacts).
  const double fz = std::max(1e-6, c.force.z());
  return fmt(" %.0f N (tangential %.0f N", c.force.z(), c.force.head<2>().norm()) +
         fmt(", yaw %.1f N m, cop (%.3f, %.3f))", c.torque.z(), -c.torque.y() / fz,
             c.torque.x() / fz);
}

// `last_unestablished`: the run's previous FsmOutput::unestablished_surface (one line per change).
void trace_events(const ClosedLoop& loop, const std::string& label, double period,
                  int& last_unestablished) {
  const controller::FsmOutput& f = loop.out.fsm;
  const double t = loop.sim.state().time;
  const auto name = [&loop](int s) {
    return loop.robot.surfaces[static_cast<std::size_t>(s)].name;
  };
  if (f.contact_added >= 0 || f.contact_removed >= 0) {
    const int s = f.contact_added >= 0 ? f.contact_added : f.contact_removed;
    const Eigen::Vector3d p = surface_pose(loop.sim, loop.robot, name(s)).translation();
    std::printf("%s t = %.3f: %s %s at (%.3f, %.3f, %.3f); now state %d, %s\n", label.c_str(), t,
                f.contact_added >= 0 ? "added" : "removed", name(s).c_str(), p.x(), p.y(), p.z(),
                f.target_state, controller::fsm_phase_name(f.phase));
  }
  if (f.threshold_crossed) std::printf("%s t = %.3f: threshold crossed\n", label.c_str(), t);
  if (f.stall_detected) {
    std::printf("%s t = %.3f: stalled %.3f m from its target (%s)\n", label.c_str(), t,
                f.stall_distance, controller::fsm_phase_name(f.phase));
  }
  // Every period: how far each active contact is from its planned placement (slip), the CoM
  // against its target and the base's tilt.
  const auto every =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::lround(period * 1000.0)));
  if (loop.sim.state().step % every == 0) {
    std::string line;
    for (const controller::ActiveContact& c : f.active_contacts) {
      const Eigen::Vector3d p =
          surface_pose(loop.sim, loop.robot, name(c.robot_surface)).translation();
      const Eigen::Vector3d d = p - c.pose.translation();
      line += "  " + name(c.robot_surface) + fmt(" off (%.3f, %.3f, %.3f)", d.x(), d.y(), d.z()) +
              contact_load(loop.sim.state().contacts[static_cast<std::size_t>(c.robot_surface)]);
    }
    const Eigen::Vector3d com = loop.sim.robot().center_of_mass() - f.com_target;
    const Eigen::Vector3d up = loop.sim.state().robot.base_orientation * Eigen::Vector3d::UnitZ();
    line += fmt("  CoM-target (%.3f, %.3f, %.3f)", com.x(), com.y(), com.z()) +
            fmt(" tilt %.3f", std::acos(std::clamp(up.z(), -1.0, 1.0)));
    if (f.moving_surface >= 0) {
      line += "  " + name(f.moving_surface) + fmt(" to target %.3f m", f.moving_distance) +
              contact_load(loop.sim.state().contacts[static_cast<std::size_t>(f.moving_surface)]);
    }
    const controller::WholeBodyQpOutput& qp = loop.out.qp;
    line += fmt("  scene %.3f m", qp.min_scene_distance) + " (" +
            (qp.scene_closest_link ? *qp.scene_closest_link : "") + "/" +
            (qp.scene_closest_body ? *qp.scene_closest_body : "") + ")" +
            fmt("  relaxed %.0f, softened %.0f", loop.relaxed, loop.softened) +
            fmt("  |tau| %.1f N m, QP normal force %.0f N", qp.torque.norm(),
                qp.num_contacts > 0 ? qp.contacts[0].force.z() : 0.0);
    std::printf("%s t = %.3f:%s\n", label.c_str(), t, line.c_str());
  }
  if (f.unestablished_surface != last_unestablished && f.unestablished_surface >= 0) {
    std::printf("%s t = %.3f: not done: %s not established\n", label.c_str(), t,
                name(f.unestablished_surface).c_str());
  }
  last_unestablished = f.unestablished_surface;
}

void record_state(const ClosedLoop& loop, ClimbResult& r) {
  r.time = loop.sim.state().time;
  r.target_state = loop.out.fsm.target_state;
  r.phase = controller::fsm_phase_name(loop.out.fsm.phase);
  r.stalled = loop.out.fsm.stalled;
  r.failures = loop.failures;
  r.relaxed = loop.relaxed;
  r.max_tilt = loop.max_tilt;
  r.max_penetration = loop.max_penetration;
}

}  // namespace

const char* to_string(ClimbOutcome outcome) {
  switch (outcome) {
    case ClimbOutcome::Climbed:
      return "climbed";
    case ClimbOutcome::BadFinalState:
      return "done, final state wrong";
    case ClimbOutcome::Fell:
      return "fell";
    case ClimbOutcome::Diverged:
      return "diverged";
    case ClimbOutcome::TimedOut:
      return "timed out";
  }
  return "?";
}

std::string final_contact_problems(const ClosedLoop& loop, const ClimbOptions& options) {
  std::string problems;
  const plans::PlanState& last = loop.plan.states.back();
  for (const plans::ContactPlacement& c : last.contacts) {
    const Eigen::Isometry3d goal = plans::placement_pose(loop.scene, c);
    const Eigen::Isometry3d pose = surface_pose(loop.sim, loop.robot, c.robot_surface);
    // A robot surface's z axis is its outward normal: into the scene surface it rests on.
    const Eigen::Vector3d normal = -goal.linear().col(2);
    const Eigen::Vector3d offset = pose.translation() - goal.translation();
    const double along_normal = std::abs(offset.dot(normal));
    const double along_surface = (offset - offset.dot(normal) * normal).norm();
    const double tilt =
        std::acos(std::clamp(pose.linear().col(2).dot(goal.linear().col(2)), -1.0, 1.0));
    double force = 0.0;
    for (const plant::SurfaceContactState& s : loop.sim.state().contacts) {
      // The environment pushes the surface back along the scene surface's normal.
      if (s.name == c.robot_surface) force = s.force.dot(normal);
    }
    std::string wrong;
    if (along_normal > options.normal_tolerance)
      wrong += fmt(" %.3f m off its surface", along_normal);
    if (along_surface > options.surface_tolerance) {
      wrong += fmt(" %.3f m from its placement along the surface", along_surface);
    }
    if (tilt > options.tilt_tolerance) wrong += fmt(" tilted %.3f rad", tilt);
    if (force < options.min_force) wrong += fmt(" carrying %.1f N", force);
    if (!wrong.empty()) {
      problems +=
          (problems.empty() ? "" : "; ") + c.robot_surface + " on " + c.scene_surface + ":" + wrong;
    }
  }
  return problems;
}

ClimbResult run_climb(ClosedLoop& loop, const ClimbOptions& options) {
  ClimbResult r;
  RealTimeDisturbance disturbance(options.disturbance);
  const double lowest_com = lowest_plan_com(loop.plan);
  int last_unestablished = -1;  // for the trace
  int budget = 0;               // "up" commands the scripted user means to send so far
  double done_time = -1.0;
  for (long k = 0;; ++k) {
    const double t = loop.sim.state().time;
    const bool to_waypoint = loop.out.fsm.phase == controller::FsmPhase::MoveToWaypoint;
    // 128 Hz: one command every 8 ticks of the 1-kHz loop.
    const int command = to_waypoint && k % 8 == 0 && r.commands < budget ? +1 : 0;
    const bool answered = disturbance.answers();
    const plant::StepStatus status = answered ? loop.step(command) : loop.hold();
    if (answered && loop.out.fsm.command == controller::CommandResult::Applied) ++r.commands;
    if (answered && loop.out.fsm.stall_detected) {
      ++r.stalls;
      if (loop.out.fsm.phase == controller::FsmPhase::MoveToWaypoint) {
        budget = r.commands + options.ups_per_stall;
      }
    }
    record_state(loop, r);
    r.missed = disturbance.missed();
    if (options.trace && answered)
      trace_events(loop, options.trace_label, options.trace_period, last_unestablished);
    if (status == plant::StepStatus::Diverged) {
      r.outcome = ClimbOutcome::Diverged;
      r.detail = "the plant's state became non-finite";
      return r;
    }
    if (const std::string fall = fall_reason(loop, lowest_com); !fall.empty()) {
      r.outcome = ClimbOutcome::Fell;
      r.detail = fall;
      if (loop.out.balance.lost()) {
        r.detail +=
            "; the controller reported: " + controller::describe(loop.out.balance, loop.robot);
      }
      return r;
    }
    if (loop.out.fsm.phase == controller::FsmPhase::Done && done_time < 0.0) done_time = t;
    if (done_time >= 0.0 && t >= done_time + options.hold_time) {
      r.detail = final_contact_problems(loop, options);
      r.outcome = r.detail.empty() ? ClimbOutcome::Climbed : ClimbOutcome::BadFinalState;
      r.time = done_time;
      return r;
    }
    if (done_time < 0.0 && t >= options.time_limit) {
      r.outcome = ClimbOutcome::TimedOut;
      r.detail = moving_detail(loop);
      return r;
    }
  }
}

}  // namespace mindstep::climb
