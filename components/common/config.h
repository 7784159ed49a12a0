#pragma once
// Strict YAML configuration: every component's configuration is a typed struct with defaults;
// a YAML file overrides fields, and an unknown or misspelled key is an error naming its path
// ("decoder.yaml: decoder.hysteresis.p_thres: unknown key (expected one of: p_thresh, ...)").
// Silent fallbacks hide typos in deployment files, so nothing is ignored.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace mindstep::common {

/// Thrown for any configuration problem; the message starts with "<file>: <key path>: ".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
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

/// Parses YAML text strictly: a syntax error names the line and column, a key given twice in one
/// mapping is an error naming its path and both lines. Throws ConfigError starting "<origin>: ".
YAML::Node parse_yaml(const std::string& text, const std::string& origin);

/// Applies "a.b.c=value" overrides (from --set on the command line) onto a YAML tree. An empty
/// value ("a.b.c=") unsets the key: the configuration's default applies again.
void apply_override(YAML::Node& root, const std::string& assignment);

// ---- implementation of the templates ----

template <typename T>
T ConfigNode::convert(const YAML::Node& n, const std::string& key) const {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    std::string got = n.IsScalar() ? "'" + n.Scalar() + "'" : (n.IsSequence() ? "a sequence" : "a mapping");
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
