# Tests mirror the source tree: tests/<area>/ tests engine/<area>/ (or render/, app/).
include(GoogleTest)
# Tests read assets and write scratch files relative to these folders.
set(OFFICEBOT_SOURCE_DIR ${PROJECT_SOURCE_DIR})

# A test executable of an area: officebot_add_test(NAME SOURCES... LIBS ...).
function(officebot_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main officebot_options)
  target_compile_definitions(${name} PRIVATE OFFICEBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(NOT T_LABELS)
    set(T_LABELS quick)
  endif()
  set(env "LP_NUM_THREADS=0")
  # The app's library finds the assets beside the running binary (app/cli_common.cpp); a test
  # executable is not the officebot binary, so it names the source tree's assets the documented way.
  if("officebot::app" IN_LIST T_LIBS)
    list(APPEND env "OFFICEBOT_ASSETS=${PROJECT_SOURCE_DIR}/assets")
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "${env}" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(area core world robot perception behaviour planner sim lab render app bench fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# The install and the package (docs/install.md), from this build tree's libraries and binary: a
# downstream project against a staged `cmake --install`, and the .deb unpacked with `dpkg -x`.
# Not under the sanitizer presets: the installed tree and the package are the same files with other
# compile flags, which the ci preset's run already checks (and a downstream build would need the
# sanitizer's link flags).
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(downstream ${CMAKE_CURRENT_BINARY_DIR}/downstream)
  add_test(NAME Install.StagedDownstream
    COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR} -DSTAGE=${downstream}/stage
      -DWORK=${downstream}/build -DCXX=${CMAKE_CXX_COMPILER} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
      -DBINDIR=${CMAKE_INSTALL_BINDIR} -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}
      -DDATADIR=${CMAKE_INSTALL_DATADIR}
      -P ${PROJECT_SOURCE_DIR}/tests/downstream/staged_install_test.cmake)
  # The scratch root lies outside the source and build trees (the temporary folder), named after
  # this build tree so that two builds never share one.
  string(SHA1 build_id "${PROJECT_BINARY_DIR}")
  string(SUBSTRING "${build_id}" 0 12 build_id)
  set(tmp "$ENV{TMPDIR}")
  if(NOT tmp)
    set(tmp /tmp)
  endif()
  add_test(NAME Package.Deb
    COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/package
      -DROOT=${tmp}/officebot-deb-test-${build_id} -DVERSION=${PROJECT_VERSION}
      -P ${PROJECT_SOURCE_DIR}/tests/downstream/deb_test.cmake)
  set_tests_properties(Install.StagedDownstream Package.Deb PROPERTIES LABELS "install;long" TIMEOUT 600)
endif()
