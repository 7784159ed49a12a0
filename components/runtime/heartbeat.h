#pragma once
// Publishes a component's Health on the heartbeat topic at ~2 Hz from its own thread, so a
// stalled main loop shows up as a heartbeat whose period figures stop or degrade.

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "mindstep/msg/HeartbeatPubSubTypes.h"
#include "runtime/health.h"
#include "runtime/participant.h"
#include "runtime/writer.h"

namespace mindstep::runtime {

class HeartbeatPublisher {
 public:
  HeartbeatPublisher(Participant& participant, std::string component, Health& health,
                     double rate_hz = 2.0);
  ~HeartbeatPublisher();
  HeartbeatPublisher(const HeartbeatPublisher&) = delete;
  HeartbeatPublisher& operator=(const HeartbeatPublisher&) = delete;

  /// Publishes one heartbeat now (also called on stop, so the last state is seen).
  void publish_now();

 private:
  void run();

  Writer<msg::HeartbeatPubSubType> writer_;
  std::string component_;
  std::string instance_;
  Health& health_;
  double rate_hz_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

/// "<hostname>-<pid>": distinguishes instances of one component across machines.
std::string instance_name();

}  // namespace mindstep::runtime
