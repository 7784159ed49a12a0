if(NOT TARGET mindstep_dynamics_codec)
  return()
endif()
mindstep_add_test(dynamics_robot_state_codec_test SOURCES robot_state_codec_test.cc
  LIBS mindstep_dynamics_codec GTest::gmock)
