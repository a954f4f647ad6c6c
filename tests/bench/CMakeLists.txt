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

# One run reports everything (docs/performance.md):
#  - render_bench.cpp: camera frames at three sizes beside a bare OSMesa draw of the same meshes,
#    the top-down figure; prints the camera / bare ratios at the end (and holds main());
#  - bench_physics.cpp: Bullet steps, the 16 sensor rays, asset loading;
#  - bench_oracle.cpp: the path oracle: its grid at 5 and 10 mm, one delivery query.
officebot_add_bench(officebot_bench SOURCES render_bench.cpp bench_physics.cpp bench_oracle.cpp LIBS officebot::render officebot::robot)

# video_bench.cpp: one --video frame per codec, with and without the top-down background
# rendered again, and a step between frames (docs/episode.md, "The video").
officebot_add_bench(officebot_bench_video SOURCES video_bench.cpp LIBS officebot::app)
