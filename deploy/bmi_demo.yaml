# The BMI demo (main job until the robot half lands): a synthetic motor-imagery user is
# calibrated with cued left/right imagery, the decoder trains on that calibration (eq. 4-5),
# then the user follows an intent script online and the monitor prints the decoded command
# timeline against the intended one. Source, decoder and monitor are separate processes.
deployment:
  name: bmi-demo
  domain_id: 17
  max_duration_s: 300
  components:
    - name: decoder
      executable: mindstep-decoder
      config: config/bmi_decoder.yaml
    - name: monitor   # prints the summary when the run ends
      executable: mindstep-bmi-monitor
      required: true
    - name: source
      executable: mindstep-source
      config: config/bmi_source.yaml
      start_delay_s: 1.0
      ends_run: true    # the run ends when the intent script is over
