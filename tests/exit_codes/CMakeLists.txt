# One exit-code convention for every program (components/common/exit_code.h): 0 ok, 1 runtime
# failure, 2 bad input (configuration, model, data file), 3 bad command line. Each case runs the
# program as a user would and checks the code and that the message names what was wrong.
set(check ${PROJECT_SOURCE_DIR}/tools/checks/check_exit_code.cmake)
set(models ${PROJECT_SOURCE_DIR}/models)
set(scratch ${CMAKE_CURRENT_BINARY_DIR})
file(WRITE ${scratch}/not_a_robot.yaml "robot_name: nobody\n")

function(exit_code_test name expect match)
  add_test(NAME exit_code_${name}
           COMMAND ${CMAKE_COMMAND} -DEXPECT=${expect} "-DMATCH=${match}" "-DCOMMAND=${ARGN}"
                   -P ${check})
  set_tests_properties(exit_code_${name} PROPERTIES LABELS unit)
endfunction()

# The components, through the one skeleton (runtime/component_main): an unknown option is a
# command-line mistake, an unknown key of the component's own section a configuration mistake.
set(sections controller=controller planner=planner source=source decoder=decoder
             scripted-decoder=scripted_decoder plant=plant hold=hold)
foreach(pair ${sections})
  string(REPLACE "=" ";" pair ${pair})
  list(GET pair 0 component)
  list(GET pair 1 section)
  if(TARGET mindstep-${component})
    exit_code_test(${component}_help 0 "--set" $<TARGET_FILE:mindstep-${component}> --help)
    exit_code_test(${component}_unknown_option 3 "--no-such-option"
                   $<TARGET_FILE:mindstep-${component}> --no-such-option)
    exit_code_test(${component}_domain_out_of_range 3 "--domain"
                   $<TARGET_FILE:mindstep-${component}> --print-config --domain 241)
    exit_code_test(${component}_unknown_key 2 "${section}\\.no_such_key"
                   $<TARGET_FILE:mindstep-${component}> --print-config
                   --set ${section}.no_such_key=1)
  endif()
endforeach()
if(TARGET mindstep-bmi-monitor)
  exit_code_test(bmi_monitor_unknown_option 3 "--no-such-option"
                 $<TARGET_FILE:mindstep-bmi-monitor> --no-such-option)
endif()
if(TARGET mindstep-launcher)
  file(WRITE ${scratch}/bad_deployment.yaml "deployment:\n  no_such_key: 1\n")
  exit_code_test(launcher_unknown_option 3 "--no-such-option" $<TARGET_FILE:mindstep-launcher>
                 ${scratch}/bad_deployment.yaml --no-such-option)
  exit_code_test(launcher_bad_deployment 2 "no_such_key" $<TARGET_FILE:mindstep-launcher>
                 ${scratch}/bad_deployment.yaml)
endif()

if(TARGET mindstep-render)
  set(render $<TARGET_FILE:mindstep-render> --scene ${models}/scenes/stair.yaml)
  exit_code_test(render_unknown_option 3 "--no-such-option" ${render}
                 --robot ${models}/hrp2/robot.yaml --out ${scratch}/x.png --no-such-option)
  exit_code_test(render_malformed_value 3 "--eye '1,2'" ${render}
                 --robot ${models}/hrp2/robot.yaml --out ${scratch}/x.png --eye 1,2)
  exit_code_test(render_bad_model 2 "not_a_robot\\.yaml" ${render}
                 --robot ${scratch}/not_a_robot.yaml --out ${scratch}/x.png)
  exit_code_test(render_unwritable_output 1 "no_such_folder" ${render}
                 --robot ${models}/hrp2/robot.yaml --out ${scratch}/no_such_folder/x.png)
endif()
if(TARGET mindstep_urdfgen)
  exit_code_test(urdfgen_missing_option 3 "--output" $<TARGET_FILE:mindstep_urdfgen>
                 --params ${models}/hrp2/hrp2_params.yaml)
  exit_code_test(urdfgen_bad_parameters 2 "" $<TARGET_FILE:mindstep_urdfgen>
                 --params ${scratch}/not_a_robot.yaml --output ${scratch}/x.urdf)
endif()
if(TARGET mindstep-function-length)
  exit_code_test(function_length_bad_value 3 "--max needs a number"
                 $<TARGET_FILE:mindstep-function-length> --max many ${scratch})
endif()

# The brain-in-the-loop tools (issue 20).
if(TARGET mindstep-brain)
  exit_code_test(brain_unknown_option 3 "--no-such-option" $<TARGET_FILE:mindstep-brain>
                 --no-such-option)
  exit_code_test(brain_bad_task 3 "--task" $<TARGET_FILE:mindstep-brain> --task figure7)
  exit_code_test(brain_no_models 2 "not_a_folder" $<TARGET_FILE:mindstep-brain>
                 --models ${scratch}/not_a_folder)
endif()
if(TARGET mindstep-brain-report)
  exit_code_test(brain_report_missing_run 2 "brain_stair_summary.yaml"
                 $<TARGET_FILE:mindstep-brain-report> ${scratch}/no_run_here)
  exit_code_test(brain_report_unknown_option 3 "--no-such-option"
                 $<TARGET_FILE:mindstep-brain-report> ${scratch} --no-such-option)
endif()
if(TARGET mindstep-operator)
  exit_code_test(operator_bad_action 3 "action" $<TARGET_FILE:mindstep-operator> jump)
  exit_code_test(operator_nobody_listens 1 "no component acknowledged"
                 $<TARGET_FILE:mindstep-operator> next-step --domain 229 --wait 0.5)
endif()
