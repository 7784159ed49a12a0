# Tests of the controller layer: contact plan, way-point (eq. 8-9), FSM, and the committed plans.
add_library(mindstep_controller_test_support STATIC stance_ik.cc)
target_include_directories(mindstep_controller_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mindstep_controller_test_support
  PUBLIC mindstep_controller mindstep_robot
  PRIVATE mindstep_options)

# Generator of models/plans/stair*.yaml (not a test; run by hand from the repository root).
add_executable(controller_make_step_plan make_step_plan.cc)
target_link_libraries(controller_make_step_plan PRIVATE mindstep_controller_test_support mindstep_options)

mindstep_add_test(controller_waypoint_test SOURCES waypoint_test.cc
  LIBS mindstep_controller GTest::gmock)
mindstep_add_test(controller_fsm_test SOURCES fsm_test.cc LIBS mindstep_controller GTest::gmock)
mindstep_add_test(controller_support_polygon_test SOURCES support_polygon_test.cc
  LIBS mindstep_controller)
# Own binary: it replaces malloc and friends with counting wrappers.
mindstep_add_test(controller_fsm_allocation_test SOURCES fsm_allocation_test.cc
  LIBS mindstep_controller mindstep_allocation_counter)
if(TARGET mindstep_dynamics AND TARGET mindstep_qp AND TARGET mindstep_plant)
  mindstep_add_test(controller_reference_shaper_test SOURCES reference_shaper_test.cc
    LIBS mindstep_controller)
  # Includes 28 s of simulated closed loop with the plant (about 10 s of wall time).
  mindstep_add_test(controller_whole_body_qp_test SOURCES whole_body_qp_test.cc
    LIBS mindstep_controller mindstep_plant GTest::gmock TIMEOUT 240 LABELS closed_loop)
endif()
if(TARGET mindstep_dynamics AND TARGET mindstep_qp AND TARGET mindstep_plant)
  # The whole-body QP's tasks and constraint assemblers, one test file per term, in one binary
  # (one link against Simbody instead of fourteen).
  mindstep_add_test(controller_whole_body_qp_terms_test
    SOURCES qp_term_fixture.cc whole_body_qp_problem_test.cc surface_frame_test.cc
      regularization_task_test.cc posture_task_test.cc orientation_error_test.cc
      base_orientation_task_test.cc com_task_test.cc moving_link_task_test.cc
      contact_constraints_test.cc equations_of_motion_test.cc torque_limits_test.cc
      collision_constraints_test.cc joint_limit_dampers_test.cc contact_force_bounds_test.cc
    LIBS mindstep_controller mindstep_plant GTest::gmock)
  mindstep_unity_build(controller_whole_body_qp_terms_test)
endif()
if(TARGET mindstep_dynamics AND TARGET mindstep_qp AND TARGET mindstep_plant)
  # Own binary: it replaces malloc and friends with counting wrappers.
  mindstep_add_test(controller_whole_body_qp_allocation_test SOURCES whole_body_qp_allocation_test.cc
    LIBS mindstep_controller mindstep_allocation_counter)
endif()
if(TARGET mindstep_climb)
  # In-process closed loop of the controller and the plant (stair climb, Figure 8/9, pushes).
  # closed_loop.h: tools/climb's harness on the repository's models.
  add_library(mindstep_closed_loop INTERFACE)
  target_include_directories(mindstep_closed_loop INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(mindstep_closed_loop INTERFACE mindstep_climb mindstep_test_support)
  mindstep_add_test(controller_stair_climb_test SOURCES stair_climb_test.cc
    LIBS mindstep_closed_loop TIMEOUT 300 LABELS closed_loop)
  mindstep_add_test(controller_brain_command_test SOURCES brain_command_test.cc
    LIBS mindstep_closed_loop TIMEOUT 300 LABELS closed_loop)
  # Figure 9: the stall without commands (12 s simulated) and the rescue by commands (~15 s).
  mindstep_add_test(controller_figure9_stall_test SOURCES figure9_stall_test.cc
    LIBS mindstep_closed_loop TIMEOUT 300 LABELS closed_loop)
  # 30 s of simulated standing under four pushes (about 10 s of CPU time in Release).
  mindstep_add_test(controller_push_standing_test SOURCES push_standing_test.cc
    LIBS mindstep_closed_loop TIMEOUT 240 LABELS closed_loop)
endif()
if(TARGET mindstep_closed_loop AND TARGET mindstep_planner)
  # The planner's stair plan (made in the test) climbed in closed loop.
  mindstep_add_test(controller_planned_stair_climb_test SOURCES planned_stair_climb_test.cc
    LIBS mindstep_closed_loop mindstep_planner TIMEOUT 300 LABELS closed_loop)
  mindstep_add_test(controller_balance_monitor_test SOURCES balance_monitor_test.cc
    LIBS mindstep_closed_loop TIMEOUT 120 LABELS closed_loop)
  # Each shipped scene planned and climbed to its final contacts (about 30 s of CPU), and the
  # plain stairs under emulated real-time misses.
  mindstep_add_test(controller_scene_climb_test SOURCES scene_climb_test.cc
    LIBS mindstep_closed_loop mindstep_planner TIMEOUT 400 LABELS closed_loop)
endif()
if(TARGET mindstep_dynamics AND TARGET mindstep_qp AND TARGET mindstep_plant)
  # Includes a state that aborts FCL's libccd EPA (checked in a forked child).
  mindstep_add_test(controller_shape_box_distance_test SOURCES shape_box_distance_test.cc
    LIBS mindstep_controller fcl)
  mindstep_add_test(controller_scene_collision_dampers_test SOURCES scene_collision_dampers_test.cc
    LIBS mindstep_controller GTest::gmock)
endif()
if(TARGET mindstep_dynamics AND TARGET mindstep_qp AND TARGET mindstep_plant)
  # Own binary: it replaces malloc and friends with counting wrappers.
  mindstep_add_test(controller_scene_collision_dampers_allocation_test
    SOURCES scene_collision_dampers_allocation_test.cc
    LIBS mindstep_controller mindstep_allocation_counter fcl)
endif()
if(TARGET mindstep_controller_node)
  mindstep_add_test(controller_node_config_test SOURCES controller_node_config_test.cc
    LIBS mindstep_controller_node)
  mindstep_add_test(controller_run_report_test SOURCES controller_run_report_test.cc
    LIBS mindstep_controller_node mindstep_test_support)
endif()
