# ctest Render.BuildsAndRendersWithoutOsmesa (tests/render/CMakeLists.txt): the EGL-only
# configuration that a Mesa without OSMesa (25.1 and later) needs, proved on this machine, which
# has OSMesa. This source tree is configured again in WORK with -DOFFICEBOT_WITH_OSMESA=OFF and
# only officebot_render_egl_test (officebot::render and what it links) is built; then:
#   - no object of that build read <GL/osmesa.h> (ninja's recorded header dependencies);
#   - the render library asks for no OSMesa* and no gl* symbol (nm -u), while PARENT_RENDER_LIB,
#     this build tree's own library with OSMesa, does ask for OSMesa* (the check can see it);
#   - the test executable needs no libOSMesa, libGL, libglapi, libGLdispatch nor libEGL (readelf -d
#     NEEDED: libEGL.so.1 is loaded at run time);
#   - the executable, with OFFICEBOT_GL unset, passes: EGL is the default, OSMesa is refused by
#     name, and the golden camera frames (every lighting preset) and the top-down figure render
#     through EGL equal to tests/data/golden/ (max difference 0), the tests that must run having
#     run (not skipped).
# cmake -DSOURCE=<source tree> -DWORK=<folder> -DCXX=<compiler> [-DLAUNCHER=<ccache>]
#       -DPARENT_RENDER_LIB=<libofficebot_render.a with OSMesa> -P no_osmesa_build_test.cmake
# WORK is kept between runs (an incremental build; with ccache a cold one is quick too).
include("${CMAKE_CURRENT_LIST_DIR}/../cmake/script_support.cmake")
require_defines(no_osmesa_build_test.cmake SOURCE WORK CXX PARENT_RENDER_LIB)

find_program(NM nm REQUIRED)
find_program(READELF readelf REQUIRED)
find_program(NINJA ninja REQUIRED)

set(launcher "")
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
string(TIMESTAMP t0 "%s")
run("configure (OFFICEBOT_WITH_OSMESA=OFF)" ${CMAKE_COMMAND} -S "${SOURCE}" -B "${WORK}" -G Ninja
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX} ${launcher} -DCMAKE_MAKE_PROGRAM=${NINJA}
  -DOFFICEBOT_WITH_OSMESA=OFF -DOFFICEBOT_WERROR=ON -DOFFICEBOT_BUILD_BENCH=OFF -DOFFICEBOT_WITH_MPI=OFF)
if(NOT run_out MATCHES "GL backends: EGL only")
  message(FATAL_ERROR "the configure did not report an EGL-only build:\n${run_out}")
endif()
run("build officebot_render_egl_test" ${CMAKE_COMMAND} --build "${WORK}" --target officebot_render_egl_test -j 2)
string(TIMESTAMP t1 "%s")
math(EXPR build_s "${t1} - ${t0}")
message("configure + build: ${build_s} s")

# No compiled file read OSMesa's header.
run("ninja -t deps" ${NINJA} -C "${WORK}" -t deps)
if(run_out MATCHES "GL/osmesa\\.h")
  message(FATAL_ERROR "an object of the EGL-only build includes GL/osmesa.h")
endif()
if(NOT run_out MATCHES "GL/glcorearb\\.h")
  message(FATAL_ERROR "ninja's header dependencies name no GL/glcorearb.h: the check above saw nothing")
endif()

# The library asks for no OSMesa and no GL symbol; the one with OSMesa does (the check works).
set(lib "${WORK}/render/libofficebot_render.a")
run("nm -u (EGL only)" ${NM} -u -C "${lib}")
string(REGEX MATCHALL "[ \n]OSMesa[A-Za-z]*" osmesa_symbols "${run_out}")
string(REGEX MATCHALL "[ \n]gl[A-Z][A-Za-z0-9]*" gl_symbols "${run_out}")
if(osmesa_symbols OR gl_symbols)
  message(FATAL_ERROR "the EGL-only libofficebot_render.a needs ${osmesa_symbols} ${gl_symbols}")
endif()
run("nm -u (with OSMesa)" ${NM} -u -C "${PARENT_RENDER_LIB}")
if(NOT run_out MATCHES "OSMesaMakeCurrent")
  message(FATAL_ERROR "${PARENT_RENDER_LIB} needs no OSMesaMakeCurrent: the nm check cannot see OSMesa")
endif()

# The executable links no GL library at all.
set(exe "${WORK}/tests/render/officebot_render_egl_test")
run("readelf -d" ${READELF} -d "${exe}")
string(REGEX MATCHALL "\\(NEEDED\\)[^\n]*" needed "${run_out}")
if(NOT needed MATCHES "libc\\.so")
  message(FATAL_ERROR "readelf -d shows no NEEDED libc.so: the check cannot see the entries:\n${run_out}")
endif()
foreach(l libOSMesa libGL\\.so libglapi libGLdispatch libEGL)
  if(needed MATCHES "${l}")
    message(FATAL_ERROR "the EGL-only executable needs ${l}:\n${needed}")
  endif()
endforeach()

# It renders the goldens through EGL, the default.
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=OFFICEBOT_GL LP_NUM_THREADS=0 "${exe}"
  WORKING_DIRECTORY "${WORK}/tests/render" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "officebot_render_egl_test (EGL only) failed (${rc}):\n${err}")
endif()
foreach(t GoldenEgl.CameraFramesEqualTheGoldens GoldenEgl.TopDownFigureEqualsTheGolden
    GlBackend.WithoutOsmesaEglIsTheDefaultAndOsmesaIsRefused EglContext.EachBackendCallsGlThroughItsOwnTable
    EglContext.MovesKeepTheContext GlApi.MissingFunctionsAndNoContextAreClearErrors)
  if(NOT out MATCHES "\\[       OK \\] ${t} " OR out MATCHES "\\[  SKIPPED \\] ${t} ")
    message(FATAL_ERROR "${t} did not run and pass in the EGL-only build")
  endif()
endforeach()
message("EGL-only build: no osmesa.h, no OSMesa/gl symbol, NEEDED without GL libraries, goldens equal (${build_s} s to build)")
