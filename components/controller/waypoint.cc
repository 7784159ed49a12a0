#include "controller/waypoint.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "controller/config_check.h"

namespace mindstep::controller {

namespace {
constexpr double kTiny = 1e-9;  // m (or unit-vector norm) below which a direction is undefined
}  // namespace

void WaypointConfig::validate() const {
  require_field("WaypointConfig", std::isfinite(height), "height", height, "a finite number (m)");
  require_field("WaypointConfig", std::isfinite(height_step) && height_step > 0.0, "height_step",
                height_step, "a finite positive number (m)");
  require_field("WaypointConfig", std::isfinite(min_height), "min_height", min_height,
                "a finite number (m)");
  require_field("WaypointConfig", std::isfinite(max_height) && max_height > min_height,
                "max_height", max_height, "a finite number > min_height (m)");
  require_field("WaypointConfig", height >= min_height && height <= max_height, "height", height,
                "a value within [min_height, max_height]");
  require_field(
      "WaypointConfig",
      std::isfinite(threshold_fraction) && threshold_fraction > 0.0 && threshold_fraction <= 1.0,
      "threshold_fraction", threshold_fraction, "a value in (0, 1]");
  require_field("WaypointConfig", gravity.allFinite() && gravity.norm() > kTiny, "gravity",
                gravity.norm(), "a finite non-zero vector (m/s²)");
}

const char* waypoint_clip_name(WaypointClip clip) {
  switch (clip) {
    case WaypointClip::None:
      return "none";
    case WaypointClip::AtMinimum:
      return "at minimum height";
    case WaypointClip::AtMaximum:
      return "at maximum height";
    case WaypointClip::InvalidCommand:
      return "invalid command";
  }
  return "?";
}

Waypoint::Waypoint(const WaypointConfig& config) : config_(config) {
  config_.validate();
  height_ = config_.height;
}

void Waypoint::reset(const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                     const Eigen::Vector3d& goal_normal, const Eigen::Vector3d& fallback_u) {
  start_ = start;
  goal_ = goal;
  const Eigen::Vector3d n = goal_normal.normalized();
  // P_{s,g}: P_s projected on the goal-contact surface plane (through P_g, normal n).
  start_projected_ = start - n * n.dot(start - goal);
  const Eigen::Vector3d along = goal - start_projected_;
  degenerate_ = along.norm() < kTiny;
  if (degenerate_) {
    const Eigen::Vector3d f = fallback_u - n * n.dot(fallback_u);
    u_ = f.norm() > kTiny ? f.normalized() : n.unitOrthogonal();
  } else {
    u_ = along / along.norm();
  }
  const Eigen::Vector3d z = -config_.gravity.normalized();
  const Eigen::Vector3d v = u_.cross(z.cross(u_));  // = z - (u·z) u, of norm sqrt(1 - (u·z)²)
  v_ = v.norm() > kTiny ? Eigen::Vector3d(v.normalized()) : n;
  height_ = config_.height;
  commands_ = 0;
  update_position();
  // The plane's offset along u depends only on P_s and the mid-point: commands move P_w along
  // v ⟂ u, so it is computed once here.
  threshold_point_ = start_ + config_.threshold_fraction * (position_ - start_);
}

void Waypoint::update_position() {
  // Eq. 8 with the current height: P_w = P_g - ½ P_{s,g}P_g + h v.
  position_ = goal_ - 0.5 * (goal_ - start_projected_) + height_ * v_;
}

WaypointStatus Waypoint::apply_command(int command) {
  WaypointStatus status;
  if (command < -1 || command > 1) {
    status.clip = WaypointClip::InvalidCommand;
    status.requested_height = height_;
    status.height = height_;
    status.commands = commands_;
    return status;
  }
  ++commands_;
  // Eq. 9: t = 1 adds c_1 δh to the default h; t > 1 adds c_t δh to the previous way-point. Both
  // are "height += c_t δh" on the same line P_mid + h v.
  status.requested_height = height_ + command * config_.height_step;
  double h = status.requested_height;
  if (h < config_.min_height) {
    h = config_.min_height;
    status.clip = WaypointClip::AtMinimum;
  } else if (h > config_.max_height) {
    h = config_.max_height;
    status.clip = WaypointClip::AtMaximum;
  }
  height_ = h;
  update_position();
  status.height = height_;
  status.commands = commands_;
  return status;
}

double Waypoint::threshold_distance(const Eigen::Vector3d& p) const {
  return u_.dot(p - threshold_point_);
}

}  // namespace mindstep::controller
