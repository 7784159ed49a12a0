#include "robot/robot_model.h"

#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/config.h"
#include "robot/urdf_validation.h"
#include "robot/xml_line.h"

namespace mindstep::robot {

using common::YamlNode;
namespace {

std::string read_text(const std::filesystem::path& file, const std::string& what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw std::runtime_error(file.string() + ": cannot open " + what);
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// urdfdom keeps joints in a name-sorted map, so the document order (= the wire order of q) and a
// precise report of missing limits come from a direct read of the XML.
std::vector<std::string> check_xml_and_joint_order(const std::string& text,
                                                   const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(file + ": invalid XML at line " + std::to_string(doc.ErrorLineNum()) +
                             ": " + doc.ErrorStr());
  }
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) {
    throw std::runtime_error(file + ": no <robot> element");
  }
  std::vector<std::string> order;
  for (const tinyxml2::XMLElement* j = robot->FirstChildElement("joint"); j != nullptr;
       j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    const char* type = j->Attribute("type");
    if (name == nullptr || type == nullptr) {
      throw std::runtime_error(file + ": <joint> at " + line_of(j) +
                               ": missing 'name' or 'type' attribute");
    }
    const std::string t = type;
    const std::string where = file + ": joint '" + name + "' (" + line_of(j) + ")";
    if (t == "floating" || t == "planar") {
      throw std::runtime_error(where + ": type '" + t +
                               "' is not supported (the floating base is implicit at the root)");
    }
    if (t == "revolute" || t == "prismatic") {
      const tinyxml2::XMLElement* limit = j->FirstChildElement("limit");
      if (limit == nullptr) {
        throw std::runtime_error(where + ": " + t + " joint without <limit>");
      }
      for (const char* attr : {"lower", "upper", "effort", "velocity"}) {
        if (limit->Attribute(attr) == nullptr) {
          throw std::runtime_error(where + ": <limit> without '" + attr + "'");
        }
      }
      if (!(limit->DoubleAttribute("lower") < limit->DoubleAttribute("upper"))) {
        throw std::runtime_error(where + ": <limit> lower (" + limit->Attribute("lower") +
                                 ") must be below upper (" + limit->Attribute("upper") + ")");
      }
    }
    order.emplace_back(name);
  }
  return order;
}

void check_surfaces(const RobotModel& model, const std::string& source) {
  std::set<std::string> names;
  for (const ContactSurface& s : model.surfaces) {
    const std::string where = source + ": surface '" + s.name + "'";
    if (s.name.empty()) {
      throw std::runtime_error(source + ": a surface has an empty name");
    }
    if (!names.insert(s.name).second) {
      throw std::runtime_error(where + ": duplicate surface name");
    }
    if (!model.has_link(s.frame)) {
      throw std::runtime_error(where + ": link '" + s.frame + "' is not in " +
                               model.urdf_path.string());
    }
    if (!(s.half_x > 0.0) || !(s.half_y > 0.0)) {
      throw std::runtime_error(where + ": half sizes must be positive, got (" +
                               std::to_string(s.half_x) + ", " + std::to_string(s.half_y) + ")");
    }
  }
}

}  // namespace

Eigen::Isometry3d pose_from_urdf(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

double RobotModel::total_mass() const {
  double m = 0.0;
  std::vector<urdf::LinkSharedPtr> links;
  urdf->getLinks(links);
  for (const auto& l : links) {
    if (l->inertial) {
      m += l->inertial->mass;
    }
  }
  return m;
}

const std::string& RobotModel::root_link() const { return urdf->getRoot()->name; }

bool RobotModel::has_link(const std::string& link) const { return urdf->getLink(link) != nullptr; }

const JointInfo& RobotModel::joint(const std::string& joint_name) const {
  for (const JointInfo& j : joints) {
    if (j.name == joint_name) {
      return j;
    }
  }
  throw std::out_of_range("robot '" + name + "': no joint named '" + joint_name + "'");
}

std::size_t RobotModel::actuated_index(const std::string& joint_name) const {
  for (std::size_t i = 0; i < actuated_joints.size(); ++i) {
    if (actuated_joints[i] == joint_name) {
      return i;
    }
  }
  throw std::out_of_range("robot '" + name + "': '" + joint_name + "' is not an actuated joint");
}

const ContactSurface& RobotModel::surface(const std::string& surface_name) const {
  const ContactSurface* s = find_surface(surfaces, surface_name);
  if (s == nullptr) {
    throw std::out_of_range("robot '" + name + "': no contact surface named '" + surface_name +
                            "'");
  }
  return *s;
}

Eigen::VectorXd RobotModel::half_sitting_vector() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(actuated_joints.size()));
  for (std::size_t i = 0; i < actuated_joints.size(); ++i) {
    const auto it = half_sitting.find(actuated_joints[i]);
    if (it != half_sitting.end()) {
      q[static_cast<Eigen::Index>(i)] = it->second;
    }
  }
  return q;
}

RobotModel load_robot_urdf(const std::filesystem::path& urdf_file,
                           std::vector<ContactSurface> surfaces, const UrdfOptions& options) {
  const std::string file = urdf_file.string();
  const std::string text = validate_urdf(read_text(urdf_file, "URDF"), urdf_file, options);
  const std::vector<std::string> order = check_xml_and_joint_order(text, file);

  urdf::ModelInterfaceSharedPtr parsed = urdf::parseURDF(text);
  if (!parsed) {
    throw std::runtime_error(file + ": urdfdom rejected the URDF (see its messages on stderr)");
  }

  RobotModel model;
  model.name = parsed->getName();
  model.urdf_path = urdf_file;
  model.urdf = parsed;
  for (const std::string& jname : order) {
    const urdf::JointConstSharedPtr uj = parsed->getJoint(jname);
    if (!uj) {
      throw std::runtime_error(file + ": joint '" + jname + "' was not kept by urdfdom");
    }
    JointInfo j;
    j.name = uj->name;
    j.parent_link = uj->parent_link_name;
    j.child_link = uj->child_link_name;
    j.origin = pose_from_urdf(uj->parent_to_joint_origin_transform);
    switch (uj->type) {
      case urdf::Joint::REVOLUTE:
        j.type = JointInfo::Type::Revolute;
        break;
      case urdf::Joint::CONTINUOUS:
        j.type = JointInfo::Type::Continuous;
        break;
      case urdf::Joint::PRISMATIC:
        j.type = JointInfo::Type::Prismatic;
        break;
      case urdf::Joint::FIXED:
        j.type = JointInfo::Type::Fixed;
        break;
      default:
        throw std::runtime_error(file + ": joint '" + jname + "': unsupported joint type");
    }
    if (j.type != JointInfo::Type::Fixed) {
      const Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
      if (!(axis.norm() > 1e-9)) {
        throw std::runtime_error(file + ": joint '" + jname + "': zero axis");
      }
      j.axis = axis.normalized();
    }
    if (uj->limits) {
      j.lower = uj->limits->lower;
      j.upper = uj->limits->upper;
      j.effort = uj->limits->effort;
      j.velocity = uj->limits->velocity;
    }
    if (j.type == JointInfo::Type::Continuous) {
      j.lower = -std::numeric_limits<double>::infinity();
      j.upper = std::numeric_limits<double>::infinity();
    }
    if (uj->dynamics) {
      j.damping = uj->dynamics->damping;
      j.friction = uj->dynamics->friction;
    }
    if (uj->mimic) {
      j.mimic = Mimic{uj->mimic->joint_name, uj->mimic->multiplier, uj->mimic->offset};
    }
    model.joints.push_back(std::move(j));
  }
  for (const JointInfo& j : model.joints) {
    if (!j.mimic) {
      if (j.type != JointInfo::Type::Fixed) {
        model.actuated_joints.push_back(j.name);
      }
      continue;
    }
    const auto src = std::find_if(model.joints.begin(), model.joints.end(),
                                  [&](const JointInfo& o) { return o.name == j.mimic->joint; });
    const std::string where =
        file + ": joint '" + j.name + "': <mimic joint=\"" + j.mimic->joint + "\">";
    if (src == model.joints.end()) {
      throw std::runtime_error(where + ": no such joint");
    }
    if (src->mimic || src->type == JointInfo::Type::Fixed) {
      throw std::runtime_error(where + ": the mimicked joint must be an independent moving joint");
    }
  }
  model.surfaces = std::move(surfaces);
  check_surfaces(model, file);
  return model;
}

RobotModel load_robot(const std::filesystem::path& manifest_yaml) {
  const YamlNode root = YamlNode::load_file(manifest_yaml);
  root.expect_map(
      {"name", "urdf", "surfaces", "half_sitting", "self_collision_pairs", "repair_inertia"});
  const std::filesystem::path dir = manifest_yaml.parent_path();
  const YamlNode urdf_node = root.at("urdf");
  const std::filesystem::path urdf_file = dir / urdf_node.as_string();
  if (!std::filesystem::exists(urdf_file)) {
    urdf_node.fail("URDF file " + urdf_file.string() + " does not exist");
  }
  std::vector<ContactSurface> surfaces;
  std::filesystem::path surfaces_file;
  if (root.has("surfaces")) {
    const YamlNode sn = root.at("surfaces");
    surfaces_file = dir / sn.as_string();
    if (!std::filesystem::exists(surfaces_file)) {
      sn.fail("surface file " + surfaces_file.string() + " does not exist");
    }
    surfaces = load_robot_surfaces(surfaces_file);
  }
  UrdfOptions urdf_options;
  if (root.has("repair_inertia")) {
    urdf_options.repair_inertia = root.at("repair_inertia").as_bool();
  }
  RobotModel model = load_robot_urdf(urdf_file, {}, urdf_options);
  model.surfaces = std::move(surfaces);
  check_surfaces(model, surfaces_file.string());
  model.name = root.at("name").as_string();

  if (root.has("half_sitting")) {
    const YamlNode hs = root.at("half_sitting");
    hs.expect_map({"base_height", "joints"});
    model.half_sitting_base_height = hs.at("base_height").as_positive();
    const YamlNode jn = hs.at("joints");
    if (!jn.is_map()) {
      jn.fail("expected a map joint name -> angle (rad)");
    }
    for (const auto& kv : jn.node()) {
      const std::string jname = kv.first.as<std::string>();
      const YamlNode value = jn.at(jname);
      const auto it = std::find(model.actuated_joints.begin(), model.actuated_joints.end(), jname);
      if (it == model.actuated_joints.end()) {
        value.fail("'" + jname + "' is not an actuated joint of " + urdf_file.string());
      }
      const double q = value.as_double();
      const JointInfo& j = model.joint(jname);
      if (q < j.lower || q > j.upper) {
        value.fail("value " + std::to_string(q) + " rad is outside the joint limits [" +
                   std::to_string(j.lower) + ", " + std::to_string(j.upper) + "]");
      }
      model.half_sitting[jname] = q;
    }
    for (const std::string& a : model.actuated_joints) {
      if (model.half_sitting.count(a) == 0) {
        jn.fail("actuated joint '" + a + "' has no half-sitting value");
      }
    }
  }

  if (root.has("self_collision_pairs")) {
    const YamlNode pairs = root.at("self_collision_pairs");
    pairs.expect_sequence();
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const YamlNode p = pairs[i];
      if (!p.is_sequence() || p.size() != 2) {
        p.fail("expected a pair [link_a, link_b]");
      }
      const std::string a = p[0].as_string();
      const std::string b = p[1].as_string();
      for (const auto& [link, node] : {std::pair{a, p[0]}, std::pair{b, p[1]}}) {
        if (!model.has_link(link)) {
          node.fail("link '" + link + "' is not in " + urdf_file.string());
        }
      }
      if (a == b) {
        p.fail("a link cannot collide with itself");
      }
      model.self_collision_pairs.emplace_back(a, b);
    }
  }
  return model;
}

}  // namespace mindstep::robot
