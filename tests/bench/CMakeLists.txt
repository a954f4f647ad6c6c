# Benchmarks (Google Benchmark): they measure and never assert; tests never time anything.
# One executable per area: officebot_add_bench(NAME SOURCES ... LIBS ...). To add benchmarks to
# an area, append a source file to its SOURCES; for a new area, add one more call.
if(NOT OFFICEBOT_BUILD_BENCH)
  return()
endif()
find_package(benchmark REQUIRED)

function(officebot_add_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark officebot_options)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE OFFICEBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

# Camera frames at three sizes beside a bare OSMesa draw of the same meshes, and the top-down
# figure; prints the camera / bare ratios at the end (docs/rendering.md).
if(TARGET officebot::render)
  officebot_add_bench(officebot_bench_render SOURCES render_bench.cpp LIBS officebot::render)
endif()
