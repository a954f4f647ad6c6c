officebot_add_test(officebot_robot_test
  SOURCES robot_test.cpp
  LIBS officebot::robot)
target_include_directories(officebot_robot_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
