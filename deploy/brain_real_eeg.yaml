# Figure 9 with a real brain's EEG (paper §5): the plant on stair_kerb, the controller on its
# one-step plan, and the real-EEG user (config/brain_source_real.yaml: an eegmmidb subject's
# recorded trials, chosen by the simulated user's intents) decoded by the decoder process as it
# decodes any user. Figure 9 rather than the stair's Figure 6: it needs only "up" from the user,
# and with real EEG the "down" class is weak (on S002 the way-point missed Figure 6's 0.16 m
# segment); the obstacle shows the user's imagery getting the foot unstuck. Real decoding errors
# (the resting user's EEG reads as "down" on most subjects) make it slower than the synthetic
# user: the controller gives up after 180 s instead of 60. Lockstep end to end.
deployment:
  name: brain-real-eeg
  domain_id: 38
  max_duration_s: 1200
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
      args: [--set, controller.give_up_after_s=180]
      start_delay_s: 0.5
      ends_run: true
    - name: source
      executable: mindstep-source
      config: config/brain_source_real.yaml
      start_delay_s: 1.0
