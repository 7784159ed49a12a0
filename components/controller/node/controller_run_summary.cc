#include "controller/node/controller_run_summary.h"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "dynamics/simbody_robot.h"

namespace mindstep::controller {

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, i == 0 ? 0 : i - 1)];
}

FinalPose final_pose(const robot::RobotModel& model, const dynamics::FloatingBaseState& state,
                     bool measured) {
  FinalPose pose;
  if (!measured || !state.joint_positions.allFinite()) return pose;
  dynamics::SimbodyRobot probe(model);
  probe.set_state(state);
  pose.com = probe.center_of_mass();
  for (const robot::ContactSurface& s : model.surfaces) {
    pose.surfaces.push_back(s.name);
    pose.surface_positions.push_back(
        (probe.link_pose(probe.link_index(s.frame)) * s.pose).translation());
  }
  return pose;
}

void write_run_summary(const std::filesystem::path& file, const RunSummary& s,
                       const WholeBodyControllerOutput& out, const FinalPose& pose,
                       const std::string& config_line) {
  FILE* f = std::fopen(file.c_str(), "w");
  if (f == nullptr) throw std::runtime_error(file.string() + ": cannot write the run summary");
  std::fprintf(f, "outcome: %s\ndone_time: %.6f\nend_time: %.6f\nplan_state: %d\n",
               s.outcome.c_str(), s.done_time, s.end_time, out.fsm.target_state);
  std::fprintf(f, "ticks: %llu\nfailures: %llu\nrelaxed: %llu\nbad_states: %llu\n",
               (unsigned long long)s.ticks, (unsigned long long)s.failures,
               (unsigned long long)s.relaxed, (unsigned long long)s.bad_states);
  std::fprintf(f, "commands_applied: %llu\ncommands_clipped: %llu\nwaypoint_height: %.6f\n",
               (unsigned long long)s.commands.applied, (unsigned long long)s.commands.clipped,
               out.fsm.waypoint_height);
  std::fprintf(f, "commands_up: %llu\ncommands_down: %llu\ndecoder_outputs: %llu\n",
               (unsigned long long)s.commands.up, (unsigned long long)s.commands.down,
               (unsigned long long)s.decoder_outputs);
  const auto& l = s.command_latency_us;
  std::fprintf(f, "command_latency_count: %zu\ncommand_latency_median_us: %.1f\n", l.size(),
               percentile(l, 0.5));
  std::fprintf(f, "command_latency_p99_us: %.1f\ncommand_latency_max_us: %.1f\n",
               percentile(l, 0.99), percentile(l, 1.0));
  std::fprintf(f, "tick_mean_us: %.3f\ntick_max_us: %.3f\nqp_iterations_max: %d\n",
               s.tick_mean_us(), s.tick_max_us, s.qp_iterations_max);
  std::fprintf(f, "com: [%.9g, %.9g, %.9g]\n", pose.com.x(), pose.com.y(), pose.com.z());
  for (std::size_t i = 0; i < pose.surfaces.size(); ++i) {
    const Eigen::Vector3d& p = pose.surface_positions[i];
    std::fprintf(f, "surface_%s: [%.9g, %.9g, %.9g]\n", pose.surfaces[i].c_str(), p.x(), p.y(),
                 p.z());
  }
  std::fprintf(f, "transitions:%s\n", s.transitions.empty() ? " []" : "");
  for (const std::string& t : s.transitions) std::fprintf(f, "  - \"%s\"\n", t.c_str());
  if (!s.plan_report.empty()) std::fprintf(f, "plan_report: \"%s\"\n", s.plan_report.c_str());
  if (!s.stall_report.empty()) std::fprintf(f, "stall: \"%s\"\n", s.stall_report.c_str());
  if (!s.fall_report.empty()) std::fprintf(f, "fall: \"%s\"\n", s.fall_report.c_str());
  std::fprintf(f, "%s\n", config_line.c_str());
  std::fclose(f);
}

std::string run_summary_line(const RunSummary& s, const std::string& plan_id, int target_state,
                             std::size_t plan_states, const FinalPose& pose) {
  return fmt::format(
      "summary: {} — plan '{}' state {}/{}, {} at t = {:.3f} s; {} ticks ({} failed, {} without "
      "dampers), tick mean {:.0f} us max {:.0f} us, QP iterations max {}; states received {} "
      "(dropped {}), decoder outputs {}, commands applied {} (clipped {}); CoM [{:.3f}, {:.3f}, "
      "{:.3f}] m",
      s.outcome, plan_id, target_state, plan_states - 1, s.done_time >= 0 ? "done" : "ended",
      s.done_time >= 0 ? s.done_time : s.end_time, s.ticks, s.failures, s.relaxed, s.tick_mean_us(),
      s.tick_max_us, s.qp_iterations_max, s.states_received, s.states_dropped, s.decoder_outputs,
      s.commands.applied, s.commands.clipped, pose.com.x(), pose.com.y(), pose.com.z());
}

}  // namespace mindstep::controller
