#pragma once
// Mapping between the controller's ContactPlan and the contact-plan topic (msg::ContactPlan):
// field for field, no logic (the plan is validated against robot and scene by the consumer).

#include <string>

#include "mindstep/msg/ContactPlan.h"
#include "plan/contact_plan.h"

namespace mindstep::plans {

/// Reads a plan message. Throws std::invalid_argument naming the state and field for an
/// unknown transition value or a joint count that differs from joint_names.
ContactPlan plan_from_message(const msg::ContactPlan& in);

/// Fills a plan message (all but publish_time_ns). Throws std::invalid_argument naming the field
/// when the plan exceeds a bound of the IDL (a report longer than 512 characters is cut with
/// "...", being free text).
void plan_to_message(const ContactPlan& plan, msg::ContactPlan& out);

}  // namespace mindstep::plans
