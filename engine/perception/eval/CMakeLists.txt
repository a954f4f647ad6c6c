# officebot::perception_eval — detector evaluation on labelled frame datasets written by
# `officebot frames` (docs/perception-datasets.md): reads annotations.json (nlohmann-json) and
# the PNG frames (OpenCV imgcodecs); no GL, so engine's rule "never include render" holds.
add_library(officebot_perception_eval src/eval.cpp)
add_library(officebot::perception_eval ALIAS officebot_perception_eval)
target_include_directories(officebot_perception_eval PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(officebot_perception_eval SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(officebot_perception_eval
  PUBLIC officebot::perception officebot::robot officebot::world officebot::core
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json $<BUILD_INTERFACE:officebot_options>)
