officebot_add_test(officebot_planner_test
  SOURCES library_test.cpp settings_test.cpp task_file_test.cpp priority_test.cpp planner_test.cpp
          abstract_episode_test.cpp step_cap_test.cpp
  LIBS officebot::planner)
