# Perception on real rendered frames (OSMesa) of the built-in office.
officebot_add_test(officebot_perception_test
  SOURCES doors_test.cpp propositions_test.cpp
  LIBS officebot::perception officebot::render opencv_core opencv_imgproc)
target_include_directories(officebot_perception_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# doors_test.cpp checks the detector's tables against cv::inRange.
target_include_directories(officebot_perception_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# Detector evaluation on labelled datasets (engine/perception/eval), and the detector scored on
# small datasets under other light (doors_lighting_test.cpp).
officebot_add_test(officebot_perception_eval_test
  SOURCES eval_test.cpp doors_lighting_test.cpp
  LIBS officebot::perception_eval officebot::render nlohmann_json::nlohmann_json)
target_include_directories(officebot_perception_eval_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
