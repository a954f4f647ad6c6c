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
