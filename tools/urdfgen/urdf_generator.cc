#include "urdfgen/urdf_generator.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/config.h"

namespace mindstep::urdfgen {
namespace {

using common::YamlNode;

// Shortest decimal text that reads back to the same double; "-0" is written as "0".
std::string num(double v) {
  if (v == 0.0) {
    return "0";
  }
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

// For messages: 9 significant digits hide the rounding of sums.
std::string approx(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

std::string vec(const Eigen::Vector3d& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}

struct Shape {
  enum class Type { Box, Cylinder, Sphere } type = Type::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: full edge lengths, m
  double radius = 0.0;                             // m
  double length = 0.0;                             // cylinder length, m
  int axis = 2;                                    // cylinder axis in the link frame: 0 x, 1 y, 2 z
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();   // centre in the link frame, m
};

struct LinkSpec {
  std::string name;
  double mass = 0.0;
  Shape shape;
  std::string material;
};

struct JointSpec {
  std::string name;
  std::string parent;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower = 0.0, upper = 0.0, effort = 0.0, velocity = 0.0;
  double damping = 0.0, friction = 0.0;
  LinkSpec child;
};

Shape read_shape(const YamlNode& n) {
  n.expect_map({"type", "size", "radius", "length", "axis", "xyz"});
  Shape s;
  const std::string type = n.at("type").as_string();
  if (n.has("xyz")) {
    s.xyz = n.at("xyz").as_vector3();
  }
  auto forbid = [&](std::initializer_list<const char*> keys) {
    for (const char* k : keys) {
      if (n.has(k)) {
        n.at(k).fail("not allowed for a " + type);
      }
    }
  };
  if (type == "box") {
    forbid({"radius", "length", "axis"});
    s.type = Shape::Type::Box;
    s.size = n.at("size").as_vector3();
    if ((s.size.array() <= 0.0).any()) {
      n.at("size").fail("box edge lengths must be positive");
    }
  } else if (type == "cylinder") {
    forbid({"size"});
    s.type = Shape::Type::Cylinder;
    s.radius = n.at("radius").as_positive();
    s.length = n.at("length").as_positive();
    const std::string axis = n.at("axis").as_string();
    if (axis == "x") {
      s.axis = 0;
    } else if (axis == "y") {
      s.axis = 1;
    } else if (axis == "z") {
      s.axis = 2;
    } else {
      n.at("axis").fail("expected x, y or z, got '" + axis + "'");
    }
  } else if (type == "sphere") {
    forbid({"size", "length", "axis"});
    s.type = Shape::Type::Sphere;
    s.radius = n.at("radius").as_positive();
  } else {
    n.at("type").fail("expected box, cylinder or sphere, got '" + type + "'");
  }
  return s;
}

LinkSpec read_link(const YamlNode& n) {
  n.expect_map({"name", "mass", "shape", "material"});
  LinkSpec l;
  l.name = n.at("name").as_string();
  l.mass = n.at("mass").as_positive();
  l.shape = read_shape(n.at("shape"));
  l.material = n.at("material").as_string();
  return l;
}

// Principal moments of the solid primitive about its centre, in the link frame (the primitives
// are axis-aligned, so the tensor is diagonal).
Eigen::Vector3d principal_inertia(const LinkSpec& l) {
  const double m = l.mass;
  const Shape& s = l.shape;
  switch (s.type) {
    case Shape::Type::Box: {
      const Eigen::Vector3d d2 = s.size.cwiseProduct(s.size);
      return m / 12.0 * Eigen::Vector3d(d2.y() + d2.z(), d2.x() + d2.z(), d2.x() + d2.y());
    }
    case Shape::Type::Cylinder: {
      const double transverse = m * (3.0 * s.radius * s.radius + s.length * s.length) / 12.0;
      Eigen::Vector3d i = Eigen::Vector3d::Constant(transverse);
      i[s.axis] = 0.5 * m * s.radius * s.radius;
      return i;
    }
    case Shape::Type::Sphere:
      return Eigen::Vector3d::Constant(0.4 * m * s.radius * s.radius);
  }
  return Eigen::Vector3d::Zero();
}

void write_geometry(std::ostringstream& out, const Shape& s) {
  // URDF cylinders lie along their frame's z: rotate them onto the requested link axis.
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  if (s.type == Shape::Type::Cylinder && s.axis == 0) {
    rpy.y() = std::numbers::pi / 2.0;
  } else if (s.type == Shape::Type::Cylinder && s.axis == 1) {
    rpy.x() = -std::numbers::pi / 2.0;
  }
  out << "      <origin xyz=\"" << vec(s.xyz) << "\" rpy=\"" << vec(rpy) << "\"/>\n";
  out << "      <geometry>\n";
  switch (s.type) {
    case Shape::Type::Box:
      out << "        <box size=\"" << vec(s.size) << "\"/>\n";
      break;
    case Shape::Type::Cylinder:
      out << "        <cylinder radius=\"" << num(s.radius) << "\" length=\"" << num(s.length)
          << "\"/>\n";
      break;
    case Shape::Type::Sphere:
      out << "        <sphere radius=\"" << num(s.radius) << "\"/>\n";
      break;
  }
  out << "      </geometry>\n";
}

void write_link(std::ostringstream& out, const LinkSpec& l) {
  const Eigen::Vector3d inertia = principal_inertia(l);
  out << "  <link name=\"" << l.name << "\">\n";
  out << "    <inertial>\n";
  out << "      <origin xyz=\"" << vec(l.shape.xyz) << "\" rpy=\"0 0 0\"/>\n";
  out << "      <mass value=\"" << num(l.mass) << "\"/>\n";
  out << "      <inertia ixx=\"" << num(inertia.x()) << "\" ixy=\"0\" ixz=\"0\" iyy=\""
      << num(inertia.y()) << "\" iyz=\"0\" izz=\"" << num(inertia.z()) << "\"/>\n";
  out << "    </inertial>\n";
  out << "    <visual>\n";
  write_geometry(out, l.shape);
  out << "      <material name=\"" << l.material << "\"/>\n";
  out << "    </visual>\n";
  out << "    <collision>\n";
  write_geometry(out, l.shape);
  out << "    </collision>\n";
  out << "  </link>\n";
}

}  // namespace

std::string generate_urdf(const std::filesystem::path& params_yaml) {
  const YamlNode root = YamlNode::load_file(params_yaml);
  root.expect_map({"name", "total_mass", "materials", "root_link", "joints"});
  const std::string robot_name = root.at("name").as_string();
  const double total_mass = root.at("total_mass").as_positive();

  std::set<std::string> materials;
  std::vector<std::pair<std::string, Eigen::Vector4d>> material_list;
  const YamlNode mats = root.at("materials");
  mats.expect_sequence();
  for (std::size_t i = 0; i < mats.size(); ++i) {
    const YamlNode m = mats[i];
    m.expect_map({"name", "rgba"});
    const std::string name = m.at("name").as_string();
    const Eigen::Vector4d rgba = m.at("rgba").as_vector4();
    if ((rgba.array() < 0.0).any() || (rgba.array() > 1.0).any()) {
      m.at("rgba").fail("colour components must lie in [0, 1]");
    }
    if (!materials.insert(name).second) {
      m.at("name").fail("duplicate material '" + name + "'");
    }
    material_list.emplace_back(name, rgba);
  }

  const YamlNode root_node = root.at("root_link");
  const LinkSpec root_link = read_link(root_node);
  std::set<std::string> links{root_link.name};
  std::set<std::string> joint_names;
  auto check_material = [&](const LinkSpec& l, const YamlNode& n) {
    if (materials.count(l.material) == 0) {
      n.at("material").fail("unknown material '" + l.material + "'");
    }
  };
  check_material(root_link, root_node);
  double mass_sum = root_link.mass;

  std::vector<JointSpec> joints;
  const YamlNode jn = root.at("joints");
  jn.expect_sequence();
  for (std::size_t i = 0; i < jn.size(); ++i) {
    const YamlNode j = jn[i];
    j.expect_map({"name", "parent", "xyz", "axis", "limits", "dynamics", "child"});
    JointSpec s;
    s.name = j.at("name").as_string();
    if (!joint_names.insert(s.name).second) {
      j.at("name").fail("duplicate joint '" + s.name + "'");
    }
    s.parent = j.at("parent").as_string();
    if (links.count(s.parent) == 0) {
      j.at("parent").fail("unknown parent link '" + s.parent +
                          "' (parents must be declared first)");
    }
    if (j.has("xyz")) {
      s.xyz = j.at("xyz").as_vector3();
    }
    s.axis = j.at("axis").as_vector3();
    if (std::abs(s.axis.norm() - 1.0) > 1e-12) {
      j.at("axis").fail("joint axis must be a unit vector");
    }
    const YamlNode lim = j.at("limits");
    lim.expect_map({"lower", "upper", "effort", "velocity"});
    s.lower = lim.at("lower").as_double();
    s.upper = lim.at("upper").as_double();
    if (!(s.lower < s.upper)) {
      lim.fail("lower (" + num(s.lower) + ") must be below upper (" + num(s.upper) + ")");
    }
    s.effort = lim.at("effort").as_positive();
    s.velocity = lim.at("velocity").as_positive();
    const YamlNode dyn = j.at("dynamics");
    dyn.expect_map({"damping", "friction"});
    s.damping = dyn.at("damping").as_double();
    s.friction = dyn.at("friction").as_double();
    if (s.damping < 0.0 || s.friction < 0.0) {
      dyn.fail("damping and friction must be non-negative");
    }
    const YamlNode child = j.at("child");
    s.child = read_link(child);
    check_material(s.child, child);
    if (!links.insert(s.child.name).second) {
      child.at("name").fail("duplicate link '" + s.child.name + "'");
    }
    mass_sum += s.child.mass;
    joints.push_back(std::move(s));
  }
  if (std::abs(mass_sum - total_mass) > 1e-9) {
    root.at("total_mass")
        .fail("link masses sum to " + approx(mass_sum) + " kg, expected " + approx(total_mass) +
              " kg");
  }

  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n";
  out << "<!-- Generated by tools/urdfgen from models/hrp2/" << params_yaml.filename().string()
      << ". Do not edit: change the parameters and regenerate (see models/README.md). -->\n";
  out << "<robot name=\"" << robot_name << "\">\n";
  for (const auto& [name, rgba] : material_list) {
    out << "  <material name=\"" << name << "\">\n";
    out << "    <color rgba=\"" << num(rgba[0]) << " " << num(rgba[1]) << " " << num(rgba[2]) << " "
        << num(rgba[3]) << "\"/>\n";
    out << "  </material>\n";
  }
  write_link(out, root_link);
  for (const JointSpec& s : joints) {
    out << "  <joint name=\"" << s.name << "\" type=\"revolute\">\n";
    out << "    <parent link=\"" << s.parent << "\"/>\n";
    out << "    <child link=\"" << s.child.name << "\"/>\n";
    out << "    <origin xyz=\"" << vec(s.xyz) << "\" rpy=\"0 0 0\"/>\n";
    out << "    <axis xyz=\"" << vec(s.axis) << "\"/>\n";
    out << "    <limit lower=\"" << num(s.lower) << "\" upper=\"" << num(s.upper) << "\" effort=\""
        << num(s.effort) << "\" velocity=\"" << num(s.velocity) << "\"/>\n";
    out << "    <dynamics damping=\"" << num(s.damping) << "\" friction=\"" << num(s.friction)
        << "\"/>\n";
    out << "  </joint>\n";
    write_link(out, s.child);
  }
  out << "</robot>\n";
  return out.str();
}

}  // namespace mindstep::urdfgen
