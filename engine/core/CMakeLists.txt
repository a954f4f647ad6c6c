# officebot::core — what every area shares: the load-error type, YAML reading with source marks,
# seeded random streams, progress lines for logs. Pure (yaml-cpp only).
add_library(officebot_core src/error.cpp src/yaml.cpp src/rng.cpp src/progress.cpp)
add_library(officebot::core ALIAS officebot_core)
target_include_directories(officebot_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(officebot_core PUBLIC yaml-cpp PRIVATE $<BUILD_INTERFACE:officebot_options>)
