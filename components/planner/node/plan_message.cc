#include "planner/node/plan_message.h"

#include "plan/codec/contact_plan_codec.h"

namespace mindstep::planner {

msg::ContactPlan to_message(const plans::ContactPlan& plan, std::int64_t publish_time_ns) {
  msg::ContactPlan m;
  plans::plan_to_message(plan, m);
  m.publish_time_ns(publish_time_ns);
  return m;
}

ContactState state_from_message(const std::vector<msg::ContactPlacement>& placements) {
  ContactState s;
  for (const msg::ContactPlacement& p : placements) {
    s.contacts.push_back({p.robot_surface().to_string(), p.scene_surface().to_string(),
                          Eigen::Vector2d(p.x(), p.y()), p.yaw()});
  }
  return s;
}

}  // namespace mindstep::planner
