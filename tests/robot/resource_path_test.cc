#include "robot/resource_path.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_files.h"

namespace mindstep::robot {
namespace {

using test::error_of;
using test::ScratchDir;
using ::testing::HasSubstr;

std::string package_xml(const std::string& name) {
  return "<?xml version=\"1.0\"?>\n<package format=\"3\">\n  <name>" + name +
         "</name>\n  <version>1.0.0</version>\n</package>\n";
}

TEST(ResourcePath, PlainPathsAreRelativeToTheUrdfFolder) {
  EXPECT_EQ(resolve_urdf_resource("meshes/a.stl", "/robots/r/urdf"),
            std::filesystem::path("/robots/r/urdf/meshes/a.stl"));
  EXPECT_EQ(resolve_urdf_resource("/abs/a.stl", "/robots/r/urdf"),
            std::filesystem::path("/abs/a.stl"));
  EXPECT_EQ(resolve_urdf_resource("file:///abs/b.dae", "/robots/r/urdf"),
            std::filesystem::path("/abs/b.dae"));
}

TEST(ResourcePath, PackageIsTheNearestFolderAboveWhosePackageXmlNamesIt) {
  ScratchDir dir;
  std::filesystem::create_directories(dir.path() / "outer/inner/urdf");
  dir.write("outer/package.xml", package_xml("outer_description"));
  dir.write("outer/inner/package.xml", package_xml("inner_description"));
  const auto urdf_dir = dir.path() / "outer/inner/urdf";
  EXPECT_EQ(resolve_urdf_resource("package://inner_description/meshes/x.dae", urdf_dir),
            dir.path() / "outer/inner/meshes/x.dae");
  EXPECT_EQ(resolve_urdf_resource("package://outer_description/m/y.stl", urdf_dir),
            dir.path() / "outer/m/y.stl");
  // A folder's name is not its package name: only package.xml counts.
  const std::string msg =
      error_of([&] { resolve_urdf_resource("package://inner/meshes/x.dae", urdf_dir); });
  EXPECT_THAT(msg, HasSubstr("'package://inner/meshes/x.dae': package 'inner' not found (no "
                             "package.xml naming it in " +
                             urdf_dir.string() + " or a folder above it)"));
}

TEST(ResourcePath, MalformedReferencesAreErrorsSayingWhatIsExpected) {
  EXPECT_EQ(error_of([] { resolve_urdf_resource("", "/r"); }), "empty file name");
  EXPECT_EQ(error_of([] { resolve_urdf_resource("package://pkg", "/r"); }),
            "'package://pkg': expected package://<package>/<path>");
  EXPECT_EQ(error_of([] { resolve_urdf_resource("package:///a.dae", "/r"); }),
            "'package:///a.dae': expected package://<package>/<path>");
  EXPECT_EQ(error_of([] { resolve_urdf_resource("http://host/a.dae", "/r"); }),
            "'http://host/a.dae': unsupported URI scheme 'http' (expected a path, file:// or "
            "package://)");
  EXPECT_EQ(error_of([] { resolve_urdf_resource("file://rel/a.dae", "/r"); }),
            "'file://rel/a.dae': a file:// URI needs an absolute path");
}

}  // namespace
}  // namespace mindstep::robot
