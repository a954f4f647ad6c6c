# Runs the officebot binary as a user would.
officebot_add_test(officebot_app_test
  SOURCES cli_test.cpp
  LIBS officebot::render nlohmann_json::nlohmann_json)
target_include_directories(officebot_app_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(officebot_app_test PRIVATE OFFICEBOT_BIN="$<TARGET_FILE:officebot>")
add_dependencies(officebot_app_test officebot)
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
# --video (app/episode_video.*): real episodes filmed, read back with OpenCV's VideoCapture.
officebot_add_test(officebot_episode_video_test
  SOURCES episode_video_test.cpp
  LIBS officebot::app opencv_videoio opencv_core nlohmann_json::nlohmann_json)
target_include_directories(officebot_episode_video_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(officebot_episode_video_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(officebot_episode_video_test PRIVATE OFFICEBOT_BIN="$<TARGET_FILE:officebot>")
add_dependencies(officebot_episode_video_test officebot)
