officebot_add_test(officebot_world_test
  SOURCES office_test.cpp world_test.cpp floor_test.cpp
  LIBS officebot::world)
target_include_directories(officebot_world_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Generated offices (engine/world/src/generate.cpp), checked in the Bullet world with the sim's
# free-pose test and against the perception's hue.
officebot_add_test(officebot_world_generate_test
  SOURCES generate_test.cpp
  LIBS officebot::world officebot::sim officebot::perception)
target_include_directories(officebot_world_generate_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The path oracle (engine/world/src/oracle.cpp) on a tiny office written by the test; its paths
# are checked free with sim::pose_is_free on a Bullet world of the same office.
officebot_add_test(officebot_oracle_test
  SOURCES oracle_test.cpp
  LIBS officebot::world officebot::sim)
target_include_directories(officebot_oracle_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
