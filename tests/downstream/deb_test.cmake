# ctest Package.Deb (tests/CMakeLists.txt): cpack's DEB generator over the current build tree, its
# Depends line (dpkg-shlibdeps), then the package unpacked with `dpkg -x` into a scratch root
# outside the source and build trees and run from there: --version, a short episode and a small
# frame dataset (which records its default office as <assets>/...) with
# OFFICEBOT_ASSETS unset and the scratch folder as working directory, and the same binary refusing
# to start once the root's share/officebot/assets is moved away (so it read the root's data), and
# starting again with OFFICEBOT_ASSETS naming the folder it was moved to.
# cmake -DBUILD=<build tree> -DSOURCE=<source tree> -DOUT=<folder for the .deb> -DROOT=<scratch>
#       -DVERSION=<x.y.z> -P deb_test.cmake
foreach(v BUILD SOURCE OUT ROOT VERSION)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "deb_test.cmake: -D${v}=... is required")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err WORKING_DIRECTORY "${ROOT}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_out "${out}${err}" PARENT_SCOPE)
endfunction()

# The binary's output must not name the build machine's trees.
function(check_no_tree_paths what text)
  foreach(dir "${BUILD}" "${SOURCE}")
    string(FIND "${text}" "${dir}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${what} names ${dir}:\n${text}")
    endif()
  endforeach()
endfunction()

file(REMOVE_RECURSE "${OUT}" "${ROOT}")
file(MAKE_DIRECTORY "${OUT}" "${ROOT}")
run("cpack" ${CMAKE_CPACK_COMMAND} --config "${BUILD}/CPackConfig.cmake" -B "${OUT}")
file(GLOB debs "${OUT}/officebot_${VERSION}_*.deb")
list(LENGTH debs n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one officebot_${VERSION}_*.deb in ${OUT}, found: ${debs}")
endif()
file(SIZE "${debs}" size)
run("dpkg-deb -f" dpkg-deb -f "${debs}" Package Version Depends)
set(fields "${run_out}")
message("${debs}: ${size} bytes\n${fields}")
# dpkg-shlibdeps found the Debian packages of the shared libraries the binary links.
foreach(p libc6 libstdc\\+\\+6 libosmesa6 libbullet3 libopencv-core4 libassimp5 libyaml-cpp0)
  if(NOT fields MATCHES "Depends:.*${p}")
    message(FATAL_ERROR "Depends names no ${p}:\n${fields}")
  endif()
endforeach()

set(root "${ROOT}/root")
run("dpkg -x" dpkg -x "${debs}" "${root}")
set(bin "${root}/usr/bin/officebot")
set(clean ${CMAKE_COMMAND} -E env --unset=OFFICEBOT_ASSETS LP_NUM_THREADS=0)
run("officebot --version" ${clean} "${bin}" --version)
if(NOT run_out MATCHES "^${VERSION}\n")
  message(FATAL_ERROR "officebot --version printed '${run_out}', expected ${VERSION}")
endif()
run("officebot episode --help" ${clean} "${bin}" episode --help)
check_no_tree_paths("officebot episode --help" "${run_out}")
if(NOT run_out MATCHES "--office TEXT:FILE=<assets>/office/office.yaml")
  message(FATAL_ERROR "episode --help shows no <assets> default for --office:\n${run_out}")
endif()

run("officebot episode" ${clean} "${bin}" episode --from 2 --to 1 --max-steps 200 --camera-every 4 --quiet --out ep)
message("${run_out}")
check_no_tree_paths("officebot episode" "${run_out}")
if(NOT run_out MATCHES "delivery 2 -> 1: [a-z]+ in 200 steps")
  message(FATAL_ERROR "expected a 200-step delivery 2 -> 1, got:\n${run_out}")
endif()
file(READ "${ROOT}/ep/summary.json" summary)
string(JSON steps GET "${summary}" steps)
if(NOT steps EQUAL 200)
  message(FATAL_ERROR "summary.json: steps ${steps}, expected 200")
endif()

# A dataset records its default office as <assets>/..., not as the path the binary found it at.
run("officebot frames" ${clean} "${bin}" frames --count 2 --quiet --out frames)
file(READ "${ROOT}/frames/annotations.json" annotations)
string(JSON office_file GET "${annotations}" info office_file)
if(NOT office_file STREQUAL "<assets>/office/office.yaml")
  message(FATAL_ERROR "annotations.json: office_file '${office_file}', expected <assets>/office/office.yaml")
endif()

# Without the root's data the same binary stops with the path it looked in.
file(RENAME "${root}/usr/share/officebot/assets" "${root}/usr/share/officebot/assets.away")
execute_process(COMMAND ${clean} "${bin}" networks RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
  WORKING_DIRECTORY "${ROOT}")
if(rc EQUAL 0 OR NOT err MATCHES "usr/share/officebot/assets/networks/paper.yaml")
  message(FATAL_ERROR "with the root's assets moved away, officebot networks gave ${rc}:\n${out}${err}")
endif()

# OFFICEBOT_ASSETS overrides the prefix's folder.
run("officebot networks with OFFICEBOT_ASSETS" ${CMAKE_COMMAND} -E env "OFFICEBOT_ASSETS=${root}/usr/share/officebot/assets.away"
  "${bin}" networks)
if(NOT run_out MATCHES "^paper: 5 modules, 27 propositions\n")
  message(FATAL_ERROR "officebot networks with OFFICEBOT_ASSETS printed:\n${run_out}")
endif()

# Passed: the scratch root goes (a failed run leaves it for a look).
file(REMOVE_RECURSE "${ROOT}")
