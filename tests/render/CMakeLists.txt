officebot_add_test(officebot_render_test
  SOURCES camera_test.cpp scene_renderer_test.cpp top_down_test.cpp golden_test.cpp context_test.cpp lighting_test.cpp
  LIBS officebot::render)
target_include_directories(officebot_render_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Regenerating the golden image: OFFICEBOT_REGENERATE_GOLDEN=1 ./officebot_render_test (docs/rendering.md).
target_compile_definitions(officebot_render_test PRIVATE
  OFFICEBOT_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/data/golden")
# Ground truth beside the camera frame, camera effects, labelled datasets and charts.
officebot_add_test(officebot_render_truth_test
  SOURCES labels_test.cpp camera_effects_test.cpp dataset_test.cpp
  LIBS officebot::render officebot::robot nlohmann_json::nlohmann_json)
target_include_directories(officebot_render_truth_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The EGL surfaceless backend: its context, the gl* symbol dispatch into it, turns with OSMesa
# contexts, and the golden images rendered through it (docs/rendering.md, "Two backends").
officebot_add_test(officebot_render_egl_test
  SOURCES egl_test.cpp
  LIBS officebot::render ${CMAKE_DL_LIBS})
target_include_directories(officebot_render_egl_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(officebot_render_egl_test PRIVATE OFFICEBOT_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/data/golden")
# The EGL-only configuration (OFFICEBOT_WITH_OSMESA=OFF: what a Mesa without OSMesa, 25.1 and
# later, needs) in a sub-build of officebot_render_egl_test only: it builds, needs no OSMesa and no
# GL library, and renders the goldens through EGL (no_osmesa_build_test.cmake says what it checks).
# From a build with OSMesa only (an EGL-only build runs the EGL test as it is), and not under the
# sanitizer presets (the sub-build is a plain Release build: the ci preset's run checks it).
if(OFFICEBOT_WITH_OSMESA AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME Render.BuildsAndRendersWithoutOsmesa
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/no-osmesa
      -DCXX=${CMAKE_CXX_COMPILER} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
      -DPARENT_RENDER_LIB=$<TARGET_FILE:officebot_render>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/no_osmesa_build_test.cmake)
  set_tests_properties(Render.BuildsAndRendersWithoutOsmesa PROPERTIES LABELS "long" TIMEOUT 900)
endif()
