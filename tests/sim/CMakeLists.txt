officebot_add_test(officebot_sim_test
  SOURCES step_test.cpp reflex_test.cpp primitives_test.cpp
  LIBS officebot::sim)
target_include_directories(officebot_sim_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# Real delivery episodes (Bullet + OSMesa + OpenCV + behaviour networks): 2 -> 1 and determinism.
officebot_add_test(officebot_delivery_test
  SOURCES delivery_test.cpp planned_test.cpp
  LIBS officebot::sim officebot::render)
target_include_directories(officebot_delivery_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# All 12 ordered room pairs x 2 seeds (label "long": `ctest -L quick` skips them; CI runs all).
officebot_add_test(officebot_delivery_pairs_test
  SOURCES delivery_pairs_test.cpp
  LIBS officebot::sim officebot::render
  LABELS long)
target_include_directories(officebot_delivery_pairs_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
