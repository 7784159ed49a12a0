#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "support/shared_data.h"
#include "test_files.h"
#include "urdfgen/urdf_generator.h"

namespace mindstep::urdfgen {
namespace {

using robot::test::error_of;
using robot::test::read_file;
using robot::test::ScratchDir;
using ::testing::HasSubstr;

std::filesystem::path params() {
  return mindstep::test::source_dir() / "models/hrp2/hrp2_params.yaml";
}
std::filesystem::path committed() { return mindstep::test::source_dir() / "models/hrp2/hrp2.urdf"; }

TEST(Urdfgen, ToolReproducesTheCommittedUrdfByteForByte) {
  ScratchDir dir;
  const auto out = dir.path() / "hrp2.urdf";
  const std::string cmd = std::string("\"") + MINDSTEP_URDFGEN_EXE + "\" --params \"" +
                          params().string() + "\" --output \"" + out.string() + "\"";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string generated = read_file(out);
  const std::string reference = read_file(committed());
  ASSERT_FALSE(reference.empty());
  EXPECT_TRUE(generated == reference)
      << "models/hrp2/hrp2.urdf is stale: regenerate it with mindstep_urdfgen (models/README.md)";
  EXPECT_EQ(generate_urdf(params()), reference);
}

TEST(Urdfgen, CheckUrdfAcceptsTheModel) {
  if (std::system("command -v check_urdf > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "check_urdf (liburdfdom-tools) not on PATH";
  }
  ScratchDir dir;
  const auto log = dir.path() / "check_urdf.txt";
  const std::string cmd =
      "check_urdf \"" + committed().string() + "\" > \"" + log.string() + "\" 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << read_file(log);
  EXPECT_THAT(read_file(log), HasSubstr("Successfully Parsed XML"));
  EXPECT_THAT(read_file(log), HasSubstr("root Link: WAIST"));
}

TEST(Urdfgen, BadParametersAreNamed) {
  ScratchDir dir;
  const std::string good = read_file(params());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  const auto f1 = dir.write("p1.yaml", with("mass: 8.236", "mass: 8.5"));
  EXPECT_THAT(error_of([&] { generate_urdf(f1); }),
              HasSubstr("link masses sum to 58.264 kg, expected 58 kg"));
  const auto f2 = dir.write("p2.yaml", with("    parent: WAIST\n", "    parnet: WAIST\n"));
  EXPECT_THAT(error_of([&] { generate_urdf(f2); }), HasSubstr("p2.yaml: joints[0].parnet"));
  const auto f3 = dir.write("p3.yaml", with("parent: CHEST_LINK0", "parent: CHEST_LINK9"));
  EXPECT_THAT(error_of([&] { generate_urdf(f3); }), HasSubstr("unknown parent link 'CHEST_LINK9'"));
  const auto f4 = dir.write(
      "p4.yaml", with("lower: -0.785398, upper: 0.785398", "lower: 0.785398, upper: -0.785398"));
  EXPECT_THAT(error_of([&] { generate_urdf(f4); }), HasSubstr("joints[0].limits"));
  const auto f5 = dir.write("p5.yaml", with("type: box, size: [0.18,", "type: cone, size: [0.18,"));
  EXPECT_THAT(error_of([&] { generate_urdf(f5); }), HasSubstr("root_link.shape.type (line"));
}

}  // namespace
}  // namespace mindstep::urdfgen
