#include "plant/node/torque_inbox.h"

#include "dynamics/codec/robot_state_codec.h"

namespace mindstep::plant {

TorqueInbox::TorqueInbox(Eigen::Index joints)
    : tau(Eigen::VectorXd::Zero(joints)), scratch_(Eigen::VectorXd::Zero(joints)) {}

void TorqueInbox::receive(const msg::JointTorques& t, const std::string& robot_id) {
  std::string err;
  std::lock_guard lock(mutex);
  ++received;
  if (t.robot_id().to_string() != robot_id) return;
  if (!dynamics::torques_from_message(t, scratch_, err)) {
    ++rejected;
    last_error = err;
    return;
  }
  tau = scratch_;
  answers_step = t.answers_step();
  fresh = true;
  any = true;
  cv.notify_all();
}

}  // namespace mindstep::plant
