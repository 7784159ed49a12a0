#pragma once
// Mapping between the controller's ContactPlan and the contact-plan topic (msg::ContactPlan):
// field for field, no logic (the plan is validated against robot and scene by the consumer).

#include <string>

#include "controller/contact_plan.h"
#include "mindstep/msg/ContactPlan.h"

namespace mindstep::controller {

/// Reads a plan message. Throws std::invalid_argument naming the state and field for an
/// unknown transition value or a joint count that differs from joint_names.
ContactPlan plan_from_message(const msg::ContactPlan& in);

/// Fills a plan message (sizes must fit the IDL bounds: throws std::length_error otherwise).
void plan_to_message(const ContactPlan& plan, msg::ContactPlan& out);

}  // namespace mindstep::controller
