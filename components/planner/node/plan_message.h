#pragma once
// Maps the planner's ContactPlan onto its IDL twin (field for field) and a PlanRequest onto the
// planner's initial and goal contact states, with the request's errors named.

#include <string>

#include "mindstep/msg/ContactPlan.h"
#include "plan/contact_plan.h"
#include "planner/contact_state.h"

namespace mindstep::planner {

/// The message of `plan`; a report longer than the IDL bound (511 characters) is cut with "...".
/// Throws std::invalid_argument when the plan exceeds a sequence bound of the IDL.
msg::ContactPlan to_message(const plans::ContactPlan& plan, std::int64_t publish_time_ns);

/// The contacts of a request's placement list as a contact state (NaN kept: "anywhere").
ContactState state_from_message(const std::vector<msg::ContactPlacement>& placements);

}  // namespace mindstep::planner
