# Shared by the tests that are CMake scripts (cmake -P): tests/downstream/staged_install_test.cmake
# and tests/render/no_osmesa_build_test.cmake.

# require_defines(SCRIPT VAR...): stop with "SCRIPT: -DVAR=... is required" for the first VAR not given.
function(require_defines script)
  foreach(v ${ARGN})
    if(NOT DEFINED ${v})
      message(FATAL_ERROR "${script}: -D${v}=... is required")
    endif()
  endforeach()
endfunction()

# run(WHAT COMMAND...): runs the command; on a non-zero exit stops with WHAT, the exit code and
# both outputs; else sets run_out to its standard output in the caller's scope.
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_out "${out}" PARENT_SCOPE)
endfunction()
