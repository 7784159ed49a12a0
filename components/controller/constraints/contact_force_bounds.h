#pragma once
// The friction cones of the whole-body QP as simple bounds on the generator weights (formulation
// in whole_body_qp.h): w ≥ 0 keeps every corner force inside its inscribed friction pyramid. A
// contact being removed ("Shift CoM") is unloaded through the same bounds: each of its 16 weights
// is capped at 1/16 of the allowed normal force, so that the contact's total normal force stays
// below release_load_fraction · m g (every generator has the same normal component
// 1/sqrt(1 + μ'²)). As bounds on w this costs the solver nothing.

#include "controller/constraints/contact_constraints.h"
#include "controller/fsm.h"
#include "controller/whole_body_qp_problem.h"

namespace mindstep::controller {

class ContactForceBounds {
 public:
  /// `force_scale`: s, N per unit weight; `mass`: kg; `gravity`: |g|, m/s².
  ContactForceBounds(double force_scale, double mass, double gravity)
      : force_scale_(force_scale), mass_(mass), gravity_(gravity) {}

  /// Entries nv.. of qp.x_lower / qp.x_upper for the layout's contacts (`contacts` assembled
  /// this tick: their μ'); the contact whose robot surface is targets.releasing_surface gets the
  /// cap. No allocation.
  void assemble_bounds(const QpLayout& layout, const FsmOutput& targets,
                       const ContactConstraints& contacts, QpStorage& qp) const;

  /// The cap on each weight of a releasing contact of friction μ' allowed `load_fraction` of the
  /// weight (negative fractions count as 0).
  double release_cap(double mu, double load_fraction) const;

 private:
  double force_scale_;
  double mass_;
  double gravity_;
};

}  // namespace mindstep::controller
