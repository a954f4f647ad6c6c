officebot_add_test(officebot_behaviour_test
  SOURCES vocabulary_test.cpp catalog_test.cpp network_test.cpp maes_test.cpp module_set_test.cpp loader_test.cpp dot_test.cpp
  LIBS officebot::behaviour)
