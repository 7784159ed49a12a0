#pragma once
// The Simbody side of SimbodyRobot, for the code that works with SimTK types: the plant (contact,
// pushes, integration) and the tests of the Simbody model. Includes Simbody (through
// dynamics/simbody.h), which dynamics/simbody_robot.h does not; code that only queries the model
// (the controller) includes simbody_robot.h alone.

#include "dynamics/joint_forces.h"
#include "dynamics/simbody.h"
#include "dynamics/simbody_robot.h"

namespace mindstep::dynamics {

/// Where a URDF link sits in the Simbody model (fixed links are merged into their parent's body).
struct LinkFrame {
  SimTK::MobilizedBodyIndex body;  ///< Simbody body carrying the link.
  SimTK::Transform X_BL;           ///< Link frame in the body frame.
};

}  // namespace mindstep::dynamics
