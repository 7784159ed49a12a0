# Figure 9 with a brain (paper §5): the plant on stair_kerb, the controller on its one-step plan,
# and the simulated BMI user — calibrated, decoded — who imagines "up" (left arm) whenever the
# swing foot stalls against the kerb, until it clears it. No scripted decoder. Lockstep end to
# end: the run repeats bit for bit.
deployment:
  name: brain-figure9
  domain_id: 37
  max_duration_s: 900
  components:
    - name: plant
      executable: mindstep-plant
      config: config/plant_brain_kerb.yaml
    - name: decoder
      executable: mindstep-decoder
      config: config/brain_decoder.yaml
    - name: controller
      executable: mindstep-controller
      config: config/controller_brain_kerb.yaml
      start_delay_s: 0.5
      ends_run: true
    - name: source
      executable: mindstep-source
      config: config/brain_source_kerb.yaml
      start_delay_s: 1.0
