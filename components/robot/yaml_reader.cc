#include "robot/yaml_reader.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mindstep::robot {

YamlNode YamlNode::load_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) {
    throw std::runtime_error(file.string() + ": cannot open file");
  }
  try {
    return YamlNode(YAML::Load(in), file.string(), "");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file.string() + ": invalid YAML: " + e.what());
  }
}

YamlNode::YamlNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

std::string YamlNode::where() const {
  std::string w = file_ + ": " + (path_.empty() ? std::string("(document)") : path_);
  if (node_.IsDefined() && node_.Mark().line >= 0) {
    w += " (line " + std::to_string(node_.Mark().line + 1) + ")";
  }
  return w;
}

void YamlNode::fail(const std::string& what) const {
  throw std::runtime_error(where() + ": " + what);
}

void YamlNode::expect_map(std::initializer_list<std::string_view> allowed) const {
  if (!node_.IsMap()) {
    fail("expected a map");
  }
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    bool known = false;
    for (std::string_view a : allowed) {
      known = known || (a == key);
    }
    if (!known) {
      std::string list;
      for (std::string_view a : allowed) {
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      const std::string child = path_.empty() ? key : path_ + "." + key;
      std::string line;
      if (kv.first.Mark().line >= 0) {
        line = " (line " + std::to_string(kv.first.Mark().line + 1) + ")";
      }
      throw std::runtime_error(file_ + ": " + child + line +
                               ": unknown key (expected one of: " + list + ")");
    }
  }
}

void YamlNode::expect_sequence() const {
  if (!node_.IsSequence()) {
    fail("expected a sequence");
  }
}

bool YamlNode::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

YamlNode YamlNode::at(const std::string& key) const {
  if (!node_.IsMap()) {
    fail("expected a map");
  }
  const std::string child = path_.empty() ? key : path_ + "." + key;
  YAML::Node n = node_[key];
  if (!n.IsDefined() || n.IsNull()) {
    throw std::runtime_error(file_ + ": " + child + ": missing (required in " +
                             (path_.empty() ? std::string("the document") : path_) + ")");
  }
  return YamlNode(n, file_, child);
}

YamlNode YamlNode::operator[](std::size_t index) const {
  return YamlNode(node_[index], file_, path_ + "[" + std::to_string(index) + "]");
}

double YamlNode::as_double() const {
  if (!node_.IsScalar()) {
    fail("expected a number");
  }
  double v = 0.0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("expected a number, got '" + node_.Scalar() + "'");
  }
  if (!std::isfinite(v)) {
    fail("expected a finite number, got '" + node_.Scalar() + "'");
  }
  return v;
}

double YamlNode::as_positive() const {
  const double v = as_double();
  if (!(v > 0.0)) {
    fail("expected a positive number, got " + node_.Scalar());
  }
  return v;
}

std::string YamlNode::as_string() const {
  if (!node_.IsScalar()) {
    fail("expected a string");
  }
  return node_.Scalar();
}

bool YamlNode::as_bool() const {
  if (!node_.IsScalar()) {
    fail("expected true or false");
  }
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    fail("expected true or false, got '" + node_.Scalar() + "'");
  }
}

namespace {
template <int N>
Eigen::Matrix<double, N, 1> read_fixed(const YamlNode& n) {
  if (!n.is_sequence() || n.size() != N) {
    n.fail("expected a sequence of " + std::to_string(N) + " numbers");
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) {
    v[i] = n[static_cast<std::size_t>(i)].as_double();
  }
  return v;
}
}  // namespace

Eigen::Vector3d YamlNode::as_vector3() const { return read_fixed<3>(*this); }
Eigen::Vector2d YamlNode::as_vector2() const { return read_fixed<2>(*this); }
Eigen::Vector4d YamlNode::as_vector4() const { return read_fixed<4>(*this); }

Eigen::Isometry3d YamlNode::as_pose() const {
  expect_map({"xyz", "rpy"});
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (has("xyz")) {
    pose.translation() = at("xyz").as_vector3();
  }
  if (has("rpy")) {
    pose.linear() = rotation_from_rpy(at("rpy").as_vector3());
  }
  return pose;
}

double YamlNode::get_double(const std::string& key, double fallback) const {
  return has(key) ? at(key).as_double() : fallback;
}

Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace mindstep::robot
