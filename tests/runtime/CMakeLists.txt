mindstep_add_test(qos_profiles_test SOURCES qos_profiles_test.cc LIBS mindstep_runtime)
mindstep_add_test(periodic_loop_test SOURCES periodic_loop_test.cc LIBS mindstep_runtime
  REALTIME "PeriodicLoop.AbsoluteSchedule*:PeriodicLoop.CountsOverruns*")
mindstep_add_test(pubsub_test SOURCES pubsub_test.cc LIBS mindstep_runtime LABELS process)
