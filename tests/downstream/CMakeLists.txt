# A project outside officebot that uses its installed package the ordinary way: find_package, link
# the officebot:: targets, nothing else (tests/CMakeLists.txt builds and runs it against a staged
# install; docs/install.md).
cmake_minimum_required(VERSION 3.25)
project(officebot_downstream LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(officebot 0.1 REQUIRED)

add_executable(deliver deliver.cpp)
target_link_libraries(deliver PRIVATE officebot::sim officebot::render officebot::lab)

# A downstream project that registers a motor primitive and an observed proposition of its own
# and runs a delivery with a module that uses them (docs/extending.md).
add_executable(extend extend.cpp)
target_link_libraries(extend PRIVATE officebot::sim officebot::render)

# The lab's simulator-backed kinds from the installed engine, with media of the program's own.
add_executable(trial trial.cpp)
target_link_libraries(trial PRIVATE officebot::trials officebot::render_trials officebot::lab)
