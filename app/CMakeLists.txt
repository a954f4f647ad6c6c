# The `officebot` command line: argument parsing and the wiring of the libraries, nothing else.
# The wiring the tests drive without the binary (the lab's registry with every kind and figure,
# the assets folder) is a static library the executable links.
add_library(officebot_app_lib STATIC cli_common.cpp lab_setup.cpp)
add_library(officebot::app ALIAS officebot_app_lib)
target_include_directories(officebot_app_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(officebot_app_lib PUBLIC officebot::render_trials officebot::trials officebot::lab officebot::sim
  officebot::perception officebot::behaviour officebot::render officebot::robot officebot::world CLI11::CLI11
  nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:officebot_options>)
# Where the shipped assets are when no --office/--robot is given: OFFICEBOT_ASSETS, else
# share/officebot/assets of the binary's own prefix, as a path relative to the binary's folder
# ("../share/officebot"); no path of the build machine is compiled in (docs/install.md).
file(RELATIVE_PATH officebot_data_from_bindir "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_DATADIR}/officebot")
target_compile_definitions(officebot_app_lib PRIVATE OFFICEBOT_DATA_FROM_BINDIR="${officebot_data_from_bindir}")
# The build tree keeps the same layout: the binary is app/officebot, and
# app/../share/officebot/assets links to the source tree's assets/, so a build finds them as an
# install does (and an edit to assets/ needs no rebuild).
set(officebot_build_data "${CMAKE_CURRENT_BINARY_DIR}/${officebot_data_from_bindir}")
file(MAKE_DIRECTORY "${officebot_build_data}")
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/assets" "${officebot_build_data}/assets" SYMBOLIC)

add_executable(officebot main.cpp cmd_render.cpp cmd_drive.cpp cmd_episode.cpp cmd_lab.cpp cmd_frames.cpp cmd_perceive.cpp
  cmd_bench.cpp cmd_office.cpp cmd_networks.cpp)
target_link_libraries(officebot PRIVATE officebot_app_lib officebot::lab officebot::perception_eval officebot::sim officebot::perception officebot::behaviour officebot::render officebot::robot officebot::world
  CLI11::CLI11 nlohmann_json::nlohmann_json officebot_options)
target_compile_definitions(officebot PRIVATE OFFICEBOT_VERSION="${PROJECT_VERSION}")
# `officebot bench` measures bare Bullet and bare OpenCV beside the engine's own steps.
target_include_directories(officebot SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(officebot PRIVATE officebot_bullet opencv_core opencv_imgproc)
# Provenance of experiment runs: the versions of the libraries only the app links (lab_setup.cpp).
pkg_check_modules(OFFICEBOT_BULLET_PC QUIET bullet)
set_property(SOURCE lab_setup.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  OFFICEBOT_BULLET_VERSION="${OFFICEBOT_BULLET_PC_VERSION}" OFFICEBOT_OPENCV_VERSION="${OpenCV_VERSION}"
  OFFICEBOT_ASSIMP_VERSION="${ASSIMP_VERSION}" OFFICEBOT_EIGEN_VERSION="${Eigen3_VERSION}"
  OFFICEBOT_OSMESA_VERSION="${OSMESA_VERSION}")
