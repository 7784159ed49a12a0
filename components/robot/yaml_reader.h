#pragma once
// Strict reading of the model/scene YAML files: every error names the file and the path of the
// offending element inside it (e.g. "stair.yaml: bodies[1].halfextents: unknown key ...").
// Silent fallbacks would hide typos in deployment files, so unknown keys are errors.

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

namespace mindstep::robot {

/// A YAML node together with where it came from (file + path inside the file), so that every
/// accessor can report errors precisely. Cheap to copy.
class YamlNode {
 public:
  /// Parses a whole file. Throws std::runtime_error naming the file when it cannot be opened or
  /// is not valid YAML (with the parser's line/column).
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
  /// A pose map {xyz: [x, y, z] (m), rpy: [roll, pitch, yaw] (rad, URDF convention: fixed axes
  /// X then Y then Z, R = Rz(yaw) Ry(pitch) Rx(roll))}; either key may be omitted (zero).
  Eigen::Isometry3d as_pose() const;

  /// Convenience: child value with a default when the key is absent.
  double get_double(const std::string& key, double fallback) const;

  /// "<file>: <path>: <what>" as a std::runtime_error.
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::string where() const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
};

/// URDF roll-pitch-yaw to a rotation matrix: R = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy);

}  // namespace mindstep::robot
