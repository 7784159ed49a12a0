#include "plan/contact_plan.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "common/config.h"

namespace mindstep::plans {

const char* transition_name(TransitionType type) {
  switch (type) {
    case TransitionType::Initial:
      return "initial";
    case TransitionType::RemoveContact:
      return "remove";
    case TransitionType::AddContact:
      return "add";
  }
  return "?";
}

Eigen::Isometry3d PlanState::base_pose() const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = base_orientation.normalized().toRotationMatrix();
  pose.translation() = base_position;
  return pose;
}

const ContactPlacement* PlanState::find_contact(const std::string& robot_surface) const {
  for (const ContactPlacement& c : contacts) {
    if (c.robot_surface == robot_surface) {
      return &c;
    }
  }
  return nullptr;
}

Eigen::Isometry3d placement_pose(const robot::Scene& scene, const ContactPlacement& placement) {
  robot::GoalContact goal;
  goal.robot_surface = placement.robot_surface;
  goal.scene_surface = placement.scene_surface;
  goal.position = Eigen::Vector2d(placement.x, placement.y);
  goal.yaw = placement.yaw;
  return scene.goal_robot_surface_pose(goal);
}

namespace {

using common::YamlNode;

TransitionType read_transition(const YamlNode& n) {
  const std::string word = n.as_string();
  if (word == "initial") return TransitionType::Initial;
  if (word == "remove") return TransitionType::RemoveContact;
  if (word == "add") return TransitionType::AddContact;
  n.fail("unknown transition '" + word + "' (expected initial, remove or add)");
}

std::vector<std::string> read_strings(const YamlNode& n) {
  n.expect_sequence();
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(n[i].as_string());
  }
  return out;
}

Eigen::VectorXd read_vector(const YamlNode& n) {
  n.expect_sequence();
  Eigen::VectorXd v(static_cast<Eigen::Index>(n.size()));
  for (std::size_t i = 0; i < n.size(); ++i) {
    v[static_cast<Eigen::Index>(i)] = n[i].as_double();
  }
  return v;
}

ContactPlacement read_placement(const YamlNode& n) {
  n.expect_map({"robot", "scene", "xy", "yaw"});
  ContactPlacement c;
  c.robot_surface = n.at("robot").as_string();
  c.scene_surface = n.at("scene").as_string();
  const Eigen::Vector2d xy = n.at("xy").as_vector2();
  c.x = xy.x();
  c.y = xy.y();
  c.yaw = n.get_double("yaw", 0.0);
  return c;
}

PlanState read_state(const YamlNode& n) {
  n.expect_map({"transition", "moved_surface", "contacts", "base_position", "base_orientation",
                "joints", "com"});
  PlanState s;
  s.transition = read_transition(n.at("transition"));
  if (s.transition == TransitionType::Initial) {
    if (n.has("moved_surface")) {
      n.at("moved_surface").fail("the initial state moves no surface");
    }
  } else {
    s.moved_surface = n.at("moved_surface").as_string();
  }
  const YamlNode contacts = n.at("contacts");
  contacts.expect_sequence();
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    s.contacts.push_back(read_placement(contacts[i]));
  }
  s.base_position = n.at("base_position").as_vector3();
  const Eigen::Vector4d q = n.at("base_orientation").as_vector4();
  if (std::abs(q.norm() - 1.0) > 1e-6) {
    n.at("base_orientation")
        .fail("expected a unit quaternion [w, x, y, z], norm is " + std::to_string(q.norm()));
  }
  s.base_orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  s.joint_position = read_vector(n.at("joints"));
  s.com = n.at("com").as_vector3();
  return s;
}

std::string state_where(const std::string& origin, std::size_t index, const char* field) {
  return origin + ": states[" + std::to_string(index) + "]." + field + ": ";
}

bool finite(const Eigen::Ref<const Eigen::VectorXd>& v) { return v.allFinite(); }

std::string contact_list(const PlanState& s) {
  std::string out = "{";
  for (std::size_t i = 0; i < s.contacts.size(); ++i) {
    out += (i ? ", " : "") + s.contacts[i].robot_surface + "->" + s.contacts[i].scene_surface;
  }
  return out + "}";
}

bool same_placement(const ContactPlacement& a, const ContactPlacement& b) {
  constexpr double kTol = 1e-9;  // m, rad: placements are copied, not recomputed, between states
  return a.robot_surface == b.robot_surface && a.scene_surface == b.scene_surface &&
         std::abs(a.x - b.x) < kTol && std::abs(a.y - b.y) < kTol && std::abs(a.yaw - b.yaw) < kTol;
}

// The contacts of `next` must be those of `prev` with `moved` removed (remove) or added (add).
void check_transition(const std::string& origin, std::size_t k, const PlanState& prev,
                      const PlanState& next) {
  const std::string& moved = next.moved_surface;
  const bool adding = next.transition == TransitionType::AddContact;
  const bool in_prev = prev.find_contact(moved) != nullptr;
  const bool in_next = next.find_contact(moved) != nullptr;
  if (adding && (in_prev || !in_next)) {
    throw std::invalid_argument(state_where(origin, k, "moved_surface") + "'add " + moved +
                                "' needs it absent from state " + std::to_string(k - 1) + " " +
                                contact_list(prev) + " and present here " + contact_list(next));
  }
  if (!adding && (!in_prev || in_next)) {
    throw std::invalid_argument(state_where(origin, k, "moved_surface") + "'remove " + moved +
                                "' needs it present in state " + std::to_string(k - 1) + " " +
                                contact_list(prev) + " and absent here " + contact_list(next));
  }
  const std::size_t expected = adding ? prev.contacts.size() + 1 : prev.contacts.size() - 1;
  if (next.contacts.size() != expected) {
    throw std::invalid_argument(state_where(origin, k, "contacts") + "expected " +
                                std::to_string(expected) + " contacts (state " +
                                std::to_string(k - 1) + " " + contact_list(prev) + " " +
                                (adding ? "plus " : "minus ") + moved + "), got " +
                                std::to_string(next.contacts.size()) + " " + contact_list(next));
  }
  for (const ContactPlacement& c : prev.contacts) {
    if (c.robot_surface == moved) continue;
    const ContactPlacement* other = next.find_contact(c.robot_surface);
    if (other == nullptr || !same_placement(c, *other)) {
      throw std::invalid_argument(state_where(origin, k, "contacts") + "contact " +
                                  c.robot_surface + "->" + c.scene_surface + " of state " +
                                  std::to_string(k - 1) + " must be kept unchanged (only " + moved +
                                  " may change)");
    }
  }
}

}  // namespace

ContactPlan load_contact_plan(const std::filesystem::path& file) {
  const YamlNode root = YamlNode::load_file(file);
  root.expect_map({"plan_id", "robot", "scene", "complete", "report", "joint_names", "states"});
  ContactPlan plan;
  plan.plan_id = root.at("plan_id").as_string();
  plan.robot = root.at("robot").as_string();
  plan.scene = root.at("scene").as_string();
  plan.complete = root.has("complete") ? root.at("complete").as_bool() : true;
  plan.report = root.has("report") ? root.at("report").as_string() : "";
  plan.joint_names = read_strings(root.at("joint_names"));
  const YamlNode states = root.at("states");
  states.expect_sequence();
  for (std::size_t i = 0; i < states.size(); ++i) {
    plan.states.push_back(read_state(states[i]));
  }
  return plan;
}

void save_contact_plan(const ContactPlan& plan, const std::filesystem::path& file,
                       const std::string& header_comment) {
  std::ostringstream out;
  out << std::setprecision(12);
  std::istringstream comment(header_comment);
  for (std::string line; std::getline(comment, line);) {
    out << "# " << line << "\n";
  }
  const auto list = [&out](const auto& v, Eigen::Index n) {
    out << "[";
    for (Eigen::Index i = 0; i < n; ++i) out << (i ? ", " : "") << v[i];
    out << "]";
  };
  out << "plan_id: " << plan.plan_id << "\nrobot: " << plan.robot << "\nscene: " << plan.scene
      << "\ncomplete: " << (plan.complete ? "true" : "false") << "\n";
  if (!plan.report.empty()) {
    out << "report: \"" << plan.report << "\"\n";
  }
  out << "joint_names: [";
  for (std::size_t i = 0; i < plan.joint_names.size(); ++i) {
    out << (i ? ", " : "") << plan.joint_names[i];
  }
  out << "]\nstates:\n";
  for (const PlanState& s : plan.states) {
    out << "  - transition: " << transition_name(s.transition) << "\n";
    if (s.transition != TransitionType::Initial) {
      out << "    moved_surface: " << s.moved_surface << "\n";
    }
    out << "    contacts:\n";
    for (const ContactPlacement& c : s.contacts) {
      out << "      - {robot: " << c.robot_surface << ", scene: " << c.scene_surface << ", xy: ["
          << c.x << ", " << c.y << "], yaw: " << c.yaw << "}\n";
    }
    out << "    base_position: ";
    list(s.base_position, 3);
    const Eigen::Vector4d q(s.base_orientation.w(), s.base_orientation.x(), s.base_orientation.y(),
                            s.base_orientation.z());
    out << "\n    base_orientation: ";
    list(q, 4);
    out << "\n    joints: ";
    list(s.joint_position, s.joint_position.size());
    out << "\n    com: ";
    list(s.com, 3);
    out << "\n";
  }
  std::ofstream f(file);
  if (!f || !(f << out.str()) || !f.flush()) {
    throw std::runtime_error(file.string() + ": cannot write the plan file");
  }
}

void validate_contact_plan(const ContactPlan& plan, const robot::RobotModel& robot,
                           const robot::Scene& scene, const std::string& origin_in) {
  const std::string origin = origin_in.empty() ? "plan '" + plan.plan_id + "'" : origin_in;
  const auto fail = [&origin](const std::string& what) {
    throw std::invalid_argument(origin + ": " + what);
  };
  if (plan.robot != robot.name) {
    fail("robot: plan is for robot '" + plan.robot + "', the loaded robot is '" + robot.name + "'");
  }
  if (plan.scene != scene.name) {
    fail("scene: plan is for scene '" + plan.scene + "', the loaded scene is '" + scene.name + "'");
  }
  if (plan.joint_names != robot.actuated_joints) {
    std::size_t i = 0;
    while (i < plan.joint_names.size() && i < robot.actuated_joints.size() &&
           plan.joint_names[i] == robot.actuated_joints[i]) {
      ++i;
    }
    fail("joint_names: must be the robot's " + std::to_string(robot.actuated_joints.size()) +
         " actuated joints in order; the plan has " + std::to_string(plan.joint_names.size()) +
         ", first difference at index " + std::to_string(i));
  }
  if (plan.states.empty()) {
    fail("states: a plan needs at least its initial state");
  }
  const auto n_joints = static_cast<Eigen::Index>(robot.actuated_joints.size());
  for (std::size_t k = 0; k < plan.states.size(); ++k) {
    const PlanState& s = plan.states[k];
    const auto where = [&](const char* field) { return state_where(origin, k, field); };
    if ((k == 0) != (s.transition == TransitionType::Initial)) {
      throw std::invalid_argument(where("transition") +
                                  (k == 0 ? "the first state must be 'initial', got '"
                                          : "only the first state may be 'initial', got '") +
                                  transition_name(s.transition) + "'");
    }
    std::set<std::string> seen;
    for (std::size_t c = 0; c < s.contacts.size(); ++c) {
      const ContactPlacement& p = s.contacts[c];
      const std::string at = "contacts[" + std::to_string(c) + "]";
      if (robot::find_surface(robot.surfaces, p.robot_surface) == nullptr) {
        throw std::invalid_argument(where(at.c_str()) + "unknown robot surface '" +
                                    p.robot_surface + "'");
      }
      const robot::ContactSurface* ss = robot::find_surface(scene.surfaces, p.scene_surface);
      if (ss == nullptr) {
        throw std::invalid_argument(where(at.c_str()) + "unknown scene surface '" +
                                    p.scene_surface + "' in scene '" + scene.name + "'");
      }
      if (!seen.insert(p.robot_surface).second) {
        throw std::invalid_argument(where(at.c_str()) + "robot surface '" + p.robot_surface +
                                    "' appears twice");
      }
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) {
        throw std::invalid_argument(where(at.c_str()) + "non-finite xy or yaw");
      }
      if (std::abs(p.x) > ss->half_x || std::abs(p.y) > ss->half_y) {
        std::ostringstream m;
        m << "xy (" << p.x << ", " << p.y << ") lies outside scene surface '" << p.scene_surface
          << "' (half sizes " << ss->half_x << " x " << ss->half_y << " m)";
        throw std::invalid_argument(where(at.c_str()) + m.str());
      }
    }
    if (s.transition == TransitionType::Initial && !s.moved_surface.empty()) {
      throw std::invalid_argument(where("moved_surface") +
                                  "the initial state moves no surface, got '" + s.moved_surface +
                                  "'");
    }
    if (s.transition != TransitionType::Initial) {
      if (robot::find_surface(robot.surfaces, s.moved_surface) == nullptr) {
        throw std::invalid_argument(where("moved_surface") + "unknown robot surface '" +
                                    s.moved_surface + "'");
      }
      check_transition(origin, k, plan.states[k - 1], s);
    }
    if (!finite(s.base_position) || !finite(s.base_orientation.coeffs()) || !finite(s.com)) {
      throw std::invalid_argument(where("base_position/base_orientation/com") + "non-finite value");
    }
    if (std::abs(s.base_orientation.norm() - 1.0) > 1e-6) {
      throw std::invalid_argument(where("base_orientation") + "not a unit quaternion (norm " +
                                  std::to_string(s.base_orientation.norm()) + ")");
    }
    if (s.joint_position.size() != n_joints) {
      throw std::invalid_argument(where("joints") + "expected " + std::to_string(n_joints) +
                                  " values (the robot's actuated joints), got " +
                                  std::to_string(s.joint_position.size()));
    }
    for (Eigen::Index j = 0; j < n_joints; ++j) {
      const double v = s.joint_position[j];
      const robot::JointInfo& info =
          robot.joint(robot.actuated_joints[static_cast<std::size_t>(j)]);
      if (!std::isfinite(v)) {
        throw std::invalid_argument(where("joints") + "non-finite value for " + info.name);
      }
      constexpr double kLimitTol = 1e-9;  // rad: values written with 12 significant digits
      if (v < info.lower - kLimitTol || v > info.upper + kLimitTol) {
        std::ostringstream m;
        m << info.name << " = " << v << " outside its limits [" << info.lower << ", " << info.upper
          << "]";
        throw std::invalid_argument(where("joints") + m.str());
      }
    }
  }
  // The plan must start where the scene puts the robot.
  const PlanState& first = plan.states.front();
  std::set<std::pair<std::string, std::string>> expected, got;
  for (const robot::InitialContact& c : scene.initial_contacts) {
    expected.emplace(c.robot_surface, c.scene_surface);
  }
  for (const ContactPlacement& c : first.contacts) {
    got.emplace(c.robot_surface, c.scene_surface);
  }
  if (expected != got) {
    std::string want;
    for (const auto& [r, s] : expected) want += (want.empty() ? "" : ", ") + r + "->" + s;
    throw std::invalid_argument(state_where(origin, 0, "contacts") +
                                "must equal the initial "
                                "contacts of scene '" +
                                scene.name + "' {" + want + "}, got " + contact_list(first));
  }
}

}  // namespace mindstep::plans
