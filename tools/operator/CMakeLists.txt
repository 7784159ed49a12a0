# mindstep-operator: the paper's operator at the keyboard — one OperatorCommand per call.
add_executable(mindstep-operator operator_main.cc)
target_link_libraries(mindstep-operator PRIVATE mindstep_runtime mindstep_options)
