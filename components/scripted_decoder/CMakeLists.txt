# Scripted decoder output: a rule-driven schedule of decoder commands that stands in
# for a BMI user. Free of DDS; node/ is the mindstep-scripted-decoder process.
add_library(mindstep_scripted_decoder STATIC command_script.cc command_script.h)
target_include_directories(mindstep_scripted_decoder PUBLIC "${PROJECT_SOURCE_DIR}/components")
target_link_libraries(mindstep_scripted_decoder PUBLIC mindstep_options)
