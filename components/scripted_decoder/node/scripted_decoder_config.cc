#include "scripted_decoder/node/scripted_decoder_config.h"

#include <cmath>
#include <stdexcept>

namespace mindstep::scripted_decoder {

namespace {

CommandRule read_rule(common::ConfigNode& r) {
  if (!r.yaml().IsMap()) {
    throw common::ConfigError(r.where() +
                              "expected a mapping {on: stall|move or at_s: T, command, count}");
  }
  CommandRule rule;
  const bool timed = r.has("at_s");
  const bool event = r.has("on");
  if (timed == event) {
    throw common::ConfigError(
        r.where() + (timed ? "both at_s and on given" : "neither at_s nor on given") +
        ": expected exactly one (at_s: robot time in s, or on: stall | move)");
  }
  if (timed) {
    rule.trigger = Trigger::kAtTime;
    r.get("at_s", rule.at_s);
    if (!(rule.at_s >= 0.0) || !std::isfinite(rule.at_s)) {
      throw common::ConfigError(r.where("at_s") + "'" + r.yaml()["at_s"].Scalar() +
                                "': expected a robot time >= 0 s");
    }
  } else {
    std::string on;
    r.get("on", on);
    if (on == "stall") {
      rule.trigger = Trigger::kOnStall;
    } else if (on == "move") {
      rule.trigger = Trigger::kOnMove;
    } else {
      throw common::ConfigError(r.where("on") + "'" + on + "': expected stall or move");
    }
  }
  r.require("command", rule.command);
  if (rule.command < -1 || rule.command > 1) {
    throw common::ConfigError(r.where("command") + "'" + r.yaml()["command"].Scalar() +
                              "': expected -1, 0 or +1");
  }
  r.require("count", rule.count);
  if (rule.count < 1) {
    throw common::ConfigError(r.where("count") + "'" + r.yaml()["count"].Scalar() +
                              "': expected >= 1");
  }
  r.finish();
  return rule;
}

}  // namespace

ScriptedDecoderConfig read_scripted_decoder_config(common::ConfigNode& root) {
  ScriptedDecoderConfig c;
  auto s = root.child("scripted_decoder");
  s.get("decoder_id", c.decoder_id);
  s.get("controller_id", c.controller_id);
  if (c.decoder_id.empty())
    throw common::ConfigError(s.where("decoder_id") + "'': expected a name");
  for (common::ConfigNode& r : s.children("rules")) c.rules.push_back(read_rule(r));
  s.get("done_grace_s", c.done_grace_s);
  if (!(c.done_grace_s >= 0.0)) {
    throw common::ConfigError(s.where("done_grace_s") + "'" + std::to_string(c.done_grace_s) +
                              "': expected >= 0");
  }
  s.get("max_duration_s", c.max_duration_s);
  if (!(c.max_duration_s >= 0.0)) {
    throw common::ConfigError(s.where("max_duration_s") + "'" + std::to_string(c.max_duration_s) +
                              "': expected >= 0 (0: no limit)");
  }
  std::string summary;
  s.get("summary_file", summary);
  c.summary_file = summary;
  s.finish();
  // The field checks above cover what validate() checks; it stays as the core's own contract.
  try {
    validate(c.rules);
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(s.where() + e.what());
  }
  return c;
}

}  // namespace mindstep::scripted_decoder
