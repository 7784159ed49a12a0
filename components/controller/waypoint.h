#pragma once
// The brain-steered way-point of a contact-adding step (paper §5, eq. 8-9, Figure 2): a point
// above the middle of the path from the start to the goal of the contact link, raised or lowered
// along the "generalized vertical" v by the decoder command c_t, plus the threshold plane whose
// crossing switches the FSM from "to way-point" to "to goal".

#include <Eigen/Geometry>

namespace mindstep::controller {

struct WaypointConfig {
  double height = 0.10;        ///< h of eq. 8: default height of the way-point along v, m
  double height_step = 0.005;  ///< δh of eq. 9: change of height per command c_t = ±1, m
  /// Heights are measured along v from the path mid-point P_g - ½ P_{s,g}P_g, which lies on the
  /// goal-surface plane (on a horizontal goal surface: the height above it).
  /// Lowest allowed height, m: keeps the way-point above the goal surface plus a margin. Must be
  /// <= height.
  double min_height = 0.02;
  /// Highest allowed height, m. Must be >= height.
  double max_height = 0.40;
  /// The threshold plane passes through P_s + threshold_fraction (P_w - P_s) with normal u; in
  /// (0, 1]: 1 puts it through the way-point itself.
  double threshold_fraction = 0.7;
  /// Gravity, world frame (m/s²); z = -g/|g|.
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);

  /// Throws std::invalid_argument naming the field and value when a field is out of range.
  void validate() const;
};

/// Why a command did not move the way-point by exactly c_t δh.
enum class WaypointClip {
  None,            ///< applied as eq. 9 says
  AtMinimum,       ///< the height would fall below min_height: clamped to it
  AtMaximum,       ///< the height would exceed max_height: clamped to it
  InvalidCommand,  ///< c_t not in {-1, 0, +1}: ignored
};

const char* waypoint_clip_name(WaypointClip clip);

/// Outcome of one command.
struct WaypointStatus {
  WaypointClip clip = WaypointClip::None;
  double requested_height = 0.0;  ///< m, the height eq. 9 asked for
  double height = 0.0;            ///< m, the height now in force
  int commands = 0;               ///< commands received since reset (t of eq. 9)
  bool clipped() const { return clip != WaypointClip::None; }
};

/// One contact-adding step's way-point. Value type, no allocation anywhere.
class Waypoint {
 public:
  /// Throws std::invalid_argument (see WaypointConfig::validate).
  explicit Waypoint(const WaypointConfig& config = {});

  /// Starts a step: P_s (start position of the contact link, world, m), P_g (its goal position,
  /// world, m, on the goal contact surface) and the goal surface's outward unit normal (world).
  /// Sets the default way-point of eq. 8. When P_s projects onto P_g (no motion along the goal
  /// plane) u is undefined; the projection of the goal surface's `fallback_u` (e.g. its x axis)
  /// is used instead and degenerate() reports it. When u is parallel to z (v = u × (z × u)
  /// vanishes) v is taken as the goal normal. No allocation.
  void reset(const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
             const Eigen::Vector3d& goal_normal,
             const Eigen::Vector3d& fallback_u = Eigen::Vector3d::UnitX());

  /// Applies one decoder command c_t ∈ {-1, 0, +1} (eq. 9; the first command after reset is
  /// t = 1). Called at the decoder rate (128 Hz) from the control loop: no allocation.
  WaypointStatus apply_command(int command);

  const Eigen::Vector3d& position() const { return position_; }  ///< P_w, world, m
  const Eigen::Vector3d& start() const { return start_; }        ///< P_s
  const Eigen::Vector3d& goal() const { return goal_; }          ///< P_g
  const Eigen::Vector3d& start_on_goal_plane() const { return start_projected_; }  ///< P_{s,g}
  const Eigen::Vector3d& u() const { return u_; }  ///< unit, from P_{s,g} to P_g
  const Eigen::Vector3d& v() const { return v_; }  ///< unit generalized vertical, ⟂ u
  double height() const { return height_; }        ///< current h (+ Σ c δh), m
  int commands() const { return commands_; }
  bool degenerate() const { return degenerate_; }
  const WaypointConfig& config() const { return config_; }

  /// Threshold plane: point (world, m) and unit normal u. The plane does not move when commands
  /// move the way-point (v ⟂ u), so a crossing never "un-happens".
  const Eigen::Vector3d& threshold_point() const { return threshold_point_; }
  const Eigen::Vector3d& threshold_normal() const { return u_; }
  /// Signed distance (m) of `p` past the threshold plane (> 0: crossed). No allocation.
  double threshold_distance(const Eigen::Vector3d& p) const;
  bool crossed(const Eigen::Vector3d& p) const { return threshold_distance(p) >= 0.0; }

 private:
  void update_position();

  WaypointConfig config_;
  Eigen::Vector3d start_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d start_projected_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d u_ = Eigen::Vector3d::UnitX();
  Eigen::Vector3d v_ = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d threshold_point_ = Eigen::Vector3d::Zero();
  double height_ = 0.0;
  int commands_ = 0;
  bool degenerate_ = false;
};

}  // namespace mindstep::controller
