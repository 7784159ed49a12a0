#include "controller/balance_monitor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "controller/config_check.h"

namespace mindstep::controller {

void BalanceMonitorConfig::validate() const {
  require_field("BalanceMonitorConfig", std::isfinite(max_tilt) && max_tilt > 0.0, "max_tilt",
                max_tilt, "a finite value > 0 (rad)");
  require_field("BalanceMonitorConfig", std::isfinite(max_com_drop) && max_com_drop > 0.0,
                "max_com_drop", max_com_drop, "a finite value > 0 (m)");
  require_field("BalanceMonitorConfig",
                std::isfinite(max_contact_offset) && max_contact_offset > 0.0, "max_contact_offset",
                max_contact_offset, "a finite value > 0 (m)");
}

const char* to_string(BalanceLoss loss) {
  switch (loss) {
    case BalanceLoss::None:
      return "balanced";
    case BalanceLoss::BaseTilted:
      return "base tipped over";
    case BalanceLoss::ComDropped:
      return "CoM sank below the plan";
    case BalanceLoss::ContactSlipped:
      return "contact slid or lifted off its placement";
  }
  return "?";
}

std::string describe(const BalanceReport& report, const robot::RobotModel& robot) {
  if (!report.lost()) return "";
  char what[160];
  if (report.loss == BalanceLoss::BaseTilted) {
    std::snprintf(what, sizeof what, "base tilted %.2f rad", report.value);
  } else if (report.loss == BalanceLoss::ComDropped) {
    std::snprintf(what, sizeof what, "CoM %.3f m below the plan's lowest", report.value);
  } else {
    std::snprintf(what, sizeof what, "%s %.3f m from its placement",
                  robot.surfaces[static_cast<std::size_t>(report.surface)].name.c_str(),
                  report.value);
  }
  char text[320];
  std::snprintf(text, sizeof text, "%s at t = %.3f s in plan state %d (%s): %s",
                to_string(report.loss), report.time, report.target_state,
                fsm_phase_name(report.phase), what);
  return text;
}

BalanceMonitor::BalanceMonitor(const plans::ContactPlan& plan, const BalanceMonitorConfig& config)
    : config_((config.validate(), config)) {
  lowest_com_ = std::numeric_limits<double>::infinity();
  for (const plans::PlanState& s : plan.states) lowest_com_ = std::min(lowest_com_, s.com.z());
}

void BalanceMonitor::check(const FsmInput& in, const Eigen::Vector3d& base_up,
                           const FsmOutput& fsm) {
  if (report_.lost()) return;
  BalanceReport r;
  const double tilt = std::acos(std::clamp(base_up.z(), -1.0, 1.0));
  if (tilt > config_.max_tilt) {
    r.loss = BalanceLoss::BaseTilted;
    r.value = tilt;
  } else if (in.com.z() < lowest_com_ - config_.max_com_drop) {
    r.loss = BalanceLoss::ComDropped;
    r.value = lowest_com_ - in.com.z();
  } else {
    for (const ActiveContact& c : fsm.active_contacts) {
      const double offset =
          (in.surface_position[static_cast<std::size_t>(c.robot_surface)] - c.pose.translation())
              .norm();
      if (offset > config_.max_contact_offset) {
        r.loss = BalanceLoss::ContactSlipped;
        r.value = offset;
        r.surface = c.robot_surface;
        break;
      }
    }
  }
  if (!r.lost()) return;
  r.time = in.time;
  r.target_state = fsm.target_state;
  r.phase = fsm.phase;
  report_ = r;
}

}  // namespace mindstep::controller
