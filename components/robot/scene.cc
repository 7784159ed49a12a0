#include "robot/scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

#include "common/config.h"

namespace mindstep::robot {

using common::YamlNode;

const SceneBody& Scene::body(const std::string& body_name) const {
  for (const SceneBody& b : bodies) {
    if (b.name == body_name) {
      return b;
    }
  }
  throw std::out_of_range("scene '" + name + "': no body named '" + body_name + "'");
}

const ContactSurface& Scene::surface(const std::string& surface_name) const {
  const ContactSurface* s = find_surface(surfaces, surface_name);
  if (s == nullptr) {
    throw std::out_of_range("scene '" + name + "': no surface named '" + surface_name + "'");
  }
  return *s;
}

Eigen::Isometry3d Scene::surface_in_world(const std::string& surface_name) const {
  const ContactSurface& s = surface(surface_name);
  return body(s.frame).pose * s.pose;
}

Eigen::Isometry3d Scene::goal_robot_surface_pose(const GoalContact& contact) const {
  // Robot surface z = -scene surface z (the two outward normals face each other); x turned by yaw.
  return surface_in_world(contact.scene_surface) *
         Eigen::Translation3d(contact.position.x(), contact.position.y(), 0.0) *
         Eigen::AngleAxisd(contact.yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX());
}

namespace {

std::map<std::string, double> read_posture(const YamlNode& n, const RobotModel& robot) {
  if (n.is_scalar()) {
    const std::string word = n.as_string();
    if (word != "half_sitting") {
      n.fail("expected \"half_sitting\" or a map joint name -> angle (rad), got '" + word + "'");
    }
    if (robot.half_sitting.empty()) {
      n.fail("robot '" + robot.name + "' has no half-sitting posture (no manifest)");
    }
    return robot.half_sitting;
  }
  if (!n.is_map()) {
    n.fail("expected \"half_sitting\" or a map joint name -> angle (rad)");
  }
  std::map<std::string, double> posture;
  for (const auto& kv : n.node()) {
    const std::string jname = kv.first.as<std::string>();
    const YamlNode value = n.at(jname);
    if (std::find(robot.actuated_joints.begin(), robot.actuated_joints.end(), jname) ==
        robot.actuated_joints.end()) {
      value.fail("'" + jname + "' is not an actuated joint of robot '" + robot.name + "'");
    }
    const double q = value.as_double();
    const JointInfo& j = robot.joint(jname);
    if (q < j.lower || q > j.upper) {
      value.fail("value " + std::to_string(q) + " rad is outside the joint limits [" +
                 std::to_string(j.lower) + ", " + std::to_string(j.upper) + "]");
    }
    posture[jname] = q;
  }
  for (const std::string& a : robot.actuated_joints) {
    if (posture.count(a) == 0) {
      n.fail("actuated joint '" + a + "' has no value");
    }
  }
  return posture;
}

}  // namespace

Scene load_scene(const std::filesystem::path& scene_yaml, const RobotModel& robot) {
  const YamlNode root = YamlNode::load_file(scene_yaml);
  root.expect_map({"name", "bodies", "surfaces", "robot", "goal"});
  Scene scene;
  scene.name = root.at("name").as_string();

  const YamlNode bodies = root.at("bodies");
  bodies.expect_sequence();
  std::set<std::string> body_names;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const YamlNode b = bodies[i];
    b.expect_map({"name", "half_extents", "pose", "rgb"});
    SceneBody body;
    body.name = b.at("name").as_string();
    if (!body_names.insert(body.name).second) {
      b.at("name").fail("duplicate body name '" + body.name + "'");
    }
    body.half_extents = b.at("half_extents").as_vector3();
    if (!(body.half_extents.array() > 0.0).all()) {
      b.at("half_extents").fail("half extents must be positive");
    }
    body.pose = b.at("pose").as_pose();
    if (b.has("rgb")) {
      body.rgb = b.at("rgb").as_vector3();
      if ((body.rgb.array() < 0.0).any() || (body.rgb.array() > 1.0).any()) {
        b.at("rgb").fail("colour components must lie in [0, 1]");
      }
    }
    scene.bodies.push_back(body);
  }

  const YamlNode surfaces = root.at("surfaces");
  surfaces.expect_sequence();
  std::set<std::string> surface_names;
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    ContactSurface s = read_surface(surfaces[i], "body", true);
    if (!surface_names.insert(s.name).second) {
      surfaces[i].at("name").fail("duplicate surface name '" + s.name + "'");
    }
    if (body_names.count(s.frame) == 0) {
      surfaces[i].at("body").fail("unknown body '" + s.frame + "'");
    }
    scene.surfaces.push_back(s);
  }

  const YamlNode r = root.at("robot");
  r.expect_map({"base_pose", "posture", "contacts"});
  scene.base_pose = r.at("base_pose").as_pose();
  scene.posture = read_posture(r.at("posture"), robot);

  // Contacts refer to one robot surface and one scene surface by name; a robot surface can hold
  // at most one contact at a time.
  auto check_pair = [&](const YamlNode& c, const std::string& rs, const std::string& ss,
                        std::set<std::string>& used) {
    if (find_surface(robot.surfaces, rs) == nullptr) {
      c.at("robot").fail("robot '" + robot.name + "' has no surface '" + rs + "'");
    }
    if (surface_names.count(ss) == 0) {
      c.at("scene").fail("unknown scene surface '" + ss + "'");
    }
    if (!used.insert(rs).second) {
      c.at("robot").fail("robot surface '" + rs + "' is already in contact");
    }
  };

  const YamlNode contacts = r.at("contacts");
  contacts.expect_sequence();
  std::set<std::string> used;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const YamlNode c = contacts[i];
    c.expect_map({"robot", "scene"});
    InitialContact ic{c.at("robot").as_string(), c.at("scene").as_string()};
    check_pair(c, ic.robot_surface, ic.scene_surface, used);
    scene.initial_contacts.push_back(ic);
  }

  if (root.has("goal")) {
    const YamlNode g = root.at("goal");
    g.expect_map({"contacts"});
    const YamlNode gc = g.at("contacts");
    gc.expect_sequence();
    std::set<std::string> goal_used;
    for (std::size_t i = 0; i < gc.size(); ++i) {
      const YamlNode c = gc[i];
      c.expect_map({"robot", "scene", "xy", "yaw"});
      GoalContact goal;
      goal.robot_surface = c.at("robot").as_string();
      goal.scene_surface = c.at("scene").as_string();
      check_pair(c, goal.robot_surface, goal.scene_surface, goal_used);
      goal.position = c.at("xy").as_vector2();
      goal.yaw = c.get_double("yaw", 0.0);
      const ContactSurface& s = scene.surface(goal.scene_surface);
      if (std::abs(goal.position.x()) > s.half_x || std::abs(goal.position.y()) > s.half_y) {
        c.at("xy").fail("position lies outside scene surface '" + s.name + "' (half sizes " +
                        std::to_string(s.half_x) + " x " + std::to_string(s.half_y) + ")");
      }
      scene.goal_contacts.push_back(goal);
    }
  }
  return scene;
}

}  // namespace mindstep::robot
