// The Serialize(Archive*) mechanism: one field list gives strict loading, --set overrides, the
// --help listing and the YAML dump; the dump read back gives the same struct.

#include "common/config_archive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace mindstep::common {
namespace {

enum class Mode { RealTime, Lockstep };

const Choices<Mode> kModes{{{"realtime", Mode::RealTime}, {"lockstep", Mode::Lockstep}}};

struct Push {
  std::string link;
  double start_s = 0.0;
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(MINDSTEP_NVP(link), "link name", Required{});
    a->Visit(MINDSTEP_NVP(start_s), "start, s", Range::at_least(0));
    a->Visit(MINDSTEP_NVP(force_n), "force, N");
  }
};

struct Gains {
  double kp = 40.0;
  int iterations = 10;
};

// A core struct without a member Serialize: the free function is found by argument lookup.
template <class Archive>
void Serialize(Archive* a, Gains& g) {
  a->Visit("kp", &g.kp, "stiffness, 1/s^2", Range::above(0));
  a->Visit("iterations", &g.iterations, "solver iterations", Range::at_least(1));
}

struct Cfg {
  std::filesystem::path robot;
  std::filesystem::path output;
  std::string name = "hrp2";
  Mode mode = Mode::RealTime;
  double duration_s = 0.0;
  double fraction = 0.7;
  std::uint64_t seed = 1;
  bool enabled = true;
  std::vector<std::string> surfaces{"LeftSole", "RightSole"};
  std::map<std::string, std::string> labels{{"T1", "left"}};
  std::optional<Gains> extra;
  Gains gains;
  std::vector<Push> pushes;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(MINDSTEP_NVP(robot), "robot manifest", Required{}, InputPath{});
    a->Visit(MINDSTEP_NVP(output), "written at the end");
    a->Visit(MINDSTEP_NVP(name), "robot name");
    a->Visit(MINDSTEP_NVP(mode), "time mode", kModes);
    a->Visit(MINDSTEP_NVP(duration_s), "run length, s; 0: until stopped", Range::at_least(0));
    a->Visit(MINDSTEP_NVP(fraction), "share of the way", Range::above_at_most(0, 1));
    a->Visit(MINDSTEP_NVP(seed), "random seed");
    a->Visit(MINDSTEP_NVP(enabled), "on or off");
    a->Visit(MINDSTEP_NVP(surfaces), "robot surfaces");
    a->Visit(MINDSTEP_NVP(labels), "annotation -> class");
    a->Visit(MINDSTEP_NVP(extra), "extra gains");
    a->Visit(MINDSTEP_NVP(gains), "QP gains");
    a->Visit(MINDSTEP_NVP(pushes), "external pushes");
  }
};

Cfg load(const ConfigNode& root) {
  Cfg c;
  ConfigNode r = root;
  load_fields(r.child("node"), [&](auto* a) { c.Serialize(a); });
  return c;
}

Cfg load(const std::string& yaml, const std::string& file = "cfg.yaml") {
  return load(ConfigNode::load_string(yaml, file));
}

std::string error_of(const std::string& yaml) {
  try {
    load(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ConfigArchive, ReadsEveryFieldTypeAndKeepsDefaults) {
  const Cfg c = load(R"(
node:
  robot: robot.yaml
  mode: lockstep
  duration_s: 12.5
  seed: 18446744073709551615
  enabled: false
  surfaces: [LeftPalm]
  labels: {T0: rest}
  extra: {kp: 3}
  gains: {iterations: 4}
  pushes:
    - {link: WAIST, start_s: 1, force_n: [60, 0, -1.5]}
)",
                     "deploy/config/x.yaml");
  EXPECT_EQ(c.robot, std::filesystem::path("deploy/config/robot.yaml"));  // relative to the file
  EXPECT_EQ(c.name, "hrp2");
  EXPECT_EQ(c.mode, Mode::Lockstep);
  EXPECT_EQ(c.duration_s, 12.5);
  EXPECT_EQ(c.fraction, 0.7);
  EXPECT_EQ(c.seed, 18446744073709551615ull);
  EXPECT_FALSE(c.enabled);
  EXPECT_EQ(c.surfaces, std::vector<std::string>{"LeftPalm"});
  EXPECT_EQ(c.labels,
            (std::map<std::string, std::string>{{"T0", "rest"}}));  // replaced, not merged
  ASSERT_TRUE(c.extra.has_value());
  EXPECT_EQ(c.extra->kp, 3.0);
  EXPECT_EQ(c.extra->iterations, 10);
  EXPECT_EQ(c.gains.kp, 40.0);
  EXPECT_EQ(c.gains.iterations, 4);
  ASSERT_EQ(c.pushes.size(), 1u);
  EXPECT_EQ(c.pushes[0].link, "WAIST");
  EXPECT_EQ(c.pushes[0].force_n, Eigen::Vector3d(60, 0, -1.5));
}

TEST(ConfigArchive, UnknownKeyNamesFilePathAndTheValidKeys) {
  const std::string e = error_of("node: {robot: r, gains: {kq: 3}}");
  EXPECT_EQ(e.find("cfg.yaml: node.gains.kq: unknown key (expected one of: iterations, kp)"), 0u)
      << e;
  const std::string p =
      error_of("node: {robot: r, pushes: [{link: W}, {link: W, force: [1, 2, 3]}]}");
  EXPECT_EQ(
      p.find(
          "cfg.yaml: node.pushes[1].force: unknown key (expected one of: force_n, link, start_s)"),
      0u)
      << p;
}

TEST(ConfigArchive, UnknownKeyIsReportedBeforeAMissingRequiredKey) {
  // "robt" is the misspelt "robot": saying "robot: missing" would hide the typo.
  EXPECT_EQ(error_of("node: {robt: r}").find("cfg.yaml: node.robt: unknown key"), 0u);
  EXPECT_EQ(error_of("node: {name: x}"), "cfg.yaml: node.robot: missing required key");
  EXPECT_EQ(error_of("node: {robot: r, pushes: [{start_s: 1}]}"),
            "cfg.yaml: node.pushes[0].link: missing required key");
}

TEST(ConfigArchive, DuplicateKeyIsAnErrorWithBothLines) {
  const std::string e = error_of("node:\n  robot: r\n  duration_s: 1\n  duration_s: 2\n");
  EXPECT_EQ(e, "cfg.yaml: node.duration_s: duplicate key (lines 3 and 4)");
  EXPECT_NE(error_of("node: {robot: r, pushes: [{link: a, link: b}]}")
                .find("node.pushes[0].link: duplicate key"),
            std::string::npos);
}

TEST(ConfigArchive, NonFiniteAndOutOfRangeValuesNameThePathAndTheRange) {
  EXPECT_EQ(error_of("node: {robot: r, duration_s: .nan}"),
            "cfg.yaml: node.duration_s: '.nan': expected >= 0");
  EXPECT_EQ(error_of("node: {robot: r, duration_s: .inf}"),
            "cfg.yaml: node.duration_s: '.inf': expected >= 0");
  EXPECT_EQ(error_of("node: {robot: r, duration_s: -1}"),
            "cfg.yaml: node.duration_s: '-1': expected >= 0");
  EXPECT_EQ(error_of("node: {robot: r, fraction: 0}"),
            "cfg.yaml: node.fraction: '0': expected in (0, 1]");
  EXPECT_EQ(error_of("node: {robot: r, fraction: 1.5}"),
            "cfg.yaml: node.fraction: '1.5': expected in (0, 1]");
  EXPECT_EQ(load("node: {robot: r, fraction: 1}").fraction, 1.0);  // the closed end is allowed
  EXPECT_EQ(error_of("node: {robot: r, gains: {kp: .nan}}"),
            "cfg.yaml: node.gains.kp: '.nan': expected > 0");
  EXPECT_EQ(error_of("node: {robot: r, extra: {iterations: 0}}"),
            "cfg.yaml: node.extra.iterations: '0': expected >= 1");
  // A field without a range still takes no NaN.
  EXPECT_EQ(error_of("node: {robot: r, pushes: [{link: a, force_n: [1, .nan, 0]}]}"),
            "cfg.yaml: node.pushes[0].force_n: '.nan': expected a finite number");
  EXPECT_EQ(error_of("node: {robot: r, seed: -3}"), "cfg.yaml: node.seed: '-3': expected >= 0");
}

TEST(ConfigArchive, WrongTypeNamesThePathAndTheExpectedType) {
  EXPECT_EQ(error_of("node: {robot: r, duration_s: long}"),
            "cfg.yaml: node.duration_s: cannot convert 'long' to a number");
  EXPECT_EQ(error_of("node: {robot: r, gains: {iterations: 2.5}}"),
            "cfg.yaml: node.gains.iterations: cannot convert '2.5' to an integer");
  EXPECT_EQ(error_of("node: {robot: r, enabled: maybe}"),
            "cfg.yaml: node.enabled: cannot convert 'maybe' to true or false");
  EXPECT_EQ(error_of("node: {robot: r, name: [a, b]}"),
            "cfg.yaml: node.name: cannot convert a sequence to a string");
  EXPECT_EQ(error_of("node: {robot: r, mode: fast}"),
            "cfg.yaml: node.mode: 'fast': expected realtime or lockstep");
  EXPECT_EQ(error_of("node: {robot: r, surfaces: LeftSole}"),
            "cfg.yaml: node.surfaces: expected a sequence");
  EXPECT_EQ(error_of("node: {robot: r, surfaces: [a, [b]]}"),
            "cfg.yaml: node.surfaces[1]: cannot convert a sequence to a string");
  EXPECT_EQ(error_of("node: {robot: r, gains: 3}"),
            "cfg.yaml: node.gains: expected a mapping of keys to values");
  EXPECT_EQ(error_of("node: {robot: r, pushes: [{link: a, force_n: [1, 2]}]}"),
            "cfg.yaml: node.pushes[0].force_n: expected a sequence of 3 numbers, got 2 elements");
}

TEST(ConfigArchive, EmptySetUnsetsTheKey) {
  YAML::Node root =
      parse_yaml("node: {robot: r, output: run.txt, name: other, duration_s: 5}", "cfg.yaml");
  apply_override(root, "node.output=");
  apply_override(root, "node.name=");
  apply_override(root, "node.duration_s=7");
  const Cfg c = load(ConfigNode(root, "cfg.yaml", ""));
  EXPECT_TRUE(c.output.empty()) << c.output;  // not the file name "null"
  EXPECT_EQ(c.name, "hrp2");                  // the default again
  EXPECT_EQ(c.duration_s, 7.0);
  // Unsetting a required key is reported as missing.
  apply_override(root, "node.robot=");
  try {
    load(ConfigNode(root, "cfg.yaml", ""));
    FAIL() << "an unset required key was accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "cfg.yaml: node.robot: missing required key");
  }
}

TEST(ConfigArchive, HelpListsEveryKeyWithItsDefaultDocAndBounds) {
  const std::string help = list_fields("node", [](auto* a) {
    Cfg c;
    c.Serialize(a);
  });
  auto line_of = [&](const std::string& key) {
    const auto at = help.find("  " + key + " ");
    if (at == std::string::npos) return std::string("(missing: ") + key + ")";
    return help.substr(at, help.find('\n', at) - at);
  };
  EXPECT_NE(line_of("node.duration_s").find("= 0"), std::string::npos) << help;
  EXPECT_NE(line_of("node.duration_s").find("run length, s; 0: until stopped (>= 0)"),
            std::string::npos)
      << help;
  EXPECT_NE(line_of("node.fraction").find("= 0.7"), std::string::npos) << help;
  EXPECT_NE(line_of("node.mode").find("= realtime"), std::string::npos) << help;
  EXPECT_NE(line_of("node.mode").find("(realtime or lockstep)"), std::string::npos) << help;
  EXPECT_NE(line_of("node.robot").find("(required)"), std::string::npos) << help;
  EXPECT_NE(line_of("node.surfaces").find("= [LeftSole, RightSole]"), std::string::npos) << help;
  EXPECT_NE(line_of("node.gains.kp").find("= 40"), std::string::npos) << help;
  EXPECT_NE(line_of("node.extra.kp").find("= 40"), std::string::npos) << help;
  EXPECT_NE(line_of("node.pushes[].start_s").find("start, s (>= 0)"), std::string::npos) << help;
  // Every field appears once: 13 fields, 2 + 2 nested, 3 per push, plus the headers of the
  // three nested structs and the list.
  std::size_t lines = 0;
  for (char ch : help) lines += ch == '\n';
  EXPECT_EQ(lines, 13u + 2 + 2 + 3) << help;
}

TEST(ConfigArchive, DumpReadsBackToTheSameStruct) {
  Cfg c;
  c.robot = "/abs/robot.yaml";
  c.output = "out dir/run.csv";
  c.name = "jvrc1";
  c.mode = Mode::Lockstep;
  c.duration_s = 0.1 + 0.2;  // not representable in few digits: the dump must keep all 17
  c.fraction = 1.0 / 3.0;
  c.seed = 18446744073709551615ull;
  c.enabled = false;
  c.surfaces = {"LeftPalm", "RightSole", "a b"};
  c.labels = {{"T0", "rest"}, {"T2", "right"}};
  c.extra = Gains{std::numbers::pi, 7};
  c.gains.kp = 1e-300;
  c.pushes = {Push{"WAIST", 5.0, {60, 0, 1.0 / 7}}, Push{"CHEST", 2.5, {0, -60, 0}}};

  const std::string text = to_yaml_text(
      dump_fields([&](auto* a) { a->Section("node", "", [&](auto* s) { c.Serialize(s); }); }));
  const Cfg r = load(ConfigNode::load_string(text, "<dump>"));
  EXPECT_EQ(r.robot, c.robot);
  EXPECT_EQ(r.output, c.output);
  EXPECT_EQ(r.name, c.name);
  EXPECT_EQ(r.mode, c.mode);
  EXPECT_EQ(r.duration_s, c.duration_s) << text;
  EXPECT_EQ(r.fraction, c.fraction) << text;
  EXPECT_EQ(r.seed, c.seed);
  EXPECT_EQ(r.enabled, c.enabled);
  EXPECT_EQ(r.surfaces, c.surfaces);
  EXPECT_EQ(r.labels, c.labels);
  ASSERT_TRUE(r.extra.has_value());
  EXPECT_EQ(r.extra->kp, c.extra->kp);
  EXPECT_EQ(r.extra->iterations, c.extra->iterations);
  EXPECT_EQ(r.gains.kp, c.gains.kp);
  ASSERT_EQ(r.pushes.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(r.pushes[i].link, c.pushes[i].link);
    EXPECT_EQ(r.pushes[i].start_s, c.pushes[i].start_s);
    EXPECT_EQ(r.pushes[i].force_n, c.pushes[i].force_n);
  }
  // An unset optional is left out of the dump, and reads back unset.
  Cfg d;
  d.robot = "r";
  const std::string plain = to_yaml_text(
      dump_fields([&](auto* a) { a->Section("node", "", [&](auto* s) { d.Serialize(s); }); }));
  EXPECT_EQ(plain.find("extra"), std::string::npos) << plain;
  EXPECT_FALSE(load(ConfigNode::load_string(plain, "<dump>")).extra.has_value());
}

}  // namespace
}  // namespace mindstep::common
