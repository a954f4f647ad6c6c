# officebot::robot — the Khepera II model, differential drive through Bullet, IR and light
# sensors, gripper, and the camera port (an interface; render implements it).
add_library(officebot_robot src/model.cpp src/robot.cpp)
add_library(officebot::robot ALIAS officebot_robot)
target_include_directories(officebot_robot PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(officebot_robot
  PUBLIC officebot::world officebot::core Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:officebot_bullet> $<INSTALL_INTERFACE:officebot::bullet> $<BUILD_INTERFACE:officebot_options>)
