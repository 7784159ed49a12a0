# mindstep-brain-report: the main job's summary, read from the run folder's component summaries.
add_executable(mindstep-brain-report main.cc)
target_link_libraries(mindstep-brain-report PRIVATE CLI11::CLI11 mindstep_common mindstep_options)
