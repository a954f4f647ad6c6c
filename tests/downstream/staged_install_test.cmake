# ctest Install.StagedDownstream (tests/CMakeLists.txt): `cmake --install` of the current build
# tree into STAGE, then this folder's downstream project configured against it with
# find_package(officebot), built (-j2) and run: a 300-step delivery in the installed office, and
# a whole one with a primitive and a proposition the downstream project registers itself.
# cmake -DBUILD=<build tree> -DSOURCE=<source tree> -DSTAGE=<prefix> -DWORK=<folder>
#       -DCXX=<compiler> [-DLAUNCHER=<ccache>] -DBINDIR=.. -DLIBDIR=.. -DINCLUDEDIR=.. -DDATADIR=..
#       -P staged_install_test.cmake   (the last four: the build's CMAKE_INSTALL_<dir>)
include("${CMAKE_CURRENT_LIST_DIR}/../cmake/script_support.cmake")
require_defines(staged_install_test.cmake BUILD SOURCE STAGE WORK CXX BINDIR LIBDIR INCLUDEDIR DATADIR)

file(REMOVE_RECURSE "${STAGE}" "${WORK}")
run("cmake --install" ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${STAGE}")

# The installed tree: GNUInstallDirs paths, data under share/officebot.
foreach(d BINDIR LIBDIR INCLUDEDIR DATADIR)
  set(CMAKE_INSTALL_${d} "${${d}}")
endforeach()
foreach(f
    ${CMAKE_INSTALL_BINDIR}/officebot
    ${CMAKE_INSTALL_LIBDIR}/libofficebot_core.a ${CMAKE_INSTALL_LIBDIR}/libofficebot_sim.a
    ${CMAKE_INSTALL_LIBDIR}/libofficebot_render.a ${CMAKE_INSTALL_LIBDIR}/libofficebot_lab.a
    ${CMAKE_INSTALL_LIBDIR}/libofficebot_trials.a ${CMAKE_INSTALL_LIBDIR}/libofficebot_render_trials.a
    ${CMAKE_INSTALL_INCLUDEDIR}/officebot/trials/kinds.hpp ${CMAKE_INSTALL_INCLUDEDIR}/officebot/render/trial_media.hpp
    ${CMAKE_INSTALL_INCLUDEDIR}/officebot/sim/delivery.hpp ${CMAKE_INSTALL_INCLUDEDIR}/officebot/render/camera.hpp
    ${CMAKE_INSTALL_LIBDIR}/cmake/officebot/officebotConfig.cmake
    ${CMAKE_INSTALL_LIBDIR}/cmake/officebot/officebotConfigVersion.cmake
    ${CMAKE_INSTALL_LIBDIR}/cmake/officebot/officebotTargets.cmake
    ${CMAKE_INSTALL_DATADIR}/officebot/assets/office/office.yaml
    ${CMAKE_INSTALL_DATADIR}/officebot/assets/networks/paper.yaml
    ${CMAKE_INSTALL_DATADIR}/officebot/experiments/paper.yaml)
  if(NOT EXISTS "${STAGE}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
file(GLOB libs "${STAGE}/${CMAKE_INSTALL_LIBDIR}/libofficebot_*.a")
list(LENGTH libs n)
if(NOT n EQUAL 12)
  message(FATAL_ERROR "expected the 12 officebot libraries in ${CMAKE_INSTALL_LIBDIR}, found ${n}: ${libs}")
endif()
# The package names no folder of the build machine's source or build tree.
file(GLOB cmake_files "${STAGE}/${CMAKE_INSTALL_LIBDIR}/cmake/officebot/*.cmake")
foreach(f IN LISTS cmake_files)
  file(READ "${f}" text)
  foreach(dir "${BUILD}" "${SOURCE}")
    string(FIND "${text}" "${dir}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${f} names ${dir}")
    endif()
  endforeach()
endforeach()

# The downstream project: only the staged prefix is searched for officebot.
set(launcher "")
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run("downstream configure" ${CMAKE_COMMAND} -S "${SOURCE}/tests/downstream" -B "${WORK}" -G Ninja
  -DCMAKE_PREFIX_PATH=${STAGE} -DCMAKE_CXX_COMPILER=${CXX} ${launcher} -DCMAKE_BUILD_TYPE=Release)
run("downstream build" ${CMAKE_COMMAND} --build "${WORK}" -j 2)
run("downstream deliver" ${CMAKE_COMMAND} -E env LP_NUM_THREADS=0
  "${WORK}/deliver" "${STAGE}/${CMAKE_INSTALL_DATADIR}/officebot/assets" 300)
message("${run_out}")

# deliver checks its own numbers (exit 1 otherwise); check the ones it prints again here.
string(REGEX MATCH "rooms ([0-9]+)" _ "${run_out}")
set(rooms "${CMAKE_MATCH_1}")
string(REGEX MATCH "steps ([0-9]+)" _ "${run_out}")
set(steps "${CMAKE_MATCH_1}")
string(REGEX MATCH "path_length_m ([0-9.]+)" _ "${run_out}")
set(path "${CMAKE_MATCH_1}")
if(NOT rooms EQUAL 4 OR NOT steps EQUAL 300 OR NOT path GREATER 0.05)
  message(FATAL_ERROR "expected 4 rooms, 300 steps and more than 0.05 m driven; got ${rooms}, ${steps}, ${path}")
endif()

# extend registers a primitive (spin) and a proposition (front-near) of its own, runs a delivery
# with its module caution.yaml and checks its own numbers (exit 1 otherwise): docs/extending.md.
run("downstream extend" ${CMAKE_COMMAND} -E env LP_NUM_THREADS=0
  "${WORK}/extend" "${STAGE}/${CMAKE_INSTALL_DATADIR}/officebot/assets" "${SOURCE}/tests/downstream" 12000)
message("${run_out}")
string(REGEX MATCH "spin_steps ([0-9]+)" _ "${run_out}")
set(spin "${CMAKE_MATCH_1}")
string(REGEX MATCH "rule_mismatches ([0-9]+)" _ "${run_out}")
set(mismatches "${CMAKE_MATCH_1}")
if(NOT spin GREATER 0 OR NOT mismatches EQUAL 0)
  message(FATAL_ERROR "expected steps driven by the registered primitive and no step where the registered "
    "proposition differs from its rule; got ${spin} and ${mismatches}")
endif()

# The lab's `delivery` kind from the installed officebot::trials, with the program's own media
# around render::trial_media(): two capped trials, one camera, a noisy camera per trial.
run("downstream trial" ${CMAKE_COMMAND} -E env LP_NUM_THREADS=0
  "${WORK}/trial" "${STAGE}/${CMAKE_INSTALL_DATADIR}/officebot/assets" "${WORK}/trial-run")
message("${run_out}")
if(NOT run_out MATCHES "trials 2 steps 300 cameras 1 noisy 2")
  message(FATAL_ERROR "expected 2 trials of 150 steps, 1 camera and 2 noisy cameras; got: ${run_out}")
endif()
