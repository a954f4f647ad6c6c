# officebot::sim — one episode: the step loop over world, robot, sensors and a controller; the
# motor primitives; the delivery episode over perception and the behaviour networks; the trace.
add_library(officebot_sim src/step.cpp src/reflex.cpp src/trace.cpp src/primitives.cpp src/registry.cpp src/delivery.cpp src/planned.cpp
  src/start_pose.cpp src/faults.cpp src/step_cap.cpp src/yardstick.cpp)
add_library(officebot::sim ALIAS officebot_sim)
target_include_directories(officebot_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(officebot_sim PUBLIC officebot::planner officebot::perception officebot::behaviour officebot::robot officebot::world
  officebot::core PRIVATE $<BUILD_INTERFACE:officebot_options>)
