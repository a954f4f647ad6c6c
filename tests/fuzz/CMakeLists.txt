# Fuzzing every loader (docs/reliability.md, "Fuzzing"). inputs.cpp says what each target does
# with an input; it is built in every preset, for the replay test of the cases found
# (tests/data/fuzz/<target>/). The libFuzzer executables fuzz_<target> only with OFFICEBOT_FUZZ
# (the `fuzz` preset: clang, -fsanitize=fuzzer-no-link,address,undefined on everything).
set(officebot_fuzz_targets office mesh robot modules library tasks experiment)

add_library(officebot_fuzz_inputs STATIC inputs.cpp)
target_include_directories(officebot_fuzz_inputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(officebot_fuzz_inputs
  PUBLIC officebot::world officebot::robot officebot::behaviour officebot::planner officebot::lab officebot::core
  PRIVATE officebot_options)
target_compile_definitions(officebot_fuzz_inputs PRIVATE OFFICEBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(OFFICEBOT_BUILD_TESTS AND COMMAND officebot_add_test)
  officebot_add_test(officebot_fuzz_replay_test SOURCES fuzz_replay_test.cpp LIBS officebot_fuzz_inputs)
endif()

if(OFFICEBOT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "OFFICEBOT_FUZZ needs clang (libFuzzer): use the fuzz preset")
  endif()
  # `cmake --build --preset fuzz` builds this target (the fuzzers and what they link, nothing else).
  add_custom_target(officebot_fuzz)
  foreach(t ${officebot_fuzz_targets})
    add_executable(fuzz_${t} fuzz_target.cpp)
    target_compile_definitions(fuzz_${t} PRIVATE OFFICEBOT_FUZZ_TARGET=${t})
    target_link_libraries(fuzz_${t} PRIVATE officebot_fuzz_inputs officebot_options)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    add_dependencies(officebot_fuzz fuzz_${t})
  endforeach()
endif()
