#include "controller/constraints/contact_constraints.h"

#include <utility>

#include "controller/whole_body_qp.h"

namespace mindstep::controller {

ContactConstraints::ContactConstraints(std::vector<SurfaceFrame> surfaces,
                                       std::vector<Eigen::Vector3d> scene_normal,
                                       std::vector<double> scene_friction,
                                       const ContactConstraintParameters& params, int nv,
                                       int max_contacts)
    : surfaces_(std::move(surfaces)),
      scene_normal_(std::move(scene_normal)),
      scene_friction_(std::move(scene_friction)),
      params_(params),
      J_(Eigen::MatrixXd::Zero(6, nv)),
      Gamma_(Eigen::MatrixXd::Zero(6, kContactGenerators * max_contacts)),
      JtG_(Eigen::MatrixXd::Zero(nv, kContactGenerators * max_contacts)),
      generators_(static_cast<std::size_t>(max_contacts)),
      friction_(static_cast<std::size_t>(max_contacts), 0.0) {}

void ContactConstraints::assemble(const QpLayout& layout, const RobotDynamics& dynamics,
                                  const std::vector<ActiveContact>& contacts, QpStorage& qp,
                                  std::vector<ContactForces>& out) {
  const dynamics::SimbodyRobot& robot = *dynamics.model;
  const int nv = layout.nv;
  const double s = params_.force_scale;
  for (int c = 0; c < layout.nc; ++c) {
    const ActiveContact& active = contacts[static_cast<std::size_t>(c)];
    const SurfaceFrame& si = surfaces_[static_cast<std::size_t>(active.robot_surface)];
    const Eigen::Isometry3d link_pose = robot.link_pose(si.link);
    const Eigen::Vector3d origin = link_pose * si.origin_in_link;
    robot.frame_jacobian(si.link, si.origin_in_link, J_);
    const Eigen::Matrix<double, 6, 1> bias =
        robot.frame_bias_acceleration(si.link, si.origin_in_link);

    const Eigen::Vector3d normal = scene_normal_[static_cast<std::size_t>(active.scene_surface)];
    const double mu =
        params_.friction_margin * scene_friction_[static_cast<std::size_t>(active.scene_surface)];
    friction_[static_cast<std::size_t>(c)] = mu;
    const Eigen::Vector3d t1 = normal.unitOrthogonal();
    const Eigen::Vector3d t2 = normal.cross(t1);
    std::array<Eigen::Vector3d, 4>& gen = generators_[static_cast<std::size_t>(c)];
    gen[0] = (normal + mu * t1).normalized();
    gen[1] = (normal - mu * t1).normalized();
    gen[2] = (normal + mu * t2).normalized();
    gen[3] = (normal - mu * t2).normalized();

    ContactForces& cf = out[static_cast<std::size_t>(c)];
    cf.robot_surface = active.robot_surface;
    cf.normal = normal;
    cf.friction = mu;
    auto gamma = Gamma_.middleCols(kContactGenerators * c, kContactGenerators);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d corner = link_pose * si.corners_in_link[static_cast<std::size_t>(k)];
      cf.corner_position[static_cast<std::size_t>(k)] = corner;
      const Eigen::Vector3d r = corner - origin;
      for (int i = 0; i < 4; ++i) {
        const Eigen::Vector3d& gi = gen[static_cast<std::size_t>(i)];
        gamma.col(4 * k + i).head<3>() = gi;
        gamma.col(4 * k + i).tail<3>() = r.cross(gi);
      }
    }
    JtG_.middleCols(kContactGenerators * c, kContactGenerators).noalias() =
        s * J_.transpose() * gamma;

    const int row = 6 + 6 * c;
    qp.A_eq.block(row, 0, 6, nv) = J_;
    Eigen::Matrix<double, 6, 1> velocity;
    velocity.noalias() = J_ * dynamics.nu;  // into fixed storage: a nested product would allocate
    qp.b_eq.segment<6>(row) = -bias - params_.contact_damping * velocity;
    // Tilt alignment: a link set down slightly tilted touches with one edge, and holding it there
    // (zero acceleration) would keep the QP distributing force over corners that do not touch.
    // The rotational rows therefore also turn the surface normal onto the opposite of the scene
    // normal (rotation about the touching edge is what the physical contact allows); flat on the
    // surface the term vanishes.
    const Eigen::Vector3d robot_normal = link_pose.linear() * si.rotation_in_link.col(2);
    qp.b_eq.segment<3>(row + 3) += params_.contact_tilt_gain * robot_normal.cross(-normal);
  }
}

void ContactConstraints::report_forces(const QpLayout& layout,
                                       const Eigen::Ref<const Eigen::VectorXd>& w,
                                       std::vector<ContactForces>& out) const {
  const double s = params_.force_scale;
  for (int c = 0; c < layout.nc; ++c) {
    ContactForces& cf = out[static_cast<std::size_t>(c)];
    const std::array<Eigen::Vector3d, 4>& gen = generators_[static_cast<std::size_t>(c)];
    const Eigen::Vector3d center = 0.25 * (cf.corner_position[0] + cf.corner_position[1] +
                                           cf.corner_position[2] + cf.corner_position[3]);
    cf.force.setZero();
    cf.moment.setZero();
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector3d f = Eigen::Vector3d::Zero();
      for (int i = 0; i < 4; ++i) {
        f += s * w[kContactGenerators * c + 4 * k + i] * gen[static_cast<std::size_t>(i)];
      }
      cf.corner_force[static_cast<std::size_t>(k)] = f;
      cf.force += f;
      cf.moment += (cf.corner_position[static_cast<std::size_t>(k)] - center).cross(f);
    }
  }
}

std::vector<Eigen::Vector3d> scene_normals(const robot::Scene& scene) {
  std::vector<Eigen::Vector3d> normals;
  for (const robot::ContactSurface& s : scene.surfaces) {
    normals.push_back(scene.surface_in_world(s.name).linear().col(2));
  }
  return normals;
}

std::vector<double> scene_frictions(const robot::Scene& scene) {
  std::vector<double> friction;
  for (const robot::ContactSurface& s : scene.surfaces) friction.push_back(s.friction);
  return friction;
}

}  // namespace mindstep::controller
