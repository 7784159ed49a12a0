// The contact-transition search on the stair, checked as a tree: the path runs from the initial
// state to the goal through feasible states, each one transition from its parent (an add puts
// the moved surface down unloaded, a remove holds it); the counters agree with the tree and the
// trace; the budgets stop it with the reason; the CoM lead leans the remove states' CoM toward
// the next placement and moves nothing when disabled.
#include "planner/contact_search.h"

#include <gtest/gtest.h>

#include <string>

#include "support/shared_data.h"

namespace mindstep::planner {
namespace {

class ContactSearchTest : public ::testing::Test {
 protected:
  /// Runs the search (and the CoM lead) with `config` from the stair's initial state.
  SearchOutcome search(const ContactPlannerConfig& config, bool lead) {
    const PostureGenerator generator(model, scene, config.posture);
    const PostureGenerator polisher(model, scene);
    const ContactCandidates candidates(model, scene, generator.tree(), config);
    const ContactSearch s(model, scene, config, generator, polisher, candidates);
    Posture start;
    start.base = scene.base_pose;
    start.joints = generator.tree().joint_vector(scene.posture);
    SearchOutcome out =
        s.run(initial_state(model, scene, generator.tree(), start), start, heuristic);
    if (lead) s.lead_com(out);
    return out;
  }
  Eigen::Vector3d com_of(const Posture& p) const {
    std::vector<Eigen::Isometry3d> poses(tree.num_links());
    tree.forward(p.base, p.joints, poses);
    return tree.center_of_mass(poses);
  }

  robot::RobotModel model =
      robot::load_robot(mindstep::test::source_dir() / "models/hrp2/robot.yaml");
  robot::Scene scene =
      robot::load_scene(mindstep::test::source_dir() / "models/scenes/stair.yaml", model);
  robot::KinematicTree tree{model};
  ContactPlannerConfig config;
  ContactHeuristic heuristic{scene, ContactState{scene.goal_contacts}, config.goal_tolerance,
                             config.goal_yaw_tolerance, config.step_length};
};

TEST_F(ContactSearchTest, PathCountersAndCoMLead) {
  ContactPlannerConfig unled = config;
  unled.com_lead = 0.0;
  const SearchOutcome plain = search(unled, true);
  ASSERT_GE(plain.goal_id, 0) << plain.stop_reason;
  EXPECT_EQ(plain.last, plain.goal_id);
  EXPECT_EQ(plain.led, 0);
  EXPECT_EQ(plain.generated, static_cast<int>(plain.nodes.size()));
  EXPECT_EQ(plain.posture_calls, static_cast<int>(plain.trace.size()));
  int evaluated = 0, infeasible = 0;
  for (const SearchNode& n : plain.nodes) {
    evaluated += n.evaluated;
    infeasible += n.evaluated && !n.feasible;
  }
  EXPECT_EQ(plain.posture_calls, evaluated + plain.polished);
  EXPECT_EQ(plain.infeasible, infeasible);
  EXPECT_EQ(plain.explored, evaluated - infeasible);
  ASSERT_GE(plain.path.size(), 2u);
  EXPECT_EQ(plain.nodes[static_cast<std::size_t>(plain.path.front())].parent, -1);
  EXPECT_EQ(plain.path.back(), plain.goal_id);
  EXPECT_TRUE(heuristic.is_goal(plain.nodes[static_cast<std::size_t>(plain.goal_id)].state));
  for (std::size_t j = 1; j < plain.path.size(); ++j) {
    const SearchNode& n = plain.nodes[static_cast<std::size_t>(plain.path[j])];
    const SearchNode& parent = plain.nodes[static_cast<std::size_t>(plain.path[j - 1])];
    EXPECT_EQ(n.parent, plain.path[j - 1]);
    EXPECT_EQ(n.g, parent.g + 1);
    EXPECT_TRUE(n.feasible);
    if (n.kind == TransitionKind::Add) {
      EXPECT_EQ(n.state.contacts.size(), parent.state.contacts.size() + 1);
      EXPECT_EQ(n.state.contacts.back().robot_surface, n.moved);
      EXPECT_FALSE(n.loaded.back()) << "an added contact carries load";
    } else {
      ASSERT_EQ(n.kind, TransitionKind::Remove);
      EXPECT_EQ(n.state.contacts.size() + 1, parent.state.contacts.size());
      ASSERT_EQ(n.held.size(), 1u);
      EXPECT_EQ(n.held[0].robot_surface, n.moved);
      EXPECT_EQ(n.state.find(n.moved), nullptr);
    }
  }

  // The same search with the CoM lead: the same path, and each led remove state's CoM closer
  // (horizontally) to the placement the next state adds.
  const SearchOutcome led = search(config, true);
  ASSERT_EQ(led.path, plain.path);
  EXPECT_GT(led.led, 0);
  EXPECT_EQ(led.posture_calls, plain.posture_calls + led.led);
  int closer = 0;
  for (std::size_t j = 1; j + 1 < led.path.size(); ++j) {
    const SearchNode& r = led.nodes[static_cast<std::size_t>(led.path[j])];
    const SearchNode& a = led.nodes[static_cast<std::size_t>(led.path[j + 1])];
    if (r.kind != TransitionKind::Remove || a.kind != TransitionKind::Add) continue;
    const Eigen::Vector3d placed = contact_point(scene, *a.state.find(a.moved));
    const SearchNode& r0 = plain.nodes[static_cast<std::size_t>(plain.path[j])];
    const double before = (com_of(r0.result.posture) - placed).head<2>().norm();
    const double after = (com_of(r.result.posture) - placed).head<2>().norm();
    closer += after < before - 0.01;
  }
  EXPECT_GT(closer, 0);
}

TEST_F(ContactSearchTest, BudgetsStopTheSearchWithTheReason) {
  ContactPlannerConfig tight = config;
  tight.max_posture_calls = 2;
  const SearchOutcome calls = search(tight, false);
  EXPECT_LT(calls.goal_id, 0);
  EXPECT_LE(calls.posture_calls, 2);
  EXPECT_EQ(calls.stop_reason, "posture-generator budget of 2 calls exhausted");
  EXPECT_GE(calls.last, 0);  // the best feasible state still gives a partial path

  ContactPlannerConfig few = config;
  few.max_expansions = 1;
  const SearchOutcome expansions = search(few, false);
  EXPECT_LT(expansions.goal_id, 0);
  EXPECT_EQ(expansions.explored, 1);
  EXPECT_EQ(expansions.stop_reason, "expansion budget of 1 states exhausted");
  EXPECT_EQ(expansions.path.size(), 1u);  // only the initial state was expanded
}

}  // namespace
}  // namespace mindstep::planner
