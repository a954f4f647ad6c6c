# Runs the officebot binary as a user would.
officebot_add_test(officebot_app_test
  SOURCES cli_test.cpp
  LIBS officebot::render nlohmann_json::nlohmann_json)
target_include_directories(officebot_app_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(officebot_app_test PRIVATE OFFICEBOT_BIN="$<TARGET_FILE:officebot>")
add_dependencies(officebot_app_test officebot)
# --gl osmesa|egl and OFFICEBOT_GL on the command line (docs/rendering.md, "Two backends").
officebot_add_test(officebot_gl_cli_test
  SOURCES gl_cli_test.cpp
  LIBS officebot::render)
target_include_directories(officebot_gl_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(officebot_gl_cli_test PRIVATE OFFICEBOT_BIN="$<TARGET_FILE:officebot>")
add_dependencies(officebot_gl_cli_test officebot)
# officebot frames and officebot perceive, run as a user would.
officebot_add_test(officebot_frames_cli_test
  SOURCES frames_cli_test.cpp
  LIBS officebot::render nlohmann_json::nlohmann_json)
target_include_directories(officebot_frames_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(officebot_frames_cli_test PRIVATE OFFICEBOT_BIN="$<TARGET_FILE:officebot>")
add_dependencies(officebot_frames_cli_test officebot)
# The lab's simulator-backed trial kinds (delivery, tasks) and the trajectory figure, run through
# the lab's runner on tests/data/lab/*.yaml (real episodes, capped at a few hundred steps).
officebot_add_test(officebot_lab_kinds_test
  SOURCES lab_kinds_test.cpp
  LIBS officebot::app)
target_include_directories(officebot_lab_kinds_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(officebot_lab_kinds_test PRIVATE OFFICEBOT_BIN="$<TARGET_FILE:officebot>")
add_dependencies(officebot_lab_kinds_test officebot)
# --video (render/src/episode_video.cpp): real episodes filmed, read back with OpenCV's VideoCapture.
officebot_add_test(officebot_episode_video_test
  SOURCES episode_video_test.cpp
  LIBS officebot::app opencv_videoio opencv_core nlohmann_json::nlohmann_json)
target_include_directories(officebot_episode_video_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(officebot_episode_video_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(officebot_episode_video_test PRIVATE OFFICEBOT_BIN="$<TARGET_FILE:officebot>")
add_dependencies(officebot_episode_video_test officebot)
# --replay (render/src/episode_replay.cpp): replay.html of real episodes, its JSON blob read back and checked
# against the episode's own records; the command line, the lab's replay: true and the report's links.
officebot_add_test(officebot_episode_replay_test
  SOURCES episode_replay_test.cpp
  LIBS officebot::app opencv_imgcodecs opencv_core nlohmann_json::nlohmann_json)
# The slow one: replay.html in headless Chromium, its slider, address and play button.
officebot_add_test(officebot_episode_replay_long_test
  SOURCES episode_replay_long_test.cpp
  LIBS officebot::app nlohmann_json::nlohmann_json
  LABELS long)
foreach(t officebot_episode_replay_test officebot_episode_replay_long_test)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${t} PRIVATE OFFICEBOT_BIN="$<TARGET_FILE:officebot>")
  add_dependencies(${t} officebot)
endforeach()
target_include_directories(officebot_episode_replay_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# The asan preset only: 100 episodes with the OSMesa camera through `officebot run --jobs 1`,
# under LeakSanitizer (tests/sanitizers/lsan.supp lists the third-party leaks it ignores); any
# leak or sanitizer report, or a trial short of the 100, fails it.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  set(leaks_out ${CMAKE_CURRENT_BINARY_DIR}/leaks-run)
  add_test(NAME Leaks.HundredEpisodesWithTheCamera
    COMMAND sh -c "rm -rf '${leaks_out}' && exec '$<TARGET_FILE:officebot>' run '${PROJECT_SOURCE_DIR}/tests/data/lab/leaks.yaml' --jobs 1 --out '${leaks_out}'")
  set_tests_properties(Leaks.HundredEpisodesWithTheCamera PROPERTIES LABELS "leaks"
    ENVIRONMENT "LP_NUM_THREADS=0;ASAN_OPTIONS=detect_leaks=1;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp:print_suppressions=1"
    PASS_REGULAR_EXPRESSION "100 of 100 trial\\(s\\) run"
    FAIL_REGULAR_EXPRESSION "ERROR: LeakSanitizer;ERROR: AddressSanitizer;runtime error:")
  # The same through the EGL backend (--gl egl), on two worker threads: contexts made and
  # destroyed on each, and one display for the process (docs/rendering.md, "Two backends").
  set(leaks_egl_out ${CMAKE_CURRENT_BINARY_DIR}/leaks-egl-run)
  add_test(NAME Leaks.HundredEpisodesWithTheEglCamera
    COMMAND sh -c "rm -rf '${leaks_egl_out}' && exec '$<TARGET_FILE:officebot>' run '${PROJECT_SOURCE_DIR}/tests/data/lab/leaks.yaml' --jobs 2 --gl egl --out '${leaks_egl_out}'")
  set_tests_properties(Leaks.HundredEpisodesWithTheEglCamera PROPERTIES LABELS "leaks"
    ENVIRONMENT "LP_NUM_THREADS=0;ASAN_OPTIONS=detect_leaks=1;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp:print_suppressions=1"
    PASS_REGULAR_EXPRESSION "100 of 100 trial\\(s\\) run"
    FAIL_REGULAR_EXPRESSION "ERROR: LeakSanitizer;ERROR: AddressSanitizer;runtime error:")
endif()
# officebot office generate and generated offices in experiments, run as a user would.
officebot_add_test(officebot_office_cli_test
  SOURCES office_cli_test.cpp
  LIBS officebot::world officebot::lab officebot::perception officebot::render nlohmann_json::nlohmann_json)
target_include_directories(officebot_office_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(officebot_office_cli_test PRIVATE OFFICEBOT_BIN="$<TARGET_FILE:officebot>")
add_dependencies(officebot_office_cli_test officebot)
