# Scripted decoder output for Figure 9: in place of a BMI user, answer each new
# stall report of the controller with 32 "up" commands, one per 128-Hz decoder tick: +0.16 m by
# eq. 9 (δh = 5 mm), the way-point 0.12 m above the kerb top.
scripted_decoder:
  decoder_id: decoder
  controller_id: controller
  rules:
    - {on: stall, command: +1, count: 32}
  done_grace_s: 1.0      # the controller holds 2 s of robot time after done; we need not
  max_duration_s: 300    # wall clock: never outlive a run that went wrong
