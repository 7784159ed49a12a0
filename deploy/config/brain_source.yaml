# The simulated BMI user of the brain-steered stair climb: the paper's calibration (3 sessions
# of ~5 min of cued imagery, streamed fast), then online on the robot's clock: the user watches
# the first contact-adding step (plan state 2) and holds the way-point at 0.10 m, then raises it
# to 0.16 m, lowers it to 0.08 m and raises it to 0.14 m (Figure 6).
source:
  stream_id: eeg
  backend: user
  pace: lockstep
  wait_for_readers: 1  # the decoder
  synthetic:
    subject:
      sample_rate_hz: 2048
      seed: 7
    calibration:
      sessions: 3
      seed: 7
  user:
    eeg: synthetic
    profile: average
    seed: 1
    goal: height_profile
    plan_state: 2
    profile_heights:
      - {after_s: 0.0, height_m: 0.10}
      - {after_s: 6.0, height_m: 0.16}
      - {after_s: 18.0, height_m: 0.08}
      - {after_s: 30.0, height_m: 0.14}
    summary_file: brain_stair_user.yaml
