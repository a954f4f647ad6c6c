# cmake --install: the engine's libraries and render (static), their public headers, the officebot
# binary, the shipped assets and experiment files, and the officebot CMake package
# (officebotConfig.cmake, officebotConfigVersion.cmake, officebotTargets.cmake) exporting them as
# officebot::core, ::world, ... ::trials, ::render, ::render_trials and officebot::officebot. docs/install.md shows the tree.
include(CMakePackageConfigHelpers)

set(OFFICEBOT_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/officebot" CACHE STRING
  "Where officebotConfig.cmake is installed, relative to the prefix")
set(OFFICEBOT_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/officebot")

# Area -> its folder of public headers (include/officebot/AREA/*.hpp).
set(officebot_exported_areas core world robot perception perception_eval behaviour planner sim lab trials render render_trials)
set(officebot_area_dir_perception_eval engine/perception/eval)
set(officebot_area_dir_render render)
# render_trials' headers are in render/include with render's (installed once, with render).
set(officebot_area_dir_render_trials "")
set(officebot_exported_targets "")
foreach(area IN LISTS officebot_exported_areas)
  set_target_properties(officebot_${area} PROPERTIES EXPORT_NAME ${area})
  list(APPEND officebot_exported_targets officebot_${area})
  if(DEFINED officebot_area_dir_${area})
    set(dir "${officebot_area_dir_${area}}")
  else()
    set(dir engine/${area})
  endif()
  if(NOT dir STREQUAL "")
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT officebot)
  endif()
endforeach()

install(TARGETS ${officebot_exported_targets} officebot EXPORT officebotTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT officebot
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT officebot)
install(EXPORT officebotTargets NAMESPACE officebot:: DESTINATION ${OFFICEBOT_INSTALL_CMAKEDIR} COMPONENT officebot)

# Data: the binary finds assets/ as ../share/officebot/assets from its own folder (app/cli_common.cpp);
# experiment files name their assets as ../../assets/..., so both folders sit side by side.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets ${PROJECT_SOURCE_DIR}/experiments
  DESTINATION ${OFFICEBOT_INSTALL_DATADIR} COMPONENT officebot)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT officebot)

# What officebotConfig.cmake must find again on the consumer's machine: the dependencies the
# exported targets name (PUBLIC ones, and the PRIVATE ones a static library still links).
# MPI::MPI_CXX is visible only in engine/lab's folder: ask the lab target what it links.
get_target_property(officebot_lab_links officebot_lab LINK_LIBRARIES)
if("MPI::MPI_CXX" IN_LIST officebot_lab_links)
  set(OFFICEBOT_CONFIG_WITH_MPI ON)
else()
  set(OFFICEBOT_CONFIG_WITH_MPI OFF)
endif()
if(OFFICEBOT_WITH_OSMESA)
  set(OFFICEBOT_CONFIG_WITH_OSMESA ON)
else()
  set(OFFICEBOT_CONFIG_WITH_OSMESA OFF)
endif()
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/officebotConfig.cmake.in
  ${PROJECT_BINARY_DIR}/officebotConfig.cmake
  INSTALL_DESTINATION ${OFFICEBOT_INSTALL_CMAKEDIR}
  PATH_VARS OFFICEBOT_INSTALL_DATADIR)
# 0.x: a minor version may change the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/officebotConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/officebotConfig.cmake ${PROJECT_BINARY_DIR}/officebotConfigVersion.cmake
  DESTINATION ${OFFICEBOT_INSTALL_CMAKEDIR} COMPONENT officebot)
