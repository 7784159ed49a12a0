# Scripted decoder output: a rule-driven schedule of decoder commands that stands in
# for a BMI user. Free of DDS; node/ is the mindstep-scripted-decoder process.
add_library(mindstep_scripted_decoder STATIC command_script.cc command_script.h)
mindstep_expose_headers(mindstep_scripted_decoder scripted_decoder)
target_link_libraries(mindstep_scripted_decoder PUBLIC mindstep_options)
