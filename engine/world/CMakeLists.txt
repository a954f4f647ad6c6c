# officebot::world — the office model (assimp meshes + YAML semantics) and its Bullet world.
add_library(officebot_world src/office.cpp src/world.cpp src/floor.cpp src/generate.cpp)
add_library(officebot::world ALIAS officebot_world)
target_include_directories(officebot_world PUBLIC include)
target_link_libraries(officebot_world
  PUBLIC officebot::core Eigen3::Eigen
  PRIVATE officebot::bullet PkgConfig::ASSIMP officebot_options)
