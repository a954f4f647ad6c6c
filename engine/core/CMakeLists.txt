# officebot::core — what every area shares: the load-error type, YAML reading with source marks,
# seeded random streams, progress lines for logs. Pure (yaml-cpp only).
add_library(officebot_core src/error.cpp src/yaml.cpp src/rng.cpp src/progress.cpp)
add_library(officebot::core ALIAS officebot_core)
target_include_directories(officebot_core PUBLIC include)
target_link_libraries(officebot_core PUBLIC yaml-cpp PRIVATE officebot_options)
