# officebot::world — the office model (assimp meshes + YAML semantics), its Bullet world, the
# floor's triangles, generated offices and the path oracle (the shortest collision-free path).
add_library(officebot_world src/office.cpp src/world.cpp src/floor.cpp src/generate.cpp src/oracle.cpp)
add_library(officebot::world ALIAS officebot_world)
target_include_directories(officebot_world PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(officebot_world
  PUBLIC officebot::core Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:officebot_bullet> $<INSTALL_INTERFACE:officebot::bullet> PkgConfig::ASSIMP opencv_core opencv_imgproc Boost::headers $<BUILD_INTERFACE:officebot_options>)
# The path oracle: OpenCV's distance transform and Boost.Graph's A* (oracle.cpp only).
target_include_directories(officebot_world SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
