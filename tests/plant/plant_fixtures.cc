#include "plant_fixtures.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "support/shared_data.h"

namespace mindstep::plant::test {

robot::RobotModel hrp2_model() {
  return robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml");
}

robot::Scene hrp2_scene(const robot::RobotModel& model, const std::string& name) {
  return robot::load_scene(mindstep::test::source_dir() / "models/scenes" / (name + ".yaml"),
                           model);
}

namespace {

// Reads the first <planar_surface> of an rsdf file: its origin (xyz, rpy) and the extent of its
// points. The rsdf's surface z axis points into the foot; ours points out of it, hence the flip.
robot::ContactSurface read_rsdf_sole(const std::filesystem::path& file, const std::string& name) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::regex surface_re(
      R"re(<planar_surface name="[^"]*" link="([^"]+)">([\s\S]*?)</planar_surface>)re");
  std::smatch m;
  if (!std::regex_search(text, m, surface_re)) {
    throw std::runtime_error(file.string() + ": no <planar_surface>");
  }
  const std::string link = m[1];
  const std::string body = m[2];
  const std::regex origin_re(R"re(<origin rpy="([^"]+)" xyz="([^"]+)")re");
  std::smatch o;
  if (!std::regex_search(body, o, origin_re)) throw std::runtime_error(file.string() + ": origin");
  std::istringstream rpy_in(o[1].str()), xyz_in(o[2].str());
  double r, p, y, x0, y0, z0;
  rpy_in >> r >> p >> y;
  xyz_in >> x0 >> y0 >> z0;
  double hx = 0.0, hy = 0.0;
  const std::regex point_re(R"re(<point xy="([^"]+)")re");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), point_re);
       it != std::sregex_iterator(); ++it) {
    std::istringstream pin((*it)[1].str());
    double px, py;
    pin >> px >> py;
    hx = std::max(hx, std::abs(px));
    hy = std::max(hy, std::abs(py));
  }
  robot::ContactSurface s;
  s.name = name;
  s.frame = link;
  s.pose = Eigen::Isometry3d::Identity();
  s.pose.translation() = Eigen::Vector3d(x0, y0, z0);
  s.pose.linear() = (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()) *
                     Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  s.half_x = hx;
  s.half_y = hy;
  return s;
}

}  // namespace

std::optional<robot::RobotModel> jvrc1_model() {
  const std::filesystem::path urdf = mindstep::test::shared_path("models/jvrc1/urdf/jvrc1.urdf");
  if (urdf.empty()) return std::nullopt;
  const std::filesystem::path rsdf = urdf.parent_path().parent_path() / "rsdf/jvrc1";
  std::vector<robot::ContactSurface> soles{read_rsdf_sole(rsdf / "L_ANKLE_P_S.rsdf", "LeftSole"),
                                           read_rsdf_sole(rsdf / "R_ANKLE_P_S.rsdf", "RightSole")};
  return robot::load_robot_urdf(urdf, soles);
}

std::map<std::string, double> jvrc1_posture() {
  std::map<std::string, double> p;
  for (const char* side : {"R_", "L_"}) {
    const std::string s = side;
    p[s + "HIP_P"] = -0.38;
    p[s + "KNEE"] = 0.72;
    p[s + "ANKLE_P"] = -0.33;
    p[s + "ELBOW_P"] = -0.5;
  }
  return p;
}

robot::Scene flat_scene(const Eigen::Isometry3d& base, const std::map<std::string, double>& posture,
                        const std::vector<std::string>& contacts, double mu) {
  robot::Scene scene;
  scene.name = "test_flat";
  robot::SceneBody floor;
  floor.name = "floor";
  floor.half_extents = Eigen::Vector3d(5.0, 5.0, 0.05);
  floor.pose = Eigen::Isometry3d::Identity();
  floor.pose.translation() = Eigen::Vector3d(0, 0, -0.05);
  scene.bodies.push_back(floor);
  robot::ContactSurface top;
  top.name = "floor_top";
  top.frame = "floor";
  top.pose = Eigen::Isometry3d::Identity();
  top.pose.translation() = Eigen::Vector3d(0, 0, 0.05);
  top.half_x = 5.0;
  top.half_y = 5.0;
  top.friction = mu;
  scene.surfaces.push_back(top);
  scene.base_pose = base;
  scene.posture = posture;
  for (const std::string& c : contacts) scene.initial_contacts.push_back({c, "floor_top"});
  return scene;
}

robot::Scene empty_scene(const Eigen::Isometry3d& base,
                         const std::map<std::string, double>& posture) {
  robot::Scene scene;
  scene.name = "test_empty";
  scene.base_pose = base;
  scene.posture = posture;
  return scene;
}

dynamics::FloatingBaseState random_state(const dynamics::SimbodyRobot& robot, std::mt19937& rng,
                                         double vmax, double margin) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> vel(-vmax, vmax);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int n = robot.num_joints();
  dynamics::FloatingBaseState s = dynamics::FloatingBaseState::zero(n);
  for (int j = 0; j < n; ++j) {
    const robot::JointInfo& info = robot.model().joint(robot.joint_names()[j]);
    double lo = info.lower + margin, hi = info.upper - margin;
    if (info.type == robot::JointInfo::Type::Continuous || !(lo < hi)) {
      lo = -M_PI;
      hi = M_PI;
    }
    s.joint_positions[j] = lo + (hi - lo) * unit(rng);
    s.joint_velocities[j] = vel(rng);
  }
  s.base_position = Eigen::Vector3d(vel(rng), vel(rng), 1.0 + vel(rng));
  s.base_orientation =
      Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
  s.base_linear_velocity = Eigen::Vector3d(vel(rng), vel(rng), vel(rng));
  s.base_angular_velocity = Eigen::Vector3d(vel(rng), vel(rng), vel(rng));
  return s;
}

}  // namespace mindstep::plant::test
