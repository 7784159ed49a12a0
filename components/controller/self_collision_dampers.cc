#include "controller/self_collision_dampers.h"

#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "controller/damper_parameters.h"
#include "robot/collision_geometry.h"
#include "robot/fcl_geometry.h"

namespace mindstep::controller {

void SelfCollisionConfig::validate() const {
  validate_damper_parameters("SelfCollisionConfig", influence_distance, safety_distance, gain,
                             max_acceleration);
}

struct SelfCollisionDampers::Impl {
  struct Shape {
    int link = -1;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    std::shared_ptr<fcl::CollisionGeometry<double>> geometry;
    double radius = 0.0;  // bounding sphere about the shape origin, m
  };
  std::vector<Shape> shapes;
  std::vector<std::pair<int, int>> pairs;  // indices into shapes
  Eigen::RowVectorXd row_a;                // nᵀ J_a(p_a), workspace
};

SelfCollisionDampers::SelfCollisionDampers(const robot::RobotModel& model,
                                           const dynamics::SimbodyRobot& robot,
                                           const SelfCollisionConfig& config)
    : impl_(std::make_unique<Impl>()), config_(config) {
  config_.validate();
  for (const auto& [link_a, link_b] : model.self_collision_pairs) {
    std::vector<int> a, b;
    for (const auto& [link, ids] : {std::pair{&link_a, &a}, std::pair{&link_b, &b}}) {
      for (const robot::CollisionShape& s : robot::collision_shapes(model, *link)) {
        auto geometry = robot::fcl_geometry(s);
        if (!geometry) continue;
        ids->push_back(static_cast<int>(impl_->shapes.size()));
        impl_->shapes.push_back(
            {robot.link_index(s.link), s.origin, std::move(geometry), robot::bounding_radius(s)});
      }
    }
    for (int i : a) {
      for (int j : b) impl_->pairs.emplace_back(i, j);
    }
  }
  impl_->row_a = Eigen::RowVectorXd::Zero(robot.num_velocities());
}

SelfCollisionDampers::~SelfCollisionDampers() = default;

int SelfCollisionDampers::num_shape_pairs() const { return static_cast<int>(impl_->pairs.size()); }

int SelfCollisionDampers::assemble(const dynamics::SimbodyRobot& robot,
                                   const Eigen::Ref<const Eigen::VectorXd>& nu, double dt,
                                   Eigen::Ref<Eigen::MatrixXd> C,
                                   Eigen::Ref<Eigen::VectorXd> lower) {
  const double di = config_.influence_distance;
  const double ds = config_.safety_distance;
  min_distance_ = std::numeric_limits<double>::infinity();
  int rows = 0;
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.enable_signed_distance = false;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  for (const auto& [ia, ib] : impl_->pairs) {
    const Impl::Shape& a = impl_->shapes[static_cast<std::size_t>(ia)];
    const Impl::Shape& b = impl_->shapes[static_cast<std::size_t>(ib)];
    const Eigen::Isometry3d pose_a = robot.link_pose(a.link);
    const Eigen::Isometry3d pose_b = robot.link_pose(b.link);
    const Eigen::Isometry3d shape_a = pose_a * a.origin;
    const Eigen::Isometry3d shape_b = pose_b * b.origin;
    // Bounding spheres farther apart than d_i: no constraint, and no GJK query.
    const double bound =
        (shape_b.translation() - shape_a.translation()).norm() - a.radius - b.radius;
    if (bound >= di) {
      min_distance_ = std::min(min_distance_, bound);
      continue;
    }
    const fcl::Transform3d ta(shape_a.matrix());
    const fcl::Transform3d tb(shape_b.matrix());
    fcl::DistanceResultd result;
    fcl::distance(a.geometry.get(), ta, b.geometry.get(), tb, request, result);
    const double d = result.min_distance;
    min_distance_ = std::min(min_distance_, d);
    // In penetration the nearest points are not meaningful: nothing a damper can use.
    if (!(d > 1e-6) || d >= di) continue;
    const Eigen::Vector3d pa = result.nearest_points[0];
    const Eigen::Vector3d pb = result.nearest_points[1];
    const Eigen::Vector3d n = (pb - pa) / (pb - pa).norm();
    if (!n.allFinite()) continue;
    const Eigen::Vector3d la = pose_a.inverse() * pa;
    const Eigen::Vector3d lb = pose_b.inverse() * pb;
    const Eigen::Vector3d bias = robot.frame_bias_acceleration(b.link, lb).head<3>() -
                                 robot.frame_bias_acceleration(a.link, la).head<3>();
    // ḋ = nᵀ(J_b − J_a) nu: only this one row is needed, so two row queries (a walk of each
    // link's path to the root, no allocation) replace two full 6 x nv frame Jacobians.
    auto row = C.row(rows);
    robot.frame_jacobian_row(b.link, lb, n, row);
    robot.frame_jacobian_row(a.link, la, n, impl_->row_a);
    row -= impl_->row_a;
    const double d_dot = row.dot(nu);
    const double wanted = (-config_.gain * (d - ds) / (di - ds) - d_dot) / dt - n.dot(bias);
    lower[rows] = std::min(wanted, config_.max_acceleration);
    ++rows;
  }
  return rows;
}

}  // namespace mindstep::controller
