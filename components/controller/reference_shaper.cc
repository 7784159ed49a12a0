#include "controller/reference_shaper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mindstep::controller {

namespace {

void require_positive(const char* field, double value, const char* unit) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string("ReferenceShaperConfig.") + field + " = " +
                                std::to_string(value) + ": expected a finite value > 0 (" + unit +
                                ")");
  }
}

}  // namespace

void ReferenceShaperConfig::validate() const {
  require_positive("com_bandwidth", com_bandwidth, "rad/s");
  require_positive("com_max_speed", com_max_speed, "m/s");
  require_positive("moving_bandwidth", moving_bandwidth, "rad/s");
  require_positive("posture_bandwidth", posture_bandwidth, "rad/s");
  require_positive("moving_max_speed", moving_max_speed, "m/s");
  require_positive("com_max_acceleration", com_max_acceleration, "m/s²");
  require_positive("moving_max_acceleration", moving_max_acceleration, "m/s²");
  if (!(std::isfinite(release_progress) && release_progress > 0.0 && release_progress <= 1.0)) {
    throw std::invalid_argument("ReferenceShaperConfig.release_progress = " +
                                std::to_string(release_progress) + ": expected a value in (0, 1]");
  }
}

void SecondOrderReference::step(const Eigen::Vector3d& target, double omega, double max_speed,
                                double max_acceleration, double dt) {
  Eigen::Vector3d acceleration = omega * omega * (target - position_) - 2.0 * omega * velocity_;
  const double norm = acceleration.norm();
  if (norm > max_acceleration && acceleration.dot(velocity_) >= 0.0) {
    acceleration *= max_acceleration / norm;
  }
  velocity_ += dt * acceleration;
  const double speed = velocity_.norm();
  if (speed > max_speed) velocity_ *= max_speed / speed;
  position_ += dt * velocity_;
}

ReferenceShaper::ReferenceShaper(const ReferenceShaperConfig& config) : config_(config) {
  config_.validate();
}

void ReferenceShaper::reset(const Eigen::Vector3d& measured_com,
                            const Eigen::VectorXd& measured_joints,
                            const Eigen::Quaterniond& measured_base_orientation) {
  com_.reset(measured_com);
  joints_from_ = measured_joints;
  joints_out_ = measured_joints;
  base_from_ = base_out_ = measured_base_orientation.normalized();
  blend_ = 0.0;
  blend_rate_ = 0.0;
  moving_surface_ = -1;
  target_state_ = -1;
}

namespace {
// Critically damped scalar 0 -> 1 blend at bandwidth w.
void step_blend(double& value, double& rate, double w, double dt) {
  rate += dt * (w * w * (1.0 - value) - 2.0 * w * rate);
  value = std::min(1.0, value + dt * rate);
}
}  // namespace

void ReferenceShaper::shape(FsmOutput& targets, const Eigen::Vector3d& moving_position,
                            const Eigen::Quaterniond& moving_orientation, double dt) {
  if (targets.target_state != target_state_) {
    com_start_distance_ = (com_.position() - targets.com_target).norm();
    if (target_state_ >= 0) {  // a new transition: blend on from where the last one stands
      joints_from_ = joints_out_;
      base_from_ = base_out_;
      blend_ = blend_rate_ = 0.0;
    }
    target_state_ = targets.target_state;
  }
  if (joints_from_.size() == targets.posture_joint_target.size()) {
    step_blend(blend_, blend_rate_, config_.posture_bandwidth, dt);
    joints_out_ = joints_from_ + blend_ * (targets.posture_joint_target - joints_from_);
    base_out_ = base_from_.slerp(blend_, Eigen::Quaterniond(targets.posture_base_target.linear()));
    targets.posture_joint_target = joints_out_;
    targets.posture_base_target.linear() = base_out_.toRotationMatrix();
  }
  com_.step(targets.com_target, config_.com_bandwidth, config_.com_max_speed,
            config_.com_max_acceleration, dt);
  if (targets.releasing_surface >= 0) {
    const double remaining = (com_.position() - targets.com_target).norm();
    const double progress =
        com_start_distance_ > 1e-9 ? 1.0 - remaining / com_start_distance_ : 1.0;
    // Never below the FSM's floor: the contact keeps the share of the weight the measured
    // capture point still needs from it, however far the reference has gone.
    targets.release_load_fraction =
        std::max(std::clamp(1.0 - progress / config_.release_progress, 0.0, 1.0),
                 targets.release_load_floor);
  }
  targets.com_target = com_.position();
  targets.com_velocity = com_.velocity();
  if (targets.moving_surface >= 0) {
    if (targets.moving_surface != moving_surface_) {
      moving_.reset(moving_position);
      moving_from_ = moving_orientation.normalized();
      moving_blend_ = moving_blend_rate_ = 0.0;
    }
    step_blend(moving_blend_, moving_blend_rate_, config_.posture_bandwidth, dt);
    targets.moving_target_orientation =
        moving_from_.slerp(moving_blend_, targets.moving_target_orientation.normalized());
    moving_.step(targets.moving_target_position, config_.moving_bandwidth, config_.moving_max_speed,
                 config_.moving_max_acceleration, dt);
    targets.moving_target_position = moving_.position();
    targets.moving_target_velocity = moving_.velocity();
  } else {
    targets.moving_target_velocity.setZero();
  }
  moving_surface_ = targets.moving_surface;
}

}  // namespace mindstep::controller
