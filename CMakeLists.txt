cmake_minimum_required(VERSION 3.25)
project(officebot VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

option(OFFICEBOT_WERROR "Treat warnings as errors" OFF)
option(OFFICEBOT_BUILD_TESTS "Build the test suite" ON)
option(OFFICEBOT_BUILD_BENCH "Build the benchmarks" ON)
# libFuzzer targets over every loader (tests/fuzz, docs/reliability.md "Fuzzing"); clang only, the
# `fuzz` preset sets it with the sanitizer flags.
option(OFFICEBOT_FUZZ "Build the libFuzzer targets (clang)" OFF)

# Warnings and reproducible floating point (no fused multiply-add contraction), for every target.
# Build-tree only: targets link it as $<BUILD_INTERFACE:officebot_options>, so it is never exported.
add_library(officebot_options INTERFACE)
target_compile_options(officebot_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -ffp-contract=off
  $<$<BOOL:${OFFICEBOT_WERROR}>:-Werror>
  # GCC 12 at -O3 reports false -Wrestrict overlaps inside std::string concatenation (GCC bug
  # 105329) and false -Wmaybe-uninitialized inside std::variant's storage (GCC bug 107138); the
  # warnings stay on for other compilers and versions.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict -Wno-maybe-uninitialized>)

# Dependencies: every one from Debian, found the ordinary way.
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Bullet REQUIRED)                       # CMake's FindBullet (Debian's config file is broken)
# GL (docs/rendering.md, "Two backends"): render/ calls GL through a table of function pointers
# loaded at run time, so no GL library is linked for it; the headers are Khronos's
# <GL/glcorearb.h> (libgl-dev). EGL's headers too (libegl-dev): render/ loads libEGL.so.1 at run
# time for --gl egl. OSMesa is the one GL library linked, and only with OFFICEBOT_WITH_OSMESA
# (default ON where pkg-config finds osmesa: Mesa 25.1 removed it); without it EGL is the only
# backend and the default.
find_path(OFFICEBOT_GLCOREARB_INCLUDE_DIR GL/glcorearb.h)
if(NOT OFFICEBOT_GLCOREARB_INCLUDE_DIR)
  message(FATAL_ERROR "GL/glcorearb.h not found: install libgl-dev (headers only; nothing is linked from it)")
endif()
pkg_check_modules(EGL REQUIRED egl)
pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
option(OFFICEBOT_WITH_OSMESA "Build the OSMesa GL backend (links libOSMesa); without it, EGL only" ${OSMESA_FOUND})
if(OFFICEBOT_WITH_OSMESA AND NOT OSMESA_FOUND)
  message(FATAL_ERROR "OFFICEBOT_WITH_OSMESA is ON but pkg-config finds no osmesa: install libosmesa6-dev, "
                      "or configure with -DOFFICEBOT_WITH_OSMESA=OFF (EGL only)")
endif()
if(NOT OFFICEBOT_WITH_OSMESA)
  # What the provenance (app/lab_setup.cpp) records as OSMesa's version.
  set(OSMESA_VERSION "none (built without OSMesa)")
endif()
if(OFFICEBOT_WITH_OSMESA)
  message(STATUS "GL backends: OSMesa (the default) and EGL")
else()
  message(STATUS "GL backends: EGL only (OFFICEBOT_WITH_OSMESA=OFF)")
endif()
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)   # lighter than assimp's config (needs draco)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)   # videoio: app/episode_video.cpp
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Boost.Graph's A* (engine/world's path oracle); header-only, Debian's libboost-graph-dev.
find_package(Boost 1.74 REQUIRED)
if(NOT EXISTS "${Boost_INCLUDE_DIRS}/boost/graph/astar_search.hpp")
  message(FATAL_ERROR "Boost.Graph's headers are missing (boost/graph/astar_search.hpp): install libboost-graph-dev")
endif()

# Bullet as one target, so that its include path and libraries travel together. Build-tree only:
# the libraries link it as $<BUILD_INTERFACE:officebot_bullet>, and officebotConfig.cmake makes the
# installed side, officebot::bullet, from FindBullet on the consumer's machine (cmake/).
add_library(officebot_bullet INTERFACE)
target_include_directories(officebot_bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
target_link_libraries(officebot_bullet INTERFACE ${BULLET_LIBRARIES})
target_compile_definitions(officebot_bullet INTERFACE ${BULLET_DEFINITIONS})

add_subdirectory(engine)
foreach(dir render app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The rule "engine never includes render" (docs/architecture.md), kept by the link graph: no
# engine library links a render target, so a renderer cannot creep into engine/ unseen.
foreach(area core world robot perception perception_eval behaviour planner sim lab trials)
  if(TARGET officebot_${area})
    get_target_property(links officebot_${area} LINK_LIBRARIES)
    foreach(lib IN LISTS links)
      if(lib MATCHES "^(officebot::|officebot_)render")
        message(FATAL_ERROR "officebot_${area} links ${lib}: engine libraries never link render (docs/architecture.md)")
      endif()
    endforeach()
  endif()
endforeach()

# cmake --install: libraries, headers, the binary, assets/ and experiments/, officebotConfig.cmake;
# cpack: the .deb (docs/install.md).
include(cmake/officebot-install.cmake)
include(cmake/officebot-package.cmake)

if(OFFICEBOT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OFFICEBOT_FUZZ AND NOT OFFICEBOT_BUILD_TESTS)
  add_subdirectory(tests/fuzz)   # with the tests, tests/CMakeLists.txt adds it
endif()
