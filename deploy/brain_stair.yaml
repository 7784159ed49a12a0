# The paper's experiment end to end (§5-6, Figures 5-8): a simulated BMI user is calibrated
# (3 sessions of ~5 min of cued left/right imagery, streamed fast), the decoder trains on it, and
# the user then steers the way-point of the first contact-adding step of the stair climb
# (Figure 5's highlighted transition) by imagining left (up) and right (down) arm movements while
# watching the robot: up, down, up (Figure 6). The operator's "next step" ends the brain-controlled
# phase (here the rule controller.fsm.operator_after_s, as the paper's operator did after 300 s)
# and the autonomous controller completes the climb. The contact plan comes from the planner
# process (the controller's PlanRequest). Every component runs on the plant's
# simulated clock (lockstep), the EEG source included: a run repeats bit for bit.
deployment:
  name: brain-stair
  domain_id: 31
  max_duration_s: 900
  components:
    - name: planner   # answers the controller's PlanRequest (Figure 5's contact plan)
      executable: mindstep-planner
      config: config/planner_stair.yaml
    - name: plant
      executable: mindstep-plant
      config: config/plant_brain_stair.yaml
    - name: decoder
      executable: mindstep-decoder
      config: config/brain_decoder.yaml
    - name: controller
      executable: mindstep-controller
      config: config/controller_brain_stair.yaml
      start_delay_s: 0.5
      ends_run: true
    - name: source
      executable: mindstep-source
      config: config/brain_source.yaml
      start_delay_s: 1.0
