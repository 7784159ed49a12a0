# Figure 9 (paper §5) over DDS: the plant on stair_kerb, the controller executing the one-step
# plan with decoder commands on, and a scripted decoder output standing in for the
# user: each stall against the kerb is answered with 32 "up" commands that lift the way-point
# over it. The run ends when the controller reports the plan done (it prints the summary).
deployment:
  name: figure9
  domain_id: 29
  max_duration_s: 600
  components:
    - name: plant
      executable: mindstep-plant
      config: config/plant_kerb.yaml
    - name: scripted_decoder
      executable: mindstep-scripted-decoder
      config: config/scripted_decoder_figure9.yaml
    - name: controller
      executable: mindstep-controller
      config: config/controller_kerb.yaml
      start_delay_s: 0.5
      ends_run: true
