# officebot::lab — experiments as data: experiment files, the trial-kind registry, seeds, the runner
# (threads, shards, MPI), the results store, statistics, PLplot charts and the report.
# It never includes render and knows no Bullet: the app registers the trial kinds and figure makers
# that need them. The `abstract-tasks` kind (the planner without a simulator) is built in.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++ plplot)
find_package(Threads REQUIRED)

add_library(officebot_lab
  src/stats.cpp
  src/sha256.cpp
  src/json_yaml.cpp
  src/spec.cpp
  src/registry.cpp
  src/tables.cpp
  src/charts.cpp
  src/figures.cpp
  src/report.cpp
  src/trials_csv.cpp
  src/provenance.cpp
  src/cluster.cpp
  src/runner.cpp
  src/abstract_tasks.cpp
  src/run_path.cpp)
add_library(officebot::lab ALIAS officebot_lab)
target_include_directories(officebot_lab PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> PRIVATE src)
target_link_libraries(officebot_lab PUBLIC officebot::core nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE officebot::planner PkgConfig::PLPLOT Threads::Threads $<BUILD_INTERFACE:officebot_options>)
target_compile_definitions(officebot_lab PRIVATE OFFICEBOT_PLPLOT_VERSION="${PLPLOT_VERSION}"
  OFFICEBOT_YAMLCPP_VERSION="${yaml-cpp_VERSION}" OFFICEBOT_LAB_VERSION_STRING="${PROJECT_VERSION}")

# OpenMPI when it is there: `mpirun -np N officebot run ...` spreads trials over ranks. Without it
# (or without mpirun at run time) the runner is single-rank; results are the same either way.
option(OFFICEBOT_WITH_MPI "Build the experiment runner with MPI when it is found" ON)

if(OFFICEBOT_WITH_MPI)
  # The project enables only CXX, so the CXX component; only MPI's C API is used (no C++ bindings).
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(officebot_lab PRIVATE MPI::MPI_CXX)
  target_compile_definitions(officebot_lab PRIVATE OFFICEBOT_HAVE_MPI=1)
  message(STATUS "officebot::lab: MPI ${MPI_CXX_VERSION} (mpiexec: ${MPIEXEC_EXECUTABLE})")
else()
  message(STATUS "officebot::lab: no MPI; the runner is single-rank (shards still work)")
endif()
set(OFFICEBOT_MPIEXEC "${MPIEXEC_EXECUTABLE}" CACHE INTERNAL "mpiexec for the lab tests")
