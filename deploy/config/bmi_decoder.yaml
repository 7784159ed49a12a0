# Decoder of the BMI demo: records the cued calibration from the stream, trains, saves the
# model (relative paths of outputs are relative to the working directory) and decodes online.
decoder:
  stream_id: eeg
  mode: calibrate_then_online
  model: bmi_demo_model.yaml
  hysteresis:
    p_thresh: 0.6
  training:
    # The per-user selection over the decoders with an online form (csp-lda, paper-whitened),
    # by calibration CV (README, "Decoder on real EEG"); `paper` is the eq. 4-5 trainer with the
    # lambda below.
    method: selected-online
    lambda: 14
