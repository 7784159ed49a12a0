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
      # The first 20 s of rest cover the decoder's training (a few seconds) and its warm-up.
      0   rest
      20  left
      24  rest
      28  right
      32  rest
      36  left
      40  rest
      44  right
      48  rest
      52  left
      56  rest
      60  right
      64  rest
      68  end
