# Perception on real rendered frames (OSMesa) of the built-in office.
officebot_add_test(officebot_perception_test
  SOURCES doors_test.cpp propositions_test.cpp
  LIBS officebot::perception officebot::render)
target_include_directories(officebot_perception_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Detector evaluation on labelled datasets (engine/perception/eval).
officebot_add_test(officebot_perception_eval_test
  SOURCES eval_test.cpp
  LIBS officebot::perception_eval officebot::render)
target_include_directories(officebot_perception_eval_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
