#pragma once
// What a controller run reports when it ends: the outcome, counters and timings gathered tick by
// tick, and the final measured pose. Written as `key: value` lines (controller.summary_file) that
// the tests and batch scripts read, and logged as one summary line.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "controller/whole_body_controller.h"
#include "dynamics/floating_base_state.h"
#include "robot/robot_model.h"

namespace mindstep::controller {

/// Decoder commands applied to the way-point; the status message reports them too.
struct CommandCounts {
  int last = 0;  ///< the last applied c_t
  std::uint64_t applied = 0, clipped = 0, up = 0, down = 0;
  /// The last applied command's decoder output: EEG time, publication of the EEG chunk that
  /// produced it (wall clock, ns; 0 unknown) and P(k = +1).
  std::int64_t last_source_time_ns = 0, last_eeg_publish_ns = 0;
  double last_p_plus = 0.5;
  /// The newest decoder output seen (the user's feedback bar) and its DecoderStatus (-1: none).
  double decoder_p_plus = 0.5;
  int decoder_status = -1;
};

struct RunSummary {
  std::string outcome;  ///< done | stalled | not done | stopped | state lost | fell
  double done_time = -1.0;
  double end_time = 0.0;
  std::uint64_t ticks = 0, failures = 0, relaxed = 0, bad_states = 0;
  CommandCounts commands;
  double tick_sum_us = 0.0, tick_max_us = 0.0;
  int qp_iterations_max = 0;
  std::string stall_report;
  /// How the robot fell (BalanceReport, in words); empty while it has not.
  std::string fall_report;
  /// Stream counters, copied from the node's inbox at the end.
  std::uint64_t states_received = 0, states_dropped = 0, decoder_outputs = 0;
  /// Per applied command: from the publication of the EEG chunk that produced it to the
  /// publication of the torque that answers the way-point change, us (wall clock; meaningful in
  /// real time, where nothing waits).
  std::vector<double> command_latency_us;
  /// Every FSM transition, in words ("t = 3.210 s: Move contact link to way-point (plan state 2)").
  std::vector<std::string> transitions;
  /// The planner's report when the plan came from the planner process (its search and time).
  std::string plan_report;

  double tick_mean_us() const { return ticks > 0 ? tick_sum_us / static_cast<double>(ticks) : 0.0; }
};

/// The robot's final pose by the controller's own kinematics of the last state it measured.
struct FinalPose {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  std::vector<std::string> surfaces;
  std::vector<Eigen::Vector3d> surface_positions;
};

/// The q-quantile (nearest rank, q in [0, 1]) of `values`; 0 for none.
double percentile(std::vector<double> values, double q);

/// Zero CoM and no surfaces when no finite state was measured.
FinalPose final_pose(const robot::RobotModel& model, const dynamics::FloatingBaseState& state,
                     bool measured);

/// Writes the summary file; throws std::runtime_error naming the file when it cannot be written.
void write_run_summary(const std::filesystem::path& file, const RunSummary& s,
                       const WholeBodyControllerOutput& out, const FinalPose& pose,
                       const std::string& config_line);

/// The one line logged at the end of every run.
std::string run_summary_line(const RunSummary& s, const std::string& plan_id, int target_state,
                             std::size_t plan_states, const FinalPose& pose);

}  // namespace mindstep::controller
