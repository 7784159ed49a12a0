# The decoder of the brain-steered runs: records the cued calibration from the stream, trains,
# saves the model (relative to the working directory) and decodes online.
decoder:
  stream_id: eeg
  mode: calibrate_then_online
  model: brain_model.yaml
  hysteresis:
    p_thresh: 0.6
