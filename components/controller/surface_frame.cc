#include "controller/surface_frame.h"

namespace mindstep::controller {

std::vector<SurfaceFrame> surface_frames(const robot::RobotModel& robot,
                                         const dynamics::SimbodyRobot& model) {
  std::vector<SurfaceFrame> frames;
  frames.reserve(robot.surfaces.size());
  for (const robot::ContactSurface& s : robot.surfaces) {
    SurfaceFrame f;
    f.link = model.link_index(s.frame);
    f.origin_in_link = s.pose.translation();
    f.rotation_in_link = s.pose.linear();
    f.corners_in_link = s.corners_in_frame();
    frames.push_back(f);
  }
  return frames;
}

}  // namespace mindstep::controller
