#include "dynamics/joint_forces.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace mindstep::dynamics {

JointForcesImpl::JointForcesImpl(std::vector<JointPassiveParameters> joints)
    : joints_(std::move(joints)) {}

void JointForcesImpl::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                                SimTK::Vector_<SimTK::Vec3>&,
                                SimTK::Vector& mobility_forces) const {
  const SimTK::Vector& q = state.getQ();
  const SimTK::Vector& u = state.getU();
  for (const JointPassiveParameters& j : joints_) {
    const double qj = q[j.q];
    const double vj = u[j.u];
    double tau = -j.damping * vj;
    if (j.friction > 0.0) {
      tau -= j.friction * std::tanh(vj / j.friction_velocity);
    }
    if (j.limited) {
      if (qj < j.lower) {
        tau += std::max(0.0, j.limit_stiffness * (j.lower - qj) - j.limit_damping * vj);
      } else if (qj > j.upper) {
        tau += std::min(0.0, j.limit_stiffness * (j.upper - qj) - j.limit_damping * vj);
      }
    }
    mobility_forces[j.u] += tau;
  }
}

SimTK::Real JointForcesImpl::calcPotentialEnergy(const SimTK::State& state) const {
  const SimTK::Vector& q = state.getQ();
  double energy = 0.0;
  for (const JointPassiveParameters& j : joints_) {
    if (!j.limited) continue;
    const double qj = q[j.q];
    const double beyond = qj < j.lower ? j.lower - qj : (qj > j.upper ? qj - j.upper : 0.0);
    energy += 0.5 * j.limit_stiffness * beyond * beyond;
  }
  return energy;
}

}  // namespace mindstep::dynamics
