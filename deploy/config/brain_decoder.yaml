# The decoder of the brain-steered runs: records the cued calibration from the stream, trains
# the per-user selection (decoder.training.method selected-online), saves the model (relative to
# the working directory) and decodes online on the stream's clock (decoder.clock stream: no
# wall-clock watchdog, nothing dropped, so a lockstep run repeats). The command rate is the
# node default (one command per 0.5 s once P has held above 0.6 for 0.5 s).
decoder:
  stream_id: eeg
  mode: calibrate_then_online
  clock: stream
  model: brain_model.yaml
  summary_file: brain_decoder_summary.yaml
  hysteresis:
    p_thresh: 0.6
