officebot_add_test(officebot_sim_test
  SOURCES step_test.cpp reflex_test.cpp
  LIBS officebot::sim)
target_include_directories(officebot_sim_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
