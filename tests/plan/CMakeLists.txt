if(NOT TARGET mindstep_plan)
  return()
endif()
mindstep_add_test(plan_contact_plan_test SOURCES contact_plan_test.cc LIBS mindstep_plan GTest::gmock)
# The committed stair plans checked against the scene geometry (FCL distances, support polygons).
mindstep_add_test(plan_stair_plan_test SOURCES stair_plan_test.cc LIBS mindstep_plan fcl)
if(TARGET mindstep_plan_codec)
  mindstep_add_test(plan_contact_plan_codec_test SOURCES contact_plan_codec_test.cc
    LIBS mindstep_plan_codec GTest::gmock)
endif()
