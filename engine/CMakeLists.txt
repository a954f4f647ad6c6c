# One library target per area (STYLE.md); the pure ones (behaviour, planner) link no Bullet,
# OpenCV or GL.
foreach(area core world robot perception behaviour planner sim lab trials)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
# Detector evaluation on labelled frame datasets (after perception, which it builds on).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/perception/eval/CMakeLists.txt)
  add_subdirectory(perception/eval)
endif()
