# officebot::behaviour — behaviour networks: Eq. (1)-(2) and Maes (1989), selection, modules,
# arbitration, and the module-file loader. Pure: no Bullet, OpenCV or GL.
add_library(officebot_behaviour src/vocabulary.cpp src/catalog.cpp src/network.cpp src/maes.cpp src/module_set.cpp src/loader.cpp src/dot.cpp)
add_library(officebot::behaviour ALIAS officebot_behaviour)
target_include_directories(officebot_behaviour PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(officebot_behaviour PUBLIC officebot::core PRIVATE $<BUILD_INTERFACE:officebot_options>)
