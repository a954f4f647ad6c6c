officebot_add_test(officebot_sim_test
  SOURCES step_test.cpp reflex_test.cpp primitives_test.cpp registry_test.cpp
  LIBS officebot::sim)
target_include_directories(officebot_sim_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# Real delivery episodes (Bullet + OSMesa + OpenCV + behaviour networks): 2 -> 1 and determinism.
officebot_add_test(officebot_delivery_test
  SOURCES delivery_test.cpp planned_test.cpp golden_trace_test.cpp
  LIBS officebot::sim officebot::render officebot::lab)
target_include_directories(officebot_delivery_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# All 12 ordered room pairs x 2 seeds (label "long": `ctest -L quick` skips them; CI runs all).
officebot_add_test(officebot_delivery_pairs_test
  SOURCES delivery_pairs_test.cpp
  LIBS officebot::sim officebot::render
  LABELS long)
target_include_directories(officebot_delivery_pairs_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# Random free start poses (engine/sim/src/start_pose.cpp): areas (the built-in and an L-shaped office),
# clearance by rays, determinism; and the derived delivery step cap (engine/sim/src/step_cap.cpp).
officebot_add_test(officebot_start_pose_test
  SOURCES start_pose_test.cpp step_cap_test.cpp
  LIBS officebot::sim)
target_include_directories(officebot_start_pose_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# Table 1's seven tasks through the planner in one episode, and with a door closed mid-episode
# (label "long": about a minute).
officebot_add_test(officebot_table1_episode_test
  SOURCES planned_table1_test.cpp
  LIBS officebot::sim officebot::render officebot::planner
  LABELS long)
target_include_directories(officebot_table1_episode_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# Faults in the world (engine/sim/src/faults.cpp): doors, the corridor box, people, light, slip,
# and short real episodes with a removed object.
officebot_add_test(officebot_faults_test
  SOURCES faults_test.cpp
  LIBS officebot::sim officebot::render officebot::lab)
target_include_directories(officebot_faults_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The delivery yardstick (engine/sim/src/yardstick.cpp): the path oracle on the shipped office.
officebot_add_test(officebot_yardstick_test
  SOURCES yardstick_test.cpp
  LIBS officebot::sim)
target_include_directories(officebot_yardstick_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
