# Whole-body controller layer around the QP: contact plan, brain-steered way-point (eq. 8-9) and
# the FSM of the paper's §3/§5. Free of DDS.
add_library(mindstep_controller STATIC
  waypoint.cc
  support_polygon.cc
  fsm.cc)
mindstep_expose_headers(mindstep_controller controller)
target_link_libraries(mindstep_controller
  PUBLIC Eigen3::Eigen mindstep_plan mindstep_robot
  PRIVATE mindstep_options)

# Whole-body QP (paper §3): needs the controller's own Simbody model and the dense QP solver.
if(TARGET mindstep_dynamics AND TARGET mindstep_qp)
  target_sources(mindstep_controller PRIVATE whole_body_qp.cc damper_parameters.cc self_collision_dampers.cc
    reference_shaper.cc whole_body_controller.cc scene_collision_dampers.cc shape_box_distance.cc balance_monitor.cc
    # The QP's terms (TSID-style): shared layout and storage, tasks, constraint assemblers.
    whole_body_qp_problem.cc surface_frame.cc
    tasks/regularization_task.cc tasks/posture_task.cc tasks/orientation_error.cc
    tasks/base_orientation_task.cc tasks/com_task.cc tasks/moving_link_task.cc
    constraints/contact_constraints.cc constraints/equations_of_motion.cc
    constraints/torque_limits.cc constraints/collision_constraints.cc
    constraints/joint_limit_dampers.cc constraints/contact_force_bounds.cc)
  target_link_libraries(mindstep_controller PUBLIC mindstep_dynamics mindstep_qp PRIVATE fcl)
endif()
mindstep_unity_build(mindstep_controller)
