#include "scripted_decoder/node/scripted_decoder_config.h"

#include <stdexcept>

namespace mindstep::scripted_decoder {

ScriptedDecoderConfig read_scripted_decoder_config(common::ConfigNode& root) {
  ScriptedDecoderConfig c;
  common::ConfigNode s = root.child("scripted_decoder");
  common::load_fields(s, [&](auto* a) { c.Serialize(a); });
  if (c.decoder_id.empty())
    throw common::ConfigError(s.where("decoder_id") + "'': expected a name");
  for (std::size_t i = 0; i < c.rule_specs.size(); ++i) {
    const RuleSpec& spec = c.rule_specs[i];
    if (spec.on.has_value() == spec.at_s.has_value()) {
      throw common::ConfigError(
          s.where("rules[" + std::to_string(i) + "]") +
          (spec.at_s ? "both at_s and on given" : "neither at_s nor on given") +
          ": expected exactly one (at_s: robot time in s, or on: stall | move)");
    }
    CommandRule rule;
    rule.trigger = spec.at_s ? Trigger::kAtTime : *spec.on;
    rule.at_s = spec.at_s.value_or(0.0);
    rule.command = spec.command;
    rule.count = spec.count;
    c.rules.push_back(rule);
  }
  // The field checks above cover what validate() checks; it stays as the core's own contract.
  try {
    validate(c.rules);
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(s.where() + e.what());
  }
  return c;
}

std::string scripted_decoder_config_keys() {
  return common::list_fields("scripted_decoder", [](auto* a) {
    ScriptedDecoderConfig c;
    c.Serialize(a);
  });
}

YAML::Node dump_scripted_decoder_config(const ScriptedDecoderConfig& config) {
  ScriptedDecoderConfig c = config;
  return common::dump_fields(
      [&](auto* a) { a->Section("scripted_decoder", "", [&](auto* s) { c.Serialize(s); }); });
}

}  // namespace mindstep::scripted_decoder
