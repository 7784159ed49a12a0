#include "launcher/deployment.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "common/config.h"
#include "support/shared_data.h"

using namespace mindstep;

namespace {
std::filesystem::path write(const std::string& name, const std::string& text) {
  // One folder per process: CTest runs this binary's tests in parallel, and a shared folder let
  // one test read another's half-written d.yaml.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("mindstep_deployment_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}
std::string error_of(const std::string& yaml) {
  try {
    launcher::load_deployment(write("d.yaml", yaml));
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Deployment, TheShippedDemoLoads) {
  const auto d = launcher::load_deployment(test::source_dir() / "deploy/bmi_demo.yaml");
  EXPECT_EQ(d.name, "bmi-demo");
  ASSERT_EQ(d.components.size(), 3u);
  EXPECT_TRUE(std::filesystem::exists(d.components[0].config));  // resolved next to the file
}

TEST(Deployment, RelativeConfigResolvesAgainstTheFile) {
  write("c.yaml", "source: {}\n");
  const auto d = launcher::load_deployment(write("ok.yaml", R"(
deployment:
  name: t
  components:
    - {name: s, executable: mindstep-source, config: c.yaml, ends_run: true, start_delay_s: 0.5}
)"));
  EXPECT_EQ(d.components[0].config, write("c.yaml", "source: {}\n"));
  EXPECT_TRUE(d.components[0].ends_run);
  EXPECT_DOUBLE_EQ(d.components[0].start_delay_s, 0.5);
}

TEST(Deployment, ErrorsNameFileAndKey) {
  EXPECT_NE(error_of("deployment: {name: t, components: [{name: a, executable: x, requird: true}]}")
                .find("deployment.components[0].requird: unknown key"),
            std::string::npos);
  EXPECT_NE(
      error_of("deployment: {name: t, components: []}").find("expected at least one component"),
      std::string::npos);
  EXPECT_NE(
      error_of(
          "deployment: {name: t, components: [{name: a, executable: x}, {name: a, executable: y}]}")
          .find("duplicate component name 'a'"),
      std::string::npos);
  EXPECT_NE(
      error_of(
          "deployment: {name: t, components: [{name: a, executable: x, config: nothere.yaml}]}")
          .find("nothere.yaml does not exist"),
      std::string::npos);
  EXPECT_NE(
      error_of("deployment: {name: t, domain_id: 300, components: [{name: a, executable: x}]}")
          .find("deployment.domain_id: '300': expected 0..232"),
      std::string::npos);
}

TEST(Deployment, EveryShippedDeploymentLoadsAndMisspeltKeysNameTheirPath) {
  for (const char* name : {"bmi_demo.yaml", "figure9.yaml", "stair_climb.yaml"}) {
    const auto d = launcher::load_deployment(test::source_dir() / "deploy" / name);
    EXPECT_FALSE(d.components.empty()) << name;
    for (const auto& c : d.components) {
      if (!c.config.empty()) {
        EXPECT_TRUE(std::filesystem::exists(c.config)) << name << ": " << c.config;
      }
    }
  }
  const auto fig9 = launcher::load_deployment(test::source_dir() / "deploy/figure9.yaml");
  EXPECT_EQ(fig9.domain_id, 29);
  EXPECT_EQ(fig9.max_duration_s, 600.0);
  ASSERT_EQ(fig9.components.size(), 3u);
  EXPECT_EQ(fig9.components[2].executable, "mindstep-controller");
  EXPECT_EQ(fig9.components[2].start_delay_s, 0.5);
  EXPECT_TRUE(fig9.components[2].ends_run);
  EXPECT_NE(
      error_of("deployment: {name: t, stop_timeout: 3, components: [{name: a, executable: x}]}")
          .find("d.yaml: deployment.stop_timeout: unknown key (expected one of: "),
      std::string::npos);
  EXPECT_NE(
      error_of(
          "deployment: {name: t, stop_timeout_s: .nan, components: [{name: a, executable: x}]}")
          .find("d.yaml: deployment.stop_timeout_s: '.nan': expected > 0"),
      std::string::npos);
}
