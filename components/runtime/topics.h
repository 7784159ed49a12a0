#pragma once
// The topics of a mindstep deployment (DESIGN.md, "Topics"), each with the QoS profiles its
// writers and readers are created from. QoS lives in deploy/qos/*.xml; nothing here sets QoS.

#include <array>
#include <string_view>

namespace mindstep::runtime {

struct TopicSpec {
  std::string_view key;             // short name used in configuration and logs
  std::string_view name;            // DDS topic name
  std::string_view writer_profile;  // data_writer profile in the QoS XML
  std::string_view reader_profile;  // data_reader profile in the QoS XML
};

namespace topics {
inline constexpr TopicSpec kEegInfo{"eeg_info", "mindstep/eeg/info", "eeg_info.writer",
                                    "eeg_info.reader"};
inline constexpr TopicSpec kEegChunk{"eeg_chunk", "mindstep/eeg/chunks", "eeg_chunk.writer",
                                     "eeg_chunk.reader"};
inline constexpr TopicSpec kMarker{"marker", "mindstep/eeg/markers", "marker.writer",
                                   "marker.reader"};
inline constexpr TopicSpec kDecoderOutput{"decoder_output", "mindstep/decoder/output",
                                          "decoder_output.writer", "decoder_output.reader"};
// Stream-clock variant (decoder.clock stream, controller command_clock eeg): the decoder decodes a
// backlog as fast as it can (the chunks queued while it trained), so a keep-last-8 history would
// overwrite outputs before a busy reader took them. Reliable with a 64-s history on both sides.
// Matches the other variant's readers and writers (same deadline and lease).
inline constexpr TopicSpec kDecoderOutputStream{"decoder_output", "mindstep/decoder/output",
                                                "decoder_output.stream.writer",
                                                "decoder_output.stream.reader"};
inline constexpr TopicSpec kPlanRequest{"plan_request", "mindstep/planner/request",
                                        "plan_request.writer", "plan_request.reader"};
inline constexpr TopicSpec kContactPlan{"contact_plan", "mindstep/planner/plan",
                                        "contact_plan.writer", "contact_plan.reader"};
// Robot state and torques have two QoS variants: best-effort keep-last-1 in real-time mode (a late
// sample is worthless, the next one is 1 ms away) and reliable in lockstep mode (each step waits
// for its answer, so none may be lost).
inline constexpr TopicSpec kRobotState{"robot_state", "mindstep/robot/state",
                                       "robot_state.realtime.writer",
                                       "robot_state.realtime.reader"};
inline constexpr TopicSpec kRobotStateLockstep{"robot_state", "mindstep/robot/state",
                                               "robot_state.lockstep.writer",
                                               "robot_state.lockstep.reader"};
inline constexpr TopicSpec kJointTorques{"joint_torques", "mindstep/robot/torques",
                                         "joint_torques.realtime.writer",
                                         "joint_torques.realtime.reader"};
inline constexpr TopicSpec kJointTorquesLockstep{"joint_torques", "mindstep/robot/torques",
                                                 "joint_torques.lockstep.writer",
                                                 "joint_torques.lockstep.reader"};
inline constexpr TopicSpec kControllerStatus{"controller_status", "mindstep/controller/status",
                                             "controller_status.writer",
                                             "controller_status.reader"};
// Lockstep variant: reliable, for the simulated user who watches the robot and clocks its EEG
// by it (a lost status would change what the user sees, and the run would not repeat).
inline constexpr TopicSpec kControllerStatusLockstep{
    "controller_status", "mindstep/controller/status", "controller_status.lockstep.writer",
    "controller_status.lockstep.reader"};
inline constexpr TopicSpec kHeartbeat{"heartbeat", "mindstep/health/heartbeat", "heartbeat.writer",
                                      "heartbeat.reader"};
inline constexpr TopicSpec kOperatorCommand{"operator_command", "mindstep/operator/command",
                                            "operator_command.writer", "operator_command.reader"};

inline constexpr std::array kAll{kEegInfo,
                                 kEegChunk,
                                 kMarker,
                                 kDecoderOutput,
                                 kDecoderOutputStream,
                                 kPlanRequest,
                                 kContactPlan,
                                 kRobotState,
                                 kRobotStateLockstep,
                                 kJointTorques,
                                 kJointTorquesLockstep,
                                 kControllerStatus,
                                 kControllerStatusLockstep,
                                 kHeartbeat,
                                 kOperatorCommand};
}  // namespace topics

/// Name of the participant profile every component uses.
inline constexpr std::string_view kParticipantProfile = "mindstep.participant";

}  // namespace mindstep::runtime
