# The stair-climbing demo (paper §5, Figures 4-5): the Simbody plant and the whole-body
# controller, separate processes over DDS, climb the 0.15 m step with the default way-point.
# The run ends when the controller reports the plan done (it prints the summary).
deployment:
  name: stair-climb
  domain_id: 23
  max_duration_s: 600
  components:
    - name: plant
      executable: mindstep-plant
      config: config/plant_stair.yaml
    - name: controller
      executable: mindstep-controller
      config: config/controller_stair.yaml
      start_delay_s: 0.5
      ends_run: true
