# Multi-contact planner core (DDS-free): the posture generator (IK + static equilibrium with
# friction pyramids, joint/torque limits, FCL collision margins) solved with Ceres, and the
# contact-transition search whose output is the controller's ContactPlan.
add_library(mindstep_planner STATIC
  friction_cone.cc
  static_torques.cc
  chain_jacobian.cc
  collision_checker.cc
  posture_costs.cc
  posture_problem.cc
  posture_generator.cc
  contact_state.cc
  contact_planner_config.cc
  contact_heuristic.cc
  contact_candidates.cc
  contact_search.cc
  contact_planner.cc)
mindstep_expose_headers(mindstep_planner planner)
target_link_libraries(mindstep_planner
  PUBLIC mindstep_plan mindstep_robot Eigen3::Eigen
  PRIVATE fcl Ceres::ceres mindstep_options)
mindstep_unity_build(mindstep_planner)
