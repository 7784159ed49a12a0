#include "render/robot_state_io.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/config.h"

namespace mindstep::render {

namespace {

bool has_limits(const robot::JointInfo& joint) {
  return joint.type == robot::JointInfo::Type::Revolute ||
         joint.type == robot::JointInfo::Type::Prismatic;
}

// Sets q[joint] from a YAML map {joint: value}, checking names and limits.
void apply_joint_map(const common::YamlNode& map, const robot::RobotModel& robot,
                     Eigen::VectorXd& q, std::vector<bool>* seen) {
  if (!map.is_map()) map.fail("expected a map {joint: rad}");
  for (auto it = map.node().begin(); it != map.node().end(); ++it) {
    const std::string name = it->first.as<std::string>();
    const common::YamlNode value(it->second, map.file(), map.path() + "." + name);
    std::size_t index = 0;
    try {
      index = robot.actuated_index(name);
    } catch (const std::out_of_range&) {
      value.fail("'" + name + "' is not an actuated joint of robot '" + robot.name + "'");
    }
    const double v = value.as_double();
    const robot::JointInfo& joint = robot.joint(name);
    if (!std::isfinite(v) || (has_limits(joint) && (v < joint.lower || v > joint.upper))) {
      std::ostringstream msg;
      msg << "value " << v << " outside the joint limits [" << joint.lower << ", " << joint.upper
          << "]";
      value.fail(msg.str());
    }
    q[static_cast<Eigen::Index>(index)] = v;
    if (seen) (*seen)[index] = true;
  }
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

bool parse_double(const std::string& text, double& value) {
  const std::string s = trim(text);
  if (s.empty()) return false;
  char* end = nullptr;
  value = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(value);
}

}  // namespace

RobotState initial_state(const robot::Scene& scene, const robot::KinematicTree& tree) {
  RobotState state;
  state.base_pose = scene.base_pose;
  state.q = tree.joint_vector(scene.posture);
  return state;
}

Eigen::VectorXd named_posture(const std::string& name, const robot::RobotModel& robot,
                              const robot::KinematicTree& tree) {
  if (name == "half_sitting") {
    if (robot.half_sitting.empty()) {
      throw std::invalid_argument("posture half_sitting: robot '" + robot.name +
                                  "' has no half-sitting in its manifest");
    }
    return tree.joint_vector(robot.half_sitting);
  }
  if (name == "zero") return Eigen::VectorXd::Zero(static_cast<Eigen::Index>(tree.num_actuated()));
  throw std::invalid_argument("unknown posture '" + name + "' (expected half_sitting or zero)");
}

RobotState load_state_yaml(const std::filesystem::path& file, const robot::RobotModel& robot,
                           const robot::KinematicTree& tree, const RobotState& fallback) {
  const common::YamlNode root = common::YamlNode::load_file(file);
  root.expect_map({"base_pose", "posture", "joints"});
  RobotState state = fallback;
  if (root.has("base_pose")) state.base_pose = root.at("base_pose").as_pose();
  if (root.has("posture")) {
    const common::YamlNode posture = root.at("posture");
    if (posture.is_scalar()) {
      try {
        state.q = named_posture(posture.as_string(), robot, tree);
      } catch (const std::invalid_argument& e) {
        posture.fail(e.what());
      }
    } else {
      std::vector<bool> seen(tree.num_actuated(), false);
      state.q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(tree.num_actuated()));
      apply_joint_map(posture, robot, state.q, &seen);
      for (std::size_t i = 0; i < seen.size(); ++i) {
        if (!seen[i])
          posture.fail("missing actuated joint '" + robot.actuated_joints[i] +
                       "' (a posture map gives every joint; use 'joints' for a partial override)");
      }
    }
  }
  if (static_cast<std::size_t>(state.q.size()) != tree.num_actuated()) {
    throw std::runtime_error(file.string() + ": the default state has " +
                             std::to_string(state.q.size()) + " joints, the robot " +
                             std::to_string(tree.num_actuated()));
  }
  if (root.has("joints")) apply_joint_map(root.at("joints"), robot, state.q, nullptr);
  return state;
}

std::vector<RobotState> load_run_csv(const std::filesystem::path& file,
                                     const robot::RobotModel& robot) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open run file");
  const std::size_t n_joints = robot.actuated_joints.size();
  const std::size_t n_columns = 8 + n_joints;
  std::vector<RobotState> states;
  std::string line;
  std::size_t line_no = 0;
  bool first_content = true;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++line_no;
    const std::string content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    const std::vector<std::string> fields = split(content);
    double first = 0.0;
    if (first_content && !parse_double(fields.front(), first)) {
      first_content = false;  // header
      if (fields.size() > 8) {
        if (fields.size() != n_columns) {
          fail("header names " + std::to_string(fields.size()) + " columns, expected " +
               std::to_string(n_columns) + " (t, base x y z, quaternion w x y z, " +
               std::to_string(n_joints) + " joints)");
        }
        for (std::size_t j = 0; j < n_joints; ++j) {
          if (trim(fields[8 + j]) != robot.actuated_joints[j]) {
            fail("column " + std::to_string(9 + j) + " is '" + trim(fields[8 + j]) +
                 "', expected joint '" + robot.actuated_joints[j] +
                 "' (the model's actuated order)");
          }
        }
      }
      continue;
    }
    first_content = false;
    if (fields.size() != n_columns) {
      fail(std::to_string(fields.size()) + " columns, expected " + std::to_string(n_columns) +
           " (t, base x y z, quaternion w x y z, " + std::to_string(n_joints) + " joints)");
    }
    std::vector<double> v(n_columns);
    for (std::size_t c = 0; c < n_columns; ++c) {
      if (!parse_double(fields[c], v[c]))
        fail("column " + std::to_string(c + 1) + ": '" + trim(fields[c]) +
             "' is not a finite number");
    }
    Eigen::Quaterniond quat(v[4], v[5], v[6], v[7]);
    if (std::abs(quat.norm() - 1.0) > 1e-3) {
      fail("columns 5-8: quaternion (w x y z) has norm " + std::to_string(quat.norm()) +
           ", expected 1");
    }
    RobotState state;
    state.t = v[0];
    if (!states.empty() && state.t < states.back().t) {
      fail("time " + std::to_string(state.t) + " s is before the previous row's " +
           std::to_string(states.back().t));
    }
    state.base_pose = Eigen::Isometry3d::Identity();
    state.base_pose.linear() = quat.normalized().toRotationMatrix();
    state.base_pose.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    state.q = Eigen::Map<const Eigen::VectorXd>(v.data() + 8, static_cast<Eigen::Index>(n_joints));
    states.push_back(std::move(state));
  }
  if (states.empty()) throw std::runtime_error(file.string() + ": no data rows");
  return states;
}

}  // namespace mindstep::render
