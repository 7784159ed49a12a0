# The simulated BMI user of Figure 9: the paper's calibration (3 sessions of cued imagery,
# streamed fast), then, on the robot's clock, "up" imagery whenever the swing foot is seen
# stuck, until it has risen 6 cm (or touch-down begins), then rest.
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
    goal: clear_obstacle
    summary_file: brain_kerb_user.yaml
