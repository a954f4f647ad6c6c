# officebot::planner — the deliberative planner of the paper's §2.2: commands, the behaviour library,
# the command queue, Eq. (3)-(5), user feedback, exceptions, and a small abstract episode driver.
# Pure: yaml-cpp through officebot::core, no Bullet, OpenCV or GL.
add_library(officebot_planner
  src/names.cpp
  src/library.cpp
  src/settings.cpp
  src/task_file.cpp
  src/queue.cpp
  src/priority.cpp
  src/planner.cpp
  src/abstract_episode.cpp
  src/step_cap.cpp)
add_library(officebot::planner ALIAS officebot_planner)
target_include_directories(officebot_planner PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> PRIVATE src)
target_link_libraries(officebot_planner PUBLIC officebot::core PRIVATE $<BUILD_INTERFACE:officebot_options>)
