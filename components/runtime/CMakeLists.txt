# The component runtime shared by every process: DDS participant/topics/writers/readers from QoS
# profiles, the periodic loop, health and heartbeat, signal handling, the component skeleton.
add_library(mindstep_runtime STATIC
  component_main.cc component_main.h
  health.h
  heartbeat.cc heartbeat.h
  participant.cc participant.h
  periodic_loop.cc periodic_loop.h
  qos_profiles.cc qos_profiles.h
  reader.h
  shutdown.cc shutdown.h
  topics.h
  writer.h)
mindstep_expose_headers(mindstep_runtime runtime)
target_compile_definitions(mindstep_runtime PRIVATE
  MINDSTEP_DEFAULT_QOS_FILE="${PROJECT_SOURCE_DIR}/deploy/qos/mindstep_qos.xml")
target_link_libraries(mindstep_runtime PUBLIC mindstep_idl mindstep_common CLI11::CLI11 fastrtps mindstep_options)
mindstep_unity_build(mindstep_runtime)
