# Tests of the planner core: friction pyramids, static torques (against virtual work), collision
# distances (against hand geometry) and the posture generator (checked against independent
# kinematics, an NNLS re-solve of the equilibrium and fresh FCL queries).
if(NOT TARGET mindstep_planner)
  return()
endif()
mindstep_add_test(planner_friction_cone_test SOURCES friction_cone_test.cc LIBS mindstep_planner)
mindstep_add_test(planner_static_torques_test SOURCES static_torques_test.cc LIBS mindstep_planner)
mindstep_add_test(planner_collision_checker_test SOURCES collision_checker_test.cc
  LIBS mindstep_planner)
mindstep_add_test(planner_posture_generator_test SOURCES posture_generator_test.cc
  LIBS mindstep_planner fcl TIMEOUT 300)
