#pragma once
// The Simbody force element that applies a schedule of external pushes (plant/external_push.h).

#include <Eigen/Core>
#include <vector>

#include "dynamics/simbody_robot_internals.h"
#include "plant/external_push.h"

namespace mindstep::plant {

/// The force element applying a push schedule to a SimbodyRobot's bodies; installed by the plant
/// through SimbodyRobot's ForceInstaller. The schedule can be replaced between steps.
class ExternalPushForce {
 public:
  /// `time_step`: the plant's step h, the unit the windows are rounded to.
  ExternalPushForce(const dynamics::SimbodyRobot& robot, SimTK::GeneralForceSubsystem& forces,
                    double time_step);
  ExternalPushForce(const ExternalPushForce&) = delete;
  ExternalPushForce& operator=(const ExternalPushForce&) = delete;

  /// Replaces the schedule (validate_pushes first; on error the old schedule stays).
  /// Allocates; not for the 1-kHz path.
  void set_schedule(const std::vector<ExternalPush>& pushes);
  const std::vector<ExternalPush>& schedule() const { return pushes_; }

  /// The steps during which push i acts: [first_step, end_step), step k covering [k h, (k+1) h).
  long first_step(std::size_t i) const { return resolved_[i].first_step; }
  long end_step(std::size_t i) const { return resolved_[i].end_step; }
  /// Sum of the push forces applied during step `step` (world, N).
  Eigen::Vector3d total_force(long step) const;
  /// Adds the pushes active at the state's time to Simbody body forces (spatial vectors [torque,
  /// force] about each body origin, ground frame). Allocation-free.
  void apply(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces) const;

 private:
  struct Resolved {
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 station;  // point in the body frame
    SimTK::Vec3 force;
    long first_step = 0, end_step = 0;
  };

  const dynamics::SimbodyRobot* robot_;
  double time_step_;
  std::vector<ExternalPush> pushes_;
  std::vector<Resolved> resolved_;
};

}  // namespace mindstep::plant
