# officebot::render — the GL context (OSMesa, or EGL surfaceless), GL scene drawing, the robot
# camera (robot::CameraPort) and the top-down figure. Every pixel is made by Mesa's llvmpipe;
# OpenCV only rasterises the glyph atlas and writes PNG files. GL calls go through a table of
# function pointers per backend (include/officebot/render/gl_api.hpp), loaded with
# OSMesaGetProcAddress or eglGetProcAddress: no GL library is linked for them, never libGL /
# OpenGL::OpenGL (reference/platform-notes.md: with libGL first on the link line, GL calls
# silently do nothing). libOSMesa is linked only with OFFICEBOT_WITH_OSMESA (src/osmesa_backend.cpp);
# EGL never is: src/context.cpp dlopens libEGL.so.1 (docs/rendering.md, "Two backends").
add_library(officebot_render
  src/context.cpp
  src/gl_api.cpp
  src/gl_objects.cpp
  src/scene_renderer.cpp
  src/lighting.cpp
  src/camera.cpp
  src/glyphs.cpp
  src/top_down.cpp
  src/png.cpp
  src/ground_truth.cpp
  src/camera_effects.cpp
  src/dataset.cpp
  src/bare_frame.cpp
  src/noisy_camera.cpp)
add_library(officebot::render ALIAS officebot_render)
target_include_directories(officebot_render PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# The camera port's header: from the robot target when the lead's engine/robot defines one,
# otherwise straight from its include folder (camera.hpp is header-only).
if(TARGET officebot::robot)
  set(officebot_render_robot officebot::robot)
else()
  set(officebot_render_robot "")
  target_include_directories(officebot_render PUBLIC ${PROJECT_SOURCE_DIR}/engine/robot/include)
endif()

target_link_libraries(officebot_render
  PUBLIC officebot::world ${officebot_render_robot} Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE ${OpenCV_LIBS} ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:officebot_options>)
# gl_api.hpp includes <GL/glcorearb.h>: its folder is public (usually /usr/include, then a no-op).
target_include_directories(officebot_render SYSTEM PUBLIC $<BUILD_INTERFACE:${OFFICEBOT_GLCOREARB_INCLUDE_DIR}>)
target_include_directories(officebot_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${EGL_INCLUDE_DIRS})
# OFFICEBOT_WITH_OSMESA (0 or 1) for src/osmesa_backend.hpp's kWithOsmesa.
if(OFFICEBOT_WITH_OSMESA)
  target_sources(officebot_render PRIVATE src/osmesa_backend.cpp)
  target_link_libraries(officebot_render PRIVATE PkgConfig::OSMESA)
  target_compile_definitions(officebot_render PRIVATE OFFICEBOT_WITH_OSMESA=1)
else()
  target_compile_definitions(officebot_render PRIVATE OFFICEBOT_WITH_OSMESA=0)
endif()

# officebot::render_trials — what the lab's trial kinds take from the renderer
# (trials::Media: an OsmesaCamera per worker, the noisy camera of the faults, the video and
# replay observers) and the `trajectory` figure maker (the paper's Figs. 4 and 5). OpenCV's
# videoio (FFmpeg) encodes the video, imgcodecs the replay's frames; drawing is imgproc.
add_library(officebot_render_trials src/trial_media.cpp src/episode_video.cpp src/episode_replay.cpp src/trajectory_figure.cpp)
add_library(officebot::render_trials ALIAS officebot_render_trials)
target_link_libraries(officebot_render_trials PUBLIC officebot::render officebot::trials officebot::lab officebot::sim
  PRIVATE opencv_videoio opencv_imgcodecs opencv_imgproc opencv_core $<BUILD_INTERFACE:officebot_options>)
target_include_directories(officebot_render_trials SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
