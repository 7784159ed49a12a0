# The multi-contact planner process for the stair-climbing job: answers PlanRequest on
# mindstep/planner/request with a ContactPlan on mindstep/planner/plan (reliable, transient-local),
# scenes looked up by name in models/scenes. Paths of inputs are relative to this file; the
# output file is relative to the working directory.
planner:
  robot: ../../models/hrp2/robot.yaml
  scenes_dir: ../../models/scenes
  output_file: planned_plan.yaml
  ack_timeout_s: 2.0
  search:
    # Budget: a query never runs past these (about 0.02-0.1 s per posture-generator call).
    max_posture_calls: 60
    max_expansions: 100
    samples_per_surface: 6
    seed: 1
    max_contacts: 3
    robot_surfaces: [LeftSole, RightSole, LeftPalm, RightPalm]
    # A goal contact is reached within 0.15 m / 0.2 rad of its placement (Figure 5's feet land
    # 0.10 m behind the middle of the step top).
    goal_tolerance: 0.15
    goal_yaw_tolerance: 0.2
    heuristic_weight: 2.0
    # m: the contact forces of every posture act this far inside the support rectangles, so a
    # weight-shift (remove) posture has its CoM at least this far inside the sole that stays.
    support_margin: 0.015
    # m: robot-scene and self-collision pairs closer than this are penalized.
    collision_margin: 0.02
    # m: a placement keeps its robot surface this far inside the scene surface (the sole's heel
    # 1.5 cm past the step's edge; the placement nearest the previous one within goal_tolerance).
    edge_margin: 0.015
    # m: a weight shift before a forward step leads the CoM this far toward the new placement
    # (over the stance sole's centre the swing leg drags the CoM onto the toe before landing).
    com_lead: 0.04
