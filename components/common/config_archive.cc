#include "common/config_archive.h"

#include <cstdio>

namespace mindstep::common {

namespace {

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

bool Range::contains(double v) const {
  const bool above_lo = lo_open ? v > lo : v >= lo;
  const bool below_hi = hi_open ? v < hi : v <= hi;
  return above_lo && below_hi;
}

std::string Range::describe() const {
  if (!wording.empty()) return wording;
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) +
           (hi_open ? ")" : "]");
  }
  if (has_lo) return (lo_open ? "> " : ">= ") + number_text(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + number_text(hi);
  return "a finite number";
}

namespace archive_detail {

std::string describe_node(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a sequence";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace archive_detail

void LoadArchive::finish() const {
  node_.finish();
  if (!missing_.empty()) throw ConfigError(node_.where(missing_) + "missing required key");
}

void ListArchive::add_line(const std::string& key, const std::string& value,
                           const std::string& doc) {
  std::string head = "  " + key;
  if (!value.empty()) head += " = " + value;
  // Long defaults (channel label lists) get the doc string on the next line.
  constexpr std::size_t kColumn = 48;
  if (head.size() < kColumn) {
    head.resize(kColumn, ' ');
  } else {
    head += "\n" + std::string(kColumn, ' ');
  }
  text_ += head + doc + "\n";
}

std::string to_yaml_text(const YAML::Node& node) {
  YAML::Emitter e;
  e << node;
  return std::string(e.c_str()) + "\n";
}

}  // namespace mindstep::common
