#pragma once
// Where the torque reader's thread leaves the latest joint torques for the plant's step loop.

#include <Eigen/Core>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>

#include "mindstep/msg/JointTorques.h"

namespace mindstep::plant {

/// The loop reads and clears the fields under `mutex`; `cv` is notified on every accepted torque.
struct TorqueInbox {
  /// Zero torques for `joints` actuated joints.
  explicit TorqueInbox(Eigen::Index joints);

  /// The reader's callback: counts the sample and, when it is for `robot_id` and well formed,
  /// makes it the latest torque; a malformed one is counted and its error kept.
  void receive(const msg::JointTorques& t, const std::string& robot_id);

  std::mutex mutex;
  std::condition_variable cv;
  Eigen::VectorXd tau;
  std::uint64_t answers_step = 0;
  bool fresh = false;
  bool any = false;
  std::uint64_t received = 0, rejected = 0;
  std::string last_error;

 private:
  Eigen::VectorXd scratch_;  // decoded into first, so that a rejected sample leaves tau alone
};

}  // namespace mindstep::plant
