# soccerbiped-view: GLFW + fixed-function OpenGL, PNG frames via libpng.

# The parts without OpenGL, shared with the viewer's tests: PNG files, trace
# files and (header-only) the camera math.
add_library(soccerbiped_viewer_files STATIC rgb_image.cpp trace_replay.cpp)
target_include_directories(soccerbiped_viewer_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(soccerbiped_viewer_files PUBLIC SoccerBiped::core PRIVATE PNG::PNG fmt::fmt)

add_executable(soccerbiped-view
  main.cpp
  gl_window.cpp
  renderer.cpp
  scene.cpp
  viewer_app.cpp)
target_link_libraries(soccerbiped-view PRIVATE soccerbiped_example_common soccerbiped_builtin_backends soccerbiped_viewer_files
  glfw OpenGL::GL fmt::fmt)
install(TARGETS soccerbiped-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
