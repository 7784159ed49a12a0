#include "common/config.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace mindstep::common {

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw ConfigError(file_ + ": " + (path_.empty() ? std::string("<root>") : path_) +
                      ": expected a mapping of keys to values");
  }
}

YAML::Node load_yaml_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string() + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_yaml(ss.str(), file.string());
}

ConfigNode ConfigNode::load_file(const std::filesystem::path& file) {
  return ConfigNode(load_yaml_file(file), file.string(), "");
}

ConfigNode ConfigNode::load_string(const std::string& text, const std::string& origin) {
  return ConfigNode(parse_yaml(text, origin), origin, "");
}

namespace {

// yaml-cpp keeps both entries of a key given twice and answers lookups with the first: a
// deployment file's later correction would be silently ignored.
void check_duplicate_keys(const YAML::Node& node, const std::string& origin,
                          const std::string& path) {
  if (node.IsMap()) {
    std::map<std::string, int> lines;
    for (const auto& kv : node) {
      const std::string key =
          kv.first.IsScalar() ? kv.first.Scalar() : std::string("<complex key>");
      const std::string child = path.empty() ? key : path + "." + key;
      const int line = kv.first.Mark().line + 1;
      const auto [it, fresh] = lines.emplace(key, line);
      if (!fresh) {
        throw ConfigError(origin + ": " + child + ": duplicate key (lines " +
                          std::to_string(it->second) + " and " + std::to_string(line) + ")");
      }
      check_duplicate_keys(kv.second, origin, child);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      check_duplicate_keys(node[i], origin, path + "[" + std::to_string(i) + "]");
    }
  }
}

}  // namespace

YAML::Node parse_yaml(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(origin + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) +
                      ", column " + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  check_duplicate_keys(root, origin, "");
  return root;
}

bool ConfigNode::has(const std::string& key) const {
  if (!node_ || !node_.IsMap()) return false;
  const YAML::Node n = node_[key];
  return n.IsDefined() && !n.IsNull();
}

bool ConfigNode::take(const std::string& key) {
  known_.insert(key);
  return has(key);
}

std::filesystem::path ConfigNode::resolve_input(const std::filesystem::path& p) const {
  if (p.empty() || !p.is_relative() || file_.empty() || file_.front() == '<' || file_ == "cli")
    return p;
  return std::filesystem::path(file_).parent_path() / p;
}

ConfigNode ConfigNode::child(const std::string& key) {
  known_.insert(key);
  const std::string p = path_.empty() ? key : path_ + "." + key;
  if (!has(key)) return ConfigNode(YAML::Node(), file_, p);
  return ConfigNode(node_[key], file_, p);
}

std::vector<ConfigNode> ConfigNode::children(const std::string& key) {
  known_.insert(key);
  std::vector<ConfigNode> out;
  if (!has(key)) return out;
  YAML::Node seq = node_[key];
  if (!seq.IsSequence()) throw ConfigError(where(key) + "expected a sequence");
  const std::string p = path_.empty() ? key : path_ + "." + key;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    out.emplace_back(seq[i], file_, p + "[" + std::to_string(i) + "]");
  }
  return out;
}

void ConfigNode::finish() const {
  if (!node_ || !node_.IsMap()) return;
  std::vector<std::string> unknown;
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    if (!known_.count(k)) unknown.push_back(k);
  }
  if (unknown.empty()) return;
  std::string expected;
  for (const auto& k : known_) expected += (expected.empty() ? "" : ", ") + k;
  std::string msg = where(unknown.front()) + "unknown key";
  if (unknown.size() > 1) {
    msg += " (and " + std::to_string(unknown.size() - 1) + " more:";
    for (std::size_t i = 1; i < unknown.size(); ++i) msg += " " + unknown[i];
    msg += ")";
  }
  msg += " (expected one of: " + expected + ")";
  throw ConfigError(msg);
}

std::string ConfigNode::where(const std::string& key) const {
  std::string p = path_;
  if (!key.empty()) p = p.empty() ? key : p + "." + key;
  return file_ + ": " + (p.empty() ? std::string("<root>") : p) + ": ";
}

void apply_override(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set '" + assignment + "': expected key.path=value");
  }
  const std::string path = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) {
    if (part.empty()) throw ConfigError("--set '" + assignment + "': empty key in path");
    parts.push_back(part);
  }
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (!next || next.IsNull()) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[parts[i]];
    } else if (!next.IsMap()) {
      throw ConfigError("--set '" + assignment + "': '" + parts[i] + "' is not a mapping");
    }
    chain.push_back(next);
  }
  YAML::Node v;
  if (value.empty()) {
    // "key=" means "not set": yaml-cpp would read the empty text as null, which its string
    // conversion turns into the word "null" (a plan file named "null").
    v = YAML::Node(YAML::NodeType::Null);
  } else {
    try {
      v = YAML::Load(value);
    } catch (const YAML::Exception&) {
      v = YAML::Node(value);
    }
  }
  chain.back()[parts.back()] = v;
}

YamlNode YamlNode::load_file(const std::filesystem::path& file) {
  return YamlNode(load_yaml_file(file), file.string(), "");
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

void YamlNode::fail(const std::string& what) const { throw ConfigError(where() + ": " + what); }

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
      throw ConfigError(file_ + ": " + child + line + ": unknown key (expected one of: " + list +
                        ")");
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
    throw ConfigError(file_ + ": " + child + ": missing (required in " +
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

}  // namespace mindstep::common
