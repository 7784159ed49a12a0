# EEG core: 10-10 montage, file reader (libbiosig), synthetic motor-imagery EEG, cue paradigm.
# Free of DDS; the signal source node publishes what this library produces.
add_library(mindstep_eeg
  montage.cc
  eeg_limits.cc
  number_text.cc
  eeg_file_reader.cc
  intent.cc
  synthetic_eeg.cc
  cue_paradigm.cc
  intent_script.cc
  synthetic_recording.cc
  bmi_user.cc
  recorded_trial_eeg.cc
  recording_concat.cc
)
mindstep_expose_headers(mindstep_eeg eeg)
target_link_libraries(mindstep_eeg
  PUBLIC Eigen3::Eigen mindstep_common mindstep_options
  PRIVATE Biosig::biosig)
mindstep_unity_build(mindstep_eeg)
