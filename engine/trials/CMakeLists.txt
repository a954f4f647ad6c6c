# officebot::trials — the simulator-backed trial kinds of the lab (`delivery`, `tasks`): episode
# assembly from the experiment's files, start poses, the faults' checks and configuration, the
# metrics. It links no renderer: the camera, its noise and the video and replay files come
# through trials::Media (render::trial_media() gives the OSMesa one).
add_library(officebot_trials src/trial_kinds.cpp src/kind_support.cpp src/delivery_kind.cpp src/tasks_kind.cpp src/episode_setup.cpp src/fault_params.cpp src/office_param.cpp
  src/offices.cpp)
add_library(officebot::trials ALIAS officebot_trials)
target_include_directories(officebot_trials PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(officebot_trials PUBLIC officebot::lab officebot::sim officebot::planner officebot::perception
  officebot::behaviour officebot::robot officebot::world officebot::core nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:officebot_options>)
