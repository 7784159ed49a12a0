#pragma once
// The source process with the simulated BMI user (source.backend: user, issue 20): streams the
// calibration fast, then the user's online EEG while the user watches the robot through the
// controller's status. Pace lockstep: the online EEG follows the robot's simulated clock — chunk
// j (robot time [j d, (j+1) d)) goes out once the newest status is at most source.user.lead_s
// behind its end, so the decoder decides ahead of the controller, which applies each command at
// its EEG time; the user sees a status visual_latency_s after its robot time. Every quantity is
// then a function of robot time, and a run repeats bit for bit. Pace realtime: everything on the
// wall clock.

#include <Eigen/Core>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "mindstep/msg/ControllerStatusPubSubTypes.h"
#include "runtime/component_main.h"
#include "runtime/heartbeat.h"
#include "runtime/participant.h"
#include "runtime/reader.h"
#include "source/brain_session.h"
#include "source/eeg_publisher.h"
#include "source/source_config.h"

namespace mindstep::source {

/// The session `cfg` describes (synthetic or recorded user); throws std::invalid_argument.
std::unique_ptr<BrainSession> make_brain_session(const SourceConfig& cfg);

class BrainSourceNode {
 public:
  BrainSourceNode(runtime::ComponentContext& ctx, SourceConfig cfg);
  int run();

 private:
  void on_status(const msg::ControllerStatus& s);
  void stream_calibration();
  int run_lockstep();
  int run_realtime();
  /// Moves the statuses received so far into the session (mutex held).
  void hand_views_locked(double realtime_seen_at);
  void publish_online_chunk();
  void publish(std::size_t count);
  void finish();

  runtime::ComponentContext& ctx_;
  const SourceConfig cfg_;
  std::unique_ptr<BrainSession> session_;
  const double fs_;
  const std::size_t channels_;
  const std::size_t max_chunk_;
  runtime::Participant participant_;
  runtime::HeartbeatPublisher heartbeat_;
  EegPublisher publisher_;

  Eigen::MatrixXd block_;
  std::vector<SourceEvent> events_;
  std::uint64_t chunk_ = 0;         // chunks published
  std::uint64_t online_chunk_ = 0;  // online chunks published

  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<msg::ControllerStatus> statuses_;  // received, not yet seen by the user
  double status_time_ = 0.0;  // robot time of the newest status (0 before any: EEG up to lead_s)
  bool any_status_ = false;
  bool done_seen_ = false;
  std::chrono::steady_clock::time_point last_status_{};  // arrival of the newest status
  std::uint64_t statuses_received_ = 0;

  // Last: its callbacks use the members above.
  std::optional<runtime::Reader<msg::ControllerStatusPubSubType>> status_reader_;
};

}  // namespace mindstep::source
