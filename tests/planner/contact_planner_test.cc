// The contact-transition search on the project's scenes. Every plan is checked independently of
// the planner: validate_contact_plan (the controller's own rules), and every posture re-checked by
// plan_check.h (fresh kinematics for the contacts and the CoM, NNLS for static equilibrium over the
// contacts that carry load, fresh FCL distances, URDF joint limits). The stair plan must have
// Figure 5's transition types in order.
#include "planner/contact_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "plan_check.h"
#include "support/shared_data.h"

namespace mindstep::planner {
namespace {

/// m: a remove state's CoM must project at least this far inside the remaining support (the
/// posture generator's support_margin is 0.015 m).
constexpr double kComMargin = 0.01;

using plans::TransitionType;

robot::RobotModel load_hrp2() {
  return robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml");
}

robot::Scene load(const std::string& name, const robot::RobotModel& model) {
  return robot::load_scene(mindstep::test::source_dir() / ("models/scenes/" + name + ".yaml"),
                           model);
}

/// Signed distance (m, > 0 inside) of a horizontal point from the boundary of the convex hull
/// of `points` (x-y only).
double inside_hull_margin(std::vector<Eigen::Vector2d> points, const Eigen::Vector2d& p) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {  // Andrew's monotone chain, CCW
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % hull.size()];
    const Eigen::Vector2d e = (b - a).normalized();
    margin = std::min(margin, e.x() * (p - a).y() - e.y() * (p - a).x());
  }
  return margin;
}

/// A remove state, checked from the plan alone (fresh kinematics): the freed surface is still at
/// its parent placement, so the controller can shift the CoM there with it down; the other
/// contacts hold the robot alone (expect_valid_plan's NNLS uses only the state's contacts); and
/// the CoM projects at least `com_margin` inside their support polygon. Returns that margin.
double expect_executable_remove(const robot::RobotModel& model, const robot::Scene& scene,
                                const plans::PlanState& parent, const plans::PlanState& s,
                                double com_margin) {
  const plans::ContactPlacement* freed = parent.find_contact(s.moved_surface);
  EXPECT_NE(freed, nullptr);
  if (freed == nullptr) return 0.0;
  robot::KinematicTree tree(model);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  tree.forward(s.base_pose(), s.joint_position, poses);
  const robot::ContactSurface& rs = model.surface(freed->robot_surface);
  const Eigen::Isometry3d surface = poses[tree.link_index(rs.frame)] * rs.pose;
  const Eigen::Isometry3d sf = scene.surface_in_world(freed->scene_surface);
  EXPECT_LT((surface.translation() - sf * Eigen::Vector3d(freed->x, freed->y, 0.0)).norm(), 1e-3)
      << "freed surface moved off its parent placement";
  EXPECT_LT((surface.linear().col(2) + sf.linear().col(2)).norm(), 1e-3)
      << "freed surface normal not opposite the scene normal";
  const double x_yaw = std::atan2((sf.linear().transpose() * surface.linear().col(0)).y(),
                                  (sf.linear().transpose() * surface.linear().col(0)).x());
  EXPECT_LT(std::abs(std::remainder(x_yaw - freed->yaw, 2.0 * M_PI)), 1e-2);
  // Support polygon of the remaining contacts, when they lie in one horizontal plane (friction
  // cannot hold a CoM outside it then).
  std::vector<Eigen::Vector2d> corners;
  for (const plans::ContactPlacement& k : s.contacts) {
    const Eigen::Isometry3d ksf = scene.surface_in_world(k.scene_surface);
    const Eigen::Isometry3d first = scene.surface_in_world(s.contacts.front().scene_surface);
    if (ksf.linear().col(2).z() < 0.999 ||
        std::abs(ksf.translation().z() - first.translation().z()) > 1e-3) {
      return std::numeric_limits<double>::quiet_NaN();  // not applicable
    }
    const robot::ContactSurface& ks = model.surface(k.robot_surface);
    for (const Eigen::Vector3d& c : ks.corners_in_frame()) {
      corners.push_back((poses[tree.link_index(ks.frame)] * c).head<2>());
    }
  }
  const double margin = inside_hull_margin(corners, s.com.head<2>());
  EXPECT_GE(margin, com_margin) << "CoM " << s.com.transpose() << " too close to the support edge";
  return margin;
}

/// Every state of `result` against the robot, the scene and the goal, independently.
void expect_valid_plan(const PlanningResult& result, const robot::RobotModel& model,
                       const robot::Scene& scene) {
  const plans::ContactPlan& plan = result.plan;
  ASSERT_FALSE(plan.states.empty());
  EXPECT_NO_THROW(plans::validate_contact_plan(plan, model, scene, "planned"));
  ASSERT_EQ(result.loaded.size(), plan.states.size());
  for (std::size_t i = 0; i < plan.states.size(); ++i) {
    SCOPED_TRACE("state " + std::to_string(i) + " (" +
                 plans::transition_name(plan.states[i].transition) + " " +
                 plan.states[i].moved_surface + ")");
    const plans::PlanState& s = plan.states[i];
    // An added contact carries no load in the state that adds it: the previous contacts hold the
    // robot while the controller moves the link (Figure 5).
    for (std::size_t k = 0; k < s.contacts.size(); ++k) {
      const bool added = s.transition == plans::TransitionType::AddContact &&
                         s.contacts[k].robot_surface == s.moved_surface;
      EXPECT_EQ(result.loaded[i][k], !added);
    }
    ASSERT_EQ(result.held.size(), plan.states.size());
    const test::PostureCheck c =
        test::check_state_posture(model, scene, s, result.loaded[i], result.held[i]);
    EXPECT_LT(c.position, 1e-3);
    EXPECT_LT(c.normal_dot, -0.9999);
    EXPECT_LT(c.yaw, 1e-2);
    EXPECT_LT(c.nnls_force, 1.0);
    EXPECT_LT(c.nnls_moment, 0.5);
    EXPECT_GT(c.min_distance, 0.0) << c.closest;
    EXPECT_LE(c.joint_limit, 1e-9);
    EXPECT_LT((c.com - s.com).norm(), 1e-9);
    EXPECT_LT(result.postures[i].residuals.torque_limit, 1.0);
    if (s.transition == plans::TransitionType::RemoveContact) {
      ASSERT_GT(i, 0u);
      const double margin =
          expect_executable_remove(model, scene, plan.states[i - 1], s, kComMargin);
      std::cout << "remove " << s.moved_surface << ": CoM " << s.com.transpose() << ", " << margin
                << " m inside the remaining support\n";
    }
  }
}

std::vector<plans::TransitionType> transitions(const plans::ContactPlan& plan) {
  std::vector<plans::TransitionType> t;
  for (const plans::PlanState& s : plan.states) t.push_back(s.transition);
  return t;
}

class ContactPlannerTest : public ::testing::Test {
 protected:
  robot::RobotModel model = load_hrp2();
};

TEST_F(ContactPlannerTest, StairFollowsFigure5) {
  const robot::Scene scene = load("stair", model);
  const ContactPlanner planner(model, scene);
  const PlanningResult r = planner.plan("stair");
  std::cout << r.plan.report << "\n";
  for (const std::string& line : r.trace) std::cout << line << "\n";
  ASSERT_TRUE(r.plan.complete) << r.plan.report;
  expect_valid_plan(r, model, scene);
  // Figure 5: weight onto one foot (remove), that foot... the free foot onto the step (add),
  // weight onto it (remove the other), the other foot onto the step (add).
  const std::vector<plans::TransitionType> figure5{
      plans::TransitionType::Initial, plans::TransitionType::RemoveContact,
      plans::TransitionType::AddContact, plans::TransitionType::RemoveContact,
      plans::TransitionType::AddContact};
  EXPECT_EQ(transitions(r.plan), figure5);
  ASSERT_EQ(r.plan.states.size(), 5u);
  // The foot lifted first is the one put on the step, then the other follows.
  EXPECT_EQ(r.plan.states[1].moved_surface, r.plan.states[2].moved_surface);
  EXPECT_EQ(r.plan.states[3].moved_surface, r.plan.states[4].moved_surface);
  EXPECT_NE(r.plan.states[1].moved_surface, r.plan.states[3].moved_surface);
  for (const plans::ContactPlacement& c : r.plan.states.back().contacts) {
    EXPECT_EQ(c.scene_surface, "step_top");
  }
  EXPECT_EQ(r.posture_calls, r.explored + r.infeasible + r.polished + r.led);

  // Short strides: each sole lands on the step nearest the floor placement it left, its heel
  // edge_margin past the step's front edge (not at the far end of the goal tolerance).
  const ContactPlannerConfig& cfg = planner.config();
  const robot::ContactSurface& step = scene.surface("step_top");
  for (std::size_t i : {2u, 4u}) {
    const plans::PlanState& added = r.plan.states[i];
    const plans::ContactPlacement* c = added.find_contact(added.moved_surface);
    ASSERT_NE(c, nullptr);
    const robot::ContactSurface& sole = model.surface(c->robot_surface);
    EXPECT_NEAR(c->x - sole.half_x, -step.half_x + cfg.edge_margin, 1e-6) << "state " << i;
    // Beside the floor placement it left (same lateral position).
    const plans::ContactPlacement* before = r.plan.states[i - 2].find_contact(c->robot_surface);
    ASSERT_NE(before, nullptr);
    EXPECT_NEAR(c->y, before->y, 1e-6) << "state " << i;
  }
  // CoM lead: the first weight shift puts the CoM ahead of the stance sole's centre, toward the
  // step (the stance sole is the floor placement the plan keeps in state 1).
  const plans::PlanState& shift = r.plan.states[1];
  ASSERT_EQ(shift.contacts.size(), 1u);
  const Eigen::Vector3d stance = scene.surface_in_world(shift.contacts[0].scene_surface) *
                                 Eigen::Vector3d(shift.contacts[0].x, shift.contacts[0].y, 0.0);
  EXPECT_GT(shift.com.x() - stance.x(), 0.5 * cfg.com_lead);
  // The pelvis faces the heading in every state (no twist for the controller to undo).
  for (const plans::PlanState& st : r.plan.states) {
    const Eigen::Vector3d x = st.base_orientation * Eigen::Vector3d::UnitX();
    EXPECT_LT(std::abs(std::atan2(x.y(), x.x())), 0.1) << st.base_orientation.coeffs().transpose();
  }
}

TEST_F(ContactPlannerTest, FlightOfThreeStairs) {
  const robot::Scene scene = load("three_stairs", model);
  const ContactPlanner planner(model, scene);
  const PlanningResult r = planner.plan("three_stairs");
  std::cout << r.plan.report << "\n";
  for (const std::string& line : r.trace) std::cout << line << "\n";
  ASSERT_TRUE(r.plan.complete) << r.plan.report;
  expect_valid_plan(r, model, scene);
  // Transitions alternate remove / add and both soles end on the top tread.
  for (std::size_t i = 1; i < r.plan.states.size(); ++i) {
    EXPECT_EQ(r.plan.states[i].transition, i % 2 == 1 ? plans::TransitionType::RemoveContact
                                                      : plans::TransitionType::AddContact);
  }
  for (const plans::ContactPlacement& c : r.plan.states.back().contacts) {
    EXPECT_EQ(c.scene_surface, "step3_top");
  }
}

TEST_F(ContactPlannerTest, HandrailStepWithTheHandOnTheRail) {
  // The acyclic multi-contact scene: both soles onto the 0.30 m step and the left palm on the
  // rail, anywhere along it (a request-style goal: NaN placement). The posture generator finds
  // the step climbable by the legs alone (statically, with the rear sole kept down during each
  // weight shift), so the hand is part of the goal here rather than discovered as necessary
  // (handrail_high_step, below, is the scene where the planner finds that it needs it).
  const robot::Scene scene = load("handrail_step", model);
  const ContactPlanner planner(model, scene);
  ContactState goal = planner.scene_goal();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  goal.contacts.push_back({"LeftPalm", "rail_top", {nan, nan}, nan});
  const PlanningResult r =
      planner.plan(planner.scene_initial_state(), planner.scene_posture(), goal, "handrail");
  std::cout << r.plan.report << "\n";
  for (const std::string& line : r.trace) std::cout << line << "\n";
  ASSERT_TRUE(r.plan.complete) << r.plan.report;
  expect_valid_plan(r, model, scene);
  const plans::PlanState& last = r.plan.states.back();
  ASSERT_NE(last.find_contact("LeftPalm"), nullptr);
  EXPECT_EQ(last.find_contact("LeftPalm")->scene_surface, "rail_top");
  EXPECT_EQ(last.find_contact("LeftSole")->scene_surface, "step_top");
  EXPECT_EQ(last.find_contact("RightSole")->scene_surface, "step_top");
  // The palm is added by an "add" transition of its own, onto the rail.
  bool palm_added = false;
  for (const plans::PlanState& s : r.plan.states) {
    palm_added |=
        s.transition == plans::TransitionType::AddContact && s.moved_surface == "LeftPalm";
  }
  EXPECT_TRUE(palm_added);
}

bool is_palm(const std::string& surface) { return surface == "LeftPalm" || surface == "RightPalm"; }

TEST_F(ContactPlannerTest, HighStepNeedsAHandOnTheRail) {
  // Issue #5: a step the legs alone cannot climb, and the planner finding the hand on the rail
  // by itself (the goal names only the two soles on the step top).
  const robot::Scene scene = load("handrail_high_step", model);

  // The legs alone: the same search and budget restricted to the soles reports the goal not
  // reached, after spending its whole budget (not stopped early by an infeasible start).
  ContactPlannerConfig soles;
  soles.robot_surfaces = {"LeftSole", "RightSole"};
  const ContactPlanner legs(model, scene, soles);
  const PlanningResult l = legs.plan("legs_only");
  std::cout << "soles only: " << l.plan.report << "\n";
  EXPECT_FALSE(l.plan.complete);
  EXPECT_NE(l.plan.report.find("NOT reached"), std::string::npos) << l.plan.report;
  EXPECT_EQ(l.posture_calls, soles.max_posture_calls);
  EXPECT_GT(l.explored, 10);
  for (const plans::PlanState& s : l.plan.states) {
    for (const plans::ContactPlacement& c : s.contacts) EXPECT_FALSE(is_palm(c.robot_surface));
  }
  expect_valid_plan(l, model, scene);  // the partial plan is still executable

  // Soles and palms (the default configuration): a complete plan.
  const ContactPlanner planner(model, scene);
  const PlanningResult r = planner.plan("handrail_high_step");
  std::cout << r.plan.report << "\n";
  for (const std::string& line : r.trace) std::cout << line << "\n";
  ASSERT_TRUE(r.plan.complete) << r.plan.report;
  expect_valid_plan(r, model, scene);
  const std::vector<plans::PlanState>& states = r.plan.states;
  // The goal: the two soles on the step top, nothing else.
  ASSERT_EQ(states.back().contacts.size(), 2u);
  for (const plans::ContactPlacement& c : states.back().contacts) {
    EXPECT_FALSE(is_palm(c.robot_surface));
    EXPECT_EQ(c.scene_surface, "step_top");
  }
  // A palm goes onto the rail by an add transition and comes off by a remove once both soles
  // stand on the step top (the hand holds the robot through the weight transfer onto the high
  // step and is no longer needed there).
  std::size_t added = 0, removed = 0;
  std::string palm;
  for (std::size_t i = 1; i < states.size(); ++i) {
    const plans::PlanState& s = states[i];
    if (!is_palm(s.moved_surface)) continue;
    if (s.transition == plans::TransitionType::AddContact && added == 0) {
      added = i;
      palm = s.moved_surface;
      ASSERT_NE(s.find_contact(palm), nullptr);
      EXPECT_EQ(s.find_contact(palm)->scene_surface, "rail_top");
    } else if (s.transition == plans::TransitionType::RemoveContact && s.moved_surface == palm) {
      removed = i;
    }
  }
  ASSERT_GT(added, 0u) << "no palm added";
  ASSERT_GT(removed, added) << "the palm is not removed after it is added";
  int soles_on_step = 0;
  for (const plans::ContactPlacement& c : states[removed - 1].contacts) {
    soles_on_step += !is_palm(c.robot_surface) && c.scene_surface == "step_top";
  }
  EXPECT_EQ(soles_on_step, 2) << "the palm is let go before both soles are on the step";
  // The hand carries load where it matters: in some state it holds together with a single
  // sole, and the independent NNLS check finds that posture out of equilibrium without it.
  double worst_without_palm = 0.0;
  for (std::size_t i = added + 1; i < removed; ++i) {
    const plans::PlanState& s = states[i];
    const plans::ContactPlacement* p = s.find_contact(palm);
    if (p == nullptr || s.contacts.size() != 2) continue;
    std::vector<bool> without = r.loaded[i];
    for (std::size_t k = 0; k < s.contacts.size(); ++k) {
      if (s.contacts[k].robot_surface == palm) without[k] = false;
    }
    const test::PostureCheck c = test::check_state_posture(model, scene, s, without, r.held[i]);
    std::cout << "state " << i << " without the palm: NNLS residual " << c.nnls_force << " N, "
              << c.nnls_moment << " N m\n";
    worst_without_palm = std::max(worst_without_palm, c.nnls_moment);
  }
  EXPECT_GT(worst_without_palm, 5.0) << "no state needs the palm to balance";
}

TEST_F(ContactPlannerTest, UnreachableGoalIsReportedWithAPartialPlan) {
  // The stair with its step raised to 0.80 m: far above what a leg can reach.
  robot::Scene scene = load("stair", model);
  for (robot::SceneBody& b : scene.bodies) {
    if (b.name == "step") {
      b.half_extents.z() = 0.4;
      b.pose.translation().z() = 0.4;
    }
  }
  for (robot::ContactSurface& s : scene.surfaces) {
    if (s.name == "step_top") s.pose.translation().z() = 0.4;
  }
  ContactPlannerConfig config;
  config.max_posture_calls = 8;
  const ContactPlanner planner(model, scene, config);
  const PlanningResult r = planner.plan("too_high");
  std::cout << r.plan.report << "\n";
  EXPECT_FALSE(r.plan.complete);
  EXPECT_NE(r.plan.report.find("NOT reached"), std::string::npos) << r.plan.report;
  EXPECT_NE(r.plan.report.find("LeftSole on step_top"), std::string::npos) << r.plan.report;
  EXPECT_LE(r.posture_calls, config.max_posture_calls);
  expect_valid_plan(r, model, scene);  // the partial plan is still a valid, executable plan
}

TEST_F(ContactPlannerTest, InvalidGoalsAreErrors) {
  const robot::Scene scene = load("stair", model);
  const ContactPlanner planner(model, scene);
  const ContactState initial = planner.scene_initial_state();
  auto expect_error = [&](const ContactState& goal, const std::string& needle) {
    try {
      planner.plan(initial, planner.scene_posture(), goal);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error({{{"LeftSole", "no_such_top", {0.0, 0.0}, 0.0}}},
               "unknown scene surface 'no_such_top'");
  expect_error({{{"LeftFoot", "step_top", {0.0, 0.0}, 0.0}}}, "unknown robot surface 'LeftFoot'");
  expect_error({{{"LeftSole", "step_top", {0.9, 0.0}, 0.0}}}, "outside the surface");
  expect_error({}, "no contact");
  ContactPlannerConfig bad;
  bad.goal_tolerance = -1.0;
  EXPECT_THROW(ContactPlanner(model, scene, bad), std::invalid_argument);
  bad = {};
  bad.robot_surfaces = {"Tail"};
  EXPECT_THROW(ContactPlanner(model, scene, bad), std::invalid_argument);
}

// The independent checker is not vacuous: on the hand-written Figure 5 plan it passes, and a
// posture bent at one knee, or a CoM moved off the support, is flagged.
TEST_F(ContactPlannerTest, CheckerFlagsBrokenPostures) {
  const robot::Scene scene = load("stair", model);
  const plans::ContactPlan plan =
      plans::load_contact_plan(mindstep::test::source_dir() / "models/plans/stair.yaml");
  plans::PlanState s = plan.states[1];  // right foot only, CoM over it
  const std::vector<bool> loaded(s.contacts.size(), true);
  const test::PostureCheck ok = test::check_state_posture(model, scene, s, loaded);
  EXPECT_LT(ok.position, 1e-3);
  EXPECT_LT(ok.nnls_force + ok.nnls_moment, 1e-3);
  s.joint_position[static_cast<Eigen::Index>(model.actuated_index("RLEG_JOINT3"))] += 0.1;
  EXPECT_GT(test::check_state_posture(model, scene, s, loaded).position, 0.01);
  s = plan.states[1];
  s.base_position.x() += 0.3;  // the whole robot 0.3 m ahead of its sole: contact and balance lost
  const test::PostureCheck off = test::check_state_posture(model, scene, s, loaded);
  EXPECT_GT(off.position, 0.2);
  // An adding state whose new contact carried load would hide an unbalanced posture: state 2 of
  // the hand-written plan balances on the right foot alone, so it passes both ways, but a CoM
  // far from the right foot fails once only the right foot may push.
  const plans::PlanState add = plan.states[2];
  const test::PostureCheck both = test::check_state_posture(model, scene, add, {true, true});
  const test::PostureCheck right_only = test::check_state_posture(model, scene, add, {true, false});
  EXPECT_LT(both.nnls_moment, 0.5);
  EXPECT_LT(right_only.nnls_moment, 0.5);
  const plans::PlanState lean = plan.states[4];  // both feet on the step, CoM over the left one
  const test::PostureCheck lean_right =
      test::check_state_posture(model, scene, lean, {false, true});
  EXPECT_GT(lean_right.nnls_moment, 5.0) << "CoM over the left sole cannot be held by the right";
}

TEST(ContactStateTest, TransitionsAndKeys) {
  ContactState s{{{"LeftSole", "floor_top", {0.0, 0.1}, 0.0}}};
  const ContactState t = s.with({"RightSole", "floor_top", {0.0, -0.1}, 0.0});
  EXPECT_EQ(t.contacts.size(), 2u);
  EXPECT_THROW(t.with({"RightSole", "floor_top", {0.3, -0.1}, 0.0}), std::invalid_argument);
  EXPECT_EQ(t.without("RightSole").key(), s.key());
  EXPECT_THROW(s.without("RightSole"), std::invalid_argument);
  // The key ignores contact order and sub-resolution differences, not real ones.
  const ContactState u{{t.contacts[1], t.contacts[0]}};
  EXPECT_EQ(u.key(), t.key());
  ContactState v = t;
  v.contacts[0].position.x() += 0.0002;
  EXPECT_EQ(v.key(), t.key());
  v.contacts[0].position.x() += 0.01;
  EXPECT_NE(v.key(), t.key());
}

}  // namespace
}  // namespace mindstep::planner
