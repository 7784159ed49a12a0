#include "common/config.h"

#include <gtest/gtest.h>

using mindstep::common::ConfigError;
using mindstep::common::ConfigNode;

namespace {

struct Hysteresis {
  double p_thresh = 0.6;
};
struct DecoderCfg {
  int covariance_n = 128;
  std::string model;
  Hysteresis hysteresis;
};

DecoderCfg read(ConfigNode root) {
  DecoderCfg c;
  ConfigNode d = root.child("decoder");
  d.get("covariance_n", c.covariance_n);
  d.require("model", c.model);
  ConfigNode h = d.child("hysteresis");
  h.get("p_thresh", c.hysteresis.p_thresh);
  h.finish();
  d.finish();
  root.finish();
  return c;
}

std::string error_of(const std::string& yaml) {
  try {
    read(ConfigNode::load_string(yaml, "decoder.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Config, DefaultsStayWhenKeysAreAbsent) {
  const auto c = read(ConfigNode::load_string("decoder: {model: m.yaml}"));
  EXPECT_EQ(c.covariance_n, 128);
  EXPECT_DOUBLE_EQ(c.hysteresis.p_thresh, 0.6);
  EXPECT_EQ(c.model, "m.yaml");
}

TEST(Config, ValuesOverrideDefaults) {
  const auto c = read(ConfigNode::load_string(
      "decoder:\n  covariance_n: 64\n  model: x\n  hysteresis:\n    p_thresh: 0.7\n"));
  EXPECT_EQ(c.covariance_n, 64);
  EXPECT_DOUBLE_EQ(c.hysteresis.p_thresh, 0.7);
}

TEST(Config, MisspelledKeyNamesItsPathAndTheExpectedKeys) {
  const std::string e = error_of("decoder:\n  model: x\n  hysteresis:\n    p_thres: 0.7\n");
  EXPECT_NE(e.find("decoder.yaml: decoder.hysteresis.p_thres: unknown key"), std::string::npos)
      << e;
  EXPECT_NE(e.find("expected one of: p_thresh"), std::string::npos) << e;
}

TEST(Config, UnknownTopLevelKeyIsAnError) {
  const std::string e = error_of("decoder: {model: x}\nplanner: {}\n");
  EXPECT_NE(e.find("decoder.yaml: planner: unknown key"), std::string::npos) << e;
}

TEST(Config, MissingRequiredKey) {
  const std::string e = error_of("decoder: {covariance_n: 3}");
  EXPECT_NE(e.find("decoder.yaml: decoder.model: missing required key"), std::string::npos) << e;
}

TEST(Config, WrongTypeNamesValue) {
  const std::string e = error_of("decoder: {model: x, covariance_n: many}");
  EXPECT_NE(e.find("decoder.covariance_n: cannot convert 'many'"), std::string::npos) << e;
}

TEST(Config, SyntaxErrorNamesLine) {
  try {
    ConfigNode::load_string("a: [1, 2\nb: 3\n", "bad.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml: YAML syntax error at line"), std::string::npos);
  }
}

TEST(Config, MissingFileIsNamed) {
  try {
    ConfigNode::load_file("/nonexistent/dir/x.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("x.yaml: cannot open"), std::string::npos);
  }
}

TEST(Config, OverridesCreateNestedKeys) {
  YAML::Node root = YAML::Load("decoder: {model: a}");
  mindstep::common::apply_override(root, "decoder.hysteresis.p_thresh=0.8");
  mindstep::common::apply_override(root, "decoder.model=b.yaml");
  const auto c = read(ConfigNode(root, "cli", ""));
  EXPECT_DOUBLE_EQ(c.hysteresis.p_thresh, 0.8);
  EXPECT_EQ(c.model, "b.yaml");
  EXPECT_THROW(mindstep::common::apply_override(root, "novalue"), ConfigError);
}
