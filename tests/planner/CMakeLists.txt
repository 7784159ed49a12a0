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
# Analytic Jacobians (chain walk, contact and equilibrium residuals) against central differences.
mindstep_add_test(planner_chain_jacobian_test SOURCES chain_jacobian_test.cc LIBS mindstep_planner)
# Each posture cost's analytic Jacobian against central differences and its residual against an
# independent computation; the problem builder's terms and their order.
mindstep_add_test(planner_posture_costs_test SOURCES posture_costs_test.cc
  LIBS mindstep_planner Ceres::ceres)
mindstep_add_test(planner_posture_generator_test SOURCES posture_generator_test.cc
  LIBS mindstep_planner fcl TIMEOUT 300)
# The search's goal test and heuristic against hand-worked values, and its candidate generator
# (placements on their surfaces, the goal and short-stride candidates, seeding, hand starts).
mindstep_add_test(planner_contact_heuristic_test SOURCES contact_heuristic_test.cc
  LIBS mindstep_planner)
mindstep_add_test(planner_contact_candidates_test SOURCES contact_candidates_test.cc
  LIBS mindstep_planner)
# The search as a tree (path, counters, budgets, CoM lead) on the stair.
mindstep_add_test(planner_contact_search_test SOURCES contact_search_test.cc
  LIBS mindstep_planner TIMEOUT 120)
# The contact-transition search on the stair, three stairs and handrail scenes, and the high step
# searched twice (soles only, then with the palms) (~20-30 s in Release), every plan re-checked
# by plan_check.h.
mindstep_add_test(planner_contact_planner_test SOURCES contact_planner_test.cc
  LIBS mindstep_planner fcl TIMEOUT 300 LABELS acceptance)

# The mindstep-planner process: offline `plan` subcommand and PlanRequest -> ContactPlan over DDS.
if(TARGET mindstep-planner)
  mindstep_add_test(planner_process_test SOURCES planner_process_test.cc
    LIBS mindstep_planner mindstep_runtime mindstep_idl TIMEOUT 180 LABELS process)
  target_compile_definitions(planner_process_test PRIVATE
    MINDSTEP_PLANNER_EXE="$<TARGET_FILE:mindstep-planner>")
  add_dependencies(planner_process_test mindstep-planner)
endif()

if(TARGET mindstep_planner_node)
  mindstep_add_test(planner_node_config_test SOURCES planner_node_config_test.cc LIBS mindstep_planner_node)
endif()
