#include "plan/codec/contact_plan_codec.h"

#include <stdexcept>

namespace mindstep::plans {

ContactPlan plan_from_message(const msg::ContactPlan& in) {
  ContactPlan plan;
  plan.plan_id = in.plan_id().to_string();
  plan.robot = in.robot().to_string();
  plan.scene = in.scene().to_string();
  for (const auto& j : in.joint_names()) plan.joint_names.push_back(j.to_string());
  plan.complete = in.complete();
  plan.report = in.report().to_string();
  for (std::size_t i = 0; i < in.states().size(); ++i) {
    const msg::PlanState& m = in.states()[i];
    PlanState s;
    switch (m.transition()) {
      case msg::TRANSITION_INITIAL:
        s.transition = TransitionType::Initial;
        break;
      case msg::TRANSITION_REMOVE_CONTACT:
        s.transition = TransitionType::RemoveContact;
        break;
      case msg::TRANSITION_ADD_CONTACT:
        s.transition = TransitionType::AddContact;
        break;
      default:
        throw std::invalid_argument("plan '" + plan.plan_id + "' states[" + std::to_string(i) +
                                    "].transition: unknown value " +
                                    std::to_string(static_cast<int>(m.transition())));
    }
    s.moved_surface = m.moved_surface().to_string();
    for (const msg::ContactPlacement& c : m.contacts()) {
      s.contacts.push_back(
          {c.robot_surface().to_string(), c.scene_surface().to_string(), c.x(), c.y(), c.yaw()});
    }
    s.base_position =
        Eigen::Vector3d(m.base_position()[0], m.base_position()[1], m.base_position()[2]);
    s.base_orientation = Eigen::Quaterniond(m.base_orientation()[0], m.base_orientation()[1],
                                            m.base_orientation()[2], m.base_orientation()[3]);
    if (m.joint_position().size() != plan.joint_names.size()) {
      throw std::invalid_argument("plan '" + plan.plan_id + "' states[" + std::to_string(i) +
                                  "].joint_position: " + std::to_string(m.joint_position().size()) +
                                  " values for " + std::to_string(plan.joint_names.size()) +
                                  " joint_names");
    }
    s.joint_position = Eigen::Map<const Eigen::VectorXd>(
        m.joint_position().data(), static_cast<Eigen::Index>(m.joint_position().size()));
    s.com = Eigen::Vector3d(m.com()[0], m.com()[1], m.com()[2]);
    plan.states.push_back(std::move(s));
  }
  return plan;
}

namespace {

// Bounded IDL strings: a longer value is an error naming the field, never silently cut.
template <std::size_t N>
void set_bounded(eprosima::fastrtps::fixed_string<N>& out, const std::string& value,
                 const std::string& field) {
  if (value.size() > N) {
    throw std::invalid_argument("ContactPlan message: " + field + " '" + value +
                                "' is longer than " + std::to_string(N) + " characters");
  }
  out = value;
}

}  // namespace

void plan_to_message(const ContactPlan& plan, msg::ContactPlan& out) {
  if (plan.states.size() > msg::MAX_PLAN_STATES || plan.joint_names.size() > msg::MAX_JOINTS) {
    throw std::invalid_argument(
        "ContactPlan message: " + std::to_string(plan.states.size()) + " states / " +
        std::to_string(plan.joint_names.size()) + " joints exceed the IDL bounds (" +
        std::to_string(msg::MAX_PLAN_STATES) + " / " + std::to_string(msg::MAX_JOINTS) + ")");
  }
  set_bounded(out.plan_id(), plan.plan_id, "plan_id");
  set_bounded(out.robot(), plan.robot, "robot");
  set_bounded(out.scene(), plan.scene, "scene");
  out.joint_names().clear();
  for (const std::string& j : plan.joint_names) {
    out.joint_names().emplace_back();
    set_bounded(out.joint_names().back(), j, "joint name");
  }
  out.complete(plan.complete);
  // The report is free text for people: cut, and marked as cut, at the IDL bound.
  std::string report = plan.report;
  if (report.size() > 512) report = report.substr(0, 509) + "...";
  out.report() = report;
  out.states().clear();
  for (const PlanState& s : plan.states) {
    if (s.contacts.size() > msg::MAX_CONTACTS) {
      throw std::invalid_argument("ContactPlan message: a state has " +
                                  std::to_string(s.contacts.size()) + " contacts, the IDL holds " +
                                  std::to_string(msg::MAX_CONTACTS));
    }
    msg::PlanState m;
    m.transition(s.transition == TransitionType::Initial         ? msg::TRANSITION_INITIAL
                 : s.transition == TransitionType::RemoveContact ? msg::TRANSITION_REMOVE_CONTACT
                                                                 : msg::TRANSITION_ADD_CONTACT);
    set_bounded(m.moved_surface(), s.moved_surface, "moved_surface");
    for (const ContactPlacement& c : s.contacts) {
      msg::ContactPlacement p;
      set_bounded(p.robot_surface(), c.robot_surface, "robot_surface");
      set_bounded(p.scene_surface(), c.scene_surface, "scene_surface");
      p.x(c.x);
      p.y(c.y);
      p.yaw(c.yaw);
      m.contacts().push_back(p);
    }
    m.base_position({s.base_position.x(), s.base_position.y(), s.base_position.z()});
    m.base_orientation({s.base_orientation.w(), s.base_orientation.x(), s.base_orientation.y(),
                        s.base_orientation.z()});
    m.joint_position().assign(s.joint_position.data(),
                              s.joint_position.data() + s.joint_position.size());
    m.com({s.com.x(), s.com.y(), s.com.z()});
    out.states().push_back(std::move(m));
  }
}

}  // namespace mindstep::plans
