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
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "LP_NUM_THREADS=0" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(area core world robot perception behaviour planner sim lab render app bench fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
