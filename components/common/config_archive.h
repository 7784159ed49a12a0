#pragma once
// One list of fields per configuration struct (the Serialize(Archive*) pattern of Drake's YAML
// archives): a struct declares each field once,
//
//   template <class Archive>
//   void Serialize(Archive* a) {
//     a->Visit("duration_s", &duration_s, "simulated time to run, s; 0: until stopped",
//              common::Range::at_least(0));
//     a->Visit("robot", &robot, "robot manifest", common::Required{}, common::InputPath{});
//   }
//
// and from that one list come strict loading (unknown, mistyped, non-finite, out-of-range or
// missing values are ConfigErrors naming the file and the key path), the --help listing of every
// key with its default and doc string, and the dump of the effective configuration as YAML.
// A struct that cannot hold a member Serialize (a core struct that knows nothing of files) gets a
// free `template <class Archive> void Serialize(Archive*, T&)` in its own namespace.
//
// Field types: bool, integers, floating point, std::string, std::filesystem::path, enums (with
// Choices), std::optional of any of these or of a struct, std::vector of scalars or of structs,
// std::map<std::string, std::string>, fixed-size Eigen vectors of doubles, nested structs.
// A YAML null (`key:` or `--set key=`) means "not set": the field keeps its default.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <charconv>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/config.h"

namespace mindstep::common {

/// Bounds of a numeric field. Values are checked as doubles; NaN and infinities are always
/// rejected, range or not.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  ///< lo itself excluded
  bool hi_open = false;  ///< hi itself excluded
  std::string wording;   ///< what errors say is expected; empty: built from the bounds

  static Range at_least(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), false, false, {}};
  }
  static Range above(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), true, false, {}};
  }
  static Range between(double lo, double hi) { return {lo, hi, false, false, {}}; }
  static Range above_at_most(double lo, double hi) { return {lo, hi, true, false, {}}; }
  /// The same bounds, with errors saying "expected <text>".
  Range expect(std::string text) const {
    Range r = *this;
    r.wording = std::move(text);
    return r;
  }

  bool contains(double v) const;
  /// ">= 0", "> 0", "in [0, 1]", "in (0, 1]", or the wording.
  std::string describe() const;
};

/// The key must be given (no default applies).
struct Required {};

/// A path read from a file is relative to that file's folder (inputs: models, plans, scripts);
/// without it a path is taken as written (outputs: relative to the working directory).
struct InputPath {};

/// The names an enum field is written as.
template <class E>
struct Choices {
  std::vector<std::pair<std::string, E>> names;

  /// "a or b", "a, b or c".
  std::string describe() const {
    std::string s;
    for (std::size_t i = 0; i < names.size(); ++i) {
      s += (i == 0 ? "" : (i + 1 == names.size() ? " or " : ", ")) + names[i].first;
    }
    return s;
  }
};

/// Declares a field by its member name: a->Visit(MINDSTEP_NVP(duration_s), "doc", ...).
#define MINDSTEP_NVP(field) #field, &field

namespace archive_detail {

template <class A, class T>
concept HasMemberSerialize = requires(A* a, T& t) {
  t.Serialize(a);
};
template <class A, class T>
concept HasFreeSerialize = requires(A* a, T& t) {
  Serialize(a, t);
};
template <class A, class T>
concept Serializable = HasMemberSerialize<A, T> || HasFreeSerialize<A, T>;

template <class A, class T>
void serialize_fields(A* a, T& t) {
  if constexpr (HasMemberSerialize<A, T>) {
    t.Serialize(a);
  } else {
    Serialize(a, t);
  }
}

struct NoElement {};
template <class T>
struct IsVector : std::false_type {
  using Element = NoElement;
};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {
  using Element = T;
};
template <class T>
struct IsOptional : std::false_type {
  using Element = NoElement;
};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {
  using Element = T;
};
template <class T>
struct IsFixedVector : std::false_type {};
template <int N>
struct IsFixedVector<Eigen::Matrix<double, N, 1>> : std::bool_constant<(N > 0)> {};

/// The options of one Visit call, gathered.
template <class T>
struct Options {
  std::string doc;
  std::optional<Range> range;
  bool required = false;
  bool input_path = false;
  const void* choices = nullptr;  // Choices<E>* of the field's (element) enum type

  void add(const Range& r) { range = r; }
  void add(Required) { required = true; }
  void add(InputPath) { input_path = true; }
  template <class E>
  void add(const Choices<E>& c) {
    choices = &c;
  }
};

template <class T, class... O>
Options<T> gather(const char* doc, const O&... opts) {
  Options<T> o;
  o.doc = doc;
  (o.add(opts), ...);
  return o;
}

/// What a value of T is called in "cannot convert 'x' to <...>".
template <class T>
std::string type_name() {
  if constexpr (std::is_same_v<T, bool>)
    return "true or false";
  else if constexpr (std::is_integral_v<T> && std::is_unsigned_v<T>)
    return "a non-negative integer";
  else if constexpr (std::is_integral_v<T>)
    return "an integer";
  else if constexpr (std::is_floating_point_v<T>)
    return "a number";
  else if constexpr (std::is_enum_v<T>)
    return "a name";
  else if constexpr (std::is_same_v<T, std::filesystem::path>)
    return "a path";
  else
    return "a string";
}

/// "'<scalar>'", "a sequence" or "a mapping", for error messages.
std::string describe_node(const YAML::Node& n);

/// Converts a scalar to T (bool, integer, floating point, string, path, enum); throws ConfigError
/// starting with `where` (that is "<file>: <path>: ").
template <class T>
T decode_scalar(const YAML::Node& n, const std::string& where, const Options<T>& o) {
  if (!n.IsScalar())
    throw ConfigError(where + "cannot convert " + describe_node(n) + " to " + type_name<T>());
  const std::string& text = n.Scalar();
  const std::string quoted = "'" + text + "'";
  auto check_range = [&](double v) {
    if (!std::isfinite(v)) {
      throw ConfigError(where + quoted + ": expected " +
                        (o.range ? o.range->describe() : "a finite number"));
    }
    if (o.range && !o.range->contains(v))
      throw ConfigError(where + quoted + ": expected " + o.range->describe());
  };
  if constexpr (std::is_enum_v<T>) {
    const auto* c = static_cast<const Choices<T>*>(o.choices);
    for (const auto& [name, value] : c->names) {
      if (name == text) return value;
    }
    throw ConfigError(where + quoted + ": expected " + c->describe());
  } else if constexpr (std::is_same_v<T, bool>) {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      throw ConfigError(where + "cannot convert " + quoted + " to " + type_name<T>());
    }
  } else if constexpr (std::is_integral_v<T>) {
    T v{};
    try {
      if constexpr (std::is_unsigned_v<T>) {
        if (!text.empty() && text.front() == '-') {
          // Negative is a range error, not a type error: "-1" is an integer.
          (void)n.as<long long>();
          throw ConfigError(where + quoted + ": expected " +
                            (o.range ? o.range->describe() : ">= 0"));
        }
        const unsigned long long wide = n.as<unsigned long long>();
        if (wide > std::numeric_limits<T>::max()) throw YAML::BadConversion(n.Mark());
        v = static_cast<T>(wide);
      } else {
        const long long wide = n.as<long long>();
        if (wide < std::numeric_limits<T>::min() || wide > std::numeric_limits<T>::max()) {
          throw YAML::BadConversion(n.Mark());
        }
        v = static_cast<T>(wide);
      }
    } catch (const YAML::Exception&) {
      throw ConfigError(where + "cannot convert " + quoted + " to " + type_name<T>());
    }
    check_range(static_cast<double>(v));
    return v;
  } else if constexpr (std::is_floating_point_v<T>) {
    T v{};
    try {
      v = n.as<T>();
    } catch (const YAML::Exception&) {
      throw ConfigError(where + "cannot convert " + quoted + " to " + type_name<T>());
    }
    check_range(static_cast<double>(v));
    return v;
  } else {
    return T(text);
  }
}

template <class T>
YAML::Node encode_scalar(const T& v, const Options<T>& o) {
  if constexpr (std::is_enum_v<T>) {
    if (const auto* c = static_cast<const Choices<T>*>(o.choices)) {
      for (const auto& [name, value] : c->names) {
        if (value == v) return YAML::Node(name);
      }
    }
    return YAML::Node(static_cast<long long>(v));
  } else if constexpr (std::is_same_v<T, std::filesystem::path>) {
    return YAML::Node(v.string());
  } else if constexpr (std::is_floating_point_v<T>) {
    // The shortest text that reads back to the same double ("0.7", not "0.69999999999999996").
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return YAML::Node(std::string(buf, r.ptr));
  } else if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    // yaml-cpp writes (unsigned) char-sized integers as characters; widen everything.
    if constexpr (std::is_unsigned_v<T>)
      return YAML::Node(static_cast<unsigned long long>(v));
    else
      return YAML::Node(static_cast<long long>(v));
  } else {
    return YAML::Node(v);
  }
}

template <class T>
constexpr bool kScalar = std::is_arithmetic_v<T> || std::is_enum_v<T> ||
                         std::is_same_v<T, std::string> || std::is_same_v<T, std::filesystem::path>;

}  // namespace archive_detail

/// Reads fields from one YAML mapping (a ConfigNode) into a struct.
class LoadArchive {
 public:
  explicit LoadArchive(ConfigNode& node) : node_(node) {}

  template <class T, class... O>
  void Visit(const char* name, T* value, const char* doc = "", const O&... opts) {
    read(name, *value, archive_detail::gather<T>(doc, opts...));
  }

  /// A nested mapping whose fields `visit(archive)` declares (for a section that gathers fields
  /// of several structs).
  template <class F>
  void Section(const char* name, const char* /*doc*/, F&& visit) {
    ConfigNode child = node_.child(name);
    LoadArchive a(child);
    visit(&a);
    a.finish();
  }

  /// Unknown keys first (a misspelt key is reported as such, not as the required key it should
  /// have been), then the first missing required key.
  void finish() const;

 private:
  template <class T>
  void read(const std::string& name, T& value, const archive_detail::Options<T>& o) {
    using namespace archive_detail;
    if (!node_.take(name)) {
      if (o.required && missing_.empty()) missing_ = name;
      return;
    }
    const YAML::Node n = node_.yaml()[name];
    const std::string where = node_.where(name);
    if constexpr (Serializable<LoadArchive, T>) {
      ConfigNode child = node_.child(name);
      LoadArchive a(child);
      serialize_fields(&a, value);
      a.finish();
    } else if constexpr (IsOptional<T>::value) {
      using E = typename IsOptional<T>::Element;
      E element{};
      if constexpr (Serializable<LoadArchive, E>) {
        ConfigNode child = node_.child(name);
        LoadArchive a(child);
        serialize_fields(&a, element);
        a.finish();
      } else {
        Options<E> eo;
        eo.range = o.range;
        eo.input_path = o.input_path;
        eo.choices = o.choices;
        element = decode(n, where, eo);
      }
      value = std::move(element);
    } else if constexpr (IsVector<T>::value) {
      using E = typename IsVector<T>::Element;
      T out;
      if constexpr (Serializable<LoadArchive, E>) {
        for (ConfigNode& child : node_.children(name)) {
          LoadArchive a(child);
          E element{};
          serialize_fields(&a, element);
          a.finish();
          out.push_back(std::move(element));
        }
      } else {
        if (!n.IsSequence()) throw ConfigError(where + "expected a sequence");
        Options<E> eo;
        eo.range = o.range;
        eo.input_path = o.input_path;
        eo.choices = o.choices;
        const std::string path = node_.path().empty() ? name : node_.path() + "." + name;
        for (std::size_t i = 0; i < n.size(); ++i) {
          out.push_back(
              decode(n[i], node_.file() + ": " + path + "[" + std::to_string(i) + "]: ", eo));
        }
      }
      value = std::move(out);
    } else if constexpr (std::is_same_v<T, std::map<std::string, std::string>>) {
      if (!n.IsMap()) throw ConfigError(where + "expected a mapping of names to strings");
      T out;
      for (const auto& kv : n) {
        if (!kv.second.IsScalar()) {
          throw ConfigError(where + kv.first.Scalar() + ": cannot convert " +
                            describe_node(kv.second) + " to a string");
        }
        out[kv.first.Scalar()] = kv.second.Scalar();
      }
      value = std::move(out);
    } else if constexpr (IsFixedVector<T>::value) {
      if (!n.IsSequence() || n.size() != static_cast<std::size_t>(T::RowsAtCompileTime)) {
        throw ConfigError(
            where + "expected a sequence of " + std::to_string(T::RowsAtCompileTime) +
            " numbers, got " +
            (n.IsSequence() ? std::to_string(n.size()) + " elements" : describe_node(n)));
      }
      Options<double> eo;
      eo.range = o.range;
      for (int i = 0; i < T::RowsAtCompileTime; ++i) {
        value[i] = decode_scalar<double>(n[static_cast<std::size_t>(i)], where, eo);
      }
    } else {
      static_assert(kScalar<T>, "unsupported configuration field type");
      value = decode(n, where, o);
    }
  }

  template <class T>
  T decode(const YAML::Node& n, const std::string& where,
           const archive_detail::Options<T>& o) const {
    if constexpr (std::is_enum_v<T>) {
      if (o.choices == nullptr)
        throw ConfigError(where + "internal: enum field declared without Choices");
    }
    T v = archive_detail::decode_scalar<T>(n, where, o);
    if constexpr (std::is_same_v<T, std::filesystem::path>) {
      if (o.input_path) v = node_.resolve_input(v);
    }
    return v;
  }

  ConfigNode& node_;
  mutable std::string missing_;
};

/// Writes fields into a YAML mapping (the effective configuration).
class DumpArchive {
 public:
  explicit DumpArchive(YAML::Node node) : node_(std::move(node)) {}

  template <class T, class... O>
  void Visit(const char* name, T* value, const char* doc = "", const O&... opts) {
    const YAML::Node v = encode(*value, archive_detail::gather<T>(doc, opts...));
    if (v) node_[name] = v;
  }

  template <class F>
  void Section(const char* name, const char* /*doc*/, F&& visit) {
    YAML::Node child(YAML::NodeType::Map);
    DumpArchive a(child);
    visit(&a);
    node_[name] = child;
  }

  const YAML::Node& node() const { return node_; }

 private:
  /// An undefined node for an unset optional (the key is left out).
  template <class T>
  YAML::Node encode(const T& value, const archive_detail::Options<T>& o) {
    using namespace archive_detail;
    if constexpr (Serializable<DumpArchive, T>) {
      YAML::Node child(YAML::NodeType::Map);
      DumpArchive a(child);
      serialize_fields(&a, const_cast<T&>(value));
      return child;
    } else if constexpr (IsOptional<T>::value) {
      using E = typename IsOptional<T>::Element;
      if (!value) return YAML::Node(YAML::NodeType::Undefined);
      Options<E> eo;
      eo.choices = o.choices;
      return encode(*value, eo);
    } else if constexpr (IsVector<T>::value) {
      using E = typename IsVector<T>::Element;
      YAML::Node seq(YAML::NodeType::Sequence);
      Options<E> eo;
      eo.choices = o.choices;
      for (const E& e : value) seq.push_back(encode(e, eo));
      if constexpr (!Serializable<DumpArchive, E>) seq.SetStyle(YAML::EmitterStyle::Flow);
      return seq;
    } else if constexpr (std::is_same_v<T, std::map<std::string, std::string>>) {
      YAML::Node map(YAML::NodeType::Map);
      for (const auto& [k, v] : value) map[k] = v;
      map.SetStyle(YAML::EmitterStyle::Flow);
      return map;
    } else if constexpr (IsFixedVector<T>::value) {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (int i = 0; i < T::RowsAtCompileTime; ++i)
        seq.push_back(encode_scalar<double>(value[i], {}));
      seq.SetStyle(YAML::EmitterStyle::Flow);
      return seq;
    } else {
      return encode_scalar(value, o);
    }
  }

  YAML::Node node_;
};

/// Lists every key with its default, doc string and bounds (for --help).
class ListArchive {
 public:
  explicit ListArchive(std::string prefix) : prefix_(std::move(prefix)) {}

  template <class T, class... O>
  void Visit(const char* name, T* value, const char* doc = "", const O&... opts) {
    list(key(name), *value, archive_detail::gather<T>(doc, opts...));
  }

  template <class F>
  void Section(const char* name, const char* doc, F&& visit) {
    if (doc != nullptr && *doc != '\0') add_line(key(name), "", doc);
    ListArchive a(key(name));
    visit(&a);
    text_ += a.text_;
  }

  const std::string& text() const { return text_; }

 private:
  std::string key(const char* name) const { return prefix_.empty() ? name : prefix_ + "." + name; }
  void add_line(const std::string& key, const std::string& value, const std::string& doc);

  template <class T>
  void list(const std::string& k, T& value, const archive_detail::Options<T>& o) {
    using namespace archive_detail;
    if constexpr (Serializable<ListArchive, T>) {
      if (!o.doc.empty()) add_line(k, "", o.doc);
      ListArchive a(k);
      serialize_fields(&a, value);
      text_ += a.text_;
    } else if constexpr (IsOptional<T>::value &&
                         Serializable<ListArchive, typename IsOptional<T>::Element>) {
      add_line(k, "", o.doc + " (optional section; absent: off)");
      typename IsOptional<T>::Element element{};
      ListArchive a(k);
      serialize_fields(&a, element);
      text_ += a.text_;
    } else if constexpr (IsVector<T>::value &&
                         Serializable<ListArchive, typename IsVector<T>::Element>) {
      add_line(k, "", o.doc + " (a list; each entry:)");
      typename IsVector<T>::Element element{};
      ListArchive a(k + "[]");
      serialize_fields(&a, element);
      text_ += a.text_;
    } else {
      if constexpr (std::is_enum_v<T> ||
                    (IsOptional<T>::value && std::is_enum_v<typename IsOptional<T>::Element>)) {
        // Enum names come from the Choices.
        using E = std::conditional_t<IsOptional<T>::value, typename IsOptional<T>::Element, T>;
        const auto* c = static_cast<const Choices<E>*>(o.choices);
        std::string doc = o.doc + " (" + (c ? c->describe() : std::string("?")) + ")";
        std::string def = "(unset)";
        if constexpr (std::is_enum_v<T>) {
          if (c) {
            for (const auto& [name, v] : c->names) {
              if (v == value) def = name;
            }
          }
        }
        add_line(k, def, doc);
        return;
      }
      DumpArchive d(YAML::Node(YAML::NodeType::Map));
      d.Visit("v", &value);
      std::string def = "(unset)";
      if (d.node()["v"]) {
        YAML::Emitter e;
        e << YAML::Flow << d.node()["v"];
        def = e.c_str();
        if (def.empty()) def = "\"\"";
      }
      std::string doc = o.doc;
      if (o.required) doc += " (required)";
      if (o.input_path) doc += " (relative to the configuration file)";
      if (o.range) doc += " (" + o.range->describe() + ")";
      add_line(k, o.required ? "" : def, doc);
    }
  }

  std::string prefix_;
  std::string text_;
};

/// Reads a mapping strictly with `visit(LoadArchive*)`, the Serialize body of its struct:
///   common::load_fields(root.child("plant"), [&](auto* a) { config.Serialize(a); });
template <class F>
void load_fields(ConfigNode node, F&& visit) {
  LoadArchive a(node);
  visit(&a);
  a.finish();
}

/// The fields of `visit` as a YAML mapping.
template <class F>
YAML::Node dump_fields(F&& visit) {
  YAML::Node node(YAML::NodeType::Map);
  DumpArchive a(node);
  visit(&a);
  return node;
}

/// "key = default  doc" lines for the fields of `visit` (evaluated on a default-constructed
/// struct), keys prefixed with "<prefix>.".
template <class F>
std::string list_fields(const std::string& prefix, F&& visit) {
  ListArchive a(prefix);
  visit(&a);
  return a.text();
}

/// Block-style YAML text of a node.
std::string to_yaml_text(const YAML::Node& node);

}  // namespace mindstep::common
