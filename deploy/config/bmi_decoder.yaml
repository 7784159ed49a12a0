# Decoder of the BMI demo: records the cued calibration from the stream, trains, saves the
# model (relative paths of outputs are relative to the working directory) and decodes online.
decoder:
  stream_id: eeg
  mode: calibrate_then_online
  model: bmi_demo_model.yaml
  hysteresis:
    p_thresh: 0.6
  training:
    lambda: 14
