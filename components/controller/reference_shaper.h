#pragma once
// Smooths the FSM's targets before the whole-body QP tracks them. The FSM switches its CoM and
// moving-link targets in steps (the next posture's CoM at a transition, the way-point at
// lift-off, the goal after the threshold plane); a PD task on a step asks for an acceleration
// proportional to the whole jump at once, which saturates torques and tips the robot. Each target
// is therefore followed by a critically damped second-order reference,
//     r̈ = ω² (target − r) − 2 ω ṙ,   |ṙ| ≤ v_max,   |r̈| ≤ a_max while r̈ · ṙ ≥ 0,
// which leaves and reaches each target with zero velocity, never moves faster than v_max, and
// speeds up no harder than a_max.
// The posture targets (joints and base orientation) blend from the previous transition's to the
// current one's with a scalar reference of the same kind (joints linearly, base orientation by
// slerp), for the same reason: the plan's postures differ by up to ~0.5 rad per joint.
// The reference position and velocity go to the QP (the velocity as the PD's feed-forward), so
// the tracking error stays small while the reference moves. Commands that move the way-point
// (eq. 9) move the target; the reference follows them within about 1/ω.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "controller/fsm.h"

namespace mindstep::controller {

struct ReferenceShaperConfig {
  /// ω of the CoM reference, rad/s (settling ≈ 5/ω).
  double com_bandwidth = 4.0;
  /// Speed limit of the CoM reference, m/s.
  double com_max_speed = 0.10;
  /// ω of the posture blend, rad/s.
  double posture_bandwidth = 3.0;
  /// ω of the moving-link reference, rad/s.
  double moving_bandwidth = 6.0;
  /// Speed limit of the moving-link reference, m/s.
  double moving_max_speed = 0.25;
  /// Acceleration limits of the two references while they speed up, m/s² (braking is not
  /// limited, so a reference never overshoots its target). From rest, the second-order law asks
  /// for ω² times the whole jump at once: 36 × 0.4 m ≈ 14 m/s² of the trailing foot at the second
  /// lift-off, 16 × 0.4 m ≈ 6 m/s² of the CoM at a transition (a ZMP shift of ~0.5 m). The QP
  /// cannot deliver either inside the contact wrench cones; it came close enough to jolt the
  /// support foot into a slide when the plant also held a torque for a missed step. The CoM's
  /// limit keeps the centre of pressure's demand at g · a / h ≈ 0.5 m/s² · 0.08 ≈ 4 cm.
  double com_max_acceleration = 0.5;
  double moving_max_acceleration = 2.0;
  /// "Shift CoM" unloads the contact to remove linearly with the CoM reference's progress p
  /// (0 at the transition's start, 1 at the target): its normal-force bound is
  /// (1 − p / release_progress) of the weight, zero from p = release_progress on (in (0, 1]).
  double release_progress = 0.9;

  /// Throws std::invalid_argument naming the field and the value.
  void validate() const;
};

/// One second-order reference in 3-D. Value type, no allocation.
class SecondOrderReference {
 public:
  void reset(const Eigen::Vector3d& position) {
    position_ = position;
    velocity_.setZero();
  }
  /// Advances by dt towards `target` (semi-implicit Euler: stable for ω dt < 1); while the
  /// acceleration does not oppose the velocity (speeding up, or starting from rest) its norm is
  /// capped at max_acceleration.
  void step(const Eigen::Vector3d& target, double omega, double max_speed, double max_acceleration,
            double dt);
  const Eigen::Vector3d& position() const { return position_; }
  const Eigen::Vector3d& velocity() const { return velocity_; }

 private:
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
};

/// Shapes the CoM and moving-link targets of an FsmOutput in place, once per control tick.
class ReferenceShaper {
 public:
  /// Throws std::invalid_argument for a bad config.
  explicit ReferenceShaper(const ReferenceShaperConfig& config = {});

  /// Starts the CoM reference at the measured CoM and the posture blend at the measured posture
  /// (call before the first shape(); sizes the joint workspace, the only allocation).
  void reset(const Eigen::Vector3d& measured_com, const Eigen::VectorXd& measured_joints,
             const Eigen::Quaterniond& measured_base_orientation);

  /// Replaces targets.com_target and targets.moving_target_position by the references, fills
  /// targets' feed-forward velocities and, in "Shift CoM", targets.release_load_fraction. A moving
  /// link that was not moving at the previous tick (lift-off) starts its reference at
  /// `moving_position` and `moving_orientation` (its measured pose); the orientation target is
  /// reached by slerp at posture_bandwidth. dt > 0, s.
  void shape(FsmOutput& targets, const Eigen::Vector3d& moving_position,
             const Eigen::Quaterniond& moving_orientation, double dt);

  const ReferenceShaperConfig& config() const { return config_; }

 private:
  ReferenceShaperConfig config_;
  SecondOrderReference com_;
  SecondOrderReference moving_;
  int moving_surface_ = -1;  // moving surface of the previous tick
  int target_state_ = -1;    // plan state targeted at the previous tick
  // Posture blend: from (the shaped posture when the transition began) to the FSM's target.
  Eigen::VectorXd joints_from_, joints_out_;
  Eigen::Quaterniond base_from_ = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond base_out_ = Eigen::Quaterniond::Identity();
  double blend_ = 1.0, blend_rate_ = 0.0;
  Eigen::Quaterniond moving_from_ = Eigen::Quaterniond::Identity();
  double moving_blend_ = 1.0, moving_blend_rate_ = 0.0;
  double com_start_distance_ = 0.0;  // m, CoM reference to its target when the transition began
};

}  // namespace mindstep::controller
