// CollisionConstraints: the damper rows go after the given first row with zero force columns and
// no upper bound; the soles' rows against the floor disappear once the soles are active contacts;
// with avoidance off nothing is written.

#include "controller/constraints/collision_constraints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "controller/whole_body_qp.h"
#include "qp_term_fixture.h"

namespace mindstep::controller::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(CollisionConstraints, SoleRowsAgainstTheFloorGoWhenTheSolesAreContacts) {
  QpTermFixture f;
  CollisionConstraints collisions(f.robot, f.model, f.scene, true, SelfCollisionConfig{}, true,
                                  SceneCollisionConfig{}, 1e-3);
  ASSERT_GT(collisions.max_rows(), 0);
  QpLayout layout;
  layout.n = f.model.num_joints();
  layout.nv = f.model.num_velocities();
  layout.nc = 2;
  const int first = 5;
  QpStorage qp(layout.nx(), layout.num_equalities(), first + collisions.max_rows());
  qp.C.setConstant(3.0);
  qp.c_upper.setConstant(3.0);
  WholeBodyQpOutput out;

  FsmOutput flying;  // no contact: the soles standing on the floor are within d_i of it
  const int free_end = collisions.assemble(layout, f.dynamics, flying, first, qp, out);
  EXPECT_GT(free_end, first);
  EXPECT_TRUE(std::isfinite(out.min_self_distance));
  ASSERT_NE(out.scene_closest_body, nullptr);
  EXPECT_LT(out.min_scene_distance, 0.01);
  EXPECT_TRUE((qp.C.topRows(first).array() == 3.0).all());  // rows before `first` untouched
  EXPECT_TRUE(qp.C.block(first, layout.nv, free_end - first, layout.nw()).isZero(0.0));
  EXPECT_TRUE((qp.c_upper.segment(first, free_end - first).array() == kInf).all());
  EXPECT_TRUE(qp.c_lower.segment(first, free_end - first).allFinite());

  FsmOutput standing;
  standing.active_contacts = f.initial_contacts();
  const int standing_end = collisions.assemble(layout, f.dynamics, standing, first, qp, out);
  EXPECT_LT(standing_end, free_end);
  EXPECT_GT(out.min_scene_distance, 0.01);  // nothing but the soles was near the floor
}

TEST(CollisionConstraints, OffWritesNothing) {
  QpTermFixture f;
  CollisionConstraints collisions(f.robot, f.model, f.scene, false, SelfCollisionConfig{}, false,
                                  SceneCollisionConfig{}, 1e-3);
  EXPECT_EQ(collisions.max_rows(), 0);
  QpLayout layout;
  layout.n = f.model.num_joints();
  layout.nv = f.model.num_velocities();
  QpStorage qp(layout.nx(), 6, layout.n);
  WholeBodyQpOutput out;
  EXPECT_EQ(collisions.assemble(layout, f.dynamics, FsmOutput{}, layout.n, qp, out), layout.n);
  EXPECT_EQ(out.min_self_distance, kInf);
  EXPECT_EQ(out.min_scene_distance, kInf);
  EXPECT_EQ(out.scene_closest_link, nullptr);
  EXPECT_TRUE(qp.C.isZero(0.0));
}

}  // namespace
}  // namespace mindstep::controller::test
