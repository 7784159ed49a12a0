#include "controller/constraints/contact_force_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mindstep::controller {

double ContactForceBounds::release_cap(double mu, double load_fraction) const {
  const double normal_per_unit_w = force_scale_ / std::sqrt(1.0 + mu * mu);
  return std::max(0.0, load_fraction) * mass_ * gravity_ / (kContactGenerators * normal_per_unit_w);
}

void ContactForceBounds::assemble_bounds(const QpLayout& layout, const FsmOutput& targets,
                                         const ContactConstraints& contacts, QpStorage& qp) const {
  const int nv = layout.nv;
  qp.x_lower.segment(nv, layout.nw()).setZero();
  qp.x_upper.segment(nv, layout.nw()).setConstant(std::numeric_limits<double>::infinity());
  for (int c = 0; c < layout.nc; ++c) {
    if (targets.active_contacts[static_cast<std::size_t>(c)].robot_surface !=
        targets.releasing_surface) {
      continue;
    }
    qp.x_upper.segment(nv + kContactGenerators * c, kContactGenerators)
        .setConstant(release_cap(contacts.friction(c), targets.release_load_fraction));
  }
}

}  // namespace mindstep::controller
