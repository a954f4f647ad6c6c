# officebot::perception — OpenCV on camera frames (door colours, closed doors, floor), and the
# other sensors read as the propositions the behaviour networks use.
add_library(officebot_perception src/doors.cpp src/door_tracker.cpp src/propositions.cpp src/registry.cpp)
add_library(officebot::perception ALIAS officebot_perception)
target_include_directories(officebot_perception PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(officebot_perception SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(officebot_perception
  PUBLIC officebot::behaviour officebot::robot officebot::world officebot::core Eigen3::Eigen
  PRIVATE opencv_core opencv_imgproc $<BUILD_INTERFACE:officebot_options>)
