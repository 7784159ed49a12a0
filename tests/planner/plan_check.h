#pragma once
// Independent checks of a planned posture, written apart from the planner and its posture
// generator: contact placements by a fresh forward-kinematics walk against the scene surface
// frames, static equilibrium re-solved by NNLS over the friction-pyramid edges of the contacts
// that carry load, collision distances by fresh FCL objects, joint limits against the URDF.

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "nnls.h"
#include "plan/contact_plan.h"
#include "robot/collision_geometry.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::planner::test {

struct PostureCheck {
  double position = 0.0;      ///< worst contact position error, m
  double normal_dot = -1.0;   ///< worst (largest) dot of robot and scene normals (want -1)
  double yaw = 0.0;           ///< worst yaw error, rad
  double nnls_force = 0.0;    ///< residual of the best nonnegative edge-force fit, N
  double nnls_moment = 0.0;   ///< N·m
  double min_distance = 1e9;  ///< m, robot vs scene bodies (not touched) and self pairs
  std::string closest;
  double joint_limit = 0.0;  ///< worst excess over a joint limit
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
};

inline std::shared_ptr<fcl::CollisionGeometryd> fcl_shape(const robot::CollisionShape& s) {
  if (s.type == robot::CollisionShape::Type::Box) {
    return std::make_shared<fcl::Boxd>(2.0 * s.half_extents);
  }
  if (s.type == robot::CollisionShape::Type::Cylinder) {
    return std::make_shared<fcl::Cylinderd>(s.radius, s.length);
  }
  return std::make_shared<fcl::Sphered>(s.radius);
}

/// Distance when apart; -1 when the shapes intersect (only the sign matters then).
inline double fcl_distance(const fcl::CollisionGeometryd& a, const Eigen::Isometry3d& pa,
                           const fcl::CollisionGeometryd& b, const Eigen::Isometry3d& pb) {
  fcl::DistanceRequestd request;
  request.distance_tolerance = 1e-10;
  fcl::DistanceResultd result;
  fcl::distance(&a, fcl::Transform3d(pa.matrix()), &b, fcl::Transform3d(pb.matrix()), request,
                result);
  return result.min_distance > 0.0 ? result.min_distance : -1.0;
}

/// Checks one plan state's posture; `loaded[i]` says whether contact i may carry force. `held`:
/// further contacts the posture keeps kinematically without load (a remove state's freed
/// surface, still down): their link is not collision-checked against their scene body.
inline PostureCheck check_state_posture(const robot::RobotModel& model, const robot::Scene& scene,
                                        const plans::PlanState& state,
                                        const std::vector<bool>& loaded,
                                        const std::vector<robot::GoalContact>& held = {}) {
  PostureCheck c;
  robot::KinematicTree tree(model);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  tree.forward(state.base_pose(), state.joint_position, poses);
  c.com = tree.center_of_mass(poses);
  std::vector<Eigen::Vector3d> columns_f, columns_m;
  std::set<std::pair<std::string, std::string>> touching;
  for (const robot::GoalContact& h : held) {
    touching.insert({model.surface(h.robot_surface).frame, scene.surface(h.scene_surface).frame});
  }
  for (std::size_t i = 0; i < state.contacts.size(); ++i) {
    const plans::ContactPlacement& k = state.contacts[i];
    const robot::ContactSurface& rs = model.surface(k.robot_surface);
    const Eigen::Isometry3d link = poses[tree.link_index(rs.frame)];
    const Eigen::Isometry3d surface = link * rs.pose;
    const robot::SceneBody& body = scene.body(scene.surface(k.scene_surface).frame);
    const Eigen::Isometry3d sf = body.pose * scene.surface(k.scene_surface).pose;
    const Eigen::Vector3d target = sf * Eigen::Vector3d(k.x, k.y, 0.0);
    c.position = std::max(c.position, (surface.translation() - target).norm());
    c.normal_dot = std::max(c.normal_dot, surface.linear().col(2).dot(sf.linear().col(2)));
    const Eigen::Vector3d x_in_scene = sf.linear().transpose() * surface.linear().col(0);
    c.yaw = std::max(c.yaw, std::abs(std::remainder(
                                std::atan2(x_in_scene.y(), x_in_scene.x()) - k.yaw, 2.0 * M_PI)));
    touching.insert({rs.frame, body.name});
    if (!loaded[i]) {
      continue;
    }
    const double mu = scene.surface(k.scene_surface).friction;
    const Eigen::Vector3d n = sf.linear().col(2), tx = sf.linear().col(0), ty = sf.linear().col(1);
    const Eigen::Vector3d edges[4] = {(n + mu * tx).normalized(), (n - mu * tx).normalized(),
                                      (n + mu * ty).normalized(), (n - mu * ty).normalized()};
    for (const Eigen::Vector3d& corner : rs.corners_in_frame()) {
      const Eigen::Vector3d p = link * corner;
      for (const Eigen::Vector3d& e : edges) {
        columns_f.push_back(e);
        columns_m.push_back(p.cross(e));
      }
    }
  }
  Eigen::MatrixXd a(6, static_cast<Eigen::Index>(columns_f.size()));
  for (std::size_t j = 0; j < columns_f.size(); ++j) {
    a.col(static_cast<Eigen::Index>(j)) << columns_f[j], columns_m[j];
  }
  const Eigen::Vector3d weight(0.0, 0.0, tree.total_mass() * 9.81);
  Eigen::VectorXd b(6);
  b << weight, c.com.cross(weight);
  const Eigen::VectorXd r = a * nnls(a, b) - b;
  c.nnls_force = r.head<3>().norm();
  c.nnls_moment = r.tail<3>().norm();

  const auto shapes = robot::collision_shapes(model);
  for (const robot::CollisionShape& s : shapes) {
    const auto g = fcl_shape(s);
    const Eigen::Isometry3d ps = poses[tree.link_index(s.link)] * s.origin;
    for (const robot::SceneBody& body : scene.bodies) {
      if (touching.count({s.link, body.name}) != 0) {
        continue;
      }
      const double d = fcl_distance(*g, ps, fcl::Boxd(2.0 * body.half_extents), body.pose);
      if (d < c.min_distance) {
        c.min_distance = d;
        c.closest = s.link + " / " + body.name;
      }
    }
    for (const auto& [la, lb] : model.self_collision_pairs) {
      if (s.link != la) {
        continue;
      }
      for (const robot::CollisionShape& o : shapes) {
        if (o.link == lb) {
          const double d =
              fcl_distance(*g, ps, *fcl_shape(o), poses[tree.link_index(o.link)] * o.origin);
          if (d < c.min_distance) {
            c.min_distance = d;
            c.closest = la + " / " + lb;
          }
        }
      }
    }
  }
  for (std::size_t j = 0; j < model.actuated_joints.size(); ++j) {
    const robot::JointInfo& info = model.joint(model.actuated_joints[j]);
    const double v = state.joint_position[static_cast<Eigen::Index>(j)];
    c.joint_limit = std::max({c.joint_limit, info.lower - v, v - info.upper});
  }
  return c;
}

}  // namespace mindstep::planner::test
