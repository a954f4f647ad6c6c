officebot_add_test(officebot_world_test
  SOURCES office_test.cpp world_test.cpp floor_test.cpp
  LIBS officebot::world)
target_include_directories(officebot_world_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
