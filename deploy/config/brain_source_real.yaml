# The real-EEG user of Figure 9 (deploy/brain_real_eeg.yaml): a PhysioNet eegmmidb subject's own
# EEG, 64 channels at 160 Hz. The calibration streamed (fast) is the subject's imagery runs
# R04, R08 and executed-movement runs R03, R07, R11 joined with 0.1-s crossfades (T1 left fist,
# T2 right fist: the decoder's default labels); online, on the robot's clock, the simulated user
# imagines "up" (left fist) when the swing foot is seen stuck, until it has risen 6 cm, and each
# of its intents plays trials of the unseen run R12 (T1 for up, T0 for rest), so the decoder's
# errors on that subject are what moves the way-point.
source:
  stream_id: eeg
  backend: user
  pace: lockstep
  wait_for_readers: 1  # the decoder
  user:
    eeg: recorded
    # Relative to this file: the shared folder of a checkout next to shared/. CHANGE IT on
    # another machine (or --set source.user.recorded_folder=...) to where eegmmidb is.
    recorded_folder: ../../../shared/data/eeg/eegmmidb
    recorded_subject: S002
    profile: average
    seed: 1
    goal: clear_obstacle
    # The robot waits for the decoder's first outputs, so no status comes while the decoder
    # trains on the 75 trials of 64 channels: 20 s on a loaded 2-core machine, the default's limit.
    status_timeout_s: 120
    summary_file: brain_real_user.yaml
