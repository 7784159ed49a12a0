#include "robot/contact_surface.h"

#include <set>
#include <stdexcept>

#include "common/config.h"

namespace mindstep::robot {

using common::YamlNode;

std::array<Eigen::Vector3d, 4> ContactSurface::corners_in_frame() const {
  return {pose * Eigen::Vector3d(-half_x, -half_y, 0.0),
          pose * Eigen::Vector3d(half_x, -half_y, 0.0), pose * Eigen::Vector3d(half_x, half_y, 0.0),
          pose * Eigen::Vector3d(-half_x, half_y, 0.0)};
}

ContactSurface read_surface(const YamlNode& node, const char* frame_key, bool with_friction) {
  if (with_friction) {
    node.expect_map({"name", frame_key, "pose", "half_x", "half_y", "friction"});
  } else {
    node.expect_map({"name", frame_key, "pose", "half_x", "half_y"});
  }
  ContactSurface s;
  s.name = node.at("name").as_string();
  s.frame = node.at(frame_key).as_string();
  s.pose = node.at("pose").as_pose();
  s.half_x = node.at("half_x").as_positive();
  s.half_y = node.at("half_y").as_positive();
  if (with_friction) {
    s.friction = node.at("friction").as_positive();
  }
  return s;
}

std::vector<ContactSurface> load_robot_surfaces(const std::filesystem::path& file) {
  const YamlNode root = YamlNode::load_file(file);
  root.expect_map({"surfaces"});
  const YamlNode list = root.at("surfaces");
  list.expect_sequence();
  std::vector<ContactSurface> out;
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    out.push_back(read_surface(list[i], "link", false));
    if (!names.insert(out.back().name).second) {
      list[i].at("name").fail("duplicate surface name '" + out.back().name + "'");
    }
  }
  return out;
}

const ContactSurface* find_surface(const std::vector<ContactSurface>& surfaces,
                                   const std::string& name) {
  for (const ContactSurface& s : surfaces) {
    if (s.name == name) {
      return &s;
    }
  }
  return nullptr;
}

}  // namespace mindstep::robot
