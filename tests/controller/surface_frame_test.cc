// surface_frames: each frame placed by its link's pose is the surface's pose in the world, and a
// surface on a link the model lacks is an error naming the link.

#include "controller/surface_frame.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "qp_term_fixture.h"

namespace mindstep::controller::test {
namespace {

TEST(SurfaceFrame, PlacedByTheLinkPoseItIsTheSurfacePose) {
  QpTermFixture f;
  const std::vector<SurfaceFrame> frames = surface_frames(f.robot, f.model);
  ASSERT_EQ(frames.size(), f.robot.surfaces.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Eigen::Isometry3d link = f.model.link_pose(frames[i].link);
    const Eigen::Isometry3d expected = f.surface_pose(static_cast<int>(i));
    EXPECT_LT((link * frames[i].origin_in_link - expected.translation()).norm(), 1e-12);
    EXPECT_LT((link.linear() * frames[i].rotation_in_link - expected.linear()).norm(), 1e-12);
    // The corners lie on the surface's rectangle, at (±half_x, ±half_y, 0) in its frame.
    const robot::ContactSurface& s = f.robot.surfaces[i];
    for (std::size_t k = 0; k < 4; ++k) {
      const Eigen::Vector3d local = expected.inverse() * (link * frames[i].corners_in_link[k]);
      EXPECT_NEAR(local.z(), 0.0, 1e-12) << s.name;
      EXPECT_NEAR(std::abs(local.x()), s.half_x, 1e-12) << s.name;
      EXPECT_NEAR(std::abs(local.y()), s.half_y, 1e-12) << s.name;
    }
  }
}

TEST(SurfaceFrame, UnknownLinkIsNamed) {
  QpTermFixture f;
  robot::RobotModel broken = f.robot;
  broken.surfaces[0].frame = "no_such_link";
  try {
    (void)surface_frames(broken, f.model);
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("no_such_link"));
  }
}

}  // namespace
}  // namespace mindstep::controller::test
