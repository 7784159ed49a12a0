// Strict reading of the scripted_decoder section: rules by kind, and errors that name the file,
// the rule index, the field and the value.

#include "scripted_decoder/node/scripted_decoder_config.h"

#include <gtest/gtest.h>

#include <string>

#include "support/shared_data.h"

namespace mindstep::scripted_decoder {
namespace {

ScriptedDecoderConfig read(const std::string& yaml) {
  auto root = common::ConfigNode::load_string(yaml, "sd.yaml");
  return read_scripted_decoder_config(root);
}

std::string error_of(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScriptedDecoderConfig, ReadsRulesOfEachKind) {
  const auto c = read(R"(
scripted_decoder:
  decoder_id: bmi
  controller_id: wbc
  rules:
    - {on: stall, command: +1, count: 32}
    - {on: move, command: -1, count: 4}
    - {at_s: 5.5, command: 0, count: 8}
  done_grace_s: 0.5
  max_duration_s: 120
  summary_file: out.yaml
)");
  EXPECT_EQ(c.decoder_id, "bmi");
  EXPECT_EQ(c.controller_id, "wbc");
  ASSERT_EQ(c.rules.size(), 3u);
  EXPECT_EQ(c.rules[0].trigger, Trigger::kOnStall);
  EXPECT_EQ(c.rules[0].command, +1);
  EXPECT_EQ(c.rules[0].count, 32);
  EXPECT_EQ(c.rules[1].trigger, Trigger::kOnMove);
  EXPECT_EQ(c.rules[1].command, -1);
  EXPECT_EQ(c.rules[1].count, 4);
  EXPECT_EQ(c.rules[2].trigger, Trigger::kAtTime);
  EXPECT_DOUBLE_EQ(c.rules[2].at_s, 5.5);
  EXPECT_EQ(c.rules[2].command, 0);
  EXPECT_EQ(c.rules[2].count, 8);
  EXPECT_DOUBLE_EQ(c.done_grace_s, 0.5);
  EXPECT_DOUBLE_EQ(c.max_duration_s, 120.0);
  EXPECT_EQ(c.summary_file, "out.yaml");
}

TEST(ScriptedDecoderConfig, DefaultsWithoutTheSection) {
  const auto c = read("dds: {domain_id: 3}\n");
  EXPECT_EQ(c.decoder_id, "decoder");
  EXPECT_EQ(c.controller_id, "controller");
  EXPECT_TRUE(c.rules.empty());
  EXPECT_DOUBLE_EQ(c.done_grace_s, 1.0);
  EXPECT_DOUBLE_EQ(c.max_duration_s, 0.0);
}

TEST(ScriptedDecoderConfig, ErrorsNameFileRuleFieldAndValue) {
  EXPECT_EQ(error_of("scripted_decoder: {rules: [{on: stall, command: 1, count: 2}, {on: stall, "
                     "command: 2, count: 2}]}"),
            "sd.yaml: scripted_decoder.rules[1].command: '2': expected -1, 0 or +1");
  EXPECT_EQ(error_of("scripted_decoder: {rules: [{on: stall, command: 1, count: 0}]}"),
            "sd.yaml: scripted_decoder.rules[0].count: '0': expected >= 1");
  EXPECT_EQ(error_of("scripted_decoder: {rules: [{on: stal, command: 1, count: 2}]}"),
            "sd.yaml: scripted_decoder.rules[0].on: 'stal': expected stall or move");
  EXPECT_EQ(error_of("scripted_decoder: {rules: [{at_s: -1, command: 1, count: 2}]}"),
            "sd.yaml: scripted_decoder.rules[0].at_s: '-1': expected a robot time >= 0 s");
  EXPECT_EQ(error_of("scripted_decoder: {rules: [{at_s: .nan, command: 1, count: 2}]}"),
            "sd.yaml: scripted_decoder.rules[0].at_s: '.nan': expected a robot time >= 0 s");
  EXPECT_NE(error_of("scripted_decoder: {rules: [{at_s: 1, on: stall, command: 1, count: 2}]}")
                .find("sd.yaml: scripted_decoder.rules[0]: both at_s and on given"),
            std::string::npos);
  EXPECT_NE(error_of("scripted_decoder: {rules: [{command: 1, count: 2}]}")
                .find("sd.yaml: scripted_decoder.rules[0]: neither at_s nor on given"),
            std::string::npos);
  EXPECT_EQ(error_of("scripted_decoder: {rules: [{on: stall, count: 2}]}"),
            "sd.yaml: scripted_decoder.rules[0].command: missing required key");
  EXPECT_EQ(error_of("scripted_decoder: {rules: [{on: stall, command: 1}]}"),
            "sd.yaml: scripted_decoder.rules[0].count: missing required key");
  EXPECT_EQ(error_of("scripted_decoder: {rules: [{on: stall, command: up, count: 2}]}"),
            "sd.yaml: scripted_decoder.rules[0].command: cannot convert 'up' to an integer");
  EXPECT_EQ(error_of("scripted_decoder: {rules: [{on: stall, command: 1, count: 2.5}]}"),
            "sd.yaml: scripted_decoder.rules[0].count: cannot convert '2.5' to an integer");
  EXPECT_NE(error_of("scripted_decoder: {rules: [{on: stall, command: 1, count: 2, cout: 3}]}")
                .find("sd.yaml: scripted_decoder.rules[0].cout: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("scripted_decoder: {rules: [stall]}")
                .find("sd.yaml: scripted_decoder.rules[0]: expected a mapping"),
            std::string::npos);
  EXPECT_EQ(error_of("scripted_decoder: {rules: {on: stall}}"),
            "sd.yaml: scripted_decoder.rules: expected a sequence");
  EXPECT_NE(error_of("scripted_decoder: {max_duration: 3}")
                .find("sd.yaml: scripted_decoder.max_duration: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("scripted_decoder: {max_duration_s: -3}")
                .find("sd.yaml: scripted_decoder.max_duration_s: '-3"),
            std::string::npos);
  EXPECT_NE(error_of("scripted_decoder: {done_grace_s: -1}")
                .find("sd.yaml: scripted_decoder.done_grace_s: '-1"),
            std::string::npos);
}

TEST(ScriptedDecoderConfig, TheFigureNineDeploymentConfigReads) {
  auto root = common::ConfigNode::load_file(test::source_dir() /
                                            "deploy/config/scripted_decoder_figure9.yaml");
  const auto c = read_scripted_decoder_config(root);
  ASSERT_EQ(c.rules.size(), 1u);
  EXPECT_EQ(c.rules[0].trigger, Trigger::kOnStall);
  EXPECT_EQ(c.rules[0].command, +1);
  EXPECT_EQ(c.rules[0].count, 32);
  EXPECT_GT(c.max_duration_s, 0.0);  // a deployment must not be able to run forever
}

TEST(ScriptedDecoderConfig, TheDumpReadsBackToTheSameRules) {
  const auto c = read(R"(
scripted_decoder:
  rules:
    - {on: stall, command: +1, count: 32}
    - {at_s: 5.25, command: -1, count: 4}
  max_duration_s: 300
)");
  const std::string text = common::to_yaml_text(dump_scripted_decoder_config(c));
  const auto r = read(text);
  ASSERT_EQ(r.rules.size(), 2u) << text;
  EXPECT_EQ(r.rules[0].trigger, Trigger::kOnStall);
  EXPECT_EQ(r.rules[1].trigger, Trigger::kAtTime);
  EXPECT_EQ(r.rules[1].at_s, 5.25);
  EXPECT_EQ(r.rules[1].command, -1);
  EXPECT_EQ(r.max_duration_s, 300.0);
  EXPECT_EQ(common::to_yaml_text(dump_scripted_decoder_config(r)), text);
  // A required key has no default to show.
  EXPECT_NE(scripted_decoder_config_keys().find("  scripted_decoder.rules[].count    "),
            std::string::npos)
      << scripted_decoder_config_keys();
  EXPECT_NE(scripted_decoder_config_keys().find("commands queued, one per tick (required) (>= 1)"),
            std::string::npos)
      << scripted_decoder_config_keys();
}

TEST(ScriptedDecoderConfig, ADuplicateRuleKeyIsAnError) {
  EXPECT_EQ(error_of("scripted_decoder: {rules: [{on: stall, command: 1, count: 2, count: 3}]}"),
            "sd.yaml: scripted_decoder.rules[0].count: duplicate key (lines 1 and 1)");
}

}  // namespace
}  // namespace mindstep::scripted_decoder
