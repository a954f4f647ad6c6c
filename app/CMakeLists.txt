# The `officebot` command line: wires the libraries together, nothing else.
add_executable(officebot main.cpp cli_common.cpp cmd_render.cpp cmd_drive.cpp cmd_episode.cpp)
target_link_libraries(officebot PRIVATE officebot::sim officebot::perception officebot::behaviour officebot::render officebot::robot officebot::world
  CLI11::CLI11 nlohmann_json::nlohmann_json officebot_options)
# Where the shipped assets are when no --office/--robot is given (overridden by OFFICEBOT_ASSETS).
target_compile_definitions(officebot PRIVATE OFFICEBOT_DEFAULT_ASSETS="${PROJECT_SOURCE_DIR}/assets"
  OFFICEBOT_VERSION="${PROJECT_VERSION}")
