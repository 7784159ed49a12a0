#pragma once
// The one strict YAML reader of the project. Every component's configuration is a typed struct
// with defaults; a YAML file overrides fields, and an unknown or misspelled key is an error
// naming its path ("decoder.yaml: decoder.hysteresis.p_thres: unknown key (expected one of:
// p_thresh, ...)"). Silent fallbacks hide typos in deployment files, so nothing is ignored.
// ConfigNode reads configuration sections (see config_archive.h for the field lists); YamlNode
// walks free-form documents (robot manifests, scenes, plans). Both parse with parse_yaml (syntax
// errors with line and column, duplicate keys rejected) and throw ConfigError.

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/exit_code.h"

namespace mindstep::common {

/// Thrown for any configuration problem; the message starts with "<file>: <key path>: ".
class ConfigError : public InputError {
 public:
  using InputError::InputError;
};

/// A view on one YAML mapping that records which keys were read. Call finish() after reading
/// every field: it throws ConfigError for keys that nothing asked for.
class ConfigNode {
 public:
  ConfigNode(YAML::Node node, std::string file, std::string path);

  /// Loads a file; throws ConfigError naming the file on I/O or YAML syntax errors.
  static ConfigNode load_file(const std::filesystem::path& file);
  /// Parses YAML text (for tests and for settings passed on the command line).
  static ConfigNode load_string(const std::string& text, const std::string& origin = "<string>");

  /// The key is present with a value (a YAML null counts as absent: "not set, keep the default").
  bool has(const std::string& key) const;
  /// Marks `key` as known (so finish() accepts it) and returns has(key).
  bool take(const std::string& key);
  /// An input path as written in this node's file: relative paths are taken from the file's
  /// folder; as written when the node came from a string or the command line ("<...>", "cli").
  std::filesystem::path resolve_input(const std::filesystem::path& p) const;
  bool empty() const { return !node_ || node_.IsNull(); }

  /// Reads an optional field: leaves `value` (its default) unchanged when the key is absent.
  template <typename T>
  void get(const std::string& key, T& value);
  /// Reads a mandatory field.
  template <typename T>
  void require(const std::string& key, T& value);

  /// A nested mapping (an absent key yields an empty node, so defaults stay).
  ConfigNode child(const std::string& key);
  /// A sequence of mappings, each as a ConfigNode with path "key[i]".
  std::vector<ConfigNode> children(const std::string& key);

  /// Throws ConfigError listing unknown keys, with the keys that were expected.
  void finish() const;

  /// "<file>: <path>.<key>: " prefix for error messages about `key`.
  std::string where(const std::string& key = {}) const;

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& yaml() const { return node_; }

 private:
  template <typename T>
  T convert(const YAML::Node& n, const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string> known_;
};

/// Reads a whole file with parse_yaml; "<file>: cannot open file" when it cannot be read.
YAML::Node load_yaml_file(const std::filesystem::path& file);

/// Parses YAML text strictly: a syntax error names the line and column, a key given twice in one
/// mapping is an error naming its path and both lines. Throws ConfigError starting "<origin>: ".
YAML::Node parse_yaml(const std::string& text, const std::string& origin);

/// Applies "a.b.c=value" overrides (from --set on the command line) onto a YAML tree. An empty
/// value ("a.b.c=") unsets the key: the configuration's default applies again.
void apply_override(YAML::Node& root, const std::string& assignment);

/// A node of a free-form YAML document together with where it came from (file + path inside the
/// file), so that every accessor reports errors precisely: "<file>: <path> (line N): <what>".
/// Cheap to copy.
class YamlNode {
 public:
  /// Parses a whole file (load_yaml_file).
  static YamlNode load_file(const std::filesystem::path& file);

  YamlNode(YAML::Node node, std::string file, std::string path);

  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }
  /// Path inside the file, e.g. "bodies[1].pose"; empty for the document root.
  const std::string& path() const { return path_; }

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  std::size_t size() const { return node_.size(); }

  /// Throws unless the node is a map whose keys are all in `allowed`. The message lists the
  /// allowed keys.
  void expect_map(std::initializer_list<std::string_view> allowed) const;
  /// Throws unless the node is a sequence.
  void expect_sequence() const;

  bool has(const std::string& key) const;
  /// Child of a map; throws "<file>: <path>.<key>: missing" when absent.
  YamlNode at(const std::string& key) const;
  /// Element of a sequence (no bound check beyond yaml-cpp's: call size() first).
  YamlNode operator[](std::size_t index) const;

  double as_double() const;
  /// A finite double > 0.
  double as_positive() const;
  std::string as_string() const;
  bool as_bool() const;
  /// A sequence of exactly 3 numbers.
  Eigen::Vector3d as_vector3() const;
  /// A sequence of exactly 2 numbers.
  Eigen::Vector2d as_vector2() const;
  /// A sequence of exactly 4 numbers.
  Eigen::Vector4d as_vector4() const;
  /// A pose map {xyz: [x, y, z] (m), rpy: [roll, pitch, yaw] (rad, rotation_from_rpy)}; either
  /// key may be omitted (zero).
  Eigen::Isometry3d as_pose() const;

  /// Convenience: child value with a default when the key is absent.
  double get_double(const std::string& key, double fallback) const;

  /// "<file>: <path>: <what>" as a ConfigError.
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::string where() const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
};

/// The orientation convention of every pose in the YAML files, URDF's roll-pitch-yaw: fixed axes
/// X then Y then Z, R = Rz(yaw) * Ry(pitch) * Rx(roll) (angles in rad).
Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy);

// ---- implementation of the templates ----

template <typename T>
T ConfigNode::convert(const YAML::Node& n, const std::string& key) const {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    std::string got =
        n.IsScalar() ? "'" + n.Scalar() + "'" : (n.IsSequence() ? "a sequence" : "a mapping");
    throw ConfigError(where(key) + "cannot convert " + got + " to the expected type");
  }
}

template <typename T>
void ConfigNode::get(const std::string& key, T& value) {
  if (!take(key)) return;
  value = convert<T>(node_[key], key);
}

template <typename T>
void ConfigNode::require(const std::string& key, T& value) {
  if (!take(key)) {
    throw ConfigError(where(key) + "missing required key");
  }
  value = convert<T>(node_[key], key);
}

}  // namespace mindstep::common
