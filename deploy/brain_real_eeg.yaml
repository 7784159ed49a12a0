# Figure 9 with a real brain's EEG (paper §5): the plant on stair_kerb, the controller on its
# one-step plan, and the real-EEG user (config/brain_source_real.yaml: an eegmmidb subject's
# recorded trials, chosen by the simulated user's intents) decoded by the decoder process as it
# decodes any user. Figure 9 rather than the stair's Figure 6: it needs only "up" when the foot
# is stuck, while Figure 6's profile needs both classes held to 2 cm for 6-12 s each, which the
# real subjects' decoders miss (mindstep-brain --task figure6 --real-eeg: S001 and S002, the best
# decoded, end a segment up to 10 cm off). Real decoding errors (the resting user's EEG reads as
# "down" on most subjects) make it slower than the synthetic user: S002 climbs in 29-80 s over
# user seeds 1-5, so the controller gives up after 180 s instead of 60. Lockstep end to end.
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
