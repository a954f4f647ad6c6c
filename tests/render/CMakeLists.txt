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
