# engine/lab: statistics, experiment files, seeding, the runner (jobs, shards, resume), the report.
officebot_add_test(officebot_lab_test
  SOURCES stats_test.cpp spec_test.cpp runner_test.cpp trials_csv_test.cpp progress_test.cpp
  LIBS officebot::lab)
target_include_directories(officebot_lab_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The officebot binary as a user runs it: validate / run / merge / report.
officebot_add_test(officebot_lab_cli_test
  SOURCES cli_lab_test.cpp
  LIBS officebot::lab)
# The slow ones: a run killed and resumed, mpirun -np 2, the report in headless Chromium.
officebot_add_test(officebot_lab_long_test
  SOURCES cli_lab_long_test.cpp
  LIBS officebot::lab
  LABELS long)
foreach(t officebot_lab_cli_test officebot_lab_long_test)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${t} PRIVATE OFFICEBOT_BIN="$<TARGET_FILE:officebot>" OFFICEBOT_MPIEXEC="${OFFICEBOT_MPIEXEC}")
  add_dependencies(${t} officebot)
endforeach()
