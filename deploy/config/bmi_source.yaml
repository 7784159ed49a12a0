# Synthetic user for the BMI demo: the paper's calibration (3 sessions of ~5 min of cued
# left/right imagery, streamed as fast as the decoder takes it), then an intent script in real time.
source:
  stream_id: eeg
  backend: synthetic
  pace: fast
  wait_for_readers: 1  # the decoder (the monitor reads only markers and decoder output)
  synthetic:
    realtime_after_calibration: true  # calibration streamed fast, the script in real time
    subject:
      sample_rate_hz: 2048
      seed: 7
    calibration:
      sessions: 3
      seed: 7
    script: |
      # time after the calibration [s]  intent
      0   rest
      4   left
      8   rest
      12  right
      16  rest
      20  left
      24  rest
      28  right
      32  rest
      36  end
