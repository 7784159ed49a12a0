// Writes the hand-made plan of a one-step stair climb (Figure 5): shift the weight onto the right
// foot, put the left foot on the step, shift the weight onto the left foot, put the right foot on
// the step. Postures come from solve_stance (stance_ik.h); run from the repository root:
//   controller_make_step_plan <scene name> <sole x on step_top> <out.yaml>
// e.g. controller_make_step_plan stair -0.12 models/plans/stair.yaml

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "plan/contact_plan.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "robot/scene.h"
#include "stance_ik.h"

using namespace mindstep;
using plans::ContactPlacement;
using plans::PlanState;
using plans::TransitionType;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s <scene> <step x> <out.yaml>\n", argv[0]);
    return 2;
  }
  try {
    const std::string scene_name = argv[1];
    const double step_x = std::strtod(argv[2], nullptr);
    const robot::RobotModel model = robot::load_robot("models/hrp2/robot.yaml");
    const robot::Scene scene = robot::load_scene("models/scenes/" + scene_name + ".yaml", model);
    const robot::KinematicTree tree(model);
    std::vector<Eigen::Isometry3d> poses(tree.num_links());

    plans::ContactPlan plan;
    plan.plan_id = scene_name + "_climb";
    plan.robot = model.name;
    plan.scene = scene.name;
    plan.joint_names = model.actuated_joints;
    plan.report = "hand-written (Figure 5); postures by tests/controller/make_step_plan";

    // State 0: the scene's initial state; placements read back from forward kinematics.
    PlanState s0;
    s0.transition = TransitionType::Initial;
    s0.base_position = scene.base_pose.translation();
    s0.base_orientation = Eigen::Quaterniond(scene.base_pose.linear());
    s0.joint_position = tree.joint_vector(scene.posture);
    tree.forward(scene.base_pose, s0.joint_position, poses);
    s0.com = tree.center_of_mass(poses);
    for (const robot::InitialContact& c : scene.initial_contacts) {
      const robot::ContactSurface& rs = model.surface(c.robot_surface);
      const Eigen::Isometry3d world = poses[tree.link_index(rs.frame)] * rs.pose;
      const Eigen::Vector3d local =
          scene.surface_in_world(c.scene_surface).inverse() * world.translation();
      s0.contacts.push_back({c.robot_surface, c.scene_surface, local.x(), local.y(), 0.0});
    }
    plan.states.push_back(s0);

    const ContactPlacement left_step{"LeftSole", "step_top", step_x, 0.095, 0.0};
    const ContactPlacement right_step{"RightSole", "step_top", step_x, -0.095, 0.0};
    const auto sole_xy = [&](const ContactPlacement& p) {
      return Eigen::Vector2d(plans::placement_pose(scene, p).translation().head<2>());
    };
    const ContactPlacement* right_floor = s0.find_contact("RightSole");
    const ContactPlacement* left_floor = s0.find_contact("LeftSole");
    // CoM targets: over the support sole, a few cm towards the other foot and the step, so the
    // postures stay reachable while keeping a margin inside the sole.
    const Eigen::Vector2d over_right = sole_xy(*right_floor) + Eigen::Vector2d(0.04, 0.01);
    const Eigen::Vector2d over_left = sole_xy(left_step) + Eigen::Vector2d(-0.06, -0.01);

    struct Step {
      TransitionType type;
      std::string moved;
      std::vector<ContactPlacement> contacts;
      std::vector<ContactPlacement> feet;  // where both soles are in the posture
      Eigen::Vector2d com;
    };
    const std::vector<Step> steps = {
        {TransitionType::RemoveContact,
         "LeftSole",
         {*right_floor},
         {*left_floor, *right_floor},
         over_right},
        {TransitionType::AddContact,
         "LeftSole",
         {*right_floor, left_step},
         {left_step, *right_floor},
         over_right},
        {TransitionType::RemoveContact,
         "RightSole",
         {left_step},
         {left_step, *right_floor},
         over_left},
        {TransitionType::AddContact,
         "RightSole",
         {left_step, right_step},
         {left_step, right_step},
         over_left},
    };
    Eigen::Isometry3d base = scene.base_pose;
    Eigen::VectorXd q = s0.joint_position;
    for (const Step& st : steps) {
      std::vector<controller::test::SurfaceTarget> targets;
      for (const ContactPlacement& f : st.feet) {
        targets.push_back({f.robot_surface, plans::placement_pose(scene, f)});
      }
      const auto res = controller::test::solve_stance(model, tree, targets, st.com, base, q);
      std::fprintf(stderr, "%s %s: sole error %.2e m / %.2e rad, CoM xy error %.2e m\n",
                   plans::transition_name(st.type), st.moved.c_str(), res.max_position_error,
                   res.max_orientation_error, res.com_xy_error);
      PlanState s;
      s.transition = st.type;
      s.moved_surface = st.moved;
      // Keep the order of the previous state's contacts and append the added one.
      for (const ContactPlacement& c : plan.states.back().contacts) {
        if (c.robot_surface != st.moved) s.contacts.push_back(c);
      }
      if (st.type == TransitionType::AddContact) {
        for (const ContactPlacement& c : st.contacts) {
          if (c.robot_surface == st.moved) s.contacts.push_back(c);
        }
      }
      s.base_position = res.base.translation();
      s.base_orientation = Eigen::Quaterniond(res.base.linear()).normalized();
      s.joint_position = res.q;
      s.com = res.com;
      plan.states.push_back(s);
      base = res.base;
      q = res.q;
    }
    plans::validate_contact_plan(plan, model, scene, argv[3]);
    plans::save_contact_plan(
        plan, argv[3],
        "One-step climb of scene '" + scene_name +
            "' (paper Figure 5); format: "
            "models/plans/README.md.\nGenerated by tests/controller/make_step_plan.cc (" +
            scene_name + " " + argv[2] +
            "); postures re-checked by tests/controller/stair_plan_test.cc.");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_step_plan: %s\n", e.what());
    return 1;
  }
  return 0;
}
